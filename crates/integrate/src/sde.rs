//! Itô SDEs dX = a(t, X) dt + b(t, X) dW on fixed-size states.

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

/// An Itô SDE with `N` states driven by `M` independent standard Wiener processes.
pub trait SdeSystem<const N: usize, const M: usize>: Sync {
    /// Drift a(t, x).
    fn drift(&self, t: f64, x: &[f64; N]) -> [f64; N];

    /// b(t, x)·dW for the increments `dw` (√dt scaled): the diffusion applied to the noise.
    /// Writing the product (rather than returning the N×M matrix) lets sparse systems such as
    /// p2 eq 20, whose only noise enters one state, cost one multiply.
    fn diffusion_times(&self, t: f64, x: &[f64; N], dw: &[f64; M]) -> [f64; N];

    /// True when b does not depend on x (additive noise); enables [`SdeScheme::AdditiveHeun`].
    fn additive(&self) -> bool;
}

/// The time-stepping scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum SdeScheme {
    /// X ← X + a dt + b ΔW. Strong order ½ (1 for additive noise), weak order 1.
    EulerMaruyama,
    /// For additive noise: predictor X̃ = X + a(X) dt + b ΔW, corrector
    /// X ← X + ½(a(X) + a(X̃)) dt + b ΔW. Strong order 1, weak order 2; twice the drift
    /// evaluations of Euler–Maruyama, which pays when the drift is cheap relative to the
    /// step-size reduction it allows. Falls back to Euler–Maruyama for multiplicative noise.
    AdditiveHeun,
}

/// A scheme with a fixed step dt (s), its √dt computed once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SdeStepper {
    scheme: SdeScheme,
    dt: f64,
    sqrt_dt: f64,
}

impl SdeStepper {
    /// `scheme` with step `dt_s`.
    ///
    /// # Errors
    /// [`crate::IntegrateError::OutOfRange`] unless `dt_s` is finite and > 0.
    pub fn new(scheme: SdeScheme, dt_s: f64) -> Result<Self, crate::IntegrateError> {
        let dt = pararoll_numeric::positive("dt_s", dt_s)?;
        Ok(Self {
            scheme,
            dt,
            sqrt_dt: dt.sqrt(),
        })
    }

    /// The step, s.
    pub fn dt_s(&self) -> f64 {
        self.dt
    }

    /// One step from (t, x), drawing the M increments from `rng`.
    #[inline(always)]
    pub fn step<S, R, const N: usize, const M: usize>(
        &self,
        system: &S,
        t: f64,
        x: &[f64; N],
        rng: &mut R,
    ) -> [f64; N]
    where
        S: SdeSystem<N, M> + ?Sized,
        R: Rng + ?Sized,
    {
        step_with(system, self.scheme, t, x, self.dt, self.sqrt_dt, rng)
    }

    /// One step from (t, x) with the M standard normal draws `z` already made (the
    /// increments are ΔW = √dt · z): the same arithmetic as [`SdeStepper::step`], for
    /// callers that draw their normals themselves (e.g. with [`crate::Ziggurat`]).
    #[inline(always)]
    pub fn step_with_normals<S, const N: usize, const M: usize>(
        &self,
        system: &S,
        t: f64,
        x: &[f64; N],
        z: &[f64; M],
    ) -> [f64; N]
    where
        S: SdeSystem<N, M> + ?Sized,
    {
        let dw: [f64; M] = std::array::from_fn(|j| self.sqrt_dt * z[j]);
        step_increments(system, self.scheme, t, x, self.dt, &dw)
    }
}

/// One step of `scheme` of size `dt` from (t, x), drawing the M increments from `rng`
/// (computes √dt each call; [`SdeStepper`] does not).
#[inline]
pub fn sde_step<S, R, const N: usize, const M: usize>(
    system: &S,
    scheme: SdeScheme,
    t: f64,
    x: &[f64; N],
    dt: f64,
    rng: &mut R,
) -> [f64; N]
where
    S: SdeSystem<N, M> + ?Sized,
    R: Rng + ?Sized,
{
    step_with(system, scheme, t, x, dt, dt.sqrt(), rng)
}

#[inline(always)]
fn step_with<S, R, const N: usize, const M: usize>(
    system: &S,
    scheme: SdeScheme,
    t: f64,
    x: &[f64; N],
    dt: f64,
    sq: f64,
    rng: &mut R,
) -> [f64; N]
where
    S: SdeSystem<N, M> + ?Sized,
    R: Rng + ?Sized,
{
    let dw: [f64; M] = std::array::from_fn(|_| {
        let z: f64 = StandardNormal.sample(rng);
        sq * z
    });
    step_increments(system, scheme, t, x, dt, &dw)
}

#[inline(always)]
fn step_increments<S, const N: usize, const M: usize>(
    system: &S,
    scheme: SdeScheme,
    t: f64,
    x: &[f64; N],
    dt: f64,
    dw: &[f64; M],
) -> [f64; N]
where
    S: SdeSystem<N, M> + ?Sized,
{
    let a = system.drift(t, x);
    let noise = system.diffusion_times(t, x, dw);
    match scheme {
        SdeScheme::AdditiveHeun if system.additive() => {
            let predictor: [f64; N] = std::array::from_fn(|i| x[i] + a[i] * dt + noise[i]);
            let a2 = system.drift(t + dt, &predictor);
            std::array::from_fn(|i| x[i] + 0.5 * (a[i] + a2[i]) * dt + noise[i])
        }
        _ => std::array::from_fn(|i| x[i] + a[i] * dt + noise[i]),
    }
}
