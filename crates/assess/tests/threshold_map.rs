//! The threshold map on the shared roll system (the DTC's lines at the C11's dimensions).

use pararoll_assess::{RollShip, ThresholdMapSpec, threshold_map};

/// The shipped examples/moments_roll_dtc_c11dims.toml, as the roll model sees the ship.
fn ship() -> RollShip {
    #[derive(serde::Deserialize)]
    struct File {
        roll_filter: pararoll_closure::RollFilterCoefficients,
    }
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/moments_roll_dtc_c11dims.toml"
    );
    let c = toml::from_str::<File>(&std::fs::read_to_string(path).unwrap())
        .unwrap()
        .roll_filter;
    RollShip {
        lpp_m: 262.0,
        gm_m: c.gm_m,
        roll_period_s: std::f64::consts::TAU / c.omega0,
        beta1_per_s: c.beta1,
        beta3_s_per_rad2: c.beta3,
        gamma: c.gamma,
        rho: c.rho,
    }
}

/// The threshold is lowest where the effective wave has its energy at twice the roll
/// frequency (2ω0 = 0.50 rad/s, ITTC T01 near 10 s in head seas at rest) and rises away from
/// it: the resonance is not ruled out by the construction.
#[test]
fn threshold_is_lowest_near_the_two_to_one_resonance() {
    let spec = ThresholdMapSpec {
        closure_order: 2,
        ..ThresholdMapSpec::new(ship(), vec![5.0, 10.0, 16.0], vec![0.0])
    };
    let cells = threshold_map(&spec, None).unwrap();
    let hs: Vec<f64> = cells
        .iter()
        .map(|c| c.hs_threshold_m.unwrap_or(f64::INFINITY))
        .collect();
    assert!(hs[1] < hs[0] && hs[1] < hs[2], "{hs:?}");
    assert!(hs[1] > 0.5 && hs[1] < 6.0, "{hs:?}");
}

#[test]
fn bad_grids_are_named() {
    let spec = ThresholdMapSpec::new(ship(), vec![], vec![0.0]);
    assert!(
        threshold_map(&spec, None)
            .unwrap_err()
            .to_string()
            .contains("t01_s")
    );
    let spec = ThresholdMapSpec::new(ship(), vec![10.0], vec![0.9]);
    assert!(
        threshold_map(&spec, None)
            .unwrap_err()
            .to_string()
            .contains("froude")
    );
    let spec = ThresholdMapSpec {
        closure_order: 6,
        ..ThresholdMapSpec::new(ship(), vec![10.0], vec![0.0])
    };
    assert!(
        threshold_map(&spec, None)
            .unwrap_err()
            .to_string()
            .contains("closure_order")
    );
}
