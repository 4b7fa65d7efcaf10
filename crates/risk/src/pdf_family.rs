//! Non-Gaussian PDF families of p2 eqs 25–26 fitted to moments by the objective of eqs 27–28.

use pararoll_numeric::{
    DifferenceStep, LevenbergMarquardt, above, at_least, integrate_with_tolerance,
};

use crate::RiskError;
use crate::numeric::minimise;

/// Which family.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PdfFamily {
    /// p2 eq 25: C exp(−(d1 x + d2 x² + d3 x³ + d4 x⁴)).
    Type1,
    /// p2 eq 26: C exp(−(d1|x| + d2 x² + d3 |x|³ + d4 x⁴)), symmetric.
    Type2,
}

/// Which moments p2's objective Σ w_n |J_n| (eqs 27–28) compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FitObjective {
    /// p2's: J_n = ∫ xⁿ p dx − E\[Xⁿ\] in the units of x (raw moments). For roll in rad the
    /// high orders are small, so the low ones dominate.
    #[default]
    P2Raw,
    /// J_n of the standardised variable x/√E\[X²\]: every order weighs alike.
    Standardised,
}

/// A fitted density p(x) = C exp(−Q(x)).
#[derive(Debug, Clone, PartialEq)]
pub struct FittedPdf {
    /// The family.
    pub family: PdfFamily,
    /// d1…d4 in the units of x (d_k multiplies x^k or |x|^k).
    pub d: [f64; 4],
    /// Normalising constant C.
    pub c: f64,
    /// The objective Σ w_n |J_n| at the optimum, with J_n = ∫ xⁿ p dx − E\[Xⁿ\] in the units
    /// of [`FittedPdf::objective_kind`].
    pub objective: f64,
    /// Raw (p2) or standardised moments in the objective.
    pub objective_kind: FitObjective,
}

/// Half-width of the fitting range, in standard deviations.
const SPAN: f64 = 12.0;
/// Intervals of the composite Simpson rule on [−SPAN, SPAN] (a node at 0, where type 2 has its
/// kink); the standardised density varies on the scale 1, far above h = 0.01.
const SIMPSON_INTERVALS: usize = 2400;

fn q(family: PdfFamily, d: &[f64; 4], x: f64) -> f64 {
    let a = match family {
        PdfFamily::Type1 => x,
        PdfFamily::Type2 => x.abs(),
    };
    let x2 = x * x;
    d[0] * a + d[1] * x2 + d[2] * a * x2 + d[3] * x2 * x2
}

/// ∫ xⁿ e^{−Q} dx for n = 0…6 over [−SPAN, SPAN] in standardised units, in one Simpson pass.
fn standard_moments(family: PdfFamily, d: &[f64; 4]) -> [f64; 7] {
    let h = 2.0 * SPAN / SIMPSON_INTERVALS as f64;
    let mut acc = [0.0; 7];
    for i in 0..=SIMPSON_INTERVALS {
        let x = -SPAN + i as f64 * h;
        let w = if i == 0 || i == SIMPSON_INTERVALS {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let mut v = w * (-q(family, d, x)).exp();
        for a in acc.iter_mut() {
            *a += v;
            v *= x;
        }
    }
    acc.map(|a| a * h / 3.0)
}

impl FittedPdf {
    /// Fits `family` to the raw moments `moments[n−1] = E\[Xⁿ\]` (n = 1…N, 2 ≤ N ≤ 6) with
    /// weights `weights` (same length; p2 uses N = 6 and all weights 1), minimising
    /// Σ w_n |∫ xⁿ p dx − E\[Xⁿ\]| (p2 eqs 27–28) with argmin's Nelder–Mead. The fit runs in the
    /// standardised variable u = x/s, s = √E\[X²\], with d4 = e^θ > 0 so every iterate is
    /// integrable; the returned coefficients are for x.
    ///
    /// # Errors
    /// [`RiskError::TooFewData`] for fewer than two moments; [`RiskError::OutOfRange`] for
    /// more than six, mismatched weights, non-finite values, or moments no density can have
    /// (E\[X²\] ≤ E\[X\]², or E\[X⁴\] < E\[X²\]²); [`RiskError::Fit`] if the optimiser finds no
    /// integrable density. A family that cannot match the moments (type 2 for skewed ones)
    /// returns its best fit with the objective reported.
    pub fn fit(family: PdfFamily, moments: &[f64], weights: &[f64]) -> Result<Self, RiskError> {
        Self::fit_with(family, moments, weights, FitObjective::Standardised)
    }

    /// As [`FittedPdf::fit`], with the objective's moments chosen: [`FitObjective::P2Raw`]
    /// is p2's eqs 27–28 exactly (raw moments; the search still runs in the standardised
    /// variable, with J_n scaled by sⁿ, s = √E\[X²\]).
    ///
    /// # Errors
    /// As [`FittedPdf::fit`].
    pub fn fit_with(
        family: PdfFamily,
        moments: &[f64],
        weights: &[f64],
        kind: FitObjective,
    ) -> Result<Self, RiskError> {
        check_moments(moments, weights)?;
        let m2 = moments[1];
        let s = m2.sqrt();
        // p2's raw J_n is s^n times the standardised one.
        let weights: Vec<f64> = weights
            .iter()
            .enumerate()
            .map(|(i, w)| match kind {
                FitObjective::P2Raw => w * s.powi(i as i32 + 1),
                FitObjective::Standardised => *w,
            })
            .collect();
        let target: Vec<f64> = moments
            .iter()
            .enumerate()
            .map(|(i, m)| m / s.powi(i as i32 + 1))
            .collect();
        let problem = Standardised {
            family,
            target: &target,
            weights: &weights,
        };
        let theta = problem.search()?;
        let best = problem.objective(&theta);
        if !best.is_finite() {
            return Err(RiskError::Fit(format!(
                "no density of this family matches these moments (objective {best:e})"
            )));
        }
        let du = [theta[0], theta[1], theta[2], theta[3].exp()];
        let z = standard_moments(family, &du)[0];
        // Back to x: Q(x) = Σ d_k^u (x/s)^k and C = 1/(s z).
        let d = [
            du[0] / s,
            du[1] / (s * s),
            du[2] / s.powi(3),
            du[3] / s.powi(4),
        ];
        Ok(Self {
            family,
            d,
            c: 1.0 / (s * z),
            objective: best,
            objective_kind: kind,
        })
    }

    /// The density at x.
    pub fn density(&self, x: f64) -> f64 {
        self.c * (-q(self.family, &self.d, x)).exp()
    }

    /// P(|X| > `level`), by quadrature of the density on [−level, level].
    ///
    /// # Errors
    /// [`RiskError::OutOfRange`] for a negative level; quadrature errors.
    pub fn exceedance(&self, level: f64) -> Result<f64, RiskError> {
        at_least("level", level, 0.0, "[0, inf)")?;
        if level == 0.0 {
            return Ok(1.0);
        }
        let inside =
            integrate_with_tolerance(|x| self.density(x), -level, level, &[0.0], 1e-10, 1e-14)?
                .value;
        Ok((1.0 - inside).max(0.0))
    }

    /// The raw moment E\[Xⁿ\] of the fitted density over [−`span`, `span`].
    ///
    /// # Errors
    /// Quadrature errors.
    pub fn moment(&self, n: i32, span: f64) -> Result<f64, RiskError> {
        let scale = (span / SPAN).max(1e-300);
        Ok(integrate_with_tolerance(
            |x| x.powi(n) * self.density(x),
            -span,
            span,
            &[0.0],
            1e-10,
            1e-13 * scale.powi(n),
        )?
        .value)
    }
}

/// Levenberg–Marquardt (`pararoll-numeric`'s) on `r(θ)`: at most 500 iterations, steps of
/// 10⁻⁶ (1 + |θ_j|).
fn levenberg_marquardt(r: &dyn Fn(&[f64]) -> Option<Vec<f64>>, theta: Vec<f64>) -> Vec<f64> {
    let lm = LevenbergMarquardt {
        max_iterations: 500,
        step: DifferenceStep::Scaled {
            factor: 1e-6,
            offset: 1.0,
        },
    };
    lm.minimise(&mut |th| r(th), theta).theta
}

/// Checks the moments and weights of [`FittedPdf::fit_with`]: 2 to 6 finite moments with a
/// finite weight each, a positive variance and E\[X⁴\] ≥ E\[X²\]².
fn check_moments(moments: &[f64], weights: &[f64]) -> Result<(), RiskError> {
    if moments.len() < 2 {
        return Err(RiskError::TooFewData {
            what: "moments",
            needed: 2,
            got: moments.len(),
        });
    }
    if moments.len() > 6
        || weights.len() != moments.len()
        || moments.iter().chain(weights).any(|v| !v.is_finite())
    {
        return Err(RiskError::OutOfRange {
            name: "moments/weights",
            value: moments.len() as f64,
            allowed: "2 to 6 finite moments with one finite weight each",
        });
    }
    // Every moment is finite here, so the finite-valued validators keep these conditions.
    let m2 = above(
        "E[X^2]",
        moments[1],
        moments[0] * moments[0],
        "> E[X]^2 (a positive variance)",
    )?;
    if moments.len() >= 4 {
        at_least("E[X^4]", moments[3], m2 * m2, ">= E[X^2]^2")?;
    }
    Ok(())
}

/// The fit in the standardised variable: the family, the standardised target moments and
/// the weights of their J_n; θ = (d1, d2, d3, ln d4).
struct Standardised<'a> {
    family: PdfFamily,
    target: &'a [f64],
    weights: &'a [f64],
}

impl Standardised<'_> {
    /// p2's objective Σ w_n |J_n| at θ (infinite when the density is not integrable).
    fn objective(&self, theta: &[f64]) -> f64 {
        let d = [theta[0], theta[1], theta[2], theta[3].exp()];
        let m = standard_moments(self.family, &d);
        if !(m[0] > 0.0 && m[0].is_finite()) {
            return f64::INFINITY;
        }
        self.target
            .iter()
            .zip(self.weights)
            .enumerate()
            .map(|(i, (t, w))| w * (m[i + 1] / m[0] - t).abs())
            .sum()
    }

    /// The weighted residuals w_n J_n at θ (`None` when the density is not integrable).
    fn residuals(&self, th: &[f64]) -> Option<Vec<f64>> {
        let d = [th[0], th[1], th[2], th[3].exp()];
        let m = standard_moments(self.family, &d);
        (m[0] > 0.0 && m[0].is_finite()).then(|| {
            self.target
                .iter()
                .zip(self.weights)
                .enumerate()
                .map(|(i, (t, w))| w * (m[i + 1] / m[0] - t))
                .collect()
        })
    }

    /// The best θ found: Nelder–Mead restarts, then Levenberg–Marquardt polishes.
    fn search(&self) -> Result<Vec<f64>, RiskError> {
        let objective = |theta: &[f64]| self.objective(theta);
        // Start from the standard Gaussian: d2 = ½ and a small quartic term.
        // Nelder–Mead restarted from its own best point until it stops improving: the
        // |J| objective is not smooth and one simplex often stalls.
        let mut theta = vec![0.0, 0.5, 0.0, (1e-3f64).ln()];
        let mut value = objective(&theta);
        for _ in 0..8 {
            let next = minimise(&objective, &theta, &[0.1, 0.1, 0.05, 0.5], 3000)?;
            let v = objective(&next);
            let improved = v < value * (1.0 - 1e-6);
            if v < value {
                theta = next;
                value = v;
            }
            if !improved {
                break;
            }
        }
        // Polish: Levenberg–Marquardt on the residuals J_n (smooth, unlike |J_n|); kept only if
        // it scores better on p2's objective.
        let residuals = |th: &[f64]| self.residuals(th);
        // From the Nelder–Mead point and from Gaussian starts shifted towards the skewness.
        let skew = self.target.get(2).copied().unwrap_or(0.0);
        for start in [
            theta.clone(),
            vec![0.0, 0.5, 0.0, (1e-3f64).ln()],
            vec![-0.5 * skew, 0.5, 0.1 * skew, (0.05f64).ln()],
        ] {
            let polished = levenberg_marquardt(&residuals, start);
            if objective(&polished) < objective(&theta) {
                theta = polished;
            }
        }
        Ok(theta)
    }
}
