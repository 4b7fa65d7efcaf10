//! Property-based tests of the spectra crate's invariants over physical parameter ranges.

use pararoll_spectra::{
    Discretisation, EncounterSpectrum, GrimEffectiveWave, Ittc, Jonswap, JonswapNormalisation,
    PiersonMoskowitz, SpectralMoments, Spectrum,
};
use proptest::prelude::*;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn pm_hs_form_has_m0_hs2_over_16(hs in 0.2f64..25.0, tp in 2.0f64..25.0) {
        let s = PiersonMoskowitz::from_hs_tp(hs, tp).unwrap();
        let m0 = SpectralMoments::moment(&s, 0, None).unwrap();
        prop_assert!(rel(m0, hs * hs / 16.0) < 1e-9, "m0 = {m0}");
    }

    #[test]
    fn exact_jonswap_has_m0_hs2_over_16(hs in 0.2f64..25.0, tp in 2.0f64..25.0, gamma in 1.0f64..7.0) {
        let s = Jonswap::from_hs_tp(hs, tp, gamma, JonswapNormalisation::Exact).unwrap();
        let m0 = SpectralMoments::moment(&s, 0, None).unwrap();
        prop_assert!(rel(m0, hs * hs / 16.0) < 1e-9, "m0 = {m0}");
        let m = SpectralMoments::of(&s, None).unwrap();
        prop_assert!(rel(m.tp_s(), tp) < 1e-6, "tp = {}", m.tp_s());
    }

    #[test]
    fn ittc_recovers_t01(h in 0.5f64..15.0, t01 in 3.0f64..20.0) {
        let s = Ittc::new(h, t01).unwrap();
        let m = SpectralMoments::of(&s, None).unwrap();
        // The printed constants 173 and 691 give 2π m0/m1 = 1.000064 T01.
        prop_assert!(rel(m.t01_s(), t01) < 1e-4, "T01 = {}", m.t01_s());
        prop_assert!(rel(m.hs_m(), h) < 1e-3, "Hs = {}", m.hs_m());
    }

    #[test]
    fn encounter_transform_conserves_variance(
        hs in 0.5f64..15.0, tp in 4.0f64..20.0, gamma in 1.0f64..5.0,
        speed in 0.0f64..15.0, heading_deg in 0.0f64..360.0,
    ) {
        let sea = Jonswap::from_hs_tp(hs, tp, gamma, JonswapNormalisation::Standard).unwrap();
        let m0 = SpectralMoments::moment(&sea, 0, None).unwrap();
        let enc = EncounterSpectrum::new(sea, speed, heading_deg.to_radians()).unwrap();
        let m0e = SpectralMoments::moment(&enc, 0, None).unwrap();
        prop_assert!(rel(m0e, m0) < 1e-8, "m0 = {m0}, encounter m0 = {m0e}");
    }

    #[test]
    fn effective_wave_in_encounter_frequency_conserves_its_variance(
        speed in 0.0f64..12.0, following in proptest::bool::ANY, length in 100.0f64..350.0,
    ) {
        let heading = if following { 0.0 } else { PI };
        let eff = GrimEffectiveWave::new(Ittc::new(5.0, 9.99).unwrap(), length, heading).unwrap();
        let m0 = SpectralMoments::moment(&eff, 0, None).unwrap();
        let enc = EncounterSpectrum::new(eff, speed, heading).unwrap();
        let m0e = SpectralMoments::moment(&enc, 0, None).unwrap();
        // Following seas fold ω onto ωe with an integrable 1/√ singularity of the Jacobian at
        // ωe = g/(4U); the adaptive quadrature there reaches about 1e-8 relative, not better.
        // In head seas the effective wave's zeros (Grim's factor) cost the same: 1.0e-8 was
        // seen at U = 6.49 m/s, L = 215 m, against the quadrature's 1e-10 target.
        let tolerance = if following { 1e-6 } else { 5e-8 };
        prop_assert!(rel(m0e, m0) < tolerance, "m0 = {m0}, encounter m0 = {m0e}");
    }

    #[test]
    fn grim_factor_is_even_in_cos_chi(length in 50.0f64..400.0, chi in 0.0f64..PI, omega in 0.05f64..3.0) {
        let sea = Ittc::new(5.0, 9.99).unwrap();
        let a = GrimEffectiveWave::new(sea, length, chi).unwrap();
        let b = GrimEffectiveWave::new(sea, length, PI - chi).unwrap();
        prop_assert!((a.transfer(omega) - b.transfer(omega)).abs() < 1e-12);
    }

    #[test]
    fn grim_factor_is_one_at_lambda_equal_length(length in 20.0f64..500.0) {
        let sea = Ittc::new(5.0, 9.99).unwrap();
        let head = GrimEffectiveWave::new(sea, length, PI).unwrap();
        let omega = (2.0 * PI * 9.81 / length).sqrt();
        prop_assert!((head.transfer(omega) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn equal_energy_bins_are_equal_and_sum_to_the_variance(
        hs in 0.5f64..15.0, tp in 4.0f64..20.0, gamma in 1.0f64..7.0, n in 1usize..300,
    ) {
        let sea = Jonswap::from_hs_tp(hs, tp, gamma, JonswapNormalisation::Standard).unwrap();
        let d = Discretisation::equal_energy(&sea, n).unwrap();
        let share = d.spectrum_variance_m2() / n as f64;
        for (k, (&w, &dw)) in d.omega_rad_s().iter().zip(d.delta_omega_rad_s()).enumerate() {
            prop_assert!(rel(sea.density(w) * dw, share) < 1e-12, "bin {k}");
        }
        prop_assert!(d.relative_variance_error().abs() < 1e-10);
        let m0 = SpectralMoments::moment(&sea, 0, None).unwrap();
        prop_assert!(rel(d.variance_m2(), m0) < 1e-9);
        // Quantiles are strictly increasing.
        prop_assert!(d.omega_rad_s().windows(2).all(|p| p[0] < p[1]));
    }

    #[test]
    fn uniform_bins_sum_to_the_variance(hs in 0.5f64..15.0, tp in 4.0f64..20.0, gamma in 1.0f64..7.0) {
        let sea = Jonswap::from_hs_tp(hs, tp, gamma, JonswapNormalisation::Exact).unwrap();
        let d = Discretisation::uniform(&sea, 1000, None).unwrap();
        // Truncation 1e-4 plus the midpoint rule's O(Δω²) error.
        prop_assert!(d.relative_variance_error().abs() < 3e-4, "{}", d.relative_variance_error());
    }
}

#[test]
fn random_frequencies_follow_the_normalised_spectrum() {
    for seed in 0..16u64 {
        // p1 eq 1.25: the drawn ω have density S(ω)/σ². For PM, S = A ω⁻⁵ exp(−B ω⁻⁴) with
        // B = 5/4 ωp⁴, so the distribution function is F(ω) = exp(−B ω⁻⁴) in closed form.
        let (hs, tp) = (4.0, 9.0);
        let sea = PiersonMoskowitz::from_hs_tp(hs, tp).unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let n = 5000;
        let d = Discretisation::random_frequencies(&sea, n, &mut rng).unwrap();
        let omega = d.omega_rad_s();
        assert!(omega.windows(2).all(|p| p[0] <= p[1]));
        let b = 1.25 * (std::f64::consts::TAU / tp).powi(4);
        let cdf = |w: f64| (-b / w.powi(4)).exp();
        // Kolmogorov–Smirnov distance against F; the 0.1 % critical value is 1.95/√n.
        let ks = omega
            .iter()
            .enumerate()
            .map(|(i, w)| {
                let f = cdf(*w);
                (f - i as f64 / n as f64).max((i + 1) as f64 / n as f64 - f)
            })
            .fold(0.0, f64::max);
        assert!(
            ks < 1.95 / (n as f64).sqrt(),
            "seed {seed}: KS distance {ks}"
        );
    }
}
