//! The rate of events counted on independent paths, with an interval that allows for
//! over-dispersion: events that come in bursts (exceedances of a parametrically rolling ship)
//! are not Poisson, and even declustered counts can vary between paths more than a Poisson
//! law allows. The paths are the independent units (docs/theory.md, "Rates that are true").

use pararoll_numeric::above;

use crate::RiskError;
use crate::poisson::chi_squared_quantile;

/// A rate from per-path counts on paths of equal length.
#[derive(Debug, Clone, PartialEq)]
pub struct PathCountRate {
    /// Events over the whole exposure, 1/h.
    pub rate_per_h: f64,
    /// Lower end of the interval, 1/h.
    pub lower_per_h: f64,
    /// Upper end of the interval, 1/h.
    pub upper_per_h: f64,
    /// The interval's confidence.
    pub confidence: f64,
    /// Events over all paths.
    pub events: usize,
    /// Paths (independent units).
    pub paths: usize,
    /// Total exposure, h.
    pub exposure_h: f64,
    /// Over-dispersion φ = max(1, s²/m̄) of the per-path counts (1: Poisson-like or no
    /// events).
    pub dispersion: f64,
}

impl PathCountRate {
    /// λ̂ = Σ counts / (paths × `hours_per_path`), with a quasi-Poisson interval: the exact
    /// (Garwood) interval of the effective count Σ counts / φ over the effective exposure
    /// T / φ, φ the over-dispersion of the counts between paths (floored at 1, so the interval
    /// is never narrower than the Poisson one). With no events, or a single path, there is
    /// nothing to measure the dispersion by: φ = 1 and the interval is the Poisson one (with
    /// one path it may then be too narrow, which `paths` lets a caller see).
    ///
    /// # Errors
    /// [`RiskError::TooFewData`] for no paths; [`RiskError::OutOfRange`] for `hours_per_path`
    /// not > 0 or a confidence outside (0, 1).
    pub fn from_path_counts(
        counts: &[usize],
        hours_per_path: f64,
        confidence: f64,
    ) -> Result<Self, RiskError> {
        let paths = counts.len();
        if paths == 0 {
            return Err(RiskError::TooFewData {
                what: "per-path counts (independent paths)",
                needed: 1,
                got: 0,
            });
        }
        above("hours_per_path", hours_per_path, 0.0, "(0, inf) h")?;
        let dispersion = dispersion(counts);
        let events: usize = counts.iter().sum();
        let exposure_h = paths as f64 * hours_per_path;
        let (lower_per_h, upper_per_h) = garwood_rate_interval(
            events as f64 / dispersion,
            exposure_h / dispersion,
            confidence,
        )?;
        Ok(Self {
            rate_per_h: events as f64 / exposure_h,
            lower_per_h,
            upper_per_h,
            confidence,
            events,
            paths,
            exposure_h,
            dispersion,
        })
    }
}

/// φ = max(1, s²/m̄) of per-path counts (1 with no events or fewer than 2 paths).
pub(crate) fn dispersion(counts: &[usize]) -> f64 {
    let j = counts.len();
    let sum: usize = counts.iter().sum();
    if j < 2 || sum == 0 {
        return 1.0;
    }
    let mean = sum as f64 / j as f64;
    let var = counts
        .iter()
        .map(|&k| (k as f64 - mean).powi(2))
        .sum::<f64>()
        / (j - 1) as f64;
    (var / mean).max(1.0)
}

/// The exact (Garwood) interval of a Poisson rate with `events` (possibly an effective,
/// non-integer count) over `exposure_h` hours, at `confidence`, 1/h.
///
/// # Errors
/// [`RiskError::OutOfRange`] for a confidence outside (0, 1) or an exposure not > 0.
pub(crate) fn garwood_rate_interval(
    events: f64,
    exposure_h: f64,
    confidence: f64,
) -> Result<(f64, f64), RiskError> {
    pararoll_numeric::open_probability("confidence", confidence)?;
    above("exposure_h", exposure_h, 0.0, "(0, inf) h")?;
    let alpha = 1.0 - confidence;
    let lower = if events > 0.0 {
        chi_squared_quantile(2.0 * events, 0.5 * alpha)? / (2.0 * exposure_h)
    } else {
        0.0
    };
    let upper = chi_squared_quantile(2.0 * events + 2.0, 1.0 - 0.5 * alpha)? / (2.0 * exposure_h);
    Ok((lower, upper))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RateEstimate;
    use proptest::prelude::*;

    #[test]
    fn poisson_like_counts_give_the_garwood_interval() {
        // Equal counts: variance 0, φ = 1, the interval of the pooled count.
        let r = PathCountRate::from_path_counts(&[3, 3, 3, 3], 2.0, 0.95).unwrap();
        let g = RateEstimate::from_counts(12, 8.0, 0.95).unwrap();
        assert_eq!(r.dispersion, 1.0);
        assert!((r.rate_per_h - 1.5).abs() < 1e-15);
        assert!((r.lower_per_h - g.lower_per_h).abs() < 1e-12);
        assert!((r.upper_per_h - g.upper_per_h).abs() < 1e-12);
    }

    #[test]
    fn bursts_widen_the_interval_by_the_dispersion() {
        // 12 events in one path of four: s²/m̄ = 36/3 = 12.
        let r = PathCountRate::from_path_counts(&[12, 0, 0, 0], 2.0, 0.95).unwrap();
        assert!((r.dispersion - 12.0).abs() < 1e-12);
        let g = RateEstimate::from_counts(12, 8.0, 0.95).unwrap();
        assert_eq!(r.rate_per_h, g.rate_per_h);
        assert!(r.upper_per_h > g.upper_per_h && r.lower_per_h < g.lower_per_h);
        // It is the Garwood interval of 1 effective event over 8/12 h.
        let one = RateEstimate::from_counts(1, 8.0 / 12.0, 0.95).unwrap();
        assert!((r.upper_per_h - one.upper_per_h).abs() < 1e-12);
    }

    #[test]
    fn bad_input_is_named() {
        assert!(matches!(
            PathCountRate::from_path_counts(&[], 1.0, 0.95),
            Err(RiskError::TooFewData { .. })
        ));
        // One path: no dispersion to measure, the Poisson interval.
        let one = PathCountRate::from_path_counts(&[4], 2.0, 0.95).unwrap();
        let g = RateEstimate::from_counts(4, 2.0, 0.95).unwrap();
        assert_eq!((one.dispersion, one.upper_per_h), (1.0, g.upper_per_h));
        for (h, c) in [(0.0, 0.95), (f64::NAN, 0.95), (1.0, 1.0)] {
            assert!(matches!(
                PathCountRate::from_path_counts(&[1, 2], h, c),
                Err(RiskError::OutOfRange { .. })
            ));
        }
    }

    proptest! {
        /// The interval holds the estimate, is never narrower than the Poisson one, and φ ≥ 1.
        #[test]
        fn never_narrower_than_poisson(counts in prop::collection::vec(0usize..30, 2..40), hours in 0.1f64..10.0) {
            let r = PathCountRate::from_path_counts(&counts, hours, 0.95).unwrap();
            let g = RateEstimate::from_counts(r.events, r.exposure_h, 0.95).unwrap();
            prop_assert!(r.dispersion >= 1.0);
            prop_assert!(r.lower_per_h <= r.rate_per_h && r.rate_per_h <= r.upper_per_h);
            prop_assert!(r.lower_per_h <= g.lower_per_h + 1e-12 && r.upper_per_h >= g.upper_per_h - 1e-12);
        }
    }
}
