//! Value stability of the quick reproduction: its summary.json against the committed golden
//! copy `xtask/golden/quick-summary.json`, key by key, with a stated tolerance.
//!
//! A change that moves a number updates the golden file in the same commit and says why in
//! the commit message (docs/reproduction.md, "Value stability").

use std::collections::BTreeMap;

/// Relative tolerance of a number against its golden value. Every number of the quick
/// reproduction is a function of its seeds and is bit-identical for any thread count; the
/// tolerance only absorbs a last-digit difference between SIMD dispatch levels.
pub const RELATIVE_TOLERANCE: f64 = 1e-9;

/// Absolute floor of the tolerance, for numbers that are zero in one run.
pub const ABSOLUTE_TOLERANCE: f64 = 1e-12;

/// Keys that are wall times, not results (`*_ms`), and are not compared.
pub fn is_timing(key: &str) -> bool {
    key.ends_with("_ms")
}

/// The differences of `got` from `golden`, one line each: keys missing on either side and
/// numbers outside the tolerance. Empty when the two agree.
pub fn differences(golden: &BTreeMap<String, f64>, got: &BTreeMap<String, f64>) -> Vec<String> {
    let mut out = Vec::new();
    for (key, want) in golden.iter().filter(|(k, _)| !is_timing(k)) {
        match got.get(key) {
            None => out.push(format!("{key}: in the golden file, not in this run")),
            Some(value) => {
                let tolerance =
                    ABSOLUTE_TOLERANCE + RELATIVE_TOLERANCE * want.abs().max(value.abs());
                if !((value - want).abs() <= tolerance) {
                    out.push(format!("{key}: golden {want:e}, this run {value:e}"));
                }
            }
        }
    }
    for key in got
        .keys()
        .filter(|k| !is_timing(k) && !golden.contains_key(*k))
    {
        out.push(format!("{key}: in this run, not in the golden file"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(pairs: &[(&str, f64)]) -> BTreeMap<String, f64> {
        pairs.iter().map(|(k, v)| ((*k).to_owned(), *v)).collect()
    }

    #[test]
    fn numbers_keys_and_timings_are_told_apart() {
        let golden = map(&[("a", 1.0), ("b", 0.0), ("gone", 2.0), ("x.solve_ms", 3.0)]);
        let same = map(&[
            ("a", 1.0 + 1e-12),
            ("b", 1e-13),
            ("gone", 2.0),
            ("x.solve_ms", 9.0),
        ]);
        assert!(differences(&golden, &same).is_empty());
        let moved = map(&[("a", 1.001), ("b", 0.0), ("new", 1.0)]);
        let d = differences(&golden, &moved);
        assert_eq!(d.len(), 3, "{d:?}");
        assert!(d[0].starts_with("a: golden"));
        assert!(d[1].starts_with("gone: in the golden file"));
        assert!(d[2].starts_with("new: in this run"));
    }
}
