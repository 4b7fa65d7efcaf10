//! The error type of the integrate crate.

/// Everything that can go wrong while integrating.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IntegrateError {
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
    /// The state became NaN or infinite (the model blew up).
    #[error("the state is not finite at t = {t_s} s")]
    NonFiniteState {
        /// Time of the first non-finite state, s.
        t_s: f64,
    },
    /// The adaptive step fell below what the tolerance allows at this time.
    #[error("step size underflow at t = {t_s} s (h = {step_s:e} s)")]
    StepSizeUnderflow {
        /// Time, s.
        t_s: f64,
        /// The step that was too small, s.
        step_s: f64,
    },
    /// More steps than allowed.
    #[error("more than {max_steps} steps before t = {t_s} s")]
    TooManySteps {
        /// The limit.
        max_steps: usize,
        /// Time reached, s.
        t_s: f64,
    },
    /// A SIMD level this CPU does not have.
    #[error("SIMD level `{level}` is not available on this CPU (use `best` or `scalar`)")]
    SimdUnavailable {
        /// The level asked for.
        level: &'static str,
    },
    /// A SIMD level name that does not exist.
    #[error("unknown SIMD level `{name}`: allowed best, scalar, avx2, avx512")]
    UnknownSimdLevel {
        /// The name given.
        name: String,
    },
}

impl From<pararoll_numeric::OutOfRange> for IntegrateError {
    fn from(e: pararoll_numeric::OutOfRange) -> Self {
        Self::OutOfRange {
            name: e.name,
            value: e.value,
            allowed: e.allowed,
        }
    }
}
