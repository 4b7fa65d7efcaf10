//! Confidence intervals from independent units (independent paths, or batch means): a mean
//! with its Student-t interval, and the jackknife interval of a smooth statistic of the
//! units. Samples inside one path are correlated, so intervals are never computed from them
//! as if they were independent.

/// A mean over independent units and the half-width of its two-sided interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeanInterval {
    /// The estimate.
    pub estimate: f64,
    /// Half-width of the interval at the confidence asked for.
    pub half_width: f64,
    /// Number of units.
    pub units: usize,
}

impl MeanInterval {
    /// The half-width over the estimate's magnitude (∞ for an estimate of 0).
    pub fn relative_half_width(&self) -> f64 {
        self.half_width / self.estimate.abs()
    }

    /// \[estimate − half-width, estimate + half-width\].
    pub fn bounds(&self) -> [f64; 2] {
        [
            self.estimate - self.half_width,
            self.estimate + self.half_width,
        ]
    }

    /// The bounds of a quantity that cannot lie below `floor` (a mean square ≥ 0, a kurtosis
    /// ≥ 1): \[max(estimate − half-width, floor), estimate + half-width\]. With few units the
    /// Student-t half-width can exceed the estimate; the values below `floor` it would cover
    /// are impossible, not uncertain.
    pub fn bounds_at_least(&self, floor: f64) -> [f64; 2] {
        let [lo, hi] = self.bounds();
        [lo.max(floor), hi]
    }
}

/// The density of N(0, sd²) at `x`: exp(−z²/2) / (sd √(2π)), z = x / sd, in the inverse unit
/// of `x` (the Gaussian beside a roll histogram); NaN unless `sd` is finite and > 0.
pub fn normal_density(x: f64, sd: f64) -> f64 {
    if !(sd.is_finite() && sd > 0.0) {
        return f64::NAN;
    }
    let z = x / sd;
    (-0.5 * z * z).exp() / (sd * std::f64::consts::TAU.sqrt())
}

/// The standard normal quantile at `p` ∈ (0, 1), by Acklam's rational approximation
/// (relative error below 1.2e-9); NaN outside (0, 1).
// The coefficients are Acklam's as published, digits beyond f64 included.
#[allow(clippy::excessive_precision)]
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e1,
        2.209460984245205e2,
        -2.759285104469687e2,
        1.383577518672690e2,
        -3.066479806614716e1,
        2.506628277459239,
    ];
    const B: [f64; 5] = [
        -5.447609879822406e1,
        1.615858368580409e2,
        -1.556989798598866e2,
        6.680131188771972e1,
        -1.328068155288572e1,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-3,
        -3.223964580411365e-1,
        -2.400758277161838,
        -2.549732539343734,
        4.374664141464968,
        2.938163982698783,
    ];
    const D: [f64; 4] = [
        7.784695709041462e-3,
        3.224671290700398e-1,
        2.445134137142996,
        3.754408661907416,
    ];
    if !(p > 0.0 && p < 1.0) {
        return f64::NAN;
    }
    let tail = |q: f64| {
        let r = (-2.0 * q.ln()).sqrt();
        (((((C[0] * r + C[1]) * r + C[2]) * r + C[3]) * r + C[4]) * r + C[5])
            / ((((D[0] * r + D[1]) * r + D[2]) * r + D[3]) * r + 1.0)
    };
    if p < 0.02425 {
        tail(p)
    } else if p > 1.0 - 0.02425 {
        -tail(1.0 - p)
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

/// The Student-t quantile at `p` ∈ (0, 1) with `dof` ≥ 1 degrees of freedom, by the
/// Cornish–Fisher expansion about the normal quantile (Abramowitz & Stegun 26.7.5), with the
/// exact closed forms for 1 and 2 degrees of freedom. Relative error below 2e-3 for dof ≥ 3 at
/// the 95 % level and below 8e-3 at 99 % (2.2e-3 from dof 4; tested against tabulated
/// values).
pub fn student_t_quantile(p: f64, dof: usize) -> f64 {
    if !(p > 0.0 && p < 1.0) || dof == 0 {
        return f64::NAN;
    }
    match dof {
        1 => (std::f64::consts::PI * (p - 0.5)).tan(),
        2 => {
            let a = 4.0 * p * (1.0 - p);
            2.0 * (p - 0.5) * (2.0 / a).sqrt()
        }
        _ => {
            let z = normal_quantile(p);
            let n = dof as f64;
            let (z2, z3) = (z * z, z * z * z);
            let z5 = z3 * z2;
            let z7 = z5 * z2;
            let z9 = z7 * z2;
            z + (z3 + z) / (4.0 * n)
                + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n)
                + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * n * n * n)
                + (79.0 * z9 + 776.0 * z7 + 1482.0 * z5 - 1920.0 * z3 - 945.0 * z)
                    / (92160.0 * n.powi(4))
        }
    }
}

/// The mean of `units` (one value per independent unit) with its two-sided Student-t interval
/// at `confidence`. `None` for fewer than 2 units, a non-finite value, or a confidence outside
/// (0, 1).
pub fn mean_interval(units: &[f64], confidence: f64) -> Option<MeanInterval> {
    let n = units.len();
    if n < 2 || !(confidence > 0.0 && confidence < 1.0) || units.iter().any(|u| !u.is_finite()) {
        return None;
    }
    let mean = units.iter().sum::<f64>() / n as f64;
    let var = units.iter().map(|u| (u - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    let t = student_t_quantile(0.5 + 0.5 * confidence, n - 1);
    Some(MeanInterval {
        estimate: mean,
        half_width: t * (var / n as f64).sqrt(),
        units: n,
    })
}

/// The jackknife interval of a statistic of `units` independent units: `statistic(None)` on
/// all of them, `statistic(Some(i))` with unit i left out. The half-width is the t quantile
/// at `confidence` (n − 1 degrees of freedom) times the jackknife standard error
/// √((n − 1)/n Σ (θ₋ᵢ − θ̄)²). `None` for fewer than 2 units, a confidence outside (0, 1), or
/// a non-finite statistic.
pub fn jackknife_interval(
    units: usize,
    confidence: f64,
    statistic: impl Fn(Option<usize>) -> f64,
) -> Option<MeanInterval> {
    if units < 2 || !(confidence > 0.0 && confidence < 1.0) {
        return None;
    }
    let full = statistic(None);
    let leave_out: Vec<f64> = (0..units).map(|i| statistic(Some(i))).collect();
    if !full.is_finite() || leave_out.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let n = units as f64;
    let mean = leave_out.iter().sum::<f64>() / n;
    let var = (n - 1.0) / n * leave_out.iter().map(|v| (v - mean).powi(2)).sum::<f64>();
    Some(MeanInterval {
        estimate: full,
        half_width: student_t_quantile(0.5 + 0.5 * confidence, units - 1) * var.sqrt(),
        units,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The cut interval keeps its upper end, never goes below the floor, and equals the
        /// plain one when that is above the floor.
        #[test]
        fn bounds_at_least_cut_only_below_the_floor(
            estimate in 0.0f64..10.0,
            half_width in 0.0f64..20.0,
            floor in -1.0f64..1.0,
        ) {
            let m = MeanInterval { estimate, half_width, units: 5 };
            let [lo, hi] = m.bounds_at_least(floor);
            let [plain_lo, plain_hi] = m.bounds();
            prop_assert_eq!(hi, plain_hi);
            prop_assert!(lo >= floor);
            prop_assert_eq!(lo, if plain_lo >= floor { plain_lo } else { floor });
        }
    }

    #[test]
    fn the_normal_density_is_the_closed_form_and_integrates_to_one() {
        // φ(0) = 1/√(2π), φ(1) = e^(−1/2)/√(2π) for sd 1; scaling by sd.
        assert!((normal_density(0.0, 1.0) - 0.398_942_280_401_432_7).abs() < 1e-15);
        assert!((normal_density(1.0, 1.0) - 0.241_970_724_519_143_37).abs() < 1e-15);
        assert!((normal_density(2.0, 2.0) - 0.5 * normal_density(1.0, 1.0)).abs() < 1e-15);
        let mass: f64 = (-800..=800)
            .map(|i| normal_density(f64::from(i) * 0.01, 0.7) * 0.01)
            .sum();
        assert!((mass - 1.0).abs() < 1e-9, "{mass}");
        assert!(normal_density(1.0, 0.0).is_nan() && normal_density(1.0, f64::NAN).is_nan());
    }

    #[test]
    fn quantiles_match_tables() {
        // Normal: 0.975 → 1.959964, 0.995 → 2.575829, 0.5 → 0.
        assert!((normal_quantile(0.975) - 1.959_963_984_540_054).abs() < 1e-8);
        assert!((normal_quantile(0.995) - 2.575_829_303_548_901).abs() < 1e-8);
        assert!(normal_quantile(0.5).abs() < 1e-12);
        assert!((normal_quantile(1e-6) + 4.753_424_308_822_899).abs() < 1e-8);
        // Student t (tables): t(0.975; 1) = 12.706, 2: 4.303, 3: 3.182, 5: 2.571, 9: 2.262,
        // 19: 2.093, 99: 1.984.
        for (dof, t) in [
            (1, 12.7062),
            (2, 4.3027),
            (3, 3.1824),
            (5, 2.5706),
            (9, 2.2622),
            (19, 2.0930),
            (99, 1.9842),
        ] {
            let q = student_t_quantile(0.975, dof);
            assert!((q - t).abs() < 2e-3 * t, "dof {dof}: {q} vs {t}");
        }
        assert!(student_t_quantile(0.975, 0).is_nan() && normal_quantile(1.0).is_nan());
    }

    #[test]
    fn a_mean_interval_is_the_closed_form() {
        // 1, 2, 3, 4: mean 2.5, s² = 5/3, half-width t(0.975; 3) √(5/12).
        let m = mean_interval(&[1.0, 2.0, 3.0, 4.0], 0.95).unwrap();
        assert_eq!(m.estimate, 2.5);
        let expected = student_t_quantile(0.975, 3) * (5.0f64 / 12.0).sqrt();
        assert!((m.half_width - expected).abs() < 1e-12);
        assert!(mean_interval(&[1.0], 0.95).is_none());
        assert!(mean_interval(&[1.0, f64::NAN], 0.95).is_none());
        assert!(mean_interval(&[1.0, 2.0], 1.0).is_none());
    }

    #[test]
    fn the_jackknife_of_a_mean_is_the_t_interval() {
        let x = [0.3, 1.7, 2.2, 4.1, 5.0, 0.9];
        let mean_without = |left: Option<usize>| {
            let kept: Vec<f64> = (0..x.len())
                .filter(|&i| Some(i) != left)
                .map(|i| x[i])
                .collect();
            kept.iter().sum::<f64>() / kept.len() as f64
        };
        let j = jackknife_interval(x.len(), 0.95, mean_without).unwrap();
        let t = mean_interval(&x, 0.95).unwrap();
        assert!((j.estimate - t.estimate).abs() < 1e-12);
        assert!((j.half_width - t.half_width).abs() < 1e-12);
    }

    proptest! {
        /// The interval scales with the data and shifts with it, and is symmetric in order.
        #[test]
        fn intervals_are_affine_equivariant(
            v in prop::collection::vec(-10.0f64..10.0, 2..40),
            a in 0.1f64..10.0,
            b in -5.0f64..5.0,
        ) {
            let m = mean_interval(&v, 0.9).unwrap();
            let w: Vec<f64> = v.iter().map(|x| a * x + b).collect();
            let n = mean_interval(&w, 0.9).unwrap();
            prop_assert!((n.estimate - (a * m.estimate + b)).abs() < 1e-9);
            prop_assert!((n.half_width - a * m.half_width).abs() < 1e-9 * (1.0 + n.half_width));
            let mut r = v.clone();
            r.reverse();
            let back = mean_interval(&r, 0.9).unwrap();
            prop_assert!((back.half_width - m.half_width).abs() < 1e-9 * (1.0 + m.half_width));
        }

        /// The t quantile falls towards the normal's as the degrees of freedom grow.
        #[test]
        fn t_quantiles_fall_with_dof(dof in 3usize..500) {
            let (a, b) = (student_t_quantile(0.975, dof), student_t_quantile(0.975, dof + 1));
            prop_assert!(a >= b && b > normal_quantile(0.975));
        }
    }
}
