//! Property-based tests of filters: spectra, exact covariance, simulation and fitting.

use pararoll_filter::{FitOptions, LinearFilter, Recording, Start, fit_filter};
use pararoll_spectra::{SpectralMoments, Spectrum};
use proptest::prelude::*;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

/// A stable filter from m quadratics with natural frequencies `w` and damping ratios `z`.
fn filter_from(w: &[f64], z: &[f64], k: f64) -> LinearFilter {
    let mut poly = vec![1.0];
    for (wj, zj) in w.iter().zip(z) {
        let (a, b) = (2.0 * zj * wj, wj * wj);
        let mut next = vec![0.0; poly.len() + 2];
        for (i, c) in poly.iter().enumerate() {
            next[i] += c;
            next[i + 1] += c * a;
            next[i + 2] += c * b;
        }
        poly = next;
    }
    LinearFilter::new(poly[1..].to_vec(), k).unwrap()
}

fn stable_filter() -> impl Strategy<Value = LinearFilter> {
    (1usize..=3)
        .prop_flat_map(|m| {
            (
                proptest::collection::vec(0.3f64..1.2, m),
                proptest::collection::vec(0.03f64..0.6, m),
                0.01f64..1.0,
            )
        })
        .prop_map(|(w, z, k)| filter_from(&w, &z, k))
}

/// Sea-like targets: m resonances close together.
fn sea_like_filter() -> impl Strategy<Value = LinearFilter> {
    (
        1usize..=3,
        0.4f64..0.8,
        1.1f64..1.35,
        0.04f64..0.3,
        0.02f64..0.2,
    )
        .prop_map(|(m, w0, spread, zeta, k)| {
            let w: Vec<f64> = (0..m)
                .map(|j| w0 * spread.powf(j as f64 - 0.5 * (m as f64 - 1.0)))
                .collect();
            let z: Vec<f64> = (0..m).map(|j| zeta * (1.0 + 0.3 * j as f64)).collect();
            filter_from(&w, &z, k)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn spectrum_is_positive_and_lyapunov_variance_is_its_integral(f in stable_filter()) {
        for i in 1..200 {
            let w = 0.01 * i as f64;
            prop_assert!(f.density(w) > 0.0);
        }
        let lyapunov = f.output_variance_m2().unwrap();
        let integral = SpectralMoments::moment(&f, 0, None).unwrap();
        prop_assert!((lyapunov / integral - 1.0).abs() < 1e-8, "{lyapunov} vs {integral}");
        prop_assert!(f.poles().iter().all(|p| p.re < 0.0));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Exact-discretisation records have the Lyapunov variance within their Monte Carlo band.
    #[test]
    fn simulated_variance_is_in_its_band(f in stable_filter(), seed in 0u64..100_000) {
        let dt = 0.5;
        let step = f.exact_discretisation(dt).unwrap();
        let var = f.output_variance_m2().unwrap();
        // 40 independent stationary records of 2000 samples: the mean of their sample variances.
        let runs = 40;
        let mut sample_vars = Vec::new();
        for r in 0..runs {
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed * 1000 + r);
            let x = step.simulate(&f, 2000, Start::Stationary, &mut rng).unwrap();
            sample_vars.push(x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64);
        }
        let mean = sample_vars.iter().sum::<f64>() / runs as f64;
        let sd = (sample_vars.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (runs - 1) as f64).sqrt();
        prop_assert!((mean - var).abs() < 5.0 * sd / (runs as f64).sqrt() + 1e-12, "{mean} vs {var}");
    }

    /// Fitting the spectrum of a known sea-like filter recovers that spectrum, and every fit
    /// is stable.
    #[test]
    fn fit_recovers_a_known_filter(f in sea_like_filter()) {
        let fit = fit_filter(&f, FitOptions::new(f.order())).unwrap();
        prop_assert!(fit.filter.poles().iter().all(|p| p.re < 0.0));
        let (lo, hi) = fit.band_rad_s;
        let mut worst: f64 = 0.0;
        for i in 0..=400 {
            let w = lo + (hi - lo) * i as f64 / 400.0;
            worst = worst.max((fit.filter.density(w) / f.density(w) - 1.0).abs());
        }
        prop_assert!(worst < 1e-6, "worst relative error {worst}, objective {}", fit.objective);
    }
}

#[test]
fn euler_maruyama_agrees_with_the_exact_discretisation() {
    let f = LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
    let var = f.output_variance_m2().unwrap();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    let em = f
        .simulate_euler_maruyama(
            Recording {
                dt_s: 0.01,
                steps: 20_000_000,
                record_every: 100,
            },
            Start::Stationary,
            &mut rng,
        )
        .unwrap();
    let em_var = em.iter().map(|v| v * v).sum::<f64>() / em.len() as f64;
    let exact = f.exact_discretisation(1.0).unwrap();
    let ex = exact
        .simulate(&f, 200_000, Start::Stationary, &mut rng)
        .unwrap();
    let ex_var = ex.iter().map(|v| v * v).sum::<f64>() / ex.len() as f64;
    // 200 000 s of a process with ~20 s correlation time: about 3 % standard error each.
    assert!((em_var / var - 1.0).abs() < 0.1, "EM {em_var} vs {var}");
    assert!((ex_var / var - 1.0).abs() < 0.1, "exact {ex_var} vs {var}");
}

#[test]
fn impossible_requests_are_typed_errors() {
    let f = LinearFilter::new(vec![0.3, 0.25], 0.2).unwrap();
    assert!(fit_filter(&f, FitOptions::new(0)).is_err());
    assert!(fit_filter(&f, FitOptions::new(3)).is_err());
    let mut o = FitOptions::new(2);
    o.band_rad_s = Some((1.0, 0.5));
    assert!(fit_filter(&f, o).is_err());
    o.band_rad_s = Some((50.0, 60.0));
    // Far in the tail the target is tiny but not zero: the fit still runs or fails cleanly.
    let _ = fit_filter(&f, o);
    let zero = pararoll_spectra::TabulatedSpectrum::new(vec![0.1, 1.0], vec![0.0, 0.0]).unwrap();
    assert!(fit_filter(&zero, FitOptions::new(2)).is_err());
    assert!(f.exact_discretisation(0.0).is_err());
}
