//! Linear interpolation in a table: the one interpolator of the workspace (restoring and GM
//! tables, tabulated spectra, transforms, hull offsets), and its O(1) form for a table on a
//! uniform grid (a transfer function tabulated in ω).

/// Linear interpolation at `v` in the table of strictly increasing abscissae `x` and values
/// `y` (the caller has checked the table), or `None` outside [x_0, x_last] and for NaN:
/// y_lo + (y_hi − y_lo)(v − x_lo)/(x_hi − x_lo) between the bracketing points, y_0 at x_0 and
/// y_last at x_last exactly.
///
/// ```
/// use pararoll_numeric::interpolate_within;
/// let (x, y) = ([0.0, 1.0, 3.0], [0.0, 2.0, 3.0]);
/// assert_eq!(interpolate_within(&x, &y, 2.0), Some(2.5));
/// assert_eq!(interpolate_within(&x, &y, 3.5), None);
/// ```
#[inline]
pub fn interpolate_within(x: &[f64], y: &[f64], v: f64) -> Option<f64> {
    if y.len() != x.len() {
        return None;
    }
    within_by(x.len(), |i| x[i], |i| y[i], v)
}

/// [`interpolate_within`] for a table of (x, y) points.
#[inline]
pub fn interpolate_points_within(points: &[(f64, f64)], v: f64) -> Option<f64> {
    within_by(points.len(), |i| points[i].0, |i| points[i].1, v)
}

/// The interpolation of [`interpolate_within`] over a table of `len` points read through
/// `x_at` and `y_at`.
#[inline(always)]
fn within_by(
    len: usize,
    x_at: impl Fn(usize) -> f64,
    y_at: impl Fn(usize) -> f64,
    v: f64,
) -> Option<f64> {
    let last = len.checked_sub(1)?;
    if !(v >= x_at(0) && v <= x_at(last)) {
        return None;
    }
    if v == x_at(0) {
        return Some(y_at(0));
    }
    if v == x_at(last) {
        return Some(y_at(last));
    }
    // The first point strictly above v: in 1..=last, since x_0 < v < x_last.
    let (mut lo, mut hi) = (0, last);
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if x_at(mid) <= v {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (x0, x1, y0, y1) = (x_at(lo), x_at(hi), y_at(lo), y_at(hi));
    Some(y0 + (y1 - y0) * (v - x0) / (x1 - x0))
}

/// [`interpolate_within`], held at the ends beyond them: y_0 below x_0, y_last above x_last;
/// NaN for a NaN `v` (it propagates, as arithmetic would) and for an empty or mismatched table.
#[inline]
pub fn interpolate_held(x: &[f64], y: &[f64], v: f64) -> f64 {
    if x.is_empty() || y.len() != x.len() || v.is_nan() {
        return f64::NAN;
    }
    let last = x.len() - 1;
    if v >= x[last] {
        return y[last];
    }
    interpolate_within(x, y, v).unwrap_or(y[0])
}

/// Linear interpolation at `v` in `table`, the values at the uniform grid x_k = `x0` + k·`dx`
/// (k = 0 … len − 1, `dx` > 0; the caller has checked the grid): an O(1) lookup, no search.
/// With u = (v − x0)/dx, i = ⌊u⌋ and f = u − i, the value is
/// table\[i\]·(1 − f) + table\[i + 1\]·f on the half-open range [x_0, x_last); 0 outside it
/// (at x_last itself too), for a NaN `v` and for a table of fewer than two points: a transfer
/// function that vanishes beyond its tabulated band. Inside the range it agrees with
/// [`interpolate_within`] on the same points to rounding (the weights are formed differently).
///
/// ```
/// use pararoll_numeric::interpolate_uniform;
/// // y = 2x on x = 0, 0.5, 1, 1.5.
/// let table = [0.0, 1.0, 2.0, 3.0];
/// assert_eq!(interpolate_uniform(&table, 0.0, 0.5, 0.75), 1.5);
/// assert_eq!(interpolate_uniform(&table, 0.0, 0.5, 1.5), 0.0);
/// assert_eq!(interpolate_uniform(&table, 0.0, 0.5, -0.1), 0.0);
/// ```
#[inline]
pub fn interpolate_uniform(table: &[f64], x0: f64, dx: f64, v: f64) -> f64 {
    let u = (v - x0) / dx;
    let i = u.floor();
    // Intervals start at 0 … len − 2, so i < len − 1; the comparison in f64 cannot overflow
    // an index.
    let intervals = table.len().saturating_sub(1) as f64;
    if !(i >= 0.0 && i < intervals) {
        return 0.0;
    }
    let (i, f) = (i as usize, u - i);
    table[i] * (1.0 - f) + table[i + 1] * f
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The naive reference: scan for the segment, interpolate.
    fn naive(x: &[f64], y: &[f64], v: f64) -> Option<f64> {
        (0..x.len() - 1)
            .find(|&i| v >= x[i] && v <= x[i + 1])
            .map(|i| y[i] + (y[i + 1] - y[i]) * (v - x[i]) / (x[i + 1] - x[i]))
    }

    #[test]
    fn ends_are_exact_and_outside_is_none_or_held() {
        let (x, y) = ([-1.0, 0.5, 2.0], [0.3, -0.7, 1.1]);
        assert_eq!(interpolate_within(&x, &y, -1.0), Some(0.3));
        assert_eq!(interpolate_within(&x, &y, 2.0), Some(1.1));
        assert_eq!(interpolate_within(&x, &y, 0.5), Some(-0.7));
        assert_eq!(interpolate_within(&x, &y, 2.1), None);
        assert_eq!(interpolate_within(&x, &y, f64::NAN), None);
        assert_eq!(interpolate_held(&x, &y, -5.0), 0.3);
        assert_eq!(interpolate_held(&x, &y, 5.0), 1.1);
        assert!(interpolate_held(&[], &[], 1.0).is_nan());
        assert!(interpolate_held(&x, &y, f64::NAN).is_nan());
    }

    #[test]
    fn a_uniform_table_reproduces_a_line_and_is_zero_outside() {
        // y = 3 − 2x on x = 1, 1.25, …, 3 (9 points).
        let (x0, dx) = (1.0, 0.25);
        let table: Vec<f64> = (0..9).map(|k| 3.0 - 2.0 * (x0 + dx * k as f64)).collect();
        for v in [1.0, 1.1, 1.25, 2.0, 2.3, 2.999] {
            let got = interpolate_uniform(&table, x0, dx, v);
            assert!((got - (3.0 - 2.0 * v)).abs() < 1e-12, "{v}: {got}");
        }
        // At a node the node's value, exactly.
        assert_eq!(interpolate_uniform(&table, x0, dx, 1.5), table[2]);
        // Half-open: 0 at the last node, beyond it, below the first, for NaN.
        for v in [3.0, 3.2, 0.99, f64::NAN, f64::INFINITY, 1e300, -1e300] {
            assert_eq!(interpolate_uniform(&table, x0, dx, v), 0.0, "{v}");
        }
        assert_eq!(interpolate_uniform(&[], 0.0, 1.0, 0.5), 0.0);
        assert_eq!(interpolate_uniform(&[4.0], 0.0, 1.0, 0.0), 0.0);
    }

    proptest! {
        /// On a uniform grid, the O(1) lookup agrees with the bracketing search of
        /// [`interpolate_within`] on the same points, inside [x_0, x_last).
        #[test]
        fn the_uniform_lookup_agrees_with_the_search(
            values in proptest::collection::vec(-1e3f64..1e3, 2..60),
            quarters in -40i32..40,
            mantissa in 1u32..64,
            exponent in 0i32..9,
            u in 0.0f64..1.0,
        ) {
            // A grid whose points are exact in f64 (x0 = a/4, dx = m/2^e), so that both
            // sides see the same abscissae and only the weights' rounding differs.
            let (x0, dx) = (f64::from(quarters) / 4.0, f64::from(mantissa) * 2f64.powi(-exponent));
            let x: Vec<f64> = (0..values.len()).map(|k| x0 + dx * k as f64).collect();
            let v = x[0] + u * (x[x.len() - 1] - x[0]);
            prop_assume!(v < x[x.len() - 1]);
            let got = interpolate_uniform(&values, x0, dx, v);
            let want = interpolate_within(&x, &values, v).unwrap();
            let scale = values.iter().fold(0.0f64, |m, y| m.max(y.abs()));
            prop_assert!((got - want).abs() <= 1e-12 * scale.max(1e-300), "{} vs {}", got, want);
        }

        /// Inside the table the value is the naive segment scan's, lies between the
        /// segment's end values, and a straight line is reproduced.
        #[test]
        fn matches_the_naive_scan_and_reproduces_lines(
            steps in proptest::collection::vec(0.01f64..2.0, 1..12),
            values in proptest::collection::vec(-5.0f64..5.0, 13),
            u in 0.0f64..1.0,
            slope in -3.0f64..3.0,
        ) {
            let mut x = vec![-1.0];
            for s in &steps {
                x.push(x[x.len() - 1] + s);
            }
            let y: Vec<f64> = values[..x.len()].to_vec();
            let v = x[0] + u * (x[x.len() - 1] - x[0]);
            let got = interpolate_within(&x, &y, v).unwrap();
            let want = naive(&x, &y, v).unwrap();
            prop_assert!((got - want).abs() <= 1e-12 * (1.0 + want.abs()));
            let (lo, hi) = y.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &c| (a.min(c), b.max(c)));
            prop_assert!(got >= lo - 1e-12 && got <= hi + 1e-12);
            let line: Vec<f64> = x.iter().map(|xi| 0.5 + slope * xi).collect();
            let on = interpolate_within(&x, &line, v).unwrap();
            prop_assert!((on - (0.5 + slope * v)).abs() < 1e-9);
        }
    }
}
