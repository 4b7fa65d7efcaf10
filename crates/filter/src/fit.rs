//! Fitting a filter to a target spectrum under the stability constraint (p2 §2, eqs 10–11).

use nalgebra::{DMatrix, DVector};
use pararoll_spectra::{CumulativeEnergy, Spectrum, peak_frequency};

use crate::quadratic_factors::QuadraticFactors;
use crate::{FilterError, LinearFilter};
use pararoll_numeric::{DifferenceStep, LevenbergMarquardt, NelderMeadOptions, solve_lyapunov};

/// The stability margin of every fitted filter: no pole p has a damping ratio −Re p/|p| below
/// this. Without it a factor whose resonance lies outside the fitting band costs nothing and
/// drifts towards zero damping, until the pole sits on the imaginary axis to rounding (an
/// unbounded spectral line outside the band).
pub const MIN_POLE_DAMPING_RATIO: f64 = 1e-3;

/// The other half of the margin: every pole's natural frequency |p| lies between the fitting
/// band's upper edge divided by this and multiplied by it. Without it an overdamped factor
/// splits into a pole drifting to s = 0 and one running to −∞, and the coefficients span so
/// many decades that their companion-matrix roots cross the axis.
pub const POLE_FREQUENCY_RANGE: f64 = 1e3;

/// Where a fitted filter's poles stand against the stability margin
/// ([`MIN_POLE_DAMPING_RATIO`], [`POLE_FREQUENCY_RANGE`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilityMargin {
    /// The smallest damping ratio −Re p/|p| over the poles (1 for a real pole).
    pub smallest_damping_ratio: f64,
    /// The smallest natural frequency |p| over the poles, rad/s.
    pub smallest_natural_frequency_rad_s: f64,
    /// The largest natural frequency |p| over the poles, rad/s.
    pub largest_natural_frequency_rad_s: f64,
    /// True when the fit lies within 1 % of a bound of the margin: the free search's best fit
    /// fell outside the margin (a marginally stable or degenerate filter) and this is the
    /// constrained fit, or the free fit itself lies that close. Its spectrum outside the band
    /// then deserves a look.
    pub at_bound: bool,
}

/// How the squared errors of the fit are weighted across the band.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Deserialize, serde::Serialize),
    serde(rename_all = "kebab-case")
)]
#[non_exhaustive]
pub enum Weighting {
    /// Every grid point counts the same (default).
    #[default]
    Uniform,
    /// Weight S_target(ω)/max S_target: the peak matters more than the flanks.
    Target,
}

/// Options of [`fit_filter`]. Defaults: band between the target's energy quantiles 0.001 and
/// 0.999, 400 grid points, uniform weights, k by least squares (not by variance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitOptions {
    /// Filter order n (even, ≥ 2).
    pub order: usize,
    /// Fitting band (rad/s); `None` for the default.
    pub band_rad_s: Option<(f64, f64)>,
    /// Number of uniformly spaced frequencies in the band.
    pub points: usize,
    /// Weights of the squared errors.
    pub weighting: Weighting,
    /// Choose k so that the filter's variance equals the target's (∫ over all ω) instead of
    /// by least squares; the shape is still fitted by least squares.
    pub match_variance: bool,
}

impl FitOptions {
    /// The defaults for order `order`.
    pub fn new(order: usize) -> Self {
        Self {
            order,
            band_rad_s: None,
            points: 400,
            weighting: Weighting::Uniform,
            match_variance: false,
        }
    }

    /// Checks the options on their own (the target is checked by [`fit_filter`]).
    ///
    /// # Errors
    /// [`FilterError::InvalidOrder`] for an order that is 0 or odd,
    /// [`FilterError::OutOfRange`] for fewer than 4 × order grid points, and
    /// [`FilterError::InvalidBand`] for a band that is not 0 ≤ lower < upper, both finite.
    pub fn validate(&self) -> Result<(), FilterError> {
        let n = self.order;
        if n == 0 || n % 2 == 1 {
            return Err(FilterError::InvalidOrder { order: n });
        }
        pararoll_numeric::count_at_least(
            "points",
            self.points,
            4 * n,
            "at least 4 x order grid points",
        )?;
        if let Some((lo, hi)) = self.band_rad_s
            && !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && hi > lo)
        {
            return Err(FilterError::InvalidBand {
                lower_rad_s: lo,
                upper_rad_s: hi,
            });
        }
        Ok(())
    }
}

/// A fitted filter and how well it fits.
#[derive(Debug, Clone, PartialEq)]
pub struct FilterFit {
    /// The filter (stable by construction).
    pub filter: LinearFilter,
    /// Objective J = Σ w (S_n − S)² / Σ w S² on the band grid.
    pub objective: f64,
    /// √J, the relative L2 error of the spectrum on the band.
    pub relative_l2_error: f64,
    /// (Var_filter − Var_target)/Var_target, variances over all frequencies.
    pub variance_error: f64,
    /// The band used, rad/s.
    pub band_rad_s: (f64, f64),
    /// Nelder–Mead iterations summed over all starts, plus the polishing iterations.
    pub iterations: u64,
    /// Number of starting points tried.
    pub starts: usize,
    /// The fitted denominator against the stability margin.
    pub margin: StabilityMargin,
}

/// The band grid and target values an objective is evaluated on.
#[derive(Debug, Clone)]
struct Grid {
    omega: Vec<f64>,
    target: Vec<f64>,
    weight: Vec<f64>,
    norm: f64,
    /// The margin's natural frequencies of a pole, rad/s: (lowest, highest).
    pole_range_rad_s: (f64, f64),
    /// Whether the objective is infinite outside the margin (the second search).
    enforce_margin: bool,
    target_variance: f64,
    order: usize,
    match_variance: bool,
}

impl Grid {
    fn new<S: Spectrum + ?Sized>(
        target: &S,
        options: &FitOptions,
    ) -> Result<(Self, (f64, f64)), FilterError> {
        options.validate()?;
        let energy = CumulativeEnergy::new(target).map_err(|e| match e {
            pararoll_spectra::SpectrumError::ZeroVariance => FilterError::ZeroVarianceTarget {
                lower_rad_s: 0.0,
                upper_rad_s: f64::INFINITY,
            },
            other => other.into(),
        })?;
        let (lo, hi) = match options.band_rad_s {
            Some(band) => band,
            None => (energy.quantile(1e-3)?, energy.quantile(1.0 - 1e-3)?),
        };
        let omega: Vec<f64> = (0..options.points)
            .map(|i| lo + (hi - lo) * (i as f64 + 0.5) / options.points as f64)
            .collect();
        let values: Vec<f64> = omega.iter().map(|&w| target.density(w)).collect();
        if let Some(bad) = values.iter().find(|v| !v.is_finite() || **v < 0.0) {
            return Err(FilterError::OutOfRange {
                name: "target density",
                value: *bad,
                allowed: "finite and >= 0 on the band",
            });
        }
        let max = values.iter().copied().fold(0.0, f64::max);
        if !(max > 0.0) {
            return Err(FilterError::ZeroVarianceTarget {
                lower_rad_s: lo,
                upper_rad_s: hi,
            });
        }
        let weight: Vec<f64> = match options.weighting {
            Weighting::Uniform => vec![1.0; omega.len()],
            Weighting::Target => values.iter().map(|v| v / max).collect(),
        };
        let norm = weight.iter().zip(&values).map(|(w, s)| w * s * s).sum();
        Ok((
            Self {
                omega,
                target: values,
                weight,
                norm,
                pole_range_rad_s: (hi / POLE_FREQUENCY_RANGE, hi * POLE_FREQUENCY_RANGE),
                enforce_margin: false,
                target_variance: energy.variance_m2(),
                order: options.order,
                match_variance: options.match_variance,
            },
            (lo, hi),
        ))
    }

    /// g_i = ω^{2m}/|D(iω)|² for the factors.
    fn shape(&self, factors: &QuadraticFactors) -> Vec<f64> {
        let m = (self.order / 2) as i32;
        self.omega
            .iter()
            .map(|&w| w.powi(2 * m) / factors.magnitude_squared(w))
            .collect()
    }

    /// (objective, k²) for log-parameters θ.
    fn evaluate(&self, theta: &[f64]) -> (f64, f64) {
        if theta.iter().any(|t| !t.is_finite() || t.abs() > 50.0) {
            return (f64::INFINITY, f64::NAN);
        }
        let factors = QuadraticFactors::from_log_params(theta);
        if self.enforce_margin && !self.keeps_margin(&factors) {
            return (f64::INFINITY, f64::NAN);
        }
        let g = self.shape(&factors);
        let k2 = if self.match_variance {
            match unit_variance(&factors.alpha(), self.order) {
                Some(v) if v > 0.0 => self.target_variance / v,
                _ => return (f64::INFINITY, f64::NAN),
            }
        } else {
            let num: f64 = self
                .weight
                .iter()
                .zip(&self.target)
                .zip(&g)
                .map(|((w, s), g)| w * s * g)
                .sum();
            let den: f64 = self.weight.iter().zip(&g).map(|(w, g)| w * g * g).sum();
            if !(den > 0.0) {
                return (f64::INFINITY, f64::NAN);
            }
            (num / den).max(0.0)
        };
        let cost = self.cost_with(&g, k2);
        if cost.is_finite() {
            (cost, k2)
        } else {
            (f64::INFINITY, f64::NAN)
        }
    }

    /// Every pole within the stability margin.
    fn keeps_margin(&self, factors: &QuadraticFactors) -> bool {
        let (zeta, lo, hi) = factors.pole_extent();
        zeta >= MIN_POLE_DAMPING_RATIO
            && lo >= self.pole_range_rad_s.0
            && hi <= self.pole_range_rad_s.1
    }

    fn cost_with(&self, g: &[f64], k2: f64) -> f64 {
        self.weight
            .iter()
            .zip(&self.target)
            .zip(g)
            .map(|((w, s), g)| w * (k2 * g - s).powi(2))
            .sum::<f64>()
            / self.norm
    }

    fn residuals(&self, theta: &[f64]) -> Option<DVector<f64>> {
        let (cost, k2) = self.evaluate(theta);
        if !cost.is_finite() {
            return None;
        }
        let g = self.shape(&QuadraticFactors::from_log_params(theta));
        let scale = 1.0 / self.norm.sqrt();
        Some(DVector::from_iterator(
            g.len(),
            self.weight
                .iter()
                .zip(&self.target)
                .zip(&g)
                .map(|((w, s), g)| w.sqrt() * (k2 * g - s) * scale),
        ))
    }
}

/// Var x_1 of the filter with k = 1, from the Lyapunov equation; `None` if it fails.
fn unit_variance(alpha: &[f64], order: usize) -> Option<f64> {
    let mut a = DMatrix::<f64>::zeros(order, order);
    for i in 0..order {
        a[(i, 0)] = -alpha[i];
        if i + 1 < order {
            a[(i, i + 1)] = 1.0;
        }
    }
    let mut q = DMatrix::<f64>::zeros(order, order);
    q[(order / 2 - 1, order / 2 - 1)] = std::f64::consts::PI;
    solve_lyapunov(&a, &q).ok().map(|p| p[(0, 0)])
}

/// The argmin adapter: the objective as a function of θ alone (k eliminated).
/// Fits a filter of `options.order` to `target` (normally Grim's effective-wave spectrum,
/// in encounter frequency when the ship moves).
///
/// Method: the denominator is a product of m = n/2 quadratics s² + a_j s + b_j with
/// a_j, b_j > 0 parameterised by their logarithms, so every iterate is stable (p2's stability
/// constraint, eq 11, holds by construction). For a given denominator the optimal k² is a
/// closed-form least-squares value (or set by the variance), so only the 2m logarithms are
/// searched. Every pole of the result keeps the stability margin ([`MIN_POLE_DAMPING_RATIO`],
/// [`POLE_FREQUENCY_RANGE`]): when the best fit of the free search does not, the search is
/// run again with an infinite objective beyond the margin, and [`FilterFit::margin`] says
/// whether the result presses on it. The poles are those of the factors themselves, so the
/// result is never refused as unstable by rounding. Starts: natural frequencies spread around
/// the target's peak (ratios 1.15 and 1.3 between neighbours) with damping ratios 0.05, 0.15 and 0.3, six starts in all. Each
/// start runs argmin's Nelder–Mead (≤ 4000 iterations) then a Levenberg–Marquardt polish on
/// the residuals; the best result is kept. Deterministic.
///
/// # Errors
/// [`FilterError::InvalidOrder`], [`FilterError::InvalidBand`],
/// [`FilterError::ZeroVarianceTarget`], [`FilterError::OutOfRange`] for too few grid points
/// or a non-finite target, [`FilterError::Optimiser`].
pub fn fit_filter<S: Spectrum + ?Sized>(
    target: &S,
    options: FitOptions,
) -> Result<FilterFit, FilterError> {
    let (mut grid, band) = Grid::new(target, &options)?;
    let peak = peak_frequency(target);
    // The search without the margin first: where its best fit keeps the margin anyway (every
    // fit of the reproduction), that is the result, bit for bit what it was before the margin
    // existed. Otherwise the search runs again with the margin enforced.
    let (mut objective, mut theta, mut iterations, mut starts) = search(&grid, peak)?;
    if !grid.keeps_margin(&QuadraticFactors::from_log_params(&theta)) {
        grid.enforce_margin = true;
        let (o, t, i, s) = search(&grid, peak)?;
        (objective, theta) = (o, t);
        iterations += i;
        starts += s;
    }
    let k2 = grid.evaluate(&theta).1;
    let factors = QuadraticFactors::from_log_params(&theta);
    let (zeta, lo, hi) = factors.pole_extent();
    let margin = StabilityMargin {
        smallest_damping_ratio: zeta,
        smallest_natural_frequency_rad_s: lo,
        largest_natural_frequency_rad_s: hi,
        at_bound: zeta < 1.01 * MIN_POLE_DAMPING_RATIO
            || lo < 1.01 * grid.pole_range_rad_s.0
            || hi > grid.pole_range_rad_s.1 / 1.01,
    };
    let filter = LinearFilter::from_factors(&factors, k2.sqrt())?;
    let variance = filter.output_variance_m2()?;
    Ok(FilterFit {
        variance_error: variance / grid.target_variance - 1.0,
        filter,
        objective,
        relative_l2_error: objective.sqrt(),
        band_rad_s: band,
        iterations,
        starts,
        margin,
    })
}

/// The multi-start search of [`fit_filter`] on `grid`: (objective, θ, iterations, starts).
fn search(grid: &Grid, peak: f64) -> Result<(f64, Vec<f64>, u64, usize), FilterError> {
    let m = grid.order / 2;
    let mut best: Option<(f64, Vec<f64>)> = None;
    let mut iterations = 0;
    let mut starts = 0;
    for spread in [1.15f64, 1.3] {
        for zeta in [0.05, 0.15, 0.3] {
            let omega_n: Vec<f64> = (0..m)
                .map(|j| peak * spread.powf(j as f64 - 0.5 * (m as f64 - 1.0)))
                .collect();
            let theta0 = QuadraticFactors::log_params(&omega_n, zeta);
            let (theta, iters) = nelder_mead(grid, theta0)?;
            let (theta, polish) = levenberg_marquardt(grid, theta);
            iterations += iters + polish;
            starts += 1;
            let cost = grid.evaluate(&theta).0;
            if best.as_ref().is_none_or(|(c, _)| cost < *c) {
                best = Some((cost, theta));
            }
        }
    }
    let (objective, theta) =
        best.ok_or_else(|| FilterError::Optimiser("no start converged".into()))?;
    if !objective.is_finite() {
        return Err(FilterError::Optimiser(if grid.enforce_margin {
            "no start found a fit within the stability margin".into()
        } else {
            "every start diverged".into()
        }));
    }
    Ok((objective, theta, iterations, starts))
}

/// The objective [`fit_filter`] minimises, for any filter (e.g. published coefficients), with
/// the same band, grid and weights; its k is used as given.
///
/// # Errors
/// As the grid construction of [`fit_filter`]; the filter's order must equal
/// `options.order`.
pub fn fit_objective<S: Spectrum + ?Sized>(
    target: &S,
    filter: &LinearFilter,
    options: FitOptions,
) -> Result<f64, FilterError> {
    if filter.order() != options.order {
        return Err(FilterError::InvalidOrder {
            order: filter.order(),
        });
    }
    let (grid, _) = Grid::new(target, &options)?;
    let g: Vec<f64> = grid
        .omega
        .iter()
        .map(|&w| filter.density(w) / (filter.k() * filter.k()))
        .collect();
    Ok(grid.cost_with(&g, filter.k() * filter.k()))
}

/// Nelder–Mead (`pararoll-numeric`'s) on the shape objective from `theta0`: simplex steps of
/// 0.25 in the log-parameters, at most 4000 iterations.
fn nelder_mead(grid: &Grid, theta0: Vec<f64>) -> Result<(Vec<f64>, u64), FilterError> {
    let options = NelderMeadOptions {
        steps: vec![0.25; theta0.len()],
        sd_tolerance: 1e-14,
        max_iterations: 4000,
    };
    let best = pararoll_numeric::nelder_mead(&|th| grid.evaluate(th).0, &theta0, &options)
        .map_err(|e| FilterError::Optimiser(e.to_string()))?;
    Ok((best.theta, best.iterations))
}

/// Levenberg–Marquardt (`pararoll-numeric`'s, at most 300 iterations, steps of 10⁻⁶ in the
/// log-parameters) on the weighted residuals.
fn levenberg_marquardt(grid: &Grid, theta: Vec<f64>) -> (Vec<f64>, u64) {
    let lm = LevenbergMarquardt {
        max_iterations: 300,
        step: DifferenceStep::Absolute(1e-6),
    };
    let fit = lm.minimise(
        &mut |th| grid.residuals(th).map(|r| r.as_slice().to_vec()),
        theta,
    );
    (fit.theta, fit.iterations as u64)
}
