//! # pararoll-closure
//!
//! Moment equations of polynomial Itô SDEs (p2 eqs 13–24), closed by neglecting cumulants
//! above a chosen order, and solved transient and steady.
//!
//! ## Contents
//! - [`Polynomial`]: sparse multivariate polynomials (add, multiply, differentiate,
//!   evaluate, display).
//! - [`PolynomialSde`]: dX = a(X) dt + B(X) dW with polynomial drift and a constant or
//!   polynomial B; its
//!   generator L x^c gives d/dt E[X^c] = E[L x^c] (p2 eq 16).
//! - [`ClosedMomentSystem`]: every moment with 1 ≤ |c| ≤ K, higher moments from cumulants of
//!   order ≤ K by a compiled recursion (K = 2 is Gaussian closure). For p2's 8-state system the
//!   counts are 8, 36, 120, 330 per order: 44, 164, 494 equations for K = 2, 3, 4.
//! - Moment ↔ cumulant conversion of any order: [`moments_from_cumulants`],
//!   [`cumulants_from_moments`]; multi-indices [`of_order`], [`up_to_order`].
//! - The crate knows nothing about ships: p2 eq 20 (roll + filter) is built as a
//!   [`PolynomialSde`] by `pararoll-ship` (its `closure` feature: `RollModel::polynomial_sde`,
//!   `RollFilterCoefficients`) from the same definition as its path SDE.
//! - Solving: [`ClosedMomentSystem::transient`] (RK4), [`Transient::average_from`],
//!   [`ClosedMomentSystem::steady_newton`], [`ClosedMomentSystem::diagnose`], and the steady
//!   state with its stability, [`ClosedMomentSystem::steady_state`] ([`SteadyStateOptions`] →
//!   [`SteadyState`] with every [`Root`] and its growth rate).
//!
//! ## Example
//!
//! ```
//! use nalgebra::DMatrix;
//! use pararoll_closure::{ClosedMomentSystem, Polynomial, PolynomialSde};
//! // dX = −θX dt + σ dW (Ornstein–Uhlenbeck): the steady variance is σ²/(2θ) at any order.
//! let (theta, sigma) = (0.5, 0.8);
//! let drift = vec![Polynomial::variable(1, 0).scale(-theta)];
//! let sde = PolynomialSde::new(drift, DMatrix::from_element(1, 1, sigma))?;
//! let sys = ClosedMomentSystem::new(&sde, 2)?;
//! let (m, _) = sys.steady_newton(&[0.0, 1.0])?;
//! let var = m[sys.position(&[2]).unwrap()];
//! assert!((var - sigma * sigma / (2.0 * theta)).abs() < 1e-12);
//! # Ok::<(), pararoll_closure::ClosureError>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod closed_system;
mod error;
mod multi_index;
mod polynomial;
mod sde;
#[cfg(feature = "serde")]
mod sde_table;
mod solve;
mod steady_state;

pub use closed_system::{
    ClosedMomentSystem, MAX_EQUATIONS, Workspace, check_equation_count, equation_count,
};
pub use error::ClosureError;
pub use multi_index::{cumulants_from_moments, moments_from_cumulants, of_order, up_to_order};
pub use polynomial::{Exponents, Polynomial, order};
pub use sde::PolynomialSde;
pub use solve::{Diagnostics, Transient, moment_name};
pub use steady_state::{Root, RootStart, SteadySource, SteadyState, SteadyStateOptions};
