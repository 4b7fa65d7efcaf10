//! The settings of a Monte Carlo of the roll + filter system (p2 eq 20) as given, their limits,
//! and their one check, which makes the [`RollEnsemble`] that runs them.

use std::f64::consts::PI;

use pararoll_integrate::SimdLevel;

use crate::AssessError;
use crate::roll_ensemble::RollEnsemble;

/// Most path-steps (realisations × steps) one ensemble may ask for: about an hour of one core.
pub const MAX_PATH_STEPS: f64 = 2e11;
/// Most realisations one ensemble may ask for (each keeps a summary of a few hundred bytes).
pub const MAX_REALISATIONS: usize = 1_000_000;
/// p2's Euler–Maruyama step, s (§4.2), used by [`RollEnsembleParams::p2`] and by the assessment's
/// work budget.
pub const P2_DT_S: f64 = 0.001;

/// How the filter part of each path starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FilterStart {
    /// A draw from the filter's stationary distribution (p2 §4.2), from the path's own
    /// stream: the excitation is stationary from t = 0.
    #[default]
    Stationary,
    /// Every filter state at 0: the excitation builds up from rest over the filter's
    /// correlation time (tens of seconds for p2's filter).
    AtRest,
}

/// An ensemble of roll + filter paths: the filter starts as `filter_start` says (by default
/// from its stationary distribution), roll at `initial_roll_rad` with rate
/// `initial_roll_rate_rad_s` (p2 §4.2: 5° and 0), plus, with `start_spread_rad` > 0, a random
/// perturbation drawn from the path's own stream; the paths run `burn_in_s` unobserved, then
/// `duration_s` observed every `record_every` steps (at t = burn_in + k · record_every ·
/// dt_s, k ≥ 1). Threshold entries are also declustered into exceedance clusters: an entry
/// starts a new cluster when the roll has stayed within the threshold for longer than
/// `decluster_gap_s` (runs declustering).
///
/// These are the settings as given; [`RollEnsembleParams::check`] makes the [`RollEnsemble`]
/// that runs them, the one way to one.
#[derive(Debug, Clone, PartialEq)]
pub struct RollEnsembleParams {
    /// Number of realisations; realisation i uses the generator of (seed, i).
    pub realisations: usize,
    /// Master seed.
    pub seed: u64,
    /// Length of each path, s.
    pub duration_s: f64,
    /// Euler–Maruyama step, s.
    pub dt_s: f64,
    /// Steps between observations.
    pub record_every: usize,
    /// Initial roll, rad.
    pub initial_roll_rad: f64,
    /// Initial roll rate, rad/s.
    pub initial_roll_rate_rad_s: f64,
    /// Standard deviation of a random roll start, rad (0: the fixed start above). Each path
    /// adds σ z1 to its roll and ω0 σ z2 to its rate, z1 and z2 standard normals drawn from
    /// its own stream after the filter's start: a small disturbance of both signs, so that
    /// the start keeps the φ → −φ symmetry of the stationary law.
    pub start_spread_rad: f64,
    /// Time simulated before the first observation, s (0: observe from the start). A burn-in
    /// of several of the system's slowest time constants lets the start's memory decay.
    pub burn_in_s: f64,
    /// Run length of the declustering, s: an entry into |φ| > c after at least this long
    /// within c starts a new cluster. `None`: two natural roll periods, 2 · 2π/ω0 (in a burst
    /// of parametric roll |φ| passes c every half period).
    pub decluster_gap_s: Option<f64>,
    /// How the filter starts.
    pub filter_start: FilterStart,
    /// Roll thresholds c, rad: entries of |φ| into (c, ∞) are counted at the observations.
    pub thresholds_rad: Vec<f64>,
    /// Spacing of the roll trace kept from realisation 0, in steps; `None` keeps none.
    pub trace_every: Option<usize>,
    /// SIMD instructions to step with; the result is the same bits at every level.
    pub simd: SimdLevel,
}

impl RollEnsembleParams {
    /// p2's set-up: dt = 0.001 s, observed every 20 steps (0.02 s), roll starting at 5°, no
    /// burn-in (p2 §4.2).
    pub fn p2(realisations: usize, duration_s: f64, seed: u64) -> Self {
        Self {
            realisations,
            seed,
            duration_s,
            dt_s: P2_DT_S,
            record_every: 20,
            initial_roll_rad: 5f64.to_radians(),
            initial_roll_rate_rad_s: 0.0,
            start_spread_rad: 0.0,
            burn_in_s: 0.0,
            decluster_gap_s: None,
            filter_start: FilterStart::Stationary,
            thresholds_rad: Vec::new(),
            trace_every: None,
            simd: SimdLevel::Best,
        }
    }

    /// The ensemble of these settings, checked, with its size against [`MAX_PATH_STEPS`]
    /// and [`MAX_REALISATIONS`], before any work.
    ///
    /// # Errors
    /// [`AssessError::OutOfRange`] naming the field; [`AssessError::TooMuchWork`].
    pub fn check(self) -> Result<RollEnsemble, AssessError> {
        use pararoll_numeric::{at_least, count_at_least, finite, in_range, positive};
        positive("dt_s", self.dt_s)?;
        let one_observation = self.dt_s * self.record_every.max(1) as f64;
        let allowed = "at least one observation (record_every × dt_s) s";
        at_least("duration_s", self.duration_s, one_observation, allowed)?;
        let open = |r: f64| (std::ops::Bound::Excluded(-r), std::ops::Bound::Excluded(r));
        in_range(
            "initial_roll_rad",
            self.initial_roll_rad,
            open(PI),
            "(-π, π) rad",
        )?;
        finite("initial_roll_rate_rad_s", self.initial_roll_rate_rad_s)?;
        in_range(
            "start_spread_rad",
            self.start_spread_rad,
            0.0..0.5,
            "[0, 0.5) rad",
        )?;
        at_least("burn_in_s", self.burn_in_s, 0.0, "[0, inf) s")?;
        if let Some(gap) = self.decluster_gap_s {
            at_least("decluster_gap_s", gap, 0.0, "[0, inf) s, or none")?;
        }
        count_at_least("record_every", self.record_every, 1, "1 or more steps")?;
        if let Some(every) = self.trace_every {
            count_at_least("trace_every", every, 1, "1 or more steps, or none")?;
        }
        for &c in &self.thresholds_rad {
            let open_at_zero = (
                std::ops::Bound::Excluded(0.0),
                std::ops::Bound::Excluded(PI),
            );
            in_range("thresholds_rad", c, open_at_zero, "(0, π) rad")?;
        }
        if self.realisations == 0 || self.realisations > MAX_REALISATIONS {
            return Err(AssessError::TooMuchWork {
                what: "realisations",
                requested: self.realisations as f64,
                limit: MAX_REALISATIONS as f64,
                hint: "at least 1; run larger ensembles as shards",
            });
        }
        let path_steps =
            self.realisations as f64 * ((self.duration_s + self.burn_in_s) / self.dt_s);
        if !(path_steps <= MAX_PATH_STEPS) {
            return Err(AssessError::TooMuchWork {
                what: "path-steps (realisations × (burn_in_s + duration_s) / dt_s)",
                requested: path_steps,
                limit: MAX_PATH_STEPS,
                hint: "fewer or shorter realisations, or shards",
            });
        }
        Ok(RollEnsemble(self))
    }
}
