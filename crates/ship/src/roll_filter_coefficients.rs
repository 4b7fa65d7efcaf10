//! The roll + filter system of p2 eq 20 from plain coefficients (polynomial restoring and GM
//! variation, a filter's α and k), for the moment closure: the coefficients as given
//! ([`RollFilterParams`]) and checked ([`RollFilterCoefficients`]), with its polynomial Itô SDE
//! (from the one definition, [`RollModel::polynomial_sde`]), the starts of its moments, the
//! upright growth rate and threshold, and the steady state.

use nalgebra::DMatrix;
use pararoll_closure::{
    ClosedMomentSystem, ClosureError, PolynomialSde, SteadyState, SteadyStateOptions,
};
use pararoll_numeric::{companion_stationary_covariance, in_range, non_negative, polynomial_roots};

use crate::roll::noise_intensity;
use crate::{GmVariation, Restoring, RollModel, ShapingFilter, ShipError};

/// Coefficients of p2 eqs 18–21 as given: X1 = φ, X2 = φ̇, X3… the filter state with y1 = X3.
/// With the `serde` feature it is the `[roll_filter]` table of a moments TOML
/// (docs/moments.md). Nothing is checked until [`RollFilterParams::check`] makes the
/// [`RollFilterCoefficients`] the closure runs on.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct RollFilterParams {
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

impl ShapingFilter for RollFilterParams {
    fn alpha(&self) -> &[f64] {
        &self.alpha
    }

    fn gain(&self) -> f64 {
        self.k
    }
}

impl RollFilterParams {
    /// The checked coefficients, with their roll model (p2 eqs 18–19: odd-polynomial restoring
    /// γ, polynomial GM variation ρ) and their polynomial Itô SDE (p2 eq 20) built once.
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] naming the coefficient as in the config: `beta1`, `beta3`
    /// (≥ 0), `omega0`, `gm_m` (> 0: an upright ship is stable in calm water), `gamma` or `rho`
    /// (finite), `k` (≥ 0), `alpha` (finite, an even number of coefficients from 2 to
    /// [`crate::MAX_FILTER_ORDER`], checked by [`RollModel::polynomial_sde`] before it builds
    /// anything), `rho` (at least one coefficient).
    pub fn check(self) -> Result<RollFilterCoefficients, ShipError> {
        let model = RollModel::new(
            self.beta1,
            self.beta3,
            self.omega0,
            self.gm_m,
            Restoring::OddPolynomial(self.gamma),
            GmVariation::Polynomial(self.rho.clone()),
        )?;
        non_negative("k", self.k)?;
        for &a in &self.alpha {
            in_range("alpha", a, .., "finite coefficients")?;
        }
        if self.rho.is_empty() {
            return Err(ShipError::OutOfRange {
                name: "rho (its length)",
                value: 0.0,
                allowed: "at least one coefficient ([0.0] for no GM variation)",
            });
        }
        let sde = model.polynomial_sde(&self)?;
        Ok(RollFilterCoefficients {
            params: self,
            model,
            sde,
        })
    }
}

/// Checked coefficients of p2 eqs 18–21 ([`RollFilterParams`], which it derefs to for reading),
/// made only by [`RollFilterParams::check`] (or by deserialising the `[roll_filter]` table,
/// which checks), with the roll model and the polynomial Itô SDE they define.
///
/// An unchecked value cannot be made:
/// ```compile_fail,E0063
/// use pararoll_ship::{RollFilterCoefficients, RollFilterParams};
/// let params = RollFilterParams {
///     beta1: 0.004, beta3: 4.25, omega0: 0.25, gm_m: 1.965,
///     gamma: [1.0, 0.0, 0.0, 0.0, 0.0], rho: vec![0.3], alpha: vec![1.0, 0.5], k: 1.0,
/// };
/// let _unchecked = RollFilterCoefficients { params };
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize, serde::Serialize))]
#[cfg_attr(
    feature = "serde",
    serde(try_from = "RollFilterParams", into = "RollFilterParams")
)]
pub struct RollFilterCoefficients {
    params: RollFilterParams,
    model: RollModel,
    sde: PolynomialSde,
}

impl TryFrom<RollFilterParams> for RollFilterCoefficients {
    type Error = ShipError;

    fn try_from(params: RollFilterParams) -> Result<Self, ShipError> {
        params.check()
    }
}

impl From<RollFilterCoefficients> for RollFilterParams {
    fn from(c: RollFilterCoefficients) -> Self {
        c.params
    }
}

impl std::ops::Deref for RollFilterCoefficients {
    type Target = RollFilterParams;

    fn deref(&self) -> &RollFilterParams {
        &self.params
    }
}

impl ShapingFilter for RollFilterCoefficients {
    fn alpha(&self) -> &[f64] {
        &self.alpha
    }

    fn gain(&self) -> f64 {
        self.k
    }
}

impl RollFilterCoefficients {
    /// The coefficients as given, to derive others from (`RollFilterParams { k: 2.0,
    /// ..c.params().clone() }.check()`).
    pub fn params(&self) -> &RollFilterParams {
        &self.params
    }

    /// The roll model of these coefficients (p2 eqs 18–19): odd-polynomial restoring γ,
    /// polynomial GM variation ρ.
    pub fn model(&self) -> &RollModel {
        &self.model
    }

    /// The Itô SDE of p2 eq 20 ([`RollModel::polynomial_sde`] of [`RollFilterCoefficients::model`]
    /// driven by this filter):
    /// dX1 = X2 dt, dX2 = −(β1 X2 + β3 X2³ + ω0² Σ γ X1^{2n−1} + (ω0²/GM) Σ ρ_n X3ⁿ X1) dt,
    /// dX_{2+i} = (X_{3+i} − α_i X3) dt (+ √π k dW in filter state n/2).
    pub fn sde(&self) -> &PolynomialSde {
        &self.sde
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
    /// [`ShipError::OutOfRange`] for a negative or non-finite variance or ε, or a
    /// non-finite p2 value; [`ShipError::Closure`] for a covariance of the wrong size or one
    /// that is not a covariance.
    pub fn start(
        &self,
        sys: &ClosedMomentSystem,
        start: &RollFilterStart,
    ) -> Result<Vec<f64>, ShipError> {
        let n = 2 + self.alpha.len();
        match start {
            RollFilterStart::AllMoments(v) => {
                let v = in_range("all-moments start", *v, .., "finite")?;
                Ok(vec![v; sys.len()])
            }
            RollFilterStart::Consistent {
                roll_variance_rad2,
                filter_covariance,
                even_perturbation,
            } => {
                non_negative("roll_variance_rad2", *roll_variance_rad2)?;
                in_range("even_perturbation", *even_perturbation, .., "finite")?;
                let m = self.alpha.len();
                if filter_covariance.nrows() != m || filter_covariance.ncols() != m {
                    return Err(ClosureError::Inconsistent(format!(
                        "filter covariance is {}×{}, the filter has order {m}",
                        filter_covariance.nrows(),
                        filter_covariance.ncols()
                    ))
                    .into());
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
    pub fn upright_growth_rate_per_s(&self, order: usize) -> Result<f64, ShipError> {
        let sys = ClosedMomentSystem::new(self.sde(), order)?;
        let upright = self.start(
            &sys,
            &RollFilterStart::Consistent {
                roll_variance_rad2: 0.0,
                filter_covariance: self.filter_stationary_covariance()?,
                even_perturbation: 0.0,
            },
        )?;
        Ok(sys.largest_growth_rate_per_s(&upright)?)
    }

    /// The stationary covariance of the filter states X3… (n × n): the Lyapunov solution of
    /// [`pararoll_numeric::companion_stationary_covariance`], the one source the filter crate
    /// uses too.
    ///
    /// # Errors
    /// [`ShipError::Inconsistent`] for an unstable filter (a pole with Re s ≥ 0: it has no
    /// stationary law); the order was checked when the coefficients were.
    pub fn filter_stationary_covariance(&self) -> Result<DMatrix<f64>, ShipError> {
        if polynomial_roots(&self.alpha).iter().any(|p| !(p.re < 0.0)) {
            return Err(ShipError::Inconsistent(
                "the filter is unstable (a pole with Re s >= 0): it has no stationary covariance",
            ));
        }
        companion_stationary_covariance(&self.alpha, noise_intensity(self.k))
            .map_err(|_| ShipError::Inconsistent("the filter's Lyapunov equation is singular"))
    }

    /// The factor s by which the filter gain k (so the wave height, since the spectrum goes as
    /// H²) must be multiplied for the upright state to turn mean-square unstable at closure
    /// order `order`: the root of the growth rate in s, by bisection in log s on
    /// [`min_scale`, `max_scale`] to a relative 1e-3. `None` when the upright state is
    /// stable up to `max_scale`; `Some(min_scale)` when it is already unstable there.
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] unless 0 < min_scale < max_scale; the errors of
    /// [`RollFilterCoefficients::upright_growth_rate_per_s`].
    pub fn upright_threshold_scale(
        &self,
        order: usize,
        min_scale: f64,
        max_scale: f64,
    ) -> Result<Option<f64>, ShipError> {
        if !(min_scale > 0.0 && max_scale > min_scale && max_scale.is_finite()) {
            return Err(ShipError::OutOfRange {
                name: "threshold scale range",
                value: min_scale,
                allowed: "0 < min_scale < max_scale, finite",
            });
        }
        let growth = |s: f64| {
            RollFilterParams {
                k: self.k * s,
                ..self.params.clone()
            }
            .check()?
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
    ) -> Result<(ClosedMomentSystem, SteadyState), ShipError> {
        let sys = ClosedMomentSystem::new(self.sde(), order)?;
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

    #[test]
    fn a_table_out_of_range_is_refused_as_it_is_read_naming_the_key() {
        let table = |gm: &str, k: &str, alpha: &str| {
            format!(
                "beta1 = 0.004\nbeta3 = 4.25\nomega0 = 0.25\ngm_m = {gm}\ngamma = [1, 0, 0, 0, 0]\nrho = [0.3]\nalpha = {alpha}\nk = {k}"
            )
        };
        let read = |t: String| toml::from_str::<RollFilterCoefficients>(&t);
        let c = read(table("1.965", "1.0", "[1.0, 0.5]")).unwrap();
        assert_eq!(c.gm_m, 1.965);
        assert_eq!(c.model().omega0(), 0.25);
        assert_eq!(
            c.sde(),
            c.model().polynomial_sde(c.params()).as_ref().unwrap()
        );
        for (t, key) in [
            (table("-1", "1.0", "[1.0, 0.5]"), "gm_m"),
            (table("1.965", "-1.0", "[1.0, 0.5]"), "k"),
            (table("1.965", "1.0", "[1.0, 0.5, 0.2]"), "alpha"),
            (table("1.965", "1.0", "[]"), "alpha"),
            (
                table("1.965", "1.0", &format!("{:?}", vec![0.1; 42])),
                "alpha",
            ),
            (
                table("1.965", "1.0", "[1.0, 0.5]").replace("rho = [0.3]", "rho = []"),
                "rho",
            ),
        ] {
            let e = read(t).unwrap_err().to_string();
            assert!(e.contains(key), "{key}: {e}");
        }
        let back: RollFilterParams = c.clone().into();
        assert_eq!(back.check().unwrap(), c);
    }
}
