//! The roll trace of realisation 0 as an observer of the lockstep ensemble.

use crate::lane_observer::{LaneObservation, LaneObserver};

/// Keeps realisation 0's roll (rad) at every trace point of the ensemble (every
/// [`crate::RollEnsembleParams::trace_every`] steps after the burn-in; nothing without one): the
/// trace of p2 Fig 12. Every other path's trace is empty.
#[derive(Debug, Clone, Copy, Default)]
pub struct RollTraceObserver;

impl LaneObserver for RollTraceObserver {
    type Group<S: pulp::Simd> = Vec<f64>;
    type Path = Vec<f64>;

    fn start<S: pulp::Simd>(&self, _: S, _: &[usize]) -> Vec<f64> {
        Vec::new()
    }

    #[inline(always)]
    fn observe<S: pulp::Simd, const W: usize>(
        &self,
        _: S,
        _: &mut Vec<f64>,
        _: &LaneObservation<'_, S, W>,
    ) {
    }

    #[inline(always)]
    fn trace<S: pulp::Simd>(&self, trace: &mut Vec<f64>, roll_rad: f64) {
        trace.push(roll_rad);
    }

    fn finish<S: pulp::Simd>(&self, trace: Vec<f64>, live: usize) -> Vec<Vec<f64>> {
        let mut paths = vec![Vec::new(); live];
        if let Some(first) = paths.first_mut() {
            *first = trace;
        }
        paths
    }
}
