//! `pararoll synth`: a wave record from a spectrum.

use std::io::Write;

use anyhow::Context;
use clap::{Args, ValueEnum};
use pararoll_spectra::Discretisation;
use pararoll_synth::{AmplitudeRule, DisorderedProcess, FftGrid, Superposition};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::spectrum_args::SpectrumArgs;

/// How the record is synthesised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Uniform bins, fixed amplitudes √(2SΔω) (p2 eq 12).
    Fixed,
    /// Uniform bins, Rayleigh amplitudes (p1 eq 1.24).
    Rayleigh,
    /// Frequencies drawn from S/σ² (p1 eq 1.25), fixed amplitudes.
    RandomFrequencies,
    /// Equal-energy bins, fixed amplitudes.
    EqualEnergy,
    /// Equal-energy bins moved onto the record's FFT grid, evaluated by FFT.
    Fft,
    /// Disordered periodic process (p1 eq 1.26), amplitudes fitted to the spectrum.
    Disordered,
}

/// `pararoll synth [spectrum options] --method … --components N --duration S --dt S --seed N`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct SynthCommand {
    #[command(flatten)]
    spectrum: SpectrumArgs,
    /// Synthesis method.
    #[arg(long, value_enum, default_value = "equal-energy")]
    method: Method,
    /// Number of frequency components.
    #[arg(long, default_value_t = 500)]
    components: usize,
    /// Record length, s.
    #[arg(long, default_value_t = 3600.0)]
    duration: f64,
    /// Sample interval, s.
    #[arg(long, default_value_t = 0.5)]
    dt: f64,
    /// Random seed; the same seed gives the same record.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Phase diffusion D of the disordered process, rad²/s.
    #[arg(long, default_value_t = 0.005)]
    diffusion: f64,
}

impl SynthCommand {
    /// Writes the record as CSV `t_s,eta_m`.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let spectrum = self.spectrum.build()?;
        let grid = FftGrid::for_record(self.duration, self.dt).context("invalid record")?;
        let n = ((self.duration / self.dt).floor() as usize).max(1);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(self.seed);
        let k = self.components;
        let eta = match self.method {
            Method::Fixed | Method::Rayleigh => {
                let rule = if self.method == Method::Fixed {
                    AmplitudeRule::Fixed
                } else {
                    AmplitudeRule::Rayleigh
                };
                let bins = Discretisation::uniform(&spectrum, k, None)?;
                Superposition::new(&bins, rule, &mut rng).sample_uniform(0.0, self.dt, n)?
            }
            Method::RandomFrequencies => {
                let bins = Discretisation::random_frequencies(&spectrum, k, &mut rng)?;
                Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng)
                    .sample_uniform(0.0, self.dt, n)?
            }
            Method::EqualEnergy => {
                let bins = Discretisation::equal_energy(&spectrum, k)?;
                Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng)
                    .sample_uniform(0.0, self.dt, n)?
            }
            Method::Fft => {
                let bins = Discretisation::equal_energy(&spectrum, k)?;
                Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng)
                    .snapped_to(&grid)
                    .sample_fft(0.0, &grid, n)?
            }
            Method::Disordered => {
                let bins = Discretisation::uniform(&spectrum, k, None)?;
                DisorderedProcess::fitted(&spectrum, &bins, self.diffusion)?
                    .sample_uniform(self.dt, n, &mut rng)?
            }
        };
        writeln!(out, "t_s,eta_m")?;
        for (j, x) in eta.iter().enumerate() {
            writeln!(out, "{},{}", j as f64 * self.dt, x)?;
        }
        Ok(())
    }
}
