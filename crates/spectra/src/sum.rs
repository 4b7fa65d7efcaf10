//! Sums of spectra, e.g. swell plus wind sea.

use std::sync::Arc;

use crate::{SpectralShape, Spectrum, SpectrumError};

/// The sum S(ω) = Σ S_i(ω) of independent sea components (swell + wind sea), m²·s/rad.
///
/// The variance of the sum is the sum of the variances. The shape reports the peak of the
/// component with the highest peak density and keeps every component's peak and breakpoints
/// as quadrature breakpoints, so two-peaked seas integrate accurately.
///
/// ```
/// use std::sync::Arc;
/// use pararoll_spectra::{PiersonMoskowitz, SpectrumSum, Spectrum};
/// let swell = Arc::new(PiersonMoskowitz::from_hs_tp(2.0, 16.0)?);
/// let wind = Arc::new(PiersonMoskowitz::from_hs_tp(3.0, 7.0)?);
/// let sea = SpectrumSum::new(vec![swell, wind])?;
/// assert!(sea.density(0.4) > 0.0);
/// # Ok::<(), pararoll_spectra::SpectrumError>(())
/// ```
#[derive(Clone)]
pub struct SpectrumSum {
    parts: Vec<Arc<dyn Spectrum>>,
}

impl std::fmt::Debug for SpectrumSum {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SpectrumSum")
            .field("components", &self.parts.len())
            .finish()
    }
}

impl SpectrumSum {
    /// The sum of `parts`.
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] (parameter `components`) when `parts` is empty.
    pub fn new(parts: Vec<Arc<dyn Spectrum>>) -> Result<Self, SpectrumError> {
        pararoll_numeric::count_at_least("components", parts.len(), 1, "at least one spectrum")?;
        Ok(Self { parts })
    }

    /// The components, in the order given.
    pub fn parts(&self) -> &[Arc<dyn Spectrum>] {
        &self.parts
    }
}

impl Spectrum for SpectrumSum {
    fn density(&self, omega_rad_s: f64) -> f64 {
        self.parts.iter().map(|p| p.density(omega_rad_s)).sum()
    }

    fn density_offset(&self, base_rad_s: f64, offset_rad_s: f64) -> f64 {
        self.parts
            .iter()
            .map(|p| p.density_offset(base_rad_s, offset_rad_s))
            .sum()
    }

    fn shape(&self) -> SpectralShape {
        let shapes: Vec<SpectralShape> = self.parts.iter().map(|p| p.shape()).collect();
        let peak = shapes
            .iter()
            .map(|s| s.peak_hint_rad_s)
            .max_by(|a, b| self.density(*a).total_cmp(&self.density(*b)))
            .unwrap_or(1.0);
        let mut breakpoints: Vec<f64> = shapes
            .iter()
            .flat_map(|s| {
                s.breakpoints_rad_s
                    .iter()
                    .copied()
                    .chain(std::iter::once(s.peak_hint_rad_s))
            })
            .filter(|w| *w != peak)
            .collect();
        breakpoints.sort_by(f64::total_cmp);
        breakpoints.dedup();
        SpectralShape {
            peak_hint_rad_s: peak,
            lower_rad_s: shapes
                .iter()
                .map(|s| s.lower_rad_s)
                .fold(f64::INFINITY, f64::min),
            upper_rad_s: shapes.iter().map(|s| s.upper_rad_s).fold(0.0, f64::max),
            tail_exponent: shapes
                .iter()
                .map(|s| s.tail_exponent)
                .fold(f64::INFINITY, f64::min),
            breakpoints_rad_s: breakpoints,
        }
    }
}
