//! Levenberg–Marquardt least squares with a central-difference Jacobian, for the polishing
//! steps of the workspace's fits (the shaping filter of p2 eq 10, the PDF families of p2
//! eqs 25–28).

use nalgebra::{DMatrix, DVector};

use crate::{DifferenceStep, central_difference_jacobian};

/// Settings of [`LevenbergMarquardt::minimise`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevenbergMarquardt {
    /// At most this many Jacobians (outer iterations).
    pub max_iterations: usize,
    /// The finite-difference step of the Jacobian.
    pub step: DifferenceStep,
}

/// The result of [`LevenbergMarquardt::minimise`].
#[derive(Debug, Clone, PartialEq)]
pub struct LeastSquaresFit {
    /// The parameters at the lowest cost found (the start if nothing improved on it).
    pub theta: Vec<f64>,
    /// Σ r_i² there; +∞ when the start itself is not admissible (no residuals).
    pub cost: f64,
    /// Outer iterations done.
    pub iterations: usize,
}

/// The damping λ starts at this value, is divided by 3 after an accepted step (not below
/// `MIN_LAMBDA`) and multiplied by 4 after a rejected one (by 10 when the damped normal
/// equations are singular).
const START_LAMBDA: f64 = 1e-3;
const MIN_LAMBDA: f64 = 1e-12;
/// An iteration gives up when λ reaches this without a lower cost.
const MAX_LAMBDA: f64 = 1e12;
/// The diagonal of JᵀJ is floored at this before scaling by λ (Marquardt's scaling).
const DIAGONAL_FLOOR: f64 = 1e-12;
/// The fit stops when an accepted step lowers the cost by less than this fraction.
const MIN_RELATIVE_GAIN: f64 = 1e-15;

impl LevenbergMarquardt {
    /// Minimises Σ r_i(θ)² from `theta`. `residuals` returns `None` where θ is not
    /// admissible (such a trial step is rejected; at a Jacobian point it ends the fit).
    ///
    /// Each iteration solves (JᵀJ + λ diag(max(JᵀJ_ii, 10⁻¹²))) δ = −Jᵀr and accepts θ + δ
    /// when it lowers the cost.
    pub fn minimise(
        &self,
        residuals: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>,
        mut theta: Vec<f64>,
    ) -> LeastSquaresFit {
        let Some(mut r) = residuals(&theta).map(DVector::from_vec) else {
            return LeastSquaresFit {
                theta,
                cost: f64::INFINITY,
                iterations: 0,
            };
        };
        let mut cost = r.norm_squared();
        let mut lambda = START_LAMBDA;
        let dim = theta.len();
        let mut iterations = 0;
        while iterations < self.max_iterations {
            iterations += 1;
            let Some(jac) = central_difference_jacobian(residuals, &theta, self.step) else {
                break;
            };
            let jtj = jac.transpose() * &jac;
            let jtr = jac.transpose() * &r;
            let mut improved = false;
            while lambda < MAX_LAMBDA {
                let mut lhs: DMatrix<f64> = jtj.clone();
                for i in 0..dim {
                    lhs[(i, i)] += lambda * jtj[(i, i)].max(DIAGONAL_FLOOR);
                }
                let Some(step) = lhs.lu().solve(&(-&jtr)) else {
                    lambda *= 10.0;
                    continue;
                };
                let trial: Vec<f64> = theta.iter().zip(step.iter()).map(|(t, s)| t + s).collect();
                if let Some(rt) = residuals(&trial).map(DVector::from_vec) {
                    let c = rt.norm_squared();
                    if c < cost {
                        let gain = (cost - c) / cost.max(1e-300);
                        theta = trial;
                        r = rt;
                        cost = c;
                        lambda = (lambda / 3.0).max(MIN_LAMBDA);
                        improved = gain > MIN_RELATIVE_GAIN;
                        break;
                    }
                }
                lambda *= 4.0;
            }
            if !improved {
                break;
            }
        }
        LeastSquaresFit {
            theta,
            cost,
            iterations,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// Noise-free exponential decay y = a e^{−b t}: the fit recovers (a, b) from a start
        /// off by up to 30 %.
        #[test]
        fn recovers_an_exponential_decay(
            a in 0.5f64..5.0, b in 0.2f64..2.0, da in -0.3f64..0.3, db in -0.3f64..0.3,
        ) {
            let t: Vec<f64> = (0..40).map(|i| f64::from(i) * 0.1).collect();
            let y: Vec<f64> = t.iter().map(|t| a * (-b * t).exp()).collect();
            let mut r = |th: &[f64]| {
                Some(t.iter().zip(&y).map(|(t, y)| th[0] * (-th[1] * t).exp() - y).collect())
            };
            let lm = LevenbergMarquardt {
                max_iterations: 300,
                step: DifferenceStep::Absolute(1e-6),
            };
            let fit = lm.minimise(&mut r, vec![a * (1.0 + da), b * (1.0 + db)]);
            prop_assert!((fit.theta[0] / a - 1.0).abs() < 1e-6, "{:?}", fit);
            prop_assert!((fit.theta[1] / b - 1.0).abs() < 1e-6, "{:?}", fit);
            prop_assert!(fit.cost < 1e-12);
        }
    }

    #[test]
    fn an_inadmissible_start_is_returned_as_it_is() {
        let lm = LevenbergMarquardt {
            max_iterations: 10,
            step: DifferenceStep::Absolute(1e-6),
        };
        let fit = lm.minimise(&mut |_| None, vec![1.0]);
        assert_eq!((fit.theta, fit.iterations), (vec![1.0], 0));
    }
}
