//! Polynomial Itô SDEs and the moment equations of their monomials (p2 eqs 13–17).

use nalgebra::DMatrix;

use crate::ClosureError;
use crate::polynomial::{Exponents, Polynomial};

/// dX = a(X) dt + B dW with polynomial drift a and a constant diffusion matrix B (n × m).
#[derive(Debug, Clone, PartialEq)]
pub struct PolynomialSde {
    drift: Vec<Polynomial>,
    /// Q = B Bᵀ.
    q: DMatrix<f64>,
}

impl PolynomialSde {
    /// The SDE with drift polynomials `drift` (one per state) and diffusion `diffusion` (n × m).
    ///
    /// # Errors
    /// [`ClosureError::Inconsistent`] when the drift polynomials' variable counts or the
    /// diffusion rows differ from the number of states, or a coefficient is not finite.
    pub fn new(drift: Vec<Polynomial>, diffusion: DMatrix<f64>) -> Result<Self, ClosureError> {
        let n = drift.len();
        if n == 0 || drift.iter().any(|p| p.n_vars() != n) {
            return Err(ClosureError::Inconsistent(
                "every drift polynomial must be in the n state variables".into(),
            ));
        }
        if diffusion.nrows() != n {
            return Err(ClosureError::Inconsistent(format!(
                "the diffusion matrix has {} rows for {n} states",
                diffusion.nrows()
            )));
        }
        let finite_drift = drift.iter().all(|p| p.terms().all(|(_, c)| c.is_finite()));
        if !finite_drift || diffusion.iter().any(|v| !v.is_finite()) {
            return Err(ClosureError::Inconsistent("non-finite coefficient".into()));
        }
        let q = &diffusion * diffusion.transpose();
        Ok(Self { drift, q })
    }

    /// Number of states.
    pub fn dimension(&self) -> usize {
        self.drift.len()
    }

    /// The drift polynomials.
    pub fn drift(&self) -> &[Polynomial] {
        &self.drift
    }

    /// Q = B Bᵀ.
    pub fn diffusion_covariance(&self) -> &DMatrix<f64> {
        &self.q
    }

    /// The generator applied to x^c: L x^c = Σ_k a_k ∂_k x^c + ½ Σ_{k,l} Q_kl ∂_k ∂_l x^c, so
    /// that d/dt E[X^c] = E[L x^c] (p2 eq 16).
    pub fn generator(&self, c: &Exponents) -> Polynomial {
        let n = self.dimension();
        let f = Polynomial::monomial(c.clone(), 1.0);
        let mut out = Polynomial::zero(n);
        for k in 0..n {
            if c[k] == 0 {
                continue;
            }
            out = out.add(&self.drift[k].mul(&f.derivative(k)));
        }
        for k in 0..n {
            for l in 0..n {
                let qkl = self.q[(k, l)];
                if qkl != 0.0 && c[k] > 0 && c[l] > 0 && (k != l || c[k] > 1) {
                    out = out.add(&f.derivative(k).derivative(l).scale(0.5 * qkl));
                }
            }
        }
        out
    }
}
