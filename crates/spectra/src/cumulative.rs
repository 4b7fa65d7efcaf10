//! The cumulative energy E(ω) = ∫₀^ω S dω' of a spectrum and its inverse (energy quantiles).

use std::ops::Bound::Excluded;

use crate::moments::integrate_band;
use crate::{SpectralShape, Spectrum, SpectrumError};

/// Absolute error allowed in each panel's energy, as a fraction of σ².
const PANEL_TOLERANCE: f64 = 1e-13;

/// Cumulative energy of a spectrum on a panel grid, with quantiles found by safeguarded Newton
/// iteration (the derivative of E is S itself).
///
/// Panels are geometric around the peak (quarter octaves from ωp/64 to 1024 ωp) plus the
/// spectrum's breakpoints, each integrated to 1e-13·σ² absolute.
///
/// ```
/// use pararoll_spectra::{CumulativeEnergy, PiersonMoskowitz};
/// let pm = PiersonMoskowitz::from_hs_tp(5.0, 10.0)?;
/// let e = CumulativeEnergy::new(&pm)?;
/// let median = e.quantile(0.5)?;
/// assert!((e.energy_below(median)? / e.variance_m2() - 0.5).abs() < 1e-10);
/// # Ok::<(), pararoll_spectra::SpectrumError>(())
/// ```
#[derive(Debug, Clone)]
pub struct CumulativeEnergy<'a, S: ?Sized> {
    spectrum: &'a S,
    shape: SpectralShape,
    /// Panel edges, rad/s; the last panel runs to the upper edge of the support.
    nodes: Vec<f64>,
    /// E at each node, m².
    cumulative: Vec<f64>,
    variance: f64,
}

impl<'a, S: Spectrum + ?Sized> CumulativeEnergy<'a, S> {
    /// Tabulates the cumulative energy of `spectrum`.
    ///
    /// # Errors
    /// [`SpectrumError::ZeroVariance`] for a spectrum without energy, and quadrature errors.
    pub fn new(spectrum: &'a S) -> Result<Self, SpectrumError> {
        let shape = spectrum.shape();
        let peak = shape.peak_hint_rad_s;
        let (lower, upper) = (shape.lower_rad_s, shape.upper_rad_s);
        let mut nodes: Vec<f64> = (-24..=40)
            .map(|k| peak * 2f64.powf(f64::from(k) / 4.0))
            .chain(shape.breakpoints_rad_s.iter().copied())
            .filter(|w| w.is_finite() && *w > lower && *w < upper)
            .collect();
        nodes.push(lower);
        nodes.sort_by(f64::total_cmp);
        nodes.dedup();
        let variance = integrate_band(spectrum, &shape, 0, lower, upper, 0.0)?;
        if !(variance > 0.0) {
            return Err(SpectrumError::ZeroVariance);
        }
        let abs_tol = PANEL_TOLERANCE * variance;
        let mut cumulative = Vec::with_capacity(nodes.len());
        let mut sum = 0.0;
        cumulative.push(0.0);
        for pair in nodes.windows(2) {
            sum += integrate_band(spectrum, &shape, 0, pair[0], pair[1], abs_tol)?;
            cumulative.push(sum);
        }
        Ok(Self {
            spectrum,
            shape,
            nodes,
            cumulative,
            variance,
        })
    }

    /// ∫ S over [a, b] to an absolute error of [`PANEL_TOLERANCE`]·σ².
    fn panel_energy(&self, a: f64, b: f64) -> Result<f64, SpectrumError> {
        integrate_band(
            self.spectrum,
            &self.shape,
            0,
            a,
            b,
            PANEL_TOLERANCE * self.variance,
        )
    }

    /// Total variance σ² = m0, m².
    pub fn variance_m2(&self) -> f64 {
        self.variance
    }

    /// E(ω) = ∫ S dω' below `omega_rad_s`, m².
    ///
    /// # Errors
    /// Quadrature errors only.
    pub fn energy_below(&self, omega_rad_s: f64) -> Result<f64, SpectrumError> {
        if !(omega_rad_s > self.nodes[0]) {
            return Ok(0.0);
        }
        let j = self.nodes.partition_point(|&w| w <= omega_rad_s) - 1;
        let top = omega_rad_s.min(self.shape.upper_rad_s);
        Ok(self.cumulative[j] + self.panel_energy(self.nodes[j], top)?)
    }

    /// The frequency ω (rad/s) below which the fraction `fraction` ∈ (0, 1) of the energy lies.
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] for a fraction outside (0, 1), and quadrature errors.
    pub fn quantile(&self, fraction: f64) -> Result<f64, SpectrumError> {
        let open_unit = (Excluded(0.0), Excluded(1.0));
        pararoll_numeric::in_range("fraction", fraction, open_unit, "(0, 1)")?;
        let target = fraction * self.variance;
        let j = self.cumulative.partition_point(|&c| c <= target).max(1) - 1;
        let mut lo = self.nodes[j];
        let mut e_lo = self.cumulative[j];
        let mut hi = match self.nodes.get(j + 1) {
            Some(&w) => w,
            None => self.shape.upper_rad_s,
        };
        // The last panel may be unbounded: expand until it brackets the target.
        if hi.is_infinite() {
            hi = 2.0 * lo.max(self.shape.peak_hint_rad_s);
            while e_lo + self.panel_energy(lo, hi)? < target {
                hi *= 2.0;
                if !hi.is_finite() {
                    return Err(SpectrumError::ZeroVariance);
                }
            }
        }
        // Safeguarded Newton on E(ω) − target with incremental integrals from lo.
        let tolerance = 1e-12 * self.variance;
        let mut x = 0.5 * (lo + hi);
        for _ in 0..200 {
            let e_x = e_lo + self.panel_energy(lo, x)?;
            let residual = e_x - target;
            if residual.abs() <= tolerance || hi - lo <= 1e-14 * hi {
                return Ok(x);
            }
            if residual < 0.0 {
                lo = x;
                e_lo = e_x;
            } else {
                hi = x;
            }
            let s = self.spectrum.density(x);
            let newton = x - residual / s;
            x = if s > 0.0 && s.is_finite() && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
        }
        Ok(x)
    }
}
