//! The chain's numbers at library level, against oracles the assess crate did not write:
//! - the ship given as a hull (sections) and the same ship given as the polynomials that hull
//!   fits to give the same results to the bit (one roll model, one seeded Monte Carlo);
//! - the filter part of the Monte Carlo, a linear SDE started stationary, keeps the variance
//!   that the filter crate's Lyapunov solution gives.

use pararoll_assess::{Assessment, RollEnsembleParams};
use pararoll_filter::LinearFilter;
use pararoll_ship::{GmVariation, Restoring, RollModel};

fn examples() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn list(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|c| format!("{c:?}")).collect();
    format!("[{}]", items.join(", "))
}

#[test]
fn a_hull_and_the_polynomials_it_fits_give_the_same_bits() {
    // p2's protocol: the routes to the restoring are the point, not the statistics.
    let damping = "roll_period_s = 25.1\nbeta1 = 3.64e-3\nbeta3 = 4.25\n";
    let rest = "[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\nt01 = 9.99\n\n[analysis]\nprotocol = \"p2\"\nrealisations = 3\nduration_s = 120.0\nseed = 11\nthresholds_deg = [5.0]\n";
    let by_offsets = Assessment::from_toml_str(&format!(
        "[ship]\noffsets = \"c11_class_offsets.csv\"\nlpp_m = 262.0\ndraught_m = 11.5\nkg_m = 18.12\n{damping}\n{rest}"
    ))
    .map(|a| run_with_examples(&a))
    .unwrap();
    let ship = &by_offsets.ship;
    assert_eq!(ship.restoring_from, "sections");
    assert!((ship.gm_m - 1.965).abs() < 0.01, "GM {}", ship.gm_m);
    let by_polynomials = Assessment::from_toml_str(&format!(
        "[ship]\nlpp_m = {:?}\ngm_m = {:?}\ngamma = {}\nrho = {}\n{damping}\n{rest}",
        ship.lpp_m,
        ship.gm_m,
        list(&ship.gamma),
        list(&ship.rho),
    ))
    .map(|a| run_with_examples(&a))
    .unwrap();
    assert_eq!(by_polynomials.ship.restoring_from, "polynomials");
    assert_eq!(by_polynomials.ship.gamma, ship.gamma);
    assert_eq!(by_polynomials.ship.rho, ship.rho);
    // Every number of the sea state: filter, closure, Monte Carlo, histogram, thresholds.
    assert_eq!(by_polynomials.sea_states, by_offsets.sea_states);
    assert_eq!(by_polynomials.operational, by_offsets.operational);
}

#[test]
fn the_filter_in_the_monte_carlo_keeps_its_lyapunov_variance() {
    let filter =
        LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
    let model = RollModel::new(
        3.64e-3,
        4.25,
        std::f64::consts::TAU / 25.1,
        1.965,
        Restoring::OddPolynomial([1.0, 0.0, 0.0, 0.0, 0.0]),
        GmVariation::Polynomial(vec![0.3]),
    )
    .unwrap();
    let spec = RollEnsembleParams {
        record_every: 100,
        ..RollEnsembleParams::p2(128, 1200.0, 5)
    }
    .check()
    .unwrap();
    let result = spec.run(&model, &filter, None).unwrap();
    // The filter's output y = X3 is started from its stationary law, so each path's time
    // average of y² estimates the stationary variance; the spread between paths gives the
    // interval.
    let per_path: Vec<f64> = result
        .paths
        .iter()
        .map(|p| p.moments[2].variance() + p.moments[2].mean().powi(2))
        .collect();
    let n = per_path.len() as f64;
    let mean = per_path.iter().sum::<f64>() / n;
    let sd = (per_path.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let exact = filter.output_variance_m2().unwrap();
    assert!(
        (mean - exact).abs() < 4.0 * sd / n.sqrt(),
        "Monte Carlo E[y²] {mean} ± {} against Lyapunov {exact}",
        sd / n.sqrt()
    );
    // And the interval is tight enough to mean something: within 2 % of the variance.
    assert!(
        sd / n.sqrt() < 0.02 * exact,
        "interval {} of {exact}",
        sd / n.sqrt()
    );
}

/// The assessment run with the files it names read from the examples folder.
fn run_with_examples(a: &Assessment) -> pararoll_assess::AssessmentResult {
    let files =
        pararoll_assess::ResolvedInputs::read_with(a.ship(), &examples(), |p| std::fs::read(p))
            .unwrap();
    a.run(&files, None).unwrap()
}
