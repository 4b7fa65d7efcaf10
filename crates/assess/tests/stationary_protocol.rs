//! The stationary protocol on the C11-class polynomial ship with p2's Table 1 filter (its
//! gain scaled with H1/3): where the ship rolls it meets its target with a stationary
//! verdict; far below the threshold the roll decays to upright; a budget too small for the
//! target gives a "not stationary" verdict with its numbers; bad options are named; the
//! declustered rates and intervals reach `assess`'s result.

use pararoll_assess::{
    AssessError, Assessment, MIN_PATHS, RollEnsemble, RollEnsembleParams, Stationarity,
    StationaryOptions, TimeScales, burn_in_s, kurtosis_interval, run_stationary,
};
use pararoll_ship::RollModel;

mod common;

use common::{c11_polynomial_ship as ship, damping_only, table1_filter as filter};

/// The assessment of `text` (a ship given by polynomials: no files).
fn assess(text: &str) -> pararoll_assess::AssessmentResult {
    Assessment::from_toml_str(text)
        .unwrap()
        .run(&pararoll_assess::ResolvedInputs::none(), None)
        .unwrap()
}

fn model() -> RollModel {
    ship().roll_model().unwrap()
}

fn template(paths: usize, duration_s: f64) -> RollEnsemble {
    RollEnsembleParams {
        thresholds_rad: vec![10f64.to_radians(), 20f64.to_radians()],
        ..RollEnsembleParams::p2(paths, duration_s, 7)
    }
    .check()
    .unwrap()
}

#[test]
fn the_burn_in_follows_the_slowest_time_scale() {
    let start = 0.5f64.to_radians().powi(2);
    let only_damping = TimeScales {
        beta1_per_s: 3.64e-3,
        ..TimeScales::default()
    };
    // 2/β1 = 549 s, 5 time constants.
    assert!((burn_in_s(&only_damping, start) - 5.0 * 2.0 / 3.64e-3).abs() < 1e-9);
    // A slowly decaying upright state (below the threshold) sets it: 5/|λ|.
    let decaying = TimeScales {
        upright_growth_rate_per_s: Some(-0.001),
        ..only_damping
    };
    assert!((burn_in_s(&decaying, start) - 5000.0).abs() < 1e-9);
    // A growing upright state: the growth time from the start's variance to the closure's
    // level, ln(E/σ0²)/λ, plus 5 settling time constants.
    let growing = TimeScales {
        upright_growth_rate_per_s: Some(0.002),
        steady_growth_rate_per_s: Some(-0.004),
        steady_e_x1_sq_rad2: Some(0.03),
        ..only_damping
    };
    let expected = (0.03 / start).ln() / 0.002 + 5.0 / 0.004;
    assert!(
        (burn_in_s(&growing, start) - expected).abs() < 1e-9,
        "{expected}"
    );
    // Near the threshold the cap.
    let stalled = TimeScales {
        upright_growth_rate_per_s: Some(-1e-6),
        ..only_damping
    };
    assert_eq!(burn_in_s(&stalled, start), 14_400.0);
}

#[test]
fn where_the_ship_rolls_the_target_is_met_and_the_halves_agree() {
    let options = StationaryOptions {
        target_half_width: 0.2,
        ..StationaryOptions::default()
    };
    let rolling = || {
        run_stationary(
            &template(MIN_PATHS, 1800.0),
            &model(),
            &filter(5.0),
            &TimeScales {
                beta1_per_s: 3.64e-3,
                upright_growth_rate_per_s: Some(0.028),
                steady_growth_rate_per_s: Some(-0.005),
                steady_e_x1_sq_rad2: Some(0.029),
            },
            &options,
            None,
        )
        .unwrap()
    };
    let run = rolling();
    assert_eq!(run.verdict, Stationarity::Stationary, "{:?}", run.e_x1_sq);
    assert!((run.burn_in_s - 5.0 * 2.0 / 3.64e-3).abs() < 1e-9);
    let m = run.e_x1_sq.unwrap();
    assert!(m.relative_half_width() <= 0.2, "{m:?}");
    // The level of the Monte Carlo on this model (docs/assess.md): 0.02–0.05 rad².
    assert!(m.estimate > 0.02 && m.estimate < 0.05, "{m:?}");
    assert_eq!(m.units, run.ensemble.paths.len());
    assert!(run.ensemble.paths.len().is_power_of_two() && run.ensemble.paths.len() >= MIN_PATHS);
    let k = kurtosis_interval(&run.ensemble).unwrap();
    assert!(
        k.half_width > 0.0 && k.estimate > 1.5 && k.estimate < 6.0,
        "{k:?}"
    );
    // A function of the seed: the same run again is the same bits.
    assert_eq!(rolling(), run);
}

#[test]
fn far_below_the_threshold_the_roll_decays_to_upright() {
    let run = run_stationary(
        &template(MIN_PATHS, 600.0),
        &model(),
        &filter(0.5),
        &damping_only(),
        &StationaryOptions::default(),
        None,
    )
    .unwrap();
    assert_eq!(run.verdict, Stationarity::Upright);
    assert!(run.e_x1_sq.unwrap().estimate < 1e-2 * 0.5f64.to_radians().powi(2));
}

#[test]
fn a_budget_too_small_for_the_target_is_not_stationary_with_its_numbers() {
    let options = StationaryOptions {
        target_half_width: 0.01,
        max_path_steps: 8.0 * (549.45 * 5.0 + 600.0) / 0.001 * 1.5,
        ..StationaryOptions::default()
    };
    let run = run_stationary(
        &template(MIN_PATHS, 600.0),
        &model(),
        &filter(5.0),
        &damping_only(),
        &options,
        None,
    )
    .unwrap();
    match &run.verdict {
        Stationarity::NotStationary { reason } => {
            assert!(
                reason.contains("target 1 %") && reason.contains("budget"),
                "{reason}"
            );
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(run.ensemble.paths.len(), MIN_PATHS);
}

#[test]
fn bad_options_are_named() {
    let name = |o: StationaryOptions| match run_stationary(
        &template(MIN_PATHS, 60.0),
        &model(),
        &filter(5.0),
        &damping_only(),
        &o,
        None,
    ) {
        Err(AssessError::OutOfRange { name, .. }) => name,
        other => panic!("{other:?}"),
    };
    let d = StationaryOptions::default();
    for t in [0.0, 1.0, f64::NAN] {
        assert_eq!(
            name(StationaryOptions {
                target_half_width: t,
                ..d
            }),
            "target_half_width"
        );
    }
    assert_eq!(
        name(StationaryOptions {
            max_path_steps: -1.0,
            ..d
        }),
        "max_path_steps"
    );
    assert_eq!(
        name(StationaryOptions {
            burn_in_s: Some(-1.0),
            ..d
        }),
        "burn_in_s"
    );
}

const SHIP_TOML: &str = "[ship]\nlpp_m = 262.0\ngm_m = 1.965\ngamma = [1.0, 0.961, -1.625, 0.367, 0.0202]\nrho = [0.610, 0.031, -0.0030, -0.00013]\nroll_period_s = 25.1\nbeta1 = 3.64e-3\nbeta3 = 4.25\n\n[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\nt01 = 9.99\n\n";

#[test]
fn the_spec_refuses_bad_protocol_fields_by_name() {
    for (analysis, named) in [
        ("protocol = \"p3\"", "protocol"),
        ("target_half_width = 1.5", "analysis.target_half_width"),
        ("target_half_width = 0.0", "analysis.target_half_width"),
        ("max_path_steps = -5.0", "analysis.max_path_steps"),
        ("burn_in_s = -1.0", "analysis.burn_in_s"),
        ("start_spread_deg = 0.0", "analysis.start_spread_deg"),
    ] {
        let text = format!("{SHIP_TOML}[analysis]\n{analysis}\n");
        let e = Assessment::from_toml_str(&text).unwrap_err().to_string();
        assert!(e.contains(named), "{analysis}: {e}");
    }
}

/// Through `assess`: the stationary protocol by default, with its verdict, burn-in and
/// intervals; declustered clusters no more than the raw entries, the extremal index between
/// 0 and 1, the over-dispersed interval around the cluster rate, and the risk from it.
#[test]
fn assess_reports_the_protocol_and_the_declustered_rates() {
    let text = format!(
        "{SHIP_TOML}[analysis]\nrealisations = 8\nduration_s = 1800.0\nclosure = 2\nthresholds_deg = [5.0, 10.0]\ntarget_half_width = 0.5\nseed = 3\n"
    );
    let r = assess(&text);
    let s = &r.sea_states[0];
    let mc = &s.monte_carlo;
    assert_eq!(mc.protocol, pararoll_assess::Protocol::Stationary);
    assert!(mc.burn_in_s > 2000.0, "{mc:?}");
    assert_eq!(mc.stationarity, Some(Stationarity::Stationary), "{mc:?}");
    let [lo, hi] = mc.e_x1_sq_95.unwrap();
    assert!(lo < mc.e_x1_sq_rad2 && mc.e_x1_sq_rad2 < hi);
    for t in &s.thresholds {
        assert!(t.clusters <= t.mc_entries, "{t:?}");
        if let Some(theta) = t.extremal_index {
            assert!(theta > 0.0 && theta <= 1.0, "{t:?}");
        }
        assert!(
            t.rate_95[0] <= t.rate_per_h && t.rate_per_h <= t.rate_95[1],
            "{t:?}"
        );
        assert!(t.dispersion >= 1.0);
        let hours = mc.realisations as f64 * mc.duration_s / 3600.0;
        assert!((t.rate_per_h - t.clusters as f64 / hours).abs() < 1e-12);
        assert!((t.entry_rate_per_h - t.mc_entries as f64 / hours).abs() < 1e-12);
    }
    // At 5° this ship rolls in bursts: fewer clusters than entries.
    assert!(s.thresholds[0].clusters < s.thresholds[0].mc_entries);
    // p2's protocol, explicitly: from 5°, no burn-in, no verdict.
    let p2 = assess(&text.replace("seed = 3", "seed = 3\nprotocol = \"p2\""));
    let m2 = &p2.sea_states[0].monte_carlo;
    assert_eq!((m2.burn_in_s, m2.realisations), (0.0, 8));
    assert!(m2.stationarity.is_none());
}

/// One path under p2's protocol is a result, not an error: no spread between paths to give
/// an interval of E[X1²] or a dispersion, so those are absent or Poisson.
#[test]
fn a_single_path_under_p2s_protocol_is_a_result() {
    let text = format!(
        "{SHIP_TOML}[analysis]\nprotocol = \"p2\"\nrealisations = 1\nduration_s = 60.0\nclosure = 2\nthresholds_deg = [5.0]\n"
    );
    let r = assess(&text);
    let s = &r.sea_states[0];
    assert_eq!(s.monte_carlo.realisations, 1);
    assert!(s.monte_carlo.e_x1_sq_95.is_none());
    assert_eq!(s.thresholds[0].dispersion, 1.0);
}

/// A budget that pays for fewer first paths than asked runs as many as it can pay for (at
/// least 8), instead of failing the sea state; below 8 it is a typed error.
#[test]
fn the_first_paths_shrink_to_the_budget() {
    let steps_per_path = (5.0 * 2.0 / 3.64e-3 + 300.0) / 0.001;
    let options = StationaryOptions {
        target_half_width: 0.99,
        max_path_steps: 12.5 * steps_per_path,
        ..StationaryOptions::default()
    };
    let run = run_stationary(
        &template(40, 300.0),
        &model(),
        &filter(5.0),
        &damping_only(),
        &options,
        None,
    )
    .unwrap();
    assert_eq!(run.ensemble.paths.len(), 12);
    let too_small = StationaryOptions {
        max_path_steps: 7.5 * steps_per_path,
        ..options
    };
    assert!(matches!(
        run_stationary(
            &template(40, 300.0),
            &model(),
            &filter(5.0),
            &damping_only(),
            &too_small,
            None
        ),
        Err(AssessError::TooMuchWork { .. })
    ));
}
