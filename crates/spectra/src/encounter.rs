//! Encounter frequency and the spectrum seen by a moving ship (p2 eqs 4–6).

use crate::{G_M_S2, SpectralShape, Spectrum, SpectrumError};
use pararoll_numeric::{finite, non_negative};

/// Ship speed U = Fn √(g Lpp), m/s, at Froude number `froude` on the length between
/// perpendiculars `lpp_m` (m): the one conversion of the workspace.
pub fn speed_from_froude_m_s(froude: f64, lpp_m: f64) -> f64 {
    froude * (G_M_S2 * lpp_m).sqrt()
}

/// The Froude number Fn = U / √(g Lpp) of speed `speed_m_s` (m/s) on `lpp_m` (m).
pub fn froude_number(speed_m_s: f64, lpp_m: f64) -> f64 {
    speed_m_s / (G_M_S2 * lpp_m).sqrt()
}

/// Encounter frequency ωe = ω − ω² U cos χ / g of p2 eq 4, rad/s, for deep water.
///
/// `heading_rad` χ is measured from the wave direction (π = head seas, 0 = following seas).
/// The result is signed: in following seas it is negative for waves the ship overtakes
/// (ω > g/(U cos χ)); the encounter spectrum uses its magnitude.
pub fn encounter_frequency(omega_rad_s: f64, speed_m_s: f64, heading_rad: f64) -> f64 {
    omega_rad_s - omega_rad_s * omega_rad_s * speed_m_s * heading_rad.cos() / G_M_S2
}

/// The spectrum in encounter frequency, S_e(ωe) = Σ_branches S(ω) |dω/dωe| (p2 eqs 5–6),
/// m²·s/rad at ωe ≥ 0 rad/s.
///
/// With c = U cos χ / g:
/// - c < 0 (head and bow seas): ωe = ω + |c| ω² is one-to-one and |dω/dωe| = 1/√(1 − 4cωe)
///   as p2 eq 6.
/// - c > 0 (following and quartering seas): ωe(ω) rises to ωe* = 1/(4c) at ω = 1/(2c), falls to
///   0 at ω = 1/c and is negative beyond. Three branches reach each |ωe| < ωe*: ω below the
///   fold, ω between the fold and 1/c (both with |dω/dωe| = 1/√(1 − 4cωe)), and the overtaken
///   waves ω > 1/c (with 1/√(1 + 4cωe)). Above ωe* only the overtaken branch remains. The
///   density has an integrable (ωe* − ωe)^-½ singularity at ωe*, reported as a breakpoint so that
///   quadrature keeps the variance: ∫ S_e dωe = ∫ S dω.
/// - c = 0 (beam seas or U = 0): S_e = S.
///
/// ```
/// use pararoll_spectra::{EncounterSpectrum, Ittc, SpectralMoments};
/// let sea = Ittc::new(5.0, 9.99)?;
/// let enc = EncounterSpectrum::new(sea, 5.0, 0.0)?; // 5 m/s in following seas
/// let m0 = SpectralMoments::moment(&enc, 0, None)?;
/// assert!((m0 / sea.variance_m2() - 1.0).abs() < 1e-8);
/// # Ok::<(), pararoll_spectra::SpectrumError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EncounterSpectrum<S> {
    wave: S,
    speed_m_s: f64,
    heading_rad: f64,
    c: f64,
}

impl<S: Spectrum> EncounterSpectrum<S> {
    /// `wave` seen from a ship at speed `speed_m_s` (m/s, ≥ 0) and heading `heading_rad`.
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] unless `speed_m_s` is finite and ≥ 0 and `heading_rad`
    /// is finite.
    pub fn new(wave: S, speed_m_s: f64, heading_rad: f64) -> Result<Self, SpectrumError> {
        let u = non_negative("speed_m_s", speed_m_s)?;
        let chi = finite("heading_rad", heading_rad)?;
        let mut c = u * chi.cos() / G_M_S2;
        if c.abs() < 1e-15 {
            c = 0.0;
        }
        Ok(Self {
            wave,
            speed_m_s: u,
            heading_rad: chi,
            c,
        })
    }

    /// The underlying spectrum in wave frequency.
    pub fn wave(&self) -> &S {
        &self.wave
    }

    /// Ship speed U, m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.speed_m_s
    }

    /// Heading χ from the wave direction, rad.
    pub fn heading_rad(&self) -> f64 {
        self.heading_rad
    }

    /// Encounter frequency of wave frequency `omega_rad_s` for this ship (p2 eq 4), rad/s.
    pub fn encounter_frequency(&self, omega_rad_s: f64) -> f64 {
        omega_rad_s - self.c * omega_rad_s * omega_rad_s
    }

    /// In following seas, the largest encounter frequency 1/(4c) = g/(4U cos χ), where the
    /// density is singular; `None` otherwise.
    pub fn fold_frequency_rad_s(&self) -> Option<f64> {
        (self.c > 0.0).then(|| 0.25 / self.c)
    }

    /// Each wave frequency ω that meets `omega_e` (rad/s, ≥ 0), with |dω/dωe|.
    pub fn branches(&self, omega_e: f64) -> impl Iterator<Item = (f64, f64)> {
        self.branches_with_fold_distance(omega_e, self.fold_frequency_rad_s().map(|f| f - omega_e))
    }

    /// As [`EncounterSpectrum::branches`], given ωe* − ωe exactly when it is known, so that
    /// 1 − 4cωe = 4c(ωe* − ωe) keeps its relative precision next to the fold.
    fn branches_with_fold_distance(
        &self,
        omega_e: f64,
        fold_distance: Option<f64>,
    ) -> impl Iterator<Item = (f64, f64)> + use<S> {
        let c = self.c;
        let mut out = [(f64::NAN, 0.0); 3];
        let mut n = 0;
        if omega_e >= 0.0 && omega_e.is_finite() {
            if c == 0.0 {
                out[0] = (omega_e, 1.0);
                n = 1;
            } else {
                let disc = match fold_distance {
                    Some(d) if c > 0.0 => 4.0 * c * d,
                    _ => 1.0 - 4.0 * c * omega_e,
                };
                if disc > 0.0 {
                    let root = disc.sqrt();
                    let jac = 1.0 / root;
                    // Cancellation-free form of (1 − √disc)/(2c).
                    out[n] = (2.0 * omega_e / (1.0 + root), jac);
                    n += 1;
                    if c > 0.0 {
                        out[n] = ((1.0 + root) / (2.0 * c), jac);
                        n += 1;
                    }
                } else if disc == 0.0 && omega_e > 0.0 {
                    // Exactly at the fold the two lower branches meet with an infinite density.
                    out[n] = (0.5 / c, f64::INFINITY);
                    n += 1;
                }
                if c > 0.0 {
                    let root = (1.0 + 4.0 * c * omega_e).sqrt();
                    out[n] = ((1.0 + root) / (2.0 * c), 1.0 / root);
                    n += 1;
                }
            }
        }
        out.into_iter().take(n)
    }

    fn density_with_fold_distance(&self, omega_e: f64, fold_distance: Option<f64>) -> f64 {
        if omega_e < 0.0 {
            return 0.0;
        }
        self.branches_with_fold_distance(omega_e, fold_distance)
            .map(|(w, jac)| {
                let s = self.wave.density(w);
                if s == 0.0 { 0.0 } else { s * jac }
            })
            .sum()
    }
}

impl<S: Spectrum> Spectrum for EncounterSpectrum<S> {
    fn density(&self, omega_rad_s: f64) -> f64 {
        let fold_distance = self.fold_frequency_rad_s().map(|f| f - omega_rad_s);
        self.density_with_fold_distance(omega_rad_s, fold_distance)
    }

    fn density_offset(&self, base_rad_s: f64, offset_rad_s: f64) -> f64 {
        let omega_e = base_rad_s + offset_rad_s;
        let fold_distance = self.fold_frequency_rad_s().map(|f| {
            if f == base_rad_s {
                -offset_rad_s
            } else {
                f - omega_e
            }
        });
        self.density_with_fold_distance(omega_e, fold_distance)
    }

    fn shape(&self) -> SpectralShape {
        let wave = self.wave.shape();
        if self.c == 0.0 {
            return wave;
        }
        let map = |w: f64| self.encounter_frequency(w).abs();
        let mut breakpoints: Vec<f64> = wave
            .breakpoints_rad_s
            .iter()
            .map(|&w| map(w))
            .filter(|w| w.is_finite() && *w > 0.0)
            .collect();
        let (lower, upper, tail, peak);
        if self.c < 0.0 {
            lower = map(wave.lower_rad_s);
            upper = map(wave.upper_rad_s);
            tail = if upper.is_finite() {
                f64::INFINITY
            } else {
                0.5 * (wave.tail_exponent + 1.0)
            };
            peak = map(wave.peak_hint_rad_s);
        } else {
            let fold = 0.25 / self.c;
            // A wave breakpoint that maps next to the fold would leave a sliver between two
            // clustered pieces; the fold's own clustering covers it.
            breakpoints.retain(|b| (b - fold).abs() > 1e-2 * fold);
            breakpoints.push(fold);
            lower = 0.0;
            let overtaken = wave.upper_rad_s > 1.0 / self.c;
            upper = if overtaken {
                f64::INFINITY
            } else if wave.upper_rad_s > 0.5 / self.c {
                fold
            } else {
                map(wave.upper_rad_s)
            };
            tail = if upper.is_finite() {
                f64::INFINITY
            } else {
                0.5 * (wave.tail_exponent + 1.0)
            };
            let p = map(wave.peak_hint_rad_s);
            peak = if p > 0.0 { p } else { fold };
        }
        breakpoints.sort_by(f64::total_cmp);
        breakpoints.dedup();
        SpectralShape {
            peak_hint_rad_s: peak,
            lower_rad_s: lower,
            upper_rad_s: upper,
            tail_exponent: tail,
            breakpoints_rad_s: breakpoints,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PiersonMoskowitz;

    #[test]
    fn head_seas_jacobian_is_p2_eq_6() {
        let pm = PiersonMoskowitz::from_hs_tp(5.0, 10.0).unwrap();
        let (u, chi) = (8.0, std::f64::consts::PI);
        let enc = EncounterSpectrum::new(pm, u, chi).unwrap();
        let w = 0.6;
        let we = encounter_frequency(w, u, chi);
        let jac = 1.0 / (1.0 - 4.0 * u * we * chi.cos() / 9.81).sqrt();
        assert!((enc.density(we) / (pm.density(w) * jac) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn branches_map_back_to_the_encounter_frequency() {
        let pm = PiersonMoskowitz::from_hs_tp(5.0, 10.0).unwrap();
        let enc = EncounterSpectrum::new(pm, 6.0, 0.3).unwrap();
        let fold = enc.fold_frequency_rad_s().unwrap();
        for we in [0.1 * fold, 0.7 * fold, 0.999 * fold, 1.5 * fold] {
            let n = enc.branches(we).count();
            assert_eq!(n, if we < fold { 3 } else { 1 });
            for (w, _) in enc.branches(we) {
                assert!((enc.encounter_frequency(w).abs() - we).abs() < 1e-12 * (1.0 + we));
            }
        }
    }

    #[test]
    fn zero_speed_is_identity() {
        let pm = PiersonMoskowitz::from_hs_tp(5.0, 10.0).unwrap();
        let enc = EncounterSpectrum::new(pm, 0.0, 1.0).unwrap();
        assert_eq!(enc.density(0.5), pm.density(0.5));
        assert!(EncounterSpectrum::new(pm, -1.0, 0.0).is_err());
        assert!(EncounterSpectrum::new(pm, 1.0, f64::INFINITY).is_err());
    }
}
