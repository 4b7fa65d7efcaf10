//! Discrete-time ARMA(P, Q) simulation (p1 eq 1.27).

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::SynthError;
use pararoll_numeric::{finite, positive};

/// z_t = Σ_{k=1..P} a_k z_{t−k} + Σ_{l=1..Q} b_l ε_{t−l} + ε_t with ε_t ~ N(0, σ²) independent
/// (p1 eq 1.27). Units of z are those of σ (m for elevation); t counts samples.
///
/// The constructor rejects a non-stationary AR part: the reflection coefficients of the step-
/// down (reverse Levinson–Durbin) recursion must all lie in (−1, 1), which is equivalent to
/// every root of 1 − Σ a_k z^k lying outside the unit circle. Fitting a and b to a spectrum
/// belongs to the filter crate.
///
/// ```
/// use pararoll_synth::DiscreteArma;
/// use rand::SeedableRng;
/// let arma = DiscreteArma::new(vec![0.5], vec![0.3], 1.0)?;
/// let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(3);
/// let z = arma.simulate(1000, 200, &mut rng);
/// assert_eq!(z.len(), 1000);
/// assert!(DiscreteArma::new(vec![1.2], vec![], 1.0).is_err());
/// # Ok::<(), pararoll_synth::SynthError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct DiscreteArma {
    ar: Vec<f64>,
    ma: Vec<f64>,
    noise_sd: f64,
}

impl DiscreteArma {
    /// AR coefficients `ar` = a_1…a_P, MA coefficients `ma` = b_1…b_Q and the standard
    /// deviation `noise_sd` of ε.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] for a non-finite coefficient (named `ar` or `ma`), a
    /// `noise_sd` that is not finite and > 0, or a non-stationary AR part (named `ar`, with
    /// the offending reflection coefficient as value).
    pub fn new(ar: Vec<f64>, ma: Vec<f64>, noise_sd: f64) -> Result<Self, SynthError> {
        for &a in &ar {
            finite("ar", a)?;
        }
        for &b in &ma {
            finite("ma", b)?;
        }
        let noise_sd = positive("noise_sd", noise_sd)?;
        if let Some(kappa) = first_unstable_reflection(&ar) {
            return Err(SynthError::OutOfRange {
                name: "ar",
                value: kappa,
                allowed: "a stationary AR part: every reflection coefficient in (-1, 1)",
            });
        }
        Ok(Self { ar, ma, noise_sd })
    }

    /// AR coefficients a_1…a_P.
    pub fn ar(&self) -> &[f64] {
        &self.ar
    }

    /// MA coefficients b_1…b_Q.
    pub fn ma(&self) -> &[f64] {
        &self.ma
    }

    /// Standard deviation σ of the innovations.
    pub fn noise_sd(&self) -> f64 {
        self.noise_sd
    }

    /// `n` samples after discarding `burn_in` samples started from zero, so that the start-up
    /// transient has decayed.
    pub fn simulate<R: Rng + ?Sized>(&self, n: usize, burn_in: usize, rng: &mut R) -> Vec<f64> {
        let (p, q) = (self.ar.len(), self.ma.len());
        let total = n + burn_in;
        let mut z = vec![0.0; total];
        let mut eps = vec![0.0; total];
        for t in 0..total {
            let e: f64 = StandardNormal.sample(rng);
            eps[t] = self.noise_sd * e;
            let mut value = eps[t];
            for k in 1..=p.min(t) {
                value += self.ar[k - 1] * z[t - k];
            }
            for l in 1..=q.min(t) {
                value += self.ma[l - 1] * eps[t - l];
            }
            z[t] = value;
        }
        z.split_off(burn_in)
    }
}

/// Step-down recursion: the first reflection coefficient with |κ| ≥ 1, if any.
fn first_unstable_reflection(ar: &[f64]) -> Option<f64> {
    let mut phi = ar.to_vec();
    while let Some(&kappa) = phi.last() {
        if !(kappa.abs() < 1.0) {
            return Some(kappa);
        }
        let p = phi.len();
        let scale = 1.0 / (1.0 - kappa * kappa);
        let previous: Vec<f64> = (0..p - 1)
            .map(|j| (phi[j] + kappa * phi[p - 2 - j]) * scale)
            .collect();
        phi = previous;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    #[test]
    fn ar2_stationarity_triangle() {
        // Stationary iff |a2| < 1, a1 + a2 < 1, a2 − a1 < 1.
        for (a1, a2, ok) in [
            (0.5, 0.3, true),
            (0.5, 0.6, false),
            (-0.5, 0.6, false),
            (1.5, -0.6, true),
            (0.0, -1.0, false),
        ] {
            assert_eq!(
                DiscreteArma::new(vec![a1, a2], vec![], 1.0).is_ok(),
                ok,
                "{a1} {a2}"
            );
        }
    }

    #[test]
    fn ar1_variance_matches_closed_form() {
        let a: f64 = 0.8;
        let arma = DiscreteArma::new(vec![a], vec![], 2.0).unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
        let z = arma.simulate(400_000, 1000, &mut rng);
        let var = z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64;
        let exact = 4.0 / (1.0 - a * a);
        // Effective sample size n(1 − a)/(1 + a); 5 standard errors.
        let se = exact * (2.0 * (1.0 + a * a) / (1.0 - a * a) / z.len() as f64).sqrt();
        assert!((var - exact).abs() < 5.0 * se, "{var} vs {exact} ± {se}");
    }

    #[test]
    fn ma1_lag_one_covariance() {
        let b = 0.6;
        let arma = DiscreteArma::new(vec![], vec![b], 1.0).unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(5);
        let z = arma.simulate(200_000, 10, &mut rng);
        let n = z.len() as f64;
        let c1 = z.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / n;
        assert!((c1 - b).abs() < 0.02, "{c1}");
    }
}
