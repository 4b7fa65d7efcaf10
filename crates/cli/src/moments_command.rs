//! `pararoll moments --config FILE.toml --closure K`: moment equations with closure.

use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, bail};
use clap::{Args, ValueEnum};
use nalgebra::DMatrix;
use pararoll_closure::{ClosedMomentSystem, Polynomial, PolynomialSde, RollFilterCoefficients};
use serde::Deserialize;
use serde_json::json;

/// How the steady state is found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Steady {
    /// Time average of the last 30 % of the RK4 transient.
    Average,
    /// Newton–Raphson started from that average.
    Newton,
}

/// `pararoll moments --config FILE.toml --closure K [--steady newton] [--json]`.
#[derive(Debug, Args)]
pub struct MomentsCommand {
    /// The system TOML (docs/moments.md).
    #[arg(long, value_name = "FILE")]
    config: PathBuf,
    /// Closure order K (cumulants above K neglected; 2 = Gaussian).
    #[arg(long, default_value_t = 2)]
    closure: usize,
    /// Steady-state method.
    #[arg(long, value_enum, default_value = "newton")]
    steady: Steady,
    /// Print JSON (the default output is JSON too; kept for symmetry with other commands).
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct MomentsConfig {
    #[serde(default = "default_duration")]
    duration_s: f64,
    #[serde(default = "default_dt")]
    dt_s: f64,
    #[serde(default = "default_initial")]
    initial_moment: f64,
    sde: Option<SdeConfig>,
    roll_filter: Option<RollFilterConfig>,
}

fn default_duration() -> f64 {
    1000.0
}
fn default_dt() -> f64 {
    0.01
}
fn default_initial() -> f64 {
    0.01
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SdeConfig {
    variables: usize,
    diffusion: Vec<Vec<f64>>,
    drift: Vec<DriftRow>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct DriftRow {
    terms: Vec<Term>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Term {
    coef: f64,
    powers: Vec<u8>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RollFilterConfig {
    beta1: f64,
    beta3: f64,
    omega0: f64,
    gm_m: f64,
    gamma: [f64; 5],
    rho: Vec<f64>,
    alpha: Vec<f64>,
    k: f64,
}

impl MomentsCommand {
    /// Builds, solves and prints the moments.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let text = std::fs::read_to_string(&self.config)
            .with_context(|| format!("reading {}", self.config.display()))?;
        let cfg: MomentsConfig = toml::from_str(&text)
            .with_context(|| format!("{}: invalid moments file", self.config.display()))?;
        let sde = match (&cfg.sde, &cfg.roll_filter) {
            (Some(s), None) => {
                if s.drift.len() != s.variables || s.diffusion.len() != s.variables {
                    bail!(
                        "sde: `drift` and `diffusion` need one row per variable ({})",
                        s.variables
                    );
                }
                let cols = s.diffusion.first().map_or(0, Vec::len);
                if cols == 0 || s.diffusion.iter().any(|r| r.len() != cols) {
                    bail!("sde.diffusion: every row needs the same, non-zero number of columns");
                }
                let mut drift = Vec::new();
                for (i, row) in s.drift.iter().enumerate() {
                    let mut p = Polynomial::zero(s.variables);
                    for (j, t) in row.terms.iter().enumerate() {
                        if t.powers.len() != s.variables {
                            bail!(
                                "sde.drift[{i}].terms[{j}].powers: need {} exponents",
                                s.variables
                            );
                        }
                        p.add_term(t.powers.clone(), t.coef);
                    }
                    drift.push(p);
                }
                let b = DMatrix::from_fn(s.variables, cols, |i, j| s.diffusion[i][j]);
                PolynomialSde::new(drift, b)?
            }
            (None, Some(r)) => RollFilterCoefficients {
                beta1: r.beta1,
                beta3: r.beta3,
                omega0: r.omega0,
                gm_m: r.gm_m,
                gamma: r.gamma,
                rho: r.rho.clone(),
                alpha: r.alpha.clone(),
                k: r.k,
            }
            .sde()?,
            _ => bail!("give exactly one of [sde] or [roll_filter]"),
        };
        let start = Instant::now();
        let sys = ClosedMomentSystem::new(&sde, self.closure)?;
        let tr = sys.transient(
            &vec![cfg.initial_moment; sys.len()],
            cfg.dt_s,
            cfg.duration_s,
            100,
        )?;
        let (average, oscillation) = tr.average_from(0.7 * cfg.duration_s);
        let (state, method, converged) = match self.steady {
            Steady::Average => (average, "average", None),
            Steady::Newton => match sys.steady_newton(&average) {
                Ok((m, _)) => (m, "newton", Some(true)),
                Err(_) => (average, "average (Newton did not converge)", Some(false)),
            },
        };
        let d = sys.diagnose(&state);
        let n = sde.dimension();
        let moment = |e: Vec<u8>| sys.position(&e).map(|p| state[p]);
        let mut first = Vec::new();
        let mut second = Vec::new();
        for i in 0..n {
            let mut e = vec![0u8; n];
            e[i] = 1;
            first.push(moment(e.clone()));
            e[i] = 2;
            second.push(moment(e));
        }
        let _ = self.json;
        serde_json::to_writer_pretty(
            &mut *out,
            &json!({
                "closure_order": self.closure,
                "equations": sys.len(),
                "higher_moments": sys.higher_moments(),
                "steady": method,
                "newton_converged": converged,
                "transient_oscillation": oscillation,
                "mean": first,
                "second_moment": second,
                "negative_variances": d.negative_variances,
                "covariance_not_psd": d.covariance_not_psd,
                "solve_ms": 1e3 * start.elapsed().as_secs_f64(),
            }),
        )?;
        writeln!(out)?;
        Ok(())
    }
}
