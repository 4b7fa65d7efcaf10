//! Polynomial Itô SDEs and the moment equations of their monomials (p2 eqs 13–17).

use nalgebra::DMatrix;

use crate::ClosureError;
use crate::polynomial::{Exponents, Polynomial};

/// dX = a(X) dt + B(X) dW (Itô) with polynomial drift a and a diffusion matrix B (n × m)
/// that is constant or polynomial in the state (multiplicative noise). With the `serde`
/// feature it reads the `[sde]` table of a moments TOML, checked on the way in
/// (docs/moments.md).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Deserialize),
    serde(try_from = "crate::sde_table::SdeTable")
)]
pub struct PolynomialSde {
    drift: Vec<Polynomial>,
    /// Q = B Bᵀ, n × n polynomials.
    q: Vec<Vec<Polynomial>>,
}

impl PolynomialSde {
    /// The SDE with drift polynomials `drift` (one per state) and constant diffusion
    /// `diffusion` (n × m).
    ///
    /// # Errors
    /// [`ClosureError::Inconsistent`] when the drift polynomials' variable counts or the
    /// diffusion rows differ from the number of states, or a coefficient is not finite.
    pub fn new(drift: Vec<Polynomial>, diffusion: DMatrix<f64>) -> Result<Self, ClosureError> {
        let n = drift.len();
        let b: Vec<Vec<Polynomial>> = (0..diffusion.nrows())
            .map(|i| {
                (0..diffusion.ncols())
                    .map(|j| Polynomial::constant(n.max(1), diffusion[(i, j)]))
                    .collect()
            })
            .collect();
        Self::with_polynomial_diffusion(drift, b)
    }

    /// The SDE with drift polynomials `drift` and a state-dependent diffusion matrix B(X):
    /// `diffusion[i][j]` is the polynomial B_ij (n rows, m columns, every row the same m).
    /// E.g. x″ + 2ζωx′ + ω²(1 + σξ)x = 0 with white ξ has B = [0; −σω²x].
    ///
    /// # Errors
    /// [`ClosureError::Inconsistent`] when a polynomial is not in the n state variables, the
    /// diffusion has not n rows of one length, or a coefficient is not finite.
    pub fn with_polynomial_diffusion(
        drift: Vec<Polynomial>,
        diffusion: Vec<Vec<Polynomial>>,
    ) -> Result<Self, ClosureError> {
        let n = drift.len();
        if n == 0 || drift.iter().any(|p| p.n_vars() != n) {
            return Err(ClosureError::Inconsistent(
                "every drift polynomial must be in the n state variables".into(),
            ));
        }
        if diffusion.len() != n {
            return Err(ClosureError::Inconsistent(format!(
                "the diffusion matrix has {} rows for {n} states",
                diffusion.len()
            )));
        }
        let m = diffusion[0].len();
        if diffusion.iter().any(|row| row.len() != m)
            || diffusion.iter().flatten().any(|p| p.n_vars() != n)
        {
            return Err(ClosureError::Inconsistent(
                "every diffusion row needs the same number of columns, each a polynomial in the n state variables".into(),
            ));
        }
        let finite = |p: &Polynomial| p.terms().all(|(_, c)| c.is_finite());
        if !drift.iter().all(finite) || !diffusion.iter().flatten().all(finite) {
            return Err(ClosureError::Inconsistent("non-finite coefficient".into()));
        }
        let q = (0..n)
            .map(|k| {
                (0..n)
                    .map(|l| {
                        (0..m).fold(Polynomial::zero(n), |acc, j| {
                            acc.add(&diffusion[k][j].mul(&diffusion[l][j]))
                        })
                    })
                    .collect()
            })
            .collect();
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

    /// Q = B Bᵀ as polynomials, `[k][l]`.
    pub fn diffusion_covariance(&self) -> &[Vec<Polynomial>] {
        &self.q
    }

    /// The generator applied to x^c: L x^c = Σ_k a_k ∂_k x^c + ½ Σ_{k,l} Q_kl(x) ∂_k ∂_l x^c,
    /// so that d/dt E[X^c] = E[L x^c] (p2 eq 16).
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
                let qkl = &self.q[k][l];
                if qkl.terms().any(|(_, v)| v != 0.0)
                    && c[k] > 0
                    && c[l] > 0
                    && (k != l || c[k] > 1)
                {
                    out = out.add(&f.derivative(k).derivative(l).mul(qkl).scale(0.5));
                }
            }
        }
        out
    }
}
