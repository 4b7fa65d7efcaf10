//! The error type of the synth crate.

use pararoll_spectra::SpectrumError;

/// Everything that can go wrong when synthesising or analysing a series.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SynthError {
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
    /// A series too short for the statistic asked of it.
    #[error("a series of {len} samples is too short: need at least {needed}")]
    TooShort {
        /// Samples given.
        len: usize,
        /// Samples needed.
        needed: usize,
    },
    /// A sample that is NaN or infinite.
    #[error("sample {index} is not finite")]
    NonFiniteSample {
        /// Zero-based index of the sample.
        index: usize,
    },
    /// An error of the spectrum layer.
    #[error(transparent)]
    Spectrum(#[from] SpectrumError),
    /// A Yule–Walker fit that cannot be made (zero variance, an autocovariance that is not
    /// positive definite, or a recursion that is not stationary).
    #[error("Yule–Walker fit: {0}")]
    YuleWalker(&'static str),
}

impl From<pararoll_numeric::OutOfRange> for SynthError {
    fn from(e: pararoll_numeric::OutOfRange) -> Self {
        Self::OutOfRange {
            name: e.name,
            value: e.value,
            allowed: e.allowed,
        }
    }
}
