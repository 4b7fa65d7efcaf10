//! The roll + filter system of p2 eq 20 as a polynomial SDE, from plain coefficients.

use nalgebra::DMatrix;

use crate::{
    ClosedMomentSystem, ClosureError, Polynomial, PolynomialSde, SteadyState, SteadyStateOptions,
};

/// Coefficients of p2 eqs 18–21: X1 = φ, X2 = φ̇, X3… the filter state with y1 = X3. With the
/// `serde` feature it reads the `[roll_filter]` table of a moments TOML (docs/moments.md).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct RollFilterCoefficients {
    /// Linear damping β1, 1/s.
    pub beta1: f64,
    /// Cubic damping β3, s/rad².
    pub beta3: f64,
    /// Natural roll frequency ω0, rad/s.
    pub omega0: f64,
    /// Calm-water GM, m.
    pub gm_m: f64,
    /// γ1, γ3, γ5, γ7, γ9 of GZ/GM (exactly five in the serde form).
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "pararoll_numeric::exact_length::array")
    )]
    pub gamma: [f64; 5],
    /// ρ1…ρN of ΔGM(y) (m).
    pub rho: Vec<f64>,
    /// Filter α1…αn (n even).
    pub alpha: Vec<f64>,
    /// Filter gain k.
    pub k: f64,
}

impl RollFilterCoefficients {
    /// Checks the physical ranges: β1, β3 ≥ 0; ω0 > 0 rad/s; GM > 0 m (the upright ship is
    /// stable in calm water); k ≥ 0; every coefficient finite.
    ///
    /// # Errors
    /// [`ClosureError::OutOfRange`] naming the coefficient as in the config (`gm_m`, `omega0`).
    pub fn validate(&self) -> Result<(), ClosureError> {
        let check = |name: &'static str, v: f64, ok: bool, allowed: &'static str| {
            if v.is_finite() && ok {
                Ok(())
            } else {
                Err(ClosureError::OutOfRange {
                    name,
                    value: v,
                    allowed,
                })
            }
        };
        check("beta1", self.beta1, self.beta1 >= 0.0, "[0, inf) 1/s")?;
        check("beta3", self.beta3, self.beta3 >= 0.0, "[0, inf) s/rad^2")?;
        check("omega0", self.omega0, self.omega0 > 0.0, "(0, inf) rad/s")?;
        check(
            "gm_m",
            self.gm_m,
            self.gm_m > 0.0,
            "(0, inf) m (an upright ship)",
        )?;
        check("k", self.k, self.k >= 0.0, "[0, inf)")?;
        for (name, values) in [
            ("gamma", &self.gamma[..]),
            ("rho", &self.rho),
            ("alpha", &self.alpha),
        ] {
            if let Some(&v) = values.iter().find(|v| !v.is_finite()) {
                check(name, v, false, "finite coefficients")?;
            }
        }
        Ok(())
    }
    /// The Itô SDE of p2 eq 20:
    /// dX1 = X2 dt, dX2 = −(β1 X2 + β3 X2³ + ω0² Σ γ X1^{2n−1} + (ω0²/GM) Σ ρ_n X3ⁿ X1) dt,
    /// dX_{2+i} = (X_{3+i} − α_i X3) dt (+ √π k dW in filter state n/2).
    ///
    /// # Errors
    /// [`ClosureError::Inconsistent`] for an odd or empty filter or non-finite coefficients;
    /// [`ClosureError::OutOfRange`] for a negative damping, ω0 or GM not > 0, or k < 0.
    pub fn sde(&self) -> Result<PolynomialSde, ClosureError> {
        self.validate()?;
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

/// Initial moments for p2 eq 20 (state X1 = φ, X2 = φ̇, X3… the filter).
#[derive(Debug, Clone, PartialEq)]
pub enum RollFilterStart {
    /// The moments of a distribution: zero means; roll Gaussian with variance
    /// `roll_variance_rad2` and roll-rate variance ω0² times it, independent of the filter;
    /// the filter Gaussian with `filter_covariance` (its stationary covariance, from the
    /// Lyapunov equation). `even_perturbation` ε seeds the third moment that carries
    /// parametric pumping, E\[X1² X3\] = ε E\[X1²\] √E\[X3²\]: a perturbation that keeps the
    /// symmetry φ → −φ of the true stationary law (it needs closure order ≥ 3 to exist).
    Consistent {
        /// Var\[φ\], rad².
        roll_variance_rad2: f64,
        /// The filter states' covariance (n × n, n the filter order).
        filter_covariance: DMatrix<f64>,
        /// ε (0 for none).
        even_perturbation: f64,
    },
    /// p2's start: every state moment set to `value` (p2: 0.01). Not the moments of any
    /// distribution in general; offered only to reproduce p2.
    AllMoments(f64),
}

impl RollFilterCoefficients {
    /// The state moments of `sys` (built from [`RollFilterCoefficients::sde`]) for `start`.
    ///
    /// # Errors
    /// [`ClosureError::OutOfRange`] for a negative or non-finite variance or ε, or a
    /// non-finite p2 value; [`ClosureError::Inconsistent`] for a covariance of the wrong size
    /// or one that is not a covariance.
    pub fn start(
        &self,
        sys: &ClosedMomentSystem,
        start: &RollFilterStart,
    ) -> Result<Vec<f64>, ClosureError> {
        let n = 2 + self.alpha.len();
        match start {
            RollFilterStart::AllMoments(v) => {
                if !v.is_finite() {
                    return Err(ClosureError::OutOfRange {
                        name: "all-moments start",
                        value: *v,
                        allowed: "finite",
                    });
                }
                Ok(vec![*v; sys.len()])
            }
            RollFilterStart::Consistent {
                roll_variance_rad2,
                filter_covariance,
                even_perturbation,
            } => {
                if !(roll_variance_rad2.is_finite() && *roll_variance_rad2 >= 0.0) {
                    return Err(ClosureError::OutOfRange {
                        name: "roll_variance_rad2",
                        value: *roll_variance_rad2,
                        allowed: "[0, inf), finite",
                    });
                }
                if !even_perturbation.is_finite() {
                    return Err(ClosureError::OutOfRange {
                        name: "even_perturbation",
                        value: *even_perturbation,
                        allowed: "finite",
                    });
                }
                let m = self.alpha.len();
                if filter_covariance.nrows() != m || filter_covariance.ncols() != m {
                    return Err(ClosureError::Inconsistent(format!(
                        "filter covariance is {}×{}, the filter has order {m}",
                        filter_covariance.nrows(),
                        filter_covariance.ncols()
                    )));
                }
                let mut cov = DMatrix::<f64>::zeros(n, n);
                cov[(0, 0)] = *roll_variance_rad2;
                cov[(1, 1)] = self.omega0 * self.omega0 * roll_variance_rad2;
                cov.view_mut((2, 2), (m, m)).copy_from(filter_covariance);
                let mut moments = sys.gaussian_moments(&vec![0.0; n], &cov)?;
                if *even_perturbation != 0.0 {
                    let mut e = vec![0u8; n];
                    e[0] = 2;
                    e[2] = 1;
                    if let Some(p) = sys.position(&e) {
                        moments[p] = even_perturbation
                            * roll_variance_rad2
                            * filter_covariance[(0, 0)].sqrt();
                    }
                }
                Ok(moments)
            }
        }
    }
}

impl RollFilterCoefficients {
    /// The largest growth rate (1/s) of the moments about the upright state (no roll, the filter
    /// stationary and Gaussian, an exact root at every order) at closure order `order`:
    /// positive when roll turns mean-square unstable there.
    ///
    /// # Errors
    /// The errors of [`ClosedMomentSystem::new`], [`ClosedMomentSystem::steady_newton`] and
    /// [`ClosedMomentSystem::largest_growth_rate_per_s`].
    pub fn upright_growth_rate_per_s(&self, order: usize) -> Result<f64, ClosureError> {
        let sys = ClosedMomentSystem::new(&self.sde()?, order)?;
        let upright = self.start(
            &sys,
            &RollFilterStart::Consistent {
                roll_variance_rad2: 0.0,
                filter_covariance: self.filter_stationary_covariance()?,
                even_perturbation: 0.0,
            },
        )?;
        sys.largest_growth_rate_per_s(&upright)
    }

    /// The stationary covariance of the filter states X3… (n × n), from the filter's own moment
    /// equations, which are linear and so closed exactly at order 2 (the Lyapunov equation).
    ///
    /// # Errors
    /// [`ClosureError::Inconsistent`] for an odd or empty filter; [`ClosureError::NotConverged`]
    /// for an unstable filter.
    pub fn filter_stationary_covariance(&self) -> Result<DMatrix<f64>, ClosureError> {
        let m = self.alpha.len();
        if m == 0 || m % 2 == 1 {
            return Err(ClosureError::Inconsistent(format!(
                "the filter order must be even and positive, got {m}"
            )));
        }
        let x = |i: usize| Polynomial::variable(m, i);
        let drift: Vec<Polynomial> = (0..m)
            .map(|i| {
                let next = if i + 1 < m {
                    x(i + 1)
                } else {
                    Polynomial::zero(m)
                };
                next.add(&x(0).scale(-self.alpha[i]))
            })
            .collect();
        let mut b = DMatrix::zeros(m, 1);
        b[(m / 2 - 1, 0)] = std::f64::consts::PI.sqrt() * self.k;
        let sys = ClosedMomentSystem::new(&PolynomialSde::new(drift, b)?, 2)?;
        let (s, _) = sys.steady_newton(&vec![0.0; sys.len()])?;
        let mut out = DMatrix::zeros(m, m);
        for i in 0..m {
            for j in 0..m {
                let mut e = vec![0u8; m];
                e[i] += 1;
                e[j] += 1;
                if let Some(p) = sys.position(&e) {
                    out[(i, j)] = s[p];
                }
            }
        }
        Ok(out)
    }

    /// The factor s by which the filter gain k (so the wave height, since the spectrum goes as
    /// H²) must be multiplied for the upright state to turn mean-square unstable at closure
    /// order `order`: the root of the growth rate in s, by bisection in log s on
    /// [`min_scale`, `max_scale`] to a relative 1e-3. `None` when the upright state is
    /// stable up to `max_scale`; `Some(min_scale)` when it is already unstable there.
    ///
    /// # Errors
    /// [`ClosureError::OutOfRange`] unless 0 < min_scale < max_scale; the errors of
    /// [`RollFilterCoefficients::upright_growth_rate_per_s`].
    pub fn upright_threshold_scale(
        &self,
        order: usize,
        min_scale: f64,
        max_scale: f64,
    ) -> Result<Option<f64>, ClosureError> {
        if !(min_scale > 0.0 && max_scale > min_scale && max_scale.is_finite()) {
            return Err(ClosureError::OutOfRange {
                name: "threshold scale range",
                value: min_scale,
                allowed: "0 < min_scale < max_scale, finite",
            });
        }
        let growth = |s: f64| {
            Self {
                k: self.k * s,
                ..self.clone()
            }
            .upright_growth_rate_per_s(order)
        };
        if growth(max_scale)? < 0.0 {
            return Ok(None);
        }
        if growth(min_scale)? >= 0.0 {
            return Ok(Some(min_scale));
        }
        let (mut lo, mut hi) = (min_scale.ln(), max_scale.ln());
        while hi - lo > 1e-3 {
            let mid = 0.5 * (lo + hi);
            if growth(mid.exp())? < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(Some((0.5 * (lo + hi)).exp()))
    }
}

impl RollFilterCoefficients {
    /// The steady state of p2 eq 20 at closure order `order` the way the product seeks it:
    /// from the consistent start (zero means, roll Gaussian with `roll_variance_rad2`, the
    /// filter at its stationary covariance, independent), with the upright state added as one
    /// more Newton start, so its root is reported too, as
    /// `RootStart::Extra(options.extra_starts.len())`. Returns the system and its steady state.
    ///
    /// # Errors
    /// The errors of [`RollFilterCoefficients::filter_stationary_covariance`],
    /// [`RollFilterCoefficients::start`] and [`ClosedMomentSystem::steady_state`].
    pub fn consistent_steady_state(
        &self,
        order: usize,
        roll_variance_rad2: f64,
        options: &SteadyStateOptions,
    ) -> Result<(ClosedMomentSystem, SteadyState), ClosureError> {
        let sys = ClosedMomentSystem::new(&self.sde()?, order)?;
        let filter_covariance = self.filter_stationary_covariance()?;
        let start = |v: f64| {
            self.start(
                &sys,
                &RollFilterStart::Consistent {
                    roll_variance_rad2: v,
                    filter_covariance: filter_covariance.clone(),
                    even_perturbation: 0.0,
                },
            )
        };
        let mut options = options.clone();
        options.extra_starts.push(start(0.0)?);
        let state = sys.steady_state(&start(roll_variance_rad2)?, &options)?;
        Ok((sys, state))
    }
}

#[cfg(all(test, feature = "serde"))]
mod tests {
    use super::*;

    #[test]
    fn gamma_of_the_wrong_length_is_refused_not_truncated() {
        let table = |gamma: &str| {
            format!(
                "beta1 = 0.004\nbeta3 = 4.25\nomega0 = 0.25\ngm_m = 1.965\ngamma = {gamma}\nrho = [0.3]\nalpha = [1.0, 0.5]\nk = 1.0"
            )
        };
        assert!(toml::from_str::<RollFilterCoefficients>(&table("[1, 0, 0, 0, 0]")).is_ok());
        let e = toml::from_str::<RollFilterCoefficients>(&table("[1, 0, 0, 0, 0, 99]"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("gamma") && e.contains("exactly 5"), "{e}");
    }
}
