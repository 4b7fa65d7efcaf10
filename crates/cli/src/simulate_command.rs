//! `pararoll simulate --config FILE.toml`.

use std::io::Write;
use std::path::PathBuf;

use anyhow::{Context, bail};
use clap::Args;
use pararoll_assess::{
    AssessError, FILTER_ORDER, FilterStart, ROLL_FILTER_STATES, Realisations, RollEnsemble,
    RollSummaryObserver, SimdLevel, ThresholdObserver,
};
use pararoll_filter::LinearFilter;
use pararoll_integrate::{
    BlowUp, Ensemble, FirstPassage, LargestAbs, OdeSystem, PathStep, Rk4Path, Rows, SdePath,
    SdeScheme, SdeStepper, StateMoments, TimeGrid, run_path,
};
use pararoll_ship::{DrivenRoll, RollFilterSde, RollModel};
use serde::Serialize;

use crate::simulate_config::{ExcitationConfig, ModelConfig, OutputKind, SimulateConfig};

/// `pararoll simulate --config FILE.toml`.
#[derive(Debug, Args)]
pub struct SimulateCommand {
    /// The simulation TOML (see docs/simulate.md and examples/).
    #[arg(long, value_name = "FILE")]
    config: PathBuf,
    /// Run only realisations I, I+N, I+2N, … and print a partial result for `pararoll merge`
    /// (summary output with a filter excitation only).
    #[arg(long, value_name = "I/N")]
    shard: Option<String>,
}

/// FNV-1a 64 of the configuration text: partial results of different runs cannot be merged.
pub fn config_fingerprint(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

fn parse_shard(text: &str) -> anyhow::Result<(usize, usize)> {
    let (i, n) = text
        .split_once('/')
        .with_context(|| format!("--shard expects I/N, got `{text}`"))?;
    let (i, n): (usize, usize) = (
        i.trim().parse().context("--shard I")?,
        n.trim().parse().context("--shard N")?,
    );
    if n == 0 || i >= n {
        bail!("--shard {i}/{n}: need 0 <= I < N");
    }
    Ok((i, n))
}

/// One realisation: recorded rows, roll statistics and outcome.
#[derive(Debug, Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Realisation {
    realisation: usize,
    #[serde(skip)]
    rows: Vec<(f64, Vec<f64>)>,
    roll_mean_rad: f64,
    roll_variance_rad2: f64,
    max_roll_deg: f64,
    first_exceedance_s: Option<f64>,
    blew_up_at_s: Option<f64>,
}

impl Realisation {
    /// Checks a realisation read back (a shard given to `pararoll merge`): its index below
    /// `total` and every statistic in its range.
    pub fn validate(&self, total: usize) -> Result<(), String> {
        if self.realisation >= total {
            return Err(format!(
                "realisation = {}: allowed below realisations_total = {total}",
                self.realisation
            ));
        }
        let checks = [
            (
                "roll_mean_rad",
                self.roll_mean_rad,
                self.roll_mean_rad.is_finite(),
            ),
            (
                "roll_variance_rad2",
                self.roll_variance_rad2,
                self.roll_variance_rad2.is_finite() && self.roll_variance_rad2 >= 0.0,
            ),
            (
                "max_roll_deg",
                self.max_roll_deg,
                self.max_roll_deg.is_finite() && self.max_roll_deg >= 0.0,
            ),
        ];
        for (name, value, ok) in checks {
            if !ok {
                return Err(format!("{name} = {value}: out of its range"));
            }
        }
        for (name, value) in [
            ("first_exceedance_s", self.first_exceedance_s),
            ("blew_up_at_s", self.blew_up_at_s),
        ] {
            if let Some(t) = value
                && !(t.is_finite() && t >= 0.0)
            {
                return Err(format!("{name} = {t}: allowed a time >= 0 s"));
            }
        }
        Ok(())
    }
}

/// What a realisation observes (p2's observation grid, t = k · `record_every` · `dt_s`,
/// k ≥ 1): the blow-up guard first, the roll's moments, its largest value, its first passage
/// beyond `threshold_deg`, and the rows (with the start) for CSV output.
type Observed<const N: usize> = (
    BlowUp,
    StateMoments,
    LargestAbs,
    FirstPassage,
    Option<Rows<N>>,
);

/// One realisation of `model` from `x0`: the experiment described (its observers on the
/// grid of `cfg`) and its result read; the library's runner steps it.
fn realisation<const N: usize>(
    index: usize,
    model: &mut impl PathStep<N>,
    x0: [f64; N],
    cfg: &SimulateConfig,
    roll: usize,
    guard: BlowUp,
) -> anyhow::Result<Realisation> {
    let grid = TimeGrid::new(cfg.duration_s, cfg.dt_s, cfg.record_every)?;
    let mut observed: Observed<N> = (
        guard,
        StateMoments::new(roll),
        LargestAbs::new(roll),
        FirstPassage::new(roll, cfg.threshold_deg.to_radians()),
        (cfg.output == OutputKind::Csv).then(Rows::new),
    );
    run_path(model, x0, &grid, &mut observed);
    let (guard, moments, largest, passage, rows) = observed;
    Ok(Realisation {
        realisation: index,
        rows: rows.map_or_else(Vec::new, |r| {
            r.into_rows()
                .into_iter()
                .map(|(t, x)| (t, x.to_vec()))
                .collect()
        }),
        roll_mean_rad: moments.moments().mean(),
        roll_variance_rad2: moments.moments().variance(),
        max_roll_deg: largest.value().to_degrees(),
        first_exceedance_s: passage.at_s(),
        blew_up_at_s: guard.at_s(),
    })
}

/// One deterministic realisation of the ODE `system` by RK4, stopped where its state turns
/// non-finite.
fn run_ode<S: OdeSystem<N>, const N: usize>(
    system: &S,
    x0: [f64; N],
    cfg: &SimulateConfig,
    roll: usize,
) -> anyhow::Result<Realisation> {
    let mut model = Rk4Path::new(system, cfg.dt_s)?;
    realisation(0, &mut model, x0, cfg, roll, BlowUp::non_finite())
}

/// The simulation file read and checked before any work: every number finite, the time
/// step within the duration, and the work and memory it asks for within their limits.
pub(crate) fn checked_config(text: &str) -> anyhow::Result<SimulateConfig> {
    pararoll_assess::reject_non_finite(text)?;
    let cfg: SimulateConfig = toml::from_str(text)?;
    // The time grid's own bounds (dt_s, duration_s, record_every), checked where they live.
    let grid = TimeGrid::new(cfg.duration_s, cfg.dt_s, cfg.record_every)?;
    if cfg.realisations == 0 {
        bail!("realisations must be at least 1");
    }
    if grid.steps() > 1_000_000_000 {
        bail!("more than 1e9 steps: raise dt_s or shorten duration_s");
    }
    if cfg.record_every > grid.steps() {
        bail!(
            "record_every = {} is more than the {} steps of duration_s / dt_s: nothing would be observed",
            cfg.record_every,
            grid.steps()
        );
    }
    // The work and the memory asked for, before any of it is done.
    let path_steps = cfg.realisations as f64 * (cfg.duration_s / cfg.dt_s);
    if cfg.realisations > pararoll_assess::MAX_REALISATIONS
        || path_steps > pararoll_assess::MAX_PATH_STEPS
    {
        bail!(
            "realisations = {} × duration_s / dt_s = {path_steps:.3e} path-steps: allowed at most {:.0e} path-steps and {} realisations (run shards with --shard I/N)",
            cfg.realisations,
            pararoll_assess::MAX_PATH_STEPS,
            pararoll_assess::MAX_REALISATIONS
        );
    }
    let csv_rows = path_steps / cfg.record_every as f64;
    if cfg.output == OutputKind::Csv && csv_rows > 1e7 {
        bail!(
            "output = \"csv\" would hold {csv_rows:.3e} rows (realisations × duration_s / (dt_s × record_every)): allowed at most 1e7; raise record_every or use output = \"summary\""
        );
    }
    Ok(cfg)
}

impl SimulateCommand {
    /// Runs the simulation, writing CSV or JSON to `out`.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let text = std::fs::read_to_string(&self.config)
            .with_context(|| format!("reading {}", self.config.display()))?;
        let shard = self.shard.as_deref().map(parse_shard).transpose()?;
        let cfg = checked_config(&text)
            .with_context(|| format!("{}: invalid simulation file", self.config.display()))?;
        check_shard(&cfg, shard)?;
        let (names, results) = simulate(&cfg, shard)?;
        write_output(out, &cfg, &text, shard, &names, &results)?;
        blow_ups(&results)
    }
}

/// One deterministic realisation; refused when the file asks for more than one.
fn deterministic(cfg: &SimulateConfig, r: Realisation) -> anyhow::Result<Vec<Realisation>> {
    if cfg.realisations > 1 {
        bail!("realisations > 1 needs a random excitation (model.excitation.kind = \"filter\")");
    }
    Ok(vec![r])
}

/// The names of a model's states, in row order.
type StateNames = Vec<String>;

/// State names from literals.
fn names(literals: &[&str]) -> StateNames {
    literals.iter().map(|n| n.to_string()).collect()
}

/// Runs the model of `cfg`: its state names and one result per realisation (of the shard,
/// with one).
fn simulate(
    cfg: &SimulateConfig,
    shard: Option<(usize, usize)>,
) -> anyhow::Result<(StateNames, Vec<Realisation>)> {
    Ok(match &cfg.model {
        ModelConfig::Mathieu(t) => {
            let m = t.model;
            let sys = |t: f64, x: &[f64; 2]| m.rhs(t, x);
            let r = run_ode(&sys, t.cli.initial, cfg, 0)?;
            (names(&["phi_rad", "phi_dot_rad_s"]), deterministic(cfg, r)?)
        }
        ModelConfig::ParametricPendulum(t) => {
            let r = run_ode(&t.model, t.cli.initial, cfg, 0)?;
            (names(&["phi_rad", "phi_dot_rad_s"]), deterministic(cfg, r)?)
        }
        ModelConfig::SpringPendulum(_) | ModelConfig::SpringDoublePendulum(_) => {
            simulate_spring_pendulum(cfg)?
        }
        ModelConfig::Roll(t) => {
            let (model, initial) = (&t.model, t.cli.initial);
            match &t.cli.excitation {
                ExcitationConfig::Regular { amplitude_m, omega } => {
                    let (a, w) = (*amplitude_m, *omega);
                    let sys = DrivenRoll {
                        model,
                        excitation: move |t: f64| a * (w * t).cos(),
                    };
                    let r = run_ode(&sys, initial, cfg, 0)?;
                    (names(&["phi_rad", "phi_dot_rad_s"]), deterministic(cfg, r)?)
                }
                ExcitationConfig::Filter(filter) => {
                    simulate_roll_filter(cfg, shard, model, filter, initial)?
                }
            }
        }
    })
}

/// p1's spring-pendulum (eq 1.5) or spring–double pendulum (eq 1.12), one realisation by RK4.
fn simulate_spring_pendulum(
    cfg: &SimulateConfig,
) -> anyhow::Result<(StateNames, Vec<Realisation>)> {
    Ok(match &cfg.model {
        ModelConfig::SpringPendulum(t) => {
            let r = run_ode(&t.model, t.cli.initial, cfg, 2)?;
            (
                names(&["z_m", "z_dot_m_s", "phi_rad", "phi_dot_rad_s"]),
                deterministic(cfg, r)?,
            )
        }
        ModelConfig::SpringDoublePendulum(t) => {
            let r = run_ode(&t.model, t.cli.initial, cfg, 2)?;
            (
                names(&[
                    "z_m",
                    "z_dot_m_s",
                    "phi1_rad",
                    "phi1_dot_rad_s",
                    "phi2_rad",
                    "phi2_dot_rad_s",
                ]),
                deterministic(cfg, r)?,
            )
        }
        _ => bail!("not a spring-pendulum model"),
    })
}

/// The state names of the roll + filter system's rows: φ, φ̇ and the filter states
/// (y1 = the effective elevation, m).
fn roll_filter_names() -> StateNames {
    let mut names: StateNames = vec!["phi_rad".into(), "phi_dot_rad_s".into(), "y1_m".into()];
    names.extend((2..=FILTER_ORDER).map(|i| format!("y{i}")));
    names
}

/// The roll model driven by p2's 6th-order filter: the 8-state Itô system of p2 eq 20 as an
/// ensemble by Euler–Maruyama, the filter starting at rest. Summary output runs the library's
/// lockstep ensemble (`pararoll_assess::RollEnsemble`, SIMD lanes); CSV output steps each
/// path alone with the same generator and normals, so its rows are those paths' states.
/// Either way a realisation is a function of (seed, index) only: the same for any thread
/// count or shard.
fn simulate_roll_filter(
    cfg: &SimulateConfig,
    shard: Option<(usize, usize)>,
    model: &RollModel,
    filter: &LinearFilter,
    initial: [f64; 2],
) -> anyhow::Result<(StateNames, Vec<Realisation>)> {
    if filter.order() != FILTER_ORDER {
        bail!(
            "model.excitation: the roll + filter SDE is built for p2's {FILTER_ORDER}th-order filter; got order {}",
            filter.order()
        );
    }
    let results = match cfg.output {
        OutputKind::Summary => roll_filter_summary(cfg, shard, model, filter, initial)?,
        OutputKind::Csv => roll_filter_rows(cfg, model, filter, initial)?,
    };
    Ok((roll_filter_names(), results))
}

/// The summary of each realisation from the lockstep ensemble, observed every `record_every`
/// steps.
fn roll_filter_summary(
    cfg: &SimulateConfig,
    shard: Option<(usize, usize)>,
    model: &RollModel,
    filter: &LinearFilter,
    initial: [f64; 2],
) -> anyhow::Result<Vec<Realisation>> {
    let spec = RollEnsemble {
        realisations: cfg.realisations,
        seed: cfg.seed,
        duration_s: cfg.duration_s,
        dt_s: cfg.dt_s,
        record_every: cfg.record_every,
        initial_roll_rad: initial[0],
        initial_roll_rate_rad_s: initial[1],
        start_spread_rad: 0.0,
        burn_in_s: 0.0,
        decluster_gap_s: None,
        filter_start: FilterStart::AtRest,
        thresholds_rad: vec![cfg.threshold_deg.to_radians()],
        trace_every: None,
        simd: SimdLevel::Best,
    };
    // The summary reports the roll's moments, largest value and first exceedance only.
    let observers = (RollSummaryObserver, ThresholdObserver::new(&spec, model));
    let which = match shard {
        Some((shard, shards)) => Realisations::Shard { shard, shards },
        None => Realisations::All,
    };
    let bar = crate::progress::bar(cfg.realisations, "realisations");
    let tell = |done: usize, _: usize| bar.set_position(done as u64);
    let result = spec.run_with(&which, &observers, model, filter, Some(&tell));
    bar.finish_and_clear();
    let result = result.map_err(|e| match e {
        AssessError::BlownUp { realisation, t_s } => anyhow::anyhow!(
            "the state left the finite range in realisation {realisation} at t = {t_s} s (|roll| > 180° or not finite): no summary is given from a failed simulation; lower dt_s or check the model's parameters"
        ),
        other => other.into(),
    })?;
    let (first, step) = shard.unwrap_or((0, 1));
    Ok(result
        .iter()
        .enumerate()
        .map(|(k, (roll, thresholds))| Realisation {
            realisation: first + k * step,
            rows: Vec::new(),
            roll_mean_rad: roll.moments.mean(),
            roll_variance_rad2: roll.moments.variance(),
            max_roll_deg: roll.max_abs_roll_rad.to_degrees(),
            first_exceedance_s: thresholds.first_entry_s[0],
            blew_up_at_s: None,
        })
        .collect())
}

/// Every `record_every`-th state of each realisation, each path stepped alone by the
/// library's runner from its own stream with the ensemble's normals ([`SdePath`]), stopped as
/// the ensemble stops a path (|roll| > 180° or a non-finite state).
fn roll_filter_rows(
    cfg: &SimulateConfig,
    model: &RollModel,
    filter: &LinearFilter,
    initial: [f64; 2],
) -> anyhow::Result<Vec<Realisation>> {
    let sde: RollFilterSde<'_, ROLL_FILTER_STATES> = RollFilterSde::new(model, filter)?;
    let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, cfg.dt_s)?;
    let x0 = RollFilterSde::<ROLL_FILTER_STATES>::state(initial[0], initial[1], &[]);
    let ensemble = Ensemble {
        realisations: cfg.realisations,
        seed: cfg.seed,
    };
    ensemble
        .run(
            |index, _| {
                let mut path = SdePath::new(&sde, stepper, cfg.seed, index as u64);
                let guard = BlowUp::beyond(0, std::f64::consts::PI);
                realisation(index, &mut path, x0, cfg, 0, guard)
            },
            None,
        )
        .into_iter()
        .collect()
}

/// `--shard` needs summary output of an ensemble (a roll model with a filter excitation).
fn check_shard(cfg: &SimulateConfig, shard: Option<(usize, usize)>) -> anyhow::Result<()> {
    let ensemble = matches!(
        &cfg.model,
        ModelConfig::Roll(t) if matches!(t.cli.excitation, ExcitationConfig::Filter(_))
    );
    if shard.is_some() && (cfg.output != OutputKind::Summary || !ensemble) {
        bail!(
            "--shard needs output = \"summary\" and a roll model with a filter excitation (an ensemble)"
        );
    }
    Ok(())
}

/// Writes the CSV rows, or the JSON summary (a partial one for `pararoll merge` with a shard).
fn write_output(
    out: &mut dyn Write,
    cfg: &SimulateConfig,
    text: &str,
    shard: Option<(usize, usize)>,
    names: &[String],
    results: &[Realisation],
) -> anyhow::Result<()> {
    match cfg.output {
        OutputKind::Csv => {
            writeln!(out, "realisation,t_s,{}", names.join(","))?;
            for r in results {
                for (t, x) in &r.rows {
                    let values: Vec<String> = x.iter().map(f64::to_string).collect();
                    writeln!(out, "{},{},{}", r.realisation, t, values.join(","))?;
                }
            }
        }
        OutputKind::Summary => {
            let summary = match shard {
                Some((i, n)) => serde_json::json!({
                    "pararoll_partial": 1,
                    "config_fingerprint": config_fingerprint(text),
                    "realisations_total": cfg.realisations,
                    "shard": i,
                    "shards": n,
                    "threshold_deg": cfg.threshold_deg,
                    "realisations": results,
                }),
                None => serde_json::json!({
                    "threshold_deg": cfg.threshold_deg,
                    "realisations": results,
                }),
            };
            serde_json::to_writer_pretty(&mut *out, &summary)?;
            writeln!(out)?;
        }
    }
    Ok(())
}

/// An error, after the output is written, when a state left the finite range.
fn blow_ups(results: &[Realisation]) -> anyhow::Result<()> {
    let blown: Vec<String> = results
        .iter()
        .filter_map(|r| {
            r.blew_up_at_s
                .map(|t| format!("realisation {} at t = {t} s", r.realisation))
        })
        .collect();
    if !blown.is_empty() {
        bail!(
            "the state left the finite range in {} of {} realisation(s) ({}{}): their rows stop there and their statistics cover only the time before; lower dt_s or check the model's parameters",
            blown.len(),
            results.len(),
            blown[..blown.len().min(3)].join(", "),
            if blown.len() > 3 { ", …" } else { "" }
        );
    }
    Ok(())
}
