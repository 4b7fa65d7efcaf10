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

pub(crate) fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    allowed: &'static str,
) -> Result<f64, RiskError> {
    if value.is_finite() && ok {
        Ok(value)
    } else {
        Err(RiskError::OutOfRange {
            name,
            value,
            allowed,
        })
    }
}
