//! The TOML input of `pararoll simulate` (documented in docs/simulate.md).

use pararoll_filter::LinearFilter;
use pararoll_ship::{
    DampedMathieu, ParametricPendulum, RollModel, SpringDoublePendulum, SpringPendulum,
};
use serde::de::{DeserializeOwned, Error as _};
use serde::{Deserialize, Deserializer};

/// A whole simulation request.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulateConfig {
    /// Simulated time, s.
    pub duration_s: f64,
    /// Time step, s.
    pub dt_s: f64,
    /// Keep every this many steps in CSV output (default 1).
    #[serde(default = "one")]
    pub record_every: usize,
    /// Master seed of the ensemble (default 0).
    #[serde(default)]
    pub seed: u64,
    /// Number of realisations (default 1); more than one needs a random excitation.
    #[serde(default = "one")]
    pub realisations: usize,
    /// `csv` (every recorded state of every realisation) or `summary` (JSON).
    #[serde(default)]
    pub output: OutputKind,
    /// Roll threshold for the outcome, degrees (default 20).
    #[serde(default = "twenty")]
    pub threshold_deg: f64,
    /// The model.
    pub model: ModelConfig,
}

fn one() -> usize {
    1
}

fn twenty() -> f64 {
    20.0
}

/// Output format.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum OutputKind {
    /// CSV rows `realisation,t_s,x1,x2,…`.
    #[default]
    Csv,
    /// JSON with the outcome and roll statistics of each realisation.
    Summary,
}

/// The model and its parameters (`[model]` table with `kind = "…"`): the keys of the library's
/// model, deserialised and validated by it (`pararoll-ship`'s `serde` feature), plus the
/// start state and, for roll, the excitation.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum ModelConfig {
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

/// One `[model]` table split in two: the library model `T` (its own keys, unknown ones refused
/// by it) and the CLI's keys `X` (named by [`CliKeys::KEYS`]).
#[derive(Debug, Clone)]
pub struct ModelTable<T, X> {
    /// The validated model.
    pub model: T,
    /// The start state and anything else the CLI adds.
    pub cli: X,
}

/// The keys of a `[model]` table that belong to the CLI, not to the library's model.
pub trait CliKeys: DeserializeOwned {
    /// Their names.
    const KEYS: &'static [&'static str];
}

impl<'de, T: DeserializeOwned, X: CliKeys> Deserialize<'de> for ModelTable<T, X> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let mut model = toml::Table::deserialize(d)?;
        let mut cli = toml::Table::new();
        for key in X::KEYS {
            if let Some(v) = model.remove(*key) {
                cli.insert((*key).to_owned(), v);
            }
        }
        Ok(Self {
            cli: X::deserialize(toml::Value::Table(cli)).map_err(D::Error::custom)?,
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

impl<A: DeserializeOwned> CliKeys for Start<A> {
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
    pub excitation: ExcitationConfig,
}

impl CliKeys for RollKeys {
    const KEYS: &'static [&'static str] = &["initial", "excitation"];
}

/// The excitation y(t) of the roll model (`[model.excitation]` with `kind = "…"`).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum ExcitationConfig {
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
