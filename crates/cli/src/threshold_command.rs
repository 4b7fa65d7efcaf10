//! `pararoll moments threshold`: the wave height at which roll turns mean-square unstable,
//! against mean period and Froude number (pararoll-assess's threshold map).

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::Args;
use pararoll_assess::{ShipSpec, ThresholdMapSpec, threshold_map};
use serde_json::json;

/// `pararoll moments threshold --config SHIP.toml [--closure 3] [--t01 …] [--froude …]`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct ThresholdCommand {
    /// An assessment TOML (docs/assess.md); its `[ship]` gives the restoring, roll period and
    /// damping; its sea states are not used.
    #[arg(long, value_name = "FILE")]
    config: PathBuf,
    /// Closure order of the growth rate (2 fast and crude, 3 default, 4 slow).
    #[arg(long, default_value_t = 3)]
    closure: usize,
    /// ITTC mean periods T01, s.
    #[arg(long, value_delimiter = ',', default_values_t = [6.0, 8.0, 10.0, 12.0, 14.0], value_name = "S,S,…")]
    t01_s: Vec<f64>,
    /// Froude numbers.
    #[arg(long, value_delimiter = ',', default_values_t = [0.0, 0.05, 0.1, 0.15], value_name = "FN,FN,…")]
    froude: Vec<f64>,
    /// Highest significant wave height searched, (0.1, 100] m.
    #[arg(long, default_value_t = 20.0, value_name = "M")]
    hs_max_m: f64,
}

impl ThresholdCommand {
    /// Computes and prints the map as JSON.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let text = std::fs::read_to_string(&self.config)
            .with_context(|| format!("reading {}", self.config.display()))?;
        // Only `[ship]` is used, so the sea states are not required.
        let ship_spec = ShipSpec::from_assessment_toml(&text)
            .with_context(|| format!("{}: invalid assessment file", self.config.display()))?;
        if ship_spec.speed_m_s() != 0.0 {
            eprintln!(
                "note: ship.speed_m_s = {} m/s is not used: the map spans the speeds of --froude",
                ship_spec.speed_m_s()
            );
        }
        let base = self.config.parent().unwrap_or(Path::new("."));
        let files =
            pararoll_assess::ResolvedInputs::read_with(&ship_spec, base, |p| std::fs::read(p))?;
        let (ship, provenance) = ship_spec.roll_ship(&files)?;
        let lpp_m = ship.lpp_m();
        let spec = ThresholdMapSpec {
            closure_order: self.closure,
            hs_max_m: self.hs_max_m,
            heading_rad: ship_spec.heading_deg().to_radians(),
            ..ThresholdMapSpec::new(ship, self.t01_s.clone(), self.froude.clone())
        };
        let bar = crate::progress::bar(self.t01_s.len() * self.froude.len(), "sea states");
        let tick = |done: usize, _total: usize| bar.set_position(done as u64);
        let cells = threshold_map(&spec, Some(&tick))?;
        bar.finish_and_clear();
        let rows: Vec<serde_json::Value> = cells
            .iter()
            .map(|c| json!({ "t01_s": c.t01_s, "froude": c.froude, "hs_threshold_m": c.hs_threshold_m, "hs_almost_sure_estimate_m": c.hs_almost_sure_estimate_m(), "failure": c.failure }))
            .collect();
        for c in cells.iter().filter(|c| c.failure.is_some()) {
            eprintln!(
                "warning: cell T01 = {} s, Fn = {} has no threshold: {}",
                c.t01_s,
                c.froude,
                c.failure.as_deref().unwrap_or_default()
            );
        }
        serde_json::to_writer_pretty(
            &mut *out,
            &json!({
                "closure_order": self.closure, "heading_deg": ship_spec.heading_deg(),
                "restoring_from": provenance.source, "lpp_m": lpp_m,
                "hs_max_m": self.hs_max_m,
                "cells": rows,
                "meaning": "hs_threshold_m: H1/3 (m) of an ITTC sea at which the upright state turns mean-square unstable (E[phi^2] grows from a small disturbance; null: stable up to hs_max_m, or the cell failed: then `failure` says why). hs_almost_sure_estimate_m: sqrt(2) times it, the H1/3 above which roll grows on almost every path and a stationary rolling state exists (the ratio of the averaged linear system, an estimate here). Between the two, roll is intermittent.",
            }),
        )?;
        writeln!(out)?;
        Ok(())
    }
}
