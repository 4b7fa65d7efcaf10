//! The roll + filter system (p2 eq 20) for W paths at once, structure of arrays: one value per
//! lane in each state, so that the drift of all lanes compiles to SIMD instructions (run it
//! under `pulp::Arch::dispatch` to get AVX2 or AVX-512). Each lane does the same operations in
//! the same order as the one-path [`RollFilterSde`] with `SdeStepper` (no fused multiply-adds
//! are introduced), so every lane is bit-identical to the one-path step at any lane width and
//! dispatch level.

use crate::roll::{Restoring, RollFilterSde, RollModel, estrin16};

impl RollModel {
    /// [`RollModel::acceleration`] of W lanes (rad/s²), bit-identical lane by lane.
    #[inline(always)]
    pub fn acceleration_lanes<const W: usize>(
        &self,
        phi: &[f64; W],
        phi_dot: &[f64; W],
        y: &[f64; W],
    ) -> [f64; W] {
        let w2 = self.omega0 * self.omega0;
        let k = w2 / self.gm_m;
        // Plain loops over the lanes (not `array::from_fn`) so that they vectorise.
        let mut gz = [0.0; W];
        match &self.restoring {
            Restoring::OddPolynomial(g) => {
                for l in 0..W {
                    let p = phi[l];
                    let p2 = p * p;
                    let p4 = p2 * p2;
                    let low = g[0] + g[1] * p2;
                    let high = g[2] + g[3] * p2 + g[4] * p4;
                    gz[l] = p * (low + high * p4);
                }
            }
            Restoring::Table { .. } => {
                for l in 0..W {
                    gz[l] = self.gz_over_gm(phi[l]);
                }
            }
        }
        let mut dgm = [0.0; W];
        match &self.gm_fast {
            Some(c) => {
                for l in 0..W {
                    dgm[l] = y[l] * estrin16(c, y[l]);
                }
            }
            None => {
                for l in 0..W {
                    dgm[l] = self.delta_gm_m(y[l]);
                }
            }
        }
        let mut out = [0.0; W];
        for l in 0..W {
            let pd = phi_dot[l];
            let g = self.beta1 * pd + self.beta3 * pd * pd * pd + w2 * gz[l];
            out[l] = -g - k * dgm[l] * phi[l];
        }
        out
    }
}

impl<const N: usize> RollFilterSde<'_, N> {
    /// One Euler–Maruyama step of size `dt_s` (with `sqrt_dt` = √dt_s) of W paths: `x[i][l]`
    /// is state i of lane l, `z[l]` the standard normal of lane l. Lane l equals
    /// `SdeStepper::step` of the one-path system from the state of lane l with that normal.
    #[inline(always)]
    pub fn euler_maruyama_lanes<const W: usize>(
        &self,
        x: &[[f64; W]; N],
        z: &[f64; W],
        dt_s: f64,
        sqrt_dt: f64,
    ) -> [[f64; W]; N] {
        let acc = self.model.acceleration_lanes(&x[0], &x[1], &x[2]);
        let kicked = 2 + (N - 2) / 2 - 1;
        let mut out = [[0.0; W]; N];
        for l in 0..W {
            out[0][l] = x[0][l] + x[1][l] * dt_s + 0.0;
            out[1][l] = x[1][l] + acc[l] * dt_s + 0.0;
        }
        // The filter rows; the noise enters state `kicked` only, the others add +0.0 as the
        // one-path step does. Row by row with plain values (no selected references, which
        // compile to gathers).
        for i in 2..N {
            let alpha = self.alpha[i - 2];
            for l in 0..W {
                let next = if i + 1 < N { x[i + 1][l] } else { 0.0 };
                let rate = if i + 1 < N {
                    next - alpha * x[2][l]
                } else {
                    -alpha * x[2][l]
                };
                let noise = if i == kicked {
                    self.noise * (sqrt_dt * z[l])
                } else {
                    0.0
                };
                out[i][l] = x[i][l] + rate * dt_s + noise;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::GmVariation;
    use pararoll_filter::LinearFilter;
    use pararoll_integrate::{SdeScheme, SdeStepper, SdeSystem};
    use proptest::prelude::*;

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

    proptest! {
        /// Every lane of the lockstep step equals the one-path drift + noise bit for bit
        /// (polynomial and tabulated restoring).
        #[test]
        fn lanes_equal_the_one_path_step(
            states in proptest::collection::vec(proptest::collection::vec(-2.0f64..2.0, 8), 4),
            z in proptest::collection::vec(-6.0f64..6.0, 4),
            table in proptest::bool::ANY,
        ) {
            let m = model(table);
            let filter = LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
            let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&m, &filter).unwrap();
            let dt = 0.001;
            let x: [[f64; 4]; 8] = std::array::from_fn(|i| std::array::from_fn(|l| states[l][i]));
            let zl: [f64; 4] = std::array::from_fn(|l| z[l]);
            let lanes = sde.euler_maruyama_lanes(&x, &zl, dt, dt.sqrt());
            let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, dt).unwrap();
            for l in 0..4 {
                let xl: [f64; 8] = std::array::from_fn(|i| states[l][i]);
                let a = sde.drift(0.0, &xl);
                let b = sde.diffusion_times(0.0, &xl, &[stepper.dt_s().sqrt() * z[l]]);
                for i in 0..8 {
                    let one = xl[i] + a[i] * dt + b[i];
                    prop_assert_eq!(lanes[i][l].to_bits(), one.to_bits(), "state {} lane {}", i, l);
                }
            }
        }
    }
}
