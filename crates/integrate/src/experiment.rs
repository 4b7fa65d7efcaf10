//! One experiment runner: a model stepped path by path on a time grid, with what is measured
//! plugged in as observers.
//!
//! An experiment is a model ([`PathStep`]: an ODE by RK4, [`Rk4Path`], whose excitation —
//! none, a regular wave, a synthesised record — lives in the system; or an Itô SDE by its
//! scheme with each path's own normals, [`SdePath`]), a start, a [`TimeGrid`] and an
//! [`Observer`]. [`run_path`] owns the one stepping loop. Observers are a trait and tuples of
//! observers are observers, so each experiment is monomorphised and a new statistic needs no
//! new loop. [`Ensemble`](crate::Ensemble) runs the paths in parallel and returns them in
//! index order: bit-identical for any thread count and any sharding, since path `index`
//! depends on (seed, index) only.

use crate::{IntegrateError, OdeSystem, PathRng, SdeStepper, SdeSystem, Ziggurat, rk4_step};

/// What measures a path: shown the start, then each observed state.
pub trait Observer<const N: usize> {
    /// Sees the start state (t = 0 s) before any step; by default nothing is taken from it
    /// (statistics are over the observations after the start).
    #[inline(always)]
    fn start(&mut self, _x0: &[f64; N]) {}

    /// Sees the state `x` at observation step `step` (time `t_s`, s); returns `false` to stop
    /// the path there.
    fn observe(&mut self, step: usize, t_s: f64, x: &[f64; N]) -> bool;
}

macro_rules! tuple_observer {
    ($($name:ident . $i:tt),+) => {
        /// Each member in order; the first that stops the path stops it, and the members
        /// after it do not see that state (put a guard such as [`BlowUp`](crate::BlowUp)
        /// first).
        impl<const N: usize, $($name: Observer<N>),+> Observer<N> for ($($name,)+) {
            #[inline(always)]
            fn start(&mut self, x0: &[f64; N]) {
                $(self.$i.start(x0);)+
            }

            #[inline(always)]
            fn observe(&mut self, step: usize, t_s: f64, x: &[f64; N]) -> bool {
                $(self.$i.observe(step, t_s, x))&&+
            }
        }
    };
}

tuple_observer!(A.0);
tuple_observer!(A.0, B.1);
tuple_observer!(A.0, B.1, C.2);
tuple_observer!(A.0, B.1, C.2, D.3);
tuple_observer!(A.0, B.1, C.2, D.3, E.4);
tuple_observer!(A.0, B.1, C.2, D.3, E.4, F.5);

/// One step of a path's model.
pub trait PathStep<const N: usize> {
    /// The state one step after `x` at time `t_s` (s).
    fn step(&mut self, t_s: f64, x: &[f64; N]) -> [f64; N];
}

/// An ODE stepped by classical RK4 at a fixed step.
#[derive(Debug, Clone, Copy)]
pub struct Rk4Path<'a, S: ?Sized> {
    system: &'a S,
    dt_s: f64,
}

impl<'a, S: ?Sized> Rk4Path<'a, S> {
    /// `system` by RK4 with step `dt_s`.
    ///
    /// # Errors
    /// [`IntegrateError::OutOfRange`] unless `dt_s` is finite and > 0.
    pub fn new(system: &'a S, dt_s: f64) -> Result<Self, IntegrateError> {
        Ok(Self {
            system,
            dt_s: pararoll_numeric::positive("dt_s", dt_s)?,
        })
    }
}

impl<S: OdeSystem<N> + ?Sized, const N: usize> PathStep<N> for Rk4Path<'_, S> {
    #[inline(always)]
    fn step(&mut self, t_s: f64, x: &[f64; N]) -> [f64; N] {
        rk4_step(self.system, t_s, x, self.dt_s)
    }
}

/// An Itô SDE driven by one Wiener process, stepped by `stepper`'s scheme with path
/// `index`'s own standard normals ([`PathRng::new`]`(seed, index)`, [`Ziggurat`]): the
/// same streams as the lockstep ensembles, so a path is the same stepped here or in lanes.
#[derive(Debug, Clone)]
pub struct SdePath<'a, S: ?Sized> {
    system: &'a S,
    stepper: SdeStepper,
    rng: PathRng,
    normal: Ziggurat,
}

impl<'a, S: ?Sized> SdePath<'a, S> {
    /// Path `index` of the ensemble seeded `seed`.
    pub fn new(system: &'a S, stepper: SdeStepper, seed: u64, index: u64) -> Self {
        Self {
            system,
            stepper,
            rng: PathRng::new(seed, index),
            normal: Ziggurat::new(),
        }
    }
}

impl<S: SdeSystem<N, 1> + ?Sized, const N: usize> PathStep<N> for SdePath<'_, S> {
    #[inline(always)]
    fn step(&mut self, t_s: f64, x: &[f64; N]) -> [f64; N] {
        let z = [self.normal.sample(&mut self.rng)];
        self.stepper.step_with_normals(self.system, t_s, x, &z)
    }
}

/// The whole steps of `dt_s` in `duration_s`: ⌊duration_s / dt_s⌋ (the one definition the
/// runner and the lockstep ensembles share; 0 for a non-finite or negative ratio).
pub fn whole_steps(duration_s: f64, dt_s: f64) -> usize {
    (duration_s / dt_s) as usize
}

/// The most steps a [`TimeGrid`] may have (a path of 1e12 steps takes hours of one core).
pub const MAX_GRID_STEPS: f64 = 1e12;

/// The time grid of an experiment: `steps` steps of `dt_s` from t = 0, the state observed
/// after every `observe_every`-th step (t = k · `observe_every` · `dt_s`, k ≥ 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeGrid {
    dt_s: f64,
    steps: usize,
    observe_every: usize,
}

impl TimeGrid {
    /// The grid of the [`whole_steps`] of `dt_s` in `duration_s`, observed every
    /// `observe_every` steps.
    ///
    /// # Errors
    /// [`IntegrateError::OutOfRange`] naming `dt_s` (finite, > 0, at most `duration_s`),
    /// `duration_s` (finite, > 0), `observe_every` (≥ 1) or the step count (at most
    /// [`MAX_GRID_STEPS`]).
    pub fn new(duration_s: f64, dt_s: f64, observe_every: usize) -> Result<Self, IntegrateError> {
        let duration_s = pararoll_numeric::positive("duration_s", duration_s)?;
        let dt_s = pararoll_numeric::positive("dt_s", dt_s)?;
        pararoll_numeric::in_range("dt_s", dt_s, ..=duration_s, "(0, duration_s] s")?;
        pararoll_numeric::in_range(
            "duration_s / dt_s",
            duration_s / dt_s,
            ..=MAX_GRID_STEPS,
            "at most 1e12 steps",
        )?;
        Self::from_steps(whole_steps(duration_s, dt_s), dt_s, observe_every)
    }

    /// The grid of `steps` steps of `dt_s`, observed every `observe_every` steps.
    ///
    /// # Errors
    /// [`IntegrateError::OutOfRange`] naming `dt_s` (finite, > 0), `observe_every` (≥ 1) or
    /// `steps` (at most [`MAX_GRID_STEPS`]).
    pub fn from_steps(
        steps: usize,
        dt_s: f64,
        observe_every: usize,
    ) -> Result<Self, IntegrateError> {
        let dt_s = pararoll_numeric::positive("dt_s", dt_s)?;
        pararoll_numeric::count_at_least("observe_every", observe_every, 1, "at least 1 step")?;
        pararoll_numeric::in_range(
            "steps",
            steps as f64,
            ..=MAX_GRID_STEPS,
            "at most 1e12 steps",
        )?;
        Ok(Self {
            dt_s,
            steps,
            observe_every,
        })
    }

    /// The step, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// The number of steps.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The observation interval, steps.
    pub fn observe_every(&self) -> usize {
        self.observe_every
    }
}

/// How a path ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathEnd {
    /// Every step of the grid was taken.
    Completed,
    /// An observer stopped the path at this observation.
    Stopped {
        /// The step.
        step: usize,
        /// Its time, s.
        t_s: f64,
    },
}

/// Runs one path of `model` from `x0` on `grid`: `observer.start(x0)`, then after every
/// `observe_every`-th step `observer.observe(step, t, x)` until the grid ends or an observer
/// stops the path. Step i goes from t = (i − 1) dt to i dt. The only stepping loop of the
/// experiments.
pub fn run_path<const N: usize, P, O>(
    model: &mut P,
    x0: [f64; N],
    grid: &TimeGrid,
    observer: &mut O,
) -> PathEnd
where
    P: PathStep<N> + ?Sized,
    O: Observer<N> + ?Sized,
{
    observer.start(&x0);
    let mut x = x0;
    for i in 1..=grid.steps {
        x = model.step((i - 1) as f64 * grid.dt_s, &x);
        if i % grid.observe_every == 0 {
            let t_s = i as f64 * grid.dt_s;
            if !observer.observe(i, t_s, &x) {
                return PathEnd::Stopped { step: i, t_s };
            }
        }
    }
    PathEnd::Completed
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{
        BlowUp, FirstPassage, LargestAbs, RawPowers, Rows, SdeScheme, SignalMoments, StateMoments,
    };
    use proptest::prelude::*;

    /// x'' = −x.
    fn oscillator(_t: f64, x: &[f64; 2]) -> [f64; 2] {
        [x[1], -x[0]]
    }

    /// dX = −X dt + 0.5 dW.
    struct Ou;

    impl SdeSystem<1, 1> for Ou {
        fn drift(&self, _t: f64, x: &[f64; 1]) -> [f64; 1] {
            [-x[0]]
        }

        fn diffusion_times(&self, _t: f64, _x: &[f64; 1], dw: &[f64; 1]) -> [f64; 1] {
            [0.5 * dw[0]]
        }

        fn additive(&self) -> bool {
            true
        }
    }

    #[test]
    fn an_ode_path_is_the_plain_rk4_loop_bit_for_bit() {
        let h = 0.01;
        let grid = TimeGrid::new(10.0, h, 1).unwrap();
        let mut rows = Rows::new();
        let end = run_path(
            &mut Rk4Path::new(&oscillator, h).unwrap(),
            [1.0, 0.0],
            &grid,
            &mut rows,
        );
        assert_eq!(end, PathEnd::Completed);
        let mut x = [1.0, 0.0];
        for (i, (t, row)) in rows.rows().iter().enumerate().skip(1) {
            x = rk4_step(&oscillator, (i - 1) as f64 * h, &x, h);
            assert_eq!(*t, i as f64 * h);
            assert_eq!(row.map(f64::to_bits), x.map(f64::to_bits));
        }
        assert_eq!(rows.rows().len(), 1001);
    }

    #[test]
    fn an_sde_path_draws_the_paths_own_normals() {
        let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, 0.01).unwrap();
        let grid = TimeGrid::new(5.0, 0.01, 1).unwrap();
        let mut rows = Rows::new();
        run_path(
            &mut SdePath::new(&Ou, stepper, 7, 3),
            [0.2],
            &grid,
            &mut rows,
        );
        let (mut rng, normal) = (PathRng::new(7, 3), Ziggurat::new());
        let mut x = [0.2];
        for (i, (_, row)) in rows.rows().iter().enumerate().skip(1) {
            let z = [normal.sample(&mut rng)];
            x = stepper.step_with_normals(&Ou, (i - 1) as f64 * 0.01, &x, &z);
            assert_eq!(row[0].to_bits(), x[0].to_bits());
        }
    }

    #[test]
    fn the_guard_first_stops_the_others_and_first_passage_can_stop() {
        // x' = 1 from 0: x = t, beyond 2.55 at t = 2.6.
        let ramp = |_t: f64, _x: &[f64; 1]| [1.0];
        let grid = TimeGrid::new(10.0, 0.1, 1).unwrap();
        let mut obs = (BlowUp::beyond(0, 2.55), LargestAbs::new(0));
        let end = run_path(
            &mut Rk4Path::new(&ramp, 0.1).unwrap(),
            [0.0],
            &grid,
            &mut obs,
        );
        assert!(matches!(end, PathEnd::Stopped { step: 26, .. }), "{end:?}");
        assert!((obs.0.at_s().unwrap() - 2.6).abs() < 1e-12);
        // The largest value never saw the state beyond the limit.
        assert!(obs.1.value() < 2.55);
        let mut passage = FirstPassage::stopping(0, 1.05);
        let end = run_path(
            &mut Rk4Path::new(&ramp, 0.1).unwrap(),
            [0.0],
            &grid,
            &mut passage,
        );
        assert!(matches!(end, PathEnd::Stopped { step: 11, .. }), "{end:?}");
        assert!((passage.at_s().unwrap() - 1.1).abs() < 1e-12);
    }

    #[test]
    fn power_sums_and_signal_moments_see_the_observations() {
        let grid = TimeGrid::new(3.0, 0.5, 2).unwrap();
        let mut obs = (
            RawPowers::<3>::new(0),
            SignalMoments::new(|t: f64| 10.0 * t),
            Rows::new(),
        );
        run_path(
            &mut Rk4Path::new(&oscillator, 0.5).unwrap(),
            [1.0, 0.0],
            &grid,
            &mut obs,
        );
        let xs: Vec<f64> = obs.2.rows()[1..].iter().map(|r| r.1[0]).collect();
        assert_eq!(xs.len(), 3);
        let sums = obs.0.sums();
        assert_eq!(sums[0], 3.0);
        assert_eq!(sums[1], xs[0] + xs[1] + xs[2]);
        assert_eq!(sums[2], xs[0] * xs[0] + xs[1] * xs[1] + xs[2] * xs[2]);
        // Observations at t = 1, 2, 3 s: the signal 10, 20, 30.
        assert_eq!(obs.1.moments().mean(), 20.0);
    }

    #[test]
    fn bad_grids_are_refused_naming_the_parameter() {
        let name = |r: Result<TimeGrid, IntegrateError>| match r {
            Err(IntegrateError::OutOfRange { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(name(TimeGrid::new(1.0, 0.0, 1)), "dt_s");
        assert_eq!(name(TimeGrid::new(1.0, 2.0, 1)), "dt_s");
        assert_eq!(name(TimeGrid::new(f64::NAN, 0.1, 1)), "duration_s");
        assert_eq!(name(TimeGrid::new(1.0, 0.1, 0)), "observe_every");
        assert_eq!(name(TimeGrid::new(1e9, 1e-6, 1)), "duration_s / dt_s");
        // Whole steps, as the lockstep ensembles count them: 0.3 / 0.1 is 2.999… → 2.
        assert_eq!(TimeGrid::new(0.3, 0.1, 1).unwrap().steps(), 2);
        assert_eq!(TimeGrid::from_steps(3, 0.1, 1).unwrap().steps(), 3);
    }

    proptest! {
        /// Observations fall at k · every steps, k ≥ 1, and the moments are those of the
        /// observed states (the naive reference: the rows after the start).
        #[test]
        fn observations_are_every_kth_step(steps in 1usize..400, every in 1usize..30) {
            let grid = TimeGrid::from_steps(steps, 0.05, every).unwrap();
            let mut obs = (Rows::new(), StateMoments::new(0));
            let end = run_path(&mut Rk4Path::new(&oscillator, 0.05).unwrap(), [1.0, 0.0], &grid, &mut obs);
            prop_assert_eq!(end, PathEnd::Completed);
            let rows = obs.0.rows();
            prop_assert_eq!(rows.len(), 1 + grid.steps() / every);
            for (k, (t, _)) in rows.iter().enumerate() {
                prop_assert_eq!(*t, (k * every) as f64 * 0.05);
            }
            let mut naive = crate::RunningMoments::new();
            for (_, x) in &rows[1..] {
                naive.push(x[0]);
            }
            prop_assert_eq!(naive.count(), obs.1.moments().count());
            prop_assert_eq!(naive.mean().to_bits(), obs.1.moments().mean().to_bits());
        }
    }
}
