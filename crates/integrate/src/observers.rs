//! The observers of the experiment runner ([`run_path`](crate::run_path)): each measures one
//! thing of a path, and a tuple of them measures all of them in one pass.

use crate::{Observer, RunningMoments, StreamingHistogram};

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

/// The largest |x\[index\]| over the observations (0 before any).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LargestAbs {
    index: usize,
    value: f64,
}

impl LargestAbs {
    /// The largest |x\[index\]|.
    pub fn new(index: usize) -> Self {
        Self { index, value: 0.0 }
    }

    /// The largest value so far, in the state's unit.
    pub fn value(&self) -> f64 {
        self.value
    }
}

impl<const N: usize> Observer<N> for LargestAbs {
    #[inline(always)]
    fn observe(&mut self, _step: usize, _t_s: f64, x: &[f64; N]) -> bool {
        self.value = self.value.max(x[self.index].abs());
        true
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
