//! Adaptive Dormand–Prince 5(4) with dense output and event location.

use crate::ode::all_finite;
use crate::{IntegrateError, OdeSystem};
use pararoll_numeric::positive;

/// Tolerances and limits of [`DormandPrince::solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DormandPrince {
    /// Relative tolerance per component.
    pub rel_tol: f64,
    /// Absolute tolerance per component.
    pub abs_tol: f64,
    /// Largest step, s.
    pub max_step_s: f64,
    /// Most steps (accepted + rejected) before giving up.
    pub max_steps: usize,
}

impl Default for DormandPrince {
    /// rel 1e-8, abs 1e-10, no step limit, 10⁷ steps.
    fn default() -> Self {
        Self {
            rel_tol: 1e-8,
            abs_tol: 1e-10,
            max_step_s: f64::INFINITY,
            max_steps: 10_000_000,
        }
    }
}

/// One accepted step, interpolated by the cubic Hermite polynomial through its end states and
/// slopes (third-order dense output; the step itself is fifth order).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DenseStep<const N: usize> {
    /// Start of the step, s.
    pub t0_s: f64,
    /// Step size, s.
    pub h_s: f64,
    x0: [f64; N],
    x1: [f64; N],
    f0: [f64; N],
    f1: [f64; N],
}

impl<const N: usize> DenseStep<N> {
    /// The interpolated state at `t_s` within the step.
    pub fn eval(&self, t_s: f64) -> [f64; N] {
        let h = self.h_s;
        let s = (t_s - self.t0_s) / h;
        let (h00, h10) = ((1.0 + 2.0 * s) * (1.0 - s).powi(2), s * (1.0 - s).powi(2));
        let (h01, h11) = (s * s * (3.0 - 2.0 * s), s * s * (s - 1.0));
        std::array::from_fn(|i| {
            h00 * self.x0[i] + h10 * h * self.f0[i] + h01 * self.x1[i] + h11 * h * self.f1[i]
        })
    }
}

/// Where and why an integration stopped.
#[derive(Debug, Clone, PartialEq)]
pub struct DpSolution<const N: usize> {
    /// Final time, s (`t_end`, or the event time).
    pub t_s: f64,
    /// Final state.
    pub x: [f64; N],
    /// Index of the event function that stopped the integration, if one did.
    pub event: Option<usize>,
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Every accepted step, for dense output (empty unless requested).
    pub dense: Vec<DenseStep<N>>,
}

impl<const N: usize> DpSolution<N> {
    /// The dense-output state at `t_s` (clamped to the integrated range); `None` without dense
    /// output.
    pub fn at(&self, t_s: f64) -> Option<[f64; N]> {
        let i = self.dense.partition_point(|d| d.t0_s + d.h_s < t_s);
        self.dense
            .get(i.min(self.dense.len().saturating_sub(1)))
            .map(|d| d.eval(t_s))
    }
}

/// An event function g(t, x): the integration stops the first time g changes sign, located to
/// 1e-12 (1 + |t|) s on the dense output (e.g. g = 20° − |roll|).
pub type EventFn<'a, const N: usize> = &'a (dyn Fn(f64, &[f64; N]) -> f64 + Sync);

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights minus fourth-order weights: the error estimate.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

impl DormandPrince {
    /// Integrates from (`t0_s`, `x0`) to `t_end_s`, stopping early at the first sign change of
    /// any of `events`; `keep_dense` stores every step for [`DpSolution::at`].
    ///
    /// # Errors
    /// [`IntegrateError::OutOfRange`] for bad tolerances or `t_end_s <= t0_s`,
    /// [`IntegrateError::NonFiniteState`], [`IntegrateError::StepSizeUnderflow`],
    /// [`IntegrateError::TooManySteps`].
    pub fn solve<S: OdeSystem<N> + ?Sized, const N: usize>(
        &self,
        system: &S,
        t0_s: f64,
        x0: [f64; N],
        t_end_s: f64,
        events: &[EventFn<'_, N>],
        keep_dense: bool,
    ) -> Result<DpSolution<N>, IntegrateError> {
        let max_step = self.check(t0_s, t_end_s)?;
        let (mut t, mut x) = (t0_s, x0);
        let mut f = system.rhs(t, &x);
        let mut h = (0.01 * (t_end_s - t0_s)).min(max_step);
        let mut g: Vec<f64> = events.iter().map(|e| e(t, &x)).collect();
        let mut solution = DpSolution {
            t_s: t,
            x,
            event: None,
            accepted: 0,
            rejected: 0,
            dense: Vec::new(),
        };
        let mut steps = 0;
        while t < t_end_s {
            steps += 1;
            if steps > self.max_steps {
                return Err(IntegrateError::TooManySteps {
                    max_steps: self.max_steps,
                    t_s: t,
                });
            }
            h = h.min(t_end_s - t);
            if h <= 1e-14 * t.abs().max(1.0) {
                return Err(IntegrateError::StepSizeUnderflow { t_s: t, step_s: h });
            }
            let (step, factor) = match self.trial(system, t, &x, f, h)? {
                Trial::Rejected(next_h) => {
                    h = next_h;
                    solution.rejected += 1;
                    continue;
                }
                Trial::Accepted(step, factor) => (step, factor),
            };
            let (x_new, f_new) = (step.x1, step.f1);
            solution.accepted += 1;
            // Events: a sign change over the step is located on the dense output.
            let g_new: Vec<f64> = events.iter().map(|e| e(t + h, &x_new)).collect();
            let first = first_event(events, &g, &g_new, &step);
            if keep_dense {
                solution.dense.push(step);
            }
            if let Some((i, te)) = first {
                solution.t_s = te;
                solution.x = step.eval(te);
                solution.event = Some(i);
                return Ok(solution);
            }
            t += h;
            x = x_new;
            f = f_new;
            g = g_new;
            h = (h * factor).min(max_step);
        }
        solution.t_s = t;
        solution.x = x;
        Ok(solution)
    }

    /// One attempted step of size `h` (s) from (`t`, `x`) with slope `f`: rejected with the
    /// step to retry, or accepted with its dense step and the factor for the next step size.
    fn trial<S: OdeSystem<N> + ?Sized, const N: usize>(
        &self,
        system: &S,
        t: f64,
        x: &[f64; N],
        f: [f64; N],
        h: f64,
    ) -> Result<Trial<N>, IntegrateError> {
        let (k, x_new) = stages(system, t, x, f, h);
        let err = self.error_norm(h, &k, x, &x_new);
        if !err.is_finite() || !all_finite(&x_new) {
            if !all_finite(x) {
                return Err(IntegrateError::NonFiniteState { t_s: t });
            }
            return Ok(Trial::Rejected(h * 0.2));
        }
        let factor = if err == 0.0 {
            5.0
        } else {
            (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
        };
        if err > 1.0 {
            return Ok(Trial::Rejected(h * factor.min(1.0)));
        }
        let step = DenseStep {
            t0_s: t,
            h_s: h,
            x0: *x,
            x1: x_new,
            f0: f,
            f1: k[6],
        };
        Ok(Trial::Accepted(step, factor))
    }

    /// Checks the tolerances and that `t_end_s` > `t0_s` (s, both finite); returns the largest
    /// step, s (infinite when `max_step_s` is NaN).
    fn check(&self, t0_s: f64, t_end_s: f64) -> Result<f64, IntegrateError> {
        positive("rel_tol", self.rel_tol)?;
        positive("abs_tol", self.abs_tol)?;
        if !(t_end_s > t0_s && t_end_s.is_finite() && t0_s.is_finite()) {
            return Err(IntegrateError::OutOfRange {
                name: "t_end_s",
                value: t_end_s,
                allowed: "finite and > t0_s",
            });
        }
        Ok(if self.max_step_s.is_nan() {
            f64::INFINITY
        } else {
            self.max_step_s
        })
    }

    /// The RMS over components of the step's error estimate scaled by
    /// abs_tol + rel_tol max(|x|, |x_new|) (dimensionless; ≤ 1 accepts the step).
    fn error_norm<const N: usize>(
        &self,
        h: f64,
        k: &[[f64; N]; 7],
        x: &[f64; N],
        x_new: &[f64; N],
    ) -> f64 {
        let err = (0..N)
            .map(|i| {
                let e = h * (0..7).map(|j| E[j] * k[j][i]).sum::<f64>();
                let scale = self.abs_tol + self.rel_tol * x[i].abs().max(x_new[i].abs());
                (e / scale).powi(2)
            })
            .sum::<f64>()
            / N.max(1) as f64;
        err.sqrt()
    }
}

/// What became of one attempted step.
enum Trial<const N: usize> {
    /// Rejected: retry with this step, s.
    Rejected(f64),
    /// Accepted: the step and the factor for the next step size.
    Accepted(DenseStep<N>, f64),
}

/// The seven stage slopes of one step of size `h` (s) from (`t`, `x`) with slope `f` there,
/// and the fifth-order solution at t + h.
fn stages<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &S,
    t: f64,
    x: &[f64; N],
    f: [f64; N],
    h: f64,
) -> ([[f64; N]; 7], [f64; N]) {
    let mut k = [[0.0; N]; 7];
    k[0] = f;
    for s in 1..7 {
        let xs: [f64; N] =
            std::array::from_fn(|i| x[i] + h * (0..s).map(|j| A[s][j] * k[j][i]).sum::<f64>());
        k[s] = system.rhs(t + C[s] * h, &xs);
    }
    let x_new: [f64; N] =
        std::array::from_fn(|i| x[i] + h * (0..6).map(|j| A[6][j] * k[j][i]).sum::<f64>());
    (k, x_new)
}

/// The earliest sign change of any event over `step` (event values `g` at its start and
/// `g_new` at its end): the event's index and its time, s.
fn first_event<const N: usize>(
    events: &[EventFn<'_, N>],
    g: &[f64],
    g_new: &[f64],
    step: &DenseStep<N>,
) -> Option<(usize, f64)> {
    let (t, h) = (step.t0_s, step.h_s);
    let mut first: Option<(usize, f64)> = None;
    for (i, e) in events.iter().enumerate() {
        if g[i] == 0.0 || g[i].signum() == g_new[i].signum() && g_new[i] != 0.0 {
            continue;
        }
        let te = locate(|s| e(s, &step.eval(s)), t, t + h, g[i]);
        if first.is_none_or(|(_, tf)| te < tf) {
            first = Some((i, te));
        }
    }
    first
}

/// The first root of `g` in (a, b] given g(a) = `ga`, by the Illinois method.
fn locate(g: impl Fn(f64) -> f64, mut a: f64, mut b: f64, mut ga: f64) -> f64 {
    let mut gb = g(b);
    let tol = 1e-12 * (1.0 + b.abs());
    let mut side = 0;
    for _ in 0..200 {
        if (b - a).abs() <= tol || gb == 0.0 {
            break;
        }
        let c = (a * gb - b * ga) / (gb - ga);
        let c = if c > a && c < b { c } else { 0.5 * (a + b) };
        let gc = g(c);
        if gc.signum() == gb.signum() {
            b = c;
            gb = gc;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            ga = gc;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn meets_its_tolerance_on_a_harmonic_oscillator() {
        let sys = |_t: f64, x: &[f64; 2]| [x[1], -x[0]];
        let dp = DormandPrince {
            rel_tol: 1e-10,
            abs_tol: 1e-12,
            ..Default::default()
        };
        let sol = dp.solve(&sys, 0.0, [1.0, 0.0], 20.0, &[], true).unwrap();
        assert!((sol.x[0] - 20f64.cos()).abs() < 1e-8);
        // Dense output between steps, third order.
        let mid = sol.at(10.3).unwrap();
        assert!((mid[0] - 10.3f64.cos()).abs() < 1e-5);
    }

    #[test]
    fn locates_an_event() {
        // x = cos t crosses 0.5 first at t = π/3.
        let sys = |_t: f64, x: &[f64; 2]| [x[1], -x[0]];
        let g = |_t: f64, x: &[f64; 2]| x[0] - 0.5;
        let sol = DormandPrince::default()
            .solve(&sys, 0.0, [1.0, 0.0], 10.0, &[&g], false)
            .unwrap();
        assert_eq!(sol.event, Some(0));
        assert!(
            (sol.t_s - std::f64::consts::FRAC_PI_3).abs() < 1e-6,
            "{}",
            sol.t_s
        );
    }

    #[test]
    fn blow_up_is_an_error_not_nan() {
        let sys = |_t: f64, x: &[f64; 1]| [x[0] * x[0]];
        let r = DormandPrince::default().solve(&sys, 0.0, [1.0], 2.0, &[], false);
        assert!(r.is_err());
    }
}
