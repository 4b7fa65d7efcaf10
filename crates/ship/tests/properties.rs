//! Energy conservation, Floquet theory, charts against characteristic values, thresholds.

use std::ops::ControlFlow;

use pararoll_integrate::rk4_integrate;
use pararoll_ship::{
    DampedMathieu, GmVariation, MathieuFamily, ParametricPendulum, Restoring, RollModel,
    RollOutcome, SpringDoublePendulumParams, SpringPendulumParams, floquet_threshold,
    mathieu_characteristic, one_dof_threshold, run_to_outcome,
};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn undamped_pendulum_conserves_energy(omega0 in 0.2f64..1.0, phi0 in 0.05f64..1.2) {
        let p = ParametricPendulum::new(0.0, omega0, 0.0, 1.0).unwrap();
        let x0 = [phi0, 0.0];
        let e0 = p.energy(&x0);
        let mut worst: f64 = 0.0;
        rk4_integrate(&p, 0.0, x0, 0.01, 20_000, |_, x| {
            worst = worst.max((p.energy(x) / e0 - 1.0).abs());
            ControlFlow::Continue(())
        }).unwrap();
        prop_assert!(worst < 1e-8, "energy drift {worst}");
    }

    /// The Lagrangian energy of p1 eqs 1.9–1.10 is conserved by eq 1.12 without damping.
    #[test]
    fn spring_double_pendulum_conserves_energy(
        z0 in -0.5f64..0.5, phi1 in -0.6f64..0.6, phi2 in -0.3f64..0.3, l1 in 2.0f64..20.0, l2 in 2.0f64..40.0,
    ) {
        let sdp = SpringDoublePendulumParams {
            mass_kg: 1000.0,
            stiffness_n_m: 4000.0,
            heave_damping: 0.0,
            pendulum_mass_kg: [50.0, 200.0],
            length_m: [l1, l2],
            pendulum_damping: [0.0, 0.0],
        }.check().unwrap();
        let x0 = [z0, 0.0, phi1, 0.0, phi2, 0.1];
        let e0 = sdp.energies(&x0)[3];
        let mut worst: f64 = 0.0;
        rk4_integrate(&sdp, 0.0, x0, 0.005, 20_000, |_, x| {
            worst = worst.max((sdp.energies(x)[3] / e0 - 1.0).abs());
            ControlFlow::Continue(())
        }).unwrap();
        prop_assert!(worst < 1e-7, "energy drift {worst}");
    }

    #[test]
    fn undamped_floquet_multipliers_have_product_one(c in 0.2f64..3.0, d in -1.0f64..1.0, omega in 0.3f64..4.0) {
        let p = DampedMathieu::new(0.0, c, d, omega).unwrap().floquet_multipliers().product();
        prop_assert!((p.re - 1.0).abs() < 1e-8 && p.im.abs() < 1e-8, "{p}");
    }

    /// On a transition curve a = a_n(q) or b_n(q) the monodromy trace is ±2.
    #[test]
    fn chart_transition_curves_are_the_characteristic_values(q in 0.1f64..6.0, n in 0usize..4, odd in proptest::bool::ANY) {
        let (family, n) = if odd { (MathieuFamily::Odd, n + 1) } else { (MathieuFamily::Even, n) };
        let a = mathieu_characteristic(family, n, q).unwrap();
        let m = DampedMathieu::new(0.0, a, -2.0 * q, 2.0).unwrap().monodromy(2000);
        prop_assert!((m.trace().abs() - 2.0).abs() < 1e-6, "trace {} at a = {a}", m.trace());
    }

    /// At ω = 2ω0 the Floquet boundary approaches the 1-DOF threshold 4μ/ω0 for light damping.
    #[test]
    fn one_dof_threshold_matches_floquet_at_twice_the_natural_frequency(mu in 0.002f64..0.02) {
        let f = floquet_threshold(2.0, mu, 1.0).unwrap().unwrap();
        let t = one_dof_threshold(mu);
        prop_assert!((f / t - 1.0).abs() < 0.05, "Floquet {f}, 1-DOF {t}");
    }
}

/// Checks the coupled drift against the fitted filter's own state space (needs the `filter`
/// feature, on in any workspace build).
#[cfg(feature = "filter")]
#[test]
fn roll_filter_sde_drift_is_the_roll_and_the_filter() {
    use pararoll_integrate::SdeSystem;
    use pararoll_ship::RollFilterSde;
    let filter = pararoll_filter::LinearFilter::new(
        vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140],
        0.0459,
    )
    .unwrap();
    let model = RollModel::new(
        3.64e-3,
        4.25,
        2.0 * std::f64::consts::PI / 25.1,
        1.965,
        Restoring::OddPolynomial([1.0, -0.2, 0.0, 0.0, 0.0]),
        GmVariation::Polynomial(vec![0.3, 0.05]),
    )
    .unwrap();
    let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&model, &filter).unwrap();
    let x = [0.1, -0.02, 0.5, 0.1, -0.2, 0.05, 0.01, -0.003];
    let a = sde.drift(0.0, &x);
    assert_eq!(a[0], x[1]);
    assert!((a[1] - model.acceleration(x[0], x[1], x[2])).abs() < 1e-15);
    let (am, _) = filter.state_space();
    for i in 0..6 {
        let expected: f64 = (0..6).map(|j| am[(i, j)] * x[2 + j]).sum();
        assert!((a[2 + i] - expected).abs() < 1e-15);
    }
    let b = sde.diffusion_times(0.0, &x, &[1.0]);
    assert!((b[4] - 0.0459 * std::f64::consts::PI.sqrt()).abs() < 1e-15);
    assert!(RollFilterSde::<'_, 6>::new(&model, &filter).is_err());
}

#[test]
fn capsize_and_threshold_are_diagnosed_outcomes() {
    // GZ/GM = φ − φ³: vanishes at 1 rad.
    let model = RollModel::new(
        0.0,
        0.0,
        0.5,
        2.0,
        Restoring::OddPolynomial([1.0, -1.0, 0.0, 0.0, 0.0]),
        GmVariation::Polynomial(vec![]),
    )
    .unwrap();
    assert!((model.vanishing_angle_rad().unwrap() - 1.0).abs() < 1e-9);
    let roll = pararoll_ship::DrivenRoll {
        model: &model,
        excitation: |_t: f64| 0.0,
    };
    // Energy above the barrier: capsizes.
    let out = run_to_outcome(
        &roll,
        [0.0, 0.5],
        0.01,
        100.0,
        10.0,
        model.vanishing_angle_rad(),
    )
    .unwrap();
    assert!(matches!(out, RollOutcome::Capsized { .. }), "{out:?}");
    let out = run_to_outcome(
        &roll,
        [0.2, 0.0],
        0.01,
        100.0,
        0.15,
        model.vanishing_angle_rad(),
    )
    .unwrap();
    assert!(matches!(out, RollOutcome::ExceededThreshold { .. }));
    let out = run_to_outcome(
        &roll,
        [0.1, 0.0],
        0.01,
        50.0,
        0.5,
        model.vanishing_angle_rad(),
    )
    .unwrap();
    assert!(
        matches!(out, RollOutcome::Survived { max_roll_rad } if (max_roll_rad - 0.1).abs() < 1e-3)
    );
}

#[test]
fn spring_pendulum_threshold_has_its_closed_form_at_eta_two() {
    // With q² = 1 (k = (M + m) g/l) and κ = 0, η = 2: A = −4/3, B = 0, so a_lin = 1.5 κ0.
    let sp = SpringPendulumParams {
        mass_m_kg: 1.0,
        pendulum_mass_kg: 1.0,
        length_m: 1.0,
        stiffness_n_m: 2.0 * 9.81,
        heave_damping: 0.0,
        roll_damping: 0.1,
        amplitude_m: 0.01,
        omega: 2.0,
    }
    .check()
    .unwrap();
    let lin = sp.linearised();
    assert!((lin.q2 - 1.0).abs() < 1e-12);
    assert!((lin.threshold_a_lin(2.0) - 1.5 * lin.kappa0).abs() < 1e-12);
    assert!(
        SpringPendulumParams {
            length_m: 0.0,
            ..*sp.params()
        }
        .check()
        .is_err()
    );
}
