//! `pararoll assess --config FILE.toml`: the whole chain for one ship and its sea states.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use pararoll_cli::roll_histogram::RollHistogram;
use pararoll_closure::{RollFilterCoefficients, SteadySource, SteadyStateOptions, up_to_order};
use pararoll_filter::{FitOptions, StationarySampler, fit_filter};
use pararoll_integrate::{Ensemble, SdeScheme, SdeStepper};
use pararoll_risk::{
    FittedPdf, PdfFamily, RateEstimate, WaitingTime, probability_of_exceedance, scatter_rate_per_h,
};
use pararoll_ship::{GmVariation, Restoring, RollFilterSde, RollModel};
use serde_json::json;

use crate::assess_config::AssessConfig;
use crate::assess_figure::render_roll_pdf;
use crate::assess_ship::assessed_ship;
use crate::spectrum_args::{SpectrumArgs, SpectrumKind};

/// `pararoll assess --config FILE.toml [--out DIR]`.
#[derive(Debug, Args)]
pub struct AssessCommand {
    /// The assessment TOML (docs/assess.md, examples/assess_c11_standin.toml).
    #[arg(long, value_name = "FILE")]
    config: PathBuf,
    /// Also write result.json, report.md and one roll-PDF figure per sea state (SVG and PNG)
    /// into this directory.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

/// Monte Carlo summary of one realisation: raw moment sums of roll, entries into |φ| > c and
/// the histogram of roll.
struct Mc {
    sums: [f64; 7],
    entries: Vec<usize>,
    histogram: RollHistogram,
}

impl AssessCommand {
    /// Runs the chain and prints the JSON result.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let text = std::fs::read_to_string(&self.config)
            .with_context(|| format!("reading {}", self.config.display()))?;
        let cfg: AssessConfig = toml::from_str(&text)
            .with_context(|| format!("{}: invalid assessment file", self.config.display()))?;
        cfg.validate()
            .with_context(|| format!("{}: invalid assessment file", self.config.display()))?;
        let a = &cfg.analysis;
        let base = self.config.parent().unwrap_or(Path::new("."));
        let ship = assessed_ship(&cfg.ship, base)?;
        let sea_states = cfg.all_sea_states()?;
        let (length, gm, gamma) = (ship.length_m, ship.gm_m, ship.gamma);
        let started = Instant::now();
        // --out is written into a staging directory that replaces it only on success.
        let staged = self
            .out
            .as_deref()
            .map(pararoll_cli::staged_dir::StagedDir::new)
            .transpose()?;
        // Progress over all realisations of all sea states, on a terminal only.
        let total_runs = (a.realisations * sea_states.len()) as u64;
        let progress = if std::io::stderr().is_terminal() && std::env::var_os("CI").is_none() {
            ProgressBar::new(total_runs)
        } else {
            ProgressBar::hidden()
        };
        progress.set_style(
            ProgressStyle::with_template("{bar:30} {pos}/{len} realisations {msg} ({eta})")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        let omega0 = std::f64::consts::TAU / cfg.ship.roll_period_s;
        let model = RollModel::new(
            cfg.ship.beta1,
            cfg.ship.beta3,
            omega0,
            gm,
            Restoring::OddPolynomial(gamma),
            GmVariation::Polynomial(ship.rho.clone()),
        )
        .context("ship: roll model")?;
        let mut per_state = Vec::new();
        let mut rates: Vec<Vec<f64>> = vec![Vec::new(); a.thresholds_deg.len()];
        let mut probabilities = Vec::new();
        for (s, state) in sea_states.iter().enumerate() {
            let at = |e: anyhow::Error| e.context(format!("sea_states[{s}]"));
            let kind = match state.kind.as_str() {
                "pm" => SpectrumKind::Pm,
                "jonswap" => SpectrumKind::Jonswap,
                "ittc" => SpectrumKind::Ittc,
                other => bail!(
                    "sea_states[{s}].kind = \"{other}\": expected \"pm\", \"jonswap\" or \"ittc\""
                ),
            };
            let args = SpectrumArgs {
                kind: Some(kind),
                hs: state.hs,
                tp: state.tp,
                t01: state.t01,
                gamma: state.gamma,
                exact_hs: false,
                u10: None,
                fetch: None,
                effective_wave_length: Some(length),
                speed: Some(cfg.ship.speed_m_s),
                heading: cfg.ship.heading_deg,
            };
            let spectrum = args.build().map_err(at)?;
            let fit = fit_filter(&spectrum, FitOptions::new(6)).map_err(|e| at(e.into()))?;
            let filter = &fit.filter;
            let coefficients = RollFilterCoefficients {
                beta1: cfg.ship.beta1,
                beta3: cfg.ship.beta3,
                omega0,
                gm_m: gm,
                gamma,
                rho: ship.rho.clone(),
                alpha: filter.alpha().to_vec(),
                k: filter.k(),
            };
            // Closure: the consistent start and the library's steady state with stability
            // (the same as `pararoll moments` and the reproduction).
            let roll_index = [2, 0, 0, 0, 0, 0, 0, 0];
            let (equations, (e11, closure_state, closure_stable)) = match coefficients
                .consistent_steady_state(
                    a.closure,
                    5f64.to_radians().powi(2),
                    &SteadyStateOptions::default(),
                ) {
                Ok((sys, st)) => (
                    sys.len(),
                    (
                        sys.position(&roll_index).map(|i| st.moments[i]),
                        match st.source {
                            SteadySource::Root(_) => "stable root".to_owned(),
                            SteadySource::StationaryTransient => format!(
                                "stationary transient, no stable root ({})",
                                st.notes.join("; ")
                            ),
                        },
                        matches!(st.source, SteadySource::Root(_)),
                    ),
                ),
                Err(e) => (
                    up_to_order(8, a.closure).len(),
                    (None, e.to_string(), false),
                ),
            };
            // Monte Carlo check: the 8-state SDE.
            let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&model, filter)?;
            let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, 0.001)?;
            let stationary = StationarySampler::new(filter)?;
            let thresholds: Vec<f64> = a.thresholds_deg.iter().map(|d| d.to_radians()).collect();
            let steps = (a.duration_s / 0.001) as usize;
            let done_before = (s * a.realisations) as u64;
            progress.set_message(format!("sea state {}/{}", s + 1, sea_states.len()));
            let mc: Vec<Mc> = Ensemble {
                realisations: a.realisations,
                seed: a.seed.wrapping_add(s as u64),
            }
            .run(
                |_, rng| {
                    let y0 = stationary.sample(rng);
                    let mut x = RollFilterSde::<8>::state(5f64.to_radians(), 0.0, y0.as_slice());
                    let mut mc = Mc {
                        sums: [0.0; 7],
                        entries: vec![0; thresholds.len()],
                        histogram: RollHistogram::default(),
                    };
                    let mut outside = vec![false; thresholds.len()];
                    for i in 0..steps {
                        x = stepper.step(&sde, i as f64 * 0.001, &x, rng);
                        if i % 20 == 0 {
                            mc.histogram.add(x[0]);
                            let mut v = 1.0;
                            for k in 0..7 {
                                mc.sums[k] += v;
                                v *= x[0];
                            }
                            for (j, c) in thresholds.iter().enumerate() {
                                let o = x[0].abs() > *c;
                                if o && !outside[j] {
                                    mc.entries[j] += 1;
                                }
                                outside[j] = o;
                            }
                        }
                    }
                    mc
                },
                Some(&|done, _| progress.set_position(done_before + done as u64)),
            );
            let mut histogram = RollHistogram::default();
            for m in &mc {
                histogram.merge(&m.histogram);
            }
            let count: f64 = mc.iter().map(|m| m.sums[0]).sum();
            let raw: Vec<f64> = (1..7)
                .map(|k| mc.iter().map(|m| m.sums[k]).sum::<f64>() / count)
                .collect();
            let pdf = FittedPdf::fit(PdfFamily::Type2, &raw, &[1.0; 6]).ok();
            let figure = if let Some(dir) = staged.as_ref().map(|d| d.path()) {
                let name = format!("sea_state_{s}_roll_pdf");
                let title = format!(
                    "sea state {s}: {} Hs {:?} m, roll PDF",
                    state.kind,
                    state.hs.unwrap_or(f64::NAN)
                );
                render_roll_pdf(&dir.join(&name), &title, &histogram, raw[1], pdf.as_ref())
                    .map_err(at)?;
                Some(format!("{name}.svg"))
            } else {
                None
            };
            let hours = a.realisations as f64 * a.duration_s / 3600.0;
            let mut thresholds_json = Vec::new();
            for (j, deg) in a.thresholds_deg.iter().enumerate() {
                let events: usize = mc.iter().map(|m| m.entries[j]).sum();
                // Entries into |φ| > c as Poisson events over the simulated hours.
                let obs: Vec<WaitingTime> = std::iter::once(WaitingTime {
                    duration_h: hours,
                    event: false,
                })
                .chain((0..events).map(|_| WaitingTime {
                    duration_h: 0.0,
                    event: true,
                }))
                .collect();
                let est = RateEstimate::censored_mle(&obs, 0.95)?;
                rates[j].push(est.rate_per_h);
                thresholds_json.push(json!({
                    "threshold_deg": deg,
                    "mc_entries": events,
                    "rate_per_h": est.rate_per_h, "rate_95": [est.lower_per_h, est.upper_per_h],
                    "risk_over_exposure": probability_of_exceedance(est.rate_per_h, a.exposure_h)?,
                    "risk_95": [probability_of_exceedance(est.lower_per_h, a.exposure_h)?, probability_of_exceedance(est.upper_per_h, a.exposure_h)?],
                    "pdf_exceedance": pdf.as_ref().and_then(|f| f.exceedance(deg.to_radians()).ok()),
                }));
            }
            probabilities.push(state.probability);
            per_state.push(json!({
                "sea_state": s, "kind": state.kind, "hs": state.hs, "tp": state.tp, "t01": state.t01, "probability": state.probability,
                "filter": { "alpha": filter.alpha(), "k": filter.k(), "relative_l2_error": fit.relative_l2_error },
                "closure": { "order": a.closure, "equations": equations, "stable_root": closure_stable, "state": closure_state, "e_x1_sq_rad2": e11 },
                "monte_carlo": { "realisations": a.realisations, "duration_s": a.duration_s, "e_x1_sq_rad2": raw[1], "kurtosis": raw[3] / (raw[1] * raw[1]) },
                "pdf_type2": pdf.as_ref().map(|f| json!({ "d": f.d, "objective": f.objective })),
                "figure": figure,
                "thresholds": thresholds_json,
            }));
        }
        progress.finish_and_clear();
        let combined: Vec<serde_json::Value> = a
            .thresholds_deg
            .iter()
            .enumerate()
            .map(|(j, deg)| {
                let rate = scatter_rate_per_h(&probabilities, &rates[j])?;
                Ok(json!({ "threshold_deg": deg, "rate_per_h": rate, "risk_over_exposure": probability_of_exceedance(rate, a.exposure_h)? }))
            })
            .collect::<anyhow::Result<_>>()?;
        let result = json!({
            "ship": { "restoring_from": ship.source, "lpp_m": length, "gm_m": gm, "kg_m": ship.kg_m, "gamma": gamma, "rho": ship.rho, "omega0_rad_s": omega0 },
            "exposure_h": a.exposure_h,
            "sea_states": per_state,
            "operational": combined,
            "elapsed_s": started.elapsed().as_secs_f64(),
        });
        if let Some(dir) = staged.as_ref().map(|d| d.path()) {
            std::fs::write(
                dir.join("result.json"),
                serde_json::to_string_pretty(&result)?,
            )?;
            let mut md = String::from("# pararoll assessment\n\n");
            md.push_str(&format!("Ship: Lpp = {length:.1} m, GM = {gm:.3} m, KG = {}, roll period {} s, restoring from {}. Exposure {} h.\n\n", ship.kg_m.map_or("not given".into(), |kg| format!("{kg:.2} m")), cfg.ship.roll_period_s, ship.source, a.exposure_h));
            md.push_str(
                "| threshold | long-run rate (1/h) | risk over the exposure |\n|---|---|---|\n",
            );
            for c in &combined {
                md.push_str(&format!(
                    "| {}° | {:.3e} | {:.3e} |\n",
                    c["threshold_deg"],
                    c["rate_per_h"].as_f64().unwrap_or(f64::NAN),
                    c["risk_over_exposure"].as_f64().unwrap_or(f64::NAN)
                ));
            }
            md.push_str("\n## Sea states\n\nRoll PDF of each sea state: the Monte Carlo histogram, the Gaussian of the same variance and the type-2 PDF fitted to the Monte Carlo moments (p2 eq 26). Filter fits, closure moments and rates with 95 % intervals are in result.json.\n\n");
            for st in &per_state {
                let i = &st["sea_state"];
                md.push_str(&format!(
                    "### Sea state {i}: {} Hs {} m\n\nMonte Carlo E[φ²] = {:.3e} rad², kurtosis {:.2}; closure E[φ²] = {}.\n\n",
                    st["kind"].as_str().unwrap_or("?"),
                    st["hs"],
                    st["monte_carlo"]["e_x1_sq_rad2"].as_f64().unwrap_or(f64::NAN),
                    st["monte_carlo"]["kurtosis"].as_f64().unwrap_or(f64::NAN),
                    st["closure"]["e_x1_sq_rad2"].as_f64().map_or_else(|| format!("none ({})", st["closure"]["state"].as_str().unwrap_or("")), |v| format!("{v:.3e} rad² ({})", st["closure"]["state"].as_str().unwrap_or(""))),
                ));
                if let Some(f) = st["figure"].as_str() {
                    md.push_str(&format!("![roll PDF, sea state {i}]({f})\n\n"));
                }
            }
            std::fs::write(dir.join("report.md"), md)?;
        }
        if let Some(dir) = staged {
            dir.commit()?;
        }
        serde_json::to_writer_pretty(&mut *out, &result)?;
        writeln!(out)?;
        Ok(())
    }
}
