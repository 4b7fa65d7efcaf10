//! Validation of scalar parameters shared by the constructors of this crate.

use crate::SynthError;

/// Accepts a finite value strictly greater than zero.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, SynthError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(SynthError::OutOfRange {
            name,
            value,
            allowed: "(0, inf), finite",
        })
    }
}

/// Accepts any finite value.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, SynthError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SynthError::OutOfRange {
            name,
            value,
            allowed: "any finite number",
        })
    }
}

/// Accepts a count of at least `minimum`.
pub(crate) fn count_at_least(
    name: &'static str,
    value: usize,
    minimum: usize,
    allowed: &'static str,
) -> Result<usize, SynthError> {
    if value >= minimum {
        Ok(value)
    } else {
        Err(SynthError::OutOfRange {
            name,
            value: value as f64,
            allowed,
        })
    }
}
