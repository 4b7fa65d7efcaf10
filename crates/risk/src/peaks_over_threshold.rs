//! Rates of exceedance beyond the data: a generalized Pareto (GPD) tail fitted to the peaks of
//! declustered exceedance clusters of |roll| over a threshold u (Coles 2001, ch. 4).
//!
//! The use case is Belenky & Campbell's envelope peaks over threshold for ship motions: a
//! simulation long enough to see many clusters of |φ| > u (rad) but few or none beyond a
//! dangerous level c extrapolates the rate of clusters beyond c from the GPD tail of the
//! cluster peaks,
//!
//! λ(c) = λ_u · S(c − u),  S(y) = (1 + ξ y/σ)^{−1/ξ}  (ξ → 0: e^{−y/σ}),  λ_u = clusters / hours,
//!
//! in clusters per hour (1/h). One peak is the largest |φ| of one cluster: declustering (runs
//! declustering or the envelope) is the caller's, as CONVENTIONS.md's Statistics asks.
//!
//! **Fit.** (σ, ξ) by maximum likelihood with the shape bounded to
//! [[`PeaksOverThreshold::SHAPE_MIN`], [`PeaksOverThreshold::SHAPE_MAX`]] = \[−0.5, 1\]: below
//! −0.5 the maximum-likelihood estimator is not regular (Smith 1985, as Coles 2001 ch. 3–4
//! reports) and above 1 the tail has no mean. The likelihood is maximised as a profile over ξ (for each ξ
//! the σ-score is monotone in σ and has one root), so the maximum is on the bounded range by
//! construction. [`ExtremeFit`](crate::ExtremeFit)'s GPD fit is an unbounded Nelder–Mead
//! search on all observations and stops with an error at |ξ| ≥ 1; the profile interval below
//! needs the same bounded likelihood evaluated thousands of times, so it is written here
//! (with ln(1 + x)/x evaluated stably through ξ = 0) and checked against `ExtremeFit` in the
//! tests.
//!
//! **Interval of S.** Profile likelihood (Coles 2001 §2.6.6 and ch. 4): the GPD is reparametrised by
//! L = −ln S(c − u) and ξ, so σ = (c − u) ξ / (e^{ξL} − 1); for each L the likelihood is
//! maximised over ξ in the bounded range, and the interval is the set of S where the deviance
//! 2(ℓ̂ − ℓ_p(S)) ≤ χ²₁(γ) (3.841 at γ = 0.95).
//!
//! **Interval of λ(c).** λ_u has the exact Garwood Poisson interval on the cluster count; with
//! per-path cluster counts whose variance/mean φ exceeds 1 it is scaled quasi-Poisson (the
//! effective count is clusters/φ over hours/φ: the same rate, a wider interval). The two are
//! combined as the product of the ends of the λ_u interval and the S interval, each at
//! confidence √γ. Under the Poisson-cluster model the count is independent of the peak sizes,
//! so both cover together with probability γ, and the product interval contains λ(c) whenever
//! both do: the coverage is at least γ (conservative, like Bonferroni's α/2 each; 0.99 was
//! measured at γ = 0.95 in 200 repetitions, against 0.955 for the S interval alone).

use pararoll_numeric::{above, at_least, bracketed_root, in_range, positive};
use statrs::distribution::{ChiSquared, ContinuousCDF};

use crate::RiskError;
use crate::extremes::mean_residual_life;

/// Largest L = −ln S searched: e^{−700} ≈ 1e−304 is reported as S = 0.
const MAX_MINUS_LN_S: f64 = 700.0;
/// How far below ln L̂ the search for the upper end of S goes: S = e^{−L̂ e^{−40}} rounds to 1.
const LN_L_SPAN: f64 = 40.0;
/// Step in ln L when bracketing an end of the profile interval.
const LN_L_STEP: f64 = 0.5;
/// Grid points of the bounded one-dimensional maximisations before golden-section refinement.
const GRID: usize = 17;

/// A generalized Pareto tail fitted to the peaks of declustered clusters of |roll| over a
/// threshold, with the cluster rate: rates of clusters beyond any higher level, with
/// intervals (module docs: method, Coles 2001 ch. 4, Belenky & Campbell's peaks over
/// threshold).
#[derive(Debug, Clone, PartialEq)]
pub struct PeaksOverThreshold {
    /// Threshold u, rad.
    pub threshold_rad: f64,
    /// Total observed time, h.
    pub observed_h: f64,
    /// Number of clusters (= number of peaks).
    pub clusters: usize,
    /// Maximum-likelihood GPD scale σ̂ of the excesses (peak − u), rad.
    pub scale_rad: f64,
    /// Maximum-likelihood GPD shape ξ̂, in [`Self::SHAPE_MIN`, `Self::SHAPE_MAX`].
    pub shape: f64,
    /// Maximised log-likelihood of the excesses (excesses in rad).
    pub log_likelihood: f64,
    /// Over-dispersion φ = variance/mean of the per-path cluster counts, floored at 1 (1 when
    /// no per-path counts were given).
    pub dispersion: f64,
    excesses: Vec<f64>,
}

/// The rate of clusters beyond a level c with its interval, and the two factors
/// λ(c) = λ_u · S(c − u) with theirs (each at confidence √γ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TailRate {
    /// The level c, rad.
    pub level_rad: f64,
    /// λ(c), clusters beyond c per hour, 1/h.
    pub rate_per_h: f64,
    /// Lower end of the interval of λ(c), 1/h.
    pub lower_per_h: f64,
    /// Upper end of the interval of λ(c), 1/h.
    pub upper_per_h: f64,
    /// Confidence γ of the interval of λ(c).
    pub confidence: f64,
    /// λ_u = clusters / hours, 1/h.
    pub cluster_rate_per_h: f64,
    /// Garwood (quasi-Poisson) interval of λ_u at √γ, (lower, upper), 1/h.
    pub cluster_rate_interval_per_h: (f64, f64),
    /// S(c − u), the probability that a cluster's peak exceeds c.
    pub survival: f64,
    /// Profile-likelihood interval of S(c − u) at √γ, (lower, upper).
    pub survival_interval: (f64, f64),
}

/// The mean residual life at one level v ≥ u: the empirical mean excess of the peaks over v
/// against the fitted GPD's (σ̂ + ξ̂ (v − u)) / (1 − ξ̂), linear in v (Coles §4.3.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeanExcess {
    /// The level v, rad.
    pub level_rad: f64,
    /// Number of peaks above v.
    pub count: usize,
    /// Mean of (peak − v) over the peaks above v, rad (`None` when no peak is above v).
    pub empirical_rad: Option<f64>,
    /// The fitted GPD's mean excess over v, rad (`None` where it does not exist: ξ̂ = 1, or v
    /// at or beyond the fitted upper end point u + σ̂/|ξ̂| of a ξ̂ < 0 tail).
    pub fitted_rad: Option<f64>,
}

/// ln(1 + x)/x, 1 at x = 0: stable through ξ = 0 (x = ξ y/σ).
fn log1p_ratio(x: f64) -> f64 {
    if x == 0.0 { 1.0 } else { x.ln_1p() / x }
}

/// (e^z − 1)/z, 1 at z = 0.
fn expm1_ratio(z: f64) -> f64 {
    if z == 0.0 { 1.0 } else { z.exp_m1() / z }
}

/// GPD log-likelihood of excesses `y` (rad) at scale `sigma` (rad) and shape `xi`:
/// −n ln σ − Σ (1 + 1/ξ) ln(1 + ξ y/σ), written as ln(1+x) + (y/σ) ln(1+x)/x so that it is
/// continuous through ξ = 0; −∞ outside the support or for σ ≤ 0, never NaN.
fn gpd_log_likelihood(y: &[f64], sigma: f64, xi: f64) -> f64 {
    if !(sigma > 0.0 && sigma.is_finite() && xi.is_finite()) {
        return f64::NEG_INFINITY;
    }
    let mut s = -(y.len() as f64) * sigma.ln();
    for &v in y {
        let t = v / sigma;
        let x = xi * t;
        if !(x > -1.0) {
            return f64::NEG_INFINITY;
        }
        s -= x.ln_1p() + t * log1p_ratio(x);
    }
    if s.is_nan() { f64::NEG_INFINITY } else { s }
}

/// GPD survival S(y) = (1 + ξ y/σ)^{−1/ξ}, 0 beyond the end point of a ξ < 0 tail.
fn gpd_survival(y: f64, sigma: f64, xi: f64) -> f64 {
    let t = y / sigma;
    let x = xi * t;
    if x <= -1.0 {
        0.0
    } else {
        (-t * log1p_ratio(x)).exp()
    }
}

/// The maximum of `f` on [`lo`, `hi`]: the best of a grid of [`GRID`] points, refined by golden
/// section between its neighbours. Returns (x, f(x)); f(x) = −∞ when f is −∞ everywhere.
fn maximise_bounded(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64) {
    let h = (hi - lo) / (GRID - 1) as f64;
    let at = |i: usize| if i + 1 == GRID { hi } else { lo + h * i as f64 };
    let (mut best, mut fbest) = (0usize, f64::NEG_INFINITY);
    for i in 0..GRID {
        let v = f(at(i));
        if v > fbest {
            (best, fbest) = (i, v);
        }
    }
    if fbest == f64::NEG_INFINITY {
        return (lo, fbest);
    }
    let (mut a, mut b) = (at(best.saturating_sub(1)), at((best + 1).min(GRID - 1)));
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - r * (b - a), a + r * (b - a));
    let (mut f1, mut f2) = (f(x1), f(x2));
    while b - a > 1e-10 * (1.0 + a.abs().max(b.abs())) {
        if f1 >= f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - r * (b - a);
            f1 = f(x1);
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + r * (b - a);
            f2 = f(x2);
        }
    }
    let (x, fx) = if f1 >= f2 { (x1, f1) } else { (x2, f2) };
    if fx >= fbest {
        (x, fx)
    } else {
        (at(best), fbest)
    }
}

/// σ̂(ξ): the root of the σ-score (1 + ξ) Σ y/(σ + ξ y) = n, which decreases in σ on the
/// support (so the likelihood is unimodal in σ at fixed ξ > −1). Closed form ȳ at ξ = 0.
fn scale_given_shape(y: &[f64], xi: f64) -> Option<f64> {
    let n = y.len() as f64;
    if xi == 0.0 {
        return Some(y.iter().sum::<f64>() / n);
    }
    let y_max = y.iter().copied().fold(0.0, f64::max);
    let y_min = y.iter().copied().fold(f64::INFINITY, f64::min);
    let score = |ln_s: f64| {
        let s = ln_s.exp();
        (1.0 + xi) * y.iter().map(|v| v / (s + xi * v)).sum::<f64>() - n
    };
    // Below: σ < y_min makes every term exceed 1/(1 + ξ) for ξ > 0; σ just above −ξ y_max
    // makes one term huge for ξ < 0. Above: σ > y_max makes the score negative for ξ ≥ −1.
    let lo = if xi > 0.0 {
        0.5 * y_min
    } else {
        -xi * y_max * (1.0 + 1e-12)
    };
    bracketed_root(score, lo.ln(), (2.5 * y_max).ln(), 1e-13).map(f64::exp)
}

impl PeaksOverThreshold {
    /// Fewest peaks a fit accepts.
    pub const MIN_PEAKS: usize = 10;
    /// Lower bound of the fitted shape ξ.
    pub const SHAPE_MIN: f64 = -0.5;
    /// Upper bound of the fitted shape ξ.
    pub const SHAPE_MAX: f64 = 1.0;

    /// Fits the GPD tail to `peaks_rad` (the largest |φ| of each declustered cluster of
    /// |φ| > `threshold_rad`, rad) observed over `observed_h` hours in all. `per_path_counts`,
    /// if given, are the clusters seen on each of the independent paths (their sum must equal
    /// the number of peaks); their variance/mean, if above 1, widens the interval of λ_u.
    ///
    /// # Errors
    /// [`RiskError::OutOfRange`] for a non-finite threshold, `observed_h` not > 0 and finite,
    /// a peak not finite or not above the threshold, or per-path counts not summing to the
    /// number of peaks; [`RiskError::TooFewData`] for fewer than [`Self::MIN_PEAKS`] peaks or
    /// fewer than 2 paths; [`RiskError::Fit`] if the likelihood has no finite maximum.
    pub fn fit(
        peaks_rad: &[f64],
        threshold_rad: f64,
        observed_h: f64,
        per_path_counts: Option<&[usize]>,
    ) -> Result<Self, RiskError> {
        let u = in_range("threshold_rad", threshold_rad, .., "finite")?;
        let hours = positive("observed_h", observed_h)?;
        let mut excesses = Vec::with_capacity(peaks_rad.len());
        for &p in peaks_rad {
            let y = above("peaks_rad", p, u, "finite and > threshold_rad")? - u;
            excesses.push(above("peaks_rad − threshold_rad", y, 0.0, "> 0")?);
        }
        if excesses.len() < Self::MIN_PEAKS {
            return Err(RiskError::TooFewData {
                what: "peaks_rad (declustered peaks over the threshold)",
                needed: Self::MIN_PEAKS,
                got: excesses.len(),
            });
        }
        let dispersion = per_path_counts
            .map(|k| dispersion_of(k, excesses.len()))
            .transpose()?
            .unwrap_or(1.0);
        let y = &excesses;
        let profile = |xi: f64| {
            scale_given_shape(y, xi).map_or(f64::NEG_INFINITY, |s| gpd_log_likelihood(y, s, xi))
        };
        let (shape, log_likelihood) = maximise_bounded(&profile, Self::SHAPE_MIN, Self::SHAPE_MAX);
        let scale = scale_given_shape(y, shape).unwrap_or(f64::NAN);
        if !(log_likelihood.is_finite() && scale.is_finite() && scale > 0.0) {
            return Err(RiskError::Fit(format!(
                "GPD likelihood of {} excesses has no finite maximum for shape in [-0.5, 1]",
                y.len()
            )));
        }
        Ok(Self {
            threshold_rad: u,
            observed_h: hours,
            clusters: excesses.len(),
            scale_rad: scale,
            shape,
            log_likelihood,
            dispersion,
            excesses,
        })
    }

    /// λ_u = clusters / hours, the rate of clusters over the threshold, 1/h.
    pub fn cluster_rate_per_h(&self) -> f64 {
        self.clusters as f64 / self.observed_h
    }

    /// The Garwood interval of λ_u at `confidence` (1/h, (lower, upper)), on the effective
    /// count clusters/φ over hours/φ (φ = [`Self::dispersion`] ≥ 1, quasi-Poisson).
    ///
    /// # Errors
    /// [`RiskError::OutOfRange`] for a confidence outside (0, 1).
    pub fn cluster_rate_interval_per_h(&self, confidence: f64) -> Result<(f64, f64), RiskError> {
        pararoll_numeric::open_probability("confidence", confidence)?;
        crate::path_counts::garwood_rate_interval(
            self.clusters as f64 / self.dispersion,
            self.observed_h / self.dispersion,
            confidence,
        )
    }

    /// S(c − u) at the fitted (σ̂, ξ̂): the probability that a cluster's peak exceeds
    /// `level_rad` = c (rad); 1 at c = u, 0 beyond the end point of a ξ̂ < 0 tail.
    ///
    /// # Errors
    /// [`RiskError::OutOfRange`] for a level not finite or below the threshold.
    pub fn survival(&self, level_rad: f64) -> Result<f64, RiskError> {
        let y = self.excess_of(level_rad)?;
        Ok(gpd_survival(y, self.scale_rad, self.shape))
    }

    /// λ(c) = λ_u · S(c − u), clusters beyond `level_rad` = c (rad) per hour, 1/h.
    ///
    /// # Errors
    /// As [`Self::survival`].
    pub fn rate_per_h(&self, level_rad: f64) -> Result<f64, RiskError> {
        Ok(self.cluster_rate_per_h() * self.survival(level_rad)?)
    }

    /// The profile-likelihood interval (lower, upper) of S(c − u) at `confidence`: the S whose
    /// deviance 2(ℓ̂ − ℓ_p(S)) ≤ χ²₁(confidence), ξ profiled out over its bounded range. An
    /// end that the data cannot bound is reported as 0 or 1.
    ///
    /// # Errors
    /// [`RiskError::OutOfRange`] for a level not finite or below the threshold, or a
    /// confidence outside (0, 1).
    pub fn survival_interval(
        &self,
        level_rad: f64,
        confidence: f64,
    ) -> Result<(f64, f64), RiskError> {
        let y_c = self.excess_of(level_rad)?;
        pararoll_numeric::open_probability("confidence", confidence)?;
        if y_c == 0.0 {
            return Ok((1.0, 1.0));
        }
        let q = ChiSquared::new(1.0)
            .map_err(|e| RiskError::Fit(e.to_string()))?
            .inverse_cdf(confidence);
        // L̂ = −ln Ŝ directly (not through S, which rounds to 1 for a tiny c − u).
        let t = y_c / self.scale_rad;
        let x = self.shape * t;
        let l_hat = if x <= -1.0 {
            f64::INFINITY
        } else {
            t * log1p_ratio(x)
        };
        let s_hat = l_hat.clamp(f64::MIN_POSITIVE, MAX_MINUS_LN_S).ln();
        let excess = |s: f64| self.profile_deviance(y_c, s.exp()) - q;
        if excess(s_hat) > 0.0 {
            // Only where S = 0 is the estimate (c beyond a fitted end point) and no S > 0 is
            // consistent with the data.
            return Ok((0.0, 0.0));
        }
        let hi_s = interval_end(&excess, s_hat, LN_L_STEP, MAX_MINUS_LN_S.ln());
        let lo_s = interval_end(&excess, s_hat, -LN_L_STEP, s_hat - LN_L_SPAN);
        let lower = hi_s.map_or(0.0, |s| (-s.exp()).exp());
        let upper = lo_s.map_or(1.0, |s| (-s.exp()).exp());
        Ok((lower, upper))
    }

    /// λ(c) at `level_rad` = c (rad) with its interval at `confidence` γ: the product of the
    /// ends of λ_u's Garwood interval and S's profile interval, each at √γ (conservative:
    /// coverage ≥ γ; module docs).
    ///
    /// # Errors
    /// As [`Self::survival_interval`].
    pub fn rate_interval(&self, level_rad: f64, confidence: f64) -> Result<TailRate, RiskError> {
        pararoll_numeric::open_probability("confidence", confidence)?;
        let each = confidence.sqrt();
        let survival = self.survival(level_rad)?;
        let (s_lo, s_hi) = self.survival_interval(level_rad, each)?;
        let (r_lo, r_hi) = self.cluster_rate_interval_per_h(each)?;
        let lambda_u = self.cluster_rate_per_h();
        Ok(TailRate {
            level_rad,
            rate_per_h: lambda_u * survival,
            lower_per_h: r_lo * s_lo.min(survival),
            upper_per_h: r_hi * s_hi.max(survival),
            confidence,
            cluster_rate_per_h: lambda_u,
            cluster_rate_interval_per_h: (r_lo, r_hi),
            survival,
            survival_interval: (s_lo.min(survival), s_hi.max(survival)),
        })
    }

    /// The mean residual life check at `levels_rad` (each ≥ u, rad): empirical against fitted
    /// mean excess (uses [`mean_residual_life`](crate::mean_residual_life)). Agreement, and a
    /// straight empirical line, support the threshold.
    ///
    /// # Errors
    /// [`RiskError::OutOfRange`] for a level not finite or below the threshold.
    pub fn mean_excess_check(&self, levels_rad: &[f64]) -> Result<Vec<MeanExcess>, RiskError> {
        let u = self.threshold_rad;
        let peaks: Vec<f64> = self.excesses.iter().map(|y| u + y).collect();
        let empirical = mean_residual_life(&peaks, levels_rad);
        levels_rad
            .iter()
            .zip(empirical)
            .map(|(&v, emp)| {
                let dv = self.excess_of(v)?;
                let a = self.scale_rad + self.shape * dv;
                let fitted = (self.shape < 1.0 && a > 0.0).then(|| a / (1.0 - self.shape));
                Ok(MeanExcess {
                    level_rad: v,
                    count: peaks.iter().filter(|p| **p > v).count(),
                    empirical_rad: emp,
                    fitted_rad: fitted,
                })
            })
            .collect()
    }

    /// c − u for a valid level c.
    fn excess_of(&self, level_rad: f64) -> Result<f64, RiskError> {
        let c = at_least(
            "level_rad",
            level_rad,
            self.threshold_rad,
            "[threshold_rad, inf), finite",
        )?;
        let y = (c - self.threshold_rad).max(0.0);
        Ok(in_range("level_rad − threshold_rad", y, .., "finite")?)
    }

    /// The profile deviance 2(ℓ̂ − max_ξ ℓ(σ(ξ, L), ξ)) of S(y_c) = e^{−L}, with
    /// σ(ξ, L) = y_c / (L (e^{ξL} − 1)/(ξL)); ∞ where no ξ in range is feasible.
    fn profile_deviance(&self, y_c: f64, minus_ln_s: f64) -> f64 {
        let y = &self.excesses;
        let l = minus_ln_s;
        let ll = |xi: f64| gpd_log_likelihood(y, y_c / (l * expm1_ratio(xi * l)), xi);
        // ξ < 0 puts the end point at y_c/(1 − e^{ξL}); it must exceed the largest excess.
        let y_max = y.iter().copied().fold(0.0, f64::max);
        let xi_feasible = if y_c < y_max {
            (-y_c / y_max).ln_1p() / l
        } else {
            f64::NEG_INFINITY
        };
        let lo = Self::SHAPE_MIN.max(xi_feasible);
        let (_, best) = maximise_bounded(&ll, lo, Self::SHAPE_MAX);
        if best == f64::NEG_INFINITY {
            return f64::INFINITY;
        }
        (2.0 * (self.log_likelihood - best)).max(0.0)
    }
}

/// Where `excess` (deviance − χ² quantile, as a function of s = ln L) first turns positive
/// walking from `start` in steps of `step` up to `limit`: the root between, or `None` when the
/// deviance stays below the quantile all the way (the end is not bounded by the data).
fn interval_end(excess: &dyn Fn(f64) -> f64, start: f64, step: f64, limit: f64) -> Option<f64> {
    let mut prev = start;
    loop {
        let next = if step > 0.0 {
            (prev + step).min(limit)
        } else {
            (prev + step).max(limit)
        };
        if excess(next) > 0.0 {
            let (a, b) = if next > prev {
                (prev, next)
            } else {
                (next, prev)
            };
            return bracketed_root(excess, a, b, 1e-10).or(Some(next));
        }
        if next == limit || next == prev {
            return None;
        }
        prev = next;
    }
}

/// Over-dispersion φ = max(1, s²/m̄) of per-path cluster counts summing to `total`.
fn dispersion_of(counts: &[usize], total: usize) -> Result<f64, RiskError> {
    if counts.len() < 2 {
        return Err(RiskError::TooFewData {
            what: "per_path_counts (independent paths)",
            needed: 2,
            got: counts.len(),
        });
    }
    let sum: usize = counts.iter().sum();
    if sum != total {
        return Err(RiskError::OutOfRange {
            name: "per_path_counts (sum)",
            value: sum as f64,
            allowed: "equal to the number of peaks",
        });
    }
    Ok(crate::path_counts::dispersion(counts))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ExtremeFit, ExtremeModel};

    /// Excesses at the (i − ½)/n quantiles of an exponential of mean `sigma`.
    fn exponential_quantiles(n: usize, sigma: f64) -> Vec<f64> {
        (0..n)
            .map(|i| -sigma * (1.0 - (i as f64 + 0.5) / n as f64).ln())
            .collect()
    }

    #[test]
    fn log_likelihood_matches_hand_computation() {
        let y = [0.1, 0.2, 0.4];
        // ξ = 0.5, σ = 0.2: (1 + 1/ξ) = 3, ξ/σ = 2.5, Π(1 + 2.5 y) = 1.25 · 1.5 · 2 = 3.75, so
        // ℓ = −3 ln 0.2 − 3 ln 3.75 = −3 ln 0.75.
        let l = gpd_log_likelihood(&y, 0.2, 0.5);
        assert!((l + 3.0 * 0.75f64.ln()).abs() < 1e-14, "{l}");
        // ξ = 0: ℓ = −3 ln 0.2 − 0.7/0.2.
        let l0 = gpd_log_likelihood(&y, 0.2, 0.0);
        assert!((l0 - (-3.0 * 0.2f64.ln() - 3.5)).abs() < 1e-14, "{l0}");
        // Continuous through ξ = 0.
        assert!((gpd_log_likelihood(&y, 0.2, 1e-9) - l0).abs() < 1e-8);
        assert!((gpd_log_likelihood(&y, 0.2, -1e-9) - l0).abs() < 1e-8);
        // ξ = −0.5, σ = 0.2: end point 0.4 = y_max, outside the (open) support.
        assert_eq!(gpd_log_likelihood(&y, 0.2, -0.5), f64::NEG_INFINITY);
        // ξ = −0.5, σ = 0.25: (1 + 1/ξ) = −1, so ℓ = −3 ln 0.25 + Σ ln(1 − 2y).
        let lm = gpd_log_likelihood(&y, 0.25, -0.5);
        let hand = -3.0 * 0.25f64.ln() + (0.8f64 * 0.6 * 0.2).ln();
        assert!((lm - hand).abs() < 1e-14, "{lm} vs {hand}");
        assert_eq!(gpd_log_likelihood(&y, 0.0, 0.1), f64::NEG_INFINITY);
        assert_eq!(gpd_log_likelihood(&y, f64::NAN, 0.1), f64::NEG_INFINITY);
    }

    #[test]
    fn survival_closed_forms() {
        assert!((gpd_survival(0.3, 0.1, 0.0) - (-3.0f64).exp()).abs() < 1e-16);
        assert!((gpd_survival(0.3, 0.1, 0.5) - 2.5f64.powi(-2)).abs() < 1e-15);
        assert!((gpd_survival(0.1, 0.1, -0.5) - 0.25).abs() < 1e-15);
        assert_eq!(gpd_survival(0.3, 0.1, -0.5), 0.0);
        assert!((gpd_survival(0.3, 0.1, 1e-12) - (-3.0f64).exp()).abs() < 1e-11);
    }

    /// Exponential peaks: ξ̂ near 0, σ̂ near the mean, and λ(c) ≈ λ_u e^{−(c−u)/σ}.
    #[test]
    fn exponential_peaks_give_an_exponential_tail() {
        let (u, sigma, hours) = (0.2, 0.05, 500.0);
        let peaks: Vec<f64> = exponential_quantiles(400, sigma)
            .iter()
            .map(|y| u + y)
            .collect();
        let fit = PeaksOverThreshold::fit(&peaks, u, hours, None).unwrap();
        assert!(fit.shape.abs() < 0.03, "{fit:?}");
        assert!((fit.scale_rad / sigma - 1.0).abs() < 0.03, "{fit:?}");
        assert_eq!(fit.cluster_rate_per_h(), 400.0 / hours);
        let c = u + 3.0 * sigma;
        let exact = 400.0 / hours * (-3.0f64).exp();
        let rate = fit.rate_per_h(c).unwrap();
        assert!((rate / exact - 1.0).abs() < 0.05, "{rate} vs {exact}");
        let r = fit.rate_interval(c, 0.95).unwrap();
        assert!(r.lower_per_h < exact && exact < r.upper_per_h, "{r:?}");
    }

    /// The deviance is 0 at the estimate and χ²₁(γ) at the ends of the interval.
    #[test]
    fn profile_deviance_is_the_quantile_at_the_ends() {
        let peaks: Vec<f64> = exponential_quantiles(60, 0.1)
            .iter()
            .map(|y| 0.3 + y * (1.0 + 0.5 * y))
            .collect();
        let fit = PeaksOverThreshold::fit(&peaks, 0.3, 100.0, None).unwrap();
        let c = 0.7;
        let y_c = c - 0.3;
        let s = fit.survival(c).unwrap();
        assert!(fit.profile_deviance(y_c, -s.ln()) < 1e-8);
        let (lo, hi) = fit.survival_interval(c, 0.95).unwrap();
        assert!(lo < s && s < hi, "{lo} {s} {hi}");
        for end in [lo, hi] {
            let d = fit.profile_deviance(y_c, -end.ln());
            assert!((d - 3.841_458_820_694_124).abs() < 1e-5, "{end}: {d}");
        }
    }

    /// Inside the shape bounds the fit agrees with `ExtremeFit`'s GPD (Nelder–Mead).
    #[test]
    fn agrees_with_extreme_fit() {
        let peaks: Vec<f64> = exponential_quantiles(80, 0.1)
            .iter()
            .map(|y| 0.3 + y * (1.0 + 0.8 * y))
            .collect();
        let fit = PeaksOverThreshold::fit(&peaks, 0.3, 10.0, None).unwrap();
        let other = ExtremeFit::fit(ExtremeModel::Gpd, &peaks, Some(0.3)).unwrap();
        assert!(
            (fit.scale_rad / other.scale - 1.0).abs() < 1e-4,
            "{fit:?} {other:?}"
        );
        assert!((fit.shape - other.shape).abs() < 1e-4, "{fit:?} {other:?}");
        assert!(fit.log_likelihood >= other.log_likelihood - 1e-9);
    }

    /// A short-tailed sample pins ξ̂ at the lower bound; far enough out S = 0, with an
    /// interval that still has a finite upper end or is \[0, 0\], never NaN.
    #[test]
    fn bounded_shape_and_the_end_point() {
        let peaks: Vec<f64> = (0..30).map(|i| 1.0 + 0.01 * (i % 3 + 1) as f64).collect();
        let fit = PeaksOverThreshold::fit(&peaks, 1.0, 10.0, None).unwrap();
        assert!(fit.shape >= PeaksOverThreshold::SHAPE_MIN, "{fit:?}");
        assert!(fit.shape < 0.0, "{fit:?}");
        let far = fit.rate_interval(2.0, 0.95).unwrap();
        assert_eq!(far.rate_per_h, 0.0);
        assert!(
            far.lower_per_h == 0.0 && far.upper_per_h.is_finite(),
            "{far:?}"
        );
        let me = fit.mean_excess_check(&[1.0, 1.02, 2.0]).unwrap();
        assert_eq!(me[2].count, 0);
        assert_eq!(me[2].empirical_rad, None);
        assert_eq!(me[2].fitted_rad, None);
        assert!(me[0].fitted_rad.unwrap() > 0.0);
    }

    #[test]
    fn mean_excess_check_is_linear_in_the_level() {
        let peaks: Vec<f64> = exponential_quantiles(200, 0.05)
            .iter()
            .map(|y| 0.2 + y)
            .collect();
        let fit = PeaksOverThreshold::fit(&peaks, 0.2, 10.0, None).unwrap();
        let me = fit.mean_excess_check(&[0.2, 0.25, 0.3]).unwrap();
        let f: Vec<f64> = me.iter().map(|m| m.fitted_rad.unwrap()).collect();
        assert!(((f[2] - f[1]) - (f[1] - f[0])).abs() < 1e-12);
        assert!(
            (me[0].empirical_rad.unwrap() / f[0] - 1.0).abs() < 0.02,
            "{me:?}"
        );
        assert_eq!(me[0].count, 200);
    }
}
