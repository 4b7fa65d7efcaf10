//! The observers of the experiment runner ([`run_path`](crate::run_path)): each measures one
//! thing of a path, and a tuple of them measures all of them in one pass.

use crate::{IntegrateError, Observer, RunningMoments, StreamingHistogram};

/// The guard that stops a path whose state left the finite range, or whose state `index`
/// left [−limit, limit] (a capsized ship: |φ| > π). The one definition of a blown-up path.
#[derive(Debug, Clone, PartialEq)]
pub struct BlowUp {
    limit: Option<(usize, f64)>,
    at_s: Option<f64>,
}

impl BlowUp {
    /// Stops at the first non-finite state.
    pub fn non_finite() -> Self {
        Self {
            limit: None,
            at_s: None,
        }
    }

    /// Stops at the first non-finite state or where |x\[index\]| > `limit`.
    pub fn beyond(index: usize, limit: f64) -> Self {
        Self {
            limit: Some((index, limit)),
            at_s: None,
        }
    }

    /// When the path blew up, s (`None` if it did not).
    pub fn at_s(&self) -> Option<f64> {
        self.at_s
    }
}

impl<const N: usize> Observer<N> for BlowUp {
    #[inline(always)]
    fn observe(&mut self, _step: usize, t_s: f64, x: &[f64; N]) -> bool {
        let out = match self.limit {
            Some((i, limit)) => !(x.get(i).is_some_and(|v| v.abs() <= limit)),
            None => false,
        };
        if out || x.iter().any(|v| !v.is_finite()) {
            self.at_s = Some(t_s);
            return false;
        }
        true
    }
}

/// Mean, variance, skewness and kurtosis of state `index` over the observations.
#[derive(Debug, Clone)]
pub struct StateMoments {
    index: usize,
    moments: RunningMoments,
}

impl StateMoments {
    /// The moments of state `index`.
    pub fn new(index: usize) -> Self {
        Self {
            index,
            moments: RunningMoments::new(),
        }
    }

    /// The moments so far.
    pub fn moments(&self) -> &RunningMoments {
        &self.moments
    }
}

impl<const N: usize> Observer<N> for StateMoments {
    #[inline(always)]
    fn observe(&mut self, _step: usize, _t_s: f64, x: &[f64; N]) -> bool {
        self.moments.push(x[self.index]);
        true
    }
}

/// The sums Σ x\[index\]^k over the observations, k = 0 … K − 1 (the raw moments are
/// sums\[k\] / sums\[0\]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RawPowers<const K: usize> {
    index: usize,
    sums: [f64; K],
}

impl<const K: usize> RawPowers<K> {
    /// The power sums of state `index`.
    pub fn new(index: usize) -> Self {
        Self {
            index,
            sums: [0.0; K],
        }
    }

    /// Σ xᵏ, k = 0 … K − 1 (Σ x⁰ is the number of observations).
    pub fn sums(&self) -> [f64; K] {
        self.sums
    }
}

impl<const N: usize, const K: usize> Observer<N> for RawPowers<K> {
    #[inline(always)]
    fn observe(&mut self, _step: usize, _t_s: f64, x: &[f64; N]) -> bool {
        let x = x[self.index];
        let mut v = 1.0;
        for s in self.sums.iter_mut() {
            *s += v;
            v *= x;
        }
        true
    }
}

/// The moments of a signal f(t) at the observation times: e.g. the excitation of a driven
/// model, which is not one of its states.
#[derive(Debug, Clone)]
pub struct SignalMoments<F> {
    signal: F,
    moments: RunningMoments,
}

impl<F: Fn(f64) -> f64> SignalMoments<F> {
    /// The moments of `signal`(t), t in s.
    pub fn new(signal: F) -> Self {
        Self {
            signal,
            moments: RunningMoments::new(),
        }
    }

    /// The moments so far.
    pub fn moments(&self) -> &RunningMoments {
        &self.moments
    }
}

impl<const N: usize, F: Fn(f64) -> f64> Observer<N> for SignalMoments<F> {
    #[inline(always)]
    fn observe(&mut self, _step: usize, t_s: f64, _x: &[f64; N]) -> bool {
        self.moments.push((self.signal)(t_s));
        true
    }
}

/// The largest |x\[index\]| over the observations (0 before any), and over the start too if
/// made [`LargestAbs::with_start`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LargestAbs {
    index: usize,
    value: f64,
    with_start: bool,
}

impl LargestAbs {
    /// The largest |x\[index\]| over the observations.
    pub fn new(index: usize) -> Self {
        Self {
            index,
            value: 0.0,
            with_start: false,
        }
    }

    /// The largest |x\[index\]| over the start and the observations (the largest value of a
    /// trace that begins with its start, as [`Rows`] does).
    pub fn with_start(index: usize) -> Self {
        Self {
            with_start: true,
            ..Self::new(index)
        }
    }

    /// The largest value so far, in the state's unit.
    pub fn value(&self) -> f64 {
        self.value
    }
}

impl<const N: usize> Observer<N> for LargestAbs {
    fn start(&mut self, x0: &[f64; N]) {
        if self.with_start {
            self.value = self.value.max(x0[self.index].abs());
        }
    }

    #[inline(always)]
    fn observe(&mut self, _step: usize, _t_s: f64, x: &[f64; N]) -> bool {
        self.value = self.value.max(x[self.index].abs());
        true
    }
}

/// The largest |f(x)| over the observations (0 before any), for a function of the whole state:
/// an energy's relative drift, a combination of states. [`LargestAbs`] is the case
/// f(x) = x\[index\] without a closure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LargestAbsOf<F> {
    f: F,
    value: f64,
}

impl<F> LargestAbsOf<F> {
    /// The largest |`f`(x)|.
    pub fn new(f: F) -> Self {
        Self { f, value: 0.0 }
    }

    /// The largest value so far, in f's unit.
    pub fn value(&self) -> f64 {
        self.value
    }
}

impl<const N: usize, F: Fn(&[f64; N]) -> f64> Observer<N> for LargestAbsOf<F> {
    #[inline(always)]
    fn observe(&mut self, _step: usize, _t_s: f64, x: &[f64; N]) -> bool {
        self.value = self.value.max((self.f)(x).abs());
        true
    }
}

/// The times of the up-crossings of `level` by state `index`: the observations at which
/// x\[index\] ≥ `level` while the state before (the start, or the previous observation) was
/// below it.
#[derive(Debug, Clone, PartialEq)]
pub struct UpCrossings {
    index: usize,
    level: f64,
    last: f64,
    times_s: Vec<f64>,
}

impl UpCrossings {
    /// The up-crossings of `level` by x\[index\] (zero up-crossings for `level` = 0).
    pub fn new(index: usize, level: f64) -> Self {
        Self {
            index,
            level,
            last: f64::NAN,
            times_s: Vec::new(),
        }
    }

    /// The crossing times so far, s, in order.
    pub fn times_s(&self) -> &[f64] {
        &self.times_s
    }

    /// The mean period of the crossings after `after_s` (s): (t_last − t_first)/(n − 1) over
    /// the n crossings later than `after_s`, s; `None` for fewer than two.
    pub fn mean_period_s(&self, after_s: f64) -> Option<f64> {
        let late: Vec<f64> = self
            .times_s
            .iter()
            .copied()
            .filter(|t| *t > after_s)
            .collect();
        (late.len() >= 2).then(|| (late[late.len() - 1] - late[0]) / (late.len() - 1) as f64)
    }
}

impl<const N: usize> Observer<N> for UpCrossings {
    fn start(&mut self, x0: &[f64; N]) {
        self.last = x0[self.index];
    }

    #[inline(always)]
    fn observe(&mut self, _step: usize, t_s: f64, x: &[f64; N]) -> bool {
        let v = x[self.index];
        if self.last < self.level && v >= self.level {
            self.times_s.push(t_s);
        }
        self.last = v;
        true
    }
}

/// `inner` shown the start and only the observations at steps divisible by `every`: a
/// thinned record (rows every 0.5 s of a path observed every 0.1 s for its largest value or
/// its stopping rule) beside observers that see every observation.
#[derive(Debug, Clone, PartialEq)]
pub struct Every<O> {
    every: usize,
    inner: O,
}

impl<O> Every<O> {
    /// `inner` at the steps k · `every` (the runner's step count, k ≥ 1).
    ///
    /// # Errors
    /// [`IntegrateError::OutOfRange`] naming `every` unless it is at least 1.
    pub fn new(every: usize, inner: O) -> Result<Self, IntegrateError> {
        pararoll_numeric::count_at_least("every", every, 1, "at least 1 step")?;
        Ok(Self { every, inner })
    }

    /// The inner observer.
    pub fn inner(&self) -> &O {
        &self.inner
    }

    /// The inner observer, owned.
    pub fn into_inner(self) -> O {
        self.inner
    }
}

impl<const N: usize, O: Observer<N>> Observer<N> for Every<O> {
    #[inline(always)]
    fn start(&mut self, x0: &[f64; N]) {
        self.inner.start(x0);
    }

    #[inline(always)]
    fn observe(&mut self, step: usize, t_s: f64, x: &[f64; N]) -> bool {
        !step.is_multiple_of(self.every) || self.inner.observe(step, t_s, x)
    }
}

/// The first observation with |x\[index\]| ≥ `level`: a first passage. With `stop`, the
/// path stops there (a first-passage experiment needs nothing after it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FirstPassage {
    index: usize,
    level: f64,
    stop: bool,
    at_s: Option<f64>,
}

impl FirstPassage {
    /// The first time |x\[index\]| ≥ `level`; the path goes on after it.
    pub fn new(index: usize, level: f64) -> Self {
        Self {
            index,
            level,
            stop: false,
            at_s: None,
        }
    }

    /// As [`FirstPassage::new`], stopping the path at the passage.
    pub fn stopping(index: usize, level: f64) -> Self {
        Self {
            stop: true,
            ..Self::new(index, level)
        }
    }

    /// The time of the first passage, s (`None` if none).
    pub fn at_s(&self) -> Option<f64> {
        self.at_s
    }
}

impl<const N: usize> Observer<N> for FirstPassage {
    #[inline(always)]
    fn observe(&mut self, _step: usize, t_s: f64, x: &[f64; N]) -> bool {
        if self.at_s.is_none() && x[self.index].abs() >= self.level {
            self.at_s = Some(t_s);
            return !self.stop;
        }
        true
    }
}

/// The histogram of state `index` over the observations ([`StreamingHistogram`]).
#[derive(Debug, Clone)]
pub struct StateHistogram {
    index: usize,
    histogram: StreamingHistogram,
}

impl StateHistogram {
    /// State `index` into `histogram`.
    pub fn new(index: usize, histogram: StreamingHistogram) -> Self {
        Self { index, histogram }
    }

    /// The histogram so far.
    pub fn histogram(&self) -> &StreamingHistogram {
        &self.histogram
    }
}

impl<const N: usize> Observer<N> for StateHistogram {
    #[inline(always)]
    fn observe(&mut self, _step: usize, _t_s: f64, x: &[f64; N]) -> bool {
        self.histogram.push(x[self.index]);
        true
    }
}

/// The rows (t, state) of the start and of every observation: a trace.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Rows<const N: usize> {
    rows: Vec<(f64, [f64; N])>,
}

impl<const N: usize> Rows<N> {
    /// No rows yet.
    pub fn new() -> Self {
        Self { rows: Vec::new() }
    }

    /// The rows: (t in s, state).
    pub fn rows(&self) -> &[(f64, [f64; N])] {
        &self.rows
    }

    /// The rows, owned.
    pub fn into_rows(self) -> Vec<(f64, [f64; N])> {
        self.rows
    }
}

impl<const N: usize> Observer<N> for Rows<N> {
    fn start(&mut self, x0: &[f64; N]) {
        self.rows.push((0.0, *x0));
    }

    #[inline(always)]
    fn observe(&mut self, _step: usize, t_s: f64, x: &[f64; N]) -> bool {
        self.rows.push((t_s, *x));
        true
    }
}

/// An observer that may be absent (e.g. rows only for CSV output): `None` observes nothing
/// and never stops the path.
impl<const N: usize, O: Observer<N>> Observer<N> for Option<O> {
    #[inline(always)]
    fn start(&mut self, x0: &[f64; N]) {
        if let Some(o) = self {
            o.start(x0);
        }
    }

    #[inline(always)]
    fn observe(&mut self, step: usize, t_s: f64, x: &[f64; N]) -> bool {
        self.as_mut().is_none_or(|o| o.observe(step, t_s, x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{PathEnd, Rk4Path, TimeGrid, run_path};
    use proptest::prelude::*;

    /// x'' = −x.
    fn oscillator(_t: f64, x: &[f64; 2]) -> [f64; 2] {
        [x[1], -x[0]]
    }

    /// Every step's rows of the oscillator from (1, 0), step `h`, `steps` steps.
    fn every_step(h: f64, steps: usize) -> Vec<(f64, [f64; 2])> {
        let mut rows = Rows::new();
        let grid = TimeGrid::from_steps(steps, h, 1).unwrap();
        run_path(
            &mut Rk4Path::new(&oscillator, h).unwrap(),
            [1.0, 0.0],
            &grid,
            &mut rows,
        );
        rows.into_rows()
    }

    #[test]
    fn every_refuses_zero() {
        assert!(matches!(
            Every::new(0, Rows::<2>::new()),
            Err(IntegrateError::OutOfRange { name: "every", .. })
        ));
    }

    #[test]
    fn largest_with_start_sees_the_start() {
        // x' = −x from 1: decays, so the start is the largest.
        let decay = |_t: f64, x: &[f64; 1]| [-x[0]];
        let grid = TimeGrid::new(1.0, 0.1, 1).unwrap();
        let mut obs = (LargestAbs::new(0), LargestAbs::with_start(0));
        run_path(
            &mut Rk4Path::new(&decay, 0.1).unwrap(),
            [1.0],
            &grid,
            &mut obs,
        );
        assert_eq!(obs.1.value(), 1.0);
        assert!(obs.0.value() < 1.0 && obs.0.value() > 0.9);
    }

    #[test]
    fn up_crossings_of_a_cosine_are_a_period_apart() {
        // x = cos t: zero up-crossings at 3π/2 + 2πk.
        let h = 1e-3;
        let grid = TimeGrid::new(40.0, h, 1).unwrap();
        let mut up = UpCrossings::new(0, 0.0);
        run_path(
            &mut Rk4Path::new(&oscillator, h).unwrap(),
            [1.0, 0.0],
            &grid,
            &mut up,
        );
        let tau = std::f64::consts::TAU;
        assert_eq!(up.times_s().len(), 6);
        for (k, t) in up.times_s().iter().enumerate() {
            assert!((t - (0.75 * tau + tau * k as f64)).abs() <= h, "{k}: {t}");
        }
        assert!((up.mean_period_s(10.0).unwrap() - tau).abs() < 2.0 * h);
        assert_eq!(up.mean_period_s(39.0), None);
    }

    proptest! {
        /// A thinned record is every `every`-th row of the full record after the start, and
        /// the observers beside it see every row; the largest |f(x)| is the naive maximum.
        #[test]
        fn every_thins_and_largest_of_is_the_naive_maximum(steps in 1usize..300, every in 1usize..20) {
            let h = 0.05;
            let full = every_step(h, steps);
            let grid = TimeGrid::from_steps(steps, h, 1).unwrap();
            let mut obs = (
                Every::new(every, Rows::new()).unwrap(),
                LargestAbsOf::new(|x: &[f64; 2]| x[0] * x[0] + x[1] * x[1] - 1.0),
                UpCrossings::new(1, 0.0),
            );
            let end = run_path(&mut Rk4Path::new(&oscillator, h).unwrap(), [1.0, 0.0], &grid, &mut obs);
            prop_assert_eq!(end, PathEnd::Completed);
            let thinned = obs.0.into_inner().into_rows();
            let want: Vec<_> = full.iter().enumerate().filter(|(i, _)| i % every == 0).map(|(_, r)| *r).collect();
            prop_assert_eq!(thinned, want);
            let naive = full[1..].iter().fold(0.0f64, |m, (_, x)| m.max((x[0] * x[0] + x[1] * x[1] - 1.0).abs()));
            prop_assert_eq!(obs.1.value().to_bits(), naive.to_bits());
            let naive_up: Vec<f64> = full.windows(2).filter(|w| w[0].1[1] < 0.0 && w[1].1[1] >= 0.0).map(|w| w[1].0).collect();
            prop_assert_eq!(obs.2.times_s(), &naive_up[..]);
        }
    }
}
