//! The error type of the hull crate.

/// Everything that can go wrong with a hull or its hydrostatics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum HullError {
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
    /// Offsets that do not describe a hull, naming the station.
    #[error("offsets, station {station} (x = {x_m} m): {reason}")]
    InvalidStation {
        /// Zero-based index of the station in the order given.
        station: usize,
        /// Its longitudinal position, m.
        x_m: f64,
        /// What is wrong.
        reason: &'static str,
    },
    /// Too few stations.
    #[error("offsets need at least 3 stations, got {0}")]
    TooFewStations(usize),
    /// The equilibrium (sinkage and trim) did not converge.
    #[error("equilibrium not found at heel {heel_deg} deg: {reason}")]
    NoEquilibrium {
        /// Heel angle, degrees.
        heel_deg: f64,
        /// Why.
        reason: &'static str,
    },
    /// A least-squares fit that cannot be made.
    #[error("fit: {0}")]
    Fit(&'static str),
    /// Reading an offsets file failed.
    #[error("offsets file, line {line}: {reason}")]
    Parse {
        /// One-based line number.
        line: usize,
        /// What is wrong.
        reason: String,
    },
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, HullError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(HullError::OutOfRange {
            name,
            value,
            allowed: "(0, inf), finite",
        })
    }
}

pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, HullError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(HullError::OutOfRange {
            name,
            value,
            allowed: "any finite number",
        })
    }
}
