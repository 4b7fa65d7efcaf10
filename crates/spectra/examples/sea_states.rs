//! Hs, T01, Tz and Tp of p2's ITTC sea, its effective wave for a 262 m ship and that wave in
//! encounter frequency at 8 knots in head seas (p2 eqs 1–6).
//!
//! `cargo run -p pararoll-spectra --example sea_states`

use std::f64::consts::PI;
use std::sync::Arc;

use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, Ittc, SpectralMoments, Spectrum};

fn main() -> Result<(), pararoll_spectra::SpectrumError> {
    let sea: Arc<dyn Spectrum> = Arc::new(Ittc::new(5.0, 9.99)?);
    let effective: Arc<dyn Spectrum> = Arc::new(GrimEffectiveWave::new(sea.clone(), 262.0, PI)?);
    let seen = EncounterSpectrum::new(effective.clone(), 8.0 * 0.5144, PI)?;
    println!(
        "{:<28} {:>10} {:>8} {:>8}",
        "spectrum", "m0 (m²)", "T01 (s)", "Tp (s)"
    );
    for (name, s) in [
        ("ITTC sea", &sea),
        ("effective wave, L = 262 m", &effective),
    ] {
        let m = SpectralMoments::of(s.as_ref(), None)?;
        println!(
            "{name:<28} {:>10.4} {:>8.2} {:>8.2}",
            m.m0(),
            m.t01_s(),
            m.tp_s()
        );
    }
    let m0 = SpectralMoments::moment(&seen, 0, None)?;
    println!("{:<28} {m0:>10.4}", "… in encounter, 8 kn");
    Ok(())
}
