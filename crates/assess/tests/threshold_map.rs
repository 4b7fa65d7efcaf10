//! The threshold map on the shared roll system (the DTC's lines at the C11's dimensions).

use pararoll_assess::{RollShip, RollShipParams, ThresholdMapSpec, threshold_map};

/// The shipped examples/moments_roll_c11_class.toml, as the roll model sees the ship.
fn ship() -> RollShip {
    #[derive(serde::Deserialize)]
    struct File {
        roll_filter: pararoll_ship::RollFilterCoefficients,
    }
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/moments_roll_c11_class.toml"
    );
    let c = toml::from_str::<File>(&std::fs::read_to_string(path).unwrap())
        .unwrap()
        .roll_filter;
    RollShipParams {
        lpp_m: 262.0,
        gm_m: c.gm_m,
        roll_period_s: std::f64::consts::TAU / c.omega0,
        beta1_per_s: c.beta1,
        beta3_s_per_rad2: c.beta3,
        gamma: c.gamma,
        rho: c.rho.clone(),
    }
    .check()
    .unwrap()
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

#[test]
fn a_failed_cell_is_a_diagnosed_blank_and_the_map_stands() {
    // At T01 = 0.3 s the waves are a few centimetres long: Grim's effective wave over a
    // 262 m hull has no variance left, so that cell has no filter; the 10 s cell is unharmed.
    let spec = ThresholdMapSpec {
        closure_order: 2,
        ..ThresholdMapSpec::new(ship(), vec![0.3, 10.0], vec![0.0])
    };
    let cells = threshold_map(&spec, None).unwrap();
    assert_eq!(cells.len(), 2);
    assert!(cells[0].hs_threshold_m.is_none());
    let why = cells[0]
        .failure
        .as_deref()
        .expect("the short-wave cell fails");
    assert!(!why.is_empty());
    assert!(cells[1].failure.is_none(), "{:?}", cells[1].failure);
    assert!(cells[1].hs_threshold_m.is_some());
}

#[test]
fn an_oversize_map_is_refused_before_any_work() {
    let spec = ThresholdMapSpec {
        closure_order: 4,
        ..ThresholdMapSpec::new(
            ship(),
            (0..60).map(|i| 5.0 + 0.2 * i as f64).collect(),
            vec![0.0, 0.05, 0.1, 0.15, 0.2],
        )
    };
    // 300 cells at about 8.5 s each: refused with the estimate and the limit.
    let e = threshold_map(&spec, None).unwrap_err().to_string();
    assert!(e.contains("2.550e3") && e.contains("1.800e3"), "{e}");
}
