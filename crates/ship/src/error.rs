//! The error type of the ship crate.

use pararoll_integrate::IntegrateError;

/// Everything that can go wrong when building or running a ship model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ShipError {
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
    /// A model whose parts do not fit together (e.g. a filter of the wrong order).
    #[error("inconsistent model: {0}")]
    Inconsistent(&'static str),
    /// An integration error.
    #[error(transparent)]
    Integrate(#[from] IntegrateError),
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, ShipError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ShipError::OutOfRange {
            name,
            value,
            allowed: "(0, inf), finite",
        })
    }
}

pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, ShipError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ShipError::OutOfRange {
            name,
            value,
            allowed: "[0, inf), finite",
        })
    }
}

pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, ShipError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ShipError::OutOfRange {
            name,
            value,
            allowed: "any finite number",
        })
    }
}
