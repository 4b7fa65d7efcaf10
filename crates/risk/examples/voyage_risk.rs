//! From counted roll events to the risk of a voyage (p1 eq 1.31), and a GEV fit to block
//! maxima of a synthetic record with its 100-block return level.
//!
//! `cargo run --release -p pararoll-risk --example voyage_risk`

use pararoll_risk::{ExtremeFit, ExtremeModel, RateEstimate, probability_of_exceedance};

fn main() -> Result<(), pararoll_risk::RiskError> {
    for (events, hours) in [(0usize, 100.0), (3, 200.0), (40, 1000.0)] {
        let r = RateEstimate::from_counts(events, hours, 0.95)?;
        println!(
            "{events:>3} events in {hours:>6} h: rate {:.4}/h [{:.4}, {:.4}], risk over 100 h {:.3}",
            r.rate_per_h,
            r.lower_per_h,
            r.upper_per_h,
            probability_of_exceedance(r.rate_per_h, 100.0)?
        );
    }
    // Gumbel-like maxima by the inverse CDF on a regular grid of probabilities.
    let maxima: Vec<f64> = (1..200)
        .map(|i| 10.0 - 2.0 * (-(f64::from(i) / 200.0).ln()).ln())
        .collect();
    let fit = ExtremeFit::fit(ExtremeModel::Gev, &maxima, None)?;
    let (level, lo, hi) = fit.return_level(100.0)?;
    println!(
        "GEV μ {:.2}, σ {:.2}, ξ {:.3}; 100-block level {level:.2} [{lo:.2}, {hi:.2}]",
        fit.location, fit.scale, fit.shape
    );
    Ok(())
}
