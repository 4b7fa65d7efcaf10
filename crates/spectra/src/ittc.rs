//! ITTC two-parameter spectrum (p2 eq 1).

use crate::two_parameter::TwoParameterShape;
use crate::{SpectralShape, Spectrum, SpectrumError};
use pararoll_numeric::positive;

/// ITTC spectrum S(ω) = 173 H²/(T01⁴ ω⁵) · exp(−691/(T01⁴ ω⁴)) of p2 eq 1, m²·s/rad.
///
/// `h13_m` is the significant wave height H1/3 and `t01_s` the mean period T01 = 2π m0/m1.
/// The printed constants are rounded, so the formula reproduces its own parameters only
/// approximately: 4√m0 = 4·√(173/2764)·H = 1.000723·H and 2π m0/m1 = 1.000064·T01
/// (closed forms of the A ω⁻⁵ exp(−B ω⁻⁴) family). The coefficients are used as printed, so
/// values match other implementations of p2 eq 1.
///
/// ```
/// use pararoll_spectra::{Ittc, Spectrum};
/// let s = Ittc::new(5.0, 9.99)?;
/// assert!(s.density(0.5) > 0.0);
/// # Ok::<(), pararoll_spectra::SpectrumError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ittc {
    shape: TwoParameterShape,
    h13_m: f64,
    t01_s: f64,
}

impl Ittc {
    /// ITTC spectrum for significant height `h13_m` (m) and mean period `t01_s` (s).
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] unless both are finite and > 0.
    pub fn new(h13_m: f64, t01_s: f64) -> Result<Self, SpectrumError> {
        let h = positive("h13_m", h13_m)?;
        let t = positive("t01_s", t01_s)?;
        let t4 = t.powi(4);
        Ok(Self {
            shape: TwoParameterShape {
                a: 173.0 * h * h / t4,
                b: 691.0 / t4,
            },
            h13_m: h,
            t01_s: t,
        })
    }

    /// The significant wave height parameter H1/3, m.
    pub fn h13_m(&self) -> f64 {
        self.h13_m
    }

    /// The mean period parameter T01, s.
    pub fn t01_s(&self) -> f64 {
        self.t01_s
    }

    /// Variance m0 = 173 H²/(4·691), m² (closed form).
    pub fn variance_m2(&self) -> f64 {
        self.shape.m0()
    }

    /// Peak period 2π/ωp with ωp = (4·691/5)^¼ / T01, s (closed form).
    pub fn tp_s(&self) -> f64 {
        std::f64::consts::TAU / self.shape.peak_rad_s()
    }
}

impl Spectrum for Ittc {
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
    fn matches_p2_eq1() {
        let s = Ittc::new(5.0, 9.99).unwrap();
        let w: f64 = 0.45;
        let t4 = 9.99f64.powi(4);
        let expected = 173.0 * 25.0 / (t4 * w.powi(5)) * (-691.0 / (t4 * w.powi(4))).exp();
        assert!((s.density(w) / expected - 1.0).abs() < 1e-14);
        assert!((s.variance_m2() - 173.0 * 25.0 / 2764.0).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_input() {
        assert!(Ittc::new(0.0, 10.0).is_err());
        assert!(Ittc::new(5.0, -1.0).is_err());
        assert!(Ittc::new(f64::NAN, 10.0).is_err());
        assert!(Ittc::new(5.0, f64::INFINITY).is_err());
    }
}
