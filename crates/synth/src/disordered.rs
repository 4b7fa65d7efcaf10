//! The disordered periodic process (p1 eq 1.26): cosines whose phases diffuse.

use pararoll_spectra::{Discretisation, Spectrum};
use rand::{Rng, RngExt};
use rand_distr::{Distribution, StandardNormal};

use crate::SynthError;
use pararoll_numeric::{count_at_least, positive};

/// y(t) = Σ B_k cos(ω_k t + ν_k(t)) with independent phase diffusions
/// ν_k(t) = ν_k(0) + √(2D) W_k(t), ν_k(0) uniform, W_k standard Wiener processes (p1 eq 1.26).
///
/// Each line is broadened: its autocovariance is (B_k²/2) cos(ω_k τ) e^{−D|τ|}, so the
/// one-sided spectrum of y is the continuous sum of Lorentzians
/// S_y(ω) = Σ (B_k²/2)(1/π)[D/(D² + (ω − ω_k)²) + D/(D² + (ω + ω_k)²)],
/// D in rad²/s (the phase variance grows as 2Dt). [`DisorderedProcess::fitted`] chooses B_k ≥ 0
/// so that S_y matches a target S in least squares on a grid: no choice reproduces S
/// exactly, since every line has a width D.
#[derive(Debug, Clone, PartialEq)]
pub struct DisorderedProcess {
    omega_rad_s: Vec<f64>,
    amplitude_m: Vec<f64>,
    diffusion_rad2_s: f64,
}

impl DisorderedProcess {
    /// Lines at the frequencies of `bins` with B_k = √(2 S(ω_k) Δω_k), the naive amplitudes.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] unless `diffusion_rad2_s` is finite and > 0.
    pub fn naive(bins: &Discretisation, diffusion_rad2_s: f64) -> Result<Self, SynthError> {
        Ok(Self {
            omega_rad_s: bins.omega_rad_s().to_vec(),
            amplitude_m: bins
                .bin_variance_m2()
                .iter()
                .map(|v| (2.0 * v).sqrt())
                .collect(),
            diffusion_rad2_s: positive("diffusion_rad2_s", diffusion_rad2_s)?,
        })
    }

    /// Lines at the frequencies of `bins` with amplitudes fitted to `target`: B_k² ≥ 0
    /// minimise Σ_j (S_y(ω_j) − S(ω_j))² over 4N grid points spanning the bins, by
    /// multiplicative non-negative least-squares updates (500 iterations from the naive
    /// amplitudes).
    ///
    /// # Errors
    /// As [`DisorderedProcess::naive`].
    pub fn fitted<S: Spectrum + ?Sized>(
        target: &S,
        bins: &Discretisation,
        diffusion_rad2_s: f64,
    ) -> Result<Self, SynthError> {
        let mut process = Self::naive(bins, diffusion_rad2_s)?;
        let w = &process.omega_rad_s;
        let (lo, hi) = (w[0], w[w.len() - 1]);
        let pad = 3.0 * process.diffusion_rad2_s;
        let m = 4 * w.len();
        let grid: Vec<f64> = (0..m)
            .map(|j| {
                (lo - pad).max(0.0) + (hi + pad - (lo - pad).max(0.0)) * (j as f64 + 0.5) / m as f64
            })
            .collect();
        let s: Vec<f64> = grid.iter().map(|&x| target.density(x)).collect();
        // Design matrix L[j][k] = line shape of line k at grid point j per unit B²/2.
        let d = process.diffusion_rad2_s;
        let l: Vec<Vec<f64>> = grid
            .iter()
            .map(|&x| w.iter().map(|&wk| lorentz_pair(x, wk, d)).collect())
            .collect();
        let mut x: Vec<f64> = process.amplitude_m.iter().map(|b| 0.5 * b * b).collect();
        let lt_s: Vec<f64> = (0..w.len())
            .map(|k| (0..m).map(|j| l[j][k] * s[j]).sum())
            .collect();
        for _ in 0..500 {
            let fit: Vec<f64> = l
                .iter()
                .map(|row| row.iter().zip(&x).map(|(a, b)| a * b).sum())
                .collect();
            for k in 0..w.len() {
                let lt_fit: f64 = (0..m).map(|j| l[j][k] * fit[j]).sum();
                if lt_fit > 0.0 {
                    x[k] *= lt_s[k] / lt_fit;
                }
            }
        }
        process.amplitude_m = x.iter().map(|v| (2.0 * v).sqrt()).collect();
        Ok(process)
    }

    /// Line amplitudes B_k, m.
    pub fn amplitude_m(&self) -> &[f64] {
        &self.amplitude_m
    }

    /// Line frequencies ω_k, rad/s.
    pub fn omega_rad_s(&self) -> &[f64] {
        &self.omega_rad_s
    }

    /// Variance Σ B_k²/2, m².
    pub fn variance_m2(&self) -> f64 {
        self.amplitude_m.iter().map(|b| 0.5 * b * b).sum()
    }

    /// The process's own one-sided spectrum S_y(ω), m²·s/rad.
    pub fn density(&self, omega_rad_s: f64) -> f64 {
        self.omega_rad_s
            .iter()
            .zip(&self.amplitude_m)
            .map(|(&wk, &b)| 0.5 * b * b * lorentz_pair(omega_rad_s, wk, self.diffusion_rad2_s))
            .sum()
    }

    /// A realisation on t = j·dt, j = 0…n−1: the phases take exact Brownian increments
    /// √(2D dt)·N(0, 1) each step.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] unless `dt_s` is finite and > 0, and for n = 0.
    pub fn sample_uniform<R: Rng + ?Sized>(
        &self,
        dt_s: f64,
        n: usize,
        rng: &mut R,
    ) -> Result<Vec<f64>, SynthError> {
        let dt = positive("dt_s", dt_s)?;
        let n = count_at_least("samples", n, 1, "at least 1")?;
        let mut phase: Vec<f64> = self
            .omega_rad_s
            .iter()
            .map(|_| std::f64::consts::PI * (1.0 - 2.0 * rng.random::<f64>()))
            .collect();
        let kick = (2.0 * self.diffusion_rad2_s * dt).sqrt();
        let mut out = Vec::with_capacity(n);
        for j in 0..n {
            let t = j as f64 * dt;
            let mut y = 0.0;
            for k in 0..phase.len() {
                y += self.amplitude_m[k] * (self.omega_rad_s[k] * t + phase[k]).cos();
                let e: f64 = StandardNormal.sample(rng);
                phase[k] += kick * e;
            }
            out.push(y);
        }
        Ok(out)
    }
}

/// One-sided spectrum per unit variance of a line at `wk` broadened by phase diffusion `d`.
fn lorentz_pair(w: f64, wk: f64, d: f64) -> f64 {
    let a = w - wk;
    let b = w + wk;
    (d / (d * d + a * a) + d / (d * d + b * b)) / std::f64::consts::PI
}

#[cfg(test)]
mod tests {
    use super::*;
    use pararoll_spectra::PiersonMoskowitz;

    #[test]
    fn line_shape_integrates_to_one() {
        let (wk, d) = (0.6, 0.02);
        let i = pararoll_numeric::integrate(|w| lorentz_pair(w, wk, d), 0.0, f64::INFINITY, 1e-10)
            .unwrap();
        assert!((i.value - 1.0).abs() < 1e-8, "{}", i.value);
    }

    #[test]
    fn fitting_improves_on_the_naive_amplitudes() {
        let sea = PiersonMoskowitz::from_hs_tp(4.0, 9.0).unwrap();
        let bins = Discretisation::uniform(&sea, 60, None).unwrap();
        let d = 0.02;
        let naive = DisorderedProcess::naive(&bins, d).unwrap();
        let fitted = DisorderedProcess::fitted(&sea, &bins, d).unwrap();
        let err = |p: &DisorderedProcess| -> f64 {
            (0..400)
                .map(|j| 0.3 + 1.2 * j as f64 / 400.0)
                .map(|w| (p.density(w) - sea.density(w)).powi(2))
                .sum()
        };
        assert!(
            err(&fitted) < err(&naive),
            "{} vs {}",
            err(&fitted),
            err(&naive)
        );
    }
}
