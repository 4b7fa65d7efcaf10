//! The nonlinear parametric pendulum of roll (p1 eqs 1.1–1.2).

use pararoll_integrate::OdeSystem;
use pararoll_numeric::GRAVITY_M_S2;

use crate::ShipError;
use pararoll_numeric::{finite, non_negative, positive};

/// (I + A) φ̈ + B φ̇ + C(t) sin φ = 0 with C(t) = ρ g Δ (GM_m + GM_a cos ωt) (p1 eqs 1.1–1.2),
/// written per unit inertia: φ̈ + b φ̇ + ω0² (1 + h cos ωt) sin φ = 0, with b = B/(I + A) (1/s),
/// ω0² = ρ g Δ GM_m/(I + A) (rad²/s²) and h = GM_a/GM_m. Here Δ is the displaced volume and
/// ω0 the small-angle natural frequency in calm water.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParametricPendulum {
    /// b = B/(I + A), 1/s.
    pub b: f64,
    /// ω0, rad/s.
    pub omega0: f64,
    /// h = GM_a/GM_m.
    pub h: f64,
    /// Encounter frequency ω, rad/s.
    pub omega: f64,
}

impl ParametricPendulum {
    /// From the per-unit-inertia coefficients.
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] for b < 0, ω0 or ω not > 0, or a non-finite h.
    pub fn new(b: f64, omega0: f64, h: f64, omega: f64) -> Result<Self, ShipError> {
        Ok(Self {
            b: non_negative("b", b)?,
            omega0: positive("omega0", omega0)?,
            h: finite("h", h)?,
            omega: positive("omega", omega)?,
        })
    }

    /// From the physical quantities of p1 eqs 1.1–1.2: roll inertia with added inertia
    /// `inertia_kg_m2` (I + A), damping `damping_n_m_s` (B, N·m·s), water density
    /// `rho_kg_m3`, displaced volume `volume_m3` (Δ), `gm_mean_m`, `gm_amplitude_m` and ω.
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] for any non-positive quantity (GM_a may be any finite value).
    pub fn from_physical(
        inertia_kg_m2: f64,
        damping_n_m_s: f64,
        rho_kg_m3: f64,
        volume_m3: f64,
        gm_mean_m: f64,
        gm_amplitude_m: f64,
        omega_rad_s: f64,
    ) -> Result<Self, ShipError> {
        let i = positive("inertia_kg_m2", inertia_kg_m2)?;
        let stiffness = positive("rho_kg_m3", rho_kg_m3)?
            * GRAVITY_M_S2
            * positive("volume_m3", volume_m3)?
            * positive("gm_mean_m", gm_mean_m)?;
        Self::new(
            non_negative("damping_n_m_s", damping_n_m_s)? / i,
            (stiffness / i).sqrt(),
            finite("gm_amplitude_m", gm_amplitude_m)? / gm_mean_m,
            omega_rad_s,
        )
    }

    /// Total energy per unit inertia ½φ̇² + ω0²(1 − cos φ) of the unmodulated, undamped
    /// pendulum (conserved when b = h = 0).
    pub fn energy(&self, x: &[f64; 2]) -> f64 {
        0.5 * x[1] * x[1] + self.omega0 * self.omega0 * (1.0 - x[0].cos())
    }

    /// GM(t)/GM_m = 1 + h cos ωt, for plotting beside the roll.
    pub fn gm_ratio(&self, t_s: f64) -> f64 {
        1.0 + self.h * (self.omega * t_s).cos()
    }
}

impl OdeSystem<2> for ParametricPendulum {
    fn rhs(&self, t: f64, x: &[f64; 2]) -> [f64; 2] {
        [
            x[1],
            -self.b * x[1] - self.omega0 * self.omega0 * self.gm_ratio(t) * x[0].sin(),
        ]
    }
}
