//! The continuous Lyapunov equation A P + P Aᵀ + Q = 0.

use nalgebra::DMatrix;

use crate::NumericError;

/// Solves A P + P Aᵀ + Q = 0 for P by the Kronecker form (I ⊗ A + A ⊗ I) vec P = −vec Q with an
/// LU decomposition (n² unknowns; fine for the filter orders used here, n ≤ 16). For a stable
/// A and Q = B Bᵀ, P is the stationary covariance of dx = A x dt + B dW.
///
/// # Errors
/// [`NumericError::Dimensions`] unless A and Q are square of one size;
/// [`NumericError::Singular`] when the system is singular (A has eigenvalues λ_i + λ_j = 0).
pub fn solve_lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>, NumericError> {
    let n = a.nrows();
    if a.ncols() != n || q.shape() != (n, n) {
        return Err(NumericError::Dimensions {
            what: "A and Q of the Lyapunov equation must be square of one size",
        });
    }
    let mut big = DMatrix::<f64>::zeros(n * n, n * n);
    // vec P is column-major: P_ij at index j n + i.
    for i in 0..n {
        for j in 0..n {
            let row = j * n + i;
            for k in 0..n {
                // (A P)_ij = Σ_k A_ik P_kj
                big[(row, j * n + k)] += a[(i, k)];
                // (P Aᵀ)_ij = Σ_k P_ik A_jk
                big[(row, k * n + i)] += a[(j, k)];
            }
        }
    }
    let rhs = DMatrix::from_iterator(n * n, 1, q.iter().map(|v| -v));
    let solution = big.lu().solve(&rhs).ok_or(NumericError::Singular {
        what: "the Lyapunov system (A has eigenvalues λ_i + λ_j = 0)",
    })?;
    let p = DMatrix::from_iterator(n, n, solution.iter().copied());
    // Symmetrise away round-off.
    Ok((&p + p.transpose()) * 0.5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ornstein_uhlenbeck_variance() {
        // dx = −θ x dt + σ dW: variance σ²/(2θ).
        let a = DMatrix::from_element(1, 1, -0.7);
        let q = DMatrix::from_element(1, 1, 0.09);
        let p = solve_lyapunov(&a, &q).unwrap();
        assert!((p[(0, 0)] - 0.09 / 1.4).abs() < 1e-14);
    }

    #[test]
    fn residual_vanishes() {
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 0.5, 0.0, -0.3, -0.8, 0.2, 0.1, 0.0, -2.0]);
        let b = DMatrix::from_row_slice(3, 1, &[0.0, 1.0, 0.5]);
        let q = &b * b.transpose();
        let p = solve_lyapunov(&a, &q).unwrap();
        let r = &a * &p + &p * a.transpose() + q;
        assert!(r.amax() < 1e-13);
    }

    #[test]
    fn mismatched_or_singular_systems_are_errors() {
        let a = DMatrix::from_element(2, 3, -1.0);
        let q = DMatrix::identity(2, 2);
        assert!(matches!(
            solve_lyapunov(&a, &q),
            Err(NumericError::Dimensions { .. })
        ));
        // λ = ±i: λ_1 + λ_2 = 0.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, 0.0]);
        assert!(matches!(
            solve_lyapunov(&a, &q),
            Err(NumericError::Singular { .. })
        ));
    }
}
