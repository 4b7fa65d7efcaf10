//! What an assessment returns: per sea state the filter, the closure moments, the Monte Carlo
//! moments, the fitted roll PDF and the threshold rates, and over the sea states the
//! operational rate and risk. Serialises to the `result.json` of docs/assess.md.

use pararoll_risk::FittedPdf;
use serde::Serialize;

use crate::roll_histogram::RollHistogram;

/// The whole result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AssessmentResult {
    /// The ship as the roll model saw it.
    pub ship: ShipSummary,
    /// Exposure of the risks, h.
    pub exposure_h: f64,
    /// One entry per sea state that succeeded, in the order of the assessment (each names its
    /// index in `sea_state`).
    pub sea_states: Vec<SeaStateResult>,
    /// The sea states that failed, each with its stage and reason: diagnosed blanks, counted
    /// in the operational rate with a rate of zero (see [`OperationalRisk::lower_bound`]).
    pub failed_sea_states: Vec<SeaStateFailure>,
    /// Rate and risk over the sea states weighted by their probabilities, per threshold.
    pub operational: Vec<OperationalRisk>,
    /// Wall time of the run, s.
    pub elapsed_s: f64,
    /// Wall time of the Monte Carlo phase alone (all sea states' ensembles), s; the rest of
    /// `elapsed_s` is the filter fits, closures, PDF fits and rates.
    pub monte_carlo_s: f64,
    /// Path-steps the Monte Carlo took over the sea states that succeeded (realisations ×
    /// (burn-in + duration) / dt each).
    pub monte_carlo_path_steps: f64,
}

/// A sea state that gave no result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaStateFailure {
    /// Index of the sea state.
    pub sea_state: usize,
    /// Spectrum family.
    pub kind: String,
    /// Significant wave height, m.
    pub hs: Option<f64>,
    /// Peak period, s.
    pub tp: Option<f64>,
    /// Mean period, s.
    pub t01: Option<f64>,
    /// Probability (weight) it had in the operational rate.
    pub probability: f64,
    /// Where it failed: "filter fit", "Monte Carlo" or "rates and PDF".
    pub stage: &'static str,
    /// Why.
    pub reason: String,
}

impl SeaStateFailure {
    pub(crate) fn new(
        index: usize,
        state: &crate::SeaStateSpec,
        stage: &'static str,
        error: &crate::AssessError,
    ) -> Self {
        Self {
            sea_state: index,
            kind: state.kind().name().into(),
            hs: state.hs_m(),
            tp: state.tp_s(),
            t01: state.t01_s(),
            probability: state.probability(),
            stage,
            reason: error.to_string(),
        }
    }
}

/// The ship's roll-model parameters and where the restoring came from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShipSummary {
    /// "sections", "mesh", "tables" or "polynomials" (mixed as "a + b").
    pub restoring_from: String,
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Calm-water GM, m.
    pub gm_m: f64,
    /// KG, m, when a hull gave it.
    pub kg_m: Option<f64>,
    /// γ1…γ9 of GZ/GM (p2 eq 18).
    pub gamma: [f64; 5],
    /// ρ1…ρN of ΔGM, m (p2 eq 19).
    pub rho: Vec<f64>,
    /// Natural roll frequency, rad/s.
    pub omega0_rad_s: f64,
}

impl ShipSummary {
    /// The roll model's ship, with no restoring provenance (`restoring_from` empty, no KG).
    pub(crate) fn of(ship: &crate::RollShip) -> Self {
        Self {
            restoring_from: String::new(),
            lpp_m: ship.lpp_m(),
            gm_m: ship.gm_m(),
            kg_m: None,
            gamma: ship.gamma(),
            rho: ship.rho().to_vec(),
            omega0_rad_s: ship.omega0_rad_s(),
        }
    }
}

/// One sea state's results.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaStateResult {
    /// Index of the sea state.
    pub sea_state: usize,
    /// Spectrum family.
    pub kind: String,
    /// Significant wave height, m.
    pub hs: Option<f64>,
    /// Peak period, s.
    pub tp: Option<f64>,
    /// Mean period, s.
    pub t01: Option<f64>,
    /// Probability (weight) in the operational rate.
    pub probability: f64,
    /// The 6th-order filter fitted to the encountered effective wave (p2 eqs 7–11).
    pub filter: FilterSummary,
    /// The closure moments (p2 eqs 13–24).
    pub closure: ClosureSummary,
    /// Stochastic averaging of the roll amplitude (docs/theory.md).
    pub averaging: AveragingSummary,
    /// The Monte Carlo of the 8-state SDE (p2 eq 20).
    pub monte_carlo: MonteCarloSummary,
    /// The type-2 PDF (p2 eq 26) fitted to the Monte Carlo moments, if the fit succeeded.
    pub pdf_type2: Option<PdfSummary>,
    /// Rates and risks per threshold.
    pub thresholds: Vec<ThresholdResult>,
    /// Histogram of the Monte Carlo roll (not serialised).
    #[serde(skip)]
    pub histogram: RollHistogram,
    /// The fitted PDF itself (not serialised).
    #[serde(skip)]
    pub pdf: Option<FittedPdf>,
}

/// The fitted filter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FilterSummary {
    /// Denominator coefficients α0…α5.
    pub alpha: Vec<f64>,
    /// Gain k.
    pub k: f64,
    /// Relative L2 error of the fitted spectrum on its band.
    pub relative_l2_error: f64,
    /// True when the fit presses on the filter's stability margin (`FilterFit::margin`): the
    /// free optimum was marginally stable or degenerate, and this is the constrained fit.
    pub at_stability_margin: bool,
}

/// The closure's steady state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClosureSummary {
    /// Closure order K.
    pub order: usize,
    /// Number of moment equations.
    pub equations: usize,
    /// True if the steady state is a stable root of the closed equations.
    pub stable_root: bool,
    /// How the steady state was found, or why none was.
    pub state: String,
    /// E\[X1²\], rad², absent when no steady state was found.
    pub e_x1_sq_rad2: Option<f64>,
    /// The largest growth rate of the moments about the upright state, 1/s (> 0: roll is
    /// mean-square unstable; its inverse is the slowest time scale near the threshold).
    pub upright_growth_rate_per_s: Option<f64>,
    /// The largest growth rate at the steady state, 1/s (< 0 at a stable root).
    pub growth_rate_per_s: Option<f64>,
}

/// The stationary roll by stochastic averaging of its amplitude (pararoll-ship's
/// `StochasticAveraging`): first order in damping and excitation; fast, but near the
/// threshold as approximate as the closure (docs/theory.md).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AveragingSummary {
    /// `rolling`, `upright` (the almost-sure exponent is ≤ 0: no stationary roll), or why it
    /// failed.
    pub state: String,
    /// E\[X1²\] = E\[A²\]/2, rad² (0 when upright; absent when it failed).
    pub e_x1_sq_rad2: Option<f64>,
    /// The almost-sure growth exponent of the amplitude at A → 0, 1/s.
    pub lyapunov_exponent_per_s: Option<f64>,
    /// Whether E\[X1²\] agrees with the stationary Monte Carlo, as
    /// [`MonteCarloSummary::closure_within_interval`] says it.
    pub within_interval: Option<bool>,
}

/// The Monte Carlo moments, with intervals from independent paths.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloSummary {
    /// The protocol run: `stationary` or `p2`.
    pub protocol: crate::Protocol,
    /// Realisations (paths) run: under the stationary protocol as many as its target needed.
    pub realisations: usize,
    /// Observed length of each, s.
    pub duration_s: f64,
    /// Unobserved burn-in before it, s (0 under p2's protocol).
    pub burn_in_s: f64,
    /// E\[X1²\], rad², over all observations.
    pub e_x1_sq_rad2: f64,
    /// Its 95 % interval from the spread between paths (Student t), rad², its lower end at
    /// least 0 (a mean square).
    pub e_x1_sq_95: Option<[f64; 2]>,
    /// E\[X1⁴\]/E\[X1²\]² (3 for a Gaussian); `None` (null) for a roll that stays 0.
    pub kurtosis: Option<f64>,
    /// Its 95 % interval, by the jackknife over paths, its lower end at least 1 (no
    /// distribution has a kurtosis below 1).
    pub kurtosis_95: Option<[f64; 2]>,
    /// Stationary protocol's verdict (`stationary`, `upright` or `not_stationary` with its
    /// reason); absent under p2's protocol, whose statistics carry the start.
    pub stationarity: Option<crate::Stationarity>,
    /// Second half minus first half of each path's mean φ², averaged over paths, with its 99 %
    /// interval, rad²: the batch-means check of stationarity.
    pub halves_difference_rad2: Option<[f64; 3]>,
    /// Whether the closure's E\[X1²\] agrees with the stationary Monte Carlo: inside its 95 %
    /// interval where it rolls, at most its upper bound where it decayed to upright; absent
    /// without a stationary verdict or a closure value. `false` flags a sea state where the
    /// fast method cannot be trusted.
    pub closure_within_interval: Option<bool>,
}

/// The fitted type-2 PDF.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PdfSummary {
    /// d1…d4.
    pub d: [f64; 4],
    /// The fit's objective at the optimum.
    pub objective: f64,
}

/// Rate and risk of one threshold in one sea state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThresholdResult {
    /// Threshold, deg.
    pub threshold_deg: f64,
    /// Entries of the Monte Carlo roll into |φ| > c (raw up-crossings, bursts and all).
    pub mc_entries: usize,
    /// Raw entries per hour, 1/h: not a rate of independent events.
    pub entry_rate_per_h: f64,
    /// Exceedance clusters (entries declustered by runs of two roll periods).
    pub clusters: usize,
    /// Extremal index θ = clusters / entries (1: isolated entries; 1/θ entries per burst);
    /// absent without entries.
    pub extremal_index: Option<f64>,
    /// Rate of clusters, the independent events, 1/h.
    pub rate_per_h: f64,
    /// Its 95 % interval allowing for over-dispersion between paths (quasi-Poisson), 1/h.
    pub rate_95: [f64; 2],
    /// The over-dispersion of the per-path cluster counts (≥ 1).
    pub dispersion: f64,
    /// Risk of at least one cluster over the exposure (p1 eq 1.31 on the cluster rate).
    pub risk_over_exposure: f64,
    /// Its 95 % interval.
    pub risk_95: [f64; 2],
    /// The cluster rate from a generalized Pareto tail fitted to the cluster peaks over the
    /// lowest threshold, 1/h: the rate beyond the data; absent for the lowest threshold or
    /// with fewer than 10 clusters there.
    pub tail_rate_per_h: Option<f64>,
    /// Its 95 % interval (profile likelihood with the cluster count's), 1/h.
    pub tail_rate_95: Option<[f64; 2]>,
    /// P(|φ| > c) under the fitted PDF, if there is one.
    pub pdf_exceedance: Option<f64>,
}

/// The operational rate and risk of one threshold.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OperationalRisk {
    /// Threshold, deg.
    pub threshold_deg: f64,
    /// Probability-weighted rate, 1/h.
    pub rate_per_h: f64,
    /// Risk over the exposure.
    pub risk_over_exposure: f64,
    /// The share of the scatter's weight (probability) in sea states that failed: 0 when
    /// every sea state succeeded.
    pub failed_fraction: f64,
    /// True when a sea state failed: it counts with a rate of zero, so the rate and the risk
    /// are lower bounds (a blown-up Monte Carlo is likely the worst sea state).
    pub lower_bound: bool,
}
