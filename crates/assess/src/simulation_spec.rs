//! One simulation of a model of either paper, as `pararoll simulate` reads it from TOML
//! (documented in docs/simulate.md): the model, its start and excitation, the time grid, the
//! ensemble and what to keep. [`SimulationSpec::from_toml_str`] is the one way in, and checks
//! everything before any work; [`SimulationSpec::run`] runs it.

use pararoll_filter::LinearFilter;
use pararoll_integrate::TimeGrid;
use pararoll_ship::{
    DampedMathieu, ParametricPendulum, RollModel, SpringDoublePendulum, SpringPendulum,
};
use serde::de::{DeserializeOwned, Error as _};
use serde::{Deserialize, Deserializer};

use crate::AssessError;

/// A whole simulation request, checked when it is made: a value of this type passed every
/// check of [`SimulationSpec::from_toml_str`] (deserialising one checks it too).
#[derive(Debug, Clone, Deserialize)]
#[serde(try_from = "SimulationToml")]
pub struct SimulationSpec {
    pub(crate) duration_s: f64,
    pub(crate) dt_s: f64,
    pub(crate) record_every: usize,
    pub(crate) seed: u64,
    pub(crate) realisations: usize,
    pub(crate) output: SimulationOutput,
    pub(crate) threshold_deg: f64,
    pub(crate) model: ModelSpec,
}

/// The simulation file's keys as written, before the checks (docs/simulate.md).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SimulationToml {
    duration_s: f64,
    dt_s: f64,
    #[serde(default = "one")]
    record_every: usize,
    #[serde(default)]
    seed: u64,
    #[serde(default = "one")]
    realisations: usize,
    #[serde(default)]
    output: SimulationOutput,
    #[serde(default = "twenty")]
    threshold_deg: f64,
    model: ModelSpec,
}

impl TryFrom<SimulationToml> for SimulationSpec {
    type Error = AssessError;

    fn try_from(t: SimulationToml) -> Result<Self, AssessError> {
        let spec = Self {
            duration_s: t.duration_s,
            dt_s: t.dt_s,
            record_every: t.record_every,
            seed: t.seed,
            realisations: t.realisations,
            output: t.output,
            threshold_deg: t.threshold_deg,
            model: t.model,
        };
        spec.check()?;
        Ok(spec)
    }
}

impl SimulationSpec {
    /// Simulated time, s.
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// Time step, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Steps between observations (the CSV rows and the statistics; default 1).
    pub fn record_every(&self) -> usize {
        self.record_every
    }

    /// Master seed of the ensemble (default 0); realisation i uses the stream (seed, i).
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Number of realisations (default 1; more than one only with a random excitation).
    pub fn realisations(&self) -> usize {
        self.realisations
    }

    /// What is kept of each realisation (default CSV rows).
    pub fn output(&self) -> SimulationOutput {
        self.output
    }

    /// Roll threshold of the first exceedance, degrees (default 20).
    pub fn threshold_deg(&self) -> f64 {
        self.threshold_deg
    }

    /// The model, its start and excitation.
    pub fn model(&self) -> &ModelSpec {
        &self.model
    }
}

fn one() -> usize {
    1
}

fn twenty() -> f64 {
    20.0
}

/// What a simulation keeps of each realisation.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum SimulationOutput {
    /// Every recorded state (the shell's CSV rows `realisation,t_s,x1,x2,…`) and the
    /// statistics.
    #[default]
    Csv,
    /// The outcome and roll statistics of each realisation only.
    Summary,
}

/// The model and its parameters (`[model]` table with `kind = "…"`): the keys of the ship
/// crate's model, deserialised and validated by it (`pararoll-ship`'s `serde` feature), plus
/// the start state and, for roll, the excitation.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum ModelSpec {
    /// p1 eq 1.3: `b`, `c`, `d`, `omega`, and `initial` (φ rad, φ̇ rad/s).
    Mathieu(ModelTable<DampedMathieu, Start<[f64; 2]>>),
    /// p1 eqs 1.1–1.2 per unit inertia: `b`, `omega0`, `h`, `omega`, and `initial`.
    ParametricPendulum(ModelTable<ParametricPendulum, Start<[f64; 2]>>),
    /// p2 eqs 18–21: `beta1`, `beta3`, `omega0`, `gm_m`, `gamma` (or `restoring_table`),
    /// `rho` (or `gm_table`), `initial`, and `[model.excitation]`.
    Roll(Box<ModelTable<RollModel, RollKeys>>),
    /// p1 eq 1.5, and `initial` (z, ż, φ, φ̇).
    SpringPendulum(ModelTable<SpringPendulum, Start<[f64; 4]>>),
    /// p1 eq 1.12, and `initial` (z, ż, φ1, φ̇1, φ2, φ̇2).
    SpringDoublePendulum(ModelTable<SpringDoublePendulum, Start<[f64; 6]>>),
}

/// One `[model]` table split in two: the ship crate's model `T` (its own keys, unknown ones
/// refused by it) and the simulation's keys `X` (named by [`SimulationKeys::KEYS`]).
#[derive(Debug, Clone)]
pub struct ModelTable<T, X> {
    /// The validated model.
    pub model: T,
    /// The start state and, for roll, the excitation.
    pub keys: X,
}

/// The keys of a `[model]` table that belong to the simulation, not to the model.
pub trait SimulationKeys: DeserializeOwned {
    /// Their names.
    const KEYS: &'static [&'static str];
}

impl<'de, T: DeserializeOwned, X: SimulationKeys> Deserialize<'de> for ModelTable<T, X> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let mut model = toml::Table::deserialize(d)?;
        let mut keys = toml::Table::new();
        for key in X::KEYS {
            if let Some(v) = model.remove(*key) {
                keys.insert((*key).to_owned(), v);
            }
        }
        Ok(Self {
            keys: X::deserialize(toml::Value::Table(keys)).map_err(D::Error::custom)?,
            model: T::deserialize(toml::Value::Table(model)).map_err(D::Error::custom)?,
        })
    }
}

/// The start state of an ODE model.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Start<A> {
    /// The initial state, in the model's state order and units.
    pub initial: A,
}

impl<A: DeserializeOwned> SimulationKeys for Start<A> {
    const KEYS: &'static [&'static str] = &["initial"];
}

/// The roll model's start and excitation.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollKeys {
    /// Initial (φ rad, φ̇ rad/s): exactly two values.
    #[serde(deserialize_with = "pararoll_numeric::exact_length::array")]
    pub initial: [f64; 2],
    /// What drives y.
    pub excitation: ExcitationSpec,
}

impl SimulationKeys for RollKeys {
    const KEYS: &'static [&'static str] = &["initial", "excitation"];
}

/// The excitation y(t) of the roll model (`[model.excitation]` with `kind = "…"`).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum ExcitationSpec {
    /// y = A cos ωt.
    Regular {
        /// Amplitude, m.
        amplitude_m: f64,
        /// Frequency, rad/s.
        omega: f64,
    },
    /// y = the output of a linear filter (p2 eq 20), `alpha` (α_1…α_n) and `k`, checked by
    /// `pararoll-filter` (stable, even order): the 8-state Itô system by Euler–Maruyama.
    Filter(LinearFilter),
}

/// Most steps of one path.
const MAX_STEPS: usize = 1_000_000_000;
/// Most rows a simulation may record (realisations × observations).
pub const MAX_RECORDED_ROWS: f64 = 1e7;

impl SimulationSpec {
    /// Reads a simulation from TOML and checks it before any work: every number finite, the
    /// model's parameters (by the ship crate), the time grid, and the work and memory it asks
    /// for within their limits ([`crate::MAX_PATH_STEPS`], [`crate::MAX_REALISATIONS`],
    /// [`MAX_RECORDED_ROWS`]).
    ///
    /// # Errors
    /// [`AssessError::Toml`] for a non-finite number or a key out of place,
    /// [`AssessError::Integrate`] for a time grid out of range, [`AssessError::Config`] for
    /// the rest (more than one realisation of a deterministic model, a filter of another
    /// order than p2's, more work or rows than the limits), each naming its key.
    pub fn from_toml_str(text: &str) -> Result<Self, AssessError> {
        crate::reject_non_finite(text)?;
        let raw: SimulationToml =
            toml::from_str(text).map_err(|e| AssessError::Toml(e.to_string()))?;
        Self::try_from(raw)
    }

    /// The time grid of every realisation.
    ///
    /// # Errors
    /// [`AssessError::Integrate`] naming `dt_s`, `duration_s` or `record_every`.
    pub fn grid(&self) -> Result<TimeGrid, AssessError> {
        Ok(TimeGrid::new(
            self.duration_s,
            self.dt_s,
            self.record_every,
        )?)
    }

    fn check(&self) -> Result<(), AssessError> {
        let grid = self.grid()?;
        if self.realisations == 0 {
            return Err(config("realisations must be at least 1".into()));
        }
        if grid.steps() > MAX_STEPS {
            return Err(config(
                "more than 1e9 steps: raise dt_s or shorten duration_s".into(),
            ));
        }
        if self.record_every > grid.steps() {
            return Err(config(format!(
                "record_every = {} is more than the {} steps of duration_s / dt_s: nothing would be observed",
                self.record_every,
                grid.steps()
            )));
        }
        let path_steps = self.realisations as f64 * (self.duration_s / self.dt_s);
        if self.realisations > crate::MAX_REALISATIONS || path_steps > crate::MAX_PATH_STEPS {
            return Err(config(format!(
                "realisations = {} × duration_s / dt_s = {path_steps:.3e} path-steps: allowed at most {:.0e} path-steps and {} realisations (run shards with --shard I/N)",
                self.realisations,
                crate::MAX_PATH_STEPS,
                crate::MAX_REALISATIONS
            )));
        }
        let rows = path_steps / self.record_every as f64;
        if self.output == SimulationOutput::Csv && rows > MAX_RECORDED_ROWS {
            return Err(config(format!(
                "output = \"csv\" would hold {rows:.3e} rows (realisations × duration_s / (dt_s × record_every)): allowed at most {MAX_RECORDED_ROWS:.0e}; raise record_every or use output = \"summary\""
            )));
        }
        self.check_model()
    }

    /// What the model allows: more than one realisation only with a random excitation, and
    /// that filter of p2's order.
    fn check_model(&self) -> Result<(), AssessError> {
        match self.filter_excitation() {
            None if self.realisations > 1 => Err(config(
                "realisations > 1 needs a random excitation (model.excitation.kind = \"filter\")"
                    .into(),
            )),
            Some(f) if f.order() != crate::FILTER_ORDER => Err(config(format!(
                "model.excitation: the roll + filter SDE is built for p2's {}th-order filter; got order {}",
                crate::FILTER_ORDER,
                f.order()
            ))),
            _ => Ok(()),
        }
    }

    /// Whether the simulation is an ensemble that can run in shards: summary output of a roll
    /// model with a filter excitation.
    pub fn shardable(&self) -> bool {
        self.filter_excitation().is_some() && self.output == SimulationOutput::Summary
    }

    /// The filter driving a roll model (the ensemble's random excitation), if the model has
    /// one.
    fn filter_excitation(&self) -> Option<&LinearFilter> {
        match &self.model {
            ModelSpec::Roll(t) => match &t.keys.excitation {
                ExcitationSpec::Filter(filter) => Some(filter),
                ExcitationSpec::Regular { .. } => None,
            },
            _ => None,
        }
    }
}

fn config(message: String) -> AssessError {
    AssessError::Config(message)
}
