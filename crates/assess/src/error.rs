//! The error type of the assess crate.

/// Everything that can go wrong along the chain, with the layer it came from.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum AssessError {
    /// A parameter outside its range, named with its unit.
    #[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// Name of the parameter, with its unit.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// From the spectra layer.
    #[error("spectrum: {0}")]
    Spectrum(#[from] pararoll_spectra::SpectrumError),
    /// From the filter layer.
    #[error("filter: {0}")]
    Filter(#[from] pararoll_filter::FilterError),
    /// From the closure layer.
    #[error("closure: {0}")]
    Closure(#[from] pararoll_closure::ClosureError),
    /// A cell of a map failed; which one.
    #[error("T01 = {t01_s} s, Fn = {froude}: {source}")]
    Cell {
        /// Mean period, s.
        t01_s: f64,
        /// Froude number.
        froude: f64,
        /// What failed.
        source: Box<AssessError>,
    },
}
