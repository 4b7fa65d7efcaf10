//! The Monte Carlo of the roll + filter system (p2 eq 20): an ensemble of 8-state Itô paths by
//! Euler–Maruyama in SIMD lanes, each observed at a fixed spacing by plug-in observers
//! ([`LaneObserver`]: by default its moments, roll histogram, entries into |φ| > c and largest
//! roll), and folded in index order in streaming memory.

use pararoll_filter::{LinearFilter, StationarySampler};
use pararoll_integrate::{Ensemble, LaneRng, PathRng, SdeScheme, SdeStepper, Ziggurat};
use pararoll_ship::{RollFilterSde, RollModel};

use crate::lane_observer::{LaneObserver, LaneWatch, to_lanes, to_vector};
use crate::moment_observers::{RollPowersObserver, RollSummaryObserver, StateMomentsObserver};
use crate::roll_ensemble_params::{FilterStart, RollEnsembleParams};
use crate::roll_ensemble_result::{RollEnsembleResult, RollPathObservers};
use crate::roll_histogram::RollHistogramObserver;
use crate::roll_trace_observer::RollTraceObserver;
use crate::threshold_observer::ThresholdObserver;
use crate::{AssessError, ROLL_FILTER_STATES};

/// Realisations run in parallel before they are folded into the totals.
const BLOCK: usize = 256;

/// An ensemble of roll + filter paths with checked settings ([`RollEnsembleParams`], which it
/// derefs to for reading): made only by [`RollEnsembleParams::check`], so a run never meets a
/// setting out of its range.
///
/// ```
/// use pararoll_assess::RollEnsembleParams;
/// let ensemble = RollEnsembleParams::p2(8, 60.0, 1).check()?;
/// assert_eq!(ensemble.steps(), 60_000);
/// let bad = RollEnsembleParams { dt_s: -1.0, ..ensemble.params().clone() };
/// assert!(bad.check().unwrap_err().to_string().contains("dt_s"));
/// # Ok::<(), pararoll_assess::AssessError>(())
/// ```
///
/// An unchecked ensemble cannot be made:
/// ```compile_fail,E0423
/// use pararoll_assess::{RollEnsemble, RollEnsembleParams};
/// let _unchecked = RollEnsemble(RollEnsembleParams::p2(8, 60.0, 1));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RollEnsemble(pub(crate) RollEnsembleParams);

impl std::ops::Deref for RollEnsemble {
    type Target = RollEnsembleParams;

    fn deref(&self) -> &RollEnsembleParams {
        &self.0
    }
}

impl RollEnsemble {
    /// The settings, to derive another ensemble from (`RollEnsembleParams { realisations: 8,
    /// ..ensemble.params().clone() }.check()`).
    pub fn params(&self) -> &RollEnsembleParams {
        &self.0
    }

    /// Observed steps per path (after the burn-in).
    pub fn steps(&self) -> usize {
        pararoll_integrate::whole_steps(self.duration_s, self.dt_s)
    }

    /// The observed exposure of the whole ensemble, h: realisations × `duration_s` (the
    /// burn-in excluded), the time over which its threshold entries are counted.
    pub fn exposure_h(&self) -> f64 {
        self.realisations as f64 * self.duration_s / 3600.0
    }

    /// Unobserved steps of the burn-in per path.
    pub fn burn_in_steps(&self) -> usize {
        (self.burn_in_s / self.dt_s).round() as usize
    }

    /// The time step against `model`'s time scale: at most a twentieth of its natural roll
    /// period, beyond which a step resolves no roll cycle and a run returns numbers that are the
    /// step's, not the ship's (or reports a capsize).
    ///
    /// # Errors
    /// [`AssessError::Config`] naming `dt_s`.
    pub fn check_step_for(&self, model: &RollModel) -> Result<(), AssessError> {
        let period_s = std::f64::consts::TAU / model.omega0();
        if self.dt_s > period_s / 20.0 {
            return Err(AssessError::Config(format!(
                "dt_s = {} s: allowed at most a twentieth of the roll period ({:.4} s for this \
                 ship's {:.3} s)",
                self.dt_s,
                period_s / 20.0,
                period_s
            )));
        }
        Ok(())
    }

    /// The run length of the declustering, s, for `model` ([`RollEnsembleParams::decluster_gap_s`]).
    pub fn decluster_gap_for(&self, model: &RollModel) -> f64 {
        self.decluster_gap_s
            .unwrap_or(2.0 * std::f64::consts::TAU / model.omega0())
    }

    /// The standard observers of [`RollEnsemble::run`] for `model`: the roll's summary, the
    /// moments of X2 and X3, the roll's power sums, the histogram, the thresholds and the trace.
    pub fn observers(&self, model: &RollModel) -> RollPathObservers {
        (
            RollSummaryObserver,
            StateMomentsObserver::RATE_AND_ELEVATION,
            RollPowersObserver,
            RollHistogramObserver,
            ThresholdObserver::new(self, model),
            RollTraceObserver,
        )
    }

    /// Runs the ensemble of `model` driven by `filter` (the 8-state system of p2 eq 20) with
    /// the standard observers ([`RollEnsemble::observers`]), [`LANES`] paths at a time in
    /// lockstep (SIMD, dispatched at run time to the widest instructions the CPU has). Every
    /// path keeps its own generator, so the result is bit-identical for any thread count, any
    /// lane width and any dispatch level, and equal to stepping each path alone.
    /// `progress(done, total)` after each group of paths.
    ///
    /// # Errors
    /// As [`RollEnsemble::fold_with`].
    pub fn run(
        &self,
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<RollEnsembleResult, AssessError> {
        self.run_standard(&Realisations::All, model, filter, progress)
    }

    /// As [`RollEnsemble::run`] for the realisations `shard`, `shard + shards`, … only (the
    /// partial ensemble of a batch job); each path's results are those of the full run, and
    /// the result's paths are in that order. The histogram pools the shard's paths.
    ///
    /// # Errors
    /// As [`RollEnsemble::fold_with`].
    pub fn run_shard(
        &self,
        shard: usize,
        shards: usize,
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<RollEnsembleResult, AssessError> {
        let which = Realisations::Shard { shard, shards };
        self.run_standard(&which, model, filter, progress)
    }

    /// As [`RollEnsemble::run`] for the realisations `range` only (within `0..realisations`),
    /// each path as in the full run: the way an adaptive protocol adds paths to an ensemble
    /// it has already run.
    ///
    /// # Errors
    /// As [`RollEnsemble::fold_with`].
    pub fn run_range(
        &self,
        range: std::ops::Range<usize>,
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<RollEnsembleResult, AssessError> {
        self.run_standard(&Realisations::Range(range), model, filter, progress)
    }

    fn run_standard(
        &self,
        which: &Realisations,
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<RollEnsembleResult, AssessError> {
        let observers = self.observers(model);
        let empty = RollEnsembleResult::empty();
        self.fold_with(
            which,
            &observers,
            model,
            filter,
            progress,
            empty,
            |acc, _, p| acc.push(p),
        )
    }

    /// Runs the realisations `which` of the ensemble with the observers `observer` (a
    /// [`LaneObserver`], or a tuple of them) and returns each path's result in index order.
    /// For a large ensemble whose per-path results are big, [`RollEnsemble::fold_with`] folds
    /// them as they come instead.
    ///
    /// # Errors
    /// As [`RollEnsemble::fold_with`].
    pub fn run_with<O: LaneObserver>(
        &self,
        which: &Realisations,
        observer: &O,
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<Vec<O::Path>, AssessError> {
        self.fold_with(
            which,
            observer,
            model,
            filter,
            progress,
            Vec::new(),
            |acc, _, p| acc.push(p),
        )
    }

    /// Runs the realisations `which` of the ensemble of `model` driven by `filter` with the
    /// observers `observer`, in lockstep groups of [`LANES`] paths, and folds each path's
    /// result into `accumulator` in index order, `fold(accumulator, realisation, result)`, a
    /// block of paths at a time (streaming memory). Bit-identical for any thread count, lane
    /// width, dispatch level and sharding, as long as the observers' results depend on their
    /// own path only.
    ///
    /// # Errors
    /// [`AssessError::Config`] naming `dt_s` for a step over a twentieth of the roll period
    /// ([`RollEnsemble::check_step_for`]); [`AssessError::OutOfRange`] for a shard not below the
    /// number of shards, or a range that is empty or beyond `realisations`;
    /// [`AssessError::Ship`] or [`AssessError::Filter`] for a filter that is not 6th order or
    /// not stable; [`AssessError::BlownUp`] when a path leaves |φ| ≤ π (or turns non-finite) at
    /// an observation, naming the lowest such realisation (`fold` has then been called with
    /// the other paths' results, and the accumulator is dropped); [`AssessError::Config`] for
    /// an observer whose [`LaneObserver::finish`] returns another number of results than paths.
    #[allow(clippy::too_many_arguments)]
    pub fn fold_with<O: LaneObserver, A>(
        &self,
        which: &Realisations,
        observer: &O,
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
        accumulator: A,
        mut fold: impl FnMut(&mut A, usize, O::Path),
    ) -> Result<A, AssessError> {
        self.check_step_for(model)?;
        let indices = which.indices(self.realisations)?;
        let sde: RollFilterSde<'_, ROLL_FILTER_STATES> = RollFilterSde::new(model, filter)?;
        let stationary = StationarySampler::new(filter)?;
        let lockstep = self.lockstep(&sde)?;
        let arch = self.simd.arch()?;
        let group = |g: usize, _: &mut _| -> Vec<(O::Path, Option<f64>)> {
            let first = g * LANES;
            let live = (indices.len() - first).min(LANES);
            let mine = &indices[first..first + live];
            let (paths, starts) = self.group_start(mine, &stationary, &lockstep.normal, model);
            arch.dispatch(LockstepPaths {
                lockstep: lockstep.clone(),
                observer,
                paths: &paths,
                starts: &starts,
                realisations: &indices[first..first + live],
            })
        };
        let mut blown: Option<(usize, f64)> = None;
        let mut miscounted: Option<(usize, usize)> = None;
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
            accumulator,
            group,
            |acc, g, paths| {
                let live = (total - g * LANES).min(LANES);
                if paths.len() != live {
                    miscounted.get_or_insert((paths.len(), live));
                    return;
                }
                for (l, (p, failed)) in paths.into_iter().enumerate() {
                    let realisation = indices[g * LANES + l];
                    if let Some(t_s) = failed {
                        blown.get_or_insert((realisation, t_s));
                    }
                    fold(acc, realisation, p);
                }
            },
            Some(&tell),
        );
        if let Some((got, live)) = miscounted {
            return Err(AssessError::Config(format!(
                "the observer returned {got} results for a group of {live} paths: \
                 LaneObserver::finish must return one per live path"
            )));
        }
        match blown {
            Some((realisation, t_s)) => Err(AssessError::BlownUp { realisation, t_s }),
            None => Ok(folded),
        }
    }

    /// The shared set-up of a run of `sde`: the normals and the time grid.
    fn lockstep<'s, 'm>(
        &self,
        sde: &'s RollFilterSde<'m, ROLL_FILTER_STATES>,
    ) -> Result<Lockstep<'s, 'm>, AssessError> {
        Ok(Lockstep {
            sde,
            normal: Ziggurat::new(),
            burn_in_steps: self.burn_in_steps(),
            steps: self.steps(),
            every: self.record_every,
            trace_every: self.trace_every,
            dt: self.dt_s,
            sqrt_dt: SdeStepper::new(SdeScheme::EulerMaruyama, self.dt_s)?
                .dt_s()
                .sqrt(),
        })
    }

    /// The streams and start states of a group's [`LANES`] lanes, the group's realisations
    /// `live` first (lanes past them repeat its paths; their results are dropped).
    fn group_start(
        &self,
        live: &[usize],
        stationary: &StationarySampler,
        normal: &Ziggurat,
        model: &RollModel,
    ) -> ([PathRng; LANES], [[f64; ROLL_FILTER_STATES]; LANES]) {
        let index = |l: usize| live[l % live.len()];
        let mut paths: [PathRng; LANES] =
            std::array::from_fn(|l| PathRng::new(self.seed, index(l) as u64));
        let starts = std::array::from_fn(|l| {
            self.start_state(&mut paths[l], stationary, normal, model.omega0())
        });
        (paths, starts)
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
}

/// Which realisations of a [`RollEnsemble`] a run steps; realisation i is the same path in
/// every selection.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Realisations {
    /// All of them, `0..realisations`.
    All,
    /// `shard`, `shard + shards`, … (the partial ensemble of one of `shards` batch jobs).
    Shard {
        /// This job's index, below `shards`.
        shard: usize,
        /// Number of jobs.
        shards: usize,
    },
    /// A non-empty range within `0..realisations` (an adaptive protocol's added paths).
    Range(std::ops::Range<usize>),
}

impl Realisations {
    /// The selected realisations of an ensemble of `realisations`, ascending.
    fn indices(&self, realisations: usize) -> Result<Vec<usize>, AssessError> {
        match self {
            Self::All => Ok((0..realisations).collect()),
            Self::Shard { shard, shards } if shard < shards => {
                Ok((*shard..realisations).step_by(*shards).collect())
            }
            Self::Shard { shard, .. } => Err(AssessError::OutOfRange {
                name: "shard",
                value: *shard as f64,
                allowed: "below the number of shards",
            }),
            Self::Range(r) if !r.is_empty() && r.end <= realisations => Ok(r.clone().collect()),
            Self::Range(r) => Err(AssessError::OutOfRange {
                name: "realisation range end",
                value: r.end as f64,
                allowed: "a non-empty range within 0..realisations",
            }),
        }
    }
}

/// What every group of a run shares: the system, the normals and the time grid, copied into
/// each group's [`LockstepPaths`] (read through a reference instead, the stepping loop was
/// measured 5 % slower at AVX2: 6.8 against 6.4 ns per path-step).
#[derive(Clone)]
struct Lockstep<'s, 'm> {
    sde: &'s RollFilterSde<'m, ROLL_FILTER_STATES>,
    normal: Ziggurat,
    /// Steps before the first observation.
    burn_in_steps: usize,
    /// Observed steps.
    steps: usize,
    /// Steps between observations.
    every: usize,
    /// Steps between trace points of realisation 0 (`None`: no trace).
    trace_every: Option<usize>,
    dt: f64,
    sqrt_dt: f64,
}

/// A group of up to [`LANES`] paths stepped to the end and observed by `observer`, written as
/// a [`pulp::WithSimd`] whose body is inlined into each dispatch level's `#[target_feature]`
/// function. The paths go in sub-groups of the level's f64 vector width (8 for AVX-512, 4 for
/// AVX2, 1 for scalar), so the 8 states of a sub-group stay in vector registers.
struct LockstepPaths<'s, 'm, O> {
    lockstep: Lockstep<'s, 'm>,
    observer: &'s O,
    paths: &'s [PathRng; LANES],
    starts: &'s [[f64; ROLL_FILTER_STATES]; LANES],
    /// The group's live paths' realisations (the first `live` lanes).
    realisations: &'s [usize],
}

impl<O: LaneObserver> pulp::WithSimd for LockstepPaths<'_, '_, O> {
    /// Each live path's result and the time it left |φ| ≤ π, if it did.
    type Output = Vec<(O::Path, Option<f64>)>;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) -> Self::Output {
        match S::F64_LANES {
            8 => self.run::<S, 8>(simd),
            4 => self.run::<S, 4>(simd),
            2 => self.run::<S, 2>(simd),
            1 => self.run::<S, 1>(simd),
            _ => self.run::<pulp::Scalar, 1>(pulp::Scalar),
        }
    }
}

impl<O: LaneObserver> LockstepPaths<'_, '_, O> {
    /// `n` Euler–Maruyama steps of the sub-group's W paths in `x`, normals from `rng`.
    #[inline(always)]
    fn step<S: pulp::Simd, const W: usize>(
        &self,
        simd: S,
        rng: &mut LaneRng<W>,
        x: &mut [S::f64s; ROLL_FILTER_STATES],
        n: usize,
    ) {
        let l = &self.lockstep;
        for _ in 0..n {
            let z = to_vector::<S, W>(l.normal.sample_lanes(rng));
            *x = l.sde.euler_maruyama_simd(simd, x, z, l.dt, l.sqrt_dt);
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
    /// 20 steps, the state spilled to the stack in the stepping loop). The burn-in takes the
    /// same steps with nothing observed: a path that leaves the physical range there is caught
    /// at its first observation, where its roll is not finite or beyond π. From the first
    /// observation at which a live path is outside |φ| ≤ π, the sub-group is only stepped, to
    /// find when its other paths leave (the run fails, and the observers' results are
    /// dropped).
    #[inline(always)]
    fn run<S: pulp::Simd, const W: usize>(self, simd: S) -> Vec<(O::Path, Option<f64>)> {
        let l = &self.lockstep;
        let mut results = Vec::with_capacity(self.realisations.len());
        for sub in (0..self.realisations.len()).step_by(W) {
            let (mut rng, mut x) = self.sub_group_start::<S, W>(sub);
            let live = (self.realisations.len() - sub).min(W);
            let mut group = self
                .observer
                .start(simd, &self.realisations[sub..sub + live]);
            let trace = l
                .trace_every
                .filter(|_| sub == 0 && self.realisations[0] == 0);
            let mut watch = LaneWatch::<W>::new(live);
            self.step::<S, W>(simd, &mut rng, &mut x, l.burn_in_steps);
            let half = l.steps / 2;
            let mut done = 0;
            while done < l.steps {
                // Steps up to the next observation or trace point, then those.
                let mut run = (l.every - done % l.every).min(l.steps - done);
                if let Some(t) = trace {
                    run = run.min(t - done % t);
                }
                self.step::<S, W>(simd, &mut rng, &mut x, run);
                done += run;
                if done % l.every == 0 {
                    let t_s = (l.burn_in_steps + done) as f64 * l.dt;
                    // The observers see a copy: with `x` itself borrowed, the state was kept
                    // in memory through the stepping loop (10 % slower at scalar).
                    let state = x;
                    watch.observe(simd, self.observer, &mut group, &state, t_s, done > half);
                }
                if watch.intact && trace.is_some_and(|t| done % t == 0) {
                    self.observer.trace(&mut group, to_lanes::<S, W>(x[0])[0]);
                }
            }
            let paths = self.observer.finish(group, live);
            results.extend(paths.into_iter().zip(watch.left_at_s));
        }
        results
    }
}

/// Paths in one group of [`RollEnsemble::run`] (one AVX-512 register of f64, two AVX2 ones);
/// the arithmetic of each path does not depend on how many share a vector.
pub const LANES: usize = 8;
