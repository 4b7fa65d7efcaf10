//! The fitter's stability margin: encounter spectra that once drove a factor onto the
//! imaginary axis (a zero-damped resonance outside the band, or a pole drifting to s = 0) fit
//! to a stable filter that keeps the margin, with every pole strictly in the left half-plane.

use pararoll_filter::{
    FitOptions, LinearFilter, MIN_POLE_DAMPING_RATIO, POLE_FREQUENCY_RANGE, fit_filter, poles_of,
};
use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, Ittc};
use proptest::prelude::*;

/// The C11-class ship's length between perpendiculars, m.
const LPP_M: f64 = 262.0;

fn encountered(
    t01_s: f64,
    froude: f64,
    heading_rad: f64,
) -> EncounterSpectrum<GrimEffectiveWave<Ittc>> {
    let sea = Ittc::new(1.0, t01_s).unwrap();
    let effective = GrimEffectiveWave::new(sea, LPP_M, heading_rad).unwrap();
    let speed = pararoll_spectra::speed_from_froude_m_s(froude, LPP_M);
    EncounterSpectrum::new(effective, speed, heading_rad).unwrap()
}

fn check_fit(t01_s: f64, froude: f64, heading_rad: f64) {
    let fit = fit_filter(&encountered(t01_s, froude, heading_rad), FitOptions::new(6))
        .unwrap_or_else(|e| panic!("T01 {t01_s} s, Fn {froude}, heading {heading_rad}: {e}"));
    assert!(fit.filter.poles().iter().all(|p| p.re < 0.0));
    assert!(fit.margin.smallest_damping_ratio >= MIN_POLE_DAMPING_RATIO);
    // The frequency half of the margin, against the band's upper edge.
    let hi = fit.band_rad_s.1;
    for p in fit.filter.poles() {
        let w = p.natural_frequency_rad_s();
        assert!(
            w >= hi / POLE_FREQUENCY_RANGE && w <= hi * POLE_FREQUENCY_RANGE,
            "|p| = {w} rad/s against a band up to {hi} rad/s"
        );
    }
    // The companion-matrix roots of the published coefficients agree: the filter survives a
    // round trip through its coefficients (e.g. a TOML file read by `pararoll simulate`).
    assert!(poles_of(fit.filter.alpha()).iter().all(|p| p.re < 0.0));
    LinearFilter::new(fit.filter.alpha().to_vec(), fit.filter.k()).unwrap();
}

/// The cells of the full threshold map that failed: T01 = 7 s at Fn = 0.1 (a factor with a
/// damping ratio of 1e-16 outside the band), and T01 = 4.3 s at Fn = 0.05.
#[test]
fn the_threshold_maps_failed_cells_fit() {
    check_fit(7.0, 0.1, std::f64::consts::PI);
    check_fit(4.3, 0.05, std::f64::consts::PI);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]
    /// Any head sea of the map's range and any speed up to Fn 0.2 fits with the margin kept.
    #[test]
    fn head_seas_fit_with_the_margin(t01_s in 4.0f64..16.0, froude in 0.0f64..0.2) {
        check_fit(t01_s, froude, std::f64::consts::PI);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]
    /// Following seas at low speed, where the encounter spectrum folds towards ωe = 0 (a
    /// factor once drifted to the pole s = 0 there), fit with the margin kept too.
    #[test]
    fn following_seas_fit_with_the_margin(t01_s in 6.0f64..14.0, froude in 0.0f64..0.05) {
        check_fit(t01_s, froude, 0.0);
    }
}
