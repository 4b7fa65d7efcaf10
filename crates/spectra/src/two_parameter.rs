//! The two-parameter family S(ω) = A ω⁻⁵ exp(−B ω⁻⁴) shared by Pierson–Moskowitz and ITTC.

use crate::{SpectralShape, Spectrum};

/// S(ω) = A ω⁻⁵ exp(−B ω⁻⁴), A in m²·rad⁴/s⁴, B in rad⁴/s⁴.
///
/// Its moments have closed forms: m_n = (A/4) B^((n−4)/4) Γ(1 − n/4) for n < 4, so
/// m0 = A/(4B), and the peak is at ω_p = (4B/5)^(1/4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TwoParameterShape {
    pub(crate) a: f64,
    pub(crate) b: f64,
}

impl TwoParameterShape {
    /// The shape with significant wave height `hs_m` (= 4√m0) and peak frequency `omega_p`.
    pub(crate) fn from_hs_peak(hs_m: f64, omega_p_rad_s: f64) -> Self {
        let wp4 = omega_p_rad_s.powi(4);
        Self {
            a: 5.0 / 16.0 * hs_m * hs_m * wp4,
            b: 1.25 * wp4,
        }
    }

    pub(crate) fn density(&self, omega: f64) -> f64 {
        if omega <= 0.0 || !omega.is_finite() {
            return 0.0;
        }
        let inv = 1.0 / omega;
        let inv2 = inv * inv;
        let inv4 = inv2 * inv2;
        // exp(-B/ω⁴) underflows to 0 long before ω⁻⁵ overflows, so this never yields NaN.
        self.a * inv4 * inv * (-self.b * inv4).exp()
    }

    pub(crate) fn m0(&self) -> f64 {
        self.a / (4.0 * self.b)
    }

    pub(crate) fn peak_rad_s(&self) -> f64 {
        (0.8 * self.b).powf(0.25)
    }

    pub(crate) fn hs_m(&self) -> f64 {
        4.0 * self.m0().sqrt()
    }

    pub(crate) fn shape(&self) -> SpectralShape {
        SpectralShape {
            peak_hint_rad_s: self.peak_rad_s(),
            lower_rad_s: 0.0,
            upper_rad_s: f64::INFINITY,
            tail_exponent: 5.0,
            breakpoints_rad_s: Vec::new(),
        }
    }
}

impl Spectrum for TwoParameterShape {
    fn density(&self, omega_rad_s: f64) -> f64 {
        TwoParameterShape::density(self, omega_rad_s)
    }
    fn shape(&self) -> SpectralShape {
        TwoParameterShape::shape(self)
    }
}
