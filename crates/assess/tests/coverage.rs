//! Coverage of the stationary protocol's intervals (docs/assess.md, "Protocols"): on the
//! C11-class polynomial ship rolling parametrically in p2's sea (p2's Table 1 filter), the
//! truth of E[X1²] and of the cluster rate beyond 10° comes from a long run (256 paths of
//! 1 h); over 200 independent short runs (8 paths of 30 min each, their own seeds) the 95 %
//! intervals must cover it at least 92 % of the time. About a minute on 2 cores, so ignored
//! in the test command; run it with
//!
//! ```text
//! cargo test --profile test -p pararoll-assess --test coverage -- --ignored --nocapture
//! ```

use pararoll_assess::{
    INTERVAL_CONFIDENCE, RollEnsembleParams, StationaryOptions, e_x1_sq_interval, run_stationary,
};
use pararoll_risk::{PathCountRate, RateEstimate};

mod common;

use common::{c11_polynomial_ship as ship, damping_only};

/// p2's Table 1 filter at its 5 m.
fn filter() -> pararoll_filter::LinearFilter {
    common::table1_filter(5.0)
}

/// E[X1²] (rad²), the cluster rate beyond 10° and the raw entry rate with its naive Poisson
/// interval (1/h), each with its interval, from
/// `paths` paths of `duration_s` under the stationary protocol (no adaptation: the target is
/// loose enough to stop at the first paths).
fn run(paths: usize, duration_s: f64, seed: u64) -> [[f64; 3]; 3] {
    let model = ship().roll_model().unwrap();
    let template = RollEnsembleParams {
        thresholds_rad: vec![10f64.to_radians()],
        ..RollEnsembleParams::p2(paths, duration_s, seed)
    }
    .check()
    .unwrap();
    let options = StationaryOptions {
        target_half_width: 0.99,
        max_path_steps: 1e12,
        ..StationaryOptions::default()
    };
    let r = run_stationary(
        &template,
        &model,
        &filter(),
        &damping_only(),
        &options,
        None,
    )
    .unwrap();
    assert_eq!(r.ensemble.paths.len(), paths);
    let m = e_x1_sq_interval(&r.ensemble).unwrap();
    let counts: Vec<usize> = r.ensemble.paths.iter().map(|p| p.clusters[0]).collect();
    let rate =
        PathCountRate::from_path_counts(&counts, duration_s / 3600.0, INTERVAL_CONFIDENCE).unwrap();
    let entries = r.ensemble.entries(0);
    let naive = RateEstimate::from_counts(
        entries,
        paths as f64 * duration_s / 3600.0,
        INTERVAL_CONFIDENCE,
    )
    .unwrap();
    [
        [m.estimate, m.bounds()[0], m.bounds()[1]],
        [rate.rate_per_h, rate.lower_per_h, rate.upper_per_h],
        [naive.rate_per_h, naive.lower_per_h, naive.upper_per_h],
    ]
}

#[test]
#[ignore]
fn the_95_percent_intervals_cover_the_long_run_truth() {
    let [truth_e2, truth_rate, truth_entries] = run(256, 3600.0, 1);
    println!(
        "truth: E[X1²] = {:.5e} ({:.5e} to {:.5e}) rad², cluster rate beyond 10° = {:.4} ({:.4} to {:.4}) 1/h",
        truth_e2[0], truth_e2[1], truth_e2[2], truth_rate[0], truth_rate[1], truth_rate[2]
    );
    let runs = 200;
    let (mut e2_in, mut rate_in, mut naive_in) = (0, 0, 0);
    let covers = |i: &[f64; 3], truth: f64| usize::from(i[1] <= truth && truth <= i[2]);
    for k in 0..runs {
        let [e2, rate, naive] = run(8, 1800.0, 1000 + k as u64);
        e2_in += covers(&e2, truth_e2[0]);
        rate_in += covers(&rate, truth_rate[0]);
        naive_in += covers(&naive, truth_entries[0]);
    }
    let (e2_cover, rate_cover) = (e2_in as f64 / runs as f64, rate_in as f64 / runs as f64);
    println!(
        "coverage over {runs} runs of 8 paths × 30 min: E[X1²] {e2_cover:.3}, cluster rate {rate_cover:.3}; raw entries (rate {:.3} 1/h) with the Poisson interval that treats them as independent: {:.3}",
        truth_entries[0],
        naive_in as f64 / runs as f64
    );
    assert!(e2_cover >= 0.92, "E[X1²] coverage {e2_cover}");
    assert!(rate_cover >= 0.92, "cluster-rate coverage {rate_cover}");
}
