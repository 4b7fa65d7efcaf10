//! Exceedance risk of a Poisson process (p1 eq 1.31) and rates from censored waiting times.

use pararoll_numeric::{above, in_range, non_negative, positive};
use statrs::distribution::{ChiSquared, ContinuousCDF, Normal};

use crate::RiskError;

/// Degrees of freedom above which [`chi_squared_quantile`] uses Wilson–Hilferty's cube-root
/// normal approximation: statrs's incomplete-gamma series needs O(√ν) terms and never ends
/// once ν + 1 rounds to ν (ν ≳ 9e15), so an exact quantile of a huge count would not return.
/// At this ν the approximation agrees with the exact quantile to 1e-9 relative (tested).
const WILSON_HILFERTY_DOF: f64 = 1e6;

/// The `p` quantile of χ² with `dof` degrees of freedom: exact (statrs) up to
/// [`WILSON_HILFERTY_DOF`], Wilson–Hilferty's ν(1 − 2/(9ν) + z_p √(2/(9ν)))³ above.
pub(crate) fn chi_squared_quantile(dof: f64, p: f64) -> Result<f64, RiskError> {
    if dof > WILSON_HILFERTY_DOF {
        let h = 2.0 / (9.0 * dof);
        let z = Normal::standard().inverse_cdf(p);
        return Ok(dof * (1.0 - h + z * h.sqrt()).powi(3));
    }
    Ok(ChiSquared::new(dof)
        .map_err(|e| RiskError::Fit(e.to_string()))?
        .inverse_cdf(p))
}

/// pr(loss) = pr(N ≥ 1) = 1 − e^{−λT} for a rate `rate_per_h` (1/h, ≥ 0) over `exposure_h`
/// hours (≥ 0) (p1 eq 1.31).
///
/// # Errors
/// [`RiskError::OutOfRange`] for a negative or non-finite rate or exposure.
pub fn probability_of_exceedance(rate_per_h: f64, exposure_h: f64) -> Result<f64, RiskError> {
    let l = non_negative("rate_per_h", rate_per_h)?;
    let t = non_negative("exposure_h", exposure_h)?;
    Ok(-(-l * t).exp_m1())
}

/// One simulation (or voyage) of a waiting-time experiment: how long it ran and whether it
/// ended with the event (otherwise it was censored at that duration).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaitingTime {
    /// Time observed, h.
    pub duration_h: f64,
    /// True if the event (e.g. roll > 20°) ended it.
    pub event: bool,
}

/// A Poisson rate estimated from censored waiting times.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateEstimate {
    /// Point estimate, 1/h.
    pub rate_per_h: f64,
    /// Lower confidence bound, 1/h.
    pub lower_per_h: f64,
    /// Upper confidence bound, 1/h.
    pub upper_per_h: f64,
    /// Confidence level of the interval.
    pub confidence: f64,
    /// Events observed.
    pub events: usize,
    /// Total exposure, h.
    pub exposure_h: f64,
}

impl RateEstimate {
    /// The censored-exponential maximum-likelihood estimate λ̂ = d/T (events over total
    /// exposure, censored runs counting their full duration), with the exact (Garwood)
    /// interval [χ²_{α/2}(2d)/(2T), χ²_{1−α/2}(2d + 2)/(2T)] at `confidence` = 1 − α.
    ///
    /// This is preferred to p1's correction ([`paper_corrected_rate`]) because it uses every
    /// censored run as information and has a known coverage.
    ///
    /// # Errors
    /// [`RiskError::TooFewData`] for no observations; [`RiskError::OutOfRange`] for a
    /// negative or non-finite duration, zero total exposure or a confidence outside (0, 1).
    pub fn censored_mle(observations: &[WaitingTime], confidence: f64) -> Result<Self, RiskError> {
        if observations.is_empty() {
            return Err(RiskError::TooFewData {
                what: "waiting times",
                needed: 1,
                got: 0,
            });
        }
        let mut exposure = 0.0;
        let mut events = 0;
        for o in observations {
            exposure += non_negative("duration_h", o.duration_h)?;
            events += usize::from(o.event);
        }
        Self::from_counts(events, exposure, confidence)
    }

    /// The same estimate from the counts alone: `events` Poisson events observed over a total
    /// exposure of `exposure_h` hours (e.g. entries of simulated roll into |φ| > c, counted
    /// over every realisation), λ̂ = d/T with the exact (Garwood) interval at `confidence`.
    ///
    /// # Errors
    /// [`RiskError::OutOfRange`] for an exposure not > 0 or not finite, or a confidence
    /// outside (0, 1).
    pub fn from_counts(events: usize, exposure_h: f64, confidence: f64) -> Result<Self, RiskError> {
        pararoll_numeric::open_probability("confidence", confidence)?;
        let exposure = above("total exposure_h", exposure_h, 0.0, "> 0")?;
        let alpha = 1.0 - confidence;
        let d = events as f64;
        let lower = if events == 0 {
            0.0
        } else {
            chi_squared_quantile(2.0 * d, 0.5 * alpha)? / (2.0 * exposure)
        };
        let upper = chi_squared_quantile(2.0 * d + 2.0, 1.0 - 0.5 * alpha)? / (2.0 * exposure);
        Ok(Self {
            rate_per_h: d / exposure,
            lower_per_h: lower,
            upper_per_h: upper,
            confidence,
            events,
            exposure_h: exposure,
        })
    }
}

/// p1 §1.5.6's correction, for the reproduction of p1 Fig 1.10: the mean rate λ̄ = 1/τ̄ from the
/// mean of all waiting times (censored ones at their duration) minus the smallest possible
/// rate 1/`max_duration_h` (one event per maximum duration), floored at 0. p1 then adds the
/// smallest observed fraction of events to the risk of eq 1.31 ([`paper_corrected_risk`]).
///
/// # Errors
/// As [`RateEstimate::censored_mle`], and a `max_duration_h` not > 0.
pub fn paper_corrected_rate(
    observations: &[WaitingTime],
    max_duration_h: f64,
) -> Result<f64, RiskError> {
    if observations.is_empty() {
        return Err(RiskError::TooFewData {
            what: "waiting times",
            needed: 1,
            got: 0,
        });
    }
    let tmax = positive("max_duration_h", max_duration_h)?;
    let mean = observations.iter().map(|o| o.duration_h).sum::<f64>() / observations.len() as f64;
    above("mean waiting time", mean, 0.0, "> 0")?;
    Ok((1.0 / mean - 1.0 / tmax).max(0.0))
}

/// p1's risk: 1 − e^{−λ_corr T} plus the smallest observed event fraction `added_fraction`.
///
/// # Errors
/// As [`probability_of_exceedance`]; `added_fraction` must lie in [0, 1].
pub fn paper_corrected_risk(
    corrected_rate_per_h: f64,
    exposure_h: f64,
    added_fraction: f64,
) -> Result<f64, RiskError> {
    let f = in_range("added_fraction", added_fraction, 0.0..=1.0, "[0, 1]")?;
    Ok((probability_of_exceedance(corrected_rate_per_h, exposure_h)? + f).min(1.0))
}

/// Mean waiting time τ = 1/λ, h (infinite for λ = 0).
pub fn mean_waiting_time_h(rate_per_h: f64) -> f64 {
    1.0 / rate_per_h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_hilferty_agrees_with_the_exact_quantile_where_it_takes_over() {
        for p in [0.005, 0.025, 0.5, 0.975, 0.995] {
            let exact = ChiSquared::new(WILSON_HILFERTY_DOF).unwrap().inverse_cdf(p);
            let h = 2.0 / (9.0 * WILSON_HILFERTY_DOF);
            let z = Normal::standard().inverse_cdf(p);
            let approx = WILSON_HILFERTY_DOF * (1.0 - h + z * h.sqrt()).powi(3);
            assert!(
                (approx / exact - 1.0).abs() < 1e-9,
                "p = {p}: exact {exact}, Wilson–Hilferty {approx}"
            );
        }
    }

    #[test]
    fn a_huge_count_returns_its_interval() {
        // Python's `rate_from_counts(2**64 - 1, 1.0)` never returned before the approximation.
        let r = RateEstimate::from_counts(usize::MAX, 1.0, 0.95).unwrap();
        let d = usize::MAX as f64;
        assert_eq!(r.rate_per_h, d);
        assert!(r.lower_per_h < d && d < r.upper_per_h, "{r:?}");
        // Half-widths of ≈ 1.96 √d, the normal limit of the Poisson interval.
        let half = 1.959_963_984_540_054 * d.sqrt();
        assert!(((d - r.lower_per_h) / half - 1.0).abs() < 1e-3, "{r:?}");
        assert!(((r.upper_per_h - d) / half - 1.0).abs() < 1e-3, "{r:?}");
    }

    #[test]
    fn counts_either_side_of_the_switch_give_continuous_bounds() {
        let n = (WILSON_HILFERTY_DOF / 2.0) as usize;
        let below = RateEstimate::from_counts(n - 1, 1.0, 0.95).unwrap();
        let above = RateEstimate::from_counts(n, 1.0, 0.95).unwrap();
        assert!(((above.upper_per_h - below.upper_per_h) - 1.0).abs() < 1e-2);
        assert!(((above.lower_per_h - below.lower_per_h) - 1.0).abs() < 1e-2);
    }
}
