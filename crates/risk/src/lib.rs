//! # pararoll-risk
//!
//! What a ship operator asks of the roll statistics: how likely is a roll beyond a threshold
//! over an exposure, and with what confidence. Times in hours where named `_h`.
//!
//! ## Contents
//! - Poisson risk pr(loss) = 1 − e^{−λT} (p1 eq 1.31): [`probability_of_exceedance`],
//!   [`mean_waiting_time_h`].
//! - Rates from counts on independent paths with an over-dispersed (quasi-Poisson) interval:
//!   [`PathCountRate`], for clustered events.
//! - Rates from waiting times with censoring: [`RateEstimate::censored_mle`] (exact Garwood
//!   interval), and p1's own correction [`paper_corrected_rate`], [`paper_corrected_risk`].
//! - Level crossings: [`rice_upcrossing_rate`] from spectral moments, [`counted_upcrossing_rate`].
//! - Extreme values: [`ExtremeFit`] (GEV, Gumbel, GPD by maximum likelihood), return levels with
//!   delta-method intervals, [`mean_residual_life`].
//! - Peaks over threshold beyond the data: [`PeaksOverThreshold`] fits a GPD tail to
//!   declustered cluster peaks of |roll| (rad) and gives the rate of clusters beyond a level,
//!   λ(c) = λ_u S(c − u) (1/h), with a profile-likelihood × Garwood interval ([`TailRate`]) and
//!   the mean residual life check ([`MeanExcess`]).
//! - Non-Gaussian densities of p2 eqs 25–26 fitted to moments (eqs 27–28): [`FittedPdf`].
//! - Operational risk: [`scatter_rate_per_h`], [`markov_modulated_risk`].
//!
//! ## Example
//!
//! ```
//! use pararoll_risk::{RateEstimate, probability_of_exceedance};
//! // 3 roll events beyond 30° in 200 simulated hours: the rate with its exact 95 % interval
//! // and the risk of at least one event on a 100 h passage (p1 eq 1.31).
//! let rate = RateEstimate::from_counts(3, 200.0, 0.95)?;
//! assert!((rate.rate_per_h - 0.015).abs() < 1e-15);
//! assert!(rate.lower_per_h < 0.015 && 0.015 < rate.upper_per_h);
//! let risk = probability_of_exceedance(rate.rate_per_h, 100.0)?;
//! assert!((risk - (1.0 - (-1.5f64).exp())).abs() < 1e-12);
//! # Ok::<(), pararoll_risk::RiskError>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod crossings;
mod error;
mod extremes;
mod numeric;
mod operational;
mod path_counts;
mod pdf_family;
mod peaks_over_threshold;
mod poisson;

pub use crossings::{counted_upcrossing_rate, rice_upcrossing_rate};
pub use error::RiskError;
pub use extremes::{ExtremeFit, ExtremeModel, mean_residual_life};
pub use operational::{markov_modulated_risk, scatter_rate_per_h};
pub use path_counts::PathCountRate;
pub use pdf_family::{FitObjective, FittedPdf, PdfFamily};
pub use peaks_over_threshold::{MeanExcess, PeaksOverThreshold, TailRate};
pub use poisson::{
    RateEstimate, WaitingTime, mean_waiting_time_h, paper_corrected_rate, paper_corrected_risk,
    probability_of_exceedance,
};
