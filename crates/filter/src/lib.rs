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
//!   [`LinearFilter::exact_discretisation`] (Van Loan).
//! - Fitting: [`fit_filter`] with [`FitOptions`] under the stability constraint, and
//!   [`fit_objective`] to score any filter the same way.
//! - Discrete AR models by Yule–Walker: [`yule_walker`].
//! - Small linear-algebra pieces: [`solve_lyapunov`], [`polynomial_roots`].
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod error;
mod fit;
mod linear_filter;
mod lyapunov;
mod poles;
mod quadratic_factors;
mod simulation;
mod stationary_sampler;
mod yule_walker;

pub use error::FilterError;
pub use fit::{FilterFit, FitOptions, Weighting, fit_filter, fit_objective};
pub use linear_filter::LinearFilter;
pub use lyapunov::solve_lyapunov;
pub use poles::{Pole, polynomial_roots};
pub use simulation::{ExactDiscretisation, Recording, Start};
pub use stationary_sampler::StationarySampler;
pub use yule_walker::{YuleWalkerFit, yule_walker};
