//! The linear shaping filter of p2 eqs 7–8 in state-space (observer companion) form, and its
//! stationary covariance: the one definition the filter crate, the roll + filter system's
//! start and the moment closure's start share.

use nalgebra::DMatrix;

use crate::{NumericError, solve_lyapunov};

/// The filter state the white noise enters, 0-based: state n/2 − 1 of a filter of even
/// order n (p2 eq 8; y = x_1 is state 0).
pub const fn companion_noise_row(order: usize) -> usize {
    (order / 2).saturating_sub(1)
}

/// The state matrix A (n × n) and noise vector B (n × 1) of dx = A x dt + B dW for the filter
/// y⁽ⁿ⁾ + α_1 y⁽ⁿ⁻¹⁾ + … + α_n y = σ (d/dt)^{n/2} Ẇ (p2 eqs 7–8): A_{i,1} = −α_i,
/// A_{i,i+1} = 1, B at [`companion_noise_row`] equal to `noise_intensity` σ (k√π for p2's
/// gain k), and y = x_1.
///
/// # Errors
/// [`NumericError::Dimensions`] unless the order n = `alpha.len()` is even and ≥ 2.
pub fn companion_state_space(
    alpha: &[f64],
    noise_intensity: f64,
) -> Result<(DMatrix<f64>, DMatrix<f64>), NumericError> {
    let n = alpha.len();
    if n == 0 || n % 2 == 1 {
        return Err(NumericError::Dimensions {
            what: "a shaping filter of even order >= 2 (alpha has an even number of coefficients)",
        });
    }
    let mut a = DMatrix::<f64>::zeros(n, n);
    for i in 0..n {
        a[(i, 0)] = -alpha[i];
        if i + 1 < n {
            a[(i, i + 1)] = 1.0;
        }
    }
    let mut b = DMatrix::<f64>::zeros(n, 1);
    b[(companion_noise_row(n), 0)] = noise_intensity;
    Ok((a, b))
}

/// The exact stationary covariance P (n × n) of the filter state of
/// [`companion_state_space`], from A P + P Aᵀ + B Bᵀ = 0 ([`solve_lyapunov`]).
///
/// # Errors
/// The errors of [`companion_state_space`]; [`NumericError::Singular`] when the Lyapunov
/// system is singular (an unstable filter can make it so).
pub fn companion_stationary_covariance(
    alpha: &[f64],
    noise_intensity: f64,
) -> Result<DMatrix<f64>, NumericError> {
    let (a, b) = companion_state_space(alpha, noise_intensity)?;
    solve_lyapunov(&a, &(&b * b.transpose()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 2nd-order filter ÿ + α1 ẏ + α2 y = σ (d/dt) Ẇ has the transfer function
    /// H(s) = σ s / (s² + α1 s + α2), whose output variance ∫|H(iω)|² dω/2π is σ²/(2 α1)
    /// (the standard second-order integral); the Lyapunov equation's other entries are
    /// Var x2 = α2 Var x1 and E\[x1 x2\] = 0.
    #[test]
    fn second_order_covariance_is_the_closed_form() {
        let (a1, a2, s) = (0.7, 1.9, 0.3);
        let p = companion_stationary_covariance(&[a1, a2], s).unwrap();
        let var1 = s * s / (2.0 * a1);
        assert!((p[(0, 0)] - var1).abs() < 1e-12 * var1, "{p}");
        assert!((p[(1, 1)] - a2 * var1).abs() < 1e-12 * a2 * var1, "{p}");
        assert!(p[(0, 1)].abs() < 1e-12 * var1, "{p}");
    }

    #[test]
    fn odd_or_empty_orders_are_refused() {
        assert!(companion_state_space(&[], 1.0).is_err());
        assert!(companion_state_space(&[1.0, 2.0, 3.0], 1.0).is_err());
        assert_eq!(companion_noise_row(6), 2);
    }
}
