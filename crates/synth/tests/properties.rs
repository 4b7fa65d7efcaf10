//! Property-based tests of superposition records and sample statistics.

use pararoll_spectra::{Discretisation, Jonswap, JonswapNormalisation, PiersonMoskowitz};
use pararoll_synth::{AmplitudeRule, SampleMoments, Superposition};
use proptest::prelude::*;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// The fast uniform path equals the direct sum.
    #[test]
    fn uniform_fast_path_matches_direct_sum(seed in 0u64..10_000, n in 1usize..300, dt in 0.05f64..1.0) {
        let sea = PiersonMoskowitz::from_hs_tp(5.0, 10.0).unwrap();
        let bins = Discretisation::equal_energy(&sea, n).unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let wave = Superposition::new(&bins, AmplitudeRule::Rayleigh, &mut rng);
        let t0 = 123.4;
        let fast = wave.sample_uniform(t0, dt, 2000).unwrap();
        let scale = wave.variance_m2().sqrt();
        for (i, x) in fast.iter().enumerate() {
            let direct = wave.elevation_m(t0 + i as f64 * dt);
            prop_assert!((x - direct).abs() <= 1e-9 * scale, "sample {i}: {x} vs {direct}");
        }
    }

    /// A fixed-amplitude record has the variance Σ S Δω. Over a record of length T the sample
    /// variance differs from it by cross terms A_j A_k sin((ω_j−ω_k)T)/((ω_j−ω_k)T) and by the
    /// mean, bounded here by 5 % for 200 equal-energy components over 3 h.
    #[test]
    fn fixed_amplitude_record_has_the_spectral_variance(seed in 0u64..10_000, gamma in 1.0f64..5.0) {
        let sea = Jonswap::from_hs_tp(4.0, 9.0, gamma, JonswapNormalisation::Exact).unwrap();
        let bins = Discretisation::equal_energy(&sea, 200).unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng);
        prop_assert!((wave.variance_m2() / bins.variance_m2() - 1.0).abs() < 1e-12);
        let record = wave.sample_uniform(0.0, 0.5, 21_600).unwrap();
        let m = SampleMoments::of(&record).unwrap();
        prop_assert!((m.variance / 1.0 - 1.0).abs() < 0.05, "sample variance {}", m.variance);
    }

    /// Rayleigh amplitudes give the spectral variance in expectation: the mean of Σ R²/2 over
    /// seeds is σ² within its Monte Carlo band.
    #[test]
    fn rayleigh_variance_is_right_in_expectation(first_seed in 0u64..1_000_000) {
        let sea = PiersonMoskowitz::from_hs_tp(4.0, 9.0).unwrap();
        let bins = Discretisation::equal_energy(&sea, 50).unwrap();
        let runs = 400;
        let mut sum = 0.0;
        let mut sum_sq = 0.0;
        for s in 0..runs {
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(first_seed + s);
            let v = Superposition::new(&bins, AmplitudeRule::Rayleigh, &mut rng).variance_m2();
            sum += v;
            sum_sq += v * v;
        }
        let mean = sum / runs as f64;
        let se = ((sum_sq / runs as f64 - mean * mean) / runs as f64).sqrt();
        prop_assert!((mean - 1.0).abs() < 5.0 * se, "mean {mean} ± {se}");
    }

    /// Sample moments are invariant to a shift and scale as they should be.
    #[test]
    fn moments_transform_under_affine_maps(seed in 0u64..1000, shift in -10.0f64..10.0, scale in 0.1f64..10.0) {
        let sea = PiersonMoskowitz::from_hs_tp(4.0, 9.0).unwrap();
        let bins = Discretisation::equal_energy(&sea, 30).unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let x = Superposition::new(&bins, AmplitudeRule::Rayleigh, &mut rng).sample_uniform(0.0, 0.7, 3000).unwrap();
        let y: Vec<f64> = x.iter().map(|v| shift + scale * v).collect();
        let (a, b) = (SampleMoments::of(&x).unwrap(), SampleMoments::of(&y).unwrap());
        prop_assert!((b.mean - (shift + scale * a.mean)).abs() < 1e-9 * (1.0 + shift.abs()));
        prop_assert!((b.variance / (scale * scale * a.variance) - 1.0).abs() < 1e-9);
        prop_assert!((b.skewness - a.skewness).abs() < 1e-8);
        prop_assert!((b.kurtosis - a.kurtosis).abs() < 1e-8);
    }
}

#[test]
fn same_seed_same_series() {
    let sea = PiersonMoskowitz::from_hs_tp(4.0, 9.0).unwrap();
    let bins = Discretisation::equal_energy(&sea, 64).unwrap();
    let make = || {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(42);
        Superposition::new(&bins, AmplitudeRule::Rayleigh, &mut rng)
            .sample_uniform(0.0, 0.25, 100)
            .unwrap()
    };
    assert_eq!(make(), make());
}

#[test]
fn bad_input_is_rejected() {
    let sea = PiersonMoskowitz::from_hs_tp(4.0, 9.0).unwrap();
    let bins = Discretisation::equal_energy(&sea, 8).unwrap();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng);
    assert!(wave.sample_uniform(0.0, 0.0, 10).is_err());
    assert!(wave.sample_uniform(f64::NAN, 0.1, 10).is_err());
    assert!(SampleMoments::of(&[1.0]).is_err());
    assert!(SampleMoments::of(&[1.0, 1.0]).is_err());
    assert!(SampleMoments::of(&[1.0, f64::NAN]).is_err());
}
