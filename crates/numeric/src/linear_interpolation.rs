//! Linear interpolation in a table: the one interpolator of the workspace (restoring and GM
//! tables, tabulated spectra, transforms, hull offsets).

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

    proptest! {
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
