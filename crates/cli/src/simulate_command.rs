//! `pararoll simulate --config FILE.toml`.

use std::io::Write;
use std::path::PathBuf;

use anyhow::{Context, bail};
use clap::Args;
use pararoll_assess::{AssessError, Simulation, SimulationOutput, SimulationSpec};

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

impl SimulateCommand {
    /// Runs the simulation, writing CSV or JSON to `out`.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let text = std::fs::read_to_string(&self.config)
            .with_context(|| format!("reading {}", self.config.display()))?;
        let shard = self.shard.as_deref().map(parse_shard).transpose()?;
        let spec = SimulationSpec::from_toml_str(&text)
            .with_context(|| format!("{}: invalid simulation file", self.config.display()))?;
        let bar = crate::progress::bar(spec.realisations(), "realisations");
        let tell = |done: usize, total: usize| {
            bar.set_length(total as u64);
            bar.set_position(done as u64);
        };
        let simulation = spec.run(shard, Some(&tell));
        bar.finish_and_clear();
        let simulation = simulation.map_err(|e| match e {
            AssessError::BlownUp { realisation, t_s } => anyhow::anyhow!(
                "the state left the finite range in realisation {realisation} at t = {t_s} s (|roll| > 180° or not finite): no summary is given from a failed simulation; lower dt_s or check the model's parameters"
            ),
            other => other.into(),
        })?;
        write_output(out, &spec, &text, shard, &simulation)?;
        blow_ups(&simulation)
    }
}

/// Writes the CSV rows, or the JSON summary (a partial one for `pararoll merge` with a shard).
fn write_output(
    out: &mut dyn Write,
    cfg: &SimulationSpec,
    text: &str,
    shard: Option<(usize, usize)>,
    simulation: &Simulation,
) -> anyhow::Result<()> {
    let results = &simulation.realisations;
    match cfg.output() {
        SimulationOutput::Csv => {
            writeln!(out, "realisation,t_s,{}", simulation.state_names.join(","))?;
            for r in results {
                for (t, x) in &r.rows {
                    let values: Vec<String> = x.iter().map(f64::to_string).collect();
                    writeln!(out, "{},{},{}", r.realisation, t, values.join(","))?;
                }
            }
        }
        SimulationOutput::Summary => {
            let summary = match shard {
                Some((i, n)) => serde_json::json!({
                    "pararoll_partial": 1,
                    "config_fingerprint": config_fingerprint(text),
                    "realisations_total": cfg.realisations(),
                    "shard": i,
                    "shards": n,
                    "threshold_deg": cfg.threshold_deg(),
                    "realisations": results,
                }),
                None => serde_json::json!({
                    "threshold_deg": cfg.threshold_deg(),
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
fn blow_ups(simulation: &Simulation) -> anyhow::Result<()> {
    let blown: Vec<String> = simulation
        .blow_ups()
        .iter()
        .map(|(r, t)| format!("realisation {r} at t = {t} s"))
        .collect();
    if !blown.is_empty() {
        bail!(
            "the state left the finite range in {} of {} realisation(s) ({}{}): their rows stop there and their statistics cover only the time before; lower dt_s or check the model's parameters",
            blown.len(),
            simulation.realisations.len(),
            blown[..blown.len().min(3)].join(", "),
            if blown.len() > 3 { ", …" } else { "" }
        );
    }
    Ok(())
}
