//! The restoring terms the roll model takes, fitted to a loaded hull's curves: γ of p2 eq 18
//! from the calm GZ curve and ρ of eq 19 from the ΔGM curve.

use crate::fit::{PolynomialFit, fit_gz_over_gm, fit_polynomial_without_constant};
use crate::hydrostatics::Hydrostatics;
use crate::{HullError, LoadedHull};

/// Where the restoring curves are sampled and how they are fitted.
#[derive(Debug, Clone, PartialEq)]
pub struct RestoringSampling {
    /// Heels of the calm GZ curve, rad.
    pub heels_rad: Vec<f64>,
    /// Effective-wave elevations amidships of the ΔGM curve, m (trough positive).
    pub elevations_m: Vec<f64>,
    /// Length of the regular waves of the ΔGM curve, m (p2: the ship's Lpp).
    pub wave_length_m: f64,
    /// Highest power of the ΔGM polynomial ρ.
    pub rho_order: usize,
}

impl RestoringSampling {
    /// p2's sampling: GZ from 0° to 80° by 2°, ΔGM from −6 m to 6 m by 0.3 m in waves of
    /// length Lpp, ρ to the 12th power.
    pub fn p2(lpp_m: f64) -> Self {
        Self {
            heels_rad: (0..=40)
                .map(|i| (2.0 * f64::from(i)).to_radians())
                .collect(),
            elevations_m: (0..=40).map(|i| -6.0 + 0.3 * f64::from(i)).collect(),
            wave_length_m: lpp_m,
            rho_order: 12,
        }
    }
}

/// The sampled curves and their fits.
#[derive(Debug, Clone, PartialEq)]
pub struct RestoringFit {
    /// Calm-water GM, m.
    pub gm_m: f64,
    /// The sampling used.
    pub sampling: RestoringSampling,
    /// GZ at the heels, m.
    pub gz_m: Vec<f64>,
    /// GZ/GM ≈ γ1 φ + γ3 φ³ + … + γ9 φ⁹ (p2 eq 18), φ in rad, with γ1 = 1
    /// ([`fit_gz_over_gm`]).
    pub gamma_fit: PolynomialFit,
    /// ΔGM at the elevations, m.
    pub delta_gm_m: Vec<f64>,
    /// ΔGM ≈ ρ1 ζ + … + ρN ζᴺ (p2 eq 19), ζ in m, ΔGM in m.
    pub rho_fit: PolynomialFit,
}

impl RestoringFit {
    /// γ1, γ3, γ5, γ7, γ9.
    pub fn gamma(&self) -> [f64; 5] {
        std::array::from_fn(|i| self.gamma_fit.coefficients[i])
    }
}

impl<H: Hydrostatics> LoadedHull<H> {
    /// Samples the calm GZ curve and the ΔGM curve as `sampling` says and fits γ (odd, five
    /// terms, of GZ/GM, γ1 = 1) and ρ (no constant, `rho_order` terms).
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for a GM not > 0 (the fits divide by it) or a `rho_order`
    /// outside 1..=12; the errors of the curves and the fits.
    pub fn restoring_fit(&self, sampling: &RestoringSampling) -> Result<RestoringFit, HullError> {
        let gm = self.particulars().gm_m;
        pararoll_numeric::above("gm_m", gm, 0.0, "(0, inf): an upright ship")?;
        pararoll_numeric::count_within("rho_order", sampling.rho_order, 1..=12, "1..=12")?;
        let gz_m = self.gz_curve(&sampling.heels_rad, None)?;
        let gamma_fit = fit_gz_over_gm(&sampling.heels_rad, &gz_m, gm)?;
        let delta_gm_m: Vec<f64> = self
            .delta_gm_curve(&sampling.elevations_m, sampling.wave_length_m)?
            .into_iter()
            .map(|p| p.1)
            .collect();
        let rho_fit = fit_polynomial_without_constant(
            &sampling.elevations_m,
            &delta_gm_m,
            sampling.rho_order,
        )?;
        Ok(RestoringFit {
            gm_m: gm,
            sampling: sampling.clone(),
            gz_m,
            gamma_fit,
            delta_gm_m,
            rho_fit,
        })
    }
}
