//! Rice superposition of cosines (p1 eqs 1.23–1.25, p2 eq 12).

use pararoll_spectra::Discretisation;
use rand::{Rng, RngExt};

use crate::SynthError;
use pararoll_numeric::{finite, in_range, non_negative, positive};

/// Most samples [`Superposition::sample_record`] returns (800 MB of f64).
pub const MAX_RECORD_SAMPLES: usize = 100_000_000;
/// Most sample-components (samples × cosines) [`Superposition::sample_record`] evaluates.
pub const MAX_RECORD_WORK: f64 = 1e11;

/// How component amplitudes are set from the component variances S(ω_k)Δω_k.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum AmplitudeRule {
    /// A_k = √(2 S(ω_k) Δω_k) (p2 eq 12). p1 eq 1.23 prints 2(SΔω)^½, which would double the
    /// variance of a one-sided spectrum: a cosine of amplitude A has variance A²/2, so
    /// A²/2 = S Δω needs A = √(2 S Δω).
    Fixed,
    /// Rayleigh-distributed R_k with E\[R_k²\] = 2 S(ω_k) Δω_k (p1 eq 1.24): together with the
    /// uniform phases, each component is a Gaussian pair, so the record is a Gaussian process
    /// for any N.
    Rayleigh,
}

/// η(t) = Σ_k A_k cos(ω_k t + ε_k), phases ε_k uniform on (−π, π]; t in s, η in m.
///
/// ```
/// use pararoll_spectra::{Discretisation, PiersonMoskowitz};
/// use pararoll_synth::{AmplitudeRule, Superposition};
/// use rand::SeedableRng;
/// let sea = PiersonMoskowitz::from_hs_tp(4.0, 9.0)?;
/// let bins = Discretisation::equal_energy(&sea, 200)?;
/// let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(7);
/// let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng);
/// assert!((wave.variance_m2() - 1.0).abs() < 1e-9);
/// let record = wave.sample_uniform(0.0, 0.5, 100)?;
/// assert_eq!(record.len(), 100);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Superposition {
    omega_rad_s: Vec<f64>,
    amplitude_m: Vec<f64>,
    phase_rad: Vec<f64>,
}

/// Samples between exact re-evaluations of the rotating phasors of the uniform fast path.
const RESYNC_INTERVAL: usize = 512;

impl Superposition {
    /// Components at the frequencies of `bins` with amplitudes by `rule` and random phases
    /// drawn from `rng` (phase k, then, for Rayleigh, amplitude k).
    pub fn new<R: Rng + ?Sized>(bins: &Discretisation, rule: AmplitudeRule, rng: &mut R) -> Self {
        let n = bins.len();
        let mut amplitude_m = Vec::with_capacity(n);
        let mut phase_rad = Vec::with_capacity(n);
        for &variance in bins.bin_variance_m2() {
            let u: f64 = rng.random();
            phase_rad.push(std::f64::consts::PI * (1.0 - 2.0 * u));
            amplitude_m.push(match rule {
                AmplitudeRule::Fixed => (2.0 * variance).sqrt(),
                AmplitudeRule::Rayleigh => {
                    let v: f64 = rng.random();
                    (-2.0 * variance * (1.0 - v).ln()).sqrt()
                }
            });
        }
        Self {
            omega_rad_s: bins.omega_rad_s().to_vec(),
            amplitude_m,
            phase_rad,
        }
    }

    /// Components given directly: frequencies `omega_rad_s` (rad/s, any order, zero
    /// allowed), amplitudes `amplitude_m` (m, ≥ 0) and phases `phase_rad`.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] for columns of different lengths (parameter `components`)
    /// or a non-finite value or negative amplitude (named by its column).
    pub fn from_components(
        omega_rad_s: Vec<f64>,
        amplitude_m: Vec<f64>,
        phase_rad: Vec<f64>,
    ) -> Result<Self, SynthError> {
        if omega_rad_s.len() != amplitude_m.len() || omega_rad_s.len() != phase_rad.len() {
            return Err(SynthError::OutOfRange {
                name: "components",
                value: omega_rad_s.len() as f64,
                allowed: "frequency, amplitude and phase columns of one length",
            });
        }
        for &w in &omega_rad_s {
            finite("omega_rad_s", w)?;
        }
        for &p in &phase_rad {
            finite("phase_rad", p)?;
        }
        for &a in &amplitude_m {
            non_negative("amplitude_m", a)?;
        }
        Ok(Self::from_parts(omega_rad_s, amplitude_m, phase_rad))
    }

    /// The response of a linear, memoryless-in-frequency system with real gain `gain(ω)` to
    /// this process: each component's amplitude times |gain(ω_k)|, its phase shifted by π
    /// where the gain is negative (e.g. the heave force per unit wave amplitude, or Grim's
    /// effective-wave factor, whose sign changes). Units: those of `gain` times metres.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] (parameter `gain`) where the gain is not finite.
    pub fn filtered(&self, gain: impl Fn(f64) -> f64) -> Result<Self, SynthError> {
        let g: Vec<f64> = self.omega_rad_s.iter().map(|&w| gain(w)).collect();
        for &v in &g {
            in_range("gain", v, .., "a finite gain at every component frequency")?;
        }
        Ok(Self::from_parts(
            self.omega_rad_s.clone(),
            g.iter()
                .zip(&self.amplitude_m)
                .map(|(g, a)| g.abs() * a)
                .collect(),
            g.iter()
                .zip(&self.phase_rad)
                .map(|(g, p)| {
                    if *g < 0.0 {
                        p + std::f64::consts::PI
                    } else {
                        *p
                    }
                })
                .collect(),
        ))
    }

    /// Unchecked assembly for values this crate has already validated.
    pub(crate) fn from_parts(
        omega_rad_s: Vec<f64>,
        amplitude_m: Vec<f64>,
        phase_rad: Vec<f64>,
    ) -> Self {
        Self {
            omega_rad_s,
            amplitude_m,
            phase_rad,
        }
    }

    /// Number of components.
    pub fn len(&self) -> usize {
        self.omega_rad_s.len()
    }

    /// True when there are no components.
    pub fn is_empty(&self) -> bool {
        self.omega_rad_s.is_empty()
    }

    /// Component frequencies, rad/s.
    pub fn omega_rad_s(&self) -> &[f64] {
        &self.omega_rad_s
    }

    /// Component amplitudes, m.
    pub fn amplitude_m(&self) -> &[f64] {
        &self.amplitude_m
    }

    /// Component phases, rad.
    pub fn phase_rad(&self) -> &[f64] {
        &self.phase_rad
    }

    /// Variance of the (ergodic over an infinite record) process, Σ A_k²/2, m².
    pub fn variance_m2(&self) -> f64 {
        self.amplitude_m.iter().map(|a| 0.5 * a * a).sum()
    }

    /// η(t) in m at any time `t_s` (s), by the direct sum.
    pub fn elevation_m(&self, t_s: f64) -> f64 {
        self.omega_rad_s
            .iter()
            .zip(&self.amplitude_m)
            .zip(&self.phase_rad)
            .map(|((w, a), p)| a * (w * t_s + p).cos())
            .sum()
    }

    /// A record of η at t = 0, `dt_s`, … up to `duration_s` inclusive
    /// (⌊duration/dt⌋ + 1 samples) by [`Superposition::sample_uniform`], after checking its
    /// size: at most [`MAX_RECORD_SAMPLES`] samples and [`MAX_RECORD_WORK`]
    /// sample-components, so that a mistyped duration is refused before any allocation.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] naming `duration_s` or `dt_s`, or the size over its limit.
    pub fn sample_record(&self, duration_s: f64, dt_s: f64) -> Result<Vec<f64>, SynthError> {
        positive("dt_s", dt_s)?;
        non_negative("duration_s", duration_s)?;
        let samples = (duration_s / dt_s).floor() + 1.0;
        in_range(
            "samples (duration_s / dt_s + 1)",
            samples,
            ..=MAX_RECORD_SAMPLES as f64,
            "at most 1e8: a longer record needs more memory than it is worth; split it",
        )?;
        in_range(
            "samples × components",
            samples * self.len() as f64,
            ..=MAX_RECORD_WORK,
            "at most 1e11 (minutes of one core): fewer components or samples",
        )?;
        self.sample_uniform(0.0, dt_s, samples as usize)
    }

    /// η at t = `t0_s` + i·`dt_s`, i = 0…`n`−1: the fast path. Each component's phasor is
    /// rotated by e^{iω dt} per sample (no trigonometry in the loop) and re-evaluated exactly
    /// every 512 samples, so the result equals the direct sum to rounding (~1e-12 relative).
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] for a non-finite `t0_s` or a `dt_s` that is not finite and
    /// > 0.
    pub fn sample_uniform(&self, t0_s: f64, dt_s: f64, n: usize) -> Result<Vec<f64>, SynthError> {
        in_range("t0_s", t0_s, .., "any finite time")?;
        positive("dt_s", dt_s)?;
        let m = self.len();
        let (rot_c, rot_s): (Vec<f64>, Vec<f64>) = self
            .omega_rad_s
            .iter()
            .map(|w| ((w * dt_s).cos(), (w * dt_s).sin()))
            .unzip();
        let mut re = vec![0.0; m];
        let mut im = vec![0.0; m];
        let mut out = Vec::with_capacity(n);
        for start in (0..n).step_by(RESYNC_INTERVAL) {
            let t = t0_s + start as f64 * dt_s;
            for k in 0..m {
                let arg = self.omega_rad_s[k] * t + self.phase_rad[k];
                re[k] = self.amplitude_m[k] * arg.cos();
                im[k] = self.amplitude_m[k] * arg.sin();
            }
            for _ in start..(start + RESYNC_INTERVAL).min(n) {
                out.push(re.iter().sum());
                for k in 0..m {
                    let (c, s) = (re[k], im[k]);
                    re[k] = c * rot_c[k] - s * rot_s[k];
                    im[k] = s * rot_c[k] + c * rot_s[k];
                }
            }
        }
        Ok(out)
    }
}
