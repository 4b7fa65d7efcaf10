//! `pararoll merge PARTS…`: combine the partial results of `pararoll simulate --shard I/N`.

use std::io::Write;
use std::path::PathBuf;

use anyhow::{Context, bail};
use clap::Args;
use serde_json::Value;

use pararoll_assess::SimulatedRealisation;

/// `pararoll merge PART.json…`.
#[derive(Debug, Args)]
pub struct MergeCommand {
    /// Partial results, one per shard, in any order.
    parts: Vec<PathBuf>,
}

impl MergeCommand {
    /// Checks the parts belong to one run and cover every realisation once, then prints the
    /// summary `pararoll simulate` prints for the whole ensemble — the same bytes.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        if self.parts.is_empty() {
            bail!("give the partial result files to merge");
        }
        let mut fingerprint = None;
        let mut total = 0;
        let mut threshold = Value::Null;
        let mut all: Vec<Value> = Vec::new();
        let mut shards_seen = Vec::new();
        for path in &self.parts {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("reading {}", path.display()))?;
            let v: Value = serde_json::from_str(&text)
                .with_context(|| format!("{}: not JSON", path.display()))?;
            if v["pararoll_partial"] != 1 {
                bail!(
                    "{}: not a partial result of `pararoll simulate --shard`",
                    path.display()
                );
            }
            let fp = v["config_fingerprint"]
                .as_str()
                .unwrap_or_default()
                .to_owned();
            match &fingerprint {
                None => {
                    fingerprint = Some(fp);
                    total = v["realisations_total"].as_u64().unwrap_or(0) as usize;
                    threshold = v["threshold_deg"].clone();
                }
                Some(f) if *f != fp => bail!(
                    "{}: from a different configuration (fingerprint {fp}, expected {f})",
                    path.display()
                ),
                _ => {}
            }
            shards_seen.push((
                v["shard"].as_u64().unwrap_or(u64::MAX),
                v["shards"].as_u64().unwrap_or(0),
            ));
            let Some(realisations) = v["realisations"].as_array() else {
                bail!("{}: `realisations` is not a list", path.display());
            };
            for (k, r) in realisations.iter().enumerate() {
                let parsed: SimulatedRealisation =
                    serde_json::from_value(r.clone()).with_context(|| {
                        format!(
                            "{}: realisations[{k}] is not a realisation record",
                            path.display()
                        )
                    })?;
                parsed
                    .validate(total)
                    .map_err(|e| anyhow::anyhow!("{}: realisations[{k}]: {e}", path.display()))?;
            }
            all.extend(realisations.iter().cloned());
        }
        all.sort_by_key(|r| r["realisation"].as_u64().unwrap_or(u64::MAX));
        for (i, r) in all.iter().enumerate() {
            if r["realisation"].as_u64() != Some(i as u64) {
                bail!("realisation {i} is missing or duplicated (shards given: {shards_seen:?})");
            }
        }
        if all.len() != total {
            bail!(
                "{} of {total} realisations present (shards given: {shards_seen:?})",
                all.len()
            );
        }
        serde_json::to_writer_pretty(
            &mut *out,
            &serde_json::json!({ "threshold_deg": threshold, "realisations": all }),
        )?;
        writeln!(out)?;
        Ok(())
    }
}
