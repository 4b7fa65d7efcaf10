//! Spectra in ordinary frequency, the convention of MHKiT and WAFO's Hz outputs: S(f) in m²/Hz
//! at f in Hz. With ω = 2πf and S(f) df = S(ω) dω, S(f) = 2π S(ω).

use std::f64::consts::TAU;

use crate::{Spectrum, SpectrumError, TabulatedSpectrum};

/// S(f) = 2π S(2πf) in m²/Hz of `spectrum` at `f_hz` (Hz).
pub fn density_per_hz<S: Spectrum + ?Sized>(spectrum: &S, f_hz: f64) -> f64 {
    TAU * spectrum.density(TAU * f_hz)
}

impl TabulatedSpectrum {
    /// A table given in Hz: `s_m2_per_hz` (m²/Hz) at `f_hz` (Hz), stored as S(ω) = S(f)/(2π)
    /// at ω = 2πf, so the variance is unchanged.
    ///
    /// # Errors
    /// As [`TabulatedSpectrum::new`].
    pub fn from_hz(f_hz: &[f64], s_m2_per_hz: &[f64]) -> Result<Self, SpectrumError> {
        Self::new(
            f_hz.iter().map(|f| TAU * f).collect(),
            s_m2_per_hz.iter().map(|s| s / TAU).collect(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{PiersonMoskowitz, SpectralMoments};

    #[test]
    fn hertz_round_trip_keeps_density_and_variance() {
        let pm = PiersonMoskowitz::from_hs_tp(4.0, 10.0).unwrap();
        let f: Vec<f64> = (1..4000).map(|i| f64::from(i) * 1e-3 * 0.5).collect();
        let s: Vec<f64> = f.iter().map(|&f| density_per_hz(&pm, f)).collect();
        let table = TabulatedSpectrum::from_hz(&f, &s).unwrap();
        for w in [0.6, 0.9, 1.5] {
            assert!((table.density(w) / pm.density(w) - 1.0).abs() < 1e-4, "{w}");
        }
        let m0 = SpectralMoments::of(&table, None).unwrap().m0();
        assert!((m0 / 1.0 - 1.0).abs() < 1e-3, "m0 {m0} vs (Hs/4)² = 1");
    }
}
