//! `cargo xtask bench --python`: the overhead of the Python bindings, the same call timed in
//! Rust here and through `pararoll` in Python (benches/peers/binding_overhead.py), with the
//! same inputs: the filter fit to p2's effective wave, the GM-in-waves curve of the C11-class
//! hull over 27 crest positions, and the closure steady state of order 3 from the consistent
//! start.

use pararoll_assess::{RollShip, RollShipParams};
use pararoll_closure::SteadyStateOptions;
use pararoll_filter::{FitOptions, fit_filter};
use pararoll_hull::{DtcParticulars, HullMesh, RegularWave};
use pararoll_numeric::SEA_WATER_DENSITY_KG_M3;
use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, Ittc};

use crate::best_of::best_of;

/// The ship of the closure case (p2's damping, the polynomial example's γ and ρ).
fn ship() -> anyhow::Result<RollShip> {
    Ok(RollShipParams {
        lpp_m: 262.0,
        gm_m: 1.965,
        roll_period_s: 25.1,
        beta1_per_s: 3.64e-3,
        beta3_s_per_rad2: 4.25,
        gamma: [0.922, 2.717, -4.768, 2.326, -0.390],
        rho: vec![0.507, 0.037, -0.0095, -0.0031],
    }
    .check()?)
}

/// (case name for the Python script, what it is, seconds in Rust: best of 5).
pub fn rust_cases() -> anyhow::Result<Vec<(&'static str, &'static str, f64)>> {
    let pi = std::f64::consts::PI;
    let seen = EncounterSpectrum::new(
        GrimEffectiveWave::new(Ittc::new(5.0, 9.99)?, 262.0, pi)?,
        0.0,
        pi,
    )?;
    let fit = best_of(5, || {
        fit_filter(&seen, FitOptions::new(6)).map(|f| f.objective)
    });
    let filter = fit_filter(&seen, FitOptions::new(6))?.filter;

    let bytes = std::fs::read(crate::project_root().join("data/dtc/DTC-scaled.stl.gz"))?;
    let dtc = DtcParticulars::PUBLISHED;
    let mesh = HullMesh::from_stl_bytes(&bytes, &dtc.mesh_options())?;
    let hull = pararoll_hull::LoadedHull::with_gm(
        mesh,
        dtc.perpendiculars(),
        dtc.draught_m,
        1.965,
        SEA_WATER_DENSITY_KG_M3,
    )?;
    let crests: Vec<f64> = (0..27).map(|i| dtc.lpp_m * f64::from(i) / 26.0).collect();
    let gm = best_of(5, || {
        crests
            .iter()
            .map(|&crest_x_m| {
                hull.gm_m(Some(&RegularWave {
                    length_m: dtc.lpp_m,
                    height_m: 4.0,
                    crest_x_m,
                }))
            })
            .collect::<Result<Vec<f64>, _>>()
    });

    let coefficients = ship()?.roll_filter_coefficients(&filter)?;
    let closure = best_of(5, || {
        coefficients.consistent_steady_state(
            3,
            5f64.to_radians().powi(2),
            &SteadyStateOptions::default(),
        )
    });
    Ok(vec![
        ("fit", "filter fit, p2's effective wave", fit),
        ("gm", "GM in waves, DTC mesh, 27 crests", gm),
        ("closure", "closure K = 3 steady state", closure),
    ])
}
