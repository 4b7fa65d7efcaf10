//! The classical fourth-order Runge–Kutta method with a fixed step.

use std::ops::ControlFlow;

use crate::ode::{all_finite, axpy};
use crate::{IntegrateError, OdeSystem};
use pararoll_numeric::positive;

/// One RK4 step of size `h` from (t, x). Global error O(h⁴).
#[inline]
pub fn rk4_step<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &S,
    t: f64,
    x: &[f64; N],
    h: f64,
) -> [f64; N] {
    let k1 = system.rhs(t, x);
    let k2 = system.rhs(t + 0.5 * h, &axpy(x, 0.5 * h, &k1));
    let k3 = system.rhs(t + 0.5 * h, &axpy(x, 0.5 * h, &k2));
    let k4 = system.rhs(t + h, &axpy(x, h, &k3));
    std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// Integrates `steps` RK4 steps of `h_s` from (`t0_s`, `x0`), calling `observe(t, x)` after
/// each step; `observe` may stop early with `ControlFlow::Break`. Returns the last (t, x).
///
/// # Errors
/// [`IntegrateError::OutOfRange`] for a step that is not finite and > 0,
/// [`IntegrateError::NonFiniteState`] when the state blows up (the time is reported).
pub fn rk4_integrate<S, const N: usize>(
    system: &S,
    t0_s: f64,
    x0: [f64; N],
    h_s: f64,
    steps: usize,
    mut observe: impl FnMut(f64, &[f64; N]) -> ControlFlow<()>,
) -> Result<(f64, [f64; N]), IntegrateError>
where
    S: OdeSystem<N> + ?Sized,
{
    let h = positive("h_s", h_s)?;
    let mut x = x0;
    let mut t = t0_s;
    for i in 1..=steps {
        x = rk4_step(system, t, &x, h);
        t = t0_s + i as f64 * h;
        if !all_finite(&x) {
            return Err(IntegrateError::NonFiniteState { t_s: t });
        }
        if observe(t, &x).is_break() {
            break;
        }
    }
    Ok((t, x))
}

/// Scratch vectors of [`rk4_step_dyn`], sized once for a system of `n` states.
#[derive(Debug, Clone, PartialEq)]
pub struct Rk4Scratch {
    k: [Vec<f64>; 4],
    tmp: Vec<f64>,
}

impl Rk4Scratch {
    /// Buffers for `n` states.
    pub fn new(n: usize) -> Self {
        Self {
            k: std::array::from_fn(|_| vec![0.0; n]),
            tmp: vec![0.0; n],
        }
    }
}

/// One RK4 step of size `h` for a state whose size is known only at run time (e.g. the moment
/// equations of a closure), in place: `rhs(t, x, out)` writes f(t, x) into `out`. No
/// allocation per step.
pub fn rk4_step_dyn(
    mut rhs: impl FnMut(f64, &[f64], &mut [f64]),
    t: f64,
    x: &mut [f64],
    h: f64,
    scratch: &mut Rk4Scratch,
) {
    let n = x.len();
    let [k1, k2, k3, k4] = &mut scratch.k;
    let tmp = &mut scratch.tmp;
    rhs(t, x, k1);
    for i in 0..n {
        tmp[i] = x[i] + 0.5 * h * k1[i];
    }
    rhs(t + 0.5 * h, tmp, k2);
    for i in 0..n {
        tmp[i] = x[i] + 0.5 * h * k2[i];
    }
    rhs(t + 0.5 * h, tmp, k3);
    for i in 0..n {
        tmp[i] = x[i] + h * k3[i];
    }
    rhs(t + h, tmp, k4);
    for i in 0..n {
        x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}
