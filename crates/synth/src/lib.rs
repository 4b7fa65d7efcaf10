//! # pararoll-synth
//!
//! Time series of the sea surface (or of Grim's effective wave) from any
//! [`pararoll_spectra::Spectrum`], and their sample statistics: the step from a spectrum to
//! the excitation that drives a ship model.
//!
//! Conventions are those of `pararoll-spectra`: one-sided spectra, ω in rad/s, t in s,
//! elevation in m. Every random choice comes from an explicit [`rand::Rng`]; the same seed
//! gives the same series.
//!
//! ## Contents
//! - [`Superposition`]: Rice's sum of cosines with [`AmplitudeRule::Fixed`] (p2 eq 12) or
//!   [`AmplitudeRule::Rayleigh`] (p1 eq 1.24) amplitudes, on any
//!   [`pararoll_spectra::Discretisation`] (uniform, equal energy, random frequencies of
//!   p1 eq 1.25); evaluable at any t and, fast, on a uniform grid.
//! - [`SampleMoments`]: mean, variance, skewness, kurtosis with standard errors.
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod error;
mod sample_moments;
mod superposition;

pub use error::SynthError;
pub use sample_moments::SampleMoments;
pub use superposition::{AmplitudeRule, Superposition};
