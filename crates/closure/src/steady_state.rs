//! The steady state of closed moment equations with its stability: a transient run until a
//! stated stationarity criterion holds over a moving window, Newton from where it ended (and
//! from any further starts), and the eigenvalues of the Jacobian at every root found.

use std::collections::VecDeque;

use nalgebra::DMatrix;
use pararoll_integrate::{Rk4Scratch, rk4_step_dyn};
use pararoll_numeric::{DifferenceStep, above, at_least, forward_difference_jacobian};

use crate::solve::Diagnostics;
use crate::{ClosedMomentSystem, ClosureError};

/// How the steady state is sought. The defaults suit p2's roll + filter system, whose roll
/// damping time is several hundred seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyStateOptions {
    /// RK4 step of the transient, s. The transient only has to bring Newton near the root,
    /// which Newton then polishes; p2's system's fastest moment modes are a few rad/s, so
    /// 0.2 s keeps |λ dt| well inside RK4's stability limit of 2.8 (on p2 eq 20 the roots at
    /// 0.2 s and 0.05 s agree to Newton's tolerance).
    pub dt_s: f64,
    /// Length of the moving window over which stationarity is judged, s.
    pub window_s: f64,
    /// Stationary when every moment's peak-to-peak over the window is at most `tolerance`
    /// × (|its window mean| + 1e-6 × the largest |window mean|).
    pub tolerance: f64,
    /// Longest transient, s.
    pub max_time_s: f64,
    /// Further Newton starts (e.g. the upright state), whose roots are reported too.
    pub extra_starts: Vec<Vec<f64>>,
    /// Keep every this-many-th transient sample for plotting (0: keep none).
    pub record_every: usize,
}

impl Default for SteadyStateOptions {
    fn default() -> Self {
        Self {
            dt_s: 0.2,
            window_s: 300.0,
            tolerance: 1e-3,
            max_time_s: 6000.0,
            extra_starts: Vec::new(),
            record_every: 0,
        }
    }
}

/// Where a root's Newton iteration started.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RootStart {
    /// From the end of the transient.
    Transient,
    /// From `extra_starts[i]`.
    Extra(usize),
}

/// A root of the closed moment equations and its linear stability.
#[derive(Debug, Clone, PartialEq)]
pub struct Root {
    /// The state moments at the root.
    pub moments: Vec<f64>,
    /// Where Newton started.
    pub start: RootStart,
    /// Newton iterations used.
    pub newton_iterations: usize,
    /// The largest real part of the Jacobian's eigenvalues, 1/s: the root is linearly stable
    /// when it is negative.
    pub largest_growth_rate_per_s: f64,
    /// Stable (growth rate < 0) and admissible (no negative variance, PSD covariance).
    pub stable: bool,
    /// Variances and covariance at the root.
    pub diagnostics: Diagnostics,
}

/// What [`ClosedMomentSystem::steady_state`] returns as "the" steady state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SteadySource {
    /// `roots[i]`, stable and admissible.
    Root(usize),
    /// The window mean of a stationary transient, when Newton found no stable root there.
    StationaryTransient,
}

/// The steady state, every root found with its stability, and how the transient ended.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyState {
    /// The steady state moments (never an unstable root).
    pub moments: Vec<f64>,
    /// Where they come from.
    pub source: SteadySource,
    /// Every distinct root Newton reached.
    pub roots: Vec<Root>,
    /// Time at which the transient stopped, s.
    pub transient_end_s: f64,
    /// Whether the stationarity criterion held there.
    pub stationary: bool,
    /// The largest relative peak-to-peak over the last window (the criterion's left side).
    pub window_peak_to_peak: f64,
    /// The window means at the end of the transient.
    pub window_mean: Vec<f64>,
    /// Recorded transient samples (times in s, state moments), if asked for.
    pub transient: Option<(Vec<f64>, Vec<Vec<f64>>)>,
    /// What happened that a user should know (e.g. Newton falling back to the trivial root).
    pub notes: Vec<String>,
}

impl ClosedMomentSystem {
    /// The forward-difference Jacobian of the right-hand side at `m` (steps of
    /// 10⁻⁷ (10⁻³ + |m_j|)).
    pub fn jacobian(&self, m: &[f64]) -> DMatrix<f64> {
        let mut ws = self.workspace();
        let step = DifferenceStep::Scaled {
            factor: 1e-7,
            offset: 1e-3,
        };
        forward_difference_jacobian(&mut |x, out| self.rhs(x, out, &mut ws), m, step)
    }

    /// The largest real part of the eigenvalues of the Jacobian at `m`, 1/s (the growth rate
    /// of the slowest-decaying or fastest-growing perturbation of the moments).
    ///
    /// # Errors
    /// [`ClosureError::NotConverged`] when the Schur decomposition does not converge.
    pub fn largest_growth_rate_per_s(&self, m: &[f64]) -> Result<f64, ClosureError> {
        let schur = nalgebra::linalg::Schur::try_new(self.jacobian(m), 1e-12, 10_000).ok_or(
            ClosureError::NotConverged {
                residual: f64::NAN,
                iterations: 10_000,
            },
        )?;
        Ok(schur
            .complex_eigenvalues()
            .iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max))
    }

    /// Seeks the steady state from `initial`: RK4 until every moment is stationary over a
    /// moving window (see [`SteadyStateOptions`]) or `max_time_s`; Newton from the window mean
    /// and from each extra start; the stability of each distinct root from the Jacobian's
    /// eigenvalues. Returns the stable, admissible root nearest the transient's end; if there
    /// is none but the transient is stationary, its window mean (with a note). An unstable
    /// root is never returned as the steady state.
    ///
    /// # Errors
    /// [`ClosureError::BlowUp`] (with the offending moments and the first violated moment
    /// inequality) when the transient diverges; [`ClosureError::NoStableState`] when no root is
    /// stable and the transient is not stationary; [`ClosureError::OutOfRange`] for bad
    /// options; [`ClosureError::Inconsistent`] for a start of the wrong length.
    pub fn steady_state(
        &self,
        initial: &[f64],
        options: &SteadyStateOptions,
    ) -> Result<SteadyState, ClosureError> {
        check_steady_options(self.len(), initial, options)?;
        let transient = self.run_transient(initial, options)?;
        let TransientEnd {
            stationary,
            spread,
            t_end,
            mean,
            recorded,
        } = transient;
        let mut notes = Vec::new();
        let roots = self.roots_from(&mean, options, &mut notes)?;
        // The stable root nearest where the transient ended.
        let nearest = roots
            .iter()
            .enumerate()
            .filter(|(_, r)| r.stable)
            .min_by(|a, b| distance(&a.1.moments, &mean).total_cmp(&distance(&b.1.moments, &mean)))
            .map(|(i, _)| i);
        note_unstable_transient_root(&roots, &mean, &mut notes);
        let (moments, source) = match nearest {
            Some(i) => (roots[i].moments.clone(), SteadySource::Root(i)),
            None if stationary => {
                notes.push(
                    "no stable root found; the stationary transient's window mean is returned"
                        .to_owned(),
                );
                (mean.clone(), SteadySource::StationaryTransient)
            }
            None => return Err(no_stable_state(&roots, t_end, spread)),
        };
        Ok(SteadyState {
            moments,
            source,
            roots,
            transient_end_s: t_end,
            stationary,
            window_peak_to_peak: spread,
            window_mean: mean,
            transient: recorded,
            notes,
        })
    }

    /// RK4 from `initial` until the moving-window stationarity criterion holds or
    /// `max_time_s` (s) is reached; a blow-up is an error.
    fn run_transient(
        &self,
        initial: &[f64],
        o: &SteadyStateOptions,
    ) -> Result<TransientEnd, ClosureError> {
        let n = self.len();
        let (sample_every, per_window, steps) = sampling(o);
        let mut ws = self.workspace();
        let mut scratch = Rk4Scratch::new(n);
        let mut x = initial.to_vec();
        let mut window: VecDeque<Vec<f64>> = VecDeque::with_capacity(per_window + 1);
        let mut recorded = (o.record_every > 0).then(|| (vec![0.0], vec![x.clone()]));
        let mut violated: Option<(f64, String)> = None;
        let (mut stationary, mut spread, mut t_end) = (false, f64::INFINITY, 0.0);
        // The state before the step, for the blow-up report (one buffer, reused).
        let mut last = x.clone();
        for step in 1..=steps {
            last.copy_from_slice(&x);
            rk4_step_dyn(
                |_, m, dm| self.rhs(m, dm, &mut ws),
                (step - 1) as f64 * o.dt_s,
                &mut x,
                o.dt_s,
                &mut scratch,
            );
            let t = step as f64 * o.dt_s;
            t_end = t;
            if x.iter().any(|v| !v.is_finite() || v.abs() > 1e12) {
                return Err(self.blow_up(t, &last, violated));
            }
            if let Some((times, states)) = recorded.as_mut()
                && step % o.record_every == 0
            {
                times.push(t);
                states.push(x.clone());
            }
            if step % sample_every != 0 {
                continue;
            }
            if violated.is_none() {
                violated = self.violated_inequality(&x).map(|w| (t, w));
            }
            window.push_back(x.clone());
            if window.len() > per_window {
                window.pop_front();
            }
            if window.len() == per_window && (step / sample_every).is_multiple_of(10) {
                spread = peak_to_peak(&window);
                if spread <= o.tolerance {
                    stationary = true;
                    break;
                }
            }
        }
        if window.len() >= 2 {
            spread = peak_to_peak(&window);
            stationary |= spread <= o.tolerance;
        }
        Ok(TransientEnd {
            stationary,
            spread,
            t_end,
            mean: window_mean(&window, &x),
            recorded,
        })
    }

    /// Newton from the window mean `mean` and from each extra start: every distinct root
    /// with its growth rate (1/s) and admissibility; failed starts go to `notes`.
    fn roots_from(
        &self,
        mean: &[f64],
        o: &SteadyStateOptions,
        notes: &mut Vec<String>,
    ) -> Result<Vec<Root>, ClosureError> {
        let mut roots: Vec<Root> = Vec::new();
        let starts = std::iter::once((RootStart::Transient, mean.to_vec())).chain(
            o.extra_starts
                .iter()
                .enumerate()
                .map(|(i, s)| (RootStart::Extra(i), s.clone())),
        );
        for (start, from) in starts {
            let Ok((m, iterations)) = self.steady_newton(&from) else {
                notes.push(format!("Newton from {start:?} did not converge"));
                continue;
            };
            if roots.iter().any(|r| distance(&r.moments, &m) < 1e-6) {
                continue;
            }
            let growth = self.largest_growth_rate_per_s(&m)?;
            let diagnostics = self.diagnose(&m);
            let admissible =
                diagnostics.negative_variances.is_empty() && !diagnostics.covariance_not_psd;
            roots.push(Root {
                moments: m,
                start,
                newton_iterations: iterations,
                largest_growth_rate_per_s: growth,
                stable: growth < 0.0 && admissible,
                diagnostics,
            });
        }
        Ok(roots)
    }
}

/// How the transient ended: the stationarity verdict, the last window's relative
/// peak-to-peak, the end time (s), the window mean and the recorded samples.
struct TransientEnd {
    stationary: bool,
    spread: f64,
    t_end: f64,
    mean: Vec<f64>,
    recorded: Option<(Vec<f64>, Vec<Vec<f64>>)>,
}

/// The transient's sampling: steps between window samples (about 200 per window), samples
/// per window, and steps in the longest transient.
fn sampling(o: &SteadyStateOptions) -> (usize, usize, usize) {
    let sample_every = ((o.window_s / o.dt_s) / 200.0).round().max(1.0) as usize;
    let per_window = ((o.window_s / o.dt_s) as usize / sample_every).max(2);
    let steps = (o.max_time_s / o.dt_s).round() as usize;
    (sample_every, per_window, steps)
}

/// Checks the starts' lengths against `n` equations and the options' ranges.
fn check_steady_options(
    n: usize,
    initial: &[f64],
    o: &SteadyStateOptions,
) -> Result<(), ClosureError> {
    for start in std::iter::once(initial).chain(o.extra_starts.iter().map(Vec::as_slice)) {
        if start.len() != n {
            return Err(ClosureError::Inconsistent(format!(
                "{} start moments for {n} equations",
                start.len()
            )));
        }
    }
    above("dt_s", o.dt_s, 0.0, "(0, inf) s")?;
    at_least(
        "window_s",
        o.window_s,
        10.0 * o.dt_s,
        "at least 10 dt_s, finite",
    )?;
    at_least(
        "duration_s (longest transient)",
        o.max_time_s,
        o.window_s,
        "at least window_s, finite",
    )?;
    above("tolerance", o.tolerance, 0.0, "(0, inf)")?;
    Ok(())
}

/// Notes when Newton from the transient's end fell to an unstable root far (> 10 %
/// relative) from the window mean `mean`.
fn note_unstable_transient_root(roots: &[Root], mean: &[f64], notes: &mut Vec<String>) {
    let from_transient = roots.iter().position(|r| r.start == RootStart::Transient);
    if let Some(i) = from_transient {
        let r = &roots[i];
        let far = distance(&r.moments, mean) > 0.1;
        if !r.stable && far {
            notes.push(format!(
                "Newton from the transient's end fell to a root {} away from it, which is unstable (growth rate {:.3e} 1/s); it is not the steady state",
                fmt_distance(distance(&r.moments, mean)),
                r.largest_growth_rate_per_s
            ));
        }
    }
}

/// The error when no root is stable and the transient (ended at `t_end` s with relative
/// peak-to-peak `spread`) is not stationary, listing every root found.
fn no_stable_state(roots: &[Root], t_end: f64, spread: f64) -> ClosureError {
    let found: Vec<String> = roots
        .iter()
        .map(|r| {
            format!(
                "root from {:?}: growth rate {:.3e} 1/s{}",
                r.start,
                r.largest_growth_rate_per_s,
                if r.diagnostics.covariance_not_psd || !r.diagnostics.negative_variances.is_empty()
                {
                    ", inadmissible moments"
                } else {
                    ""
                }
            )
        })
        .collect();
    ClosureError::NoStableState(format!(
        "the transient is not stationary after {t_end} s (peak-to-peak {spread:.2e} over the last window) and {}",
        if found.is_empty() {
            "Newton found no root".to_owned()
        } else {
            found.join("; ")
        }
    ))
}

/// Relative distance |a − b| / (1 + |b|), Euclidean.
fn distance(a: &[f64], b: &[f64]) -> f64 {
    let d: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt();
    let s: f64 = b.iter().map(|y| y * y).sum::<f64>().sqrt();
    d / (1e-12 + s)
}

/// A relative distance as a percentage, for notes.
fn fmt_distance(d: f64) -> String {
    format!("{:.0} % (relative)", 100.0 * d)
}

/// The mean of the window's states (`last` when the window is empty).
fn window_mean(window: &VecDeque<Vec<f64>>, last: &[f64]) -> Vec<f64> {
    if window.is_empty() {
        return last.to_vec();
    }
    let n = last.len();
    let count = window.len() as f64;
    (0..n)
        .map(|i| window.iter().map(|r| r[i]).sum::<f64>() / count)
        .collect()
}

/// max_i (max − min)_i / (|mean_i| + 1e-6 max_j |mean_j|) over the window.
fn peak_to_peak(window: &VecDeque<Vec<f64>>) -> f64 {
    let n = window[0].len();
    let count = window.len() as f64;
    let means: Vec<f64> = (0..n)
        .map(|i| window.iter().map(|r| r[i]).sum::<f64>() / count)
        .collect();
    let floor = 1e-6 * means.iter().fold(0.0f64, |m, v| m.max(v.abs())) + 1e-300;
    (0..n)
        .map(|i| {
            let (lo, hi) = window
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
                    (a.min(r[i]), b.max(r[i]))
                });
            (hi - lo) / (means[i].abs() + floor)
        })
        .fold(0.0, f64::max)
}
