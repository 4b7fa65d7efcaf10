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
//! - Random streams for SIMD ensembles: [`PathRng`] (one path's xoshiro256++, the stream of
//!   [`realisation_rng`]) and [`LaneRng`] (W of them in lanes); [`Ziggurat`] standard normals
//!   from either, lane by lane identical to the one-path draws.
//! - Experiments: [`run_path`] steps one path of a model ([`PathStep`]: [`Rk4Path`] for an
//!   ODE, [`SdePath`] for an Itô SDE with the path's own normals) on a [`TimeGrid`] and shows
//!   the observations to an [`Observer`]; observers are plug-ins and tuples of them observe
//!   together ([`BlowUp`], [`StateMoments`], [`RawPowers`], [`SignalMoments`],
//!   [`LargestAbs`], [`LargestAbsOf`], [`FirstPassage`], [`UpCrossings`], [`StateHistogram`],
//!   [`Rows`], and [`Every`] to thin one of them), so a new statistic needs no new stepping
//!   loop.
//! - Streaming statistics: [`RunningMoments`] (and [`RunningMomentsLanes`] for the paths of
//!   one SIMD vector), [`StreamingHistogram`], [`Extremes`] (the first three from
//!   `pararoll-numeric`, re-exported).
//!
//! Time is in seconds; state units are the model's.
//!
//! ## Example
//!
//! ```
//! use std::ops::ControlFlow;
//! use pararoll_integrate::rk4_integrate;
//! // x'' = −x from (1, 0) over one period 2π: back to the start to O(h⁴).
//! let oscillator = |_t: f64, x: &[f64; 2]| [x[1], -x[0]];
//! let steps = 1000;
//! let h = std::f64::consts::TAU / steps as f64;
//! let (_, x) = rk4_integrate(&oscillator, 0.0, [1.0, 0.0], h, steps, |_, _| ControlFlow::Continue(()))?;
//! assert!((x[0] - 1.0).abs() < 1e-10 && x[1].abs() < 1e-10);
//! # Ok::<(), pararoll_integrate::IntegrateError>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod dormand_prince;
mod ensemble;
mod error;
mod experiment;
mod moments_lanes;
mod normal;
mod observers;
mod ode;
mod path_rng;
mod rk4;
mod sde;
mod simd_level;

pub use dormand_prince::{DenseStep, DormandPrince, DpSolution, EventFn};
pub use ensemble::{Ensemble, realisation_rng};
pub use error::IntegrateError;
pub use experiment::{
    MAX_GRID_STEPS, Observer, PathEnd, PathStep, Rk4Path, SdePath, TimeGrid, run_path, whole_steps,
};
pub use moments_lanes::RunningMomentsLanes;
pub use normal::Ziggurat;
pub use observers::{
    BlowUp, Every, FirstPassage, LargestAbs, LargestAbsOf, RawPowers, Rows, SignalMoments,
    StateHistogram, StateMoments, UpCrossings,
};
pub use ode::OdeSystem;
pub use pararoll_numeric::{Extremes, RunningMoments, StreamingHistogram};
pub use path_rng::{LaneRng, PathRng};
pub use rk4::{Rk4Scratch, rk4_integrate, rk4_step, rk4_step_dyn};
pub use sde::{SdeScheme, SdeStepper, SdeSystem, sde_step};
pub use simd_level::SimdLevel;
