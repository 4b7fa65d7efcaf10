//! Level crossings: Rice's formula from spectral moments, and counting from a series.

use pararoll_numeric::{above, in_range};

use crate::RiskError;

/// Rice's up-crossing rate of level `level` by a zero-mean stationary Gaussian process with
/// spectral moments m0 (variance) and m2: ν⁺(a) = (1/2π)√(m2/m0) e^{−a²/(2 m0)}, crossings per
/// unit time (1/s for m_n in rad/s units).
///
/// # Errors
/// [`RiskError::OutOfRange`] unless m0, m2 > 0 and the level is finite.
pub fn rice_upcrossing_rate(m0: f64, m2: f64, level: f64) -> Result<f64, RiskError> {
    above("m0", m0, 0.0, "(0, inf)")?;
    above("m2", m2, 0.0, "(0, inf)")?;
    in_range("level", level, .., "finite")?;
    Ok((m2 / m0).sqrt() / std::f64::consts::TAU * (-level * level / (2.0 * m0)).exp())
}

/// Up-crossings of `level` counted in `samples` taken every `dt_s`, per unit time.
///
/// # Errors
/// [`RiskError::TooFewData`] for fewer than 2 samples; [`RiskError::OutOfRange`] for a step
/// not > 0.
pub fn counted_upcrossing_rate(samples: &[f64], dt_s: f64, level: f64) -> Result<f64, RiskError> {
    if samples.len() < 2 {
        return Err(RiskError::TooFewData {
            what: "series",
            needed: 2,
            got: samples.len(),
        });
    }
    above("dt_s", dt_s, 0.0, "(0, inf)")?;
    let count = samples
        .windows(2)
        .filter(|w| w[0] < level && w[1] >= level)
        .count();
    Ok(count as f64 / ((samples.len() - 1) as f64 * dt_s))
}
