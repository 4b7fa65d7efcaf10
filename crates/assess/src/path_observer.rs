//! The observers of one path of a [`crate::RollEnsemble`]: its moments, histogram, threshold
//! entries and clusters, extremes, trace, the halves' mean squares and the time it left the
//! physical range; what the lockstep stepping hands each observation to.

use std::f64::consts::PI;

use pararoll_integrate::RunningMoments;

use crate::roll_ensemble::{Observables, RollEnsemble, RollPath};
use crate::roll_histogram::RollHistogram;

/// The observers of one path: moments, histogram, threshold entries, extremes, trace, and
/// the time it left the physical range.
pub(crate) struct PathObserver<'a> {
    pub(crate) spec: &'a RollEnsemble,
    pub(crate) path: RollPath,
    pub(crate) histogram: RollHistogram,
    pub(crate) outside: Vec<bool>,
    /// Time of the last observation beyond each threshold, s (−∞: none yet).
    pub(crate) last_beyond_s: Vec<f64>,
    /// The run length of the declustering, s.
    pub(crate) gap_s: f64,
    /// Time of the first observation, s (burn-in included).
    pub(crate) first_observation_s: f64,
    /// Index of the lowest threshold, whose cluster peaks are kept.
    pub(crate) lowest: Option<usize>,
    /// Σ φ² over each half of the observations, and their counts.
    pub(crate) half_sums: [f64; 2],
    pub(crate) half_counts: [usize; 2],
    pub(crate) trace_every: Option<usize>,
    pub(crate) blown_at_s: Option<f64>,
}

impl<'a> PathObserver<'a> {
    pub(crate) fn new(spec: &'a RollEnsemble, keeps_trace: bool, gap_s: f64) -> Self {
        let n = spec.thresholds_rad.len();
        let lowest =
            (0..n).min_by(|&a, &b| spec.thresholds_rad[a].total_cmp(&spec.thresholds_rad[b]));
        Self {
            spec,
            path: RollPath {
                moments: [RunningMoments::new(); 3],
                roll_powers: [0.0; 7],
                entries: vec![0; n],
                clusters: vec![0; n],
                cluster_peaks_rad: Vec::new(),
                roll_sq_halves: [0.0; 2],
                first_entry_s: vec![None; n],
                max_abs_roll_rad: 0.0,
                trace: Vec::new(),
            },
            histogram: RollHistogram::default(),
            outside: vec![false; n],
            last_beyond_s: vec![f64::NEG_INFINITY; n],
            gap_s,
            first_observation_s: (spec.burn_in_steps() + spec.record_every) as f64 * spec.dt_s,
            lowest,
            half_sums: [0.0; 2],
            half_counts: [0; 2],
            trace_every: spec.trace_every.filter(|_| keeps_trace),
            blown_at_s: None,
        }
    }

    /// Observes roll `phi` (rad), its rate (rad/s) and the effective elevation `y` (m) at
    /// `t_s`, in the second half of the observations with `second`; after the path has left
    /// |φ| ≤ π nothing more is counted.
    #[inline]
    pub(crate) fn observe(&mut self, phi: f64, rate: f64, y: f64, t_s: f64, second: bool) {
        if self.blown_at_s.is_some() {
            return;
        }
        if !(phi.abs() <= PI) {
            self.blown_at_s = Some(t_s);
            return;
        }
        let h = usize::from(second);
        self.half_sums[h] += phi * phi;
        self.half_counts[h] += 1;
        let p = &mut self.path;
        let all = self.spec.observables == Observables::All;
        p.moments[0].push(phi);
        if all {
            p.moments[1].push(rate);
            p.moments[2].push(y);
            let mut v = 1.0;
            for s in &mut p.roll_powers {
                *s += v;
                v *= phi;
            }
            self.histogram.add(phi);
        }
        p.max_abs_roll_rad = p.max_abs_roll_rad.max(phi.abs());
        self.observe_thresholds(phi, t_s);
    }

    /// The threshold entries and clusters of an observation of roll `phi` (rad) at `t_s`,
    /// and the peak of the lowest threshold's current cluster; whether φ is beyond any
    /// threshold.
    #[inline]
    pub(crate) fn observe_thresholds(&mut self, phi: f64, t_s: f64) -> bool {
        let p = &mut self.path;
        let mut beyond_any = false;
        for (j, c) in self.spec.thresholds_rad.iter().enumerate() {
            let o = phi.abs() > *c;
            if o {
                // Beyond c at the first observation: a cluster already under way when
                // observation starts, neither an up-crossing nor a cluster that starts in the
                // observed window (counting it would bias the rate by the clusters' length
                // over the path's).
                if !self.outside[j] && t_s != self.first_observation_s {
                    p.entries[j] += 1;
                    p.first_entry_s[j].get_or_insert(t_s);
                    if t_s - self.last_beyond_s[j] > self.gap_s {
                        p.clusters[j] += 1;
                        if self.lowest == Some(j) {
                            p.cluster_peaks_rad.push(0.0);
                        }
                    }
                }
                self.last_beyond_s[j] = t_s;
                if self.lowest == Some(j)
                    && let Some(peak) = p.cluster_peaks_rad.last_mut()
                {
                    *peak = peak.max(phi.abs());
                }
            }
            self.outside[j] = o;
            beyond_any |= o;
        }
        beyond_any
    }

    /// Keeps the roll `phi` (rad) at a trace point, if the path has not left |φ| ≤ π.
    #[inline]
    pub(crate) fn trace(&mut self, phi: f64) {
        if self.blown_at_s.is_none() {
            self.path.trace.push(phi);
        }
    }

    pub(crate) fn finish(mut self) -> (RollPath, RollHistogram, Option<f64>) {
        self.path.roll_sq_halves =
            std::array::from_fn(|h| self.half_sums[h] / self.half_counts[h].max(1) as f64);
        (self.path, self.histogram, self.blown_at_s)
    }
}
