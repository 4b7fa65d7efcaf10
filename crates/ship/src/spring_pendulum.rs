//! The heave–roll spring-pendulum (p1 eqs 1.5–1.8).

use pararoll_integrate::OdeSystem;
use pararoll_numeric::GRAVITY_M_S2;

use crate::ShipError;
use pararoll_numeric::{non_negative, positive};

/// The parameters of p1 eq 1.5 as given (with the `serde` feature, the model's table under the
/// names of docs/simulate.md); [`SpringPendulumParams::check`] makes the [`SpringPendulum`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct SpringPendulumParams {
    /// Oscillator mass M, kg.
    #[cfg_attr(feature = "serde", serde(rename = "mass_kg"))]
    pub mass_m_kg: f64,
    /// Pendulum mass m, kg.
    pub pendulum_mass_kg: f64,
    /// Pendulum length l, m.
    pub length_m: f64,
    /// Spring stiffness k, N/m.
    pub stiffness_n_m: f64,
    /// Heave damping b, N·s/m.
    pub heave_damping: f64,
    /// Roll damping c, N·m·s.
    pub roll_damping: f64,
    /// Floor amplitude α, m.
    pub amplitude_m: f64,
    /// Forcing frequency ω, rad/s.
    pub omega: f64,
}

/// p1 eq 1.5: a mass M on a damped spring (stiffness k, damping b) carrying a pendulum of mass m,
/// length l and rotational damping c, on a floor moved as α cos ωt:
/// (M + m)(z̈ − αω² cos ωt) + b ż + k z + m l (φ̈ sin φ + φ̇² cos φ) = 0,
/// m l² φ̈ + c φ̇ + m g l sin φ + m l (z̈ − αω² cos ωt) sin φ = 0. SI units; state (z, ż, φ, φ̇).
/// Checked parameters ([`SpringPendulumParams`], which it derefs to for reading), made only by
/// [`SpringPendulumParams::check`] or by deserialising its table, which checks.
///
/// ```compile_fail,E0423
/// use pararoll_ship::{SpringPendulum, SpringPendulumParams};
/// let p = SpringPendulumParams {
///     mass_m_kg: 1.0, pendulum_mass_kg: 1.0, length_m: -1.0, stiffness_n_m: 1.0,
///     heave_damping: 0.0, roll_damping: 0.0, amplitude_m: 0.0, omega: 1.0,
/// };
/// let _unchecked = SpringPendulum(p);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(
    feature = "serde",
    serde(try_from = "SpringPendulumParams", into = "SpringPendulumParams")
)]
pub struct SpringPendulum(SpringPendulumParams);

impl std::ops::Deref for SpringPendulum {
    type Target = SpringPendulumParams;

    fn deref(&self) -> &SpringPendulumParams {
        &self.0
    }
}

impl TryFrom<SpringPendulumParams> for SpringPendulum {
    type Error = ShipError;

    fn try_from(p: SpringPendulumParams) -> Result<Self, ShipError> {
        p.check()
    }
}

impl From<SpringPendulum> for SpringPendulumParams {
    fn from(m: SpringPendulum) -> Self {
        m.0
    }
}

impl SpringPendulumParams {
    /// The model of these parameters, checked.
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] for masses, length, stiffness or ω not > 0, or negative
    /// damping or amplitude.
    pub fn check(self) -> Result<SpringPendulum, ShipError> {
        positive("mass_kg", self.mass_m_kg)?;
        positive("pendulum_mass_kg", self.pendulum_mass_kg)?;
        positive("length_m", self.length_m)?;
        positive("stiffness_n_m", self.stiffness_n_m)?;
        non_negative("heave_damping", self.heave_damping)?;
        non_negative("roll_damping", self.roll_damping)?;
        non_negative("amplitude_m", self.amplitude_m)?;
        positive("omega", self.omega)?;
        Ok(SpringPendulum(self))
    }
}

impl SpringPendulum {
    /// The parameters, to derive another model from (`SpringPendulumParams { omega: 2.0,
    /// ..*m.params() }.check()`).
    pub fn params(&self) -> &SpringPendulumParams {
        &self.0
    }

    /// Eigenfrequency ω0 = √(k/(M + m)) of the oscillator, rad/s.
    pub fn oscillator_frequency(&self) -> f64 {
        (self.stiffness_n_m / (self.mass_m_kg + self.pendulum_mass_kg)).sqrt()
    }

    /// Small-angle pendulum frequency √(g/l), rad/s: the time scale τ = ω0 t of p1 eq 1.6.
    pub fn pendulum_frequency(&self) -> f64 {
        (GRAVITY_M_S2 / self.length_m).sqrt()
    }

    /// The dimensionless parameters of the linearisation (p1 eq 1.6), with time scaled by
    /// the pendulum frequency ω0 = √(g/l) (so that the ψ equation has unit stiffness and
    /// resonance sits at η = ω/ω0 ≈ 2); q² = k/(ω0²(M + m)) is then the squared ratio of the
    /// heave and roll frequencies.
    pub fn linearised(&self) -> LinearisedSpringPendulum {
        let w0 = self.pendulum_frequency();
        let total = self.mass_m_kg + self.pendulum_mass_kg;
        LinearisedSpringPendulum {
            kappa: self.heave_damping / (w0 * total),
            kappa0: self.roll_damping
                / (w0 * self.pendulum_mass_kg * self.length_m * self.length_m),
            q2: self.stiffness_n_m / (w0 * w0 * total),
            a: self.amplitude_m / self.length_m,
            eta: self.omega / w0,
        }
    }
}

impl SpringPendulum {
    /// The accelerations for a given floor acceleration `floor` (m/s²): the right-hand side of
    /// p1 eq 1.5 with αω² cos ωt replaced by any forcing.
    pub fn rhs_with_floor(&self, x: &[f64; 4], floor: f64) -> [f64; 4] {
        let (z, zd, phi, phid) = (x[0], x[1], x[2], x[3]);
        let (mm, m, l) = (self.mass_m_kg, self.pendulum_mass_kg, self.length_m);
        let (s, c) = phi.sin_cos();
        // Unknowns u = z̈ − floor and φ̈:
        // (M + m) u + m l s φ̈ = −b ż − k z − m l φ̇² c − (…)·0
        // m l s u + m l² φ̈ = −c_r φ̇ − m g l s
        let r1 = -self.heave_damping * zd - self.stiffness_n_m * z - m * l * phid * phid * c;
        let r2 = -self.roll_damping * phid - m * GRAVITY_M_S2 * l * s;
        let (a11, a12, a21, a22) = (mm + m, m * l * s, m * l * s, m * l * l);
        let det = a11 * a22 - a12 * a21;
        let u = (r1 * a22 - a12 * r2) / det;
        let phidd = (a11 * r2 - a21 * r1) / det;
        [zd, u + floor, phid, phidd]
    }
}

impl OdeSystem<4> for SpringPendulum {
    fn rhs(&self, t: f64, x: &[f64; 4]) -> [f64; 4] {
        let floor = self.amplitude_m * self.omega * self.omega * (self.omega * t).cos();
        self.rhs_with_floor(x, floor)
    }
}

/// The spring-pendulum with an arbitrary floor acceleration a(t) (m/s²), e.g. the heave force
/// of an irregular sea divided by the heaving mass (p1 §1.5.6).
#[derive(Debug, Clone)]
pub struct ForcedSpringPendulum<'a, F> {
    /// The model (its `amplitude_m` and `omega` are unused).
    pub model: &'a SpringPendulum,
    /// Floor acceleration a(t), m/s².
    pub floor_acceleration: F,
}

impl<F: Fn(f64) -> f64 + Sync> OdeSystem<4> for ForcedSpringPendulum<'_, F> {
    fn rhs(&self, t: f64, x: &[f64; 4]) -> [f64; 4] {
        self.model.rhs_with_floor(x, (self.floor_acceleration)(t))
    }
}

/// The dimensionless linearisation of p1 eq 1.6: u'' + κu' + q²u = 0 and
/// ψ'' + κ0 ψ' + ψ − aη²[(1 + A) cos ητ + B sin ητ] ψ = 0, τ = ω0 t.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearisedSpringPendulum {
    /// κ = b/(ω0 (M + m)).
    pub kappa: f64,
    /// κ0 = c/(ω0 m l²).
    pub kappa0: f64,
    /// q² = k/(ω0² (M + m)).
    pub q2: f64,
    /// a = α/l.
    pub a: f64,
    /// η = ω/ω0.
    pub eta: f64,
}

impl LinearisedSpringPendulum {
    /// (A, B) of p1 eq 1.6 at the frequency ratio `eta`: A = η²(q² − η²)/Δ, B = κη³/Δ with
    /// Δ = (q² − η²)² + (κη)².
    pub fn a_b(&self, eta: f64) -> (f64, f64) {
        let d = (self.q2 - eta * eta).powi(2) + (self.kappa * eta).powi(2);
        (
            eta * eta * (self.q2 - eta * eta) / d,
            self.kappa * eta.powi(3) / d,
        )
    }

    /// The instability threshold a_lin(η) of p1 eq 1.7 (dimensionless floor amplitude α/l).
    pub fn threshold_a_lin(&self, eta: f64) -> f64 {
        let (a, b) = self.a_b(eta);
        let num = (1.0 - 0.25 * eta * eta).powi(2) + 0.25 * self.kappa0 * self.kappa0 * eta * eta;
        2.0 / (eta * eta) * (num / ((1.0 + a).powi(2) + b * b)).sqrt()
    }
}

/// p1 eq 1.8: the threshold wave amplitude a_thr = a_lin l ω² M_h / S(ω), m, from a_lin, the
/// equivalent pendulum length l = g T²/(4π²) (m), the frequency ω (rad/s), the heaving mass
/// M_h (kg) and the heave transfer function S(ω) (N/m: force per unit wave amplitude).
pub fn threshold_wave_amplitude_m(
    a_lin: f64,
    length_m: f64,
    omega: f64,
    heave_mass_kg: f64,
    transfer_n_m: f64,
) -> f64 {
    a_lin * length_m * omega * omega * heave_mass_kg / transfer_n_m
}

/// The equivalent pendulum length l = g T²/(4π²) of a roll period T (s), m (p1 §1.3.1).
pub fn equivalent_pendulum_length_m(roll_period_s: f64) -> f64 {
    GRAVITY_M_S2 * roll_period_s * roll_period_s
        / (4.0 * std::f64::consts::PI * std::f64::consts::PI)
}
