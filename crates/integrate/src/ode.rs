//! Ordinary differential equations ẋ = f(t, x) on fixed-size states.

/// An ODE system ẋ = f(t, x) with a state of `N` components (units are the model's; t in s).
///
/// The state is a stack array, so steppers allocate nothing per step. Any
/// `Fn(f64, &[f64; N]) -> [f64; N] + Sync` is a system.
pub trait OdeSystem<const N: usize>: Sync {
    /// The right-hand side f(t, x).
    fn rhs(&self, t: f64, x: &[f64; N]) -> [f64; N];
}

impl<F, const N: usize> OdeSystem<N> for F
where
    F: Fn(f64, &[f64; N]) -> [f64; N] + Sync,
{
    fn rhs(&self, t: f64, x: &[f64; N]) -> [f64; N] {
        self(t, x)
    }
}

/// x + h·k, component-wise.
#[inline]
pub(crate) fn axpy<const N: usize>(x: &[f64; N], h: f64, k: &[f64; N]) -> [f64; N] {
    std::array::from_fn(|i| x[i] + h * k[i])
}

/// True when every component is finite.
#[inline]
pub(crate) fn all_finite<const N: usize>(x: &[f64; N]) -> bool {
    x.iter().all(|v| v.is_finite())
}
