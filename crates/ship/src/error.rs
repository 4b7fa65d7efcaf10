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
    /// An error of the moment closure (the `closure` feature).
    #[cfg(feature = "closure")]
    #[error(transparent)]
    Closure(#[from] pararoll_closure::ClosureError),
}

impl From<pararoll_numeric::OutOfRange> for ShipError {
    fn from(e: pararoll_numeric::OutOfRange) -> Self {
        Self::OutOfRange {
            name: e.name,
            value: e.value,
            allowed: e.allowed,
        }
    }
}
