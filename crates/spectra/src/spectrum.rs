//! The [`Spectrum`] trait: a one-sided wave spectral density and the facts quadrature needs.

use std::sync::Arc;

/// A one-sided spectral density S(ω) of a stationary, zero-mean process.
///
/// `density` returns S in m²·s/rad (for elevation; m²·s/rad as well for an effective wave)
/// at the angular frequency ω in rad/s, so that the variance is σ² = ∫₀^∞ S(ω) dω in m²
/// (p1 eq 1.20 with the factor 1/π making the spectrum one-sided). It returns 0 for ω ≤ 0,
/// never NaN for a finite ω.
///
/// `shape` tells the quadrature of [`crate::SpectralMoments`] and the discretisations where
/// the energy sits, how fast the tail decays and where the density has kinks or integrable
/// singularities.
pub trait Spectrum: Send + Sync {
    /// Spectral density S(ω) in m²·s/rad at `omega_rad_s` (rad/s); zero for ω ≤ 0.
    fn density(&self, omega_rad_s: f64) -> f64;

    /// Integration hints for this spectrum.
    fn shape(&self) -> SpectralShape;

    /// S(`base_rad_s` + `offset_rad_s`), for a `base_rad_s` that is one of the shape's
    /// breakpoints and a small offset. Quadrature next to a breakpoint calls this, so that a
    /// spectrum with a singularity there can use the offset exactly instead of a sum rounded
    /// to the grid of f64 (see [`crate::EncounterSpectrum`]). The default adds the two.
    fn density_offset(&self, base_rad_s: f64, offset_rad_s: f64) -> f64 {
        self.density(base_rad_s + offset_rad_s)
    }
}

/// Where a spectrum's energy lies, for quadrature and discretisation.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectralShape {
    /// A frequency near the spectral peak, rad/s (> 0).
    pub peak_hint_rad_s: f64,
    /// Lowest frequency with non-zero density, rad/s (≥ 0).
    pub lower_rad_s: f64,
    /// Highest frequency with non-zero density, rad/s; `f64::INFINITY` for an unbounded tail.
    pub upper_rad_s: f64,
    /// Power p of the high-frequency tail S(ω) = O(ω^-p); `f64::INFINITY` when the support is
    /// bounded. The moment m_n converges without a cut-off only for n < p − 1.
    pub tail_exponent: f64,
    /// Frequencies (rad/s) where the density has a kink, a jump or an integrable singularity
    /// such as (ω* − ω)^-½; quadrature splits there and clusters nodes towards them.
    pub breakpoints_rad_s: Vec<f64>,
}

impl<S: Spectrum + ?Sized> Spectrum for &S {
    fn density(&self, omega_rad_s: f64) -> f64 {
        (**self).density(omega_rad_s)
    }
    fn shape(&self) -> SpectralShape {
        (**self).shape()
    }
    fn density_offset(&self, base_rad_s: f64, offset_rad_s: f64) -> f64 {
        (**self).density_offset(base_rad_s, offset_rad_s)
    }
}

impl<S: Spectrum + ?Sized> Spectrum for Box<S> {
    fn density(&self, omega_rad_s: f64) -> f64 {
        (**self).density(omega_rad_s)
    }
    fn shape(&self) -> SpectralShape {
        (**self).shape()
    }
    fn density_offset(&self, base_rad_s: f64, offset_rad_s: f64) -> f64 {
        (**self).density_offset(base_rad_s, offset_rad_s)
    }
}

impl<S: Spectrum + ?Sized> Spectrum for Arc<S> {
    fn density(&self, omega_rad_s: f64) -> f64 {
        (**self).density(omega_rad_s)
    }
    fn shape(&self) -> SpectralShape {
        (**self).shape()
    }
    fn density_offset(&self, base_rad_s: f64, offset_rad_s: f64) -> f64 {
        (**self).density_offset(base_rad_s, offset_rad_s)
    }
}
