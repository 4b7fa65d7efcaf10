//! JONSWAP spectrum of a fetch-limited sea (p1 eq 1.22) and its (Hs, Tp, γ) form.

use crate::{G_M_S2, SpectralMoments, SpectralShape, Spectrum, SpectrumError};
use pararoll_numeric::{at_least, in_range, positive};

/// Width σ of the peak enhancement below the peak, ω ≤ ωp (p1 eq 1.22).
pub const JONSWAP_SIGMA_BELOW_PEAK: f64 = 0.07;
/// Width σ of the peak enhancement above the peak, ω > ωp (p1 eq 1.22).
pub const JONSWAP_SIGMA_ABOVE_PEAK: f64 = 0.09;
/// Peak enhancement factor γ of the mean JONSWAP spectrum (p1 eq 1.22).
pub const JONSWAP_MEAN_GAMMA: f64 = 3.3;
/// Largest γ the standard (1 − 0.287 ln γ) normalisation accepts.
pub const JONSWAP_STANDARD_MAX_GAMMA: f64 = 10.0;

/// How the (Hs, Tp, γ) form sets its level.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Deserialize, serde::Serialize),
    serde(rename_all = "kebab-case")
)]
pub enum JonswapNormalisation {
    /// The factor (1 − 0.287 ln γ) of offshore standards (DNV-RP-C205 style). Over γ in
    /// [1, 7] its Hs is off by at most 0.9 %: −0.16 % at γ = 1.5, +0.14 % at γ = 4, −0.88 % at
    /// γ = 7, exact at γ = 1 (measured in this crate's tests).
    #[default]
    Standard,
    /// Scale numerically so that 4√m0 = Hs to 1e-9 relative.
    Exact,
}

/// JONSWAP spectrum S(ω) = A ω⁻⁵ exp(−1.25 (ωp/ω)⁴) γ^r,
/// r = exp(−(ω − ωp)²/(2σ²ωp²)), σ = 0.07 for ω ≤ ωp and 0.09 above (p1 eq 1.22), m²·s/rad.
///
/// - [`Jonswap::from_fetch`]: p1 eq 1.22 with A = α g², α = 0.076 (U10²/(F g))^0.22,
///   ωp = 22 (g²/(U10 F))^⅓ and γ = 3.3.
/// - [`Jonswap::from_hs_tp`]: A = (5/16) Hs² ωp⁴ (1 − 0.287 ln γ), ωp = 2π/Tp, or exactly
///   renormalised ([`JonswapNormalisation`]).
///
/// ```
/// use pararoll_spectra::{Jonswap, JonswapNormalisation, SpectralMoments};
/// let s = Jonswap::from_hs_tp(4.0, 9.0, 3.3, JonswapNormalisation::Exact)?;
/// let m = SpectralMoments::of(&s, None)?;
/// assert!((m.hs_m() - 4.0).abs() < 1e-8);
/// # Ok::<(), pararoll_spectra::SpectrumError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jonswap {
    level: f64,
    omega_p_rad_s: f64,
    ln_gamma: f64,
    gamma: f64,
    /// 1/(σ ωp) below and above the peak.
    inv_width_below: f64,
    inv_width_above: f64,
}

impl Jonswap {
    /// Fetch form of p1 eq 1.22: wind speed `u10_m_s` (m/s) at 10 m over fetch `fetch_m` (m).
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] unless both are finite and > 0.
    pub fn from_fetch(u10_m_s: f64, fetch_m: f64) -> Result<Self, SpectrumError> {
        let u = positive("u10_m_s", u10_m_s)?;
        let f = positive("fetch_m", fetch_m)?;
        let alpha = 0.076 * (u * u / (f * G_M_S2)).powf(0.22);
        let omega_p = 22.0 * (G_M_S2 * G_M_S2 / (u * f)).cbrt();
        Ok(Self::with_level(
            alpha * G_M_S2 * G_M_S2,
            omega_p,
            JONSWAP_MEAN_GAMMA,
        ))
    }

    /// (Hs, Tp, γ) form: significant height `hs_m` (m), peak period `tp_s` (s), peak
    /// enhancement `gamma` (≥ 1; 1 gives Pierson–Moskowitz).
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] for `hs_m` or `tp_s` not finite and > 0, or `gamma`
    /// not finite and ≥ 1. With [`JonswapNormalisation::Standard`] γ must also be ≤ 10: the
    /// factor 1 − 0.287 ln γ is an approximation fitted for moderate γ (about 1–7), and it turns
    /// negative past γ ≈ 32.7 (S < 0); [`JonswapNormalisation::Exact`] takes any γ ≥ 1.
    pub fn from_hs_tp(
        hs_m: f64,
        tp_s: f64,
        gamma: f64,
        normalisation: JonswapNormalisation,
    ) -> Result<Self, SpectrumError> {
        let hs = positive("hs_m", hs_m)?;
        let tp = positive("tp_s", tp_s)?;
        let gamma = at_least("gamma", gamma, 1.0, "[1, inf), finite")?;
        if normalisation == JonswapNormalisation::Standard {
            in_range(
                "gamma",
                gamma,
                ..=JONSWAP_STANDARD_MAX_GAMMA,
                "[1, 10] with the standard (1 − 0.287 ln γ) normalisation; use the exact normalisation beyond",
            )?;
        }
        let omega_p = std::f64::consts::TAU / tp;
        let pm_level = 5.0 / 16.0 * hs * hs * omega_p.powi(4);
        let standard = Self::with_level(pm_level * (1.0 - 0.287 * gamma.ln()), omega_p, gamma);
        match normalisation {
            JonswapNormalisation::Standard => Ok(standard),
            JonswapNormalisation::Exact => {
                let unit = Self::with_level(1.0, omega_p, gamma);
                let m0 = SpectralMoments::moment(&unit, 0, None)?;
                Ok(Self::with_level(hs * hs / (16.0 * m0), omega_p, gamma))
            }
        }
    }

    fn with_level(level: f64, omega_p_rad_s: f64, gamma: f64) -> Self {
        Self {
            level,
            omega_p_rad_s,
            ln_gamma: gamma.ln(),
            gamma,
            inv_width_below: 1.0 / (JONSWAP_SIGMA_BELOW_PEAK * omega_p_rad_s),
            inv_width_above: 1.0 / (JONSWAP_SIGMA_ABOVE_PEAK * omega_p_rad_s),
        }
    }

    /// Peak frequency ωp, rad/s.
    pub fn peak_rad_s(&self) -> f64 {
        self.omega_p_rad_s
    }

    /// Peak period 2π/ωp, s.
    pub fn tp_s(&self) -> f64 {
        std::f64::consts::TAU / self.omega_p_rad_s
    }

    /// Peak enhancement factor γ.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// The level A of A ω⁻⁵ …, m²·rad⁴/s⁴ (α g² in the fetch form).
    pub fn level(&self) -> f64 {
        self.level
    }
}

impl Spectrum for Jonswap {
    #[inline]
    fn density(&self, omega_rad_s: f64) -> f64 {
        let w = omega_rad_s;
        if w <= 0.0 || !w.is_finite() {
            return 0.0;
        }
        let wp = self.omega_p_rad_s;
        let inv = 1.0 / w;
        let inv2 = inv * inv;
        let ratio = wp * inv;
        let ratio2 = ratio * ratio;
        let inv_width = if w <= wp {
            self.inv_width_below
        } else {
            self.inv_width_above
        };
        let d = (w - wp) * inv_width;
        let d2 = d * d;
        // Far from the peak r < e^-40 and γ^r = 1 to within rounding: skip the second exp.
        let enhancement = if d2 > 80.0 {
            0.0
        } else {
            (-0.5 * d2).exp() * self.ln_gamma
        };
        self.level * inv2 * inv2 * inv * (-1.25 * ratio2 * ratio2 + enhancement).exp()
    }

    fn shape(&self) -> SpectralShape {
        SpectralShape {
            peak_hint_rad_s: self.omega_p_rad_s,
            lower_rad_s: 0.0,
            upper_rad_s: f64::INFINITY,
            tail_exponent: 5.0,
            breakpoints_rad_s: vec![self.omega_p_rad_s],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fetch_form_matches_p1_eq_1_22() {
        let s = Jonswap::from_fetch(20.0, 100e3).unwrap();
        let g: f64 = 9.81;
        let alpha = 0.076 * (400.0 / (100e3 * g)).powf(0.22);
        let wp = 22.0 * (g * g / (20.0 * 100e3)).powf(1.0 / 3.0);
        for w in [0.5 * wp, 0.9 * wp, wp, 1.3 * wp, 3.0 * wp] {
            let w: f64 = w;
            let sigma = if w <= wp { 0.07 } else { 0.09 };
            let r = (-(w - wp) * (w - wp) / (2.0 * sigma * sigma * wp * wp)).exp();
            let e = alpha * g * g / w.powi(5) * (-1.25 * (wp / w).powi(4)).exp() * 3.3f64.powf(r);
            assert!((s.density(w) / e - 1.0).abs() < 1e-13, "w = {w}");
        }
    }

    #[test]
    fn gamma_one_is_pierson_moskowitz() {
        let j = Jonswap::from_hs_tp(5.0, 10.0, 1.0, JonswapNormalisation::Standard).unwrap();
        let pm = crate::PiersonMoskowitz::from_hs_tp(5.0, 10.0).unwrap();
        for w in [0.3, 0.6, 0.9, 2.0] {
            assert!((j.density(w) / pm.density(w) - 1.0).abs() < 1e-13);
        }
    }

    #[test]
    fn standard_normalisation_error_over_gamma_is_small() {
        let mut worst: f64 = 0.0;
        for i in 0..=60 {
            let gamma = 1.0 + 0.1 * f64::from(i);
            let j = Jonswap::from_hs_tp(1.0, 10.0, gamma, JonswapNormalisation::Standard).unwrap();
            let hs = SpectralMoments::of(&j, None).unwrap().hs_m();
            worst = worst.max((hs - 1.0).abs());
        }
        // Documented on JonswapNormalisation::Standard.
        assert!(worst < 0.009, "worst Hs error {worst}");
        assert!(worst > 0.001, "the approximation is not exact: {worst}");
    }

    #[test]
    fn rejects_bad_input() {
        let n = JonswapNormalisation::Standard;
        assert!(Jonswap::from_hs_tp(5.0, 10.0, 0.99, n).is_err());
        assert!(Jonswap::from_hs_tp(5.0, 10.0, f64::NAN, n).is_err());
        assert!(Jonswap::from_fetch(0.0, 1e5).is_err());
        assert!(Jonswap::from_fetch(10.0, -1.0).is_err());
        let e = Jonswap::from_fetch(10.0, 0.0).unwrap_err();
        assert!(e.to_string().contains("fetch_m"));
    }
}

#[cfg(test)]
mod gamma_range_tests {
    use super::*;
    use crate::Spectrum;

    #[test]
    fn standard_normalisation_refuses_gamma_where_its_factor_fails() {
        let e = Jonswap::from_hs_tp(4.0, 10.0, 40.0, JonswapNormalisation::Standard).unwrap_err();
        assert!(e.to_string().contains("gamma"), "{e}");
        // The exact normalisation takes it, and stays non-negative with Hs exact.
        let j = Jonswap::from_hs_tp(4.0, 10.0, 40.0, JonswapNormalisation::Exact).unwrap();
        assert!(j.density(0.63) > 0.0);
        let m0 = crate::SpectralMoments::moment(&j, 0, None).unwrap();
        assert!((4.0 * m0.sqrt() - 4.0).abs() < 1e-8);
        assert!(Jonswap::from_hs_tp(4.0, 10.0, 10.0, JonswapNormalisation::Standard).is_ok());
    }
}
