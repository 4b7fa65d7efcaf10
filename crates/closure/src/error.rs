//! The error type of the closure crate.

/// Everything that can go wrong with moment equations.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ClosureError {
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
    /// Parts of a system that do not fit together.
    #[error("inconsistent system: {0}")]
    Inconsistent(String),
    /// The moments grew without bound or became non-finite.
    #[error("the moment equations blew up at t = {t_s} s")]
    BlowUp {
        /// Time, s.
        t_s: f64,
    },
    /// Newton's method on the steady-state equations failed.
    #[error("Newton did not converge: residual {residual:e} after {iterations} iterations")]
    NotConverged {
        /// Final residual norm.
        residual: f64,
        /// Iterations used.
        iterations: usize,
    },
}
