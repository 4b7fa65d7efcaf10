//! Simulating the filter SDE: Euler–Maruyama and the exact discretisation.

use nalgebra::{DMatrix, DVector};
use pararoll_numeric::positive;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::{FilterError, LinearFilter, StationarySampler};

/// Where a simulation starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// x(0) = 0; the output needs a few correlation times to become stationary.
    Zero,
    /// x(0) drawn from the exact stationary distribution N(0, P), so the record is stationary
    /// from its first sample.
    Stationary,
}

/// A recording plan: `steps` steps of `dt_s`, keeping x_1 every `record_every` steps
/// (the first kept sample is the state after `record_every` steps).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Recording {
    /// Time step, s.
    pub dt_s: f64,
    /// Number of steps.
    pub steps: usize,
    /// Keep every this many steps (≥ 1).
    pub record_every: usize,
}

impl Recording {
    fn check(&self) -> Result<(), FilterError> {
        positive("dt_s", self.dt_s)?;
        pararoll_numeric::count_at_least("record_every", self.record_every, 1, "at least 1")?;
        check_samples(self.steps / self.record_every)?;
        pararoll_numeric::in_range(
            "steps",
            self.steps as f64,
            ..=MAX_STEPS,
            "at most 1e11 Euler–Maruyama steps (minutes of one core)",
        )?;
        Ok(())
    }
}

/// Most samples a simulation returns (800 MB of f64): a longer record is refused before any
/// allocation.
pub const MAX_SAMPLES: usize = 100_000_000;
/// Most Euler–Maruyama steps one simulation takes.
pub(crate) const MAX_STEPS: f64 = 1e11;

fn check_samples(samples: usize) -> Result<(), FilterError> {
    pararoll_numeric::count_within(
        "samples",
        samples,
        ..=MAX_SAMPLES,
        "at most 1e8 samples in one record (split a longer one)",
    )?;
    Ok(())
}

fn initial_state<R: Rng + ?Sized>(
    filter: &LinearFilter,
    start: Start,
    rng: &mut R,
) -> Result<DVector<f64>, FilterError> {
    let n = filter.order();
    match start {
        Start::Zero => Ok(DVector::zeros(n)),
        Start::Stationary => Ok(StationarySampler::new(filter)?.sample(rng)),
    }
}

impl LinearFilter {
    /// Euler–Maruyama on p2 eq 8: x ← x + A x dt + B √dt ξ (strong order ½, weak order 1 for
    /// this additive-noise system; the stationary variance carries an O(dt) bias). p2 uses
    /// dt = 0.001 s. Returns the recorded x_1.
    ///
    /// The step uses the sparsity of the canonical form: O(n) per step, no allocation.
    ///
    /// # Errors
    /// [`FilterError::OutOfRange`] for a bad recording plan; covariance errors for a
    /// stationary start.
    pub fn simulate_euler_maruyama<R: Rng + ?Sized>(
        &self,
        plan: Recording,
        start: Start,
        rng: &mut R,
    ) -> Result<Vec<f64>, FilterError> {
        plan.check()?;
        let n = self.order();
        let m = n / 2;
        let dt = plan.dt_s;
        let kick = self.k() * std::f64::consts::PI.sqrt() * dt.sqrt();
        let alpha = self.alpha();
        let mut x: Vec<f64> = initial_state(self, start, rng)?.iter().copied().collect();
        let mut out = Vec::with_capacity(plan.steps / plan.record_every);
        for step in 1..=plan.steps {
            let x1 = x[0];
            for i in 0..n - 1 {
                x[i] += (x[i + 1] - alpha[i] * x1) * dt;
            }
            x[n - 1] -= alpha[n - 1] * x1 * dt;
            let xi: f64 = StandardNormal.sample(rng);
            x[m - 1] += kick * xi;
            if step % plan.record_every == 0 {
                out.push(x[0]);
            }
        }
        Ok(out)
    }

    /// The exact discretisation over `dt_s`: x_{j+1} = Φ x_j + w_j with Φ = e^{A dt} and
    /// w ~ N(0, Q), Q = ∫₀^dt e^{As} B Bᵀ e^{Aᵀs} ds by Van Loan's method. Unbiased for any dt.
    ///
    /// # Errors
    /// [`FilterError::OutOfRange`] for a `dt_s` that is not finite and > 0,
    /// [`FilterError::LinearAlgebra`] when Q is not positive semi-definite (beyond rounding).
    pub fn exact_discretisation(&self, dt_s: f64) -> Result<ExactDiscretisation, FilterError> {
        positive("dt_s", dt_s)?;
        let n = self.order();
        let (a, b) = self.state_space();
        let mut van_loan = DMatrix::<f64>::zeros(2 * n, 2 * n);
        van_loan.view_mut((0, 0), (n, n)).copy_from(&(-&a * dt_s));
        van_loan
            .view_mut((0, n), (n, n))
            .copy_from(&(&b * b.transpose() * dt_s));
        van_loan
            .view_mut((n, n), (n, n))
            .copy_from(&(a.transpose() * dt_s));
        let e = van_loan.exp();
        let phi = e.view((n, n), (n, n)).transpose();
        let q = &phi * e.view((0, n), (n, n));
        let q = (&q + q.transpose()) * 0.5;
        // Noise enters one state, so Q is close to singular at small dt (its eigenvalues go as
        // dt, dt³, …, dt^(2n−1)) and rounding can make Cholesky fail on a matrix that is
        // positive semi-definite; then the symmetric square root with the rounding-level
        // negative eigenvalues set to zero is the same distribution.
        let noise_factor = match q.clone().cholesky() {
            Some(chol) => chol.l(),
            None => {
                let eig = q.symmetric_eigen();
                let largest = eig.eigenvalues.max().max(0.0);
                if eig.eigenvalues.min() < -1e-9 * largest || !(largest > 0.0) {
                    return Err(FilterError::LinearAlgebra(
                        "discretised noise covariance not positive semi-definite: the filter's \
                         state space is ill-conditioned at this dt; simulate by Euler–Maruyama \
                         (--scheme euler-maruyama) instead",
                    ));
                }
                let roots = eig.eigenvalues.map(|l| l.max(0.0).sqrt());
                &eig.eigenvectors * DMatrix::from_diagonal(&roots)
            }
        };
        Ok(ExactDiscretisation {
            phi,
            noise_factor,
            dt_s,
        })
    }
}

/// The exact one-step map of a filter (see [`LinearFilter::exact_discretisation`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ExactDiscretisation {
    phi: DMatrix<f64>,
    noise_factor: DMatrix<f64>,
    dt_s: f64,
}

impl ExactDiscretisation {
    /// Φ = e^{A dt}.
    pub fn transition(&self) -> &DMatrix<f64> {
        &self.phi
    }

    /// Lower Cholesky factor L of the step noise covariance Q = L Lᵀ.
    pub fn noise_factor(&self) -> &DMatrix<f64> {
        &self.noise_factor
    }

    /// Runs `samples` steps of dt from `start` (of `filter`, whose discretisation this is) and
    /// returns x_1 after each step.
    ///
    /// # Errors
    /// Covariance errors for a stationary start.
    pub fn simulate<R: Rng + ?Sized>(
        &self,
        filter: &LinearFilter,
        samples: usize,
        start: Start,
        rng: &mut R,
    ) -> Result<Vec<f64>, FilterError> {
        check_samples(samples)?;
        let n = self.phi.nrows();
        let mut x = initial_state(filter, start, rng)?;
        let mut next = DVector::zeros(n);
        let mut z = DVector::zeros(n);
        let mut out = Vec::with_capacity(samples);
        // The n normal draws per step dominate the cost, not the products.
        for _ in 0..samples {
            for v in z.iter_mut() {
                *v = StandardNormal.sample(rng);
            }
            self.phi.mul_to(&x, &mut next);
            next.gemv(1.0, &self.noise_factor, &z, 1.0);
            std::mem::swap(&mut x, &mut next);
            out.push(x[0]);
        }
        Ok(out)
    }

    /// The step dt, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }
}
