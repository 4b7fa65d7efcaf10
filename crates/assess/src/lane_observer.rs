//! The plug-in observers of the lockstep roll ensembles ([`crate::RollEnsemble::run`] driven by
//! the filter, [`crate::RollEnsemble::run_superposition`] by a record): a trait every statistic
//! of a path implements, monomorphised into each SIMD dispatch level's
//! stepping loop, and its tuples, which observe together.

use crate::ROLL_FILTER_STATES;

/// What a sub-group of lockstep paths shows its observers at one observation (every
/// `record_every` steps after the burn-in): W paths side by side, W the f64 lanes of the SIMD
/// level `S`. Only the first `live` lanes hold paths of the sub-group; the others repeat paths
/// of the same group of [`crate::LANES`] (not necessarily of this sub-group), and their
/// results are dropped. Every live lane is inside |φ| ≤ π and finite: a path that leaves is the
/// runner's concern ([`crate::AssessError::BlownUp`]), not an observer's. Only the runner makes
/// one.
#[non_exhaustive]
pub struct LaneObservation<'a, S: pulp::Simd, const W: usize> {
    /// The states of p2 eq 20 (X1 roll in rad, X2 roll rate in rad/s, X3…X8 the filter's states,
    /// X3 the effective elevation in m), one vector of the W paths each. Under a superposition
    /// record X3 is the record's elevation (m) and X4…X8 are 0.
    pub state: &'a [S::f64s; ROLL_FILTER_STATES],
    /// The roll of each lane, rad (the lanes of `state[0]`).
    pub roll_rad: [f64; W],
    /// Lanes that hold paths of the ensemble (1 ≤ live ≤ W).
    pub live: usize,
    /// Which observation this is, from 1 (the first after the burn-in).
    pub observation: usize,
    /// Time from the path's start, s (burn-in included).
    pub t_s: f64,
    /// Whether the observation is in the second half of the path's observations (more than
    /// half of the observed steps done).
    pub second_half: bool,
}

impl<S: pulp::Simd, const W: usize> std::fmt::Debug for LaneObservation<'_, S, W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LaneObservation")
            .field("roll_rad", &self.roll_rad)
            .field("live", &self.live)
            .field("observation", &self.observation)
            .field("t_s", &self.t_s)
            .field("second_half", &self.second_half)
            .finish_non_exhaustive()
    }
}

impl<S: pulp::Simd, const W: usize> LaneObservation<'_, S, W> {
    /// The W lanes of a vector `v` of `S` (for an observer that finishes a computation per
    /// path).
    #[inline(always)]
    pub fn lanes_of(&self, v: S::f64s) -> [f64; W] {
        to_lanes::<S, W>(v)
    }
}

/// W lanes as one vector of `S` (W equal to its f64 lanes, as the runner's dispatch makes it).
#[inline(always)]
pub(crate) fn to_vector<S: pulp::Simd, const W: usize>(lanes: [f64; W]) -> S::f64s {
    pulp::bytemuck::pod_read_unaligned(pulp::bytemuck::cast_slice(&lanes))
}

/// The W lanes of one vector of `S` (W equal to its f64 lanes, as the runner's dispatch makes
/// it).
#[inline(always)]
pub(crate) fn to_lanes<S: pulp::Simd, const W: usize>(v: S::f64s) -> [f64; W] {
    let mut lanes = [0.0; W];
    pulp::bytemuck::cast_slice_mut::<f64, u8>(&mut lanes)
        .copy_from_slice(pulp::bytemuck::bytes_of(&v));
    lanes
}

/// What a runner knows of a sub-group's paths at its observations: whether every live lane has
/// stayed inside |φ| ≤ π (and finite), and when each lane that left did. Both runners
/// ([`crate::RollEnsemble::run`], [`crate::RollEnsemble::run_superposition`]) show their
/// observations through it, so the two agree on what an observation is and when a path has
/// blown up.
pub(crate) struct LaneWatch<const W: usize> {
    /// Every live lane inside at every observation so far.
    pub(crate) intact: bool,
    /// When each lane was first seen outside, s.
    pub(crate) left_at_s: [Option<f64>; W],
    live: usize,
    observation: usize,
}

impl<const W: usize> LaneWatch<W> {
    /// A sub-group whose first `live` lanes hold paths, before its first observation.
    pub(crate) fn new(live: usize) -> Self {
        Self {
            intact: true,
            left_at_s: [None; W],
            live,
            observation: 0,
        }
    }

    /// One observation at `t_s` (s from the path's start) of the states `state`: shown to
    /// `observer` while every live lane is inside; from the first at which one is not, only
    /// the times at which lanes leave are kept (the run fails, and the observers' results are
    /// dropped).
    #[inline(always)]
    pub(crate) fn observe<S: pulp::Simd, O: LaneObserver>(
        &mut self,
        simd: S,
        observer: &O,
        group: &mut O::Group<S>,
        state: &[S::f64s; ROLL_FILTER_STATES],
        t_s: f64,
        second_half: bool,
    ) {
        self.observation += 1;
        let roll = to_lanes::<S, W>(state[0]);
        let live = &roll[..self.live];
        let inside = live
            .iter()
            .fold(true, |all, p| all & (p.abs() <= std::f64::consts::PI));
        if inside && self.intact {
            let at = LaneObservation {
                state,
                roll_rad: roll,
                live: self.live,
                observation: self.observation,
                t_s,
                second_half,
            };
            observer.observe(simd, group, &at);
        } else if !inside {
            self.intact = false;
            for (left, p) in self.left_at_s.iter_mut().zip(live) {
                if !(p.abs() <= std::f64::consts::PI) {
                    left.get_or_insert(t_s);
                }
            }
        }
    }
}

/// A statistic of each path of a [`crate::RollEnsemble`], observed in SIMD lanes: the runner
/// calls [`LaneObserver::start`] for each sub-group of paths, [`LaneObserver::observe`] at each
/// of its observations, [`LaneObserver::trace`] at the trace points of realisation 0, and
/// [`LaneObserver::finish`] for one result per path. A tuple of observers is an observer whose
/// result is the tuple of their results, so an experiment is a tuple of plug-ins, and each
/// instance is monomorphised into the stepping loop (no dynamic dispatch, no branch on which
/// statistics are kept).
///
/// The runner is deterministic, and an observer must be too: its result for a path may depend
/// only on that path's observations, so that the ensemble is the same bits for any thread
/// count, lane width and sharding. The SIMD types are pulp's, re-exported as
/// [`crate::pulp`].
///
/// A plug-in of its own: the share of each path's observations with |φ| above 2°.
/// ```
/// use pararoll_assess::pulp::Simd;
/// use pararoll_assess::{LaneObservation, LaneObserver, Realisations, RollEnsembleParams};
/// use pararoll_filter::LinearFilter;
/// use pararoll_ship::{GmVariation, Restoring, RollModel};
///
/// struct ShareBeyond2Deg;
///
/// impl LaneObserver for ShareBeyond2Deg {
///     /// Per live lane: (observations beyond 2°, observations).
///     type Group<S: Simd> = Vec<(usize, usize)>;
///     type Path = f64;
///
///     fn start<S: Simd>(&self, _: S, realisations: &[usize]) -> Self::Group<S> {
///         vec![(0, 0); realisations.len()]
///     }
///
///     fn observe<S: Simd, const W: usize>(
///         &self,
///         _: S,
///         counts: &mut Self::Group<S>,
///         at: &LaneObservation<'_, S, W>,
///     ) {
///         for ((beyond, all), phi) in counts.iter_mut().zip(&at.roll_rad) {
///             *beyond += usize::from(phi.abs() > 2f64.to_radians());
///             *all += 1;
///         }
///     }
///
///     fn finish<S: Simd>(&self, counts: Self::Group<S>, _: usize) -> Vec<f64> {
///         counts.iter().map(|&(b, n)| b as f64 / n as f64).collect()
///     }
/// }
///
/// let model = RollModel::new(
///     3.64e-3, 4.25, std::f64::consts::TAU / 25.1, 1.965,
///     Restoring::OddPolynomial([0.922, 2.717, -4.768, 2.326, -0.390]),
///     GmVariation::Polynomial(vec![0.507, 0.037, -0.0095, -0.0031]),
/// )?;
/// let filter = LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459)?;
/// let ensemble = RollEnsembleParams::p2(4, 60.0, 7).check()?;
/// let shares = ensemble.run_with(&Realisations::All, &ShareBeyond2Deg, &model, &filter, None)?;
/// assert_eq!(shares.len(), 4);
/// assert!(shares.iter().all(|s| (0.0..=1.0).contains(s)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub trait LaneObserver: Sync {
    /// The accumulators of one sub-group of paths at SIMD level `S` (vectors of W lanes, or
    /// per-lane values).
    type Group<S: pulp::Simd>;
    /// What one path leaves behind.
    type Path: Send;

    /// Empty accumulators for a sub-group whose live lanes are the realisations
    /// `realisations` (in lane order).
    fn start<S: pulp::Simd>(&self, simd: S, realisations: &[usize]) -> Self::Group<S>;

    /// Observes the sub-group at one observation.
    fn observe<S: pulp::Simd, const W: usize>(
        &self,
        simd: S,
        group: &mut Self::Group<S>,
        at: &LaneObservation<'_, S, W>,
    );

    /// Realisation 0's roll `roll_rad` (rad) at a trace point (every
    /// [`crate::RollEnsembleParams::trace_every`] steps after the burn-in), called on the
    /// sub-group that holds realisation 0 in its first lane. Nothing by default.
    #[inline(always)]
    fn trace<S: pulp::Simd>(&self, group: &mut Self::Group<S>, roll_rad: f64) {
        let _ = (group, roll_rad);
    }

    /// The results of the sub-group's `live` paths, in lane order: exactly `live` of them (a
    /// run whose observer returns another number fails with [`crate::AssessError::Config`]).
    fn finish<S: pulp::Simd>(&self, group: Self::Group<S>, live: usize) -> Vec<Self::Path>;
}

/// Tuples of observers observe together; their result is the tuple of results.
macro_rules! tuple_observer {
    ($($name:ident $index:tt),+) => {
        impl<$($name: LaneObserver),+> LaneObserver for ($($name,)+) {
            type Group<S: pulp::Simd> = ($($name::Group<S>,)+);
            type Path = ($($name::Path,)+);

            #[inline(always)]
            fn start<S: pulp::Simd>(&self, simd: S, realisations: &[usize]) -> Self::Group<S> {
                ($(self.$index.start(simd, realisations),)+)
            }

            #[inline(always)]
            fn observe<S: pulp::Simd, const W: usize>(
                &self,
                simd: S,
                group: &mut Self::Group<S>,
                at: &LaneObservation<'_, S, W>,
            ) {
                $(self.$index.observe(simd, &mut group.$index, at);)+
            }

            #[inline(always)]
            fn trace<S: pulp::Simd>(&self, group: &mut Self::Group<S>, roll_rad: f64) {
                $(self.$index.trace(&mut group.$index, roll_rad);)+
            }

            fn finish<S: pulp::Simd>(&self, group: Self::Group<S>, live: usize) -> Vec<Self::Path> {
                #[allow(non_snake_case)]
                let ($(mut $name,)+) = ($(self.$index.finish(group.$index, live).into_iter(),)+);
                (0..live)
                    .map_while(|_| Some(($($name.next()?,)+)))
                    .collect()
            }
        }
    };
}

tuple_observer!(A 0);
tuple_observer!(A 0, B 1);
tuple_observer!(A 0, B 1, C 2);
tuple_observer!(A 0, B 1, C 2, D 3);
tuple_observer!(A 0, B 1, C 2, D 3, E 4);
tuple_observer!(A 0, B 1, C 2, D 3, E 4, F 5);
