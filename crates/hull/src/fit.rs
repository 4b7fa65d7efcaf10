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

fn fit_powers(x: &[f64], y: &[f64], powers: &[i32]) -> Result<PolynomialFit, HullError> {
    if powers.is_empty() || powers.len() > 24 {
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
