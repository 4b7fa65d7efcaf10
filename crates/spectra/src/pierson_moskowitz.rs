//! Pierson–Moskowitz spectrum of a fully developed sea (p1 eq 1.21).

use crate::two_parameter::TwoParameterShape;
use crate::{G_M_S2, SpectralShape, Spectrum, SpectrumError};
use pararoll_numeric::positive;

/// Phillips' constant α of the Pierson–Moskowitz spectrum (p1 eq 1.21).
pub const PM_ALPHA: f64 = 8.1e-3;
/// Coefficient of the exponent of the Pierson–Moskowitz spectrum (p1 eq 1.21).
pub const PM_EXPONENT_COEFFICIENT: f64 = 0.74;
/// Ratio U19.5 / U10 of the wind speeds at 19.5 m and 10 m used to set ω0 (p1 after eq 1.21).
pub const U19_5_OVER_U10: f64 = 1.026;

/// Pierson–Moskowitz spectrum S(ω) = α g² ω⁻⁵ exp(−0.74 (ω0/ω)⁴), one-sided, m²·s/rad.
///
/// Two ways to build it:
/// - [`PiersonMoskowitz::from_wind`]: the wind form of p1 eq 1.21, α = 8.1·10⁻³,
///   ω0 = g/U19.5 with U19.5 = 1.026·U10. **p1 eq 1.21 as printed lacks the fourth power
///   on ω0/ω**; with the printed exponent the variance would be about 60 times too large
///   (Hs ≈ 76 m at U10 = 21 m/s). This type implements the standard form with the power 4.
/// - [`PiersonMoskowitz::from_hs_tp`]: the two-parameter form
///   S = (5/16) Hs² ωp⁴ ω⁻⁵ exp(−1.25 (ωp/ω)⁴), ωp = 2π/Tp, exactly normalised: 4√m0 = Hs.
///
/// Both are the same shape A ω⁻⁵ exp(−B ω⁻⁴); m0 = A/(4B) and ωp = (4B/5)^¼ are closed forms.
///
/// ```
/// use pararoll_spectra::{PiersonMoskowitz, Spectrum};
/// let pm = PiersonMoskowitz::from_hs_tp(5.0, 10.0)?;
/// assert!((pm.hs_m() - 5.0).abs() < 1e-12);
/// assert!(pm.density(0.6) > 0.0);
/// # Ok::<(), pararoll_spectra::SpectrumError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PiersonMoskowitz {
    shape: TwoParameterShape,
}

impl PiersonMoskowitz {
    /// Wind form of p1 eq 1.21 (with the standard fourth power), wind speed `u10_m_s` at 10 m.
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] unless `u10_m_s` is finite and > 0.
    pub fn from_wind(u10_m_s: f64) -> Result<Self, SpectrumError> {
        let u10 = positive("u10_m_s", u10_m_s)?;
        let omega0 = G_M_S2 / (U19_5_OVER_U10 * u10);
        Ok(Self {
            shape: TwoParameterShape {
                a: PM_ALPHA * G_M_S2 * G_M_S2,
                b: PM_EXPONENT_COEFFICIENT * omega0.powi(4),
            },
        })
    }

    /// Two-parameter form with significant wave height `hs_m` (m) and peak period `tp_s` (s).
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] unless both are finite and > 0.
    pub fn from_hs_tp(hs_m: f64, tp_s: f64) -> Result<Self, SpectrumError> {
        let hs = positive("hs_m", hs_m)?;
        let tp = positive("tp_s", tp_s)?;
        Ok(Self {
            shape: TwoParameterShape::from_hs_peak(hs, std::f64::consts::TAU / tp),
        })
    }

    /// Significant wave height 4√m0, m (closed form).
    pub fn hs_m(&self) -> f64 {
        self.shape.hs_m()
    }

    /// Peak period 2π/ωp, s (closed form).
    pub fn tp_s(&self) -> f64 {
        std::f64::consts::TAU / self.shape.peak_rad_s()
    }

    /// Variance m0 = ∫ S dω, m² (closed form).
    pub fn variance_m2(&self) -> f64 {
        self.shape.m0()
    }
}

impl Spectrum for PiersonMoskowitz {
    #[inline]
    fn density(&self, omega_rad_s: f64) -> f64 {
        self.shape.density(omega_rad_s)
    }
    fn shape(&self) -> SpectralShape {
        self.shape.shape()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wind_form_matches_the_formula() {
        let pm = PiersonMoskowitz::from_wind(21.0).unwrap();
        let w0 = 9.81 / (1.026 * 21.0);
        let w: f64 = 0.5;
        let expected = 8.1e-3 * 9.81 * 9.81 / w.powi(5) * (-0.74 * (w0 / w).powi(4)).exp();
        assert!((pm.density(w) / expected - 1.0).abs() < 1e-14);
        // Hs = 4 sqrt(alpha g^2 / (4 * 0.74 * w0^4)), about 0.21 U19.5^2 / g.
        let hs = 4.0 * (8.1e-3 * 9.81 * 9.81 / (4.0 * 0.74 * w0.powi(4))).sqrt();
        assert!((pm.hs_m() - hs).abs() < 1e-12);
        assert!((pm.hs_m() - 9.90).abs() < 0.01);
    }

    #[test]
    fn hs_tp_form_peaks_at_tp() {
        let pm = PiersonMoskowitz::from_hs_tp(3.0, 8.0).unwrap();
        assert!((pm.tp_s() - 8.0).abs() < 1e-12);
        let wp = std::f64::consts::TAU / 8.0;
        assert!(pm.density(wp) > pm.density(wp * 1.001));
        assert!(pm.density(wp) > pm.density(wp * 0.999));
    }

    #[test]
    fn rejects_bad_input() {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(PiersonMoskowitz::from_wind(bad).is_err());
            assert!(PiersonMoskowitz::from_hs_tp(bad, 10.0).is_err());
            assert!(PiersonMoskowitz::from_hs_tp(5.0, bad).is_err());
        }
        let err = PiersonMoskowitz::from_hs_tp(-2.0, 10.0).unwrap_err();
        assert!(err.to_string().contains("hs_m"));
    }

    #[test]
    fn density_is_zero_off_the_positive_axis() {
        let pm = PiersonMoskowitz::from_hs_tp(5.0, 10.0).unwrap();
        assert_eq!(pm.density(0.0), 0.0);
        assert_eq!(pm.density(-1.0), 0.0);
        assert_eq!(pm.density(1e-3), 0.0);
        assert!(pm.density(1e6).is_finite());
    }
}
