//! # pararoll-filter
//!
//! Continuous linear filters that turn white noise into a process with a given spectrum:
//! the step from a sea (or effective-wave) spectrum to the Itô system of p2 eq 20.
//!
//! Conventions: one-sided spectra in m²·s/rad, ω in rad/s, Itô SDEs driven by standard
//! Wiener processes.
//!
//! ## Contents
//! - [`LinearFilter`]: the filter of even order n = 2m with numerator k√π s^m (p2 eqs 7–10,
//!   29–32): spectrum (it implements [`pararoll_spectra::Spectrum`]), transfer function,
//!   poles (p2 eq 11), state space (p2 eq 8), exact stationary covariance (Lyapunov).
//! - Simulation: [`LinearFilter::simulate_euler_maruyama`] and the exact discretisation
//!   [`LinearFilter::exact_discretisation`] (Van Loan); a whole record checked once, its
//!   duration, interval and Euler–Maruyama step, by [`RecordPlan`] ([`SimulationScheme`])
//!   and run by [`LinearFilter::simulate_record`].
//! - Fitting: [`fit_filter`] with [`FitOptions`] under the stability constraint, and
//!   [`fit_objective`] to score any filter the same way.
//! - [`poles_of`]: the roots of a denominator as [`Pole`]s (the linear algebra itself,
//!   Lyapunov and polynomial roots, is `pararoll-numeric`'s).
//! - With the `serde` feature, [`LinearFilter`] (de)serialises as `alpha` and `k`, checked
//!   by [`LinearFilter::new`] on the way in, and [`FitOptions`] as a table defaulting to
//!   [`FitOptions::new`].
//!
//! ## Example
//!
//! ```
//! use pararoll_filter::{FitOptions, fit_filter};
//! use pararoll_spectra::{GrimEffectiveWave, Ittc, SpectralMoments};
//! // p2's 6th-order filter for the effective wave of a 262 m ship in head seas (Table 1).
//! let target = GrimEffectiveWave::new(Ittc::new(5.0, 9.99)?, 262.0, std::f64::consts::PI)?;
//! let fit = fit_filter(&target, FitOptions::new(6))?;
//! assert!(fit.filter.poles().iter().all(|p| p.re < 0.0)); // stable
//! let m0 = SpectralMoments::moment(&target, 0, None)?;
//! assert!((fit.filter.output_variance_m2()? / m0 - 1.0).abs() < 0.05);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod error;
mod fit;
mod linear_filter;
mod poles;
mod quadratic_factors;
mod record_plan;
#[cfg(feature = "serde")]
mod serde_forms;
mod simulation;
mod stationary_sampler;

pub use error::FilterError;
pub use fit::{
    FilterFit, FitOptions, MIN_POLE_DAMPING_RATIO, POLE_FREQUENCY_RANGE, StabilityMargin,
    Weighting, fit_filter, fit_objective,
};
pub use linear_filter::LinearFilter;
pub use poles::{Pole, poles_of};
pub use record_plan::{RecordPlan, SimulationScheme};
pub use simulation::{ExactDiscretisation, MAX_SAMPLES, Recording, Start};
pub use stationary_sampler::StationarySampler;
