//! `[scatter]` of an assessment: a scatter diagram, the probabilities of (Hs, period) cells
//! for one spectrum kind, whose positive cells become sea states.

use serde::Deserialize;

use crate::AssessError;
use crate::field_check::{check, config};
use crate::sea_state_spec::SeaStateToml;

/// `[scatter]`: a scatter diagram, probabilities of (Hs, period) cells for one spectrum kind.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ScatterToml {
    /// Spectrum family: `pm`, `jonswap` or `ittc`.
    pub(crate) kind: String,
    /// Significant wave heights of the rows, m.
    pub(crate) hs_m: Vec<f64>,
    /// Periods of the columns, s (T01 or Tp, see `period`).
    pub(crate) period_s: Vec<f64>,
    /// `"t01"` or `"tp"`; defaults to t01 for ITTC and tp otherwise.
    pub(crate) period: Option<String>,
    /// JONSWAP peak enhancement γ (default 3.3).
    pub(crate) gamma: Option<f64>,
    /// One row per Hs, one column per period.
    pub(crate) probability: Vec<Vec<f64>>,
}

impl ScatterToml {
    /// The cells with a positive probability as sea states, row by row.
    pub(crate) fn sea_states(&self) -> Result<Vec<SeaStateToml>, AssessError> {
        if self.probability.len() != self.hs_m.len() {
            return config(format!(
                "scatter.probability has {} rows: allowed one per scatter.hs_m ({})",
                self.probability.len(),
                self.hs_m.len()
            ));
        }
        let use_tp = match self.period.as_deref() {
            None => self.kind != "ittc",
            Some("tp") => true,
            Some("t01") => false,
            Some(other) => {
                return config(format!(
                    "scatter.period = \"{other}\": allowed \"t01\" or \"tp\""
                ));
            }
        };
        let mut states = Vec::new();
        for (i, (hs, row)) in self.hs_m.iter().zip(&self.probability).enumerate() {
            if row.len() != self.period_s.len() {
                return config(format!(
                    "scatter.probability[{i}] has {} columns: allowed one per scatter.period_s ({})",
                    row.len(),
                    self.period_s.len()
                ));
            }
            for (j, (t, p)) in self.period_s.iter().zip(row).enumerate() {
                check(
                    &format!("scatter.probability[{i}][{j}]"),
                    *p,
                    *p >= 0.0,
                    "[0, inf)",
                )?;
                if *p > 0.0 {
                    states.push(SeaStateToml {
                        kind: self.kind.clone(),
                        hs: Some(*hs),
                        tp: use_tp.then_some(*t),
                        t01: (!use_tp).then_some(*t),
                        gamma: self.gamma,
                        probability: *p,
                        cell: Some((i, j)),
                    });
                }
            }
        }
        Ok(states)
    }
}
