//! The error type of the filter crate.

use pararoll_spectra::SpectrumError;

/// Everything that can go wrong when building, fitting or simulating a filter.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FilterError {
    /// A scalar parameter is NaN, infinite or outside its range.
    #[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// Name of the parameter.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// A filter order that is zero or odd.
    #[error("filter order {order} is not allowed: the order must be even and at least 2")]
    InvalidOrder {
        /// The rejected order.
        order: usize,
    },
    /// Coefficients whose denominator has a pole with a non-negative real part.
    #[error("the filter is unstable: pole {re} + {im}i has a non-negative real part")]
    Unstable {
        /// Real part of the offending pole, 1/s.
        re: f64,
        /// Imaginary part, rad/s.
        im: f64,
    },
    /// A target spectrum with no energy in the fitting band.
    #[error(
        "the target spectrum has zero variance in the band [{lower_rad_s}, {upper_rad_s}] rad/s"
    )]
    ZeroVarianceTarget {
        /// Lower edge of the band, rad/s.
        lower_rad_s: f64,
        /// Upper edge, rad/s.
        upper_rad_s: f64,
    },
    /// A fitting band that is empty, not finite or negative.
    #[error(
        "invalid fitting band [{lower_rad_s}, {upper_rad_s}] rad/s: need 0 <= lower < upper, finite"
    )]
    InvalidBand {
        /// Lower edge, rad/s.
        lower_rad_s: f64,
        /// Upper edge, rad/s.
        upper_rad_s: f64,
    },
    /// A record with more samples than one simulation returns ([`crate::MAX_SAMPLES`]).
    #[error(
        "`duration_s` = {duration_s} s at `dt_s` = {dt_s} s is {samples:.3e} samples: allowed at most 1e8 (a longer dt_s, or several records with other seeds)"
    )]
    TooManySamples {
        /// Record length, s.
        duration_s: f64,
        /// Output interval, s.
        dt_s: f64,
        /// Samples asked for, ⌊duration_s / dt_s⌋.
        samples: f64,
    },
    /// A record that takes more Euler–Maruyama steps than one simulation takes (1e11).
    #[error(
        "`duration_s` = {duration_s} s at `em_step_s` = {em_step_s} s is {steps:.3e} Euler–Maruyama steps: allowed at most 1e11 (a longer em_step_s or a shorter duration_s)"
    )]
    TooManySteps {
        /// Record length, s.
        duration_s: f64,
        /// Euler–Maruyama step, s.
        em_step_s: f64,
        /// Steps asked for.
        steps: f64,
    },
    /// An output interval that is not a whole number of Euler–Maruyama steps.
    #[error(
        "`dt_s` = {dt_s} s is not a whole multiple of `em_step_s` = {em_step_s} s: allowed dt_s = k em_step_s for a whole k >= 1 (to 1e-9)"
    )]
    NotWholeMultiple {
        /// Output interval, s.
        dt_s: f64,
        /// Euler–Maruyama step, s.
        em_step_s: f64,
    },
    /// A linear-algebra step failed (a singular system or a covariance that is not positive
    /// definite).
    #[error("linear algebra failed: {0}")]
    LinearAlgebra(&'static str),
    /// The optimiser reported an error.
    #[error("optimiser: {0}")]
    Optimiser(String),
    /// An error of the spectrum layer.
    #[error(transparent)]
    Spectrum(#[from] SpectrumError),
}

impl From<pararoll_numeric::OutOfRange> for FilterError {
    fn from(e: pararoll_numeric::OutOfRange) -> Self {
        Self::OutOfRange {
            name: e.name,
            value: e.value,
            allowed: e.allowed,
        }
    }
}
