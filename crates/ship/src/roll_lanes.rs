//! The roll + filter system (p2 eq 20) for the paths in the lanes of one SIMD vector: the one
//! definition of the model ([`RollModel::acceleration_in`], [`RollFilterSde::drift_in`])
//! evaluated in [`LaneAlgebra`], `pulp`'s vector types (one vector per state), so that every
//! operation is one vector instruction of the dispatch level (`pulp::Arch::dispatch`: scalar,
//! AVX2, AVX-512). Each lane does the same operations in the same order as the one-path
//! [`RollFilterSde`] with `SdeStepper` (no fused multiply-adds), so every lane is
//! bit-identical to the one-path step at any lane width and dispatch level.

use pulp::Simd;

use crate::roll::{RollFilterSde, RollModel, noise_row};
use crate::roll_algebra::LaneAlgebra;

impl RollModel {
    /// [`RollModel::acceleration`] (rad/s²) of every lane of one SIMD vector of `simd`:
    /// roll `phi` (rad), roll rate `phi_dot` (rad/s), effective elevation `y` (m). Lane by lane
    /// bit-identical to the one-path call ([`RollModel::acceleration_in`] in [`LaneAlgebra`]).
    #[inline(always)]
    pub fn acceleration_simd<S: Simd>(
        &self,
        simd: S,
        phi: S::f64s,
        phi_dot: S::f64s,
        y: S::f64s,
    ) -> S::f64s {
        self.acceleration_in(&LaneAlgebra(simd), &phi, &phi_dot, &y)
    }
}

impl<const N: usize> RollFilterSde<'_, N> {
    /// One Euler–Maruyama step of size `dt_s` (with `sqrt_dt` = √dt_s) of the paths in the
    /// lanes of `simd`'s vectors: `x[i]` holds state i of every lane, `z` each lane's
    /// standard normal. The drift is [`RollFilterSde::drift_in`] in [`LaneAlgebra`]; lane l
    /// equals `SdeStepper::step_with_normals` of the one-path system from lane l's state with
    /// lane l's normal, bit for bit: the same operations in the same order, no fused
    /// multiply-adds.
    #[inline(always)]
    pub fn euler_maruyama_simd<S: Simd>(
        &self,
        simd: S,
        x: &[S::f64s; N],
        z: S::f64s,
        dt_s: f64,
        sqrt_dt: f64,
    ) -> [S::f64s; N] {
        let rate = self.drift_in(&LaneAlgebra(simd), x);
        let kicked = noise_row(N - 2);
        let zero = simd.splat_f64s(0.0);
        let dt = simd.splat_f64s(dt_s);
        let kick = simd.mul_f64s(
            simd.splat_f64s(self.noise),
            simd.mul_f64s(simd.splat_f64s(sqrt_dt), z),
        );
        // Every row adds its noise term, +0.0 where no noise enters, as the one-path step.
        // (A loop, not a closure: see `estrin16`.)
        let mut out = [zero; N];
        for i in 0..N {
            let noise = if i == kicked { kick } else { zero };
            out[i] = simd.add_f64s(simd.add_f64s(x[i], simd.mul_f64s(rate[i], dt)), noise);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ShapingFilter;
    use crate::{GmVariation, Restoring};
    use pararoll_integrate::{SdeScheme, SdeStepper, SimdLevel};
    use proptest::prelude::*;
    use pulp::bytemuck;

    /// p2 Table 1's 6th-order filter as plain coefficients.
    struct Table1Filter;

    impl ShapingFilter for Table1Filter {
        fn alpha(&self) -> &[f64] {
            &[0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140]
        }

        fn gain(&self) -> f64 {
            0.0459
        }
    }

    fn model(table: bool) -> RollModel {
        let restoring = if table {
            Restoring::Table {
                phi_rad: vec![0.0, 0.3, 0.6, 1.2],
                gz_over_gm: vec![0.0, 0.35, 0.5, 0.1],
            }
        } else {
            Restoring::OddPolynomial([0.922, 2.717, -4.768, 2.326, -0.390])
        };
        RollModel::new(
            3.64e-3,
            4.25,
            0.2503,
            1.965,
            restoring,
            GmVariation::Polynomial(vec![0.507, 0.037, -0.0095, -0.0031]),
        )
        .unwrap()
    }

    /// One step of up to 8 paths (path l from `states[l % 8]`, normal `z[l % 8]`) at the
    /// dispatch level it runs under; the new state of each lane.
    struct StepLanes<'a, 'm> {
        sde: &'a RollFilterSde<'m, 8>,
        states: &'a [[f64; 8]],
        z: &'a [f64],
        dt: f64,
    }

    impl pulp::WithSimd for StepLanes<'_, '_> {
        type Output = Vec<[f64; 8]>;
        #[inline(always)]
        fn with_simd<S: Simd>(self, simd: S) -> Vec<[f64; 8]> {
            let n = S::F64_LANES;
            let lanes_of = |v: &mut S::f64s| -> Vec<f64> {
                bytemuck::cast_slice_mut::<S::f64s, f64>(std::slice::from_mut(v)).to_vec()
            };
            let mut x = [simd.splat_f64s(0.0); 8];
            for (i, xi) in x.iter_mut().enumerate() {
                let lanes = bytemuck::cast_slice_mut::<S::f64s, f64>(std::slice::from_mut(xi));
                for (l, v) in lanes.iter_mut().enumerate() {
                    *v = self.states[l % self.states.len()][i];
                }
            }
            let mut z = simd.splat_f64s(0.0);
            for (l, v) in bytemuck::cast_slice_mut::<S::f64s, f64>(std::slice::from_mut(&mut z))
                .iter_mut()
                .enumerate()
            {
                *v = self.z[l % self.z.len()];
            }
            let mut out = self
                .sde
                .euler_maruyama_simd(simd, &x, z, self.dt, self.dt.sqrt());
            let rows: Vec<Vec<f64>> = out.iter_mut().map(lanes_of).collect();
            (0..n)
                .map(|l| std::array::from_fn(|i| rows[i][l]))
                .collect()
        }
    }

    proptest! {
        /// Every lane of the lockstep step equals the one-path drift + noise bit for bit
        /// (polynomial and tabulated restoring), at every dispatch level this CPU has.
        #[test]
        fn lanes_equal_the_one_path_step(
            states in proptest::collection::vec(proptest::collection::vec(-2.0f64..2.0, 8), 8),
            z in proptest::collection::vec(-6.0f64..6.0, 8),
            table in proptest::bool::ANY,
        ) {
            let m = model(table);
            let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&m, &Table1Filter).unwrap();
            let dt = 0.001;
            let states: Vec<[f64; 8]> = states.iter().map(|s| std::array::from_fn(|i| s[i])).collect();
            let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, dt).unwrap();
            for level in SimdLevel::ALL.into_iter().filter(|l| l.arch().is_ok()) {
                let lanes = level.arch().unwrap().dispatch(StepLanes { sde: &sde, states: &states, z: &z, dt });
                for (l, lane) in lanes.iter().enumerate() {
                    let one = stepper.step_with_normals(&sde, 0.0, &states[l], &[z[l]]);
                    for i in 0..8 {
                        prop_assert_eq!(lane[i].to_bits(), one[i].to_bits(), "state {} lane {} level {}", i, l, level.name());
                    }
                }
            }
        }
    }
}
