//! Small numerical helpers shared by the maximum-likelihood fits: an argmin Nelder–Mead
//! adapter and a finite-difference Hessian.

use argmin::core::{CostFunction, Error as ArgminError, Executor, State};
use argmin::solver::neldermead::NelderMead;
use nalgebra::{DMatrix, DVector};

use crate::RiskError;

struct Objective<'a> {
    f: &'a dyn Fn(&[f64]) -> f64,
}

impl CostFunction for Objective<'_> {
    type Param = DVector<f64>;
    type Output = f64;
    fn cost(&self, p: &Self::Param) -> Result<f64, ArgminError> {
        let v = (self.f)(p.as_slice());
        Ok(if v.is_finite() { v } else { f64::INFINITY })
    }
}

/// Minimises `f` from `start` with argmin's Nelder–Mead (initial simplex steps `steps`).
pub(crate) fn minimise(
    f: &dyn Fn(&[f64]) -> f64,
    start: &[f64],
    steps: &[f64],
    iters: u64,
) -> Result<Vec<f64>, RiskError> {
    let s = DVector::from_column_slice(start);
    let mut simplex = vec![s.clone()];
    for (i, h) in steps.iter().enumerate() {
        let mut p = s.clone();
        p[i] += h;
        simplex.push(p);
    }
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(1e-12)
        .map_err(|e| RiskError::Fit(e.to_string()))?;
    let res = Executor::new(Objective { f }, solver)
        .configure(|st| st.max_iters(iters))
        .run()
        .map_err(|e| RiskError::Fit(e.to_string()))?;
    Ok(res
        .state()
        .get_best_param()
        .map_or_else(|| start.to_vec(), |p| p.as_slice().to_vec()))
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
