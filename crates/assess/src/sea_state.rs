//! From a sea state of the assessment to the spectrum the ship meets: the sea (PM, JONSWAP or
//! ITTC), Grim's effective wave over the ship's length (p2 eqs 2–3) and the encounter
//! spectrum at its speed and heading (p2 eqs 4–6).

use std::sync::Arc;

use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, Spectrum};

use crate::AssessError;
use crate::sea_state_spec::SeaStateSpec;

impl SeaStateSpec {
    /// The sea spectrum alone, S(ω) in m²·s/rad: PM from `hs` and `tp`, JONSWAP from `hs`,
    /// `tp` and `gamma` (default 3.3), ITTC from `hs` (H1/3) and `t01` (p2 eq 1).
    ///
    /// # Errors
    /// None in practice: the sea state's check built the same spectrum; a failure would be an
    /// [`AssessError::Spectrum`].
    pub fn sea_spectrum(&self) -> Result<Arc<dyn Spectrum>, AssessError> {
        Ok(self.sea.build()?)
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
