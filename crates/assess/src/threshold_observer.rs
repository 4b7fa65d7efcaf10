//! The threshold observer of the lockstep ensemble: each path's entries into |φ| > c, their
//! clusters (runs declustering), the clusters' peaks over the lowest threshold and the first
//! entry, per threshold c.

use pararoll_ship::RollModel;

use crate::RollEnsemble;
use crate::lane_observer::{LaneObservation, LaneObserver};

/// Entries of the roll into |φ| > c for each of the ensemble's thresholds c, declustered into
/// exceedance clusters: an entry starts a new cluster when the roll has stayed within c for
/// longer than the run length ([`RollEnsemble::decluster_gap_for`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ThresholdObserver {
    thresholds_rad: Vec<f64>,
    /// The run length of the declustering, s.
    gap_s: f64,
    /// Index of the lowest threshold, whose cluster peaks are kept.
    lowest: Option<usize>,
    /// The lowest threshold, rad (+∞ without any).
    lowest_rad: f64,
}

/// What [`ThresholdObserver`] keeps of one path, one entry per threshold.
#[derive(Debug, Clone, PartialEq)]
pub struct ThresholdPath {
    /// Entries into |φ| > c (every up-crossing of |φ| through c seen at the observations; a
    /// path beyond c at its first observation has not crossed).
    pub entries: Vec<usize>,
    /// Exceedance clusters of |φ| > c (entries declustered by runs).
    pub clusters: Vec<usize>,
    /// The largest |φ| of each cluster over the lowest threshold, rad, in time order (empty
    /// without thresholds): the peaks over threshold of a tail fit.
    pub cluster_peaks_rad: Vec<f64>,
    /// Time of the first entry into |φ| > c, s from the path's start (burn-in included;
    /// `None`: never).
    pub first_entry_s: Vec<Option<f64>>,
}

/// The state of one path of [`ThresholdObserver`].
#[derive(Debug, Clone)]
pub struct ThresholdLane {
    path: ThresholdPath,
    outside: Vec<bool>,
    /// Time of the last observation beyond each threshold, s (−∞: none yet).
    last_beyond_s: Vec<f64>,
}

/// The paths of a sub-group of [`ThresholdObserver`].
#[derive(Debug, Clone)]
pub struct ThresholdGroup {
    lanes: Vec<ThresholdLane>,
    /// Whether a live path was beyond a threshold at the last observation: until one is, or
    /// one's roll passes the lowest threshold, the per-path checks are skipped (they would
    /// change nothing).
    beyond_any: bool,
}

impl ThresholdObserver {
    /// The thresholds of `spec` ([`crate::RollEnsembleParams::thresholds_rad`]), declustered with its run
    /// length for `model` ([`RollEnsemble::decluster_gap_for`]).
    pub fn new(spec: &RollEnsemble, model: &RollModel) -> Self {
        let c = &spec.thresholds_rad;
        let lowest = (0..c.len()).min_by(|&a, &b| c[a].total_cmp(&c[b]));
        Self {
            thresholds_rad: c.clone(),
            gap_s: spec.decluster_gap_for(model),
            lowest,
            lowest_rad: c.iter().fold(f64::INFINITY, |a, &c| a.min(c)),
        }
    }

    /// The entries and clusters of an observation of roll `phi` (rad) at `t_s` of one path
    /// (the first observation with `first`), and the peak of the lowest threshold's current
    /// cluster; whether φ is beyond any threshold.
    #[inline]
    fn observe_lane(&self, lane: &mut ThresholdLane, phi: f64, t_s: f64, first: bool) -> bool {
        let p = &mut lane.path;
        let mut beyond_any = false;
        for (j, c) in self.thresholds_rad.iter().enumerate() {
            let o = phi.abs() > *c;
            if o {
                // Beyond c at the first observation: a cluster already under way when
                // observation starts, neither an up-crossing nor a cluster that starts in the
                // observed window (counting it would bias the rate by the clusters' length
                // over the path's).
                if !lane.outside[j] && !first {
                    p.entries[j] += 1;
                    p.first_entry_s[j].get_or_insert(t_s);
                    if t_s - lane.last_beyond_s[j] > self.gap_s {
                        p.clusters[j] += 1;
                        if self.lowest == Some(j) {
                            p.cluster_peaks_rad.push(0.0);
                        }
                    }
                }
                lane.last_beyond_s[j] = t_s;
                if self.lowest == Some(j)
                    && let Some(peak) = p.cluster_peaks_rad.last_mut()
                {
                    *peak = peak.max(phi.abs());
                }
            }
            lane.outside[j] = o;
            beyond_any |= o;
        }
        beyond_any
    }
}

impl LaneObserver for ThresholdObserver {
    type Group<S: pulp::Simd> = ThresholdGroup;
    type Path = ThresholdPath;

    fn start<S: pulp::Simd>(&self, _: S, realisations: &[usize]) -> ThresholdGroup {
        let n = self.thresholds_rad.len();
        let lane = ThresholdLane {
            path: ThresholdPath {
                entries: vec![0; n],
                clusters: vec![0; n],
                cluster_peaks_rad: Vec::new(),
                first_entry_s: vec![None; n],
            },
            outside: vec![false; n],
            last_beyond_s: vec![f64::NEG_INFINITY; n],
        };
        ThresholdGroup {
            lanes: vec![lane; realisations.len()],
            beyond_any: false,
        }
    }

    #[inline(always)]
    fn observe<S: pulp::Simd, const W: usize>(
        &self,
        simd: S,
        g: &mut ThresholdGroup,
        at: &LaneObservation<'_, S, W>,
    ) {
        // The largest |φ| over all lanes, the repeated ones included: a check it triggers
        // for a repeated path only is one that changes nothing.
        let peak = simd.reduce_max_f64s(simd.abs_f64s(at.state[0]));
        if g.beyond_any || peak > self.lowest_rad {
            g.beyond_any = false;
            let first = at.observation == 1;
            for (lane, &phi) in g.lanes.iter_mut().zip(&at.roll_rad) {
                g.beyond_any |= self.observe_lane(lane, phi, at.t_s, first);
            }
        }
    }

    fn finish<S: pulp::Simd>(&self, g: ThresholdGroup, _: usize) -> Vec<ThresholdPath> {
        g.lanes.into_iter().map(|l| l.path).collect()
    }
}
