//! # pararoll-integrate
//!
//! Time steppers for the models of the pararoll chain, on fixed-size stack states (no heap
//! allocation per step), and ensembles of independent realisations.
//!
//! ## Contents
//! - ODEs ([`OdeSystem`]): [`rk4_step`] / [`rk4_integrate`] with a fixed step (order 4), and
//!   [`rk4_step_dyn`] for run-time-sized states;
//!   [`DormandPrince`] 5(4) with adaptive steps, cubic Hermite dense output and event
//!   location (e.g. the first time |roll| reaches 20°).
//! - Itô SDEs ([`SdeSystem`]): [`SdeStepper`] / [`sde_step`] with [`SdeScheme::EulerMaruyama`] (strong ½,
//!   weak 1; strong 1 for additive noise) and [`SdeScheme::AdditiveHeun`] (additive noise:
//!   strong 1, weak 2).
//! - Ensembles: [`Ensemble`] runs realisations on rayon, each with its own generator
//!   [`realisation_rng`]`(seed, index)`, returning results in index order so that anything
//!   combined from them is bit-identical for any thread count; shards for batch systems.
//! - Streaming statistics: [`RunningMoments`], [`StreamingHistogram`], [`Extremes`].
//!
//! Time is in seconds; state units are the model's.
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod dormand_prince;
mod ensemble;
mod error;
mod ode;
mod rk4;
mod sde;
mod statistics;

pub use dormand_prince::{DenseStep, DormandPrince, DpSolution, EventFn};
pub use ensemble::{Ensemble, realisation_rng};
pub use error::IntegrateError;
pub use ode::OdeSystem;
pub use rk4::{Rk4Scratch, rk4_integrate, rk4_step, rk4_step_dyn};
pub use sde::{SdeScheme, SdeStepper, SdeSystem, sde_step};
pub use statistics::{Extremes, RunningMoments, StreamingHistogram};
