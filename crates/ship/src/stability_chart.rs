//! Ince–Strutt stability charts and the 1-DOF threshold for parametric roll (p1 §1.2.1).

use crate::{DampedMathieu, ShipError};
use pararoll_numeric::non_negative;

/// One point of a stability chart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartPoint {
    /// First chart coordinate (a, or ω/ω0).
    pub x: f64,
    /// Second chart coordinate (q, or p).
    pub y: f64,
    /// Largest Floquet multiplier modulus; > 1 means parametric growth.
    pub spectral_radius: f64,
}

fn grid(range: (f64, f64), n: usize) -> Vec<f64> {
    if n <= 1 {
        return vec![range.0];
    }
    (0..n)
        .map(|i| range.0 + (range.1 - range.0) * i as f64 / (n - 1) as f64)
        .collect()
}

fn check_range(name: &'static str, r: (f64, f64)) -> Result<(), ShipError> {
    if r.0.is_finite() && r.1.is_finite() && r.1 > r.0 {
        Ok(())
    } else {
        Err(ShipError::OutOfRange {
            name,
            value: r.1 - r.0,
            allowed: "a finite range with lower < upper",
        })
    }
}

/// The chart of y'' + 2ζ y' + (a − 2q cos 2x) y = 0 (x dimensionless, period π in x) over
/// `a_range` × `q_range` on an `n_a` × `n_q` grid. With ζ = 0 its transition curves are the
/// characteristic values a_n(q), b_n(q).
///
/// # Errors
/// [`ShipError::OutOfRange`] for an empty range or a negative ζ. `progress(rows done, rows)`
/// is told before each row of q.
pub fn chart_aq(
    a_range: (f64, f64),
    q_range: (f64, f64),
    n_a: usize,
    n_q: usize,
    zeta: f64,
    progress: Option<&dyn Fn(usize, usize)>,
) -> Result<Vec<ChartPoint>, ShipError> {
    check_range("a_range", a_range)?;
    check_range("q_range", q_range)?;
    non_negative("zeta (damping ratio)", zeta)?;
    let mut out = Vec::with_capacity(n_a * n_q);
    for (row, &q) in grid(q_range, n_q).iter().enumerate() {
        if let Some(p) = progress {
            p(row, n_q);
        }
        for &a in &grid(a_range, n_a) {
            // x = t: ω = 2 for cos 2t.
            let m = DampedMathieu::new(2.0 * zeta, a, -2.0 * q, 2.0)?;
            out.push(ChartPoint {
                x: a,
                y: q,
                spectral_radius: m.floquet_multipliers().spectral_radius(),
            });
        }
    }
    Ok(out)
}

/// The chart of the ship form φ̈ + 2μ φ̇ + ω0²(1 + p cos ωt) φ = 0 over the frequency ratio
/// ω/ω0 in `ratio_range` and the GM modulation p = GM_a/GM_m in `p_range`, for damping
/// `mu_over_omega0` = μ/ω0 (μ in 1/s, so that b = 2μ in p1 eq 1.3). Time is scaled by ω0.
///
/// # Errors
/// [`ShipError::OutOfRange`] for empty ranges, ratios ≤ 0 or negative damping.
/// `progress(rows done, rows)` is told before each row of p.
pub fn chart_ratio_p(
    ratio_range: (f64, f64),
    p_range: (f64, f64),
    n_ratio: usize,
    n_p: usize,
    mu_over_omega0: f64,
    progress: Option<&dyn Fn(usize, usize)>,
) -> Result<Vec<ChartPoint>, ShipError> {
    check_range("ratio_range", ratio_range)?;
    check_range("p_range", p_range)?;
    non_negative("mu_over_omega0 (damping)", mu_over_omega0)?;
    let mut out = Vec::with_capacity(n_ratio * n_p);
    for (row, &p) in grid(p_range, n_p).iter().enumerate() {
        if let Some(tell) = progress {
            tell(row, n_p);
        }
        for &r in &grid(ratio_range, n_ratio) {
            let m = DampedMathieu::new(2.0 * mu_over_omega0, 1.0, p, r)?;
            out.push(ChartPoint {
                x: r,
                y: p,
                spectral_radius: m.floquet_multipliers().spectral_radius(),
            });
        }
    }
    Ok(out)
}

/// p1 §1.2.1: parametric roll at ω ≈ 2ω0 needs p = GM_a/GM_m > 4μ/ω0 (first-order
/// averaging of the damped Mathieu equation, with μ = b/2 the damping rate in 1/s).
pub fn one_dof_threshold(mu_over_omega0: f64) -> f64 {
    4.0 * mu_over_omega0
}

/// The smallest p at which φ̈ + 2μ φ̇ + ω0²(1 + p cos ωt) φ = 0 becomes unstable at the
/// frequency ratio `ratio` (bisection on the Floquet spectral radius to 1e-6 in p, up to
/// p = `p_max`); `None` if it stays stable.
///
/// # Errors
/// [`ShipError::OutOfRange`] for a ratio ≤ 0 or negative damping.
pub fn floquet_threshold(
    ratio: f64,
    mu_over_omega0: f64,
    p_max: f64,
) -> Result<Option<f64>, ShipError> {
    let unstable = |p: f64| -> Result<bool, ShipError> {
        Ok(!DampedMathieu::new(2.0 * mu_over_omega0, 1.0, p, ratio)?
            .floquet_multipliers()
            .is_stable())
    };
    if !unstable(p_max)? {
        return Ok(None);
    }
    let (mut lo, mut hi) = (0.0, p_max);
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if unstable(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(Some(hi))
}
