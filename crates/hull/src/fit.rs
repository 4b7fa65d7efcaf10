//! Least-squares polynomial fits of restoring curves, in a scaled variable for conditioning.

use nalgebra::{DMatrix, DVector};

use crate::HullError;

/// A fitted polynomial and how well it fits.
#[derive(Debug, Clone, PartialEq)]
pub struct PolynomialFit {
    /// Power coefficients in the original variable (see the fitting function for which
    /// powers they multiply).
    pub coefficients: Vec<f64>,
    /// Root-mean-square residual, in the units of the fitted values.
    pub rms_residual: f64,
    /// Largest absolute residual.
    pub max_residual: f64,
}

/// Most terms one least-squares fit takes (the scaled Vandermonde matrix's conditioning):
/// the highest power of [`fit_polynomial_without_constant`], the terms of
/// [`fit_odd_polynomial`].
pub const MAX_FIT_TERMS: usize = 24;

fn fit_powers(x: &[f64], y: &[f64], powers: &[i32]) -> Result<PolynomialFit, HullError> {
    if powers.is_empty() || powers.len() > MAX_FIT_TERMS {
        return Err(HullError::OutOfRange {
            name: "polynomial order (terms)",
            value: powers.len() as f64,
            allowed: "1 to 24 terms",
        });
    }
    if x.len() != y.len() || x.len() < powers.len() {
        return Err(HullError::Fit(
            "need at least as many points as coefficients, in equal-length columns",
        ));
    }
    if x.iter().chain(y).any(|v| !v.is_finite()) {
        return Err(HullError::Fit("non-finite data"));
    }
    let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if !(scale > 0.0) {
        return Err(HullError::Fit("all abscissae are zero"));
    }
    // Columns t^p with t = x/scale ∈ [−1, 1]: the scaled Vandermonde matrix is well conditioned
    // enough for order 12 with an SVD solve.
    let a = DMatrix::from_fn(x.len(), powers.len(), |i, j| (x[i] / scale).powi(powers[j]));
    let b = DVector::from_column_slice(y);
    let svd = a.clone().svd(true, true);
    let c = svd
        .solve(&b, 1e-13)
        .map_err(|_| HullError::Fit("least-squares solve failed"))?;
    let residual = &a * &c - &b;
    let coefficients = powers
        .iter()
        .zip(c.iter())
        .map(|(&p, &ci)| ci / scale.powi(p))
        .collect();
    Ok(PolynomialFit {
        coefficients,
        rms_residual: (residual.norm_squared() / x.len() as f64).sqrt(),
        max_residual: residual.amax(),
    })
}

/// Fits y ≈ Σ_{n=1..terms} c_n x^{2n−1} (an odd polynomial, e.g. GZ/GM against heel in rad:
/// c = γ_1, γ_3, …, γ_9 of p2 eq 18 for 5 terms).
///
/// # Errors
/// [`HullError::Fit`] for too few or non-finite points.
pub fn fit_odd_polynomial(x: &[f64], y: &[f64], terms: usize) -> Result<PolynomialFit, HullError> {
    let powers: Vec<i32> = (1..=terms as i32).map(|n| 2 * n - 1).collect();
    fit_powers(x, y, &powers)
}

/// Fits y ≈ Σ_{n=1..order} c_n xⁿ with no constant term (ΔGM against elevation: c = ρ_1…ρ_N of
/// p2 eq 19).
///
/// # Errors
/// [`HullError::Fit`] for too few or non-finite points.
pub fn fit_polynomial_without_constant(
    x: &[f64],
    y: &[f64],
    order: usize,
) -> Result<PolynomialFit, HullError> {
    let powers: Vec<i32> = (1..=order as i32).collect();
    fit_powers(x, y, &powers)
}

/// Fits the restoring of p2 eq 18 to a GZ curve: GZ/GM ≈ φ + γ_3 φ³ + γ_5 φ⁵ + γ_7 φ⁷ + γ_9 φ⁹
/// (φ in rad), with γ_1 = 1 held fixed, because GZ'(0) = GM by definition: a free γ_1 would
/// move the model's linear roll period away from the one its GM gives. Returns
/// γ = [1, γ_3, γ_5, γ_7, γ_9]; the residuals are those of GZ/GM.
///
/// # Errors
/// [`HullError::OutOfRange`] for a `gm_m` not > 0; [`HullError::Fit`] for fewer than 4
/// points, columns of unequal length, or non-finite data.
pub fn fit_gz_over_gm(
    heels_rad: &[f64],
    gz_m: &[f64],
    gm_m: f64,
) -> Result<PolynomialFit, HullError> {
    let gm = pararoll_numeric::positive("gm_m", gm_m)?;
    if heels_rad.len() != gz_m.len() {
        return Err(HullError::Fit(
            "need at least as many points as coefficients, in equal-length columns",
        ));
    }
    let beyond_linear: Vec<f64> = heels_rad
        .iter()
        .zip(gz_m)
        .map(|(&phi, &gz)| gz / gm - phi)
        .collect();
    let fit = fit_powers(heels_rad, &beyond_linear, &[3, 5, 7, 9])?;
    let mut coefficients = vec![1.0];
    coefficients.extend(fit.coefficients);
    Ok(PolynomialFit {
        coefficients,
        ..fit
    })
}
