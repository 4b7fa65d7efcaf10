//! The roll + filter system of p2 eq 20 as a polynomial SDE, from plain coefficients.

use nalgebra::DMatrix;

use crate::{ClosureError, Polynomial, PolynomialSde};

/// Coefficients of p2 eqs 18–21: X1 = φ, X2 = φ̇, X3… the filter state with y1 = X3.
#[derive(Debug, Clone, PartialEq)]
pub struct RollFilterCoefficients {
    /// Linear damping β1, 1/s.
    pub beta1: f64,
    /// Cubic damping β3, s/rad².
    pub beta3: f64,
    /// Natural roll frequency ω0, rad/s.
    pub omega0: f64,
    /// Calm-water GM, m.
    pub gm_m: f64,
    /// γ1, γ3, γ5, γ7, γ9 of GZ/GM.
    pub gamma: [f64; 5],
    /// ρ1…ρN of ΔGM(y) (m).
    pub rho: Vec<f64>,
    /// Filter α1…αn (n even).
    pub alpha: Vec<f64>,
    /// Filter gain k.
    pub k: f64,
}

impl RollFilterCoefficients {
    /// The Itô SDE of p2 eq 20:
    /// dX1 = X2 dt, dX2 = −(β1 X2 + β3 X2³ + ω0² Σ γ X1^{2n−1} + (ω0²/GM) Σ ρ_n X3ⁿ X1) dt,
    /// dX_{2+i} = (X_{3+i} − α_i X3) dt (+ √π k dW in filter state n/2).
    ///
    /// # Errors
    /// [`ClosureError::Inconsistent`] for an odd or empty filter or non-finite coefficients.
    pub fn sde(&self) -> Result<PolynomialSde, ClosureError> {
        let m = self.alpha.len();
        if m == 0 || m % 2 == 1 {
            return Err(ClosureError::Inconsistent(format!(
                "the filter order must be even and positive, got {m}"
            )));
        }
        let n = 2 + m;
        let x = |i: usize| Polynomial::variable(n, i);
        let w2 = self.omega0 * self.omega0;
        let mut a2 = x(1)
            .scale(-self.beta1)
            .add(&x(1).mul(&x(1)).mul(&x(1)).scale(-self.beta3));
        let mut power = x(0);
        let x1sq = x(0).mul(&x(0));
        for g in self.gamma {
            a2 = a2.add(&power.scale(-w2 * g));
            power = power.mul(&x1sq);
        }
        let mut y_power = x(2);
        for r in &self.rho {
            a2 = a2.add(&y_power.mul(&x(0)).scale(-w2 / self.gm_m * r));
            y_power = y_power.mul(&x(2));
        }
        let mut drift = vec![x(1), a2];
        for i in 0..m {
            let next = if i + 1 < m {
                x(3 + i)
            } else {
                Polynomial::zero(n)
            };
            drift.push(next.add(&x(2).scale(-self.alpha[i])));
        }
        let mut b = DMatrix::<f64>::zeros(n, 1);
        b[(2 + m / 2 - 1, 0)] = std::f64::consts::PI.sqrt() * self.k;
        PolynomialSde::new(drift, b)
    }
}
