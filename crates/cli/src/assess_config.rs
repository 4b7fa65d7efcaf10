//! The assessment file of `pararoll assess` (docs/assess.md): ship, sea states, analysis,
//! and the range check of every field, named by its path in the file.

use std::path::PathBuf;

use anyhow::bail;
use serde::Deserialize;

/// The whole file: one ship, its sea states and the analysis options.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AssessConfig {
    pub ship: ShipConfig,
    #[serde(default)]
    pub sea_states: Vec<SeaStateConfig>,
    pub scatter: Option<ScatterConfig>,
    #[serde(default)]
    pub analysis: AnalysisConfig,
}

/// `[ship]`: the restoring (from offsets, from GZ/ΔGM tables or as polynomials), loading,
/// roll period and damping (units in the field names).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipConfig {
    pub offsets: Option<PathBuf>,
    pub mesh: Option<PathBuf>,
    pub mesh_axes: Option<String>,
    pub mesh_scale: Option<MeshScale>,
    pub mesh_origin_m: Option<[f64; 3]>,
    pub lpp_m: Option<f64>,
    pub aft_perpendicular_x_m: Option<f64>,
    pub draught_m: Option<f64>,
    pub gm_m: Option<f64>,
    pub kg_m: Option<f64>,
    pub gz_table: Option<Vec<[f64; 2]>>,
    pub dgm_table: Option<Vec<[f64; 2]>>,
    pub gamma: Option<Vec<f64>>,
    pub rho: Option<Vec<f64>>,
    pub roll_period_s: f64,
    pub beta1: f64,
    pub beta3: f64,
    #[serde(default)]
    pub speed_m_s: f64,
    #[serde(default = "head_seas")]
    pub heading_deg: f64,
}

/// `ship.mesh_scale`: one factor for all axes, or `[x, y, z]` (an affine stretch).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(untagged)]
pub enum MeshScale {
    /// The same factor on every axis.
    Uniform(f64),
    /// One factor per hull axis.
    PerAxis([f64; 3]),
}

fn head_seas() -> f64 {
    180.0
}

/// One `[[sea_states]]` entry: spectrum kind and parameters, and its probability.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeaStateConfig {
    pub kind: String,
    pub hs: Option<f64>,
    pub tp: Option<f64>,
    pub t01: Option<f64>,
    pub gamma: Option<f64>,
    #[serde(default = "one")]
    pub probability: f64,
}

fn one() -> f64 {
    1.0
}

/// `[scatter]`: a scatter diagram, probabilities of (Hs, period) cells for one spectrum kind.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScatterConfig {
    pub kind: String,
    pub hs_m: Vec<f64>,
    pub period_s: Vec<f64>,
    /// `"t01"` or `"tp"`; defaults to t01 for ITTC and tp otherwise.
    pub period: Option<String>,
    pub gamma: Option<f64>,
    /// One row per Hs, one column per period.
    pub probability: Vec<Vec<f64>>,
}

impl ScatterConfig {
    /// The cells with a positive probability as sea states, row by row.
    fn sea_states(&self) -> anyhow::Result<Vec<SeaStateConfig>> {
        if self.probability.len() != self.hs_m.len() {
            bail!(
                "scatter.probability has {} rows: allowed one per scatter.hs_m ({})",
                self.probability.len(),
                self.hs_m.len()
            );
        }
        let use_tp = match self.period.as_deref() {
            None => self.kind != "ittc",
            Some("tp") => true,
            Some("t01") => false,
            Some(other) => bail!("scatter.period = \"{other}\": allowed \"t01\" or \"tp\""),
        };
        let mut states = Vec::new();
        for (i, (hs, row)) in self.hs_m.iter().zip(&self.probability).enumerate() {
            if row.len() != self.period_s.len() {
                bail!(
                    "scatter.probability[{i}] has {} columns: allowed one per scatter.period_s ({})",
                    row.len(),
                    self.period_s.len()
                );
            }
            for (j, (t, p)) in self.period_s.iter().zip(row).enumerate() {
                check(
                    &format!("scatter.probability[{i}][{j}]"),
                    *p,
                    *p >= 0.0,
                    "[0, inf)",
                )?;
                if *p > 0.0 {
                    states.push(SeaStateConfig {
                        kind: self.kind.clone(),
                        hs: Some(*hs),
                        tp: use_tp.then_some(*t),
                        t01: (!use_tp).then_some(*t),
                        gamma: self.gamma,
                        probability: *p,
                    });
                }
            }
        }
        Ok(states)
    }
}

/// `[analysis]`: closure order, Monte Carlo size, thresholds, exposure and seed.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisConfig {
    #[serde(default = "two")]
    pub closure: usize,
    #[serde(default = "twenty")]
    pub realisations: usize,
    #[serde(default = "half_hour")]
    pub duration_s: f64,
    #[serde(default = "default_thresholds")]
    pub thresholds_deg: Vec<f64>,
    #[serde(default = "hundred")]
    pub exposure_h: f64,
    #[serde(default)]
    pub seed: u64,
}

impl Default for AnalysisConfig {
    fn default() -> Self {
        Self {
            closure: 3,
            realisations: 20,
            duration_s: 1800.0,
            thresholds_deg: default_thresholds(),
            exposure_h: 100.0,
            seed: 0,
        }
    }
}

fn two() -> usize {
    2
}
fn twenty() -> usize {
    20
}
fn half_hour() -> f64 {
    1800.0
}
fn hundred() -> f64 {
    100.0
}
fn default_thresholds() -> Vec<f64> {
    vec![10.0, 20.0, 30.0]
}

/// Fails unless `value` is finite and `ok(value)`; the message names `path` and `allowed`.
fn check(path: &str, value: f64, ok: bool, allowed: &str) -> anyhow::Result<()> {
    if !(value.is_finite() && ok) {
        bail!("{path} = {value}: allowed {allowed}");
    }
    Ok(())
}

impl AssessConfig {
    /// The `[[sea_states]]` in order, then the positive cells of `[scatter]`. Errors in a
    /// scatter cell name `scatter`; later errors name the expanded index `sea_states[i]`.
    pub fn all_sea_states(&self) -> anyhow::Result<Vec<SeaStateConfig>> {
        let mut states = self.sea_states.clone();
        if let Some(scatter) = &self.scatter {
            states.extend(scatter.sea_states()?);
        }
        Ok(states)
    }

    /// Checks the ranges of every numeric field before any work starts. Physical checks that
    /// need the hull (draught below the deck) are made by the layer crates.
    pub fn validate(&self) -> anyhow::Result<()> {
        let s = &self.ship;
        for (name, value) in [
            ("ship.lpp_m", s.lpp_m),
            ("ship.draught_m", s.draught_m),
            ("ship.gm_m", s.gm_m),
            ("ship.kg_m", s.kg_m),
        ] {
            if let Some(v) = value {
                check(name, v, v > 0.0, "(0, inf) m")?;
            }
        }
        if let Some(v) = s.aft_perpendicular_x_m {
            check(
                "ship.aft_perpendicular_x_m",
                v,
                v.is_finite(),
                "any finite m",
            )?;
        }
        check(
            "ship.roll_period_s",
            s.roll_period_s,
            s.roll_period_s > 0.0,
            "(0, inf) s",
        )?;
        check("ship.beta1", s.beta1, s.beta1 >= 0.0, "[0, inf) 1/s")?;
        check("ship.beta3", s.beta3, s.beta3 >= 0.0, "[0, inf) s/rad^2")?;
        check(
            "ship.speed_m_s",
            s.speed_m_s,
            s.speed_m_s >= 0.0,
            "[0, inf) m/s",
        )?;
        check(
            "ship.heading_deg",
            s.heading_deg,
            (0.0..=360.0).contains(&s.heading_deg),
            "[0, 360] deg",
        )?;
        let states = self.all_sea_states()?;
        if states.is_empty() {
            bail!(
                "sea_states: give at least one [[sea_states]] or a [scatter] with a positive cell"
            );
        }
        for (i, st) in states.iter().enumerate() {
            if !matches!(st.kind.as_str(), "pm" | "jonswap" | "ittc") {
                bail!(
                    "sea_states[{i}].kind = \"{}\": allowed \"pm\", \"jonswap\" or \"ittc\"",
                    st.kind
                );
            }
            for (name, value) in [
                ("hs", st.hs),
                ("tp", st.tp),
                ("t01", st.t01),
                ("gamma", st.gamma),
            ] {
                if let Some(v) = value {
                    check(&format!("sea_states[{i}].{name}"), v, v > 0.0, "(0, inf)")?;
                }
            }
            check(
                &format!("sea_states[{i}].probability"),
                st.probability,
                st.probability >= 0.0,
                "[0, inf)",
            )?;
        }
        let a = &self.analysis;
        if !(1..=8).contains(&a.closure) {
            bail!("analysis.closure = {}: allowed 1..=8", a.closure);
        }
        if a.realisations == 0 {
            bail!("analysis.realisations = 0: allowed 1 or more");
        }
        check(
            "analysis.duration_s",
            a.duration_s,
            a.duration_s >= 0.02,
            "[0.02, inf) s",
        )?;
        if a.thresholds_deg.is_empty() {
            bail!("analysis.thresholds_deg: give at least one threshold");
        }
        for (j, c) in a.thresholds_deg.iter().enumerate() {
            check(
                &format!("analysis.thresholds_deg[{j}]"),
                *c,
                *c > 0.0 && *c < 90.0,
                "(0, 90) deg",
            )?;
        }
        check(
            "analysis.exposure_h",
            a.exposure_h,
            a.exposure_h >= 0.0,
            "[0, inf) h",
        )?;
        Ok(())
    }
}
