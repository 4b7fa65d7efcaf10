//! # pararoll-synth
//!
//! Time series of the sea surface (or of Grim's effective wave) from any
//! [`pararoll_spectra::Spectrum`], and the signal analysis that measures them back: the step
//! from a spectrum to the excitation that drives a ship model.
//!
//! Conventions are those of `pararoll-spectra`: one-sided spectra, ω in rad/s, t in s,
//! elevation in m. Every random choice comes from an explicit [`rand::Rng`]; the same seed
//! gives the same series.
//!
//! ## Contents
//! - [`Superposition`]: Rice's sum of cosines with [`AmplitudeRule::Fixed`] (p2 eq 12) or
//!   [`AmplitudeRule::Rayleigh`] (p1 eq 1.24) amplitudes on any
//!   [`pararoll_spectra::Discretisation`] (uniform, equal energy, random frequencies of
//!   p1 eq 1.25), or on components of your own; evaluable at any t, on a uniform grid by
//!   phasor rotation, or by FFT on an [`FftGrid`].
//! - [`DisorderedProcess`]: cosines with diffusing phases (p1 eq 1.26), its spectrum and
//!   fitted amplitudes.
//! - [`SeaStateChain`] and [`NonStationarySea`]: Markov switching between sea states
//!   (p1 §1.5.3) without jumps in elevation.
//! - [`DiscreteArma`]: ARMA(P, Q) recursions (p1 eq 1.27), fitted to a spectrum by
//!   [`yule_walker`] (its autocovariance by quadrature, then Levinson–Durbin).
//! - [`NonMemoryTransform`]: pointwise polynomial or tabulated maps (p2 §2).
//! - Signal analysis: [`WelchPsd`], [`SampleMoments`], [`HistogramDensity`].
//!
//! ## Example
//!
//! ```
//! use pararoll_spectra::{Discretisation, PiersonMoskowitz};
//! use pararoll_synth::{AmplitudeRule, Superposition};
//! use rand::SeedableRng;
//! // An hour of a 4 m, 10 s sea at 2 Hz from 500 equal-energy cosines (p2 eq 12).
//! let sea = PiersonMoskowitz::from_hs_tp(4.0, 10.0)?;
//! let bins = Discretisation::equal_energy(&sea, 500)?;
//! let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
//! let eta = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng).sample_record(3600.0, 0.5)?;
//! let var = eta.iter().map(|x| x * x).sum::<f64>() / eta.len() as f64;
//! assert!((var / 1.0 - 1.0).abs() < 0.15); // (Hs/4)² = 1 m²
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod arma;
mod disordered;
mod error;
mod fft_synthesis;
mod histogram;
mod markov;
mod nonstationary;
mod sample_moments;
mod superposition;
mod transform;
mod welch;
mod yule_walker;

pub use arma::DiscreteArma;
pub use disordered::DisorderedProcess;
pub use error::SynthError;
pub use fft_synthesis::FftGrid;
pub use histogram::HistogramDensity;
pub use markov::{SeaStateChain, Stay};
pub use nonstationary::NonStationarySea;
pub use sample_moments::SampleMoments;
pub use superposition::{AmplitudeRule, MAX_RECORD_SAMPLES, MAX_RECORD_WORK, Superposition};
pub use transform::NonMemoryTransform;
pub use welch::{WelchOptions, WelchPsd, Window};
pub use yule_walker::{YuleWalkerFit, yule_walker};
