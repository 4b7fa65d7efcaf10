//! # pararoll-assess
//!
//! The parametric-roll chain as a library, for the shells (CLI, reproduction, Python) to call
//! rather than re-implement. SI units; angles in radians unless a name says `_deg`; one-sided
//! spectra.
//!
//! ## Contents
//! - [`Assessment`]: one ship, its sea states (or a scatter diagram) and the analysis, read
//!   from TOML ([`Assessment::from_toml_str`], docs/assess.md) and run by
//!   [`Assessment::run`] → [`AssessmentResult`]: per sea state Grim's effective wave in
//!   encounter frequency (p2 eqs 2–6), the 6th-order filter (eqs 7–11), the closure moments
//!   (eqs 13–24), the Monte Carlo of the 8-state SDE (eq 20), the type-2 PDF (eqs 26–28) and
//!   Poisson rates (p1 eq 1.31); over the sea states the operational rate and risk. The crate
//!   opens no file: the hull file a spec names is read by the shell into [`ResolvedInputs`]
//!   ([`ResolvedInputs::read_with`] takes the shell's reader).
//! - [`RollShip`]: what the roll model of p2 eqs 18–21 needs of a ship, checked once from
//!   [`RollShipParams`] (an invalid ship cannot exist), and the one place that turns it into
//!   the path model ([`RollShip::roll_model`]) and the polynomial SDE
//!   ([`RollShip::roll_filter_coefficients`]); [`ShipSpec::roll_ship`] makes it from a hull,
//!   tables or polynomials.
//! - [`RollEnsemble`]: the Monte Carlo of the roll + filter system in SIMD lanes, streaming
//!   and bit-identical for any thread count and sharding ([`Realisations`]), observed by
//!   plug-ins: any [`LaneObserver`] or tuple of them ([`RollEnsemble::fold_with`],
//!   [`RollEnsemble::run_with`]), each instance monomorphised into the stepping loop. The
//!   standard set ([`RollPathObservers`], what [`RollEnsemble::run`] keeps in a
//!   [`RollPath`]): [`RollSummaryObserver`] (the roll's moments, largest value, half-path
//!   mean squares), [`StateMomentsObserver`], [`RollPowersObserver`],
//!   [`RollHistogramObserver`] ([`RollHistogram`]), [`ThresholdObserver`] (entries, declustered
//!   exceedance clusters with their peaks for a tail fit, first entries) and
//!   [`RollTraceObserver`].
//! - [`RollEnsemble::run_superposition`]: the same ensemble and observers with the filter
//!   replaced by a synthesised record per path ([`SuperpositionWave`], p2 §4.2's
//!   superposition Monte Carlo), stepped by RK4.
//! - [`run_stationary`]: the stationary protocol ([`Protocol`], [`StationaryOptions`] →
//!   [`StationaryRun`] with a [`Stationarity`] verdict): a random small start, a burn-in from
//!   the system's time scales ([`burn_in_s`]), paths added until the interval of E\[X1²\] from
//!   independent paths ([`e_x1_sq_interval`]) meets its target, and a two-halves check.
//! - The statistics of any [`RollEnsembleResult`], with intervals from the paths as
//!   independent units at [`INTERVAL_CONFIDENCE`]: [`time_average_intervals`] (the rows of p2
//!   Tables 4–6), [`roll_power_interval`] (E\[X1ᵏ\]), [`e_x1_sq_interval`] and
//!   [`kurtosis_interval`] (the jackknife over paths).
//! - [`SimulationSpec`]: one simulation of a model of either paper (p1's Mathieu equation,
//!   parametric pendulum, spring-pendulum and spring–double pendulum; p2's roll model under a
//!   regular wave or the 6th-order filter), read and checked from TOML
//!   ([`SimulationSpec::from_toml_str`], docs/simulate.md) and run by [`SimulationSpec::run`]
//!   → [`Simulation`]: each model's experiment described to the runners
//!   (`pararoll_integrate::run_path`, [`RollEnsemble`]), what `pararoll simulate` prints.
//! - [`SpringPendulumVessel`]: p1's heave–roll spring-pendulum (p1 eqs 1.5–1.8) with its
//!   parameters and its heave force from a hull mesh, for a vessel whose effective parameters
//!   are not public (the stand-in of p1 Figs 1.5, 1.8–1.10); [`RollShip::roll_model_with_hull_gm`],
//!   the 1-DOF roll with the hull's own ΔGM curve as a table.
//! - [`reject_non_finite`]: TOML's `nan` and `inf` refused by path, for every config reader.
//! - [`threshold_map`]: the significant wave height at which roll turns mean-square unstable,
//!   against mean period and speed, from the moment system's growth rate about the upright
//!   state ([`ThresholdMapSpec`] → [`ThresholdCell`]s).
//!
//! ```
//! use pararoll_assess::{RollShipParams, ThresholdMapSpec, threshold_map};
//! let ship = RollShipParams {
//!     lpp_m: 262.0, gm_m: 1.965, roll_period_s: 25.1, beta1_per_s: 3.64e-3, beta3_s_per_rad2: 4.25,
//!     gamma: [1.0, 0.961, -1.625, 0.367, 0.0202], rho: vec![0.610, 0.031, -0.0030, -0.00013],
//! }
//! .check()?;
//! let spec = ThresholdMapSpec { closure_order: 2, ..ThresholdMapSpec::new(ship, vec![10.0], vec![0.0]) };
//! let cells = threshold_map(&spec, None)?;
//! assert!(cells[0].hs_threshold_m.unwrap() > 0.5);
//! # Ok::<(), pararoll_assess::AssessError>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod analysis_spec;
mod assessment;
mod assessment_result;
mod ensemble_intervals;
mod error;
mod field_check;
mod lane_observer;
mod moment_observers;
mod resolved_inputs;
mod roll_ensemble;
mod roll_ensemble_params;
mod roll_ensemble_result;
mod roll_histogram;
mod roll_ship;
mod roll_trace_observer;
mod scatter_toml;
mod sea_state;
mod sea_state_spec;
mod ship_restoring;
mod ship_spec;
mod simulation;
mod simulation_spec;
mod spec;
mod spring_pendulum_vessel;
mod stationary_protocol;
mod superposition_ensemble;
mod threshold_map;
mod threshold_observer;
mod toml_numbers;

pub use analysis_spec::{AnalysisSpec, MAX_THRESHOLDS};
pub use assessment::Progress;
pub use assessment_result::{
    AssessmentResult, AveragingSummary, ClosureSummary, FilterSummary, MonteCarloSummary,
    OperationalRisk, PdfSummary, SeaStateFailure, SeaStateResult, ShipSummary, ThresholdResult,
};
pub use ensemble_intervals::{
    INTERVAL_CONFIDENCE, e_x1_sq_interval, kurtosis_interval, path_mean_squares,
    roll_power_interval, time_average_intervals,
};
pub use error::AssessError;
pub use lane_observer::{LaneObservation, LaneObserver};
pub use moment_observers::{
    RollPowersObserver, RollSummary, RollSummaryGroup, RollSummaryObserver, StateMomentsObserver,
};
pub use pararoll_integrate::SimdLevel;
/// The SIMD library of [`LaneObserver`]'s vectors (`pulp::Simd`), re-exported so that a
/// plug-in observer uses the same version.
pub use pulp;
pub use resolved_inputs::ResolvedInputs;
pub use roll_ensemble::{LANES, Realisations, RollEnsemble};
pub use roll_ensemble_params::{
    FilterStart, MAX_PATH_STEPS, MAX_REALISATIONS, P2_DT_S, RollEnsembleParams,
};
pub use roll_ensemble_result::{RollEnsembleResult, RollPath, RollPathObservers};
pub use roll_histogram::{RollHistogram, RollHistogramObserver};
pub use roll_ship::{FILTER_ORDER, ROLL_FILTER_STATES, RollShip, RollShipParams};
pub use roll_trace_observer::RollTraceObserver;
pub use sea_state_spec::{SeaStateKind, SeaStateSpec};
pub use ship_restoring::RestoringProvenance;
pub use ship_spec::{MeshScale, ShipSpec};
pub use simulation::{SimulatedRealisation, Simulation};
pub use simulation_spec::{
    ExcitationSpec, MAX_RECORDED_ROWS, ModelSpec, ModelTable, RollKeys, SimulationKeys,
    SimulationOutput, SimulationSpec, Start,
};
pub use spec::{Assessment, MAX_SEA_STATES};
pub use spring_pendulum_vessel::SpringPendulumVessel;
pub use stationary_protocol::{
    BURN_IN_TIME_CONSTANTS, HALVES_CHECK_CONFIDENCE, MAX_BURN_IN_S, MIN_PATHS, Protocol,
    Stationarity, StationaryOptions, StationaryRun, TimeScales, burn_in_s, halves_difference,
    run_stationary,
};
pub use superposition_ensemble::{MAX_SUPERPOSITION_SAMPLES, SuperpositionWave};
pub use threshold_map::{
    ALMOST_SURE_OVER_MEAN_SQUARE_HS, MAX_MAP_ESTIMATED_S, ThresholdCell, ThresholdMapSpec,
    estimated_cell_seconds, threshold_map,
};
pub use threshold_observer::{ThresholdGroup, ThresholdLane, ThresholdObserver, ThresholdPath};
pub use toml_numbers::{first_non_finite, reject_non_finite};
