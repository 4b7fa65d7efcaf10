//! Discrete AR(P) models fitted to a spectrum through its autocovariance (Yule–Walker), for
//! the recursive synthesis of p1 eq 1.27.

use crate::{DiscreteArma, SynthError};
use pararoll_numeric::integrate_with_tolerance;
use pararoll_numeric::{count_at_least, positive};
use pararoll_spectra::{CumulativeEnergy, Spectrum, SpectrumError};

/// An AR(P) model z_t = Σ a_k z_{t−k} + ε_t sampled every dt, fitted by Yule–Walker.
#[derive(Debug, Clone, PartialEq)]
pub struct YuleWalkerFit {
    /// The fitted recursion (MA part empty), ready to simulate (p1 eq 1.27).
    pub model: DiscreteArma,
    /// Autocovariances R(0)…R(P) used, m².
    pub autocovariance: Vec<f64>,
    /// Share of the spectrum's energy above the integration limit and so left out of R.
    pub truncated_energy_fraction: f64,
}

/// Fits AR(`order`) at sample interval `dt_s` to `spectrum`: R(τ) = ∫₀^∞ S(ω) cos(ωτ) dω at
/// τ = 0, dt, …, P·dt by quadrature up to the frequency below which all but 1e-10 of the
/// energy lies, capped at 1000 times the peak frequency for heavy tails (the share left out,
/// which bounds the change in every R(τ) relative to R(0), is reported), to 1e-10·R(0)
/// absolute, then the Yule–Walker equations by the Levinson–Durbin
/// recursion, whose innovation variance is R(0) Π (1 − κ_j²). The fit is stationary whenever
/// the autocovariance sequence is positive definite.
///
/// # Errors
/// [`SynthError::OutOfRange`] for order 0 or a `dt_s` that is not finite and > 0,
/// [`SynthError::YuleWalker`] when the autocovariance is not positive definite, and
/// quadrature errors (as [`SynthError::Spectrum`], in rad/s).
pub fn yule_walker<S: Spectrum + ?Sized>(
    spectrum: &S,
    order: usize,
    dt_s: f64,
) -> Result<YuleWalkerFit, SynthError> {
    count_at_least("order", order, 1, "at least 1")?;
    positive("dt_s", dt_s)?;
    let shape = spectrum.shape();
    let energy = CumulativeEnergy::new(spectrum)?;
    let variance = energy.variance_m2();
    let upper = if shape.upper_rad_s.is_finite() {
        shape.upper_rad_s
    } else {
        energy
            .quantile(1.0 - 1e-10)?
            .min(1000.0 * shape.peak_hint_rad_s)
    };
    let truncated_energy_fraction = 1.0 - energy.energy_below(upper)? / variance;
    let r: Vec<f64> = (0..=order)
        .map(|lag| {
            let tau = lag as f64 * dt_s;
            integrate_with_tolerance(
                |w| spectrum.density(w) * (w * tau).cos(),
                shape.lower_rad_s,
                upper,
                &shape.breakpoints_rad_s,
                1e-10,
                1e-10 * variance,
            )
            .map(|i| i.value)
            .map_err(SpectrumError::from)
        })
        .collect::<Result<_, _>>()?;
    if !(r[0] > 0.0) {
        return Err(SynthError::YuleWalker("the spectrum has zero variance"));
    }
    // Levinson–Durbin.
    let mut a: Vec<f64> = Vec::with_capacity(order);
    let mut error = r[0];
    for p in 1..=order {
        let acc: f64 = r[p]
            - a.iter()
                .enumerate()
                .map(|(j, aj)| aj * r[p - 1 - j])
                .sum::<f64>();
        let kappa = acc / error;
        if !(kappa.abs() < 1.0) {
            return Err(SynthError::YuleWalker(
                "the autocovariance is not positive definite",
            ));
        }
        let previous = a.clone();
        for j in 0..a.len() {
            a[j] = previous[j] - kappa * previous[p - 2 - j];
        }
        a.push(kappa);
        error *= 1.0 - kappa * kappa;
    }
    let model = DiscreteArma::new(a, Vec::new(), error.sqrt())
        .map_err(|_| SynthError::YuleWalker("the fitted recursion is not stationary"))?;
    Ok(YuleWalkerFit {
        model,
        autocovariance: r,
        truncated_energy_fraction,
    })
}
