//! Globally adaptive Gauss–Kronrod (7/15) quadrature on finite and semi-infinite intervals.

use crate::non_negative;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::NumericError;

/// Result of a numerical integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integral {
    /// The integral's value.
    pub value: f64,
    /// Estimated absolute error (QUADPACK's estimate, summed over subintervals).
    pub error_estimate: f64,
    /// Number of integrand evaluations used.
    pub evaluations: usize,
}

/// Integrates `f` over [`lower`, `upper`] (`upper` may be `f64::INFINITY`) to relative
/// tolerance `rel_tol` with adaptive Gauss–Kronrod 7/15 quadrature.
///
/// # Errors
/// [`NumericError::InvalidInterval`] for an interval that is not `lower < upper` with a finite
/// lower end, [`NumericError::OutOfRange`] for `rel_tol` outside [1e-15, 1),
/// [`NumericError::NonFiniteIntegrand`] when `f` returns NaN or ±∞ at a node, and
/// [`NumericError::QuadratureNotConverged`] when the tolerance is not met.
///
/// ```
/// let i = pararoll_numeric::integrate(|x: f64| (-x).exp(), 0.0, f64::INFINITY, 1e-12)?;
/// assert!((i.value - 1.0).abs() < 1e-12);
/// # Ok::<(), pararoll_numeric::NumericError>(())
/// ```
pub fn integrate<F: Fn(f64) -> f64>(
    f: F,
    lower: f64,
    upper: f64,
    rel_tol: f64,
) -> Result<Integral, NumericError> {
    integrate_with_breakpoints(f, lower, upper, &[], rel_tol)
}

/// As [`integrate`], splitting the interval at `breakpoints` (in the unit `f`
/// takes). A breakpoint may be a kink, a jump or an integrable singularity of the kind
/// |x − x_b|^-½: next to each breakpoint (including one equal to `lower` or `upper`) the
/// quadrature substitutes x = x_b ± h s², which removes such a singularity. Breakpoints outside
/// the interval are ignored.
///
/// # Errors
/// As [`integrate`].
pub fn integrate_with_breakpoints<F: Fn(f64) -> f64>(
    f: F,
    lower: f64,
    upper: f64,
    breakpoints: &[f64],
    rel_tol: f64,
) -> Result<Integral, NumericError> {
    integrate_with_tolerance(f, lower, upper, breakpoints, rel_tol, 0.0)
}

/// As [`integrate_with_breakpoints`], also accepting an absolute error `abs_tol` (useful for
/// integrals that may be near zero, such as an autocovariance at a long lag): the quadrature
/// stops when the estimated error is below `rel_tol`·|value| or below `abs_tol`.
///
/// # Errors
/// As [`integrate`]; `abs_tol` must be finite and ≥ 0.
pub fn integrate_with_tolerance<F: Fn(f64) -> f64>(
    f: F,
    lower: f64,
    upper: f64,
    breakpoints: &[f64],
    rel_tol: f64,
    abs_tol: f64,
) -> Result<Integral, NumericError> {
    non_negative("abs_tol", abs_tol)?;
    integrate_pieces(
        |base, offset| f(base + offset),
        lower,
        upper,
        breakpoints,
        &[],
        rel_tol,
        abs_tol,
    )
}

/// The general form behind [`integrate_with_breakpoints`], for integrands that need the
/// offset from a breakpoint exactly (e.g. a spectrum's singular encounter peak): extra
/// `plain_splits` cut the
/// interval without clustering (e.g. at a spectral peak); one global adaptive pass serves
/// every piece, so the tolerance is relative to the whole integral, and `abs_tol` is an
/// absolute error accepted too (0 for none). The integrand is g(base, offset) =
/// f(base + offset), where next to a breakpoint `base` is the breakpoint and `offset` exact;
/// elsewhere `offset` = 0.
///
/// # Errors
/// As [`integrate`]; `abs_tol` is not checked here.
pub fn integrate_pieces<G: Fn(f64, f64) -> f64>(
    g: G,
    lower: f64,
    upper: f64,
    breakpoints: &[f64],
    plain_splits: &[f64],
    rel_tol: f64,
    abs_tol: f64,
) -> Result<Integral, NumericError> {
    if !(lower.is_finite() && upper > lower) {
        return Err(NumericError::InvalidInterval {
            lower,
            upper,
            reason: "need a finite lower end below the upper end",
        });
    }
    if !(1e-15..1.0).contains(&rel_tol) {
        return Err(NumericError::OutOfRange {
            name: "rel_tol",
            value: rel_tol,
            allowed: "[1e-15, 1)",
        });
    }
    let segments = segments(lower, upper, breakpoints, plain_splits);
    adaptive(&g, &segments, rel_tol, abs_tol)
}

/// How a parameter s ∈ [0, 1] maps onto a piece of the integration range.
#[derive(Debug, Clone, Copy)]
enum Map {
    /// x = a + (b − a) s.
    Linear { a: f64, b: f64 },
    /// x = a + (b − a) s², clustering nodes at a (singular end at a).
    SquareFromLeft { a: f64, b: f64 },
    /// x = b − (b − a) s², clustering nodes at b.
    SquareFromRight { a: f64, b: f64 },
    /// x = a + h (1 − s)/s on [a, ∞).
    Tail { a: f64, h: f64 },
}

impl Map {
    /// Returns (base, offset, dx/ds) with x = base + offset; the offset is exact next to a
    /// clustered end.
    #[inline]
    fn apply(self, s: f64) -> (f64, f64, f64) {
        match self {
            Map::Linear { a, b } => (a + (b - a) * s, 0.0, b - a),
            Map::SquareFromLeft { a, b } => (a, (b - a) * s * s, 2.0 * (b - a) * s),
            Map::SquareFromRight { a, b } => (b, -(b - a) * s * s, 2.0 * (b - a) * s),
            Map::Tail { a, h } => (a + h * (1.0 - s) / s, 0.0, h / (s * s)),
        }
    }
}

fn segments(lower: f64, upper: f64, breakpoints: &[f64], plain_splits: &[f64]) -> Vec<Map> {
    let mut singular: Vec<f64> = breakpoints
        .iter()
        .copied()
        .filter(|b| b.is_finite() && *b >= lower && *b <= upper)
        .collect();
    singular.sort_by(f64::total_cmp);
    singular.dedup();
    let is_singular = |x: f64| singular.binary_search_by(|b| b.total_cmp(&x)).is_ok();

    // A plain split next to a singular point would leave a sliver whose nodes crowd the
    // singularity without the clustering map: drop it.
    let near_singular = |x: f64| {
        singular
            .iter()
            .any(|b| (x - b).abs() <= 1e-2 * b.abs().max(1e-300))
    };
    let mut points = vec![lower];
    points.extend(
        singular
            .iter()
            .copied()
            .chain(plain_splits.iter().copied().filter(|x| !near_singular(*x)))
            .filter(|b| *b > lower && *b < upper),
    );
    points.sort_by(f64::total_cmp);
    points.dedup();
    if upper.is_finite() {
        points.push(upper);
    } else if points.len() == 1 {
        // A split point for the tail map, at a scale-free place.
        points.push(if lower > 0.0 {
            2.0 * lower
        } else {
            lower + 1.0
        });
    }

    let mut maps = Vec::new();
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        match (is_singular(a), is_singular(b)) {
            (false, false) => maps.push(Map::Linear { a, b }),
            (true, false) => maps.push(Map::SquareFromLeft { a, b }),
            (false, true) => maps.push(Map::SquareFromRight { a, b }),
            (true, true) => {
                let m = 0.5 * (a + b);
                maps.push(Map::SquareFromLeft { a, b: m });
                maps.push(Map::SquareFromRight { a: m, b });
            }
        }
    }
    if !upper.is_finite() {
        let a = *points.last().unwrap_or(&lower);
        if is_singular(a) {
            let h = a.abs().max(1e-3);
            maps.push(Map::SquareFromLeft { a, b: a + h });
            maps.push(Map::Tail { a: a + h, h: a + h });
        } else {
            let h = if a > 0.0 { a } else { 1.0 };
            maps.push(Map::Tail { a, h });
        }
    }
    maps
}

/// Kronrod abscissae on [0, 1] of the 15-point rule (QUADPACK qk15), descending.
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights.
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss 7-point weights, for the abscissae XGK[1], XGK[3], XGK[5], XGK[7].
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

#[derive(Debug, Clone, Copy)]
struct Piece {
    map: usize,
    s0: f64,
    s1: f64,
    value: f64,
    error: f64,
    floor: f64,
}

impl PartialEq for Piece {
    fn eq(&self, other: &Self) -> bool {
        self.error.total_cmp(&other.error) == Ordering::Equal
    }
}
impl Eq for Piece {}
impl PartialOrd for Piece {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Piece {
    fn cmp(&self, other: &Self) -> Ordering {
        self.error.total_cmp(&other.error)
    }
}

/// One Gauss–Kronrod 7/15 panel on [s0, s1] of `map`: (value, error estimate, round-off
/// floor of the error).
fn gk15<G: Fn(f64, f64) -> f64>(
    g: &G,
    map: Map,
    s0: f64,
    s1: f64,
) -> Result<(f64, f64, f64), NumericError> {
    let centre = 0.5 * (s0 + s1);
    let half = 0.5 * (s1 - s0);
    let eval = |s: f64| -> Result<f64, NumericError> {
        let (base, offset, jac) = map.apply(s);
        let y = g(base, offset);
        if !y.is_finite() {
            return Err(NumericError::NonFiniteIntegrand { x: base + offset });
        }
        Ok(y * jac)
    };
    let fc = eval(centre)?;
    let mut kronrod = WGK[7] * fc;
    let mut gauss = WG[3] * fc;
    let mut abs_sum = kronrod.abs();
    let mut values = [0.0f64; 15];
    values[7] = fc;
    for j in 0..7 {
        let dx = half * XGK[j];
        let f1 = eval(centre - dx)?;
        let f2 = eval(centre + dx)?;
        values[j] = f1;
        values[14 - j] = f2;
        kronrod += WGK[j] * (f1 + f2);
        abs_sum += WGK[j] * (f1.abs() + f2.abs());
        if j % 2 == 1 {
            gauss += WG[j / 2] * (f1 + f2);
        }
    }
    let mean = 0.5 * kronrod;
    let mut asc = WGK[7] * (fc - mean).abs();
    for j in 0..7 {
        asc += WGK[j] * ((values[j] - mean).abs() + (values[14 - j] - mean).abs());
    }
    let (value, res_abs, res_asc) = (kronrod * half, abs_sum * half.abs(), asc * half.abs());
    let mut error = ((kronrod - gauss) * half).abs();
    if res_asc != 0.0 && error != 0.0 {
        error = res_asc * (200.0 * error / res_asc).powf(1.5).min(1.0);
    }
    let floor = 50.0 * f64::EPSILON * res_abs;
    error = error.max(floor);
    Ok((value, error, floor))
}

const MAX_EVALUATIONS: usize = 2_000_000;

/// Adaptive Gauss–Kronrod on the pieces `maps` (each over s in [0, 1]): the worst piece is
/// bisected until the summed error meets the tolerance or round-off limits it.
fn adaptive<G: Fn(f64, f64) -> f64>(
    g: &G,
    maps: &[Map],
    rel_tol: f64,
    abs_tol: f64,
) -> Result<Integral, NumericError> {
    let mut heap = BinaryHeap::new();
    let (mut total, mut total_error, mut total_floor) = first_panels(g, maps, &mut heap)?;
    let mut evaluations = 15 * maps.len();
    // Pieces too small to split further: their error is final.
    let mut frozen_error = 0.0;
    loop {
        // Converged, or limited by round-off that no subdivision can remove.
        let allowed = (rel_tol * total.abs())
            .max(abs_tol)
            .max(1.0001 * total_floor);
        if total_error <= allowed || total_error <= f64::MIN_POSITIVE {
            return Ok(Integral {
                value: total,
                error_estimate: total_error,
                evaluations,
            });
        }
        let Some(worst) = heap.pop() else {
            break;
        };
        let mid = 0.5 * (worst.s0 + worst.s1);
        if evaluations >= MAX_EVALUATIONS {
            heap.push(worst);
            break;
        }
        if !(mid > worst.s0 && mid < worst.s1) || worst.s1 - worst.s0 < 1e-13 {
            frozen_error += worst.error;
            if frozen_error > (rel_tol * total.abs()).max(abs_tol) {
                break;
            }
            continue;
        }
        let [dv, de, df] = bisect(g, maps[worst.map], &worst, mid, &mut heap)?;
        evaluations += 30;
        total += dv;
        total_error += de;
        total_floor += df;
    }
    Err(NumericError::QuadratureNotConverged {
        tolerance: rel_tol,
        value: total,
        error_estimate: total_error,
        evaluations,
    })
}

/// One GK15 panel on each of `maps` over s in [0, 1], pushed onto `heap`: the summed
/// (value, error, round-off floor).
fn first_panels<G: Fn(f64, f64) -> f64>(
    g: &G,
    maps: &[Map],
    heap: &mut BinaryHeap<Piece>,
) -> Result<(f64, f64, f64), NumericError> {
    let (mut total, mut total_error, mut total_floor) = (0.0, 0.0, 0.0);
    for (i, &map) in maps.iter().enumerate() {
        let (value, error, floor) = gk15(g, map, 0.0, 1.0)?;
        total += value;
        total_error += error;
        total_floor += floor;
        heap.push(Piece {
            map: i,
            s0: 0.0,
            s1: 1.0,
            value,
            error,
            floor,
        });
    }
    Ok((total, total_error, total_floor))
}

/// Splits `worst` (on `map`) at `mid` into two GK15 panels pushed onto `heap`: the change
/// in (value, error, round-off floor), each the halves' sum minus the whole's.
fn bisect<G: Fn(f64, f64) -> f64>(
    g: &G,
    map: Map,
    worst: &Piece,
    mid: f64,
    heap: &mut BinaryHeap<Piece>,
) -> Result<[f64; 3], NumericError> {
    let (v1, e1, f1) = gk15(g, map, worst.s0, mid)?;
    let (v2, e2, f2) = gk15(g, map, mid, worst.s1)?;
    heap.push(Piece {
        map: worst.map,
        s0: worst.s0,
        s1: mid,
        value: v1,
        error: e1,
        floor: f1,
    });
    heap.push(Piece {
        map: worst.map,
        s0: mid,
        s1: worst.s1,
        value: v2,
        error: e2,
        floor: f2,
    });
    Ok([
        v1 + v2 - worst.value,
        e1 + e2 - worst.error,
        f1 + f2 - worst.floor,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomials_are_exact() {
        let i = integrate(|x| 3.0 * x * x + 2.0 * x + 1.0, 0.0, 2.0, 1e-14).unwrap();
        assert!((i.value - 14.0).abs() < 1e-13);
        assert_eq!(i.evaluations, 15);
    }

    #[test]
    fn semi_infinite_and_singular() {
        let i = integrate(|x| 1.0 / (1.0 + x * x), 0.0, f64::INFINITY, 1e-12).unwrap();
        assert!((i.value - std::f64::consts::FRAC_PI_2).abs() < 1e-11);
        // ∫₀¹ (1 − x)^-½ dx = 2 with the singular end declared.
        let j = integrate_with_breakpoints(|x| 1.0 / (1.0 - x).sqrt(), 0.0, 1.0, &[1.0], 1e-12)
            .unwrap();
        assert!((j.value - 2.0).abs() < 1e-11, "{}", j.value);
        // An interior singularity: ∫₀² |1 − x|^-½ dx = 4.
        let k =
            integrate_with_breakpoints(|x| 1.0 / (1.0 - x).abs().sqrt(), 0.0, 2.0, &[1.0], 1e-12)
                .unwrap();
        assert!((k.value - 4.0).abs() < 1e-10, "{}", k.value);
    }

    #[test]
    fn bad_requests_are_errors() {
        assert!(integrate(|x| x, 1.0, 0.0, 1e-10).is_err());
        assert!(integrate(|x| x, f64::NAN, 1.0, 1e-10).is_err());
        assert!(integrate(|x| x, 0.0, 1.0, 0.0).is_err());
        assert!(matches!(
            integrate(|_| f64::NAN, 0.0, 1.0, 1e-10),
            Err(NumericError::NonFiniteIntegrand { .. })
        ));
        // A non-integrable singularity does not converge.
        assert!(integrate(|x| 1.0 / x, 0.0, 1.0, 1e-10).is_err());
    }
}
