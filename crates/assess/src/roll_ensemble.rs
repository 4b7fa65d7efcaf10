//! The Monte Carlo of the roll + filter system (p2 eq 20): an ensemble of 8-state Itô paths by
//! Euler–Maruyama, each observed at a fixed spacing for its moments, its roll histogram, its
//! entries into |φ| > c and its largest roll, and folded in index order in streaming memory.

use std::f64::consts::PI;

use pararoll_filter::{LinearFilter, StationarySampler};
use pararoll_integrate::{
    Ensemble, LaneRng, PathRng, RunningMoments, SdeScheme, SdeStepper, SimdLevel, Ziggurat,
};
use pararoll_ship::{RollFilterSde, RollModel};

use crate::AssessError;
use crate::ROLL_FILTER_STATES;
use crate::group_moments::GroupMoments;
use crate::path_observer::PathObserver;
use crate::roll_histogram::RollHistogram;

/// Most path-steps (realisations × steps) one ensemble may ask for: about an hour of one core.
pub const MAX_PATH_STEPS: f64 = 2e11;
/// Most realisations one ensemble may ask for (each keeps a summary of a few hundred bytes).
pub const MAX_REALISATIONS: usize = 1_000_000;
/// p2's Euler–Maruyama step, s (§4.2), used by [`RollEnsemble::p2`] and by the assessment's
/// work budget.
pub const P2_DT_S: f64 = 0.001;
/// Realisations run in parallel before they are folded into the totals.
const BLOCK: usize = 256;

/// How the filter part of each path starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FilterStart {
    /// A draw from the filter's stationary distribution (p2 §4.2), from the path's own
    /// stream: the excitation is stationary from t = 0.
    #[default]
    Stationary,
    /// Every filter state at 0: the excitation builds up from rest over the filter's
    /// correlation time (tens of seconds for p2's filter).
    AtRest,
}

/// Which statistics the observations of a [`RollEnsemble`] keep. The roll's moments, its
/// largest value, the threshold entries and the trace are always kept.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Observables {
    /// Everything: also the moments of X2 (roll rate) and X3 (effective elevation), the roll
    /// powers Σ X1ᵏ and the pooled roll histogram (the default).
    #[default]
    All,
    /// Only what is always kept: the moments of X2 and X3 stay empty, the roll powers zero and
    /// the histogram empty. For a caller that needs only the roll statistics (`pararoll
    /// simulate`'s summary): the rest is most of the cost when every step is observed.
    RollOnly,
}

/// An ensemble of roll + filter paths: the filter starts as `filter_start` says (by default
/// from its stationary distribution), roll at `initial_roll_rad` with rate
/// `initial_roll_rate_rad_s` (p2 §4.2: 5° and 0), plus, with `start_spread_rad` > 0, a random
/// perturbation drawn from the path's own stream; the paths run `burn_in_s` unobserved, then
/// `duration_s` observed every `record_every` steps (at t = burn_in + k · record_every ·
/// dt_s, k ≥ 1). Threshold entries are also declustered into exceedance clusters: an entry
/// starts a new cluster when the roll has stayed within the threshold for longer than
/// `decluster_gap_s` (runs declustering).
#[derive(Debug, Clone, PartialEq)]
pub struct RollEnsemble {
    /// Number of realisations; realisation i uses the generator of (seed, i).
    pub realisations: usize,
    /// Master seed.
    pub seed: u64,
    /// Length of each path, s.
    pub duration_s: f64,
    /// Euler–Maruyama step, s.
    pub dt_s: f64,
    /// Steps between observations.
    pub record_every: usize,
    /// Initial roll, rad.
    pub initial_roll_rad: f64,
    /// Initial roll rate, rad/s.
    pub initial_roll_rate_rad_s: f64,
    /// Standard deviation of a random roll start, rad (0: the fixed start above). Each path
    /// adds σ z1 to its roll and ω0 σ z2 to its rate, z1 and z2 standard normals drawn from
    /// its own stream after the filter's start: a small disturbance of both signs, so that
    /// the start keeps the φ → −φ symmetry of the stationary law.
    pub start_spread_rad: f64,
    /// Time simulated before the first observation, s (0: observe from the start). A burn-in
    /// of several of the system's slowest time constants lets the start's memory decay.
    pub burn_in_s: f64,
    /// Run length of the declustering, s: an entry into |φ| > c after at least this long
    /// within c starts a new cluster. `None`: two natural roll periods, 2 · 2π/ω0 (in a burst
    /// of parametric roll |φ| passes c every half period).
    pub decluster_gap_s: Option<f64>,
    /// How the filter starts.
    pub filter_start: FilterStart,
    /// Roll thresholds c, rad: entries of |φ| into (c, ∞) are counted at the observations.
    pub thresholds_rad: Vec<f64>,
    /// Spacing of the roll trace kept from realisation 0, in steps; `None` keeps none.
    pub trace_every: Option<usize>,
    /// SIMD instructions to step with; the result is the same bits at every level.
    pub simd: SimdLevel,
    /// Which statistics the observations keep (default all).
    pub observables: Observables,
}

impl RollEnsemble {
    /// p2's set-up: dt = 0.001 s, observed every 20 steps (0.02 s), roll starting at 5°, no
    /// burn-in (p2 §4.2).
    pub fn p2(realisations: usize, duration_s: f64, seed: u64) -> Self {
        Self {
            realisations,
            seed,
            duration_s,
            dt_s: P2_DT_S,
            record_every: 20,
            initial_roll_rad: 5f64.to_radians(),
            initial_roll_rate_rad_s: 0.0,
            start_spread_rad: 0.0,
            burn_in_s: 0.0,
            decluster_gap_s: None,
            filter_start: FilterStart::Stationary,
            thresholds_rad: Vec::new(),
            trace_every: None,
            simd: SimdLevel::Best,
            observables: Observables::All,
        }
    }
}

/// What one path leaves behind.
#[derive(Debug, Clone, PartialEq)]
pub struct RollPath {
    /// Running moments of the observed X1 (roll, rad), X2 (roll rate, rad/s) and X3 (the
    /// filter's first state, the effective elevation, m).
    pub moments: [RunningMoments; 3],
    /// Σ X1ᵏ over the observations, k = 0…6 (k = 0 counts them).
    pub roll_powers: [f64; 7],
    /// Entries into |φ| > c, one count per threshold (every up-crossing of |φ| through c
    /// seen at the observations; a path beyond c at its first observation has not crossed).
    pub entries: Vec<usize>,
    /// Exceedance clusters of |φ| > c, one count per threshold (entries declustered by runs of
    /// [`RollEnsemble::decluster_gap_s`]).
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
    /// E\[X1ᵏ\], k = 1…6, over all observations of all paths (rad^k).
    pub fn raw_roll_moments(&self) -> [f64; 6] {
        let count: f64 = self.paths.iter().map(|p| p.roll_powers[0]).sum();
        std::array::from_fn(|k| {
            self.paths.iter().map(|p| p.roll_powers[k + 1]).sum::<f64>() / count
        })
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

    /// Appends the paths of `other` (later realisations of the same ensemble) and pools its
    /// histogram.
    pub fn extend(&mut self, other: RollEnsembleResult) {
        self.histogram.merge(&other.histogram);
        self.paths.extend(other.paths);
    }
}

fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    allowed: &'static str,
) -> Result<(), AssessError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(AssessError::OutOfRange {
            name,
            value,
            allowed,
        })
    }
}

impl RollEnsemble {
    /// Observed steps per path (after the burn-in).
    pub fn steps(&self) -> usize {
        pararoll_integrate::whole_steps(self.duration_s, self.dt_s)
    }

    /// Unobserved steps of the burn-in per path.
    pub fn burn_in_steps(&self) -> usize {
        (self.burn_in_s / self.dt_s).round() as usize
    }

    /// The run length of the declustering, s, for `model` ([`RollEnsemble::decluster_gap_s`]).
    pub fn decluster_gap_for(&self, model: &RollModel) -> f64 {
        self.decluster_gap_s
            .unwrap_or(2.0 * std::f64::consts::TAU / model.omega0())
    }

    /// Checks the set-up and its size against [`MAX_PATH_STEPS`] and [`MAX_REALISATIONS`]
    /// before any work.
    ///
    /// # Errors
    /// [`AssessError::OutOfRange`] naming the field; [`AssessError::TooMuchWork`].
    pub fn validate(&self) -> Result<(), AssessError> {
        check("dt_s", self.dt_s, self.dt_s > 0.0, "(0, inf) s")?;
        check(
            "duration_s",
            self.duration_s,
            self.duration_s >= self.dt_s * self.record_every.max(1) as f64,
            "at least one observation (record_every × dt_s) s",
        )?;
        check(
            "initial_roll_rad",
            self.initial_roll_rad,
            self.initial_roll_rad.abs() < PI,
            "(-π, π) rad",
        )?;
        check(
            "initial_roll_rate_rad_s",
            self.initial_roll_rate_rad_s,
            true,
            "any finite rate, rad/s",
        )?;
        check(
            "start_spread_rad",
            self.start_spread_rad,
            (0.0..0.5).contains(&self.start_spread_rad),
            "[0, 0.5) rad",
        )?;
        check(
            "burn_in_s",
            self.burn_in_s,
            self.burn_in_s >= 0.0,
            "[0, inf) s",
        )?;
        if let Some(gap) = self.decluster_gap_s {
            check("decluster_gap_s", gap, gap >= 0.0, "[0, inf) s, or none")?;
        }
        if self.record_every == 0 {
            return Err(AssessError::OutOfRange {
                name: "record_every",
                value: 0.0,
                allowed: "1 or more steps",
            });
        }
        if self.trace_every == Some(0) {
            return Err(AssessError::OutOfRange {
                name: "trace_every",
                value: 0.0,
                allowed: "1 or more steps, or none",
            });
        }
        for c in &self.thresholds_rad {
            check("thresholds_rad", *c, *c > 0.0 && *c < PI, "(0, π) rad")?;
        }
        if self.realisations == 0 || self.realisations > MAX_REALISATIONS {
            return Err(AssessError::TooMuchWork {
                what: "realisations",
                requested: self.realisations as f64,
                limit: MAX_REALISATIONS as f64,
                hint: "at least 1; run larger ensembles as shards",
            });
        }
        let path_steps =
            self.realisations as f64 * ((self.duration_s + self.burn_in_s) / self.dt_s);
        if !(path_steps <= MAX_PATH_STEPS) {
            return Err(AssessError::TooMuchWork {
                what: "path-steps (realisations × (burn_in_s + duration_s) / dt_s)",
                requested: path_steps,
                limit: MAX_PATH_STEPS,
                hint: "fewer or shorter realisations, or shards",
            });
        }
        Ok(())
    }

    /// Runs the ensemble of `model` driven by `filter` (the 8-state system of p2 eq 20),
    /// [`LANES`] paths at a time in lockstep (SIMD, dispatched at run time to the widest
    /// instructions the CPU has). Every path keeps its own generator, so the result is
    /// bit-identical for any thread count, any lane width and any dispatch level, and equal to
    /// stepping each path alone. `progress(done, total)` after each group of paths.
    ///
    /// # Errors
    /// As [`RollEnsemble::validate`]; [`AssessError::Ship`] or [`AssessError::Filter`] for a
    /// filter that is not 6th order or not stable; [`AssessError::BlownUp`] when a path
    /// leaves |φ| ≤ π (or turns non-finite) at an observation.
    pub fn run(
        &self,
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<RollEnsembleResult, AssessError> {
        let all: Vec<usize> = (0..self.realisations).collect();
        self.run_realisations(&all, model, filter, progress)
    }

    /// As [`RollEnsemble::run`] for the realisations `shard`, `shard + shards`, … only (the
    /// partial ensemble of a batch job); each path's results are those of the full run, and
    /// the result's paths are in that order. The histogram pools the shard's paths.
    ///
    /// # Errors
    /// As [`RollEnsemble::run`]; [`AssessError::OutOfRange`] unless shard < shards.
    pub fn run_shard(
        &self,
        shard: usize,
        shards: usize,
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<RollEnsembleResult, AssessError> {
        if shard >= shards {
            return Err(AssessError::OutOfRange {
                name: "shard",
                value: shard as f64,
                allowed: "below the number of shards",
            });
        }
        let mine: Vec<usize> = (shard..self.realisations).step_by(shards).collect();
        self.run_realisations(&mine, model, filter, progress)
    }

    /// As [`RollEnsemble::run`] for the realisations `range` only (within `0..realisations`),
    /// each path as in the full run: the way an adaptive protocol adds paths to an ensemble
    /// it has already run.
    ///
    /// # Errors
    /// As [`RollEnsemble::run`]; [`AssessError::OutOfRange`] for a range beyond
    /// `realisations` or empty.
    pub fn run_range(
        &self,
        range: std::ops::Range<usize>,
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<RollEnsembleResult, AssessError> {
        if range.is_empty() || range.end > self.realisations {
            return Err(AssessError::OutOfRange {
                name: "realisation range end",
                value: range.end as f64,
                allowed: "a non-empty range within 0..realisations",
            });
        }
        let mine: Vec<usize> = range.collect();
        self.run_realisations(&mine, model, filter, progress)
    }

    /// The start of one path from its stream `rng`: the filter's (stationary or at rest), then
    /// the roll's, with the random spread drawn after the filter so that a spread of 0 leaves
    /// every earlier result as it was.
    fn start_state(
        &self,
        rng: &mut PathRng,
        stationary: &StationarySampler,
        normal: &Ziggurat,
        omega0: f64,
    ) -> [f64; ROLL_FILTER_STATES] {
        let y0 = match self.filter_start {
            FilterStart::Stationary => Some(stationary.sample(rng)),
            FilterStart::AtRest => None,
        };
        let (roll, rate, spread) = (
            self.initial_roll_rad,
            self.initial_roll_rate_rad_s,
            self.start_spread_rad,
        );
        let (phi0, rate0) = if spread > 0.0 {
            let z1 = normal.sample(rng);
            let z2 = normal.sample(rng);
            (roll + spread * z1, rate + omega0 * spread * z2)
        } else {
            (roll, rate)
        };
        RollFilterSde::<ROLL_FILTER_STATES>::state(
            phi0,
            rate0,
            y0.as_ref().map_or(&[], |y| y.as_slice()),
        )
    }

    /// The ensemble restricted to the realisations `indices` (ascending, below
    /// `realisations`), in lockstep groups of [`LANES`].
    fn run_realisations(
        &self,
        indices: &[usize],
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<RollEnsembleResult, AssessError> {
        self.validate()?;
        let sde: RollFilterSde<'_, ROLL_FILTER_STATES> = RollFilterSde::new(model, filter)?;
        let stationary = StationarySampler::new(filter)?;
        let (steps, every, dt) = (self.steps(), self.record_every, self.dt_s);
        let sqrt_dt = SdeStepper::new(SdeScheme::EulerMaruyama, dt)?.dt_s().sqrt();
        let (arch, normal) = (self.simd.arch()?, Ziggurat::new());
        let (omega0, gap_s) = (model.omega0(), self.decluster_gap_for(model));
        let lowest_threshold_rad = self
            .thresholds_rad
            .iter()
            .fold(f64::INFINITY, |a, &c| a.min(c));
        let group = |g: usize, _: &mut _| -> Vec<(RollPath, RollHistogram, Option<f64>)> {
            let first = g * LANES;
            let live = (indices.len() - first).min(LANES);
            // Lanes past the live ones repeat a live path; their results are dropped.
            let index = |l: usize| indices[first + l % live] as u64;
            let mut paths: [PathRng; LANES] =
                std::array::from_fn(|l| PathRng::new(self.seed, index(l)));
            let starts: [[f64; ROLL_FILTER_STATES]; LANES] = std::array::from_fn(|l| {
                self.start_state(&mut paths[l], &stationary, &normal, omega0)
            });
            let mut observers: Vec<PathObserver> = (0..live)
                .map(|l| PathObserver::new(self, index(l) == 0, gap_s))
                .collect();
            arch.dispatch(LockstepPaths {
                sde: &sde,
                normal,
                paths: &paths,
                starts: &starts,
                observers: &mut observers,
                burn_in_steps: self.burn_in_steps(),
                steps,
                every,
                lowest_threshold_rad,
                dt,
                sqrt_dt,
            });
            observers.into_iter().map(PathObserver::finish).collect()
        };
        let mut blown: Option<(usize, f64)> = None;
        let total = indices.len();
        let tell = |groups_done: usize, _: usize| {
            if let Some(p) = progress {
                p((groups_done * LANES).min(total), total);
            }
        };
        let folded = Ensemble {
            realisations: total.div_ceil(LANES),
            seed: self.seed,
        }
        .run_folded(
            BLOCK / LANES,
            RollEnsembleResult {
                paths: Vec::with_capacity(total),
                histogram: RollHistogram::default(),
            },
            group,
            |acc, g, paths| {
                for (l, (p, h, failed)) in paths.into_iter().enumerate() {
                    if let Some(t_s) = failed {
                        blown.get_or_insert((indices[g * LANES + l], t_s));
                    }
                    acc.histogram.merge(&h);
                    acc.paths.push(p);
                }
            },
            Some(&tell),
        );
        match blown {
            Some((realisation, t_s)) => Err(AssessError::BlownUp { realisation, t_s }),
            None => Ok(folded),
        }
    }
}

/// A group of up to [`LANES`] paths stepped to the end, written as a [`pulp::WithSimd`] whose
/// body is inlined into each dispatch level's `#[target_feature]` function. The paths go in
/// sub-groups of the level's f64 vector width (8 for AVX-512, 4 for AVX2, 1 for scalar), so
/// the 8 states of a sub-group stay in vector registers.
struct LockstepPaths<'s, 'o, 'm> {
    sde: &'s RollFilterSde<'m, ROLL_FILTER_STATES>,
    normal: Ziggurat,
    paths: &'s [PathRng; LANES],
    starts: &'s [[f64; ROLL_FILTER_STATES]; LANES],
    observers: &'o mut [PathObserver<'s>],
    /// Steps before the first observation.
    burn_in_steps: usize,
    /// Observed steps.
    steps: usize,
    every: usize,
    /// The smallest of the spec's thresholds, rad (+∞ without any).
    lowest_threshold_rad: f64,
    dt: f64,
    sqrt_dt: f64,
}

impl pulp::WithSimd for LockstepPaths<'_, '_, '_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) {
        // The observables as a constant of each instance, so that the stepping loop of
        // either has no branch on them (a branch there was measured to cost 1.6 ns per
        // path-step at one observation per step).
        let all = self.observers[0].spec.observables == Observables::All;
        match (S::F64_LANES, all) {
            (8, true) => self.run::<S, 8, true>(simd),
            (8, false) => self.run::<S, 8, false>(simd),
            (4, true) => self.run::<S, 4, true>(simd),
            (4, false) => self.run::<S, 4, false>(simd),
            (2, true) => self.run::<S, 2, true>(simd),
            (2, false) => self.run::<S, 2, false>(simd),
            (1, true) => self.run::<S, 1, true>(simd),
            (1, false) => self.run::<S, 1, false>(simd),
            (_, true) => self.run::<pulp::Scalar, 1, true>(pulp::Scalar),
            (_, false) => self.run::<pulp::Scalar, 1, false>(pulp::Scalar),
        }
    }
}

/// W lanes as one vector of `S` (W equal to its f64 lanes).
#[inline(always)]
fn to_vector<S: pulp::Simd, const W: usize>(lanes: [f64; W]) -> S::f64s {
    pulp::bytemuck::pod_read_unaligned(pulp::bytemuck::cast_slice(&lanes))
}

/// The W lanes of one vector of `S` (W equal to its f64 lanes).
#[inline(always)]
fn to_lanes<S: pulp::Simd, const W: usize>(v: S::f64s) -> [f64; W] {
    let mut lanes = [0.0; W];
    pulp::bytemuck::cast_slice_mut::<f64, u8>(&mut lanes)
        .copy_from_slice(pulp::bytemuck::bytes_of(&v));
    lanes
}

impl LockstepPaths<'_, '_, '_> {
    /// `n` Euler–Maruyama steps of the sub-group's W paths in `x`, normals from `rng`.
    #[inline(always)]
    fn step<S: pulp::Simd, const W: usize>(
        &self,
        simd: S,
        rng: &mut LaneRng<W>,
        x: &mut [S::f64s; ROLL_FILTER_STATES],
        n: usize,
    ) {
        for _ in 0..n {
            let z = to_vector::<S, W>(self.normal.sample_lanes(rng));
            *x = self
                .sde
                .euler_maruyama_simd(simd, x, z, self.dt, self.sqrt_dt);
        }
    }

    /// The random streams and start states of the sub-group of W paths from path `sub` (lanes
    /// past the group's paths repeat its first ones).
    #[inline(always)]
    fn sub_group_start<S: pulp::Simd, const W: usize>(
        &self,
        sub: usize,
    ) -> (LaneRng<W>, [S::f64s; ROLL_FILTER_STATES]) {
        let rng = LaneRng::<W>::from_paths(&std::array::from_fn(|l| {
            self.paths[(sub + l) % LANES].clone()
        }));
        let x = std::array::from_fn(|i| {
            to_vector::<S, W>(std::array::from_fn(|l| self.starts[(sub + l) % LANES][i]))
        });
        (rng, x)
    }

    /// The group in sub-groups of W paths, W the f64 lanes of `S` (the caller's match makes
    /// them equal, so the casts between `[f64; W]` and `S::f64s` hold). Between observations
    /// it steps up to the next observation or trace point by remainders: counting down to the
    /// next point instead was measured slower (4.2 against 3.7 ns per path-step observed every
    /// 20 steps, the state spilled to the stack in the stepping loop). The vectors, the skip
    /// of the threshold checks and the burn-in are described where they are set up.
    #[inline(always)]
    fn run<S: pulp::Simd, const W: usize, const ALL: bool>(self, simd: S) {
        let trace = self.observers[0].trace_every;
        for sub in (0..self.observers.len()).step_by(W) {
            let (mut rng, mut x) = self.sub_group_start::<S, W>(sub);
            let live = (self.observers.len() - sub).min(W);
            // The moments and roll powers of the sub-group's paths in vectors, as long as
            // every live path stays inside |φ| ≤ π; from the first that leaves, each path is
            // observed alone (the vectors handed over first).
            let mut vectors = Some(GroupMoments::new(simd));
            // Whether a live path of the sub-group was beyond a threshold at the last
            // observation: until one is, or one's roll passes the smallest threshold, the
            // per-path threshold checks are skipped (they would change nothing).
            let mut beyond_any = false;
            let lowest = self.lowest_threshold_rad;
            // The burn-in: the same steps, nothing observed (a path that leaves the physical
            // range here is caught at its first observation, where its roll is not finite
            // or beyond π).
            self.step::<S, W>(simd, &mut rng, &mut x, self.burn_in_steps);
            let half = self.steps / 2;
            let mut done = 0;
            while done < self.steps {
                // Steps up to the next observation or trace point, then those.
                let mut run = (self.every - done % self.every).min(self.steps - done);
                if let Some(t) = trace.filter(|_| sub == 0) {
                    run = run.min(t - done % t);
                }
                self.step::<S, W>(simd, &mut rng, &mut x, run);
                done += run;
                let phi = to_lanes::<S, W>(x[0]);
                if done % self.every == 0 {
                    let t_s = (self.burn_in_steps + done) as f64 * self.dt;
                    let second = done > half;
                    // Lanes past the live ones repeat live paths, so the largest |φ| over all
                    // lanes is that of the live ones (used only when every one is inside).
                    let inside = phi[..live]
                        .iter()
                        .fold(true, |all, p| all & (p.abs() <= PI));
                    let peak = simd.reduce_max_f64s(simd.abs_f64s(x[0]));
                    match &mut vectors {
                        Some(g) if inside => {
                            g.push(simd, [x[0], x[1], x[2]], ALL, second);
                            let observers = &mut self.observers[sub..sub + live];
                            if ALL {
                                let map = observers[0].histogram.position_map();
                                let (degrees, position) =
                                    GroupMoments::histogram_positions(simd, x[0], map);
                                let (degrees, position) =
                                    (to_lanes::<S, W>(degrees), to_lanes::<S, W>(position));
                                for (l, o) in observers.iter_mut().enumerate() {
                                    o.histogram.add_degrees_at(degrees[l], position[l]);
                                }
                            }
                            if beyond_any || peak > lowest {
                                beyond_any = false;
                                for (o, p) in observers.iter_mut().zip(phi) {
                                    beyond_any |= o.observe_thresholds(p, t_s);
                                }
                            }
                        }
                        _ => {
                            if let Some(g) = vectors.take() {
                                g.hand_over(&mut self.observers[sub..sub + live]);
                            }
                            let rate = to_lanes::<S, W>(x[1]);
                            let y = to_lanes::<S, W>(x[2]);
                            for l in 0..live {
                                self.observers[sub + l].observe(phi[l], rate[l], y[l], t_s, second);
                            }
                        }
                    }
                }
                if sub == 0 && trace.is_some_and(|t| done % t == 0) {
                    self.observers[0].trace(phi[0]);
                }
            }
            if let Some(g) = vectors {
                g.hand_over(&mut self.observers[sub..sub + live]);
            }
        }
    }
}

/// Paths in one group of [`RollEnsemble::run`] (one AVX-512 register of f64, two AVX2 ones);
/// the arithmetic of each path does not depend on how many share a vector.
pub const LANES: usize = 8;
