//! The moments, roll powers and largest roll of a sub-group of paths in one SIMD vector,
//! accumulated lane-wise with the operations of [`PathObserver::observe`] in its order, and
//! handed to each path's observer when the sub-group is done or a path leaves the range.

use pararoll_integrate::RunningMomentsLanes;

use crate::path_observer::PathObserver;

/// The moments of X1, X2, X3, the sums of X1ᵏ (k = 0…6) and the largest |X1| of the paths in
/// one vector of `S`, accumulated lane-wise with the operations of [`PathObserver::observe`]
/// in its order.
pub(crate) struct GroupMoments<S: pulp::Simd> {
    moments: [RunningMomentsLanes<S>; 3],
    roll_powers: [S::f64s; 7],
    peak_abs_roll: S::f64s,
    /// Σ φ² over the first and the second half of the observations, and their counts.
    half_sq: [S::f64s; 2],
    half_count: [usize; 2],
}

impl<S: pulp::Simd> GroupMoments<S> {
    pub(crate) fn new(simd: S) -> Self {
        Self {
            moments: [RunningMomentsLanes::new(simd); 3],
            roll_powers: [simd.splat_f64s(0.0); 7],
            peak_abs_roll: simd.splat_f64s(0.0),
            half_sq: [simd.splat_f64s(0.0); 2],
            half_count: [0; 2],
        }
    }

    /// Adds one observation of roll `phi` (rad, every lane finite), its rate and the
    /// effective elevation `y`; the moments of the last two and the roll powers with `all`;
    /// φ² to the batch of the second half of the observations with `second`.
    #[inline(always)]
    pub(crate) fn push(&mut self, simd: S, [phi, rate, y]: [S::f64s; 3], all: bool, second: bool) {
        self.peak_abs_roll = simd.max_f64s(self.peak_abs_roll, simd.abs_f64s(phi));
        self.moments[0].push(simd, phi);
        let h = usize::from(second);
        self.half_sq[h] = simd.add_f64s(self.half_sq[h], simd.mul_f64s(phi, phi));
        self.half_count[h] += 1;
        if all {
            self.moments[1].push(simd, rate);
            self.moments[2].push(simd, y);
            let mut v = simd.splat_f64s(1.0);
            for s in &mut self.roll_powers {
                *s = simd.add_f64s(*s, v);
                v = simd.mul_f64s(v, phi);
            }
        }
    }

    /// Each lane's roll `phi` (rad) in degrees and its histogram position by `map`
    /// ([`RollHistogram::position_map`]).
    #[inline(always)]
    pub(crate) fn histogram_positions(
        simd: S,
        phi: S::f64s,
        map: (f64, f64, f64),
    ) -> (S::f64s, S::f64s) {
        let (degrees_per_rad, lower_deg, width_deg) = map;
        let degrees = simd.mul_f64s(phi, simd.splat_f64s(degrees_per_rad));
        let position = simd.div_f64s(
            simd.sub_f64s(degrees, simd.splat_f64s(lower_deg)),
            simd.splat_f64s(width_deg),
        );
        (degrees, position)
    }

    /// Gives lane l's accumulators to `observers[l]`, which has observed nothing of them yet.
    pub(crate) fn hand_over(&self, observers: &mut [PathObserver<'_>]) {
        let peaks =
            pulp::bytemuck::cast_slice::<S::f64s, f64>(std::slice::from_ref(&self.peak_abs_roll));
        let halves: [&[f64]; 2] = std::array::from_fn(|h| {
            pulp::bytemuck::cast_slice::<S::f64s, f64>(std::slice::from_ref(&self.half_sq[h]))
        });
        for (l, o) in observers.iter_mut().enumerate() {
            o.half_sums = [halves[0][l], halves[1][l]];
            o.half_counts = self.half_count;
            o.path.max_abs_roll_rad = peaks[l];
            o.path.moments = std::array::from_fn(|k| self.moments[k].lane(l));
            o.path.roll_powers = std::array::from_fn(|k| {
                pulp::bytemuck::cast_slice::<S::f64s, f64>(std::slice::from_ref(
                    &self.roll_powers[k],
                ))[l]
            });
        }
    }
}
