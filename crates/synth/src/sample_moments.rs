//! Sample mean, variance, skewness and kurtosis of a series, with standard errors.

use crate::SynthError;

/// Sample statistics of a series x_1…x_n (units of x; skewness and kurtosis dimensionless,
/// Gaussian kurtosis = 3 as in p2 Table 2).
///
/// Standard errors use the independent-sample formulas: √(σ²/n) for the mean,
/// σ²√(2/(n−1)) for the variance, √(6/n) for the skewness and √(24/n) for the kurtosis.
/// Samples of a correlated record carry less information; for them these are lower bounds,
/// and independent realisations (or block averages) give honest intervals.
///
/// ```
/// let m = pararoll_synth::SampleMoments::of(&[1.0, 2.0, 3.0, 4.0])?;
/// assert_eq!(m.mean, 2.5);
/// assert!((m.variance - 1.25).abs() < 1e-15);
/// # Ok::<(), pararoll_synth::SynthError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleMoments {
    /// Number of samples.
    pub count: usize,
    /// Mean.
    pub mean: f64,
    /// Variance with divisor n (the population form, as moment estimates).
    pub variance: f64,
    /// Skewness m3/m2^(3/2).
    pub skewness: f64,
    /// Kurtosis m4/m2² (3 for a Gaussian).
    pub kurtosis: f64,
    /// Standard error of the mean.
    pub mean_se: f64,
    /// Standard error of the variance.
    pub variance_se: f64,
    /// Standard error of the skewness.
    pub skewness_se: f64,
    /// Standard error of the kurtosis.
    pub kurtosis_se: f64,
}

impl SampleMoments {
    /// The statistics of `samples`, by two passes (mean, then central moments).
    ///
    /// # Errors
    /// [`SynthError::TooShort`] for fewer than 2 samples, [`SynthError::NonFiniteSample`] for
    /// a NaN or infinite sample, and [`SynthError::OutOfRange`] on `variance` for a constant
    /// series, whose skewness and kurtosis are undefined.
    pub fn of(samples: &[f64]) -> Result<Self, SynthError> {
        let n = samples.len();
        if n < 2 {
            return Err(SynthError::TooShort { len: n, needed: 2 });
        }
        if let Some(index) = samples.iter().position(|x| !x.is_finite()) {
            return Err(SynthError::NonFiniteSample { index });
        }
        let nf = n as f64;
        let mean = samples.iter().sum::<f64>() / nf;
        let (mut m2, mut m3, mut m4) = (0.0, 0.0, 0.0);
        for &x in samples {
            let d = x - mean;
            let d2 = d * d;
            m2 += d2;
            m3 += d2 * d;
            m4 += d2 * d2;
        }
        let (m2, m3, m4) = (m2 / nf, m3 / nf, m4 / nf);
        if !(m2 > 0.0) {
            return Err(SynthError::OutOfRange {
                name: "variance",
                value: m2,
                allowed: "> 0 (the series is constant)",
            });
        }
        Ok(Self {
            count: n,
            mean,
            variance: m2,
            skewness: m3 / m2.powf(1.5),
            kurtosis: m4 / (m2 * m2),
            mean_se: (m2 / nf).sqrt(),
            variance_se: m2 * (2.0 / (nf - 1.0)).sqrt(),
            skewness_se: (6.0 / nf).sqrt(),
            kurtosis_se: (24.0 / nf).sqrt(),
        })
    }
}
