//! Fixtures shared by the assess integration tests: the C11-class polynomial ship (the
//! coefficients pararoll fits to the C11-class hull, examples/assess_scatter_polynomials.toml)
//! and p2's Table 1 filter.

use pararoll_assess::{RollShip, RollShipParams, TimeScales};
use pararoll_filter::LinearFilter;

/// The C11-class polynomial ship: 262 m, GM 1.965 m, T = 25.1 s, p2's damping at Fn = 0.
pub fn c11_polynomial_ship() -> RollShip {
    RollShipParams {
        lpp_m: 262.0,
        gm_m: 1.965,
        roll_period_s: 25.1,
        beta1_per_s: 3.64e-3,
        beta3_s_per_rad2: 4.25,
        gamma: [1.0, 0.961, -1.625, 0.367, 0.0202],
        rho: vec![0.610, 0.031, -0.0030, -0.00013],
    }
    .check()
    .unwrap()
}

/// p2's Table 1 filter at H1/3 = `hs_m` (the gain goes as H1/3; p2's is for 5 m).
pub fn table1_filter(hs_m: f64) -> LinearFilter {
    LinearFilter::new(
        vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140],
        0.0459 * hs_m / 5.0,
    )
    .unwrap()
}

/// The time scales of the ship's roll damping alone (β1 = p2's 3.64e-3 1/s): no closure
/// growth rates, so the burn-in is 5 × 2/β1.
pub fn damping_only() -> TimeScales {
    TimeScales {
        beta1_per_s: 3.64e-3,
        ..TimeScales::default()
    }
}
