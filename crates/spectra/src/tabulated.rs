//! A spectrum given as a table, e.g. from measurements or a hindcast.

use pararoll_numeric::interpolate_within;

use crate::{SpectralShape, Spectrum, SpectrumError};

/// A tabulated one-sided spectrum: density values S_i (m²·s/rad) at a strictly increasing grid
/// ω_i (rad/s), linearly interpolated between points and zero outside [ω_0, ω_last].
///
/// ```
/// use pararoll_spectra::{Spectrum, TabulatedSpectrum};
/// let s = TabulatedSpectrum::new(vec![0.2, 0.5, 1.0], vec![0.0, 2.0, 0.0])?;
/// assert!((s.density(0.35) - 1.0).abs() < 1e-12);
/// assert_eq!(s.density(1.5), 0.0);
/// # Ok::<(), pararoll_spectra::SpectrumError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TabulatedSpectrum {
    omega_rad_s: Vec<f64>,
    density: Vec<f64>,
}

impl TabulatedSpectrum {
    /// A table of `density` (m²·s/rad) at `omega_rad_s` (rad/s).
    ///
    /// # Errors
    /// [`SpectrumError::InvalidTable`] naming the first bad row when the two vectors differ in
    /// length, have fewer than two points, or when a frequency is negative, not finite or not
    /// strictly above the previous one, or a density is negative or not finite.
    pub fn new(omega_rad_s: Vec<f64>, density: Vec<f64>) -> Result<Self, SpectrumError> {
        if omega_rad_s.len() != density.len() {
            return Err(SpectrumError::InvalidTable {
                index: omega_rad_s.len().min(density.len()),
                reason: "frequency and density columns differ in length",
            });
        }
        if omega_rad_s.len() < 2 {
            return Err(SpectrumError::InvalidTable {
                index: omega_rad_s.len(),
                reason: "need at least two points",
            });
        }
        for (i, (&w, &s)) in omega_rad_s.iter().zip(&density).enumerate() {
            if !w.is_finite() || w < 0.0 {
                return Err(SpectrumError::InvalidTable {
                    index: i,
                    reason: "frequency must be finite and >= 0 rad/s",
                });
            }
            if i > 0 && w <= omega_rad_s[i - 1] {
                return Err(SpectrumError::InvalidTable {
                    index: i,
                    reason: "frequencies must be strictly increasing",
                });
            }
            if !s.is_finite() || s < 0.0 {
                return Err(SpectrumError::InvalidTable {
                    index: i,
                    reason: "density must be finite and >= 0 m^2 s/rad",
                });
            }
        }
        Ok(Self {
            omega_rad_s,
            density,
        })
    }

    /// The frequency grid, rad/s.
    pub fn omega_rad_s(&self) -> &[f64] {
        &self.omega_rad_s
    }

    /// The density values, m²·s/rad.
    pub fn values(&self) -> &[f64] {
        &self.density
    }
}

impl Spectrum for TabulatedSpectrum {
    fn density(&self, omega_rad_s: f64) -> f64 {
        if !(omega_rad_s > 0.0) {
            return 0.0;
        }
        interpolate_within(&self.omega_rad_s, &self.density, omega_rad_s).unwrap_or(0.0)
    }

    fn shape(&self) -> SpectralShape {
        let peak_index = self
            .density
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map_or(0, |(i, _)| i);
        let w = &self.omega_rad_s;
        let peak = if w[peak_index] > 0.0 {
            w[peak_index]
        } else {
            w[1]
        };
        SpectralShape {
            peak_hint_rad_s: peak,
            lower_rad_s: w[0],
            upper_rad_s: w[w.len() - 1],
            tail_exponent: f64::INFINITY,
            breakpoints_rad_s: w.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_linearly_and_vanishes_outside() {
        let s = TabulatedSpectrum::new(vec![0.1, 0.3, 0.6], vec![1.0, 3.0, 0.0]).unwrap();
        assert_eq!(s.density(0.1), 1.0);
        assert!((s.density(0.2) - 2.0).abs() < 1e-12);
        assert_eq!(s.density(0.6), 0.0);
        assert_eq!(s.density(0.05), 0.0);
        assert_eq!(s.density(f64::NAN), 0.0);
    }

    #[test]
    fn rejects_bad_tables() {
        let bad = [
            (vec![0.1], vec![1.0]),
            (vec![0.1, 0.2], vec![1.0]),
            (vec![0.2, 0.1], vec![1.0, 1.0]),
            (vec![0.1, 0.1], vec![1.0, 1.0]),
            (vec![-0.1, 0.1], vec![1.0, 1.0]),
            (vec![0.1, 0.2], vec![1.0, -1.0]),
            (vec![0.1, f64::NAN], vec![1.0, 1.0]),
            (vec![0.1, 0.2], vec![f64::INFINITY, 1.0]),
        ];
        for (w, s) in bad {
            assert!(matches!(
                TabulatedSpectrum::new(w, s),
                Err(SpectrumError::InvalidTable { .. })
            ));
        }
    }
}
