//! The stationary Monte Carlo protocol (docs/assess.md, "Protocols"): the filter starts from
//! its stationary law and the roll from a small random perturbation; a burn-in of several of
//! the system's slowest time constants lets the start's memory decay; paths are added until
//! the 95 % interval of E\[X1²\] from independent paths is narrow enough or a work budget is
//! spent; a batch-means check over the two halves of every path confirms stationarity. The
//! outcome is a [`Stationarity`] verdict, never a bare number.

use pararoll_filter::LinearFilter;
use pararoll_numeric::{MeanInterval, mean_interval};
use pararoll_ship::RollModel;
use serde::{Deserialize, Serialize};

use crate::AssessError;
use crate::ensemble_intervals::e_x1_sq_interval;
use crate::roll_ensemble::RollEnsemble;
use crate::roll_ensemble_params::RollEnsembleParams;
use crate::roll_ensemble_result::RollEnsembleResult;

/// Fewest paths the stationary protocol runs: the intervals come from the spread between
/// paths, which needs a few of them.
pub const MIN_PATHS: usize = 8;

/// The decay below which the roll counts as upright: mean E\[φ²\] under this fraction of the
/// start's variance (the roll has decayed by two orders of magnitude, and p2 eq 20 keeps
/// φ = 0 for ever once there).
pub const UPRIGHT_FRACTION_OF_START: f64 = 1e-2;

/// Which Monte Carlo protocol a sea state runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Protocol {
    /// Stationary statistics: a random small start, a burn-in from the system's time scales,
    /// an adaptive number of paths and a stationarity check (the default).
    #[default]
    Stationary,
    /// p2 §4.2: roll from 5°, no burn-in, the fixed number of paths, sampled from the start.
    P2,
}

/// Settings of the stationary protocol.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StationaryOptions {
    /// Target relative half-width of the 95 % interval of E\[X1²\], in (0, 1).
    pub target_half_width: f64,
    /// Path-steps one sea state may use at most (burn-in included).
    pub max_path_steps: f64,
    /// Standard deviation of the random roll start, rad.
    pub start_spread_rad: f64,
    /// Burn-in, s; `None`: [`burn_in_s`] from the system's time scales.
    pub burn_in_s: Option<f64>,
}

impl Default for StationaryOptions {
    fn default() -> Self {
        Self {
            target_half_width: 0.1,
            max_path_steps: 1e9,
            start_spread_rad: 0.5f64.to_radians(),
            burn_in_s: None,
        }
    }
}

/// Time constants of burn-in: the start's memory decays to e^-5 < 1 %.
pub const BURN_IN_TIME_CONSTANTS: f64 = 5.0;

/// The longest burn-in chosen from the time scales, s (4 h): near the threshold the upright
/// state's growth rate goes to 0 and its time scale to infinity; the stationarity check then
/// decides.
pub const MAX_BURN_IN_S: f64 = 14_400.0;

/// The time scales that set the burn-in: the roll's linear damping and what the closure
/// knows of the roll + filter system (each absent when the closure found none).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TimeScales {
    /// Linear roll damping β1, 1/s: the roll decays in 2/β1.
    pub beta1_per_s: f64,
    /// The largest growth rate of the moments about the upright state, 1/s (> 0: the roll
    /// grows from a small start at this rate; < 0: it decays).
    pub upright_growth_rate_per_s: Option<f64>,
    /// The largest growth rate at the closure's stable steady state, 1/s (< 0: the rate at
    /// which the moments settle there).
    pub steady_growth_rate_per_s: Option<f64>,
    /// The closure's steady E\[X1²\], rad² (the level a growing roll has to reach).
    pub steady_e_x1_sq_rad2: Option<f64>,
}

/// The burn-in, s, from the system's slowest time scales: [`BURN_IN_TIME_CONSTANTS`] times the
/// largest of the roll decay time 2/β1 and of 1/|λ| for a decaying upright state or for the
/// settling at the steady state; and, when the upright state grows at λ_u > 0 from the start's
/// variance σ0² (`start_variance_rad2`) to the closure's level E, the growth time
/// ln(E/σ0²)/λ_u added to the settling (five time constants alone would raise E\[φ²\] only
/// e⁵ ≈ 150-fold, 0.5° r.m.s. to 6°). Capped at [`MAX_BURN_IN_S`].
pub fn burn_in_s(scales: &TimeScales, start_variance_rad2: f64) -> f64 {
    let inverse = |r: Option<f64>| {
        r.filter(|r| r.is_finite() && *r != 0.0)
            .map_or(0.0, |r| 1.0 / r.abs())
    };
    let settle = BURN_IN_TIME_CONSTANTS * inverse(scales.steady_growth_rate_per_s);
    let decay = BURN_IN_TIME_CONSTANTS * (2.0 / scales.beta1_per_s);
    let upright = match scales.upright_growth_rate_per_s {
        Some(l) if l > 0.0 && l.is_finite() => {
            let level = scales.steady_e_x1_sq_rad2.unwrap_or(0.0);
            (level / start_variance_rad2).max(std::f64::consts::E).ln() / l + settle
        }
        other => BURN_IN_TIME_CONSTANTS * inverse(other),
    };
    decay.max(settle).max(upright).min(MAX_BURN_IN_S)
}

/// What the protocol concluded about the roll's stationary state.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "verdict", rename_all = "snake_case")]
pub enum Stationarity {
    /// Stationary: the interval of E\[X1²\] met its target and the two halves agree.
    Stationary,
    /// The roll decayed to upright: the stationary roll is zero, and the E\[X1²\] reported is
    /// what remained of the start (an upper bound).
    Upright,
    /// No stationary statistic could be established within the budget: why, in numbers.
    NotStationary {
        /// The reason.
        reason: String,
    },
}

/// A stationary Monte Carlo and its diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct StationaryRun {
    /// The paths, in index order.
    pub ensemble: RollEnsembleResult,
    /// Burn-in of every path, s.
    pub burn_in_s: f64,
    /// E\[X1²\] with its interval from independent paths, rad².
    pub e_x1_sq: Option<MeanInterval>,
    /// Mean over paths of (second half − first half) of E\[φ²\], rad², with its interval.
    pub halves_difference: Option<MeanInterval>,
    /// The verdict.
    pub verdict: Stationarity,
}

/// Runs `template` (its seed, thresholds, steps and observation spacing) under the stationary
/// protocol: `template.realisations` paths first (at least [`MIN_PATHS`], fewer than asked
/// when the budget cannot pay for them), doubled until the target is met or the next
/// doubling would pass the budget (or [`crate::MAX_REALISATIONS`] or
/// [`crate::MAX_PATH_STEPS`]). `scales` set the burn-in (see [`burn_in_s`]). `progress`
/// counts the paths run so far against those planned so far.
///
/// # Errors
/// [`AssessError::OutOfRange`] for options out of range (named); the errors of
/// [`RollEnsemble::run_range`]; [`AssessError::TooMuchWork`] when even [`MIN_PATHS`] paths do
/// not fit the budget.
pub fn run_stationary(
    template: &RollEnsemble,
    model: &RollModel,
    filter: &LinearFilter,
    scales: &TimeScales,
    options: &StationaryOptions,
    progress: Option<&(dyn Fn(usize, usize) + Sync)>,
) -> Result<StationaryRun, AssessError> {
    check_options(options)?;
    if template.steps() / template.record_every < 2 {
        return Err(AssessError::OutOfRange {
            name: "duration_s",
            value: template.duration_s,
            allowed: "at least two observations (2 × record_every × dt_s), for the two halves",
        });
    }
    let burn = options
        .burn_in_s
        .unwrap_or_else(|| burn_in_s(scales, options.start_spread_rad.powi(2)));
    let steps_per_path = (burn + template.duration_s) / template.dt_s;
    let mut paths = first_paths(template.realisations, steps_per_path, options)?;
    let at = |n: usize| {
        RollEnsembleParams {
            realisations: n,
            burn_in_s: burn,
            start_spread_rad: options.start_spread_rad,
            initial_roll_rad: 0.0,
            initial_roll_rate_rad_s: 0.0,
            ..template.params().clone()
        }
        .check()
    };
    let offset = |done: usize, planned: usize| {
        move |d: usize, _: usize| {
            if let Some(p) = progress {
                p(done + d, planned);
            }
        }
    };
    let mut ensemble = at(paths)?.run_range(0..paths, model, filter, Some(&offset(0, paths)))?;
    loop {
        let verdict = judge(&ensemble, options);
        let next = 2 * paths;
        let steps = next as f64 * steps_per_path;
        let affordable = steps <= options.max_path_steps
            && steps <= crate::MAX_PATH_STEPS
            && next <= crate::MAX_REALISATIONS;
        match verdict {
            Judged::Done(verdict) => return Ok(finish(ensemble, burn, verdict)),
            Judged::Wider(reason) if !affordable => {
                return Ok(finish(
                    ensemble,
                    burn,
                    Stationarity::NotStationary {
                        reason: format!(
                            "{reason} after {paths} paths of {} s (burn-in {burn:.0} s); the next doubling would pass the budget of {:e} path-steps",
                            template.duration_s, options.max_path_steps
                        ),
                    },
                ));
            }
            Judged::Wider(_) => {
                let tell = offset(paths, next);
                ensemble.extend(at(next)?.run_range(paths..next, model, filter, Some(&tell))?);
                paths = next;
            }
        }
    }
}

/// The first paths: as many as asked (at least [`MIN_PATHS`]), fewer if the budget cannot
/// pay for them (a long burn-in near the threshold); an error below [`MIN_PATHS`].
fn first_paths(
    asked: usize,
    steps_per_path: f64,
    options: &StationaryOptions,
) -> Result<usize, AssessError> {
    let affordable = (options.max_path_steps / steps_per_path).floor();
    if (MIN_PATHS as f64) > affordable {
        return Err(AssessError::TooMuchWork {
            what: "path-steps of the stationary protocol's first paths ((burn-in + duration) / dt × 8 paths)",
            requested: MIN_PATHS as f64 * steps_per_path,
            limit: options.max_path_steps,
            hint: "a shorter analysis.duration_s or burn_in_s, or a larger analysis.max_path_steps",
        });
    }
    Ok(asked.max(MIN_PATHS).min(affordable as usize))
}

fn check_options(o: &StationaryOptions) -> Result<(), AssessError> {
    use pararoll_numeric::{above, at_least, in_range};
    use std::ops::Bound::Excluded;
    in_range(
        "target_half_width",
        o.target_half_width,
        (Excluded(0.0), Excluded(1.0)),
        "(0, 1)",
    )?;
    // A spread of 0 would leave every path upright for ever (p2 eq 20 keeps φ = 0).
    in_range(
        "start_spread_rad",
        o.start_spread_rad,
        (Excluded(0.0), Excluded(0.5)),
        "(0, 0.5) rad",
    )?;
    above("max_path_steps", o.max_path_steps, 0.0, "(0, inf)")?;
    if let Some(b) = o.burn_in_s {
        at_least("burn_in_s", b, 0.0, "[0, inf) s")?;
    }
    Ok(())
}

/// What one look at the paths says: done with a verdict, or more paths needed (and why).
enum Judged {
    Done(Stationarity),
    Wider(String),
}

fn judge(e: &RollEnsembleResult, o: &StationaryOptions) -> Judged {
    let Some(m) = e_x1_sq_interval(e) else {
        return Judged::Wider("no interval of E[X1²]".into());
    };
    if m.estimate < UPRIGHT_FRACTION_OF_START * o.start_spread_rad.powi(2) {
        return Judged::Done(Stationarity::Upright);
    }
    let rel = m.relative_half_width();
    if !(rel <= o.target_half_width) {
        return Judged::Wider(format!(
            "E[X1²] = {:.3e} rad² ± {:.0} % (target {:.0} %)",
            m.estimate,
            100.0 * rel,
            100.0 * o.target_half_width
        ));
    }
    match halves_difference(e) {
        Some(d) if d.estimate.abs() > d.half_width && d.estimate.abs() > rel * m.estimate => {
            Judged::Done(Stationarity::NotStationary {
                reason: format!(
                    "E[φ²] over the second half of the paths differs from the first by {:.2e} ± {:.2e} rad² (E[X1²] = {:.3e}): the start's memory, or an intermittent state, outlasts the burn-in",
                    d.estimate, d.half_width, m.estimate
                ),
            })
        }
        _ => Judged::Done(Stationarity::Stationary),
    }
}

/// Confidence of the two-halves stationarity check: 99 %, because an assessment checks many
/// sea states and a 95 % check would call one stationary sea state in twenty not stationary.
pub const HALVES_CHECK_CONFIDENCE: f64 = 0.99;

/// Mean over paths of (second half − first half) of the mean of φ², with its interval at
/// [`HALVES_CHECK_CONFIDENCE`].
pub fn halves_difference(e: &RollEnsembleResult) -> Option<MeanInterval> {
    let d: Vec<f64> = e
        .paths
        .iter()
        .map(|p| p.roll_sq_halves[1] - p.roll_sq_halves[0])
        .collect();
    mean_interval(&d, HALVES_CHECK_CONFIDENCE)
}

fn finish(ensemble: RollEnsembleResult, burn_in_s: f64, verdict: Stationarity) -> StationaryRun {
    StationaryRun {
        e_x1_sq: e_x1_sq_interval(&ensemble),
        halves_difference: halves_difference(&ensemble),
        ensemble,
        burn_in_s,
        verdict,
    }
}
