//! FFT evaluation of a superposition on a uniform time grid.

use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

use crate::{Superposition, SynthError};
use pararoll_numeric::{count_within, finite, positive};

/// The frequency grid of an FFT record: N samples at dt, lines at kΔω with Δω = 2π/(N dt).
/// A superposition whose frequencies all lie on it repeats with period N·dt. The grid keeps
/// its inverse-FFT plan, so build it once and reuse it for many records.
#[derive(Clone)]
pub struct FftGrid {
    samples: usize,
    dt_s: f64,
    /// Inverse FFT of size N/2 (the real-output half-size transform).
    half_inverse: Arc<dyn Fft<f64>>,
    /// e^{2πik/N} for k < N/2.
    twiddles: Arc<[Complex<f64>]>,
}

impl std::fmt::Debug for FftGrid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FftGrid")
            .field("samples", &self.samples)
            .field("dt_s", &self.dt_s)
            .finish()
    }
}

impl FftGrid {
    /// The smallest power-of-two grid at `dt_s` whose period N·dt is at least `duration_s`,
    /// so that a record on it does not repeat within the duration.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] unless both are finite and > 0 and the record has at most
    /// 2³⁰ samples.
    pub fn for_record(duration_s: f64, dt_s: f64) -> Result<Self, SynthError> {
        let duration = positive("duration_s", duration_s)?;
        let dt = positive("dt_s", dt_s)?;
        let needed = (duration / dt).ceil();
        if needed > (1u64 << 30) as f64 {
            return Err(SynthError::OutOfRange {
                name: "duration_s",
                value: duration,
                allowed: "at most 2^30 samples of dt_s",
            });
        }
        let samples = (needed as usize).max(2).next_power_of_two();
        let half = samples / 2;
        let twiddles = (0..half)
            .map(|k| Complex::from_polar(1.0, std::f64::consts::TAU * k as f64 / samples as f64))
            .collect();
        Ok(Self {
            samples,
            dt_s: dt,
            half_inverse: FftPlanner::new().plan_fft_inverse(half),
            twiddles,
        })
    }

    /// Number of samples N (a power of two).
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// Time step, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Line spacing Δω = 2π/(N dt), rad/s.
    pub fn delta_omega_rad_s(&self) -> f64 {
        std::f64::consts::TAU / (self.samples as f64 * self.dt_s)
    }

    /// Period N·dt of any record on this grid, s.
    pub fn period_s(&self) -> f64 {
        self.samples as f64 * self.dt_s
    }

    /// The grid index k with kΔω = ω, when ω lies on the grid to 1e-9 of a line spacing.
    fn line(&self, omega_rad_s: f64) -> Option<i64> {
        let x = omega_rad_s / self.delta_omega_rad_s();
        let k = x.round();
        ((x - k).abs() <= 1e-9 * x.abs().max(1.0)).then_some(k as i64)
    }
}

impl Superposition {
    /// The same components with every frequency moved to the nearest line of `grid` (by at
    /// most Δω/2); components that land on one line keep their own amplitudes and phases, so
    /// the variance Σ A²/2 is unchanged. Zero and negative frequencies are allowed.
    pub fn snapped_to(&self, grid: &FftGrid) -> Superposition {
        let dw = grid.delta_omega_rad_s();
        let omega = self
            .omega_rad_s()
            .iter()
            .map(|w| (w / dw).round() * dw)
            .collect();
        Superposition::from_parts(
            omega,
            self.amplitude_m().to_vec(),
            self.phase_rad().to_vec(),
        )
    }

    /// True when every frequency lies on `grid`, so that [`Superposition::sample_fft`] is
    /// exact on it.
    pub fn is_on_grid(&self, grid: &FftGrid) -> bool {
        self.omega_rad_s().iter().all(|&w| grid.line(w).is_some())
    }

    /// η at t = `t0_s` + j·dt for j = 0…`n`−1 by one inverse FFT on the grid of `grid`
    /// (whose N must be ≥ `n`): each component A e^{i(ε + ω t0)} is added to line k mod N (zero
    /// frequency, several components per line and lines above Nyquist are all exact), and η is
    /// the real part. When a frequency is off the grid the components are not moved: the
    /// exact phasor path [`Superposition::sample_uniform`] is used instead.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] for a non-finite `t0_s` or `n` > N.
    pub fn sample_fft(&self, t0_s: f64, grid: &FftGrid, n: usize) -> Result<Vec<f64>, SynthError> {
        let t0 = finite("t0_s", t0_s)?;
        let big_n = grid.samples();
        count_within("samples", n, ..=big_n, "at most the grid's N samples")?;
        if !self.is_on_grid(grid) {
            return self.sample_uniform(t0, grid.dt_s(), n);
        }
        // η_j = Re Σ c_k e^{2πijk/N} = Σ Z_k e^{2πijk/N} with the Hermitian
        // Z_k = (c_k + conj(c_{N−k}))/2. Even and odd samples come from one half-size inverse
        // FFT: y_m = η_{2m} + i η_{2m+1} = IFFT_{N/2}(Y), Y_k = Z_k(1 + i w^k) for k < N/2 and
        // Y_{k−N/2} += Z_k(1 − i w^{k−N/2}) above, w = e^{2πi/N}.
        let half = big_n / 2;
        let mut y = vec![Complex::new(0.0, 0.0); half];
        let i = Complex::new(0.0, 1.0);
        let mut scatter = |q: usize, z: Complex<f64>| {
            if q < half {
                y[q] += z * (Complex::new(1.0, 0.0) + i * grid.twiddles[q]);
            } else {
                y[q - half] += z * (Complex::new(1.0, 0.0) - i * grid.twiddles[q - half]);
            }
        };
        for ((&w, &a), &p) in self
            .omega_rad_s()
            .iter()
            .zip(self.amplitude_m())
            .zip(self.phase_rad())
        {
            if let Some(k) = grid.line(w) {
                let q = k.rem_euclid(big_n as i64) as usize;
                let c = Complex::from_polar(a, p + w * t0);
                scatter(q, 0.5 * c);
                scatter((big_n - q) % big_n, 0.5 * c.conj());
            }
        }
        grid.half_inverse.process(&mut y);
        Ok(y.iter().flat_map(|v| [v.re, v.im]).take(n).collect())
    }
}
