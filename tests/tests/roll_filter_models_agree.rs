//! p2 eq 20 is defined once (`RollModel::acceleration_in`, `RollFilterSde::drift_in`) and
//! evaluated two ways: as a path model (`pararoll_ship::RollFilterSde`, for Monte Carlo) and
//! as a polynomial SDE (`pararoll_ship::RollFilterCoefficients`, for the moment equations).
//! Their drifts and diffusions must be the same function of the state; this holds the two
//! evaluations (and the coefficients' route into them) to each other.

use nalgebra::DMatrix;
use pararoll_filter::LinearFilter;
use pararoll_integrate::SdeSystem;
use pararoll_ship::RollFilterCoefficients;
use pararoll_ship::{GmVariation, Restoring, RollFilterSde, RollModel};
use proptest::prelude::*;

fn coefficients() -> RollFilterCoefficients {
    #[derive(serde::Deserialize)]
    struct File {
        roll_filter: RollFilterCoefficients,
    }
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/moments_roll_c11_class.toml"
    );
    toml::from_str::<File>(&std::fs::read_to_string(path).unwrap())
        .unwrap()
        .roll_filter
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// At random states within physical ranges (roll to ±60°, rates to ±0.5 rad/s, filter
    /// states to ±3 m), the two drifts agree to rounding, and so do the diffusion columns.
    #[test]
    fn ship_and_closure_drifts_agree(
        phi in -1.0f64..1.0,
        rate in -0.5f64..0.5,
        filter in proptest::collection::vec(-3.0f64..3.0, 6),
    ) {
        let c = coefficients();
        let model = RollModel::new(
            c.beta1,
            c.beta3,
            c.omega0,
            c.gm_m,
            Restoring::OddPolynomial(c.gamma),
            GmVariation::Polynomial(c.rho.clone()),
        ).unwrap();
        let lf = LinearFilter::new(c.alpha.clone(), c.k).unwrap();
        let ship: RollFilterSde<'_, 8> = RollFilterSde::new(&model, &lf).unwrap();
        let poly = c.sde();
        let x = RollFilterSde::<8>::state(phi, rate, &filter);
        let a = ship.drift(0.0, &x);
        for (i, p) in poly.drift().iter().enumerate() {
            let b = p.evaluate(&x);
            prop_assert!((a[i] - b).abs() <= 1e-12 * (1.0 + a[i].abs()), "state {i}: ship {} closure {b}", a[i]);
        }
        // Diffusion: B Bᵀ of the closure against the ship's b·dW for dW = 1.
        let bw = ship.diffusion_times(0.0, &x, &[1.0]);
        let q = poly.diffusion_covariance();
        let ship_q = DMatrix::from_fn(8, 8, |i, j| bw[i] * bw[j]);
        for i in 0..8 {
            for j in 0..8 {
                let qij = q[i][j].evaluate(&x);
                prop_assert!((qij - ship_q[(i, j)]).abs() <= 1e-14, "Q[{i}][{j}]: {qij} vs {}", ship_q[(i, j)]);
            }
        }
    }
}
