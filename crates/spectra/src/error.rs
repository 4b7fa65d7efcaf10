//! The error type of the spectra crate.

/// Everything that can go wrong when building or using a spectrum.
///
/// Every constructor of this crate validates its inputs and returns one of these variants
/// instead of building an object that could later produce NaN.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SpectrumError {
    /// A scalar parameter is NaN, infinite or outside its physical range.
    #[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// Name of the parameter, with its unit (e.g. `hs_m`).
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range, in words (e.g. `(0, inf)`).
        allowed: &'static str,
    },
    /// A tabulated spectrum whose grid or values are invalid.
    #[error("tabulated spectrum, row {index}: {reason}")]
    InvalidTable {
        /// Zero-based row of the offending point.
        index: usize,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// A spectral moment that does not converge without an upper cut-off frequency.
    #[error(
        "spectral moment m{order} diverges: the spectrum decays like omega^-{tail_exponent}, so \
         m_n converges only for n < {tail_exponent} - 1; give an upper cut-off frequency"
    )]
    DivergentMoment {
        /// Order n of the moment m_n.
        order: u32,
        /// Power p of the spectrum's tail S(ω) ~ ω^-p.
        tail_exponent: f64,
    },
    /// The integrand returned NaN or an infinite value at a quadrature node.
    #[error("the integrand is not finite at omega = {omega_rad_s} rad/s")]
    NonFiniteIntegrand {
        /// Where the non-finite value was met.
        omega_rad_s: f64,
    },
    /// The spectrum carries no energy, so it cannot be discretised or normalised.
    #[error("the spectrum has zero variance in the requested band")]
    ZeroVariance,
    /// Another failure of a numerical method (pararoll-numeric), e.g. a quadrature that did
    /// not reach its tolerance.
    #[error(transparent)]
    Numeric(pararoll_numeric::NumericError),
    /// A frequency band whose lower edge is not below its upper edge, or lies outside the spectrum.
    #[error("invalid frequency band [{lower_rad_s}, {upper_rad_s}] rad/s: {reason}")]
    InvalidBand {
        /// Lower edge, rad/s.
        lower_rad_s: f64,
        /// Upper edge, rad/s.
        upper_rad_s: f64,
        /// What is wrong with it.
        reason: &'static str,
    },
}

/// Quadrature over ω: the numeric crate's errors in the spectrum's terms (the integration
/// variable is a frequency in rad/s).
impl From<pararoll_numeric::NumericError> for SpectrumError {
    fn from(e: pararoll_numeric::NumericError) -> Self {
        use pararoll_numeric::NumericError as N;
        match e {
            N::OutOfRange {
                name,
                value,
                allowed,
            } => SpectrumError::OutOfRange {
                name,
                value,
                allowed,
            },
            N::InvalidInterval {
                lower,
                upper,
                reason,
            } => SpectrumError::InvalidBand {
                lower_rad_s: lower,
                upper_rad_s: upper,
                reason,
            },
            N::NonFiniteIntegrand { x } => SpectrumError::NonFiniteIntegrand { omega_rad_s: x },
            other => SpectrumError::Numeric(other),
        }
    }
}

impl From<pararoll_numeric::OutOfRange> for SpectrumError {
    fn from(e: pararoll_numeric::OutOfRange) -> Self {
        Self::OutOfRange {
            name: e.name,
            value: e.value,
            allowed: e.allowed,
        }
    }
}
