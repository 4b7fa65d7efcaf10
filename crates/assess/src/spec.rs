//! The assessment: one ship, its sea states and the analysis options, as read from TOML
//! (docs/assess.md) or any serde format of the same tables. Reading checks every field once,
//! named by its path in the file, and the work limits, before any work; an [`Assessment`]
//! cannot hold a value out of its range.

use serde::{Deserialize, Deserializer};

use crate::AssessError;
use crate::analysis_spec::{AnalysisSpec, AnalysisToml};
use crate::field_check::config;
use crate::scatter_toml::ScatterToml;
use crate::sea_state_spec::{SeaStateSpec, SeaStateToml};
use crate::ship_spec::{ShipSpec, ShipToml};

/// The whole file as written, before its check.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AssessmentToml {
    ship: ShipToml,
    #[serde(default)]
    sea_states: Vec<SeaStateToml>,
    scatter: Option<ScatterToml>,
    #[serde(default)]
    analysis: AnalysisToml,
}

/// A checked assessment: `[ship]` (the hull or restoring, loading, roll period and damping),
/// the sea states (the `[[sea_states]]` in order, then the positive cells of `[scatter]`) and
/// `[analysis]` (closure order, Monte Carlo size, thresholds, exposure, seed). Made by
/// [`Assessment::from_toml_str`], [`Assessment::from_deserializer`] or serde; its fields are
/// read through getters, never set:
/// ```compile_fail,E0616
/// # #[allow(dead_code)]
/// fn edit(a: &mut pararoll_assess::Assessment) {
///     a.analysis = a.analysis().clone();
/// }
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Assessment {
    ship: ShipSpec,
    sea_states: Vec<SeaStateSpec>,
    analysis: AnalysisSpec,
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
    /// fields, wrong types, with the line); [`AssessError::Config`] for a value out of its
    /// range, named by its path in the file; [`AssessError::TooMuchWork`] for more sea states
    /// than [`MAX_SEA_STATES`] or a Monte Carlo above [`crate::MAX_PATH_STEPS`].
    pub fn from_toml_str(text: &str) -> Result<Self, AssessError> {
        crate::reject_non_finite(text)?;
        let written: AssessmentToml =
            toml::from_str(text).map_err(|e| AssessError::Toml(e.to_string()))?;
        Self::check(written)
    }

    /// Reads an assessment from any serde format of the same tables, separating the two kinds
    /// of failure: the outer error is the format's, for a document of the wrong shape (unknown
    /// or missing fields, wrong types); the inner one is the check's, as
    /// [`Assessment::from_toml_str`]'s.
    ///
    /// # Errors
    /// The deserializer's error for a document of the wrong shape.
    pub fn from_deserializer<'de, D: Deserializer<'de>>(
        deserializer: D,
    ) -> Result<Result<Self, AssessError>, D::Error> {
        AssessmentToml::deserialize(deserializer).map(Self::check)
    }

    fn check(written: AssessmentToml) -> Result<Self, AssessError> {
        let ship = ShipSpec::check(written.ship)?;
        let mut states = written.sea_states;
        if let Some(scatter) = &written.scatter {
            states.extend(scatter.sea_states()?);
        }
        if states.is_empty() {
            return config(
                "sea_states: give at least one [[sea_states]] or a [scatter] with a positive cell"
                    .into(),
            );
        }
        if states.len() > MAX_SEA_STATES {
            return Err(AssessError::TooMuchWork {
                what: "sea states ([[sea_states]] plus the scatter's cells of positive probability)",
                requested: states.len() as f64,
                limit: MAX_SEA_STATES as f64,
                hint: "merge scatter cells or assess part of the scatter per run",
            });
        }
        let sea_states = states
            .into_iter()
            .enumerate()
            .map(|(i, st)| SeaStateSpec::check(i, st))
            .collect::<Result<Vec<_>, _>>()?;
        let total: f64 = sea_states.iter().map(SeaStateSpec::probability).sum();
        if !(total.is_finite() && total > 0.0) {
            return config(format!(
                "sea_states: the probabilities sum to {total}: allowed a positive, finite sum \
                 (the weights of the operational rate)"
            ));
        }
        let assessment = Self {
            ship,
            sea_states,
            analysis: AnalysisSpec::check(written.analysis)?,
        };
        assessment.check_work()?;
        Ok(assessment)
    }

    /// `[ship]`.
    pub fn ship(&self) -> &ShipSpec {
        &self.ship
    }

    /// The sea states: the `[[sea_states]]` in order, then the positive cells of `[scatter]`
    /// row by row. Their index here is the `sea_state` of the results; reading names a
    /// `[[sea_states]]` entry's fields `sea_states[i].…` by it, and a cell's by the scatter's
    /// own fields.
    pub fn sea_states(&self) -> &[SeaStateSpec] {
        &self.sea_states
    }

    /// `[analysis]`.
    pub fn analysis(&self) -> &AnalysisSpec {
        &self.analysis
    }
}

impl<'de> Deserialize<'de> for Assessment {
    /// Reads and checks an assessment; a failed check is the format's custom error with the
    /// check's message.
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        Self::from_deserializer(deserializer)?.map_err(serde::de::Error::custom)
    }
}
