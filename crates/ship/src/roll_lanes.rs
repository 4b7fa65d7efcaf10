//! The roll + filter system (p2 eq 20) for the paths in the lanes of one SIMD vector, written
//! with `pulp`'s vector types (one vector per state), so that every operation is one vector
//! instruction of the dispatch level (`pulp::Arch::dispatch`: scalar, AVX2, AVX-512). Each
//! lane does the same operations in the same order as the one-path [`RollFilterSde`] with
//! `SdeStepper` (no fused multiply-adds), so every lane is bit-identical to the one-path step
//! at any lane width and dispatch level.

use pulp::Simd;
use pulp::bytemuck;

use crate::roll::{Restoring, RollFilterSde, RollModel};

/// Applies `f` to each lane of `v` (the scalar route for tabulated curves).
#[inline(always)]
fn per_lane<S: Simd>(mut v: S::f64s, f: impl Fn(f64) -> f64) -> S::f64s {
    for x in bytemuck::cast_slice_mut::<S::f64s, f64>(std::slice::from_mut(&mut v)) {
        *x = f(*x);
    }
    v
}

/// −v exactly (the sign bit flipped, as unary minus does; 0 − v would differ at ±0).
#[inline(always)]
fn negate<S: Simd>(simd: S, v: S::f64s) -> S::f64s {
    simd.xor_f64s(v, simd.splat_f64s(-0.0))
}

/// Σ_{i<16} c_i yⁱ by Estrin's scheme, lane-wise, the operations of `estrin16` in its order.
#[inline(always)]
fn estrin16_simd<S: Simd>(simd: S, c: &[f64; 16], y: S::f64s) -> S::f64s {
    let (add, mul, k) = (
        |a, b| simd.add_f64s(a, b),
        |a, b| simd.mul_f64s(a, b),
        |v: f64| simd.splat_f64s(v),
    );
    let y2 = mul(y, y);
    let y4 = mul(y2, y2);
    let y8 = mul(y4, y4);
    let p = |i: usize| add(k(c[2 * i]), mul(k(c[2 * i + 1]), y));
    let q0 = add(p(0), mul(p(1), y2));
    let q1 = add(p(2), mul(p(3), y2));
    let q2 = add(p(4), mul(p(5), y2));
    let q3 = add(p(6), mul(p(7), y2));
    add(add(q0, mul(q1, y4)), mul(add(q2, mul(q3, y4)), y8))
}

impl RollModel {
    /// [`RollModel::acceleration`] (rad/s²) of every lane of one SIMD vector of `simd`:
    /// roll `phi` (rad), roll rate `phi_dot` (rad/s), effective elevation `y` (m). Lane by lane
    /// bit-identical to the one-path call.
    #[inline(always)]
    pub fn acceleration_simd<S: Simd>(
        &self,
        simd: S,
        phi: S::f64s,
        phi_dot: S::f64s,
        y: S::f64s,
    ) -> S::f64s {
        let (add, mul, sub, k) = (
            |a, b| simd.add_f64s(a, b),
            |a, b| simd.mul_f64s(a, b),
            |a, b| simd.sub_f64s(a, b),
            |v: f64| simd.splat_f64s(v),
        );
        let w2 = self.omega0 * self.omega0;
        let gz = match &self.restoring {
            Restoring::OddPolynomial(g) => {
                let p2 = mul(phi, phi);
                let p4 = mul(p2, p2);
                let low = add(k(g[0]), mul(k(g[1]), p2));
                let high = add(add(k(g[2]), mul(k(g[3]), p2)), mul(k(g[4]), p4));
                mul(phi, add(low, mul(high, p4)))
            }
            Restoring::Table { .. } => per_lane::<S>(phi, |p| self.gz_over_gm(p)),
        };
        let dgm = match &self.gm_fast {
            Some(c) => mul(y, estrin16_simd(simd, c, y)),
            None => per_lane::<S>(y, |v| self.delta_gm_m(v)),
        };
        let damping = add(
            mul(k(self.beta1), phi_dot),
            mul(mul(mul(k(self.beta3), phi_dot), phi_dot), phi_dot),
        );
        let g = add(damping, mul(k(w2), gz));
        sub(negate(simd, g), mul(mul(k(w2 / self.gm_m), dgm), phi))
    }
}

impl<const N: usize> RollFilterSde<'_, N> {
    /// One Euler–Maruyama step of size `dt_s` (with `sqrt_dt` = √dt_s) of the paths in the
    /// lanes of `simd`'s vectors: `x[i]` holds state i of every lane, `z` each lane's
    /// standard normal. Lane l equals `SdeStepper::step_with_normals` of the one-path system
    /// from lane l's state with lane l's normal, bit for bit: the same operations in the same
    /// order, no fused multiply-adds.
    #[inline(always)]
    pub fn euler_maruyama_simd<S: Simd>(
        &self,
        simd: S,
        x: &[S::f64s; N],
        z: S::f64s,
        dt_s: f64,
        sqrt_dt: f64,
    ) -> [S::f64s; N] {
        let (add, mul, sub, k) = (
            |a, b| simd.add_f64s(a, b),
            |a, b| simd.mul_f64s(a, b),
            |a, b| simd.sub_f64s(a, b),
            |v: f64| simd.splat_f64s(v),
        );
        let acc = self.model.acceleration_simd(simd, x[0], x[1], x[2]);
        let kicked = 2 + (N - 2) / 2 - 1;
        let zero = k(0.0);
        let dt = k(dt_s);
        let kick = mul(k(self.noise), mul(k(sqrt_dt), z));
        let mut out = [zero; N];
        // Every row adds its noise term, +0.0 where no noise enters, as the one-path step.
        out[0] = add(add(x[0], mul(x[1], dt)), zero);
        out[1] = add(add(x[1], mul(acc, dt)), zero);
        for i in 2..N {
            let alpha = k(self.alpha[i - 2]);
            let rate = if i + 1 < N {
                sub(x[i + 1], mul(alpha, x[2]))
            } else {
                mul(negate(simd, alpha), x[2])
            };
            let noise = if i == kicked { kick } else { zero };
            out[i] = add(add(x[i], mul(rate, dt)), noise);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::GmVariation;
    use crate::ShapingFilter;
    use pararoll_integrate::{SdeScheme, SdeStepper, SimdLevel};
    use proptest::prelude::*;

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
