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
    /// Path-steps the Monte Carlo took (sea states × realisations × duration / dt).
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
        state: &crate::spec::SeaStateSpec,
        stage: &'static str,
        error: &crate::AssessError,
    ) -> Self {
        Self {
            sea_state: index,
            kind: state.kind.clone(),
            hs: state.hs,
            tp: state.tp,
            t01: state.t01,
            probability: state.probability,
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
            lpp_m: ship.lpp_m,
            gm_m: ship.gm_m,
            kg_m: None,
            gamma: ship.gamma,
            rho: ship.rho.clone(),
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
}

/// The Monte Carlo moments.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloSummary {
    /// Realisations.
    pub realisations: usize,
    /// Length of each, s.
    pub duration_s: f64,
    /// E\[X1²\], rad².
    pub e_x1_sq_rad2: f64,
    /// E\[X1⁴\]/E\[X1²\]² (3 for a Gaussian).
    pub kurtosis: f64,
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
    /// Entries of the Monte Carlo roll into |φ| > c.
    pub mc_entries: usize,
    /// Poisson rate of entries, 1/h.
    pub rate_per_h: f64,
    /// Its exact 95 % interval, 1/h.
    pub rate_95: [f64; 2],
    /// Risk of at least one entry over the exposure (p1 eq 1.31).
    pub risk_over_exposure: f64,
    /// Its 95 % interval.
    pub risk_95: [f64; 2],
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
