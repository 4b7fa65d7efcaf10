//! `pararoll moments --config FILE.toml --closure K`: moment equations with closure.

use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, bail};
use clap::{Args, ValueEnum};
use nalgebra::DMatrix;
use pararoll_closure::{
    ClosedMomentSystem, PolynomialSde, SteadySource, SteadyStateOptions, moment_name,
};
use pararoll_ship::{RollFilterCoefficients, RollFilterStart};
use serde::Deserialize;
use serde_json::json;

/// How the steady state is found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Steady {
    /// The transient to stationarity, Newton from its end (and from the upright state for
    /// [roll_filter]), every root's stability; never an unstable root.
    Stable,
    /// Only the transient's window mean (no Newton, no stability check).
    Average,
}

/// `pararoll moments --config FILE.toml --closure K [--steady stable|average]`, or
/// `pararoll moments threshold …`.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct MomentsCommand {
    #[command(subcommand)]
    verb: Option<MomentsVerb>,
    /// The system TOML (docs/moments.md).
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Closure order K (cumulants above K neglected; 2 = Gaussian).
    #[arg(long, default_value_t = 2)]
    closure: usize,
    /// Steady-state method.
    #[arg(long, value_enum, default_value = "stable")]
    steady: Steady,
    /// Print JSON (the default output is JSON too; kept for symmetry with other commands).
    #[arg(long)]
    json: bool,
}

/// `pararoll moments <verb>`.
#[derive(Debug, clap::Subcommand)]
enum MomentsVerb {
    /// The significant wave height at which roll turns mean-square unstable, against mean
    /// period and Froude number, from the closed moment equations' growth rate (JSON).
    Threshold(crate::threshold_command::ThresholdCommand),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct MomentsConfig {
    /// Longest transient, s.
    #[serde(default = "default_duration")]
    duration_s: f64,
    #[serde(default = "default_dt")]
    dt_s: f64,
    /// Stationarity window, s.
    #[serde(default = "default_window")]
    window_s: f64,
    /// Stationarity tolerance (relative peak-to-peak over the window).
    #[serde(default = "default_tolerance")]
    tolerance: f64,
    /// The old all-moments field: no longer a start (see `[start]`); read to say so.
    initial_moment: Option<f64>,
    start: Option<StartConfig>,
    sde: Option<PolynomialSde>,
    roll_filter: Option<RollFilterCoefficients>,
}

fn default_duration() -> f64 {
    6000.0
}
fn default_dt() -> f64 {
    0.2
}
fn default_window() -> f64 {
    300.0
}
fn default_tolerance() -> f64 {
    1e-3
}

/// `[start]`: the initial moments.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "snake_case")]
enum StartConfig {
    /// The moments of a Gaussian: `means` and `covariance` (default zeros).
    Gaussian {
        means: Option<Vec<f64>>,
        covariance: Option<Vec<Vec<f64>>>,
    },
    /// [roll_filter] only: roll Gaussian with `roll_variance_rad2`, the filter at its
    /// stationary covariance, independent; `even_perturbation` seeds E[X1² X3].
    Consistent {
        #[serde(default = "default_roll_variance")]
        roll_variance_rad2: f64,
        #[serde(default)]
        even_perturbation: f64,
    },
    /// p2's start: every moment = `value`.
    AllMoments { value: f64 },
}

fn default_roll_variance() -> f64 {
    5f64.to_radians().powi(2)
}

/// The moments file read and its SDE built: `[sde]` (general polynomial) or `[roll_filter]`
/// (p2 eq 20), every number finite and every coefficient in its range.
pub(crate) fn parse_config(text: &str) -> anyhow::Result<(MomentsConfig, PolynomialSde)> {
    pararoll_assess::reject_non_finite(text)?;
    let cfg: MomentsConfig = toml::from_str(text)?;
    let sde = match (&cfg.sde, &cfg.roll_filter) {
        (Some(s), None) => s.clone(),
        (None, Some(c)) => c.sde().clone(),
        _ => bail!("give exactly one of [sde] or [roll_filter]"),
    };
    Ok((cfg, sde))
}

impl MomentsCommand {
    /// Builds, solves and prints the moments.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        if let Some(MomentsVerb::Threshold(t)) = self.verb {
            return t.run(out);
        }
        let Some(config) = &self.config else {
            bail!("--config FILE: required (or use `pararoll moments threshold`)");
        };
        let text = std::fs::read_to_string(config)
            .with_context(|| format!("reading {}", config.display()))?;
        let (cfg, sde) = parse_config(&text)
            .with_context(|| format!("{}: invalid moments file", config.display()))?;
        let start = Instant::now();
        let sys = ClosedMomentSystem::new(&sde, self.closure)?;
        let n = sde.dimension();
        let mut notes: Vec<String> = Vec::new();
        let start_kind = start_of(&cfg, &mut notes)?;
        let (initial, upright) = initial_moments(&sys, n, &start_kind, cfg.roll_filter.as_ref())?;
        check_window(&cfg).with_context(|| config.display().to_string())?;
        let options = SteadyStateOptions {
            dt_s: cfg.dt_s,
            window_s: cfg.window_s,
            tolerance: cfg.tolerance,
            max_time_s: cfg.duration_s,
            extra_starts: upright.into_iter().collect(),
            record_every: 0,
        };
        let _ = self.json;
        let mut result = match self.steady {
            Steady::Average => average_json(&sys, n, &initial, &cfg)?,
            Steady::Stable => stable_json(&sys, n, &initial, &options)?,
        };
        if !notes.is_empty() {
            if let Some(serde_json::Value::Array(more)) = result.get("notes") {
                notes.extend(more.iter().filter_map(|v| v.as_str().map(str::to_owned)));
            }
            result["notes"] = json!(notes);
        }
        result["closure_order"] = json!(self.closure);
        result["equations"] = json!(sys.len());
        result["higher_moments"] = json!(sys.higher_moments());
        result["state_names"] = json!(
            (0..n)
                .map(|i| {
                    let mut e = vec![0u8; n];
                    e[i] = 1;
                    moment_name(&e)
                })
                .collect::<Vec<_>>()
        );
        result["solve_ms"] = json!(1e3 * start.elapsed().as_secs_f64());
        serde_json::to_writer_pretty(&mut *out, &result)?;
        writeln!(out)?;
        Ok(())
    }
}

/// The start the file asks for, or the default (the consistent start for a roll + filter
/// system, Gaussian otherwise); a note when p2's single `initial_moment` is replaced.
fn start_of(cfg: &MomentsConfig, notes: &mut Vec<String>) -> anyhow::Result<StartConfig> {
    if let Some(v) = cfg.initial_moment {
        if cfg.start.is_some() {
            bail!("initial_moment, [start]: give at most one");
        }
        let note = format!(
            "initial_moment = {v}: setting every moment to one value (p2's start: the moments of an unphysical all-states-equal Bernoulli variable, which breaks phi -> -phi) sends closures of order >= 3 astray; the consistent start is used instead. For p2's start write [start] kind = \"all_moments\", value = {v}"
        );
        eprintln!("warning: {note}");
        notes.push(note);
    }
    Ok(match cfg.start.clone() {
        Some(s) => s,
        None if cfg.roll_filter.is_some() => StartConfig::Consistent {
            roll_variance_rad2: default_roll_variance(),
            even_perturbation: 0.0,
        },
        None => StartConfig::Gaussian {
            means: None,
            covariance: None,
        },
    })
}

/// The integration window in the file's words, before the solver names its own.
fn check_window(cfg: &MomentsConfig) -> anyhow::Result<()> {
    for (name, value, ok) in [
        ("dt_s", cfg.dt_s, cfg.dt_s > 0.0),
        ("duration_s", cfg.duration_s, cfg.duration_s >= cfg.dt_s),
        (
            "window_s",
            cfg.window_s,
            cfg.window_s > 0.0 && cfg.window_s <= cfg.duration_s,
        ),
        ("tolerance", cfg.tolerance, cfg.tolerance > 0.0),
    ] {
        if !(value.is_finite() && ok) {
            bail!(
                "{name} = {value}: allowed finite with 0 < dt_s <= duration_s (s), 0 < window_s <= duration_s (s), tolerance > 0"
            );
        }
    }
    if cfg.duration_s / cfg.dt_s > 1e8 {
        bail!(
            "duration_s / dt_s = {:.3e} RK4 steps: allowed at most 1e8",
            cfg.duration_s / cfg.dt_s
        );
    }
    Ok(())
}

/// The first moments E[x_i] and second moments E[x_i²] in `state` (`None` where the closure
/// does not keep one).
fn moment_lists(
    sys: &ClosedMomentSystem,
    n: usize,
    state: &[f64],
) -> (Vec<Option<f64>>, Vec<Option<f64>>) {
    let (mut first, mut second) = (Vec::new(), Vec::new());
    for i in 0..n {
        let mut e = vec![0u8; n];
        e[i] = 1;
        first.push(sys.position(&e).map(|p| state[p]));
        e[i] = 2;
        second.push(sys.position(&e).map(|p| state[p]));
    }
    (first, second)
}

/// `--steady average`: the moments averaged over the last window of the transient.
fn average_json(
    sys: &ClosedMomentSystem,
    n: usize,
    initial: &[f64],
    cfg: &MomentsConfig,
) -> anyhow::Result<serde_json::Value> {
    let tr = sys.transient(initial, cfg.dt_s, cfg.duration_s, 1)?;
    let (average, oscillation) = tr.average_from((cfg.duration_s - cfg.window_s).max(0.0));
    let (first, second) = moment_lists(sys, n, &average);
    let d = sys.diagnose(&average);
    Ok(json!({
        "steady": "average", "window_peak_to_peak": oscillation,
        "mean": first, "second_moment": second,
        "negative_variances": d.negative_variances, "covariance_not_psd": d.covariance_not_psd,
    }))
}

/// `--steady stable`: the stable steady state with every root tried.
fn stable_json(
    sys: &ClosedMomentSystem,
    n: usize,
    initial: &[f64],
    options: &SteadyStateOptions,
) -> anyhow::Result<serde_json::Value> {
    let s = sys.steady_state(initial, options)?;
    let (first, second) = moment_lists(sys, n, &s.moments);
    let d = sys.diagnose(&s.moments);
    let roots: Vec<serde_json::Value> = s
        .roots
        .iter()
        .map(|r| {
            let (m1, m2) = moment_lists(sys, n, &r.moments);
            json!({
                "from": format!("{:?}", r.start).to_lowercase(), "stable": r.stable,
                "largest_growth_rate_per_s": r.largest_growth_rate_per_s,
                "newton_iterations": r.newton_iterations, "mean": m1, "second_moment": m2,
            })
        })
        .collect();
    Ok(json!({
        "steady": match s.source { SteadySource::Root(_) => "stable root", SteadySource::StationaryTransient => "stationary transient" },
        "transient_end_s": s.transient_end_s, "stationary": s.stationary,
        "window_peak_to_peak": s.window_peak_to_peak,
        "mean": first, "second_moment": second, "roots": roots, "notes": s.notes,
        "negative_variances": d.negative_variances, "covariance_not_psd": d.covariance_not_psd,
    }))
}

/// The initial moments, and for [roll_filter] the upright state as a further Newton start.
fn initial_moments(
    sys: &ClosedMomentSystem,
    n: usize,
    start: &StartConfig,
    roll_filter: Option<&RollFilterCoefficients>,
) -> anyhow::Result<(Vec<f64>, Option<Vec<f64>>)> {
    // The filter's stationary covariance, once: the upright start and the consistent one
    // share it.
    let covariance = roll_filter
        .map(|c| {
            c.filter_stationary_covariance()
                .context("roll_filter: the filter's stationary covariance")
        })
        .transpose()?;
    let upright = match (roll_filter, &covariance) {
        (Some(c), Some(p)) => Some(c.start(
            sys,
            &RollFilterStart::Consistent {
                roll_variance_rad2: 0.0,
                filter_covariance: p.clone(),
                even_perturbation: 0.0,
            },
        )?),
        _ => None,
    };
    let initial = match start {
        StartConfig::AllMoments { value } => vec![*value; sys.len()],
        StartConfig::Gaussian { means, covariance } => {
            let means = means.clone().unwrap_or_else(|| vec![0.0; n]);
            let cov = match covariance {
                None => DMatrix::zeros(n, n),
                Some(rows) => {
                    if rows.len() != n || rows.iter().any(|r| r.len() != n) {
                        bail!("start.covariance: need {n} rows of {n} values");
                    }
                    DMatrix::from_fn(n, n, |i, j| rows[i][j])
                }
            };
            sys.gaussian_moments(&means, &cov).context("start")?
        }
        StartConfig::Consistent {
            roll_variance_rad2,
            even_perturbation,
        } => {
            let (Some(c), Some(p)) = (roll_filter, &covariance) else {
                bail!(
                    "start.kind = \"consistent\": only with [roll_filter] (use \"gaussian\" for [sde])"
                );
            };
            c.start(
                sys,
                &RollFilterStart::Consistent {
                    roll_variance_rad2: *roll_variance_rad2,
                    filter_covariance: p.clone(),
                    even_perturbation: *even_perturbation,
                },
            )
            .context("start")?
        }
    };
    Ok((initial, upright))
}
