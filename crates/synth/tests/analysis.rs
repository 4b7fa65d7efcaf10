//! FFT synthesis, Welch PSD, Markov switching, disordered process and histograms.

use pararoll_spectra::{Discretisation, Jonswap, JonswapNormalisation, PiersonMoskowitz, Spectrum};
use pararoll_synth::{
    AmplitudeRule, DisorderedProcess, FftGrid, HistogramDensity, NonStationarySea, SampleMoments,
    SeaStateChain, Superposition, WelchOptions, WelchPsd,
};
use proptest::prelude::*;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

fn rng(seed: u64) -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(seed)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// On the FFT grid the FFT path equals the direct sum, including a zero-frequency
    /// component, several components per line and lines above Nyquist.
    #[test]
    fn fft_equals_direct_sum_on_the_grid(seed in 0u64..10_000, n in 1usize..400, t0 in -100.0f64..100.0) {
        let sea = Jonswap::from_hs_tp(5.0, 10.0, 3.3, JonswapNormalisation::Standard).unwrap();
        let bins = Discretisation::equal_energy(&sea, n).unwrap();
        let grid = FftGrid::for_record(1800.0, 0.5).unwrap();
        prop_assert!(grid.period_s() >= 1800.0);
        let unsnapped = Superposition::new(&bins, AmplitudeRule::Rayleigh, &mut rng(seed));
        let base = unsnapped.snapped_to(&grid);
        prop_assert!(base.is_on_grid(&grid));
        // Snapping moves frequencies by at most half a line and keeps every amplitude.
        prop_assert!((base.variance_m2() - unsnapped.variance_m2()).abs() < 1e-12);
        for (a, b) in base.omega_rad_s().iter().zip(unsnapped.omega_rad_s()) {
            prop_assert!((a - b).abs() <= 0.5 * grid.delta_omega_rad_s() * (1.0 + 1e-12));
        }
        let dw = grid.delta_omega_rad_s();
        let mut omega = base.omega_rad_s().to_vec();
        let mut amp = base.amplitude_m().to_vec();
        let mut phase = base.phase_rad().to_vec();
        omega.extend([0.0, 3.0 * dw, 3.0 * dw, (grid.samples() as f64 + 5.0) * dw]);
        amp.extend([0.3, 0.2, 0.1, 0.05]);
        phase.extend([0.4, -1.0, 2.0, 0.7]);
        let wave = Superposition::from_components(omega, amp, phase).unwrap();
        let samples = 3000;
        let fft = wave.sample_fft(t0, &grid, samples).unwrap();
        let scale = wave.variance_m2().sqrt();
        for (j, x) in fft.iter().enumerate() {
            let direct = wave.elevation_m(t0 + j as f64 * 0.5);
            prop_assert!((x - direct).abs() <= 1e-9 * scale, "sample {j}: {x} vs {direct}");
        }
    }

    /// Off the grid, sample_fft moves nothing: it equals the direct sum too.
    #[test]
    fn off_grid_components_are_handled_exactly(seed in 0u64..10_000) {
        let sea = PiersonMoskowitz::from_hs_tp(3.0, 8.0).unwrap();
        let bins = Discretisation::random_frequencies(&sea, 50, &mut rng(seed)).unwrap();
        let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng(seed + 1));
        let grid = FftGrid::for_record(600.0, 0.25).unwrap();
        prop_assert!(!wave.is_on_grid(&grid));
        let x = wave.sample_fft(0.0, &grid, 2000).unwrap();
        for (j, v) in x.iter().enumerate().step_by(97) {
            prop_assert!((v - wave.elevation_m(j as f64 * 0.25)).abs() < 1e-9);
        }
    }

    /// Markov occupation fractions approach the stationary distribution.
    #[test]
    fn markov_occupation_matches_stationary_distribution(seed in 0u64..10_000, a in 0.2f64..5.0, b in 0.2f64..5.0) {
        let chain = SeaStateChain::new(vec![
            vec![0.0, a, 0.5],
            vec![1.0, 0.0, b],
            vec![0.7, 0.3, 0.0],
        ]).unwrap();
        let pi = chain.stationary_distribution();
        // π Q = 0.
        for j in 0..3 {
            let r: f64 = (0..3).map(|i| pi[i] * chain.rates()[i][j]).sum();
            prop_assert!(r.abs() < 1e-10);
        }
        let duration = 20_000.0;
        let path = chain.simulate(0, duration, &mut rng(seed)).unwrap();
        let mut time = [0.0; 3];
        for (k, stay) in path.iter().enumerate() {
            let end = path.get(k + 1).map_or(duration, |s| s.start_s);
            time[stay.state] += end - stay.start_s;
        }
        for s in 0..3 {
            prop_assert!((time[s] / duration - pi[s]).abs() < 0.03, "state {s}: {} vs {}", time[s] / duration, pi[s]);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// The Welch PSD of a long Rayleigh record lies within its χ² band of S. The amplitudes
    /// are drawn once per record, so each Welch bin also carries the scatter of the few
    /// hundred R_k² inside it (about 5 % with 20 000 components); the 5σ band of the
    /// segment average covers both.
    #[test]
    fn welch_psd_of_a_long_record_lies_in_its_band(seed in 0u64..1_000_000, gamma in 1.0f64..4.0) {
    let sea = Jonswap::from_hs_tp(4.0, 9.0, gamma, JonswapNormalisation::Exact).unwrap();
    let bins = Discretisation::equal_energy(&sea, 20_000).unwrap();
    let dt = 0.5;
    let grid = FftGrid::for_record(8.0 * 3600.0, dt).unwrap();
    let wave = Superposition::new(&bins, AmplitudeRule::Rayleigh, &mut rng(seed)).snapped_to(&grid);
    let record = wave
        .sample_fft(0.0, &grid, (8.0 * 3600.0 / dt) as usize)
        .unwrap();
    let psd = WelchPsd::estimate(&record, dt, WelchOptions::new(1024)).unwrap();
    prop_assert!(psd.averages > 100, "{}", psd.averages);
    let band = 5.0 * (1.0 / psd.averages as f64).sqrt();
    let peak = sea.density(2.0 * std::f64::consts::PI / 9.0);
    let mut ratios = Vec::new();
    for (&w, &s_hat) in psd.omega_rad_s.iter().zip(&psd.density) {
        let s = sea.density(w);
        if s > 0.2 * peak {
            let ratio = s_hat / s;
            prop_assert!(
                (ratio - 1.0).abs() < band,
                "omega {w}: ratio {ratio}, band {band}"
            );
            ratios.push(ratio);
        }
    }
    // The mean ratio follows the record's own variance, which for a narrow-band sea scatters
    // by about 5 % over 8 hours (some 900 degrees of freedom): compare with that.
    let var = SampleMoments::of(&record).unwrap().variance;
    let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
    prop_assert!((mean / var - 1.0).abs() < 0.05, "mean ratio {mean}, record variance {var}");
    prop_assert!((var - 1.0).abs() < 0.2, "record variance {var}");
    // The estimate integrates to the record's variance (Parseval, up to window leakage).
    let dw = psd.omega_rad_s[1];
    let integral: f64 = psd.density.iter().sum::<f64>() * dw;
    prop_assert!((integral / var - 1.0).abs() < 0.02, "{integral} vs {var}");
}
}

#[test]
fn switching_sea_has_no_jumps() {
    let calm = PiersonMoskowitz::from_hs_tp(2.0, 8.0).unwrap();
    let storm = PiersonMoskowitz::from_hs_tp(7.0, 12.0).unwrap();
    let make = |s: &PiersonMoskowitz, seed| {
        let bins = Discretisation::equal_energy(s, 200).unwrap();
        Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng(seed))
    };
    let chain = SeaStateChain::new(vec![vec![0.0, 1.0 / 600.0], vec![1.0 / 600.0, 0.0]]).unwrap();
    let path = chain.simulate(0, 7200.0, &mut rng(3)).unwrap();
    assert!(path.len() > 3);
    let sea =
        NonStationarySea::new(vec![make(&calm, 1), make(&storm, 2)], path.clone(), 30.0).unwrap();
    for stay in &path[1..] {
        let t = stay.start_s;
        let jump = (sea.elevation_m(t + 1e-6) - sea.elevation_m(t - 1e-6)).abs();
        assert!(jump < 1e-3, "jump {jump} at {t}");
    }
}

#[test]
fn disordered_process_has_its_variance() {
    let sea = PiersonMoskowitz::from_hs_tp(4.0, 9.0).unwrap();
    let bins = Discretisation::equal_energy(&sea, 100).unwrap();
    let p = DisorderedProcess::naive(&bins, 0.01).unwrap();
    let mut total = 0.0;
    let runs = 20;
    for seed in 0..runs {
        let y = p.sample_uniform(0.5, 7200, &mut rng(seed)).unwrap();
        total += SampleMoments::of(&y).unwrap().variance;
    }
    let mean = total / runs as f64;
    assert!(
        (mean / p.variance_m2() - 1.0).abs() < 0.05,
        "{mean} vs {}",
        p.variance_m2()
    );
    assert!((p.variance_m2() - 1.0).abs() < 1e-9);
}

#[test]
fn histogram_density_of_uniform_samples_is_one_within_binomial_error() {
    // i.i.d. uniform samples on [0, 1): each of 40 bins holds a fraction p = 1/40, so its
    // density estimate is 1 with standard error √(p(1 − p)/n)/p.
    let mut r = rng(8);
    let n = 200_000;
    let x: Vec<f64> = (0..n)
        .map(|_| (rand::Rng::next_u64(&mut r) >> 11) as f64 / (1u64 << 53) as f64)
        .collect();
    let bins = 40;
    let h = HistogramDensity::new(&x, bins, Some((0.0, 1.0))).unwrap();
    assert_eq!(h.outside, 0);
    assert_eq!(h.density.len(), bins);
    let p = 1.0 / bins as f64;
    let se = (p * (1.0 - p) / n as f64).sqrt() / p;
    for (k, d) in h.density.iter().enumerate() {
        assert!(
            (d - 1.0).abs() < 5.0 * se,
            "bin {k}: density {d}, expected 1 ± {se}"
        );
    }
    // Samples outside a given range are counted, not binned.
    let h = HistogramDensity::new(&x, bins, Some((0.0, 0.5))).unwrap();
    let expected = n as f64 * 0.5;
    assert!((h.outside as f64 - expected).abs() < 5.0 * (n as f64 * 0.25).sqrt());
    assert!(HistogramDensity::new(&x, 0, None).is_err());
    assert!(HistogramDensity::new(&[1.0, 1.0], 4, None).is_err());
}

/// Kolmogorov–Smirnov test of Gaussian marginals of Rayleigh-amplitude records, over many
/// independent records (one sample each, so the samples are independent). Slow:
/// `cargo test -p pararoll-synth --release -- --ignored gaussian_marginals`.
#[test]
#[ignore = "slow statistical test; run with --ignored"]
fn gaussian_marginals_pass_kolmogorov_smirnov() {
    let sea = PiersonMoskowitz::from_hs_tp(4.0, 9.0).unwrap();
    let bins = Discretisation::equal_energy(&sea, 20).unwrap();
    let n = 20_000;
    let mut x: Vec<f64> = (0..n)
        .map(|seed| {
            Superposition::new(&bins, AmplitudeRule::Rayleigh, &mut rng(seed)).elevation_m(100.0)
        })
        .collect();
    x.sort_by(f64::total_cmp);
    let sd = 1.0; // Hs = 4 m gives σ = 1 m.
    let cdf = |v: f64| 0.5 * (1.0 + erf(v / (sd * std::f64::consts::SQRT_2)));
    let d = x
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            let f = cdf(v);
            (f - i as f64 / n as f64)
                .abs()
                .max(((i + 1) as f64 / n as f64 - f).abs())
        })
        .fold(0.0, f64::max);
    // 1 % critical value 1.63/√n.
    assert!(d < 1.63 / (n as f64).sqrt(), "KS statistic {d}");
}

/// Abramowitz–Stegun 7.1.26 (|error| < 1.5e-7), enough for a KS test.
fn erf(x: f64) -> f64 {
    let t = 1.0 / (1.0 + 0.327_591_1 * x.abs());
    let y = 1.0
        - (((((1.061_405_429 * t - 1.453_152_027) * t) + 1.421_413_741) * t - 0.284_496_736) * t
            + 0.254_829_592)
            * t
            * (-x * x).exp();
    if x >= 0.0 { y } else { -y }
}

#[test]
fn yule_walker_matches_the_variance_and_is_stationary() {
    // Hs = 4 m: m0 = 1 m². The AR(P) fit reproduces R(0)…R(P), so its stationary variance
    // is R(0) = m0 up to the truncated tail, whatever the fit's spectral accuracy.
    let sea = PiersonMoskowitz::from_hs_tp(4.0, 9.0).unwrap();
    let fit = pararoll_synth::yule_walker(&sea, 12, 0.5).unwrap();
    assert!(fit.truncated_energy_fraction < 1e-9);
    assert!(
        (fit.autocovariance[0] - 1.0).abs() < 1e-8,
        "{}",
        fit.autocovariance[0]
    );
    let z = fit.model.simulate(400_000, 2000, &mut rng(4));
    let zv = z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64;
    assert!((zv - 1.0).abs() < 0.05, "{zv}");
    assert!(pararoll_synth::yule_walker(&sea, 0, 0.5).is_err());
    assert!(pararoll_synth::yule_walker(&sea, 4, f64::NAN).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// The mean of the Welch estimates of several records is, bin by bin, the mean of the
    /// estimates made one at a time, with the segments counted over all records.
    #[test]
    fn welch_mean_of_records_is_the_mean_of_their_estimates(
        records in proptest::collection::vec(proptest::collection::vec(-3.0f64..3.0, 64..200), 1..5),
    ) {
        let options = WelchOptions::new(32);
        let mean = WelchPsd::mean_of(&records, 0.5, options).unwrap();
        let each: Vec<WelchPsd> = records
            .iter()
            .map(|r| WelchPsd::estimate(r, 0.5, options).unwrap())
            .collect();
        prop_assert_eq!(&mean.omega_rad_s, &each[0].omega_rad_s);
        prop_assert_eq!(mean.averages, each.iter().map(|e| e.averages).sum::<usize>());
        for (k, m) in mean.density.iter().enumerate() {
            let naive = each.iter().map(|e| e.density[k]).sum::<f64>() / each.len() as f64;
            prop_assert!((m - naive).abs() <= 1e-12 * naive.abs().max(1e-300), "bin {k}: {m} vs {naive}");
        }
    }
}

#[test]
fn welch_mean_of_no_records_is_refused() {
    let none: [Vec<f64>; 0] = [];
    let e = WelchPsd::mean_of(&none, 0.5, WelchOptions::new(32)).unwrap_err();
    assert!(
        matches!(
            e,
            pararoll_synth::SynthError::OutOfRange {
                name: "records",
                ..
            }
        ),
        "{e}"
    );
}
