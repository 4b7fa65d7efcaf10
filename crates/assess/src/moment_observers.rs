//! The moment observers of the lockstep ensemble, accumulated in SIMD vectors lane by lane:
//! the roll's running moments, largest value and half-path mean squares
//! ([`RollSummaryObserver`]), the running moments of other states ([`StateMomentsObserver`]),
//! and the roll's raw power sums ([`RollPowersObserver`]). Each lane sees the operations of a
//! path observed alone, in its order, so a path's result does not depend on its lane.

use pararoll_integrate::{RunningMoments, RunningMomentsLanes};

use crate::lane_observer::{LaneObservation, LaneObserver};
use crate::{AssessError, ROLL_FILTER_STATES};

/// The lanes of one vector of `S`.
#[inline(always)]
fn lanes<S: pulp::Simd>(v: &S::f64s) -> &[f64] {
    pulp::bytemuck::cast_slice::<S::f64s, f64>(std::slice::from_ref(v))
}

/// The roll's statistics every ensemble keeps: its running moments, largest |φ| and the mean
/// of φ² over each half of the observations (the batch means of a stationarity check).
#[derive(Debug, Clone, Copy, Default)]
pub struct RollSummaryObserver;

/// What [`RollSummaryObserver`] keeps of one path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollSummary {
    /// Running moments of the observed roll X1, rad.
    pub moments: RunningMoments,
    /// Largest observed |φ|, rad (0 before any observation).
    pub max_abs_roll_rad: f64,
    /// Mean of φ² over the first and the second half of the observations, rad² (0 for a half
    /// without observations).
    pub roll_sq_halves: [f64; 2],
}

/// The accumulators of [`RollSummaryObserver`] for one sub-group.
pub struct RollSummaryGroup<S: pulp::Simd> {
    moments: RunningMomentsLanes<S>,
    peak_abs_roll: S::f64s,
    half_sq: [S::f64s; 2],
    half_count: [usize; 2],
}

impl<S: pulp::Simd> std::fmt::Debug for RollSummaryGroup<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RollSummaryGroup")
            .field("half_count", &self.half_count)
            .finish_non_exhaustive()
    }
}

impl LaneObserver for RollSummaryObserver {
    type Group<S: pulp::Simd> = RollSummaryGroup<S>;
    type Path = RollSummary;

    #[inline(always)]
    fn start<S: pulp::Simd>(&self, simd: S, _: &[usize]) -> RollSummaryGroup<S> {
        RollSummaryGroup {
            moments: RunningMomentsLanes::new(simd),
            peak_abs_roll: simd.splat_f64s(0.0),
            half_sq: [simd.splat_f64s(0.0); 2],
            half_count: [0; 2],
        }
    }

    #[inline(always)]
    fn observe<S: pulp::Simd, const W: usize>(
        &self,
        simd: S,
        g: &mut RollSummaryGroup<S>,
        at: &LaneObservation<'_, S, W>,
    ) {
        let phi = at.state[0];
        g.peak_abs_roll = simd.max_f64s(g.peak_abs_roll, simd.abs_f64s(phi));
        g.moments.push(simd, phi);
        let h = usize::from(at.second_half);
        g.half_sq[h] = simd.add_f64s(g.half_sq[h], simd.mul_f64s(phi, phi));
        g.half_count[h] += 1;
    }

    fn finish<S: pulp::Simd>(&self, g: RollSummaryGroup<S>, live: usize) -> Vec<RollSummary> {
        let peaks = lanes::<S>(&g.peak_abs_roll);
        let halves = [lanes::<S>(&g.half_sq[0]), lanes::<S>(&g.half_sq[1])];
        (0..live)
            .map(|l| RollSummary {
                moments: g.moments.lane(l),
                max_abs_roll_rad: peaks[l],
                roll_sq_halves: std::array::from_fn(|h| {
                    halves[h][l] / g.half_count[h].max(1) as f64
                }),
            })
            .collect()
    }
}

/// The running moments of chosen states of p2 eq 20 (index 0 the roll in rad, 1 the roll rate
/// in rad/s, 2 the effective elevation in m, 3… the filter's other states), one
/// [`RunningMoments`] per index.
#[derive(Debug, Clone, Copy)]
pub struct StateMomentsObserver<const N: usize> {
    states: [usize; N],
}

impl<const N: usize> StateMomentsObserver<N> {
    /// Observes the states `states`, in that order.
    ///
    /// # Errors
    /// [`AssessError::OutOfRange`] naming `states` for an index of
    /// [`crate::ROLL_FILTER_STATES`] or more.
    pub fn new(states: [usize; N]) -> Result<Self, AssessError> {
        match states.iter().find(|&&i| i >= ROLL_FILTER_STATES) {
            Some(&i) => Err(AssessError::OutOfRange {
                name: "states",
                value: i as f64,
                allowed: "indices below the system's state count (0 roll, 1 roll rate, then the filter's)",
            }),
            None => Ok(Self { states }),
        }
    }
}

impl StateMomentsObserver<2> {
    /// The roll rate X2 (rad/s) and the effective elevation X3 (m).
    pub const RATE_AND_ELEVATION: Self = Self { states: [1, 2] };
}

impl<const N: usize> LaneObserver for StateMomentsObserver<N> {
    type Group<S: pulp::Simd> = [RunningMomentsLanes<S>; N];
    type Path = [RunningMoments; N];

    #[inline(always)]
    fn start<S: pulp::Simd>(&self, simd: S, _: &[usize]) -> Self::Group<S> {
        [RunningMomentsLanes::new(simd); N]
    }

    #[inline(always)]
    fn observe<S: pulp::Simd, const W: usize>(
        &self,
        simd: S,
        g: &mut Self::Group<S>,
        at: &LaneObservation<'_, S, W>,
    ) {
        for (m, &i) in g.iter_mut().zip(&self.states) {
            m.push(simd, at.state[i]);
        }
    }

    fn finish<S: pulp::Simd>(&self, g: Self::Group<S>, live: usize) -> Vec<Self::Path> {
        (0..live)
            .map(|l| std::array::from_fn(|k| g[k].lane(l)))
            .collect()
    }
}

/// The sums Σ X1ᵏ of the observed roll (rad^k), k = 0…6 (k = 0 counts the observations): the
/// raw moments E\[X1ᵏ\] of the pooled ensemble, against the closure's (p2 App. 2–4).
#[derive(Debug, Clone, Copy, Default)]
pub struct RollPowersObserver;

impl LaneObserver for RollPowersObserver {
    type Group<S: pulp::Simd> = [S::f64s; 7];
    type Path = [f64; 7];

    #[inline(always)]
    fn start<S: pulp::Simd>(&self, simd: S, _: &[usize]) -> [S::f64s; 7] {
        [simd.splat_f64s(0.0); 7]
    }

    #[inline(always)]
    fn observe<S: pulp::Simd, const W: usize>(
        &self,
        simd: S,
        sums: &mut [S::f64s; 7],
        at: &LaneObservation<'_, S, W>,
    ) {
        let phi = at.state[0];
        let mut v = simd.splat_f64s(1.0);
        for s in sums {
            *s = simd.add_f64s(*s, v);
            v = simd.mul_f64s(v, phi);
        }
    }

    fn finish<S: pulp::Simd>(&self, sums: [S::f64s; 7], live: usize) -> Vec<[f64; 7]> {
        (0..live)
            .map(|l| std::array::from_fn(|k| lanes::<S>(&sums[k])[l]))
            .collect()
    }
}
