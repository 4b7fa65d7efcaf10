//! Options that choose a spectrum, shared by every subcommand that needs a sea state.

use std::sync::Arc;

use anyhow::{Context, bail};
use clap::{Args, ValueEnum};
use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, SeaSpectrum, Spectrum};

/// The spectrum families the command line offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SpectrumKind {
    /// Pierson–Moskowitz: `--u10`, or `--hs` and `--tp`.
    Pm,
    /// JONSWAP: `--u10` and `--fetch`, or `--hs`, `--tp` [`--gamma`] [`--exact-hs`].
    Jonswap,
    /// ITTC (p2 eq 1): `--hs` (H1/3) and `--t01`.
    Ittc,
}

/// A sea state and how the ship sees it.
#[derive(Debug, Clone, Args)]
pub struct SpectrumArgs {
    /// Spectrum family.
    #[arg(long, value_enum, required = true)]
    pub kind: Option<SpectrumKind>,
    /// Significant wave height Hs (H1/3 for ITTC), m.
    #[arg(long, value_name = "M")]
    pub hs: Option<f64>,
    /// Peak period Tp, s (PM and JONSWAP).
    #[arg(long, value_name = "S")]
    pub tp: Option<f64>,
    /// Mean period T01, s (ITTC).
    #[arg(long, value_name = "S")]
    pub t01: Option<f64>,
    /// JONSWAP peak enhancement factor γ (>= 1) [default: 3.3].
    #[arg(long)]
    pub gamma: Option<f64>,
    /// JONSWAP (Hs, Tp) form: renormalise numerically so that 4√m0 = Hs exactly.
    #[arg(long)]
    pub exact_hs: bool,
    /// Wind speed at 10 m, m/s (wind form of PM; fetch form of JONSWAP).
    #[arg(long, value_name = "M_S")]
    pub u10: Option<f64>,
    /// Fetch, m (JONSWAP fetch form).
    #[arg(long, value_name = "M")]
    pub fetch: Option<f64>,
    /// Ship length L, m: print Grim's effective wave (p2 eqs 2–3) instead of the sea.
    #[arg(long, value_name = "M")]
    pub effective_wave_length: Option<f64>,
    /// Ship speed U, m/s: print the spectrum in encounter frequency (p2 eqs 4–6).
    #[arg(long, value_name = "M_S")]
    pub speed: Option<f64>,
    /// Heading χ from the wave direction, degrees: 180 = head seas, 0 = following seas.
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 180.0,
        allow_hyphen_values = true
    )]
    pub heading: f64,
}

impl SpectrumArgs {
    /// Builds the spectrum these options describe.
    pub fn build(&self) -> anyhow::Result<Arc<dyn Spectrum>> {
        let sea = self.sea().context("invalid sea state")?;
        if !self.heading.is_finite() {
            bail!(
                "--heading {}: allowed a finite angle in degrees (180 head seas, 0 following)",
                self.heading
            );
        }
        let heading_rad = self.heading.to_radians();
        let mut spectrum: Arc<dyn Spectrum> = sea;
        if let Some(length) = self.effective_wave_length {
            spectrum = Arc::new(GrimEffectiveWave::new(spectrum, length, heading_rad)?);
        }
        if let Some(speed) = self.speed {
            spectrum = Arc::new(EncounterSpectrum::new(spectrum, speed, heading_rad)?);
        }
        Ok(spectrum)
    }

    fn sea(&self) -> anyhow::Result<Arc<dyn Spectrum>> {
        let Some(kind) = self.kind else {
            bail!("--kind is required: pm, jonswap or ittc");
        };
        let unused = |names: &[(&str, bool)]| -> anyhow::Result<()> {
            for (name, given) in names {
                if *given {
                    bail!("--{name} does not apply to --kind {kind:?}");
                }
            }
            Ok(())
        };
        let sea = match kind {
            SpectrumKind::Pm => {
                unused(&[
                    ("t01", self.t01.is_some()),
                    ("gamma", self.gamma.is_some()),
                    ("fetch", self.fetch.is_some()),
                    ("exact-hs", self.exact_hs),
                ])?;
                match (self.u10, self.hs, self.tp) {
                    (Some(u10_m_s), None, None) => SeaSpectrum::PiersonMoskowitzWind { u10_m_s },
                    (None, Some(hs_m), Some(tp_s)) => SeaSpectrum::PiersonMoskowitz { hs_m, tp_s },
                    _ => bail!("--kind pm needs either --u10, or --hs and --tp"),
                }
            }
            SpectrumKind::Jonswap => {
                unused(&[("t01", self.t01.is_some())])?;
                match (self.u10, self.fetch, self.hs, self.tp) {
                    (Some(u10_m_s), Some(fetch_m), None, None) => {
                        unused(&[("gamma", self.gamma.is_some()), ("exact-hs", self.exact_hs)])?;
                        SeaSpectrum::JonswapFetch { u10_m_s, fetch_m }
                    }
                    (None, None, Some(hs), Some(tp)) => {
                        SeaSpectrum::jonswap(hs, tp, self.gamma, self.exact_hs)
                    }
                    _ => bail!("--kind jonswap needs either --u10 and --fetch, or --hs and --tp"),
                }
            }
            SpectrumKind::Ittc => {
                unused(&[
                    ("tp", self.tp.is_some()),
                    ("gamma", self.gamma.is_some()),
                    ("u10", self.u10.is_some()),
                    ("fetch", self.fetch.is_some()),
                    ("exact-hs", self.exact_hs),
                ])?;
                match (self.hs, self.t01) {
                    (Some(h13_m), Some(t01_s)) => SeaSpectrum::Ittc { h13_m, t01_s },
                    _ => bail!("--kind ittc needs --hs (H1/3) and --t01"),
                }
            }
        };
        Ok(sea.build()?)
    }
}
