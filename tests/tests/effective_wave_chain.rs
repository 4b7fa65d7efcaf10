//! Cross-crate scenario: p2's sea state through Grim's effective wave and the encounter
//! transform, discretised for synthesis.

use std::f64::consts::PI;

use pararoll_spectra::{
    Discretisation, EncounterSpectrum, GrimEffectiveWave, Ittc, SpectralMoments, Spectrum,
};

#[test]
fn p2_effective_wave_variance_and_discretisation_agree() {
    let sea = Ittc::new(5.0, 9.99).unwrap();
    let effective = GrimEffectiveWave::new(sea, 262.0, PI).unwrap();
    let m0 = SpectralMoments::moment(&effective, 0, None).unwrap();
    // p2 Table 2 reports sample variances 0.792 and 0.796 of 100 one-hour records.
    assert!((m0 - 0.792).abs() < 0.01, "m0 = {m0}");
    for speed in [0.0, 2.0, 6.0] {
        let seen = EncounterSpectrum::new(effective, speed, PI).unwrap();
        let d = Discretisation::equal_energy(&seen, 500).unwrap();
        assert!((d.variance_m2() / m0 - 1.0).abs() < 1e-8, "speed {speed}");
        // Head seas raise every frequency.
        let mean_we: f64 = d.omega_rad_s().iter().sum::<f64>() / 500.0;
        let mean_w: f64 = Discretisation::equal_energy(&effective, 500)
            .unwrap()
            .omega_rad_s()
            .iter()
            .sum::<f64>()
            / 500.0;
        assert!(mean_we >= mean_w - 1e-12);
        assert!(seen.density(0.5).is_finite());
    }
}
