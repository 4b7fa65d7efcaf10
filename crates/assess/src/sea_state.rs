//! From a sea state of the assessment to the spectrum the ship meets: the sea (PM, JONSWAP or
//! ITTC), Grim's effective wave over the ship's length (p2 eqs 2–3) and the encounter
//! spectrum at its speed and heading (p2 eqs 4–6).

use std::sync::Arc;

use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, SeaSpectrum, Spectrum};

use crate::AssessError;
use crate::spec::SeaStateSpec;

impl SeaStateSpec {
    /// The sea spectrum alone, S(ω) in m²·s/rad. PM takes `hs` and `tp`; JONSWAP `hs`, `tp`
    /// and optionally `gamma` (3.3); ITTC `hs` (H1/3) and `t01`.
    ///
    /// # Errors
    /// [`AssessError::Config`] naming a missing or inapplicable field; [`AssessError::Spectrum`]
    /// for values the spectrum rejects.
    pub fn sea_spectrum(&self) -> Result<Arc<dyn Spectrum>, AssessError> {
        let not_here = |names: &[(&str, bool)]| -> Result<(), AssessError> {
            match names.iter().find(|(_, given)| *given) {
                Some((name, _)) => Err(AssessError::Config(format!(
                    "{name}: does not apply to kind = \"{}\"",
                    self.kind
                ))),
                None => Ok(()),
            }
        };
        let needs =
            |what: &str| AssessError::Config(format!("kind = \"{}\" needs {what}", self.kind));
        let sea = match self.kind.as_str() {
            "pm" => {
                not_here(&[("t01", self.t01.is_some()), ("gamma", self.gamma.is_some())])?;
                let (Some(hs_m), Some(tp_s)) = (self.hs, self.tp) else {
                    return Err(needs("hs and tp"));
                };
                SeaSpectrum::PiersonMoskowitz { hs_m, tp_s }
            }
            "jonswap" => {
                not_here(&[("t01", self.t01.is_some())])?;
                let (Some(hs), Some(tp)) = (self.hs, self.tp) else {
                    return Err(needs("hs and tp"));
                };
                SeaSpectrum::jonswap(hs, tp, self.gamma, false)
            }
            "ittc" => {
                not_here(&[("tp", self.tp.is_some()), ("gamma", self.gamma.is_some())])?;
                let (Some(h13_m), Some(t01_s)) = (self.hs, self.t01) else {
                    return Err(needs("hs (H1/3) and t01"));
                };
                SeaSpectrum::Ittc { h13_m, t01_s }
            }
            other => {
                return Err(AssessError::Config(format!(
                    "kind = \"{other}\": allowed \"pm\", \"jonswap\" or \"ittc\""
                )));
            }
        };
        Ok(sea.build()?)
    }

    /// What the ship meets: Grim's effective wave over `lpp_m` (p2 eqs 2–3) in encounter
    /// frequency at `speed_m_s` and `heading_deg` from the wave direction (p2 eqs 4–6; 180°
    /// head seas).
    ///
    /// # Errors
    /// As [`SeaStateSpec::sea_spectrum`]; [`AssessError::Spectrum`] for beam seas, where the
    /// effective wave vanishes, and for other values the transforms reject.
    pub fn encountered_spectrum(
        &self,
        lpp_m: f64,
        speed_m_s: f64,
        heading_deg: f64,
    ) -> Result<Arc<dyn Spectrum>, AssessError> {
        let heading_rad = heading_deg.to_radians();
        let effective = Arc::new(GrimEffectiveWave::new(
            self.sea_spectrum()?,
            lpp_m,
            heading_rad,
        )?);
        Ok(Arc::new(EncounterSpectrum::new(
            effective,
            speed_m_s,
            heading_rad,
        )?))
    }
}
