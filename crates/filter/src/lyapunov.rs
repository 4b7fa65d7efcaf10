//! The continuous Lyapunov equation A P + P Aᵀ + Q = 0.

use nalgebra::DMatrix;

use crate::FilterError;

/// Solves A P + P Aᵀ + Q = 0 for P by the Kronecker form (I ⊗ A + A ⊗ I) vec P = −vec Q with an
/// LU decomposition (n² unknowns; fine for the filter orders used here, n ≤ 16). For a stable
/// A and Q = B Bᵀ, P is the stationary covariance of dx = A x dt + B dW.
///
/// # Errors
/// [`FilterError::LinearAlgebra`] when the system is singular (A has eigenvalues λ_i + λ_j = 0).
pub fn solve_lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>, FilterError> {
    let n = a.nrows();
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
    let solution = big
        .lu()
        .solve(&rhs)
        .ok_or(FilterError::LinearAlgebra("singular Lyapunov system"))?;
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
}
