//! Histogram estimate of a probability density (the counts are `pararoll-numeric`'s
//! [`StreamingHistogram`]).

use crate::SynthError;
use pararoll_numeric::{StreamingHistogram, count_at_least};

/// A histogram density: bins of equal width over a range, normalised so that
/// Σ density·width = 1 over the samples inside the range (units: 1/unit of x).
#[derive(Debug, Clone, PartialEq)]
pub struct HistogramDensity {
    /// Bin edges, `bins + 1` values.
    pub edges: Vec<f64>,
    /// Density in each bin.
    pub density: Vec<f64>,
    /// Samples that fell outside the range and are not counted.
    pub outside: usize,
}

impl HistogramDensity {
    /// `bins` equal bins over `range` = (lower, upper), or over [min, max] of the samples.
    ///
    /// # Errors
    /// [`SynthError::TooShort`] for fewer than 2 samples, [`SynthError::NonFiniteSample`],
    /// [`SynthError::OutOfRange`] for `bins` = 0 or a range that is not finite with
    /// lower < upper (also when all samples are equal and no range is given).
    pub fn new(
        samples: &[f64],
        bins: usize,
        range: Option<(f64, f64)>,
    ) -> Result<Self, SynthError> {
        let bins = count_at_least("bins", bins, 1, "at least 1")?;
        if samples.len() < 2 {
            return Err(SynthError::TooShort {
                len: samples.len(),
                needed: 2,
            });
        }
        if let Some(index) = samples.iter().position(|x| !x.is_finite()) {
            return Err(SynthError::NonFiniteSample { index });
        }
        let (lo, hi) = range.unwrap_or_else(|| {
            samples
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                    (a.min(x), b.max(x))
                })
        });
        if !(lo.is_finite() && hi.is_finite() && hi > lo) {
            return Err(SynthError::OutOfRange {
                name: "range",
                value: hi - lo,
                allowed: "finite with lower < upper",
            });
        }
        let mut h = StreamingHistogram::new(lo, hi, bins).ok_or(SynthError::OutOfRange {
            name: "range",
            value: hi - lo,
            allowed: "finite with lower < upper",
        })?;
        samples.iter().for_each(|&x| h.push(x));
        let (below, above) = h.outside();
        let outside = (below + above) as usize;
        let inside = (samples.len() - outside).max(1) as f64;
        let (_, width) = h.lower_and_width();
        Ok(Self {
            edges: h.edges(),
            density: h
                .counts()
                .iter()
                .map(|&c| c as f64 / (inside * width))
                .collect(),
            outside,
        })
    }

    /// Bin centres.
    pub fn centres(&self) -> Vec<f64> {
        self.edges.windows(2).map(|e| 0.5 * (e[0] + e[1])).collect()
    }
}
