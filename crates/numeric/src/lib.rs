//! # pararoll-numeric
//!
//! The numerical foundation under the pararoll layers, with no knowledge of waves or ships:
//! globally adaptive Gauss–Kronrod (7/15) quadrature on finite and semi-infinite intervals,
//! with breakpoints for kinks and |x − x_b|^-½ singularities and an absolute tolerance for
//! integrals near zero. The spectra crate integrates spectra with it (spectral moments,
//! cumulative energy); the risk crate integrates fitted PDFs; filter and synth integrate
//! autocovariances and band shares.
//!
//! Streaming statistics, mergeable in a fixed order so that ensemble results do not depend on
//! the thread count: [`RunningMoments`], [`StreamingHistogram`], [`Extremes`]. Intervals
//! from independent units (paths or batch means), never from correlated samples:
//! [`mean_interval`] (Student t) and [`jackknife_interval`].
//!
//! Linear interpolation, one definition: [`interpolate_within`] (and
//! [`interpolate_points_within`], [`interpolate_held`]) in a table of increasing abscissae by
//! bisection, [`interpolate_uniform`] in O(1) on a uniform grid.
//!
//! Small linear algebra: [`solve_lyapunov`] (the stationary covariance of a linear SDE) and
//! [`polynomial_roots`] (companion-matrix eigenvalues); [`bracketed_root`], a scalar root inside a
//! sign-change bracket.
//!
//! Fitting: finite-difference Jacobians ([`central_difference_jacobian`],
//! [`forward_difference_jacobian`], with a [`DifferenceStep`] rule) and
//! [`LevenbergMarquardt`] least squares on them; with the `nelder-mead` feature, argmin's
//! Nelder–Mead set up from a start and per-coordinate steps (`nelder_mead`).
//!
//! One validator set for scalar parameters ([`positive`], [`non_negative`], [`finite`],
//! [`at_least`], [`above`], [`in_range`] for any interval, [`count_at_least`] and
//! [`count_within`] for counts) with one error shape, [`OutOfRange`]: each layer's error type
//! has an `OutOfRange { name, value, allowed }` variant and converts from it. The real-valued
//! validators refuse NaN and ±inf whatever their bounds.
//!
//! With the `serde` feature, the module `exact_length` holds the serde helpers that read
//! a fixed-length array of numbers and refuse any other length (`exact_length::array`,
//! `option_array`, `option_rows`).
//!
//! The physical constants g ([`GRAVITY_M_S2`]) and ρ of sea water
//! ([`SEA_WATER_DENSITY_KG_M3`]) live here too, so no layer repeats them.
//!
//! Errors are [`NumericError`]s in the integrand's own unit: a layer that integrates over ω
//! or over roll angle says so in its own error type.
//!
//! ## Example
//!
//! ```
//! use pararoll_numeric::{integrate, integrate_with_breakpoints};
//! // ∫₀^∞ e^{−x} dx = 1, and ∫₀² |1 − x|^-½ dx = 4 with the singular point declared.
//! let i = integrate(|x: f64| (-x).exp(), 0.0, f64::INFINITY, 1e-12)?;
//! assert!((i.value - 1.0).abs() < 1e-12);
//! let j = integrate_with_breakpoints(|x: f64| (1.0 - x).abs().powf(-0.5), 0.0, 2.0, &[1.0], 1e-12)?;
//! assert!((j.value - 4.0).abs() < 1e-10);
//! # Ok::<(), pararoll_numeric::NumericError>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod bracketed_root;
mod companion_filter;
mod constants;
mod error;
#[cfg(feature = "serde")]
pub mod exact_length;
mod finite_difference;
mod levenberg_marquardt;
mod linear_interpolation;
mod lyapunov;
#[cfg(feature = "nelder-mead")]
mod nelder_mead;
mod polynomial_roots;
mod quadrature;
mod statistics;
mod unit_intervals;
mod validate;

pub use bracketed_root::bracketed_root;
pub use companion_filter::{
    companion_noise_row, companion_state_space, companion_stationary_covariance,
};
pub use constants::{GRAVITY_M_S2, SEA_WATER_DENSITY_KG_M3};
pub use error::NumericError;
pub use finite_difference::{
    DifferenceStep, central_difference_jacobian, forward_difference_jacobian,
};
pub use levenberg_marquardt::{LeastSquaresFit, LevenbergMarquardt};
pub use linear_interpolation::{
    interpolate_held, interpolate_points_within, interpolate_uniform, interpolate_within,
};
pub use lyapunov::solve_lyapunov;
#[cfg(feature = "nelder-mead")]
pub use nelder_mead::{NelderMeadOptions, NelderMeadResult, nelder_mead};
pub use polynomial_roots::polynomial_roots;
pub use quadrature::{
    Integral, integrate, integrate_pieces, integrate_with_breakpoints, integrate_with_tolerance,
};
pub use statistics::{Extremes, RunningMoments, StreamingHistogram};
pub use unit_intervals::{
    MeanInterval, jackknife_interval, mean_interval, normal_density, normal_quantile,
    student_t_quantile,
};
pub use validate::{
    OutOfRange, above, at_least, count_at_least, count_within, finite, in_range, non_negative,
    open_probability, positive,
};
