//! Continuous-time Markov chains over sea states (p1 §1.5.3).

use rand::{Rng, RngExt};

use crate::SynthError;
use pararoll_numeric::{at_least, count_within, positive};

/// A continuous-time Markov chain with rate matrix Q (1/s): Q_ij ≥ 0 for i ≠ j is the rate of
/// switching from sea state i to j, and Q_ii = −Σ_{j≠i} Q_ij. The holding time in state i is
/// exponential with rate −Q_ii.
///
/// ```
/// use pararoll_synth::SeaStateChain;
/// let chain = SeaStateChain::new(vec![vec![0.0, 1e-4], vec![3e-4, 0.0]])?;
/// let pi = chain.stationary_distribution();
/// assert!((pi[0] - 0.75).abs() < 1e-12);
/// # Ok::<(), pararoll_synth::SynthError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SeaStateChain {
    rates: Vec<Vec<f64>>,
}

/// One stay of a simulated chain: the state and when it began, s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stay {
    /// Start of the stay, s.
    pub start_s: f64,
    /// Index of the sea state.
    pub state: usize,
}

impl SeaStateChain {
    /// A chain from its off-diagonal rates (1/s); the diagonal given is ignored and set so that
    /// rows sum to zero.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] for a matrix that is empty or not square (parameter
    /// `rates`), a negative or non-finite off-diagonal rate, or a state that cannot be left
    /// (all its rates zero) when there is more than one state.
    pub fn new(mut rates: Vec<Vec<f64>>) -> Result<Self, SynthError> {
        let n = rates.len();
        if n == 0 || rates.iter().any(|r| r.len() != n) {
            return Err(SynthError::OutOfRange {
                name: "rates",
                value: n as f64,
                allowed: "a non-empty square matrix",
            });
        }
        for i in 0..n {
            let mut out = 0.0;
            for j in 0..n {
                if i != j {
                    out += at_least(
                        "rates",
                        rates[i][j],
                        0.0,
                        "off-diagonal rates finite and >= 0 (1/s)",
                    )?;
                }
            }
            if n > 1 && out == 0.0 {
                return Err(SynthError::OutOfRange {
                    name: "rates",
                    value: i as f64,
                    allowed: "every state with a positive rate of leaving it",
                });
            }
            rates[i][i] = -out;
        }
        Ok(Self { rates })
    }

    /// Number of states.
    pub fn len(&self) -> usize {
        self.rates.len()
    }

    /// True for a chain without states (never: the constructor refuses it).
    pub fn is_empty(&self) -> bool {
        self.rates.is_empty()
    }

    /// The rate matrix Q, 1/s.
    pub fn rates(&self) -> &[Vec<f64>] {
        &self.rates
    }

    /// The stationary distribution π with π Q = 0, Σπ = 1, by power iteration on the
    /// uniformised chain P = I + Q/Λ (Λ slightly above the largest exit rate).
    pub fn stationary_distribution(&self) -> Vec<f64> {
        let n = self.len();
        let lambda = 1.05
            * self
                .rates
                .iter()
                .enumerate()
                .map(|(i, r)| -r[i])
                .fold(0.0, f64::max);
        if lambda == 0.0 {
            return vec![1.0];
        }
        let mut pi = vec![1.0 / n as f64; n];
        for _ in 0..100_000 {
            let mut next = pi.clone();
            for j in 0..n {
                next[j] += (0..n).map(|i| pi[i] * self.rates[i][j]).sum::<f64>() / lambda;
            }
            let change: f64 = next.iter().zip(&pi).map(|(a, b)| (a - b).abs()).sum();
            pi = next;
            if change < 1e-15 {
                break;
            }
        }
        let total: f64 = pi.iter().sum();
        pi.iter().map(|p| p / total).collect()
    }

    /// A path from `initial` over [0, `duration_s`]: the stays in order, the first at t = 0.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] for an `initial` state out of range or a `duration_s` that
    /// is not finite and > 0.
    pub fn simulate<R: Rng + ?Sized>(
        &self,
        initial: usize,
        duration_s: f64,
        rng: &mut R,
    ) -> Result<Vec<Stay>, SynthError> {
        let duration = positive("duration_s", duration_s)?;
        count_within(
            "initial",
            initial,
            ..self.len(),
            "a state index below the number of states",
        )?;
        let mut path = vec![Stay {
            start_s: 0.0,
            state: initial,
        }];
        let (mut t, mut state) = (0.0, initial);
        loop {
            let exit = -self.rates[state][state];
            if exit <= 0.0 {
                return Ok(path);
            }
            let u: f64 = rng.random();
            t += -(1.0 - u).ln() / exit;
            if t >= duration {
                return Ok(path);
            }
            let mut pick = rng.random::<f64>() * exit;
            let mut next = state;
            for (j, &q) in self.rates[state].iter().enumerate() {
                if j != state {
                    next = j;
                    if pick < q {
                        break;
                    }
                    pick -= q;
                }
            }
            state = next;
            path.push(Stay { start_s: t, state });
        }
    }
}
