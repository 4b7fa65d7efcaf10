//! `[analysis]` of an assessment: the closure order, the Monte Carlo protocol and size, the
//! thresholds, the exposure and the seed. It is read from the file's `[analysis]` table (every
//! field has a default) and checked once, each field named `analysis.…`; an [`AnalysisSpec`]
//! cannot hold a value out of its range.

use serde::Deserialize;

use crate::AssessError;
use crate::field_check::{check, config};
use crate::stationary_protocol::Protocol;

/// The `[analysis]` table as written (docs/assess.md), with its defaults, before its check.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct AnalysisToml {
    /// Closure order K, 1–8 (default 3; 2 cannot see parametric roll).
    #[serde(default = "three")]
    pub(crate) closure: usize,
    /// Monte Carlo realisations per sea state (default 20).
    #[serde(default = "twenty")]
    pub(crate) realisations: usize,
    /// Duration of each realisation, s (default 1800).
    #[serde(default = "half_hour")]
    pub(crate) duration_s: f64,
    /// Roll thresholds, deg (default 10, 20, 30).
    #[serde(default = "default_thresholds")]
    pub(crate) thresholds_deg: Vec<f64>,
    /// Exposure over which the risk is given, h (default 100).
    #[serde(default = "hundred")]
    pub(crate) exposure_h: f64,
    /// Seed of the Monte Carlo; sea state i uses seed + i (default 0).
    #[serde(default)]
    pub(crate) seed: u64,
    /// The Monte Carlo protocol: `"stationary"` (default: a random small start, a burn-in
    /// from the system's time scales, paths added until E\[X1²\] is known to
    /// `target_half_width`) or `"p2"` (p2 §4.2: from 5°, `realisations` paths, no burn-in).
    #[serde(default)]
    pub(crate) protocol: Protocol,
    /// Stationary protocol: target relative half-width of the 95 % interval of E\[X1²\], in
    /// (0, 1) (default 0.1).
    #[serde(default = "tenth")]
    pub(crate) target_half_width: f64,
    /// Stationary protocol: path-steps one sea state may use (default 1e9, about 1000 path-hours
    /// at dt = 0.001 s); when the target is not met within it the sea state's Monte Carlo is
    /// reported "not stationary".
    #[serde(default = "billion")]
    pub(crate) max_path_steps: f64,
    /// Stationary protocol: standard deviation of the random roll start, deg (default 0.5).
    #[serde(default = "half")]
    pub(crate) start_spread_deg: f64,
    /// Stationary protocol: burn-in, s (default: 5 × the slowest of 2/β1 and the closure's
    /// 1/|growth rate|, at most 4 h).
    #[serde(default)]
    pub(crate) burn_in_s: Option<f64>,
}

impl Default for AnalysisToml {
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

/// The most roll thresholds one assessment takes (each is counted on every path at every
/// observation).
pub const MAX_THRESHOLDS: usize = 1000;

/// `[analysis]`, checked: a closure order the roll + filter system can hold, 1 to
/// [`crate::MAX_REALISATIONS`] realisations, a duration ≥ 0.02 s, thresholds in (0, 90)°, an
/// exposure ≥ 0 and the stationary protocol's settings in range (checked whichever protocol
/// is chosen, so that a typo does not wait for a switch of protocol). Made as part of an
/// [`crate::Assessment`].
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisSpec(AnalysisToml);

impl AnalysisSpec {
    /// Checks the `[analysis]` table, each field named `analysis.…`.
    pub(crate) fn check(a: AnalysisToml) -> Result<Self, AssessError> {
        if !(1..=8).contains(&a.closure) {
            return config(format!("analysis.closure = {}: allowed 1..=4", a.closure));
        }
        // The equation count of the roll + filter system sets the highest order that fits.
        if let Err(e) = pararoll_closure::check_equation_count(crate::ROLL_FILTER_STATES, a.closure)
        {
            return config(format!("analysis.closure = {}: {e}", a.closure));
        }
        if a.realisations == 0 || a.realisations > crate::MAX_REALISATIONS {
            return config(format!(
                "analysis.realisations = {}: allowed 1..={}",
                a.realisations,
                crate::MAX_REALISATIONS
            ));
        }
        check(
            "analysis.duration_s",
            a.duration_s,
            a.duration_s >= 0.02,
            "[0.02, inf) s",
        )?;
        if a.thresholds_deg.is_empty() {
            return config("analysis.thresholds_deg: give at least one threshold".into());
        }
        if a.thresholds_deg.len() > MAX_THRESHOLDS {
            return config(format!(
                "analysis.thresholds_deg: {} thresholds: allowed at most {MAX_THRESHOLDS}",
                a.thresholds_deg.len()
            ));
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
        Ok(Self(a))
    }

    /// `analysis.closure`: the closure order K.
    pub fn closure(&self) -> usize {
        self.0.closure
    }

    /// `analysis.realisations`: Monte Carlo realisations per sea state (p2's protocol; the
    /// stationary protocol's first batch).
    pub fn realisations(&self) -> usize {
        self.0.realisations
    }

    /// `analysis.duration_s`: the duration of each realisation, s.
    pub fn duration_s(&self) -> f64 {
        self.0.duration_s
    }

    /// `analysis.thresholds_deg`: the roll thresholds, deg.
    pub fn thresholds_deg(&self) -> &[f64] {
        &self.0.thresholds_deg
    }

    /// `analysis.exposure_h`: the exposure over which the risk is given, h.
    pub fn exposure_h(&self) -> f64 {
        self.0.exposure_h
    }

    /// `analysis.seed`: the Monte Carlo seed (sea state i uses seed + i).
    pub fn seed(&self) -> u64 {
        self.0.seed
    }

    /// `analysis.protocol`: the Monte Carlo protocol.
    pub fn protocol(&self) -> Protocol {
        self.0.protocol
    }

    /// `analysis.target_half_width`: the stationary protocol's target relative half-width of
    /// the 95 % interval of E\[X1²\].
    pub fn target_half_width(&self) -> f64 {
        self.0.target_half_width
    }

    /// `analysis.max_path_steps`: the path-steps one sea state may use (stationary protocol).
    pub fn max_path_steps(&self) -> f64 {
        self.0.max_path_steps
    }

    /// `analysis.start_spread_deg`: the standard deviation of the random roll start, deg
    /// (stationary protocol).
    pub fn start_spread_deg(&self) -> f64 {
        self.0.start_spread_deg
    }

    /// `analysis.burn_in_s`: the burn-in as given, s (`None`: from the system's time scales).
    pub fn burn_in_s(&self) -> Option<f64> {
        self.0.burn_in_s
    }
}
