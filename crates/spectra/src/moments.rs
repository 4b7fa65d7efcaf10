//! Spectral moments and the sea-state parameters derived from them.

use crate::{SpectralShape, Spectrum, SpectrumError};
use pararoll_numeric::integrate_pieces;

/// Moments m_n = ∫ ωⁿ S(ω) dω (units m²·(rad/s)ⁿ) of a spectrum and the periods built on them.
///
/// Computed by adaptive Gauss–Kronrod quadrature to relative tolerance
/// [`SpectralMoments::RELATIVE_TOLERANCE`], split at the spectrum's peak and breakpoints.
/// A moment that diverges because of the spectrum's tail (m4 of any ω⁻⁵ spectrum, m2 of an
/// encounter spectrum in head seas) is `None` unless an upper cut-off frequency is given.
///
/// ```
/// use pararoll_spectra::{PiersonMoskowitz, SpectralMoments};
/// let m = SpectralMoments::of(&PiersonMoskowitz::from_hs_tp(5.0, 10.0)?, None)?;
/// assert!((m.hs_m() - 5.0).abs() < 1e-8);
/// assert!(m.m4().is_none()); // diverges for an ω⁻⁵ tail
/// # Ok::<(), pararoll_spectra::SpectrumError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralMoments {
    m: [Option<f64>; 5],
    peak_rad_s: f64,
    cutoff_rad_s: Option<f64>,
}

impl SpectralMoments {
    /// Relative tolerance of every moment's quadrature.
    pub const RELATIVE_TOLERANCE: f64 = 1e-10;

    /// The single moment m_`order` of `spectrum`, integrated up to `cutoff_rad_s` (rad/s) or
    /// to infinity when `None`.
    ///
    /// # Errors
    /// [`SpectrumError::DivergentMoment`] when the integral to infinity diverges,
    /// [`SpectrumError::InvalidBand`] for a cut-off that is not > the spectrum's lowest
    /// frequency, and quadrature errors.
    pub fn moment<S: Spectrum + ?Sized>(
        spectrum: &S,
        order: u32,
        cutoff_rad_s: Option<f64>,
    ) -> Result<f64, SpectrumError> {
        let shape = spectrum.shape();
        moment_with_shape(spectrum, &shape, order, cutoff_rad_s)
    }

    /// m0…m4 and the peak frequency of `spectrum`, with an optional cut-off (rad/s).
    ///
    /// # Errors
    /// [`SpectrumError::ZeroVariance`] when m0 = 0, [`SpectrumError::DivergentMoment`] when
    /// m0 or m1 diverge, and the errors of [`SpectralMoments::moment`].
    pub fn of<S: Spectrum + ?Sized>(
        spectrum: &S,
        cutoff_rad_s: Option<f64>,
    ) -> Result<Self, SpectrumError> {
        let shape = spectrum.shape();
        let mut m = [None; 5];
        for (n, slot) in m.iter_mut().enumerate() {
            let order = n as u32;
            *slot = match moment_with_shape(spectrum, &shape, order, cutoff_rad_s) {
                Ok(v) => Some(v),
                Err(SpectrumError::DivergentMoment { .. }) if order >= 2 => None,
                Err(e) => return Err(e),
            };
        }
        if m[0] == Some(0.0) {
            return Err(SpectrumError::ZeroVariance);
        }
        Ok(Self {
            m,
            peak_rad_s: peak_frequency_with_shape(spectrum, &shape),
            cutoff_rad_s,
        })
    }

    /// m0, the variance, m².
    pub fn m0(&self) -> f64 {
        self.m[0].unwrap_or(f64::NAN)
    }
    /// m1, m²·rad/s.
    pub fn m1(&self) -> f64 {
        self.m[1].unwrap_or(f64::NAN)
    }
    /// m2, m²·rad²/s², if it converges.
    pub fn m2(&self) -> Option<f64> {
        self.m[2]
    }
    /// m3, m²·rad³/s³, if it converges.
    pub fn m3(&self) -> Option<f64> {
        self.m[3]
    }
    /// m4, m²·rad⁴/s⁴, if it converges.
    pub fn m4(&self) -> Option<f64> {
        self.m[4]
    }
    /// The cut-off frequency used, rad/s.
    pub fn cutoff_rad_s(&self) -> Option<f64> {
        self.cutoff_rad_s
    }
    /// Significant wave height Hs = 4√m0, m.
    pub fn hs_m(&self) -> f64 {
        4.0 * self.m0().sqrt()
    }
    /// Mean period T01 = 2π m0/m1, s.
    pub fn t01_s(&self) -> f64 {
        std::f64::consts::TAU * self.m0() / self.m1()
    }
    /// Mean zero-upcrossing period Tz = T02 = 2π √(m0/m2), s, if m2 converges.
    pub fn tz_s(&self) -> Option<f64> {
        self.m2()
            .map(|m2| std::f64::consts::TAU * (self.m0() / m2).sqrt())
    }
    /// Frequency of the spectral maximum, rad/s.
    pub fn peak_rad_s(&self) -> f64 {
        self.peak_rad_s
    }
    /// Peak period Tp = 2π/ωp, s.
    pub fn tp_s(&self) -> f64 {
        std::f64::consts::TAU / self.peak_rad_s
    }
    /// Longuet-Higgins' spectral width ν = √(m0 m2/m1² − 1) (dimensionless), if m2 converges.
    pub fn bandwidth(&self) -> Option<f64> {
        self.m2().map(|m2| {
            (self.m0() * m2 / (self.m1() * self.m1()) - 1.0)
                .max(0.0)
                .sqrt()
        })
    }
}

fn moment_with_shape<S: Spectrum + ?Sized>(
    spectrum: &S,
    shape: &SpectralShape,
    order: u32,
    cutoff_rad_s: Option<f64>,
) -> Result<f64, SpectrumError> {
    let upper = match cutoff_rad_s {
        Some(c) => {
            if !(c.is_finite() && c > shape.lower_rad_s) {
                return Err(SpectrumError::InvalidBand {
                    lower_rad_s: shape.lower_rad_s,
                    upper_rad_s: c,
                    reason: "the cut-off must be finite and above the spectrum's lowest frequency",
                });
            }
            c.min(shape.upper_rad_s)
        }
        None => {
            if shape.upper_rad_s.is_infinite() && f64::from(order) >= shape.tail_exponent - 1.0 {
                return Err(SpectrumError::DivergentMoment {
                    order,
                    tail_exponent: shape.tail_exponent,
                });
            }
            shape.upper_rad_s
        }
    };
    integrate_band(spectrum, shape, order, shape.lower_rad_s, upper, 0.0)
}

/// ∫ ωⁿ S(ω) dω over [lower, upper] with the shape's breakpoints and peak as split points,
/// to relative tolerance [`SpectralMoments::RELATIVE_TOLERANCE`] or absolute `abs_tol`.
pub(crate) fn integrate_band<S: Spectrum + ?Sized>(
    spectrum: &S,
    shape: &SpectralShape,
    order: u32,
    lower: f64,
    upper: f64,
    abs_tol: f64,
) -> Result<f64, SpectrumError> {
    if upper <= lower {
        return Ok(0.0);
    }
    let n = order as i32;
    let integrand = |base: f64, offset: f64| {
        let s = spectrum.density_offset(base, offset);
        if s == 0.0 {
            0.0
        } else {
            (base + offset).powi(n) * s
        }
    };
    // An initial partition in quarter octaves from ωp/8 to 16 ωp: a coarse first panel could
    // step over a narrow lobe (Grim's transfer function has a zero between lobes) and report
    // convergence without having seen it.
    let plain_splits: Vec<f64> = (-12..=16)
        .map(|k| shape.peak_hint_rad_s * 2f64.powf(f64::from(k) / 4.0))
        .collect();
    let integral = integrate_pieces(
        integrand,
        lower,
        upper,
        &shape.breakpoints_rad_s,
        &plain_splits,
        SpectralMoments::RELATIVE_TOLERANCE,
        abs_tol,
    )?;
    Ok(integral.value)
}

/// Frequency of the maximum of `spectrum`, rad/s: a dense log-spaced scan around the shape's
/// peak hint refined by golden-section search.
pub fn peak_frequency<S: Spectrum + ?Sized>(spectrum: &S) -> f64 {
    peak_frequency_with_shape(spectrum, &spectrum.shape())
}

fn peak_frequency_with_shape<S: Spectrum + ?Sized>(spectrum: &S, shape: &SpectralShape) -> f64 {
    let hint = shape.peak_hint_rad_s;
    let lo = (hint / 30.0).max(shape.lower_rad_s).max(1e-9);
    let hi = (hint * 30.0).min(shape.upper_rad_s);
    if !(hi > lo) {
        return hint;
    }
    let n = 3000;
    let ratio = (hi / lo).powf(1.0 / f64::from(n));
    let mut grid: Vec<f64> = (0..=n).map(|i| lo * ratio.powi(i)).collect();
    grid.extend(
        shape
            .breakpoints_rad_s
            .iter()
            .copied()
            .filter(|w| *w > lo && *w < hi),
    );
    grid.push(hint);
    grid.sort_by(f64::total_cmp);
    let (best, _) = grid
        .iter()
        .enumerate()
        .map(|(i, &w)| (i, spectrum.density(w)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((0, 0.0));
    if spectrum.density(grid[best]).is_infinite() {
        return grid[best];
    }
    let (mut a, mut b) = (
        grid[best.saturating_sub(1)],
        grid[(best + 1).min(grid.len() - 1)],
    );
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..100 {
        if b - a <= 1e-12 * b {
            break;
        }
        let c = b - phi * (b - a);
        let d = a + phi * (b - a);
        if spectrum.density(c) >= spectrum.density(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let candidate = 0.5 * (a + b);
    if spectrum.density(candidate) >= spectrum.density(grid[best]) {
        candidate
    } else {
        grid[best]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Ittc, PiersonMoskowitz};

    #[test]
    fn closed_form_moments_of_the_two_parameter_family() {
        let s = Ittc::new(5.0, 9.99).unwrap();
        let m = SpectralMoments::of(&s, None).unwrap();
        let t4 = 9.99f64.powi(4);
        let (a, b) = (173.0 * 25.0 / t4, 691.0 / t4);
        // m_n = (A/4) B^((n-4)/4) Γ(1 - n/4); Γ(3/4) and Γ(1/2).
        let gamma_3_4 = 1.225_416_702_465_177_6;
        let gamma_1_2 = std::f64::consts::PI.sqrt();
        assert!((m.m0() / (a / (4.0 * b)) - 1.0).abs() < 1e-10);
        assert!((m.m1() / (a / 4.0 * b.powf(-0.75) * gamma_3_4) - 1.0).abs() < 1e-10);
        assert!((m.m2().unwrap() / (a / 4.0 * b.powf(-0.5) * gamma_1_2) - 1.0).abs() < 1e-10);
        assert!(m.m4().is_none());
        assert!((m.t01_s() / 9.99 - 1.0).abs() < 1e-4);
    }

    #[test]
    fn cutoff_makes_m4_finite_and_is_validated() {
        let s = PiersonMoskowitz::from_hs_tp(5.0, 10.0).unwrap();
        let m = SpectralMoments::of(&s, Some(3.0)).unwrap();
        assert!(m.m4().unwrap() > 0.0);
        assert!(SpectralMoments::of(&s, Some(-1.0)).is_err());
        assert!(SpectralMoments::of(&s, Some(f64::NAN)).is_err());
        assert!(matches!(
            SpectralMoments::moment(&s, 4, None),
            Err(SpectrumError::DivergentMoment { order: 4, .. })
        ));
    }

    #[test]
    fn peak_is_found() {
        let s = PiersonMoskowitz::from_hs_tp(5.0, 12.0).unwrap();
        let m = SpectralMoments::of(&s, None).unwrap();
        assert!((m.tp_s() - 12.0).abs() < 1e-6);
    }
}
