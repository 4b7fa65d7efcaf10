//! The assessment: one ship, its sea states and the analysis options, as read from TOML
//! (docs/assess.md), with the range check of every field named by its path in the file.

use std::path::PathBuf;

use crate::stationary_protocol::Protocol;
use serde::{Deserialize, Serialize};

use crate::AssessError;

/// Fails with the TOML path and the message, as `anyhow::bail!` did in the shell.
macro_rules! bail {
    ($($arg:tt)*) => {
        return Err(AssessError::Config(format!($($arg)*)))
    };
}

/// The whole file: one ship, its sea states and the analysis options.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Assessment {
    /// `[ship]`: hull or restoring, loading, roll period and damping.
    pub ship: ShipSpec,
    /// `[[sea_states]]`: the sea states taken one by one.
    #[serde(default)]
    pub sea_states: Vec<SeaStateSpec>,
    /// `[scatter]`: a scatter diagram whose positive cells are added as sea states.
    pub scatter: Option<ScatterSpec>,
    /// `[analysis]`: closure order, Monte Carlo size, thresholds, exposure, seed.
    #[serde(default)]
    pub analysis: AnalysisSpec,
}

/// `[ship]`: the restoring (from offsets, from GZ/ΔGM tables or as polynomials), loading,
/// roll period and damping (units in the field names).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ShipSpec {
    /// Offsets CSV of the hull (docs/hull.md), relative to the assessment file.
    pub offsets: Option<PathBuf>,
    /// STL mesh of the hull (ASCII or binary, optionally gzip), relative to the assessment file.
    pub mesh: Option<PathBuf>,
    /// Which file axes become the hull's x, y, z, e.g. `x,-y,z` (default `x,y,z`).
    pub mesh_axes: Option<String>,
    /// Mesh scale, file units → m: one factor or one per hull axis (default 1).
    pub mesh_scale: Option<MeshScale>,
    /// Hull-frame point (after scaling), m, that becomes the origin (default 0); exactly 3
    /// values.
    #[serde(
        default,
        deserialize_with = "pararoll_numeric::exact_length::option_array"
    )]
    pub mesh_origin_m: Option<[f64; 3]>,
    /// Block coefficient to transform the hull to before loading, by Lackenby's method
    /// (`pararoll_hull::lackenby_transform`: sections move along the length, LCB/Lpp and the
    /// midship section kept), at `draught_m`; with a hull only. E.g. 0.562 takes the DTC's
    /// lines (Cb 0.661) to the C11's fullness.
    pub lackenby_cb: Option<f64>,
    /// Length between perpendiculars, m (Grim's effective wave, Froude number); required.
    pub lpp_m: Option<f64>,
    /// x of the aft perpendicular in hull axes, m (default 0; with a hull only).
    pub aft_perpendicular_x_m: Option<f64>,
    /// Draught, m (with a hull only).
    pub draught_m: Option<f64>,
    /// Calm-water metacentric height, m (or `kg_m` with a hull).
    pub gm_m: Option<f64>,
    /// Height of the centre of gravity above the baseline, m (with a hull, instead of `gm_m`).
    pub kg_m: Option<f64>,
    /// GZ table `[heel_deg, gz_m]` rows, fitted by γ (p2 eq 18); without a hull.
    #[serde(
        default,
        deserialize_with = "pararoll_numeric::exact_length::option_rows"
    )]
    pub gz_table: Option<Vec<[f64; 2]>>,
    /// ΔGM table `[elevation_m, dgm_m]` rows, fitted by ρ (p2 eq 19); without a hull.
    #[serde(
        default,
        deserialize_with = "pararoll_numeric::exact_length::option_rows"
    )]
    pub dgm_table: Option<Vec<[f64; 2]>>,
    /// γ1, γ3, γ5, γ7, γ9 of GZ/GM (p2 eq 18, φ in rad); without a hull.
    pub gamma: Option<Vec<f64>>,
    /// ρ1, ρ2, … of ΔGM in m against the effective elevation in m (p2 eq 19); without a hull.
    pub rho: Option<Vec<f64>>,
    /// Natural roll period, s (ω0 = 2π/T).
    pub roll_period_s: f64,
    /// Linear roll damping β1, 1/s (p2 eq 18).
    pub beta1: f64,
    /// Cubic roll damping β3, s/rad² (p2 eq 18).
    pub beta3: f64,
    /// Ship speed, m/s (default 0).
    #[serde(default)]
    pub speed_m_s: f64,
    /// Heading from the wave direction, deg: 180 head seas (default), 0 following.
    #[serde(default = "head_seas")]
    pub heading_deg: f64,
}

/// `ship.mesh_scale`: one factor for all axes, or `[x, y, z]` (an affine stretch; a negative
/// factor mirrors its axis). A list of any other length is refused.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum MeshScale {
    /// The same factor on every axis.
    Uniform(f64),
    /// One factor per hull axis.
    PerAxis([f64; 3]),
}

impl<'de> Deserialize<'de> for MeshScale {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            One(f64),
            Many(Vec<f64>),
        }
        match Raw::deserialize(d) {
            Ok(Raw::One(s)) => Ok(Self::Uniform(s)),
            Ok(Raw::Many(v)) => match <[f64; 3]>::try_from(v) {
                Ok(a) => Ok(Self::PerAxis(a)),
                Err(v) => Err(serde::de::Error::custom(format!(
                    "{} values: allowed one factor or exactly 3 (x, y, z)",
                    v.len()
                ))),
            },
            Err(_) => Err(serde::de::Error::custom(
                "allowed one factor or a list of exactly 3 (x, y, z)",
            )),
        }
    }
}

fn head_seas() -> f64 {
    180.0
}

/// One `[[sea_states]]` entry: spectrum kind and parameters, and its probability.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SeaStateSpec {
    /// Spectrum family: `pm`, `jonswap` or `ittc`.
    pub kind: String,
    /// Significant wave height (H1/3 for ITTC), m.
    pub hs: Option<f64>,
    /// Peak period, s (PM, JONSWAP).
    pub tp: Option<f64>,
    /// Mean period T01, s (ITTC).
    pub t01: Option<f64>,
    /// JONSWAP peak enhancement γ (default 3.3).
    pub gamma: Option<f64>,
    /// Probability (weight) of the sea state in the operational rate (default 1).
    #[serde(default = "one")]
    pub probability: f64,
}

fn one() -> f64 {
    1.0
}

/// `[scatter]`: a scatter diagram, probabilities of (Hs, period) cells for one spectrum kind.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ScatterSpec {
    /// Spectrum family: `pm`, `jonswap` or `ittc`.
    pub kind: String,
    /// Significant wave heights of the rows, m.
    pub hs_m: Vec<f64>,
    /// Periods of the columns, s (T01 or Tp, see `period`).
    pub period_s: Vec<f64>,
    /// `"t01"` or `"tp"`; defaults to t01 for ITTC and tp otherwise.
    pub period: Option<String>,
    /// JONSWAP peak enhancement γ (default 3.3).
    pub gamma: Option<f64>,
    /// One row per Hs, one column per period.
    pub probability: Vec<Vec<f64>>,
}

impl ScatterSpec {
    /// The cells with a positive probability as sea states, row by row.
    fn sea_states(&self) -> Result<Vec<SeaStateSpec>, AssessError> {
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
                    states.push(SeaStateSpec {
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
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisSpec {
    /// Closure order K, 1–8 (default 3; 2 cannot see parametric roll).
    #[serde(default = "three")]
    pub closure: usize,
    /// Monte Carlo realisations per sea state (default 20).
    #[serde(default = "twenty")]
    pub realisations: usize,
    /// Duration of each realisation, s (default 1800).
    #[serde(default = "half_hour")]
    pub duration_s: f64,
    /// Roll thresholds, deg (default 10, 20, 30).
    #[serde(default = "default_thresholds")]
    pub thresholds_deg: Vec<f64>,
    /// Exposure over which the risk is given, h (default 100).
    #[serde(default = "hundred")]
    pub exposure_h: f64,
    /// Seed of the Monte Carlo; sea state i uses seed + i (default 0).
    #[serde(default)]
    pub seed: u64,
    /// The Monte Carlo protocol: `"stationary"` (default: a random small start, a burn-in
    /// from the system's time scales, paths added until E\[X1²\] is known to
    /// `target_half_width`) or `"p2"` (p2 §4.2: from 5°, `realisations` paths, no burn-in).
    #[serde(default)]
    pub protocol: Protocol,
    /// Stationary protocol: target relative half-width of the 95 % interval of E\[X1²\], in
    /// (0, 1) (default 0.1).
    #[serde(default = "tenth")]
    pub target_half_width: f64,
    /// Stationary protocol: path-steps one sea state may use (default 1e9, about 1000 path-hours
    /// at dt = 0.001 s); when the target is not met within it the sea state's Monte Carlo is
    /// reported "not stationary".
    #[serde(default = "billion")]
    pub max_path_steps: f64,
    /// Stationary protocol: standard deviation of the random roll start, deg (default 0.5).
    #[serde(default = "half")]
    pub start_spread_deg: f64,
    /// Stationary protocol: burn-in, s (default: 5 × the slowest of 2/β1 and the closure's
    /// 1/|growth rate|, at most 4 h).
    #[serde(default)]
    pub burn_in_s: Option<f64>,
}

impl Default for AnalysisSpec {
    fn default() -> Self {
        Self {
            closure: 3,
            realisations: 20,
            duration_s: 1800.0,
            thresholds_deg: default_thresholds(),
            exposure_h: 100.0,
            seed: 0,
            protocol: Protocol::Stationary,
            target_half_width: tenth(),
            max_path_steps: billion(),
            start_spread_deg: half(),
            burn_in_s: None,
        }
    }
}

fn tenth() -> f64 {
    0.1
}
fn billion() -> f64 {
    1e9
}
fn half() -> f64 {
    0.5
}

fn three() -> usize {
    3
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
fn check(path: &str, value: f64, ok: bool, allowed: &str) -> Result<(), AssessError> {
    if !(value.is_finite() && ok) {
        let shown = if value != 0.0 && !(1e-4..1e6).contains(&value.abs()) {
            format!("{value:e}")
        } else {
            format!("{value}")
        };
        bail!("{path} = {shown}: allowed {allowed}");
    }
    Ok(())
}

impl Assessment {
    /// The `[[sea_states]]` in order, then the positive cells of `[scatter]`. Errors in a
    /// scatter cell name `scatter`; later errors name the expanded index `sea_states[i]`.
    pub fn all_sea_states(&self) -> Result<Vec<SeaStateSpec>, AssessError> {
        let mut states = self.sea_states.clone();
        if let Some(scatter) = &self.scatter {
            states.extend(scatter.sea_states()?);
        }
        Ok(states)
    }

    /// Checks the ranges of every numeric field before any work starts. Physical checks that
    /// need the hull (draught below the deck) are made by the layer crates.
    pub fn validate(&self) -> Result<(), AssessError> {
        validate_ship(&self.ship)?;
        validate_sea_states(&self.all_sea_states()?)?;
        let a = &self.analysis;
        if !(1..=8).contains(&a.closure) {
            bail!("analysis.closure = {}: allowed 1..=4", a.closure);
        }
        // The equation count of the roll + filter system sets the highest order that fits.
        if let Err(e) = pararoll_closure::check_equation_count(crate::ROLL_FILTER_STATES, a.closure)
        {
            bail!("analysis.closure = {}: {e}", a.closure);
        }
        if a.realisations == 0 || a.realisations > crate::MAX_REALISATIONS {
            bail!(
                "analysis.realisations = {}: allowed 1..={}",
                a.realisations,
                crate::MAX_REALISATIONS
            );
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
        validate_protocol(a)
    }
}

/// The stationary protocol's fields (checked whichever protocol is chosen, so that a typo
/// does not wait for a switch of protocol).
fn validate_protocol(a: &AnalysisSpec) -> Result<(), AssessError> {
    check(
        "analysis.target_half_width",
        a.target_half_width,
        a.target_half_width > 0.0 && a.target_half_width < 1.0,
        "(0, 1)",
    )?;
    check(
        "analysis.max_path_steps",
        a.max_path_steps,
        a.max_path_steps > 0.0 && a.max_path_steps <= crate::MAX_PATH_STEPS,
        "(0, 2e11]",
    )?;
    check(
        "analysis.start_spread_deg",
        a.start_spread_deg,
        a.start_spread_deg > 0.0 && a.start_spread_deg <= 10.0,
        "(0, 10] deg",
    )?;
    if let Some(b) = a.burn_in_s {
        check("analysis.burn_in_s", b, b >= 0.0, "[0, inf) s")?;
    }
    Ok(())
}

/// The ship's numeric fields: sizes > 0, a finite aft perpendicular, the roll period, the
/// damping, the speed and the heading, named `ship.…`.
fn validate_ship(s: &ShipSpec) -> Result<(), AssessError> {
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
        s.roll_period_s > 0.0 && s.roll_period_s <= 600.0,
        "(0, 600] s (ships roll in 5–60 s)",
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
    Ok(())
}

/// The sea states (the `[[sea_states]]` and the scatter's cells together): at least one, at
/// most [`MAX_SEA_STATES`], each of a known kind with positive sizes and a probability ≥ 0,
/// named `sea_states[i]`.
fn validate_sea_states(states: &[SeaStateSpec]) -> Result<(), AssessError> {
    if states.is_empty() {
        bail!("sea_states: give at least one [[sea_states]] or a [scatter] with a positive cell");
    }
    if states.len() > MAX_SEA_STATES {
        return Err(AssessError::TooMuchWork {
            what: "sea states ([[sea_states]] plus the scatter's cells of positive probability)",
            requested: states.len() as f64,
            limit: MAX_SEA_STATES as f64,
            hint: "merge scatter cells or assess part of the scatter per run",
        });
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
    Ok(())
}

/// The most sea states one assessment may hold: each costs a filter fit and a closure solve
/// (about a second of one core at order 3) before its Monte Carlo, so 1000 is a quarter of an
/// hour of fits on 2 cores.
pub const MAX_SEA_STATES: usize = 1000;

impl Assessment {
    /// Reads an assessment from TOML text (the format of docs/assess.md) and checks it.
    ///
    /// # Errors
    /// [`AssessError::Toml`] for text that is not a valid assessment (unknown or missing
    /// fields, wrong types, with the line), [`AssessError::Config`] for a value out of its
    /// range, named by its path in the file.
    pub fn from_toml_str(text: &str) -> Result<Self, AssessError> {
        crate::reject_non_finite(text)?;
        let spec: Self = toml::from_str(text).map_err(|e| AssessError::Toml(e.to_string()))?;
        spec.validate()?;
        Ok(spec)
    }
}
