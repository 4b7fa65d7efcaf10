//! # pararoll-ship
//!
//! Roll models of parametric resonance and their stability analysis. Angles in radians, time
//! in seconds, SI units; "p1" and "p2" equation numbers refer to the two reference papers.
//!
//! ## Models
//! - [`DampedMathieu`] (p1 eqs 1.3–1.4) with Floquet multipliers.
//! - [`ParametricPendulum`] (p1 eqs 1.1–1.2), nonlinear.
//! - [`RollModel`] (p2 eqs 18–21, p1 eq 1.28): linear + cubic damping, an odd polynomial or
//!   tabulated GZ and a polynomial or tabulated GM variation, driven by any excitation
//!   ([`DrivenRoll`]) or coupled with a linear filter into one Itô system ([`RollFilterSde`],
//!   8 states for p2's 6th-order filter). The filter is any [`ShapingFilter`]; the `filter`
//!   feature implements it for `pararoll_filter::LinearFilter`, so a Mathieu chart alone does
//!   not pull in the filter fitting (argmin) or the parallel ensembles (rayon).
//! - [`SpringPendulum`] (p1 eq 1.5), its linearisation [`LinearisedSpringPendulum`]
//!   (eq 1.6) with the threshold a_lin (eq 1.7) and [`threshold_wave_amplitude_m`] (eq 1.8).
//! - [`SpringDoublePendulum`] (p1 eqs 1.9–1.12) and [`LinearisedDoublePendulum`] (eq 1.13).
//! - [`run_to_outcome`]: threshold exceedance and capsize as diagnosed outcomes.
//! - With the `serde` feature the models (de)serialise as tables of their parameters
//!   (`[model]` tables of `pararoll simulate`, docs/simulate.md), validated by their
//!   constructors on the way in: a value out of range is refused naming the parameter.
//!
//! ## One definition of p2 eq 20
//! The roll model and its filter are written once, over a [`RollAlgebra`]
//! ([`RollModel::acceleration_in`], [`RollFilterSde::drift_in`]). Evaluated in
//! [`ScalarAlgebra`] it is the one-path SDE; in [`LaneAlgebra`] the SIMD lanes of the
//! ensembles (bit-identical lane by lane); with the `closure` feature, in
//! `PolynomialAlgebra`, the polynomial Itô SDE the moment closure takes
//! (`RollModel::polynomial_sde`, `RollFilterCoefficients`). A change to the model reaches all
//! three by construction.
//!
//! ## Stability
//! - Ince–Strutt charts [`chart_aq`], [`chart_ratio_p`]; [`floquet_threshold`] and the 1-DOF
//!   threshold [`one_dof_threshold`] (p1 §1.2.1).
//! - Mathieu characteristic values [`mathieu_characteristic`].
//! - Random seas: [`StochasticAveraging`], first-order stochastic averaging of the roll
//!   amplitude of a [`RollModel`] driven through ΔGM by a [`ShapingFilter`] (Roberts 1982;
//!   Roberts & Spanos; Dostal & Kreuzer): the stationary amplitude density, E\[φ²\], E\[φ⁴\] and
//!   kurtosis ([`AveragedRoll`], upright below the almost-sure threshold), and the
//!   mean-square and almost-sure thresholds as scales of the filter gain
//!   ([`ExcitationThresholds`]); docs/theory.md, "Stochastic averaging".
//!
//! ## Example
//!
//! ```
//! use pararoll_ship::DampedMathieu;
//! // φ̈ + b φ̇ + (c + d cos ωt) φ = 0 (p1 eq 1.3): GM modulated at twice the roll frequency
//! // (ω = 2√c) grows roll parametrically unless the damping is strong enough.
//! let resonant = DampedMathieu::new(0.01, 1.0, 0.3, 2.0)?;
//! assert!(!resonant.floquet_multipliers().is_stable());
//! let detuned = DampedMathieu::new(0.01, 1.0, 0.3, 3.0)?;
//! assert!(detuned.floquet_multipliers().is_stable());
//! # Ok::<(), pararoll_ship::ShipError>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod characteristic;
mod double_pendulum;
mod error;
mod mathieu;
mod outcome;
mod pendulum;
mod roll;
mod roll_algebra;
#[cfg(feature = "closure")]
mod roll_filter_coefficients;
mod roll_lanes;
#[cfg(feature = "closure")]
mod roll_polynomial;
#[cfg(feature = "serde")]
mod serde_forms;
mod shaping_filter;
mod spring_pendulum;
mod stability_chart;
mod stochastic_averaging;

pub use characteristic::{MathieuFamily, mathieu_characteristic};
pub use double_pendulum::{
    LinearisedDoublePendulum, SpringDoublePendulum, SpringDoublePendulumParams,
};
pub use error::ShipError;
pub use mathieu::{DampedMathieu, FloquetMultipliers};
pub use outcome::{RollOutcome, run_to_outcome};
pub use pendulum::ParametricPendulum;
pub use roll::{
    DrivenRoll, GmVariation, Restoring, RollFilterSde, RollModel, TABLE_ZERO_TOLERANCE,
    check_gz_table,
};
pub use roll_algebra::{LaneAlgebra, RollAlgebra, ScalarAlgebra};
#[cfg(feature = "closure")]
pub use roll_filter_coefficients::{RollFilterCoefficients, RollFilterParams, RollFilterStart};
#[cfg(feature = "closure")]
pub use roll_polynomial::PolynomialAlgebra;
pub use shaping_filter::{MAX_FILTER_ORDER, ShapingFilter};
pub use spring_pendulum::{
    ForcedSpringPendulum, LinearisedSpringPendulum, SpringPendulum, SpringPendulumParams,
    equivalent_pendulum_length_m, threshold_wave_amplitude_m,
};
pub use stability_chart::{
    ChartPoint, chart_aq, chart_ratio_p, floquet_threshold, one_dof_threshold,
};
pub use stochastic_averaging::{
    AMPLITUDE_GRID_INTERVALS, AveragedRoll, ExcitationThresholds, STIFFNESS_FLOOR_FRACTION,
    StochasticAveraging,
};
