//! Welch's averaged-periodogram estimate of a one-sided spectral density.

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

use crate::SynthError;
use pararoll_numeric::{count_at_least, in_range, positive};

/// The taper applied to each segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum Window {
    /// Hann window 0.5 − 0.5 cos(2πj/N) (default): low leakage.
    #[default]
    Hann,
    /// No taper: best resolution, most leakage.
    Rectangular,
}

impl Window {
    fn weight(self, j: usize, n: usize) -> f64 {
        match self {
            Window::Hann => 0.5 - 0.5 * (std::f64::consts::TAU * j as f64 / n as f64).cos(),
            Window::Rectangular => 1.0,
        }
    }
}

/// Options of [`WelchPsd::estimate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WelchOptions {
    /// Samples per segment.
    pub segment_len: usize,
    /// Fraction of a segment shared with the next, in [0, 1).
    pub overlap: f64,
    /// Taper of each segment.
    pub window: Window,
}

impl WelchOptions {
    /// Segments of `segment_len` samples, half overlapping, Hann-windowed.
    pub fn new(segment_len: usize) -> Self {
        Self {
            segment_len,
            overlap: 0.5,
            window: Window::Hann,
        }
    }
}

/// A one-sided spectral density estimate S(ω) in (unit of x)²·s/rad at ω in rad/s, the
/// same convention as `pararoll-spectra` (∫ S dω ≈ variance).
///
/// Each segment has its mean removed, is tapered and transformed; with
/// U = (1/N) Σ w_j², the estimate at ω_k = 2πk/(N dt) is S_k = 2 dt |X_k|²/(2π N U), averaged
/// over the segments (the factor 2 folds negative frequencies; it is 1 at k = 0 and at the
/// Nyquist bin). For a Gaussian process each S_k/S(ω_k) is roughly χ²_ν/ν with
/// ν ≈ 2·averages (fewer effective degrees of freedom with overlap).
#[derive(Debug, Clone, PartialEq)]
pub struct WelchPsd {
    /// Frequencies ω_k = 2πk/(N dt), k = 0…N/2, rad/s.
    pub omega_rad_s: Vec<f64>,
    /// Density at each frequency.
    pub density: Vec<f64>,
    /// Number of segments averaged.
    pub averages: usize,
}

impl WelchPsd {
    /// The mean of the Welch estimates of several records of one process (each taken every
    /// `dt_s` seconds, with the same `options`): the densities averaged with equal weights,
    /// and `averages` the total number of segments. For independent records this lowers the
    /// variance of the estimate as averaging more segments does.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] for no record; otherwise as [`WelchPsd::estimate`] for the
    /// first record that fails.
    pub fn mean_of<R: AsRef<[f64]>>(
        records: &[R],
        dt_s: f64,
        options: WelchOptions,
    ) -> Result<Self, SynthError> {
        count_at_least("records", records.len(), 1, "at least one record")?;
        let mut mean = Self::estimate(records[0].as_ref(), dt_s, options)?;
        for record in &records[1..] {
            let next = Self::estimate(record.as_ref(), dt_s, options)?;
            for (a, b) in mean.density.iter_mut().zip(&next.density) {
                *a += b;
            }
            mean.averages += next.averages;
        }
        let count = records.len() as f64;
        for v in &mut mean.density {
            *v /= count;
        }
        Ok(mean)
    }

    /// Welch estimate of `samples` taken every `dt_s` seconds.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] for `dt_s` not > 0, a segment shorter than 4 samples or an
    /// overlap outside [0, 1); [`SynthError::TooShort`] when the series is shorter than one
    /// segment; [`SynthError::NonFiniteSample`].
    pub fn estimate(samples: &[f64], dt_s: f64, options: WelchOptions) -> Result<Self, SynthError> {
        let dt = positive("dt_s", dt_s)?;
        let n = count_at_least("segment_len", options.segment_len, 4, "at least 4 samples")?;
        in_range("overlap", options.overlap, 0.0..1.0, "[0, 1)")?;
        if samples.len() < n {
            return Err(SynthError::TooShort {
                len: samples.len(),
                needed: n,
            });
        }
        if let Some(index) = samples.iter().position(|x| !x.is_finite()) {
            return Err(SynthError::NonFiniteSample { index });
        }
        let step = ((n as f64 * (1.0 - options.overlap)).round() as usize).max(1);
        let weights: Vec<f64> = (0..n).map(|j| options.window.weight(j, n)).collect();
        let u = weights.iter().map(|w| w * w).sum::<f64>() / n as f64;
        let fft = FftPlanner::new().plan_fft_forward(n);
        let half = n / 2;
        let mut sum = vec![0.0; half + 1];
        let mut buffer = vec![Complex::new(0.0, 0.0); n];
        let mut averages = 0;
        let mut start = 0;
        while start + n <= samples.len() {
            let segment = &samples[start..start + n];
            let mean = segment.iter().sum::<f64>() / n as f64;
            for (b, (&x, &w)) in buffer.iter_mut().zip(segment.iter().zip(&weights)) {
                *b = Complex::new((x - mean) * w, 0.0);
            }
            fft.process(&mut buffer);
            for (k, s) in sum.iter_mut().enumerate() {
                *s += buffer[k].norm_sqr();
            }
            averages += 1;
            start += step;
        }
        let scale = dt / (std::f64::consts::PI * n as f64 * u * averages as f64);
        let density = sum
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let fold = if k == 0 || (n % 2 == 0 && k == half) {
                    0.5
                } else {
                    1.0
                };
                fold * scale * s
            })
            .collect();
        Ok(Self {
            omega_rad_s: (0..=half)
                .map(|k| std::f64::consts::TAU * k as f64 / (n as f64 * dt))
                .collect(),
            density,
            averages,
        })
    }
}
