//! The spring–double pendulum for heave–roll–pitch (p1 eqs 1.9–1.13).

use pararoll_integrate::OdeSystem;
use pararoll_numeric::GRAVITY_M_S2;

use crate::ShipError;
use pararoll_numeric::{non_negative, positive};

/// The parameters of p1 eqs 1.9–1.12 as given (with the `serde` feature, the model's table);
/// [`SpringDoublePendulumParams::check`] makes the [`SpringDoublePendulum`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct SpringDoublePendulumParams {
    /// M, kg.
    pub mass_kg: f64,
    /// Spring stiffness k, N/m.
    pub stiffness_n_m: f64,
    /// Heave damping b, N·s/m (0 in p1's analysis).
    pub heave_damping: f64,
    /// Pendulum masses m_1 (roll), m_2 (pitch), kg.
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "pararoll_numeric::exact_length::array")
    )]
    pub pendulum_mass_kg: [f64; 2],
    /// Pendulum lengths l_1, l_2, m.
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "pararoll_numeric::exact_length::array")
    )]
    pub length_m: [f64; 2],
    /// Pendulum damping c_1, c_2, m/s (per unit mass and length, as in p1 eq 1.12b–c).
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "pararoll_numeric::exact_length::array")
    )]
    pub pendulum_damping: [f64; 2],
}

/// A mass M on a spring k (damping b) carrying two pendulums m_i, l_i (damping c_i) that swing
/// in perpendicular planes: i = 1 roll, i = 2 pitch (p1 §1.4). State
/// (z, ż, φ1, φ̇1, φ2, φ̇2), SI units. Checked parameters ([`SpringDoublePendulumParams`],
/// which it derefs to for reading), made only by [`SpringDoublePendulumParams::check`] or by
/// deserialising its table, which checks.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "SpringDoublePendulumParams",
        into = "SpringDoublePendulumParams"
    )
)]
pub struct SpringDoublePendulum(SpringDoublePendulumParams);

impl std::ops::Deref for SpringDoublePendulum {
    type Target = SpringDoublePendulumParams;

    fn deref(&self) -> &SpringDoublePendulumParams {
        &self.0
    }
}

impl TryFrom<SpringDoublePendulumParams> for SpringDoublePendulum {
    type Error = ShipError;

    fn try_from(p: SpringDoublePendulumParams) -> Result<Self, ShipError> {
        p.check()
    }
}

impl From<SpringDoublePendulum> for SpringDoublePendulumParams {
    fn from(m: SpringDoublePendulum) -> Self {
        m.0
    }
}

impl SpringDoublePendulumParams {
    /// The model of these parameters, checked.
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] for a mass, stiffness or length not > 0 or a negative damping.
    pub fn check(self) -> Result<SpringDoublePendulum, ShipError> {
        positive("mass_kg", self.mass_kg)?;
        positive("stiffness_n_m", self.stiffness_n_m)?;
        non_negative("heave_damping", self.heave_damping)?;
        for i in 0..2 {
            positive("pendulum_mass_kg", self.pendulum_mass_kg[i])?;
            positive("length_m", self.length_m[i])?;
            non_negative("pendulum_damping", self.pendulum_damping[i])?;
        }
        Ok(SpringDoublePendulum(self))
    }
}

impl SpringDoublePendulum {
    /// The uncoupled frequencies (ω0 heave, ω1 roll, ω2 pitch) of p1 eq 1.14d, rad/s.
    pub fn frequencies(&self) -> [f64; 3] {
        let total = self.mass_kg + self.pendulum_mass_kg[0] + self.pendulum_mass_kg[1];
        [
            (self.stiffness_n_m / total).sqrt(),
            (GRAVITY_M_S2 / self.length_m[0]).sqrt(),
            (GRAVITY_M_S2 / self.length_m[1]).sqrt(),
        ]
    }

    /// The energies (heave, roll, pitch, total), J, from the kinetic energy of p1 eq 1.9 and
    /// the potential energy of eq 1.10. Heave holds ½Mż² + ½kz² plus the pendulums' shares
    /// of ż; each pendulum's term holds ½m_i(l_i φ̇_i)² + m_i g l_i(1 − cos φ_i) and the
    /// cross term m_i ż l_i φ̇_i sin φ_i. The total is conserved without damping.
    pub fn energies(&self, x: &[f64; 6]) -> [f64; 4] {
        let zd = x[1];
        let mut heave = 0.5 * self.mass_kg * zd * zd + 0.5 * self.stiffness_n_m * x[0] * x[0];
        let mut parts = [0.0; 2];
        for i in 0..2 {
            let (m, l) = (self.pendulum_mass_kg[i], self.length_m[i]);
            let (phi, phid) = (x[2 + 2 * i], x[3 + 2 * i]);
            heave += 0.5 * m * zd * zd;
            parts[i] = 0.5 * m * (l * phid).powi(2)
                + m * zd * l * phid * phi.sin()
                + m * GRAVITY_M_S2 * l * (1.0 - phi.cos());
        }
        [heave, parts[0], parts[1], heave + parts[0] + parts[1]]
    }
}

impl OdeSystem<6> for SpringDoublePendulum {
    /// p1 eq 1.12, solved for the accelerations: from (b)–(c),
    /// φ̈_i = −(c_i φ̇_i + (g + z̈) sin φ_i)/l_i; substituted into (a),
    /// z̈ (M + Σm_i cos²φ_i) = −b ż − k z − Σ m_i (l_i φ̇_i² cos φ_i − sin φ_i (c_i φ̇_i + g sin φ_i)).
    fn rhs(&self, _t: f64, x: &[f64; 6]) -> [f64; 6] {
        let mut lhs = self.mass_kg;
        let mut rhs = -self.heave_damping * x[1] - self.stiffness_n_m * x[0];
        for i in 0..2 {
            let (m, l, c) = (
                self.pendulum_mass_kg[i],
                self.length_m[i],
                self.pendulum_damping[i],
            );
            let (phi, phid) = (x[2 + 2 * i], x[3 + 2 * i]);
            let (s, co) = phi.sin_cos();
            lhs += m * co * co;
            rhs -= m * (l * phid * phid * co - s * (c * phid + GRAVITY_M_S2 * s));
        }
        let zdd = rhs / lhs;
        let mut out = [x[1], zdd, 0.0, 0.0, 0.0, 0.0];
        for i in 0..2 {
            let (l, c) = (self.length_m[i], self.pendulum_damping[i]);
            let (phi, phid) = (x[2 + 2 * i], x[3 + 2 * i]);
            out[2 + 2 * i] = phid;
            out[3 + 2 * i] = -(c * phid + (GRAVITY_M_S2 + zdd) * phi.sin()) / l;
        }
        out
    }
}

/// The small-angle system of p1 eq 1.13 (undamped), state as [`SpringDoublePendulum`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearisedDoublePendulum(pub SpringDoublePendulum);

impl OdeSystem<6> for LinearisedDoublePendulum {
    /// p1 eq 1.13: φ̈_i = −(g + z̈) φ_i / l_i and
    /// (M + Σm_i) z̈ + k z + Σ m_i l_i (φ̈_i φ_i + φ̇_i² − ½ φ̇_i² φ_i²) = 0, solved for z̈.
    fn rhs(&self, _t: f64, x: &[f64; 6]) -> [f64; 6] {
        let p = &self.0;
        let mut lhs = p.mass_kg;
        let mut rhs = -p.stiffness_n_m * x[0];
        for i in 0..2 {
            let (m, l) = (p.pendulum_mass_kg[i], p.length_m[i]);
            let (phi, phid) = (x[2 + 2 * i], x[3 + 2 * i]);
            // m l φ̈ φ = −m (g + z̈) φ².
            lhs += m - m * phi * phi;
            rhs -= m * l * (phid * phid - 0.5 * phid * phid * phi * phi)
                - m * GRAVITY_M_S2 * phi * phi;
        }
        let zdd = rhs / lhs;
        let mut out = [x[1], zdd, 0.0, 0.0, 0.0, 0.0];
        for i in 0..2 {
            out[2 + 2 * i] = x[3 + 2 * i];
            out[3 + 2 * i] = -(GRAVITY_M_S2 + zdd) * x[2 + 2 * i] / p.length_m[i];
        }
        out
    }
}
