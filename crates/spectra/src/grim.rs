//! Grim's effective wave (p2 eqs 2–3).

use crate::{G_M_S2, SpectralShape, Spectrum, SpectrumError};
use pararoll_numeric::{finite, positive};

/// Grim's effective wave spectrum S_eff(ω) = |H_ζ(ω, χ)|² S_w(ω) (p2 eq 3), m²·s/rad.
///
/// The effective wave is the regular wave of the ship's length whose elevation amidships gives
/// the same restoring as the irregular sea. With a = ω² L cos χ /(2g), the transfer function of
/// p2 eq 2 is H = 2a sin a / (π² − a²) (real; its imaginary part is zero). It is even in a, and
/// so in cos χ; at λ = L in head or following seas, |a| = π and the removable singularity gives
/// H = 1. This type evaluates H as 2|a|/(π + |a|) · sinc(π − |a|), which is exact and has no
/// 0/0 there. `L` in p2 eq 2 is the ship length (the text calls it wave length).
///
/// `heading_rad` χ is measured from the wave direction: π is head seas, 0 following seas.
///
/// ```
/// use pararoll_spectra::{GrimEffectiveWave, Ittc, Spectrum};
/// let sea = Ittc::new(5.0, 9.99)?;
/// let eff = GrimEffectiveWave::new(sea, 262.0, std::f64::consts::PI)?;
/// assert!(eff.density(0.4) < sea.density(0.4));
/// # Ok::<(), pararoll_spectra::SpectrumError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GrimEffectiveWave<S> {
    wave: S,
    ship_length_m: f64,
    heading_rad: f64,
    half_length_cos_over_g: f64,
}

/// Below this |cos χ| a heading is beam seas (within 6e-5° of 90° or 270°): Grim's transfer
/// function vanishes at every frequency, and with it the parametric excitation.
pub const BEAM_SEAS_COS: f64 = 1e-6;

impl<S: Spectrum> GrimEffectiveWave<S> {
    /// The effective wave of `wave` for a ship of length `ship_length_m` (m) at heading
    /// `heading_rad` (rad, π = head seas).
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] unless `ship_length_m` is finite and > 0 and
    /// `heading_rad` is finite, and for beam seas (|cos χ| < 1e-6, within 6e-5° of 90° or
    /// 270°), where H = 0 at every frequency: the effective wave vanishes, and with it the
    /// parametric excitation this model describes.
    pub fn new(wave: S, ship_length_m: f64, heading_rad: f64) -> Result<Self, SpectrumError> {
        let l = positive("ship_length_m", ship_length_m)?;
        let chi = finite("heading_rad", heading_rad)?;
        if chi.cos().abs() < BEAM_SEAS_COS {
            return Err(SpectrumError::OutOfRange {
                name: "heading (beam seas)",
                value: chi.to_degrees(),
                allowed: "a heading other than 90° or 270° (beam seas: Grim's effective wave vanishes, so there is no parametric excitation to model)",
            });
        }
        Ok(Self {
            wave,
            ship_length_m: l,
            heading_rad: chi,
            half_length_cos_over_g: l * chi.cos() / (2.0 * G_M_S2),
        })
    }

    /// Grim's transfer function H_ζ(ω, χ) of p2 eq 2 (dimensionless, real).
    pub fn transfer(&self, omega_rad_s: f64) -> f64 {
        grim_transfer(omega_rad_s * omega_rad_s * self.half_length_cos_over_g)
    }

    /// The underlying sea spectrum S_w.
    pub fn wave(&self) -> &S {
        &self.wave
    }

    /// Ship length L, m.
    pub fn ship_length_m(&self) -> f64 {
        self.ship_length_m
    }

    /// Heading χ from the wave direction, rad.
    pub fn heading_rad(&self) -> f64 {
        self.heading_rad
    }
}

/// H(a) = 2a sin a/(π² − a²) written without the removable singularity at |a| = π.
fn grim_transfer(a: f64) -> f64 {
    let a = a.abs();
    if !a.is_finite() {
        return 0.0;
    }
    let pi = std::f64::consts::PI;
    2.0 * a / (pi + a) * sinc(pi - a)
}

/// sin x / x with its limit 1 at x = 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

impl<S: Spectrum> Spectrum for GrimEffectiveWave<S> {
    fn density(&self, omega_rad_s: f64) -> f64 {
        let h = self.transfer(omega_rad_s);
        h * h * self.wave.density(omega_rad_s)
    }

    fn density_offset(&self, base_rad_s: f64, offset_rad_s: f64) -> f64 {
        let h = self.transfer(base_rad_s + offset_rad_s);
        h * h * self.wave.density_offset(base_rad_s, offset_rad_s)
    }

    fn shape(&self) -> SpectralShape {
        let mut shape = self.wave.shape();
        // |H| <= 4/|a| for large a, so the tail gains four powers of ω.
        shape.tail_exponent += 4.0;
        shape
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Ittc;

    #[test]
    fn transfer_matches_the_printed_formula_away_from_the_singularity() {
        let e = GrimEffectiveWave::new(Ittc::new(5.0, 10.0).unwrap(), 262.0, 3.0).unwrap();
        for w in [0.1, 0.3, 0.7, 1.1] {
            let a: f64 = w * w * 262.0 * 3.0f64.cos() / (2.0 * 9.81);
            let printed = 2.0 * a * a.sin() / (std::f64::consts::PI.powi(2) - a * a);
            assert!((e.transfer(w) - printed).abs() < 1e-12, "w = {w}");
        }
    }

    #[test]
    fn transfer_is_one_at_lambda_equal_to_length_and_continuous() {
        let l = 262.0;
        let e =
            GrimEffectiveWave::new(Ittc::new(5.0, 10.0).unwrap(), l, std::f64::consts::PI).unwrap();
        let w = (std::f64::consts::TAU * 9.81 / l).sqrt();
        assert!((e.transfer(w) - 1.0).abs() < 1e-12);
        assert!((e.transfer(w * (1.0 + 1e-5)) - 1.0).abs() < 1e-4);
        assert!((e.transfer(w * (1.0 - 1e-5)) - 1.0).abs() < 1e-4);
    }

    #[test]
    fn beam_seas_have_no_effective_wave() {
        let sea = Ittc::new(5.0, 10.0).unwrap();
        let e = GrimEffectiveWave::new(sea, 262.0, 0.5 * std::f64::consts::PI).unwrap_err();
        assert!(e.to_string().contains("beam seas"), "{e}");
        // Just off beam seas the transfer function is already tiny: H ≈ 2a²/π².
        let near = GrimEffectiveWave::new(sea, 262.0, 0.5 * std::f64::consts::PI - 1e-5).unwrap();
        assert!(near.transfer(0.5).abs() < 1e-9);
    }

    #[test]
    fn rejects_bad_input() {
        let s = Ittc::new(5.0, 10.0).unwrap();
        assert!(GrimEffectiveWave::new(s, 0.0, 0.0).is_err());
        assert!(GrimEffectiveWave::new(s, 100.0, f64::NAN).is_err());
    }
}
