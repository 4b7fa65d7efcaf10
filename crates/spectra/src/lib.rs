//! # pararoll-spectra
//!
//! One-sided ocean wave spectra and the transforms that lead from a sea state to the
//! excitation of parametric roll: the first layer of the pararoll chain.
//!
//! ## Conventions
//! - Spectra are **one-sided**: S(ω) ≥ 0 for ω > 0 and the variance is σ² = ∫₀^∞ S(ω) dω.
//! - Frequencies are angular, **ω in rad/s**; densities in **m²·s/rad**; SI units throughout;
//!   g = [`G_M_S2`] (pararoll-numeric's `GRAVITY_M_S2`, 9.81 m/s² as in both reference papers).
//! - Headings χ are measured from the wave direction in radians: χ = π is head seas,
//!   χ = 0 following seas (p2 eq 2).
//! - "p1" is the review of extreme-roll models (eq 1.x), "p2" the linear-filter and moment
//!   equation paper (eq n); equation numbers in the docs refer to them.
//!
//! ## Contents
//! - The [`Spectrum`] trait and its integration hints [`SpectralShape`].
//! - Sea spectra: [`PiersonMoskowitz`] (p1 eq 1.21), [`Jonswap`] (p1 eq 1.22), [`Ittc`]
//!   (p2 eq 1), [`SpectrumSum`], [`TabulatedSpectrum`]; [`SeaSpectrum`] names a family and
//!   its parameters (a `kind`-tagged table with the `serde` feature) and builds it.
//! - Transforms: [`GrimEffectiveWave`] (p2 eqs 2–3), [`EncounterSpectrum`] and
//!   [`encounter_frequency`] (p2 eqs 4–6, every branch in following seas).
//! - Statistics: [`SpectralMoments`] (m0…m4, Hs, T01, Tz, Tp, bandwidth), [`peak_frequency`],
//!   [`CumulativeEnergy`].
//! - Discretisations for synthesis: [`Discretisation`] (uniform, equal energy, random
//!   frequencies from p(ω) = S/σ², p1 eq 1.25).
//! - Quadrature over ω comes from `pararoll-numeric`; its errors arrive here as
//!   [`SpectrumError`]s in rad/s.
//!
//! ```
//! use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, Ittc, SpectralMoments};
//! // p2's sea state: H1/3 = 5 m, T01 = 9.99 s, effective wave of a 262 m ship in head seas.
//! let sea = Ittc::new(5.0, 9.99)?;
//! let effective = GrimEffectiveWave::new(sea, 262.0, std::f64::consts::PI)?;
//! let seen = EncounterSpectrum::new(effective, 0.0, std::f64::consts::PI)?;
//! let m = SpectralMoments::of(&seen, None)?;
//! assert!(m.m0() < sea.variance_m2());
//! # Ok::<(), pararoll_spectra::SpectrumError>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod cumulative;
mod discretisation;
mod encounter;
mod error;
mod grim;
mod hertz;
mod ittc;
mod jonswap;
mod moments;
mod pierson_moskowitz;
mod sea_spectrum;
mod spectrum;
mod sum;
mod tabulated;
mod two_parameter;

pub use cumulative::CumulativeEnergy;
pub use discretisation::{Discretisation, DiscretisationMethod, UNIFORM_DEFAULT_TRUNCATION};
pub use encounter::{EncounterSpectrum, encounter_frequency, froude_number, speed_from_froude_m_s};
pub use error::SpectrumError;
pub use grim::{BEAM_SEAS_COS, GrimEffectiveWave};
pub use hertz::density_per_hz;
pub use ittc::Ittc;
pub use jonswap::{
    JONSWAP_MEAN_GAMMA, JONSWAP_SIGMA_ABOVE_PEAK, JONSWAP_SIGMA_BELOW_PEAK,
    JONSWAP_STANDARD_MAX_GAMMA, Jonswap, JonswapNormalisation,
};
pub use moments::{SpectralMoments, peak_frequency};
pub use pierson_moskowitz::{PM_ALPHA, PM_EXPONENT_COEFFICIENT, PiersonMoskowitz, U19_5_OVER_U10};
pub use sea_spectrum::SeaSpectrum;
pub use spectrum::{SpectralShape, Spectrum};
pub use sum::SpectrumSum;
pub use tabulated::TabulatedSpectrum;

/// Gravitational acceleration g, m/s², the value both reference papers use (p1 after eq 1.21).
pub const G_M_S2: f64 = pararoll_numeric::GRAVITY_M_S2;
