//! Extreme-value fits: block maxima (GEV, Gumbel) and peaks over threshold (GPD), by maximum
//! likelihood, with return levels and delta-method confidence intervals.

use pararoll_numeric::{above, in_range};

use crate::RiskError;
use crate::numeric::{hessian, minimise};

/// Which extreme-value model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExtremeModel {
    /// Generalised extreme value on block maxima: (μ, σ, ξ).
    Gev,
    /// Gumbel (GEV with ξ = 0) on block maxima: (μ, σ).
    Gumbel,
    /// Generalised Pareto on excesses over a threshold: (σ, ξ).
    Gpd,
}

/// A fitted extreme-value model.
#[derive(Debug, Clone, PartialEq)]
pub struct ExtremeFit {
    /// The model.
    pub model: ExtremeModel,
    /// Location μ (GEV, Gumbel) or the threshold u (GPD).
    pub location: f64,
    /// Scale σ > 0.
    pub scale: f64,
    /// Shape ξ (0 for Gumbel).
    pub shape: f64,
    /// Standard errors of (location, scale, shape) from the observed information (location's
    /// is 0 for GPD, shape's 0 for Gumbel).
    pub standard_errors: [f64; 3],
    /// Maximised log-likelihood.
    pub log_likelihood: f64,
    /// Number of maxima or excesses used.
    pub n: usize,
    /// For GPD: the fraction of all observations above the threshold.
    pub exceedance_fraction: f64,
    covariance: nalgebra::DMatrix<f64>,
}

fn gev_nll(x: &[f64], mu: f64, sigma: f64, xi: f64) -> f64 {
    if !(sigma > 0.0) {
        return f64::INFINITY;
    }
    let n = x.len() as f64;
    if xi.abs() < 1e-7 {
        let s: f64 = x
            .iter()
            .map(|v| {
                let t = (v - mu) / sigma;
                t + (-t).exp()
            })
            .sum();
        return n * sigma.ln() + s;
    }
    let mut s = n * sigma.ln();
    for v in x {
        let z = 1.0 + xi * (v - mu) / sigma;
        if !(z > 0.0) {
            return f64::INFINITY;
        }
        s += (1.0 + 1.0 / xi) * z.ln() + z.powf(-1.0 / xi);
    }
    s
}

fn gpd_nll(y: &[f64], sigma: f64, xi: f64) -> f64 {
    if !(sigma > 0.0) {
        return f64::INFINITY;
    }
    let n = y.len() as f64;
    if xi.abs() < 1e-7 {
        return n * sigma.ln() + y.iter().sum::<f64>() / sigma;
    }
    let mut s = n * sigma.ln();
    for v in y {
        let z = 1.0 + xi * v / sigma;
        if !(z > 0.0) {
            return f64::INFINITY;
        }
        s += (1.0 + 1.0 / xi) * z.ln();
    }
    s
}

impl ExtremeFit {
    /// Fits `model` to `data`: block maxima for GEV and Gumbel (at least 10), or all
    /// observations for GPD, whose excesses over `threshold` (at least 10) are fitted.
    ///
    /// # Errors
    /// [`RiskError::TooFewData`] for too few maxima or excesses; [`RiskError::OutOfRange`] for
    /// non-finite data or a missing threshold; [`RiskError::Fit`] when the optimiser fails or
    /// the information matrix is singular.
    pub fn fit(
        model: ExtremeModel,
        data: &[f64],
        threshold: Option<f64>,
    ) -> Result<Self, RiskError> {
        for &v in data {
            in_range("data", v, .., "finite values")?;
        }
        match model {
            ExtremeModel::Gev | ExtremeModel::Gumbel => Self::fit_block_maxima(model, data),
            ExtremeModel::Gpd => Self::fit_gpd(data, threshold),
        }
    }

    /// GEV or Gumbel (`model`) by maximum likelihood on the block maxima `data` (finite).
    fn fit_block_maxima(model: ExtremeModel, data: &[f64]) -> Result<Self, RiskError> {
        if data.len() < 10 {
            return Err(RiskError::TooFewData {
                what: "block maxima",
                needed: 10,
                got: data.len(),
            });
        }
        let n = data.len() as f64;
        let mean = data.iter().sum::<f64>() / n;
        let sd = (data.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        check_spread("block maxima", sd, mean)?;
        let sigma0 = sd * 6f64.sqrt() / std::f64::consts::PI;
        let mu0 = mean - 0.5772 * sigma0;
        if model == ExtremeModel::Gumbel {
            let f = |p: &[f64]| gev_nll(data, p[0], p[1].exp(), 0.0);
            let p = minimise(&f, &[mu0, sigma0.ln()], &[0.1 * sd, 0.1], 2000)?;
            let g = |q: &[f64]| gev_nll(data, q[0], q[1], 0.0);
            return Self::finish(
                model,
                p[0],
                p[1].exp(),
                0.0,
                &g,
                &[p[0], p[1].exp()],
                data.len(),
                1.0,
                -f(&p),
            );
        }
        let f = |p: &[f64]| gev_nll(data, p[0], p[1].exp(), p[2]);
        let p = minimise(&f, &[mu0, sigma0.ln(), 0.05], &[0.1 * sd, 0.1, 0.05], 4000)?;
        let g = |q: &[f64]| gev_nll(data, q[0], q[1], q[2]);
        Self::finish(
            model,
            p[0],
            p[1].exp(),
            p[2],
            &g,
            &[p[0], p[1].exp(), p[2]],
            data.len(),
            1.0,
            -f(&p),
        )
    }

    /// GPD by maximum likelihood on the excesses of `data` (finite) over `threshold`.
    fn fit_gpd(data: &[f64], threshold: Option<f64>) -> Result<Self, RiskError> {
        let u = threshold.ok_or(RiskError::OutOfRange {
            name: "threshold",
            value: f64::NAN,
            allowed: "a finite threshold for GPD",
        })?;
        let y: Vec<f64> = data.iter().filter(|v| **v > u).map(|v| v - u).collect();
        if y.len() < 10 {
            return Err(RiskError::TooFewData {
                what: "excesses over the threshold",
                needed: 10,
                got: y.len(),
            });
        }
        let mean = y.iter().sum::<f64>() / y.len() as f64;
        let sd =
            (y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (y.len() as f64 - 1.0)).sqrt();
        check_spread("excesses over the threshold", sd, mean)?;
        let f = |p: &[f64]| gpd_nll(&y, p[0].exp(), p[1]);
        let p = minimise(&f, &[mean.ln(), 0.05], &[0.1, 0.05], 4000)?;
        let g = |q: &[f64]| gpd_nll(&y, q[0], q[1]);
        let frac = y.len() as f64 / data.len() as f64;
        Self::finish(
            ExtremeModel::Gpd,
            u,
            p[0].exp(),
            p[1],
            &g,
            &[p[0].exp(), p[1]],
            y.len(),
            frac,
            -f(&p),
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn finish(
        model: ExtremeModel,
        location: f64,
        scale: f64,
        shape: f64,
        nll: &dyn Fn(&[f64]) -> f64,
        at: &[f64],
        n: usize,
        frac: f64,
        ll: f64,
    ) -> Result<Self, RiskError> {
        // Beyond |ξ| = 1 the likelihood has no regular maximum (it is unbounded for ξ < −1
        // and the mean is infinite for ξ ≥ 1): an optimiser that ends there has not fitted.
        if !(shape.abs() < 1.0 && scale.is_finite() && scale > 0.0) {
            return Err(RiskError::Fit(format!(
                "{model:?} fit did not reach a regular maximum (scale {scale:.3e}, shape {shape:.3}): \
                 the sample does not look like extremes of one distribution"
            )));
        }
        let h = hessian(nll, at);
        let cov = h
            .clone()
            .try_inverse()
            .ok_or_else(|| RiskError::Fit("singular information matrix".into()))?;
        let se = |i: usize| cov[(i, i)].max(0.0).sqrt();
        let standard_errors = match model {
            ExtremeModel::Gev => [se(0), se(1), se(2)],
            ExtremeModel::Gumbel => [se(0), se(1), 0.0],
            ExtremeModel::Gpd => [0.0, se(0), se(1)],
        };
        Ok(Self {
            model,
            location,
            scale,
            shape,
            standard_errors,
            log_likelihood: ll,
            n,
            exceedance_fraction: frac,
            covariance: cov,
        })
    }

    fn level_with(&self, p: &[f64], period: f64) -> f64 {
        match self.model {
            ExtremeModel::Gev | ExtremeModel::Gumbel => {
                let (mu, sigma) = (p[0], p[1]);
                let xi = if self.model == ExtremeModel::Gev {
                    p[2]
                } else {
                    0.0
                };
                let y = -(1.0 - 1.0 / period).ln();
                if xi.abs() < 1e-7 {
                    mu - sigma * y.ln()
                } else {
                    mu - sigma / xi * (1.0 - y.powf(-xi))
                }
            }
            ExtremeModel::Gpd => {
                let (sigma, xi) = (p[0], p[1]);
                let m = period * self.exceedance_fraction;
                if xi.abs() < 1e-7 {
                    self.location + sigma * m.ln()
                } else {
                    self.location + sigma / xi * (m.powf(xi) - 1.0)
                }
            }
        }
    }

    /// The level exceeded on average once in `period` blocks (GEV, Gumbel) or observations
    /// (GPD), with a 95 % delta-method interval (level, lower, upper).
    ///
    /// # Errors
    /// [`RiskError::OutOfRange`] for a period not > 1 (or, for GPD, one whose expected number
    /// of exceedances is below 1).
    pub fn return_level(&self, period: f64) -> Result<(f64, f64, f64), RiskError> {
        above("period", period, 1.0, "(1, inf)")?;
        let p: Vec<f64> = match self.model {
            ExtremeModel::Gev => vec![self.location, self.scale, self.shape],
            ExtremeModel::Gumbel => vec![self.location, self.scale],
            ExtremeModel::Gpd => vec![self.scale, self.shape],
        };
        let z = self.level_with(&p, period);
        let grad: Vec<f64> = (0..p.len())
            .map(|i| {
                let h = 1e-6 * (1.0 + p[i].abs());
                let mut a = p.clone();
                let mut b = p.clone();
                a[i] += h;
                b[i] -= h;
                (self.level_with(&a, period) - self.level_with(&b, period)) / (2.0 * h)
            })
            .collect();
        let var: f64 = (0..p.len())
            .flat_map(|i| (0..p.len()).map(move |j| (i, j)))
            .map(|(i, j)| grad[i] * self.covariance[(i, j)] * grad[j])
            .sum();
        let half = 1.959_964 * var.max(0.0).sqrt();
        Ok((z, z - half, z + half))
    }
}

/// Mean residual life: the mean excess E[X − u | X > u] at each threshold (the GPD threshold
/// diagnostic: linear in u above a suitable threshold). Thresholds with no excess give NaN-free
/// `None`.
pub fn mean_residual_life(data: &[f64], thresholds: &[f64]) -> Vec<Option<f64>> {
    thresholds
        .iter()
        .map(|&u| {
            let ex: Vec<f64> = data.iter().filter(|v| **v > u).map(|v| v - u).collect();
            (!ex.is_empty()).then(|| ex.iter().sum::<f64>() / ex.len() as f64)
        })
        .collect()
}

/// Refuses a sample without spread: every value the same (to 1e-12 of its size) leaves the
/// extreme-value scale undefined.
fn check_spread(what: &'static str, sd: f64, mean: f64) -> Result<(), RiskError> {
    if !(sd > 1e-12 * mean.abs().max(1e-300)) {
        return Err(RiskError::Fit(format!(
            "the {what} have no spread (standard deviation {sd:.3e}): a fit needs varied values"
        )));
    }
    Ok(())
}
