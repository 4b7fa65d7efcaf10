//! The error type of the assess crate.

/// Everything that can go wrong along the chain, with the layer it came from.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum AssessError {
    /// A parameter outside its range, named with its unit.
    #[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// Name of the parameter, with its unit.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// The text of an assessment or a simulation is not valid TOML of its shape.
    #[error("invalid TOML: {0}")]
    Toml(String),
    /// A field of an assessment, a simulation or a merged shard out of its range or in
    /// conflict with another; the message starts with the field's path in the file
    /// (`ship.gm_m`, `sea_states[2].hs`, …).
    #[error("{0}")]
    Config(String),
    /// The work an assessment asks for exceeds a stated limit.
    #[error("{what} = {requested:.3e}: allowed at most {limit:.3e} ({hint})")]
    TooMuchWork {
        /// What was counted, in the file's words.
        what: &'static str,
        /// The count asked for.
        requested: f64,
        /// The limit.
        limit: f64,
        /// How to stay under it.
        hint: &'static str,
    },
    /// From the spectra layer.
    #[error("spectrum: {0}")]
    Spectrum(#[from] pararoll_spectra::SpectrumError),
    /// From the filter layer.
    #[error("filter: {0}")]
    Filter(#[from] pararoll_filter::FilterError),
    /// From the closure layer.
    #[error("closure: {0}")]
    Closure(#[from] pararoll_closure::ClosureError),
    /// From the hull layer.
    #[error("ship: {0}")]
    Hull(#[from] pararoll_hull::HullError),
    /// From the roll-model layer.
    #[error("ship: roll model: {0}")]
    Ship(#[from] pararoll_ship::ShipError),
    /// From the wave synthesis (a superposition record).
    #[error("wave synthesis: {0}")]
    Synth(#[from] pararoll_synth::SynthError),
    /// From the integrators.
    #[error("simulation: {0}")]
    Integrate(#[from] pararoll_integrate::IntegrateError),
    /// From the risk layer.
    #[error("risk: {0}")]
    Risk(#[from] pararoll_risk::RiskError),
    /// The Monte Carlo ensemble left the physical range (roll beyond ±π or not finite): the
    /// statistics would be meaningless, so none are given.
    #[error(
        "realisation {realisation}: roll left the physical range at t = {t_s} s \
         (|φ| > π or not finite); the ship capsizes or the model is outside its range"
    )]
    BlownUp {
        /// Index of the first realisation that blew up.
        realisation: usize,
        /// Time of the blow-up, s.
        t_s: f64,
    },
    /// One sea state of an assessment failed; which one.
    #[error("sea_states[{index}]: {source}")]
    SeaState {
        /// Index of the sea state (the `[[sea_states]]` first, then the scatter cells).
        index: usize,
        /// What failed.
        source: Box<AssessError>,
    },
}

/// numeric's validator error as the assessment's [`AssessError::OutOfRange`], the same shape.
impl From<pararoll_numeric::OutOfRange> for AssessError {
    fn from(e: pararoll_numeric::OutOfRange) -> Self {
        Self::OutOfRange {
            name: e.name,
            value: e.value,
            allowed: e.allowed,
        }
    }
}
