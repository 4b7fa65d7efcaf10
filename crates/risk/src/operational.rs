//! Operational risk over many sea states: a scatter diagram, or a Markov chain of sea states.

use std::ops::Bound::Excluded;

use nalgebra::{DMatrix, DVector};
use pararoll_numeric::{above, at_least, in_range};

use crate::RiskError;

/// The long-run rate Σ p_i λ_i of events over sea states with probabilities `p` (normalised
/// here) and per-state rates λ (1/h).
///
/// # Errors
/// [`RiskError::OutOfRange`] for mismatched lengths, negative or non-finite values, or
/// probabilities that sum to zero.
pub fn scatter_rate_per_h(probabilities: &[f64], rates_per_h: &[f64]) -> Result<f64, RiskError> {
    if probabilities.len() != rates_per_h.len() || probabilities.is_empty() {
        return Err(RiskError::OutOfRange {
            name: "sea states",
            value: probabilities.len() as f64,
            allowed: "one rate per probability, at least one",
        });
    }
    for (&p, &l) in probabilities.iter().zip(rates_per_h) {
        at_least("probability", p, 0.0, "[0, inf)")?;
        at_least("rate_per_h", l, 0.0, "[0, inf)")?;
    }
    let total: f64 = probabilities.iter().sum();
    above("sum of probabilities", total, 0.0, "> 0")?;
    Ok(probabilities
        .iter()
        .zip(rates_per_h)
        .map(|(p, l)| p * l)
        .sum::<f64>()
        / total)
}

/// The exact risk over `exposure_h` of a Poisson process whose rate switches with a Markov
/// chain of sea states (p1 §1.5.5): P(no event) = π0ᵀ exp((Q − Λ) T) 1, with rate matrix Q
/// (1/h, rows summing to zero), Λ = diag(λ) and initial distribution π0.
///
/// # Errors
/// [`RiskError::OutOfRange`] for inconsistent sizes, a Q whose rows do not sum to zero
/// (to 1e-9) or negative rates/probabilities.
pub fn markov_modulated_risk(
    rates_q_per_h: &DMatrix<f64>,
    event_rates_per_h: &[f64],
    initial: &[f64],
    exposure_h: f64,
) -> Result<f64, RiskError> {
    let n = event_rates_per_h.len();
    if rates_q_per_h.nrows() != n || rates_q_per_h.ncols() != n || initial.len() != n {
        return Err(RiskError::OutOfRange {
            name: "sizes",
            value: n as f64,
            allowed: "Q n×n, n event rates, n initial probabilities",
        });
    }
    for i in 0..n {
        let row: f64 = rates_q_per_h.row(i).sum();
        let zero = (Excluded(-1e-9), Excluded(1e-9));
        in_range("Q row sum", row, zero, "0 (a rate matrix)")?;
        at_least("event rate", event_rates_per_h[i], 0.0, "[0, inf)")?;
        at_least("initial probability", initial[i], 0.0, "[0, inf)")?;
    }
    let t = at_least("exposure_h", exposure_h, 0.0, "[0, inf)")?;
    let m = (rates_q_per_h
        - DMatrix::from_diagonal(&DVector::from_column_slice(event_rates_per_h)))
        * t;
    let survive =
        DVector::from_column_slice(initial).transpose() * m.exp() * DVector::from_element(n, 1.0);
    let total: f64 = initial.iter().sum();
    Ok((1.0 - survive[(0, 0)] / total).clamp(0.0, 1.0))
}
