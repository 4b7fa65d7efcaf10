//! What a [`crate::RollEnsemble`] run with its standard observers leaves: each path's summary
//! ([`RollPath`]) in index order and the pooled roll histogram.

use pararoll_integrate::RunningMoments;

use crate::lane_observer::LaneObserver;
use crate::moment_observers::{
    RollPowersObserver, RollSummary, RollSummaryObserver, StateMomentsObserver,
};
use crate::roll_histogram::{RollHistogram, RollHistogramObserver};
use crate::roll_trace_observer::RollTraceObserver;
use crate::threshold_observer::{ThresholdObserver, ThresholdPath};

/// The observers of [`crate::RollEnsemble::run`]: the roll's summary, the moments of the roll
/// rate and the effective elevation, the roll's power sums, the histogram, the thresholds and
/// the trace ([`crate::RollEnsemble::observers`] builds them). Their results make a
/// [`RollPath`] and the pooled [`RollHistogram`].
pub type RollPathObservers = (
    RollSummaryObserver,
    StateMomentsObserver<2>,
    RollPowersObserver,
    RollHistogramObserver,
    ThresholdObserver,
    RollTraceObserver,
);

/// What one path leaves behind.
#[derive(Debug, Clone, PartialEq)]
pub struct RollPath {
    /// Running moments of the observed X1 (roll, rad), X2 (roll rate, rad/s) and X3 (the
    /// effective elevation, m: the filter's first state, or the superposition record).
    pub moments: [RunningMoments; 3],
    /// Σ X1ᵏ over the observations, k = 0…6 (k = 0 counts them).
    pub roll_powers: [f64; 7],
    /// Entries into |φ| > c, one count per threshold (every up-crossing of |φ| through c
    /// seen at the observations; a path beyond c at its first observation has not crossed).
    pub entries: Vec<usize>,
    /// Exceedance clusters of |φ| > c, one count per threshold (entries declustered by runs of
    /// [`crate::RollEnsembleParams::decluster_gap_s`]).
    pub clusters: Vec<usize>,
    /// The largest |φ| of each cluster over the lowest threshold, rad, in time order (empty
    /// without thresholds): the peaks over threshold of a tail fit.
    pub cluster_peaks_rad: Vec<f64>,
    /// Mean of φ² over the first and the second half of the observations, rad²: the batch
    /// means of a stationarity check.
    pub roll_sq_halves: [f64; 2],
    /// Time of the first entry into |φ| > c, s from the path's start (burn-in included), one
    /// per threshold (`None`: never).
    pub first_entry_s: Vec<Option<f64>>,
    /// Largest observed |φ|, rad.
    pub max_abs_roll_rad: f64,
    /// The roll trace of realisation 0, rad (empty otherwise).
    pub trace: Vec<f64>,
}

/// The ensemble's paths in index order and the pooled histogram of roll.
#[derive(Debug, Clone, PartialEq)]
pub struct RollEnsembleResult {
    /// One summary per realisation.
    pub paths: Vec<RollPath>,
    /// Histogram of the observed roll over all paths.
    pub histogram: RollHistogram,
}

impl RollEnsembleResult {
    /// No paths, an empty histogram.
    pub fn empty() -> Self {
        Self {
            paths: Vec::new(),
            histogram: RollHistogram::default(),
        }
    }

    /// E\[X1ᵏ\], k = 1…6, over all observations of all paths (rad^k).
    pub fn raw_roll_moments(&self) -> [f64; 6] {
        let count: f64 = self.paths.iter().map(|p| p.roll_powers[0]).sum();
        std::array::from_fn(|k| {
            self.paths.iter().map(|p| p.roll_powers[k + 1]).sum::<f64>() / count
        })
    }

    /// The roll's kurtosis E\[X1⁴\] / E\[X1²\]² over all observations of all paths (3 for a
    /// Gaussian roll; p2 Table 6); `None` where it is undefined, for a roll that stays 0 (or no
    /// observations).
    pub fn roll_kurtosis(&self) -> Option<f64> {
        let raw = self.raw_roll_moments();
        Some(raw[3] / (raw[1] * raw[1])).filter(|k| k.is_finite())
    }

    /// Entries into |φ| > c over all paths, for threshold `j`.
    pub fn entries(&self, j: usize) -> usize {
        self.paths
            .iter()
            .map(|p| p.entries.get(j).copied().unwrap_or(0))
            .sum()
    }

    /// Exceedance clusters of |φ| > c over all paths, for threshold `j`.
    pub fn clusters(&self, j: usize) -> usize {
        self.paths
            .iter()
            .map(|p| p.clusters.get(j).copied().unwrap_or(0))
            .sum()
    }

    /// Adds one path's results of [`RollPathObservers`] (the next realisation of the run):
    /// its summary to the paths, its histogram to the pooled one.
    pub fn push(&mut self, observed: <RollPathObservers as LaneObserver>::Path) {
        let (summary, rate_and_elevation, roll_powers, histogram, thresholds, trace) = observed;
        self.histogram.merge(&histogram);
        self.paths.push(RollPath::new(
            summary,
            rate_and_elevation,
            roll_powers,
            thresholds,
            trace,
        ));
    }

    /// Appends the paths of `other` (later realisations of the same ensemble) and pools its
    /// histogram.
    pub fn extend(&mut self, other: RollEnsembleResult) {
        self.histogram.merge(&other.histogram);
        self.paths.extend(other.paths);
    }
}

impl RollPath {
    /// The summary of one path from its observers' results.
    fn new(
        summary: RollSummary,
        [rate, elevation]: [RunningMoments; 2],
        roll_powers: [f64; 7],
        thresholds: ThresholdPath,
        trace: Vec<f64>,
    ) -> Self {
        let ThresholdPath {
            entries,
            clusters,
            cluster_peaks_rad,
            first_entry_s,
        } = thresholds;
        Self {
            moments: [summary.moments, rate, elevation],
            roll_powers,
            entries,
            clusters,
            cluster_peaks_rad,
            roll_sq_halves: summary.roll_sq_halves,
            first_entry_s,
            max_abs_roll_rad: summary.max_abs_roll_rad,
            trace,
        }
    }
}
