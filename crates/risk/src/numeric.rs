//! Small numerical helpers shared by the maximum-likelihood fits: Nelder–Mead with the risk
//! layer's error and a finite-difference Hessian.

use nalgebra::DMatrix;
use pararoll_numeric::{NelderMeadOptions, nelder_mead};

use crate::RiskError;

/// Minimises `f` from `start` with Nelder–Mead (`pararoll-numeric`'s; initial simplex steps
/// `steps`, at most `iters` iterations).
pub(crate) fn minimise(
    f: &dyn Fn(&[f64]) -> f64,
    start: &[f64],
    steps: &[f64],
    iters: u64,
) -> Result<Vec<f64>, RiskError> {
    let options = NelderMeadOptions {
        steps: steps.to_vec(),
        sd_tolerance: 1e-12,
        max_iterations: iters,
    };
    nelder_mead(f, start, &options)
        .map(|best| best.theta)
        .map_err(|e| RiskError::Fit(e.to_string()))
}

/// Central-difference Hessian of `f` at `x`.
pub(crate) fn hessian(f: &dyn Fn(&[f64]) -> f64, x: &[f64]) -> DMatrix<f64> {
    let n = x.len();
    let h: Vec<f64> = x.iter().map(|v| 1e-4 * (1.0 + v.abs())).collect();
    let eval = |d: &[(usize, f64)]| {
        let mut y = x.to_vec();
        for &(i, s) in d {
            y[i] += s;
        }
        f(&y)
    };
    let mut m = DMatrix::zeros(n, n);
    for i in 0..n {
        for j in i..n {
            let v = (eval(&[(i, h[i]), (j, h[j])])
                - eval(&[(i, h[i]), (j, -h[j])])
                - eval(&[(i, -h[i]), (j, h[j])])
                + eval(&[(i, -h[i]), (j, -h[j])]))
                / (4.0 * h[i] * h[j]);
            m[(i, j)] = v;
            m[(j, i)] = v;
        }
    }
    m
}
