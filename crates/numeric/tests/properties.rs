//! Properties of the quadrature against closed forms.

use pararoll_numeric::{integrate, integrate_with_breakpoints, integrate_with_tolerance};
use proptest::prelude::*;

proptest! {
    /// A cubic over [a, b] is integrated exactly (to rounding) by one Kronrod panel.
    #[test]
    fn cubics_match_their_antiderivative(
        c in proptest::array::uniform4(-10.0f64..10.0),
        a in -5.0f64..5.0,
        len in 0.01f64..10.0,
    ) {
        let b = a + len;
        let p = |x: f64| c[0] + x * (c[1] + x * (c[2] + x * c[3]));
        let anti = |x: f64| x * (c[0] + x * (c[1] / 2.0 + x * (c[2] / 3.0 + x * c[3] / 4.0)));
        let exact = anti(b) - anti(a);
        let i = integrate_with_tolerance(p, a, b, &[], 1e-12, 1e-12).unwrap();
        let scale = c.iter().map(|v| v.abs()).sum::<f64>() * (a.abs() + b.abs() + 1.0).powi(4);
        prop_assert!((i.value - exact).abs() <= 1e-12 * scale, "{} vs {}", i.value, exact);
    }

    /// ∫₀^∞ λ e^{−λx} dx = 1 on the semi-infinite map, for rates over six decades.
    #[test]
    fn exponential_densities_integrate_to_one(log_rate in -3.0f64..3.0) {
        let rate = 10f64.powf(log_rate);
        let i = integrate(|x| rate * (-rate * x).exp(), 0.0, f64::INFINITY, 1e-11).unwrap();
        prop_assert!((i.value - 1.0).abs() < 1e-9, "{}", i.value);
    }

    /// Breakpoints placed anywhere do not change the integral of a smooth function.
    #[test]
    fn breakpoints_do_not_change_a_smooth_integral(
        cuts in proptest::collection::vec(0.0f64..3.0, 0..5),
    ) {
        let f = |x: f64| (2.0 * x).sin() + x.cos();
        let exact = (1.0 - (6.0f64).cos()) / 2.0 + 3.0f64.sin();
        let i = integrate_with_breakpoints(f, 0.0, 3.0, &cuts, 1e-12).unwrap();
        prop_assert!((i.value - exact).abs() < 1e-10, "{} vs {}", i.value, exact);
    }

    /// Bad intervals and tolerances are errors that name what is wrong, never NaN.
    #[test]
    fn bad_requests_are_typed_errors(lower in -5.0f64..5.0, rel_tol in 1.0f64..10.0) {
        let e = integrate(|x| x, lower, lower - 1.0, 1e-10).unwrap_err();
        prop_assert!(e.to_string().contains("interval"), "{}", e);
        let e = integrate(|x| x, 0.0, 1.0, rel_tol).unwrap_err();
        prop_assert!(e.to_string().contains("rel_tol"), "{}", e);
    }
}
