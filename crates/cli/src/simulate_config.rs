//! The TOML input of `pararoll simulate` (documented in docs/simulate.md).

use serde::Deserialize;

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

/// The model and its parameters (`[model]` table with `kind = "…"`).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum ModelConfig {
    /// p1 eq 1.3.
    Mathieu {
        /// Damping b, 1/s.
        b: f64,
        /// Restoring c, 1/s².
        c: f64,
        /// Modulation d, 1/s².
        d: f64,
        /// Modulation frequency, rad/s.
        omega: f64,
        /// Initial (φ rad, φ̇ rad/s).
        initial: [f64; 2],
    },
    /// p1 eqs 1.1–1.2 per unit inertia.
    ParametricPendulum {
        /// b = B/(I + A), 1/s.
        b: f64,
        /// ω0, rad/s.
        omega0: f64,
        /// GM_a/GM_m.
        h: f64,
        /// Encounter frequency, rad/s.
        omega: f64,
        /// Initial (φ rad, φ̇ rad/s).
        initial: [f64; 2],
    },
    /// p2 eqs 18–21.
    Roll {
        /// Linear damping β1, 1/s.
        beta1: f64,
        /// Cubic damping β3, s/rad².
        beta3: f64,
        /// Natural roll frequency, rad/s.
        omega0: f64,
        /// Calm-water GM, m.
        gm_m: f64,
        /// γ1, γ3, γ5, γ7, γ9 of GZ/GM.
        gamma: [f64; 5],
        /// ρ1, ρ2, … of ΔGM(y), m/mⁿ.
        rho: Vec<f64>,
        /// Initial (φ rad, φ̇ rad/s).
        initial: [f64; 2],
        /// What drives y.
        excitation: ExcitationConfig,
    },
    /// p1 eq 1.5.
    SpringPendulum {
        /// M, kg.
        mass_kg: f64,
        /// m, kg.
        pendulum_mass_kg: f64,
        /// l, m.
        length_m: f64,
        /// k, N/m.
        stiffness_n_m: f64,
        /// b, N·s/m.
        heave_damping: f64,
        /// c, N·m·s.
        roll_damping: f64,
        /// Floor amplitude α, m.
        amplitude_m: f64,
        /// Forcing frequency, rad/s.
        omega: f64,
        /// Initial (z, ż, φ, φ̇).
        initial: [f64; 4],
    },
    /// p1 eq 1.12.
    SpringDoublePendulum {
        /// M, kg.
        mass_kg: f64,
        /// k, N/m.
        stiffness_n_m: f64,
        /// b, N·s/m.
        heave_damping: f64,
        /// m1 (roll), m2 (pitch), kg.
        pendulum_mass_kg: [f64; 2],
        /// l1, l2, m.
        length_m: [f64; 2],
        /// c1, c2.
        pendulum_damping: [f64; 2],
        /// Initial (z, ż, φ1, φ̇1, φ2, φ̇2).
        initial: [f64; 6],
    },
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
    /// y = the output of a linear filter (p2 eq 20): the 8-state Itô system by Euler–Maruyama.
    Filter {
        /// α_1…α_n.
        alpha: Vec<f64>,
        /// Gain k.
        k: f64,
    },
}
