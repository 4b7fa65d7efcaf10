//! The error type of the risk crate.

use pararoll_numeric::NumericError;

/// Everything that can go wrong in a risk computation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RiskError {
    /// A scalar parameter is NaN, infinite or outside its range.
    #[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// Name of the parameter, with its unit.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// Too little data for the requested estimate.
    #[error("{what}: need at least {needed}, got {got}")]
    TooFewData {
        /// What is being estimated.
        what: &'static str,
        /// Minimum count.
        needed: usize,
        /// Count given.
        got: usize,
    },
    /// Moments that no density of the family can have, or a fit that failed.
    #[error("fit failed: {0}")]
    Fit(String),
    /// The quadrature of a fitted PDF over roll (x = roll angle, rad) failed.
    #[error("integrating the fitted roll PDF (x = roll angle, rad): {0}")]
    Quadrature(#[from] NumericError),
}

impl From<pararoll_numeric::OutOfRange> for RiskError {
    fn from(e: pararoll_numeric::OutOfRange) -> Self {
        Self::OutOfRange {
            name: e.name,
            value: e.value,
            allowed: e.allowed,
        }
    }
}
