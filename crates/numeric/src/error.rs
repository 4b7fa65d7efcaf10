//! The error type of the numeric crate.

/// Everything that can go wrong in a numerical method of this crate.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum NumericError {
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
    /// An integration interval that is not `lower < upper` with a finite lower end.
    #[error("invalid integration interval [{lower}, {upper}]: {reason}")]
    InvalidInterval {
        /// Lower end.
        lower: f64,
        /// Upper end.
        upper: f64,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// The integrand returned NaN or an infinite value at a quadrature node.
    #[error("the integrand is not finite at x = {x}")]
    NonFiniteIntegrand {
        /// Where the non-finite value was met, in the integrand's unit.
        x: f64,
    },
    /// Matrices whose sizes do not fit the equation.
    #[error("mismatched dimensions: {what}")]
    Dimensions {
        /// What had to hold.
        what: &'static str,
    },
    /// A linear system without a unique solution.
    #[error("singular system: {what}")]
    Singular {
        /// Which system, and why it is singular.
        what: &'static str,
    },
    /// Adaptive quadrature did not reach the requested tolerance.
    #[error(
        "quadrature did not reach relative tolerance {tolerance:e}: estimated error {error_estimate:e} \
         of value {value:e} after {evaluations} evaluations"
    )]
    QuadratureNotConverged {
        /// Requested relative tolerance.
        tolerance: f64,
        /// Best value obtained.
        value: f64,
        /// Its estimated absolute error.
        error_estimate: f64,
        /// Number of integrand evaluations spent.
        evaluations: usize,
    },
    /// The optimiser could not run (e.g. a simplex of the wrong size), with its message.
    #[error("the optimiser failed: {message}")]
    Optimiser {
        /// What the optimiser reported.
        message: String,
    },
}

impl From<crate::OutOfRange> for NumericError {
    fn from(e: crate::OutOfRange) -> Self {
        Self::OutOfRange {
            name: e.name,
            value: e.value,
            allowed: e.allowed,
        }
    }
}
