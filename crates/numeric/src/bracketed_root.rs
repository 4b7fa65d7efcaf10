//! A root of a continuous scalar function inside a bracket, by the Illinois variant of
//! regula falsi (superlinear, and never leaves the bracket).

/// A root of `f` in [`low`, `high`], where f(low) and f(high) differ in sign (or one is zero),
/// to within `x_tolerance` in x or an exact zero. Costs about 8–15 evaluations for a smooth
/// function; `None` if 200 do not reach the tolerance.
///
/// Returns `None` when the bracket is not a bracket: f has the same sign at both ends, an end
/// value is NaN, an end is not finite, `low > high`, or `x_tolerance` is not > 0.
///
/// ```
/// use pararoll_numeric::bracketed_root;
/// let r = bracketed_root(|x| x * x - 2.0, 0.0, 2.0, 1e-12).unwrap();
/// assert!((r - 2f64.sqrt()).abs() < 1e-11);
/// assert!(bracketed_root(|x| x * x + 1.0, -1.0, 1.0, 1e-12).is_none());
/// ```
pub fn bracketed_root(
    mut f: impl FnMut(f64) -> f64,
    low: f64,
    high: f64,
    x_tolerance: f64,
) -> Option<f64> {
    if !(low.is_finite() && high.is_finite() && low <= high && x_tolerance > 0.0) {
        return None;
    }
    let (mut a, mut b) = (low, high);
    let (mut fa, mut fb) = (f(a), f(b));
    if fa.is_nan() || fb.is_nan() || fa.signum() * fb.signum() > 0.0 && fa != 0.0 && fb != 0.0 {
        return None;
    }
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    // `side` remembers which end was kept last time, to halve its weight (Illinois).
    let mut side = 0i8;
    for _ in 0..200 {
        let c = if fa != fb {
            (a * fb - b * fa) / (fb - fa)
        } else {
            0.5 * (a + b)
        };
        let c = if c > a && c < b { c } else { 0.5 * (a + b) };
        let fc = f(c);
        if fc == 0.0 || fc.is_nan() {
            return (fc == 0.0).then_some(c);
        }
        if fc.signum() == fb.signum() {
            (b, fb) = (c, fc);
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            (a, fa) = (c, fc);
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
        if b - a <= x_tolerance {
            return Some(if fa.abs() < fb.abs() { a } else { b });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn finds_closed_form_roots() {
        let r = bracketed_root(f64::cos, 0.0, 3.0, 1e-13).unwrap();
        assert!((r - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        // A root at an end is returned as is.
        assert_eq!(bracketed_root(|x| x - 1.0, 1.0, 2.0, 1e-9), Some(1.0));
    }

    #[test]
    fn refuses_what_is_not_a_bracket() {
        assert!(bracketed_root(|x| x, 1.0, 2.0, 1e-9).is_none());
        assert!(bracketed_root(|x| x, 2.0, -1.0, 1e-9).is_none());
        assert!(bracketed_root(|x| x, -1.0, 1.0, 0.0).is_none());
        assert!(bracketed_root(|_| f64::NAN, -1.0, 1.0, 1e-9).is_none());
        assert!(bracketed_root(|x| x, f64::NEG_INFINITY, 1.0, 1e-9).is_none());
    }

    proptest! {
        /// The root of a monotone cubic is found to the tolerance, inside the bracket.
        #[test]
        fn monotone_cubic_roots(root in -5.0f64..5.0, slope in 0.01f64..10.0, tol in 1e-12f64..1e-3) {
            let f = |x: f64| (x - root).powi(3) + slope * (x - root);
            let r = bracketed_root(f, -6.0, 6.0, tol).unwrap();
            prop_assert!((r - root).abs() <= tol.max(1e-10), "{r} vs {root}");
        }
    }
}
