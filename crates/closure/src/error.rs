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
    /// A closure order whose equation count exceeds what can be solved in reasonable time and
    /// memory (the count grows as C(n + K, K) − 1 for n states).
    #[error(
        "closure order {order} of a {states}-state system has {equations} moment equations: \
         allowed at most {limit} (order {max_order} here); the dense Newton step costs the cube"
    )]
    TooManyEquations {
        /// The order asked for.
        order: usize,
        /// Number of states of the SDE.
        states: usize,
        /// Equations it would need.
        equations: u128,
        /// The limit, [`crate::MAX_EQUATIONS`].
        limit: usize,
        /// The highest order within the limit for this system.
        max_order: usize,
    },
    /// Parts of a system that do not fit together.
    #[error("inconsistent system: {0}")]
    Inconsistent(String),
    /// The moments grew without bound or became non-finite: when, which moments, and the
    /// first moment inequality the solution broke on its way (the sign that cumulant neglect,
    /// not the physics, diverged).
    #[error(
        "the moment equations blew up at t = {t_s} s (largest: {offending}){}",
        violated.as_ref().map_or(String::new(), |(t, what)| format!("; first violated at t = {t} s: {what}"))
    )]
    BlowUp {
        /// Time, s.
        t_s: f64,
        /// The largest moments at the last finite state, named (e.g. `E[X1^4] = 3e12`).
        offending: String,
        /// The first violated inequality (time in s, what), e.g. `E[X1^4] < E[X1^2]^2`.
        violated: Option<(f64, String)>,
    },
    /// No stable steady state: every root found is unstable or invalid, and the transient
    /// did not become stationary.
    #[error("no stable steady state: {0}")]
    NoStableState(String),
    /// Newton's method on the steady-state equations failed.
    #[error("Newton did not converge: residual {residual:e} after {iterations} iterations")]
    NotConverged {
        /// Final residual norm.
        residual: f64,
        /// Iterations used.
        iterations: usize,
    },
}

impl From<pararoll_numeric::OutOfRange> for ClosureError {
    fn from(e: pararoll_numeric::OutOfRange) -> Self {
        Self::OutOfRange {
            name: e.name,
            value: e.value,
            allowed: e.allowed,
        }
    }
}
