//! The classical fourth-order Runge–Kutta method with a fixed step.

use std::ops::ControlFlow;

use crate::error::check_step;
use crate::ode::{all_finite, axpy};
use crate::{IntegrateError, OdeSystem};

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
    let h = check_step("h_s", h_s)?;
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
