//! Validation of scalar physical parameters, shared by every constructor of the crate.

use crate::SpectrumError;

/// Accepts a finite value strictly greater than zero.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, SpectrumError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(SpectrumError::OutOfRange {
            name,
            value,
            allowed: "(0, inf), finite",
        })
    }
}

/// Accepts a finite value greater than or equal to zero.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, SpectrumError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(SpectrumError::OutOfRange {
            name,
            value,
            allowed: "[0, inf), finite",
        })
    }
}

/// Accepts any finite value.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, SpectrumError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SpectrumError::OutOfRange {
            name,
            value,
            allowed: "any finite number",
        })
    }
}

/// Accepts a finite value of at least `minimum`.
pub(crate) fn at_least(
    name: &'static str,
    value: f64,
    minimum: f64,
    allowed: &'static str,
) -> Result<f64, SpectrumError> {
    if value.is_finite() && value >= minimum {
        Ok(value)
    } else {
        Err(SpectrumError::OutOfRange {
            name,
            value,
            allowed,
        })
    }
}
