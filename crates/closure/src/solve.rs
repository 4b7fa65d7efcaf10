//! Transient and steady-state solutions of closed moment equations, with diagnostics.

use nalgebra::{DMatrix, DVector};
use pararoll_integrate::{Rk4Scratch, rk4_step_dyn};

use crate::{ClosedMomentSystem, ClosureError};

/// A transient solution: samples of the state moments.
#[derive(Debug, Clone, PartialEq)]
pub struct Transient {
    /// Sample times, s.
    pub times_s: Vec<f64>,
    /// State moments at each sample.
    pub states: Vec<Vec<f64>>,
}

/// Problems seen in a solution that are not fatal but make it suspect.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Diagnostics {
    /// States i whose variance E\[Xi²\] − E\[Xi\]² is negative, with its value.
    pub negative_variances: Vec<(usize, f64)>,
    /// True when the covariance matrix is not positive semi-definite (Cholesky fails after a
    /// 1e-12 relative shift).
    pub covariance_not_psd: bool,
}

impl ClosedMomentSystem {
    /// RK4 (the integrate crate's run-time-sized stepper) from `initial` over [0, `t_end_s`] with step `dt_s`, keeping every `record_every`-th
    /// state (p2: dt = 0.01 s, every initial moment 0.01).
    ///
    /// # Errors
    /// [`ClosureError::OutOfRange`] for a bad step or length; [`ClosureError::BlowUp`] with the
    /// time when a moment becomes non-finite or exceeds 1e12.
    pub fn transient(
        &self,
        initial: &[f64],
        dt_s: f64,
        t_end_s: f64,
        record_every: usize,
    ) -> Result<Transient, ClosureError> {
        if initial.len() != self.len() {
            return Err(ClosureError::Inconsistent(format!(
                "{} initial moments for {} equations",
                initial.len(),
                self.len()
            )));
        }
        if !(dt_s.is_finite() && dt_s > 0.0 && t_end_s.is_finite() && t_end_s >= dt_s) {
            return Err(ClosureError::OutOfRange {
                name: "dt_s",
                value: dt_s,
                allowed: "finite, > 0 and at most t_end_s",
            });
        }
        let n = self.len();
        let steps = (t_end_s / dt_s).round() as usize;
        let every = record_every.max(1);
        let mut ws = self.workspace();
        let mut scratch = Rk4Scratch::new(n);
        let mut x = initial.to_vec();
        let mut out = Transient {
            times_s: vec![0.0],
            states: vec![x.clone()],
        };
        let mut violated: Option<(f64, String)> = None;
        // The state before the step, for the blow-up report (one buffer, reused).
        let mut last = x.clone();
        for step in 1..=steps {
            last.copy_from_slice(&x);
            rk4_step_dyn(
                |_, m, dm| self.rhs(m, dm, &mut ws),
                (step - 1) as f64 * dt_s,
                &mut x,
                dt_s,
                &mut scratch,
            );
            let t = step as f64 * dt_s;
            if x.iter().any(|v| !v.is_finite() || v.abs() > 1e12) {
                return Err(self.blow_up(t, &last, violated));
            }
            if violated.is_none() && step % every == 0 {
                violated = self.violated_inequality(&x).map(|w| (t, w));
            }
            if step % every == 0 {
                out.times_s.push(t);
                out.states.push(x.clone());
            }
        }
        Ok(out)
    }

    /// Newton–Raphson on rhs(m) = 0 from `start`, with a forward-difference Jacobian and LU,
    /// to a residual of 1e-12 (scaled by 1 + |m|) in at most 50 iterations.
    ///
    /// # Errors
    /// [`ClosureError::NotConverged`] with the residual reached.
    pub fn steady_newton(&self, start: &[f64]) -> Result<(Vec<f64>, usize), ClosureError> {
        let n = self.len();
        let mut ws = self.workspace();
        let mut x = start.to_vec();
        let mut f = vec![0.0; n];
        let mut fp = vec![0.0; n];
        let norm = |v: &[f64], x: &[f64]| {
            v.iter()
                .zip(x)
                .map(|(a, b)| (a / (1e-6 + b.abs())).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        self.rhs(&x, &mut f, &mut ws);
        let mut residual = norm(&f, &x);
        for iteration in 1..=50 {
            let Some(step) = self
                .jacobian(&x)
                .lu()
                .solve(&DVector::from_iterator(n, f.iter().map(|v| -v)))
            else {
                return Err(ClosureError::NotConverged {
                    residual,
                    iterations: iteration,
                });
            };
            let mut lambda = 1.0;
            loop {
                let trial: Vec<f64> = x
                    .iter()
                    .zip(step.iter())
                    .map(|(a, s)| a + lambda * s)
                    .collect();
                self.rhs(&trial, &mut fp, &mut ws);
                let r = norm(&fp, &trial);
                if r < residual || lambda < 1e-3 {
                    x = trial;
                    f.copy_from_slice(&fp);
                    residual = r;
                    break;
                }
                lambda *= 0.5;
            }
            let abs: f64 = f.iter().map(|v| v * v).sum::<f64>().sqrt();
            if abs < 1e-13 * (1.0 + x.iter().map(|v| v.abs()).fold(0.0, f64::max)) {
                return Ok((x, iteration));
            }
        }
        Err(ClosureError::NotConverged {
            residual,
            iterations: 50,
        })
    }

    /// The typed blow-up at `t_s` from the last finite state `last`.
    pub(crate) fn blow_up(
        &self,
        t_s: f64,
        last: &[f64],
        violated: Option<(f64, String)>,
    ) -> ClosureError {
        let mut largest: Vec<(usize, f64)> = last.iter().copied().enumerate().collect();
        largest.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
        let offending = largest
            .iter()
            .take(3)
            .map(|(i, v)| format!("{} = {v:.3e}", moment_name(&self.indices()[*i])))
            .collect::<Vec<_>>()
            .join(", ");
        ClosureError::BlowUp {
            t_s,
            offending,
            violated: violated.or_else(|| self.violated_inequality(last).map(|w| (t_s, w))),
        }
    }

    /// The first inequality that true moments satisfy and `m` breaks: a negative variance,
    /// E\[Xi⁴\] < E\[Xi²\]² (when 4th moments are states), or a covariance that is not PSD.
    pub fn violated_inequality(&self, m: &[f64]) -> Option<String> {
        let d = self.diagnose(m);
        if let Some((i, v)) = d.negative_variances.first() {
            return Some(format!("Var[X{}] = {v:.3e} < 0", i + 1));
        }
        let n = self.indices().first().map_or(0, |c| c.len());
        if self.order() >= 4 {
            for i in 0..n {
                let mut e2 = vec![0u8; n];
                e2[i] = 2;
                let mut e4 = vec![0u8; n];
                e4[i] = 4;
                if let (Some(p2), Some(p4)) = (self.position(&e2), self.position(&e4))
                    && m[p4] < m[p2] * m[p2]
                {
                    return Some(format!(
                        "E[X{0}^4] = {1:.3e} < E[X{0}^2]^2 = {2:.3e}",
                        i + 1,
                        m[p4],
                        m[p2] * m[p2]
                    ));
                }
            }
        }
        if d.covariance_not_psd {
            return Some("the covariance matrix is not positive semi-definite".to_owned());
        }
        None
    }

    /// Checks variances and the covariance of the first-and-second-order moments in `m`.
    pub fn diagnose(&self, m: &[f64]) -> Diagnostics {
        let n = self.indices().first().map_or(0, |c| c.len());
        let mean: Vec<f64> = (0..n).map(|i| self.unit(i).map_or(0.0, |p| m[p])).collect();
        let mut cov = DMatrix::<f64>::zeros(n, n);
        let mut d = Diagnostics::default();
        if self.order() < 2 {
            return d;
        }
        for i in 0..n {
            for j in 0..n {
                let mut e = vec![0u8; n];
                e[i] += 1;
                e[j] += 1;
                if let Some(p) = self.position(&e) {
                    cov[(i, j)] = m[p] - mean[i] * mean[j];
                }
            }
            if cov[(i, i)] < 0.0 {
                d.negative_variances.push((i, cov[(i, i)]));
            }
        }
        let scale = (0..n)
            .map(|i| cov[(i, i)].abs())
            .fold(0.0, f64::max)
            .max(1e-300);
        let shifted = &cov + DMatrix::<f64>::identity(n, n) * (1e-12 * scale);
        d.covariance_not_psd = shifted.cholesky().is_none();
        d
    }

    fn unit(&self, i: usize) -> Option<usize> {
        let n = self.indices().first()?.len();
        let mut e = vec![0u8; n];
        e[i] = 1;
        self.position(&e)
    }
}

/// `E[X1^2 X3]` for exponents (2, 0, 1, …).
pub fn moment_name(c: &[u8]) -> String {
    let parts: Vec<String> = c
        .iter()
        .enumerate()
        .filter(|(_, e)| **e > 0)
        .map(|(i, e)| {
            if *e == 1 {
                format!("X{}", i + 1)
            } else {
                format!("X{}^{e}", i + 1)
            }
        })
        .collect();
    format!("E[{}]", parts.join(" "))
}

impl Transient {
    /// The time average of every moment over the samples with t ≥ `from_s`, and the largest
    /// relative peak-to-peak oscillation left in that window (p2's way for its oscillating
    /// 2nd-order solution).
    pub fn average_from(&self, from_s: f64) -> (Vec<f64>, f64) {
        let rows: Vec<&Vec<f64>> = self
            .times_s
            .iter()
            .zip(&self.states)
            .filter(|(t, _)| **t >= from_s)
            .map(|(_, s)| s)
            .collect();
        let n = rows.first().map_or(0, |r| r.len());
        let count = rows.len().max(1) as f64;
        let mean: Vec<f64> = (0..n)
            .map(|i| rows.iter().map(|r| r[i]).sum::<f64>() / count)
            .collect();
        let oscillation = (0..n)
            .map(|i| {
                let (lo, hi) = rows
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
                        (a.min(r[i]), b.max(r[i]))
                    });
                (hi - lo) / (1e-12 + mean[i].abs())
            })
            .fold(0.0, f64::max);
        (mean, oscillation)
    }
}
