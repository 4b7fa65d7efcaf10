//! One validator set for scalar parameters, with one error shape, shared by every layer's
//! constructors.
//!
//! Every real-valued validator refuses NaN and ±inf whatever its bounds: a bound at infinity
//! (`..`, `0.0..`) still means "finite". A NaN bound accepts nothing.

use std::ops::RangeBounds;

/// A scalar parameter that is NaN, infinite or outside its allowed range.
///
/// Every layer crate has an `OutOfRange { name, value, allowed }` variant of this same shape in
/// its own error type, and converts from this one, so `positive("hs_m", hs)?` works in any of
/// them.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
pub struct OutOfRange {
    /// Name of the parameter, with its unit (`hs_m`, `dt_s`).
    pub name: &'static str,
    /// The rejected value.
    pub value: f64,
    /// The allowed range, in words (`(0, inf), finite`).
    pub allowed: &'static str,
}

/// `value` when `ok`, else the error naming `name` with `allowed`.
fn accept<T>(
    ok: bool,
    value: T,
    name: &'static str,
    as_f64: f64,
    allowed: &'static str,
) -> Result<T, OutOfRange> {
    if ok {
        Ok(value)
    } else {
        Err(OutOfRange {
            name,
            value: as_f64,
            allowed,
        })
    }
}

/// Accepts a finite value strictly greater than zero.
///
/// # Errors
/// [`OutOfRange`] naming `name`, allowed "(0, inf), finite".
pub fn positive(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    let ok = value.is_finite() && value > 0.0;
    accept(ok, value, name, value, "(0, inf), finite")
}

/// Accepts a finite value greater than or equal to zero.
///
/// # Errors
/// [`OutOfRange`] naming `name`, allowed "[0, inf), finite".
pub fn non_negative(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    at_least(name, value, 0.0, "[0, inf), finite")
}

/// Accepts any finite value.
///
/// # Errors
/// [`OutOfRange`] naming `name`, allowed "any finite number".
pub fn finite(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    accept(value.is_finite(), value, name, value, "any finite number")
}

/// Accepts a finite value of at least `minimum`; `allowed` says so in the caller's words.
///
/// # Errors
/// [`OutOfRange`] naming `name` with `allowed`.
pub fn at_least(
    name: &'static str,
    value: f64,
    minimum: f64,
    allowed: &'static str,
) -> Result<f64, OutOfRange> {
    let ok = value.is_finite() && value >= minimum;
    accept(ok, value, name, value, allowed)
}

/// Accepts a finite value strictly greater than `minimum`; `allowed` says so in the caller's
/// words.
///
/// # Errors
/// [`OutOfRange`] naming `name` with `allowed`.
pub fn above(
    name: &'static str,
    value: f64,
    minimum: f64,
    allowed: &'static str,
) -> Result<f64, OutOfRange> {
    let ok = value.is_finite() && value > minimum;
    accept(ok, value, name, value, allowed)
}

/// Accepts a finite value inside `range`; `allowed` says so in the caller's words.
///
/// `range` is any [`RangeBounds<f64>`]: `0.0..1.0` for [0, 1), `0.0..=PI` for [0, π],
/// `..=max` for (−inf, max], `..` for any finite value, and a pair of
/// [`Bound`](std::ops::Bound)s for an interval open at its lower end, e.g.
/// `(Excluded(0.0), Excluded(1.0))` for (0, 1).
///
/// ```
/// use std::ops::Bound::Excluded;
/// use pararoll_numeric::in_range;
/// assert_eq!(in_range("overlap", 0.5, 0.0..1.0, "[0, 1)"), Ok(0.5));
/// assert!(in_range("overlap", 1.0, 0.0..1.0, "[0, 1)").is_err());
/// assert!(in_range("confidence", 0.0, (Excluded(0.0), Excluded(1.0)), "(0, 1)").is_err());
/// assert!(in_range("t0_s", f64::INFINITY, .., "any finite time").is_err());
/// ```
///
/// # Errors
/// [`OutOfRange`] naming `name` with `allowed`.
pub fn in_range(
    name: &'static str,
    value: f64,
    range: impl RangeBounds<f64>,
    allowed: &'static str,
) -> Result<f64, OutOfRange> {
    let ok = value.is_finite() && range.contains(&value);
    accept(ok, value, name, value, allowed)
}

/// Accepts a probability strictly between 0 and 1, such as the confidence level of an interval.
///
/// # Errors
/// [`OutOfRange`] naming `name`, allowed "(0, 1)".
pub fn open_probability(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    let ok = value.is_finite() && value > 0.0 && value < 1.0;
    accept(ok, value, name, value, "(0, 1)")
}

/// Accepts a count of at least `minimum`; `allowed` says so in the caller's words.
///
/// # Errors
/// [`OutOfRange`] naming `name` with `allowed` (the count as an f64).
pub fn count_at_least(
    name: &'static str,
    value: usize,
    minimum: usize,
    allowed: &'static str,
) -> Result<usize, OutOfRange> {
    accept(value >= minimum, value, name, value as f64, allowed)
}

/// Accepts a count inside `range` (`1..=8`, `..n` for an index below `n`, `..=max`); `allowed`
/// says so in the caller's words.
///
/// # Errors
/// [`OutOfRange`] naming `name` with `allowed` (the count as an f64).
pub fn count_within(
    name: &'static str,
    value: usize,
    range: impl RangeBounds<usize>,
    allowed: &'static str,
) -> Result<usize, OutOfRange> {
    accept(range.contains(&value), value, name, value as f64, allowed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn an_open_probability_excludes_its_ends() {
        assert!(open_probability("c", 0.0).is_err() && open_probability("c", 1.0).is_err());
        assert_eq!(open_probability("c", 0.95), Ok(0.95));
        assert!(open_probability("c", f64::NAN).is_err());
        assert_eq!(open_probability("c", 2.0).unwrap_err().allowed, "(0, 1)");
    }

    #[test]
    fn the_edges_and_the_non_finite_values() {
        assert!(positive("x", 0.0).is_err());
        assert_eq!(positive("x", f64::MIN_POSITIVE), Ok(f64::MIN_POSITIVE));
        assert_eq!(non_negative("x", 0.0), Ok(0.0));
        assert!(non_negative("x", -0.0 - f64::MIN_POSITIVE).is_err());
        assert_eq!(at_least("n", 1.0, 1.0, "at least 1"), Ok(1.0));
        assert_eq!(count_at_least("n", 3, 3, "at least 3"), Ok(3));
        assert_eq!(
            count_at_least("n", 2, 3, "at least 3").unwrap_err().value,
            2.0
        );
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(positive("x", bad).is_err());
            assert!(non_negative("x", bad).is_err());
            assert!(finite("x", bad).is_err());
            assert!(at_least("x", bad, f64::NEG_INFINITY, "any").is_err());
        }
        let e = positive("hs_m", -1.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "parameter `hs_m` = -1 is out of range: allowed (0, inf), finite"
        );
    }

    #[test]
    fn the_edges_of_the_bounded_validators() {
        use std::ops::Bound::{Excluded, Included, Unbounded};
        assert!(above("x", 1.0, 1.0, "> 1").is_err());
        assert_eq!(above("x", 1.0, 0.5, "> 0.5"), Ok(1.0));
        assert_eq!(above("x", f64::MAX, f64::NEG_INFINITY, "any"), Ok(f64::MAX));
        assert_eq!(in_range("x", 0.0, 0.0..1.0, "[0, 1)"), Ok(0.0));
        assert!(in_range("x", 1.0, 0.0..1.0, "[0, 1)").is_err());
        assert_eq!(in_range("x", 1.0, 0.0..=1.0, "[0, 1]"), Ok(1.0));
        assert!(in_range("x", 1.0 + f64::EPSILON, 0.0..=1.0, "[0, 1]").is_err());
        let open = (Excluded(0.0), Excluded(1.0));
        assert!(in_range("x", 0.0, open, "(0, 1)").is_err());
        assert!(in_range("x", 1.0, open, "(0, 1)").is_err());
        assert_eq!(in_range("x", 0.5, open, "(0, 1)"), Ok(0.5));
        let pi = std::f64::consts::PI;
        assert_eq!(
            in_range("x", pi, (Excluded(0.0), Included(pi)), "(0, pi]"),
            Ok(pi)
        );
        assert_eq!(in_range("x", -1e300, ..=0.0, "<= 0"), Ok(-1e300));
        assert_eq!(in_range("x", f64::MAX, .., "finite"), Ok(f64::MAX));
        assert!(in_range("x", 0.0, (Unbounded, Excluded(0.0)), "< 0").is_err());
        // A NaN bound accepts nothing.
        assert!(in_range("x", 0.0, ..=f64::NAN, "none").is_err());
        assert!(above("x", 0.0, f64::NAN, "none").is_err());
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(above("x", bad, f64::NEG_INFINITY, "any").is_err());
            assert!(in_range("x", bad, .., "any").is_err());
            assert!(in_range("x", bad, f64::NEG_INFINITY..=f64::INFINITY, "any").is_err());
        }
        assert_eq!(count_within("k", 1, 1..=8, "1..=8"), Ok(1));
        assert_eq!(count_within("k", 8, 1..=8, "1..=8"), Ok(8));
        assert!(count_within("k", 0, 1..=8, "1..=8").is_err());
        assert!(count_within("k", 9, 1..=8, "1..=8").is_err());
        assert!(count_within("i", 3, ..3, "below 3").is_err());
        assert_eq!(count_within("i", usize::MAX, 0.., "any"), Ok(usize::MAX));
        let e = count_within("order", 41, ..=40, "0..=40").unwrap_err();
        assert_eq!(
            e.to_string(),
            "parameter `order` = 41 is out of range: allowed 0..=40"
        );
    }

    /// A value that is often one of the bounds, or a non-finite one.
    fn value_near(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
        prop_oneof![
            proptest::num::f64::ANY,
            -10.0..10.0f64,
            Just(lo),
            Just(hi),
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
        ]
    }

    fn check(result: Result<f64, OutOfRange>, v: f64, accepts: bool) -> Result<(), TestCaseError> {
        match result {
            Ok(x) => prop_assert!(accepts && v.is_finite() && x.to_bits() == v.to_bits()),
            Err(e) => prop_assert!(!accepts && e.name == "v" && e.value.to_bits() == v.to_bits()),
        }
        Ok(())
    }

    proptest! {
        /// Each bounded validator accepts exactly its interval, and never NaN or ±inf.
        #[test]
        fn a_bounded_validator_accepts_exactly_its_interval(
            (lo, hi, v) in (-10.0..10.0f64, -10.0..10.0f64)
                .prop_flat_map(|(lo, hi)| (Just(lo), Just(hi), value_near(lo, hi)))
        ) {
            use std::ops::Bound::{Excluded, Included};
            let f = v.is_finite();
            check(above("v", v, lo, "a"), v, f && v > lo)?;
            check(at_least("v", v, lo, "a"), v, f && v >= lo)?;
            check(in_range("v", v, lo..hi, "a"), v, f && lo <= v && v < hi)?;
            check(in_range("v", v, lo..=hi, "a"), v, f && lo <= v && v <= hi)?;
            check(in_range("v", v, (Excluded(lo), Excluded(hi)), "a"), v, f && lo < v && v < hi)?;
            check(in_range("v", v, (Excluded(lo), Included(hi)), "a"), v, f && lo < v && v <= hi)?;
            check(in_range("v", v, ..=hi, "a"), v, f && v <= hi)?;
            check(in_range("v", v, lo.., "a"), v, f && v >= lo)?;
            check(in_range("v", v, .., "a"), v, f)?;
        }

        /// A count is accepted exactly inside its range, and named with its value otherwise.
        #[test]
        fn a_count_is_accepted_exactly_inside_its_range(
            lo in 0usize..20, hi in 0usize..20, v in 0usize..25
        ) {
            for (result, accepts) in [
                (count_within("v", v, lo..=hi, "a"), lo <= v && v <= hi),
                (count_within("v", v, lo..hi, "a"), lo <= v && v < hi),
                (count_within("v", v, ..hi, "a"), v < hi),
                (count_at_least("v", v, lo, "a"), v >= lo),
            ] {
                match result {
                    Ok(x) => prop_assert!(accepts && x == v),
                    Err(e) => prop_assert!(!accepts && e.name == "v" && e.value == v as f64),
                }
            }
        }

        #[test]
        fn a_value_is_returned_unchanged_or_named_in_the_error(v in proptest::num::f64::ANY) {
            for (result, accepts) in [
                (positive("v", v), v.is_finite() && v > 0.0),
                (non_negative("v", v), v.is_finite() && v >= 0.0),
                (finite("v", v), v.is_finite()),
            ] {
                match result {
                    Ok(x) => prop_assert!(accepts && x.to_bits() == v.to_bits()),
                    Err(e) => prop_assert!(
                        !accepts && e.name == "v" && (e.value.to_bits() == v.to_bits())
                    ),
                }
            }
        }
    }
}
