//! Finite-difference Jacobians: central differences for fits (Levenberg–Marquardt) and
//! forward differences for the stability of a fixed point.

use nalgebra::DMatrix;

/// The step h_j of a finite difference in coordinate j at the point x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DifferenceStep {
    /// h_j = h, the same in every coordinate (parameters of order one).
    Absolute(f64),
    /// h_j = factor · (offset + |x_j|): relative to the coordinate, with `offset` keeping it
    /// away from 0 near x_j = 0.
    Scaled {
        /// The relative step.
        factor: f64,
        /// Added to |x_j| before scaling, in the units of x_j.
        offset: f64,
    },
}

impl DifferenceStep {
    /// h_j for coordinate value `x_j`.
    #[inline]
    pub fn at(self, x_j: f64) -> f64 {
        match self {
            Self::Absolute(h) => h,
            Self::Scaled { factor, offset } => factor * (offset + x_j.abs()),
        }
    }
}

/// The central-difference Jacobian ∂f_i/∂x_j ≈ (f_i(x + h_j e_j) − f_i(x − h_j e_j)) / (2 h_j)
/// of `f` at `x`, an m × n matrix for m = the length of f's values; `None` when `f` is
/// `None` at a shifted point or its values change length.
pub fn central_difference_jacobian(
    f: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>,
    x: &[f64],
    step: DifferenceStep,
) -> Option<DMatrix<f64>> {
    let mut jac: Option<DMatrix<f64>> = None;
    let mut shifted = x.to_vec();
    for j in 0..x.len() {
        let h = step.at(x[j]);
        shifted[j] = x[j] + h;
        let plus = f(&shifted)?;
        shifted[j] = x[j] - h;
        let minus = f(&shifted)?;
        shifted[j] = x[j];
        let jac = jac.get_or_insert_with(|| DMatrix::zeros(plus.len(), x.len()));
        if plus.len() != jac.nrows() || minus.len() != jac.nrows() {
            return None;
        }
        for (i, (p, m)) in plus.iter().zip(&minus).enumerate() {
            jac[(i, j)] = (p - m) / (2.0 * h);
        }
    }
    Some(jac.unwrap_or_else(|| DMatrix::zeros(0, 0)))
}

/// The forward-difference Jacobian ∂f_i/∂x_j ≈ (f_i(x + h_j e_j) − f_i(x)) / h_j of the
/// n → n map `f` (written into its second argument) at `x`.
pub fn forward_difference_jacobian(
    f: &mut dyn FnMut(&[f64], &mut [f64]),
    x: &[f64],
    step: DifferenceStep,
) -> DMatrix<f64> {
    let n = x.len();
    let (mut f0, mut fp) = (vec![0.0; n], vec![0.0; n]);
    let mut shifted = x.to_vec();
    f(&shifted, &mut f0);
    let mut jac = DMatrix::zeros(n, n);
    for j in 0..n {
        let h = step.at(x[j]);
        shifted[j] = x[j] + h;
        f(&shifted, &mut fp);
        shifted[j] = x[j];
        for i in 0..n {
            jac[(i, j)] = (fp[i] - f0[i]) / h;
        }
    }
    jac
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// On a quadratic map the central difference is exact to rounding, and the forward
        /// difference is off by h/2 · f'' only: against the Jacobian by hand.
        #[test]
        fn jacobians_of_a_quadratic_map_match_the_analytic_one(
            x in proptest::array::uniform3(-3.0f64..3.0),
            a in -2.0f64..2.0,
        ) {
            // f(x) = (a x0 x1, x2², x0 + 3 x2).
            let f = |v: &[f64]| vec![a * v[0] * v[1], v[2] * v[2], v[0] + 3.0 * v[2]];
            let exact = DMatrix::from_row_slice(3, 3, &[
                a * x[1], a * x[0], 0.0,
                0.0, 0.0, 2.0 * x[2],
                1.0, 0.0, 3.0,
            ]);
            let step = DifferenceStep::Scaled { factor: 1e-6, offset: 1.0 };
            let c = central_difference_jacobian(&mut |v| Some(f(v)), &x, step).unwrap();
            prop_assert!((&c - &exact).amax() < 1e-8, "{c} vs {exact}");
            let fw = forward_difference_jacobian(
                &mut |v, out| out.copy_from_slice(&f(v)),
                &x,
                DifferenceStep::Absolute(1e-7),
            );
            prop_assert!((&fw - &exact).amax() < 1e-5, "{fw} vs {exact}");
        }
    }

    #[test]
    fn a_failing_map_gives_no_jacobian() {
        let mut f = |v: &[f64]| (v[0] < 1.0).then(|| vec![v[0]]);
        assert!(
            central_difference_jacobian(&mut f, &[0.0], DifferenceStep::Absolute(0.1)).is_some()
        );
        assert!(
            central_difference_jacobian(&mut f, &[1.0], DifferenceStep::Absolute(0.1)).is_none()
        );
    }
}
