//! Draws of the filter state from its stationary distribution N(0, P), P from the Lyapunov
//! equation A P + P Aᵀ + B Bᵀ = 0 (p2 eq 8): the start of a realisation that is stationary
//! from t = 0.

use nalgebra::{DMatrix, DVector};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::{FilterError, LinearFilter};

/// The Cholesky factor L of the stationary covariance P = L Lᵀ, computed once; each draw is
/// L z with z standard normal (n draws from the generator, in order).
#[derive(Debug, Clone)]
pub struct StationarySampler {
    factor: DMatrix<f64>,
}

impl StationarySampler {
    /// The sampler for `filter`.
    ///
    /// # Errors
    /// [`FilterError::LinearAlgebra`] if P is singular or not positive definite.
    pub fn new(filter: &LinearFilter) -> Result<Self, FilterError> {
        let factor = filter
            .stationary_covariance()?
            .cholesky()
            .ok_or(FilterError::LinearAlgebra(
                "stationary covariance not positive definite",
            ))?
            .l();
        Ok(Self { factor })
    }

    /// One state drawn from N(0, P); its first entry is the filter output (m for an elevation).
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> DVector<f64> {
        let n = self.factor.nrows();
        let z = DVector::from_iterator(n, (0..n).map(|_| StandardNormal.sample(rng)));
        &self.factor * z
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    #[test]
    fn sample_covariance_approaches_the_lyapunov_solution() {
        let filter =
            LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
        let p = filter.stationary_covariance().unwrap();
        let sampler = StationarySampler::new(&filter).unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(5);
        let draws = 40_000;
        let mut c = DMatrix::<f64>::zeros(6, 6);
        for _ in 0..draws {
            let x = sampler.sample(&mut rng);
            c += &x * x.transpose();
        }
        c /= draws as f64;
        for i in 0..6 {
            // Standard error of a variance estimate is √(2/draws) relative: 0.7 %.
            let rel = (c[(i, i)] - p[(i, i)]).abs() / p[(i, i)];
            assert!(
                rel < 0.04,
                "P[{i},{i}] = {}, sampled {}",
                p[(i, i)],
                c[(i, i)]
            );
        }
    }
}
