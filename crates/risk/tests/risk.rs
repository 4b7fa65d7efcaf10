//! Risk statistics against closed forms and simulations with known answers.

use nalgebra::DMatrix;
use pararoll_risk::{
    ExtremeFit, ExtremeModel, FittedPdf, PdfFamily, RateEstimate, WaitingTime,
    counted_upcrossing_rate, markov_modulated_risk, paper_corrected_rate,
    probability_of_exceedance, rice_upcrossing_rate, scatter_rate_per_h,
};
use pararoll_spectra::{Discretisation, PiersonMoskowitz, SpectralMoments};
use pararoll_synth::{AmplitudeRule, FftGrid, Superposition};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

#[test]
fn poisson_risk_and_bad_input() {
    assert!(
        (probability_of_exceedance(0.01, 100.0).unwrap() - (1.0 - (-1.0f64).exp())).abs() < 1e-15
    );
    assert_eq!(probability_of_exceedance(0.0, 100.0).unwrap(), 0.0);
    assert!(probability_of_exceedance(-1.0, 1.0).is_err());
    assert!(probability_of_exceedance(1.0, -1.0).is_err());
    assert!(RateEstimate::censored_mle(&[], 0.95).is_err());
    assert!(
        RateEstimate::censored_mle(
            &[WaitingTime {
                duration_h: -1.0,
                event: true
            }],
            0.95
        )
        .is_err()
    );
}

fn censored_sample(
    rate: f64,
    tmax: f64,
    n: usize,
    rng: &mut Xoshiro256PlusPlus,
) -> Vec<WaitingTime> {
    (0..n)
        .map(|_| {
            let u: f64 = rng.random();
            let t = -(1.0 - u).ln() / rate;
            if t < tmax {
                WaitingTime {
                    duration_h: t,
                    event: true,
                }
            } else {
                WaitingTime {
                    duration_h: tmax,
                    event: false,
                }
            }
        })
        .collect()
}

/// The exact interval covers the true rate at (at least) its nominal rate.
#[test]
fn censored_mle_interval_has_its_coverage() {
    let (rate, tmax) = (0.05, 10.0);
    let trials = 2000;
    let mut covered = 0;
    for seed in 0..trials {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let obs = censored_sample(rate, tmax, 100, &mut rng);
        let est = RateEstimate::censored_mle(&obs, 0.95).unwrap();
        covered += usize::from(est.lower_per_h <= rate && rate <= est.upper_per_h);
    }
    let coverage = covered as f64 / trials as f64;
    assert!(coverage >= 0.935, "coverage {coverage}");
    // p1's correction subtracts one event per maximum duration.
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    let obs = censored_sample(rate, tmax, 100, &mut rng);
    let mean = obs.iter().map(|o| o.duration_h).sum::<f64>() / 100.0;
    assert!(
        (paper_corrected_rate(&obs, tmax).unwrap() - (1.0 / mean - 0.1).max(0.0)).abs() < 1e-15
    );
}

/// Counts alone give the same estimate as the waiting times they summarise, and the Garwood
/// interval for zero events is [0, −ln(α/2)/T] (χ²(2) is exponential with mean 2).
#[test]
fn rate_from_counts_matches_the_waiting_times() {
    let obs: Vec<WaitingTime> = std::iter::once(WaitingTime {
        duration_h: 12.5,
        event: false,
    })
    .chain((0..7).map(|_| WaitingTime {
        duration_h: 0.0,
        event: true,
    }))
    .collect();
    let a = RateEstimate::censored_mle(&obs, 0.9).unwrap();
    let b = RateEstimate::from_counts(7, 12.5, 0.9).unwrap();
    assert_eq!(a, b);
    let zero = RateEstimate::from_counts(0, 10.0, 0.95).unwrap();
    assert_eq!(zero.lower_per_h, 0.0);
    assert!((zero.upper_per_h - (-(0.025f64).ln()) / 10.0).abs() < 1e-9);
    assert!(RateEstimate::from_counts(1, 0.0, 0.95).is_err());
    assert!(RateEstimate::from_counts(1, f64::INFINITY, 0.95).is_err());
    assert!(RateEstimate::from_counts(1, 1.0, 1.0).is_err());
}

#[test]
fn gev_and_gpd_recover_known_parameters() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
    let (mu, sigma, xi) = (2.0, 0.5, 0.1);
    let gev: Vec<f64> = (0..3000)
        .map(|_| {
            let u: f64 = rng.random();
            mu + sigma / xi * ((-(u.max(1e-300)).ln()).powf(-xi) - 1.0)
        })
        .collect();
    let fit = ExtremeFit::fit(ExtremeModel::Gev, &gev, None).unwrap();
    assert!(
        (fit.location - mu).abs() < 4.0 * fit.standard_errors[0],
        "{fit:?}"
    );
    assert!(
        (fit.scale - sigma).abs() < 4.0 * fit.standard_errors[1],
        "{fit:?}"
    );
    assert!(
        (fit.shape - xi).abs() < 4.0 * fit.standard_errors[2],
        "{fit:?}"
    );
    let (z, lo, hi) = fit.return_level(100.0).unwrap();
    let exact = mu - sigma / xi * (1.0 - (-(0.99f64).ln()).powf(-xi));
    assert!(lo < exact && exact < hi, "{lo} {z} {hi} vs {exact}");
    let gumbel = ExtremeFit::fit(ExtremeModel::Gumbel, &gev, None).unwrap();
    assert!(gumbel.log_likelihood <= fit.log_likelihood + 1e-6);
    // GPD on excesses of an exponential above 1: ξ = 0, σ = 1/λ.
    let exp: Vec<f64> = (0..5000)
        .map(|_| -(1.0 - rng.random::<f64>()).ln() / 2.0)
        .collect();
    let gpd = ExtremeFit::fit(ExtremeModel::Gpd, &exp, Some(0.5)).unwrap();
    assert!(
        (gpd.scale - 0.5).abs() < 4.0 * gpd.standard_errors[1],
        "{gpd:?}"
    );
    assert!(gpd.shape.abs() < 4.0 * gpd.standard_errors[2], "{gpd:?}");
    assert!(ExtremeFit::fit(ExtremeModel::Gev, &gev[..5], None).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Fitted densities integrate to 1 and reproduce moments of a density of their own family;
    /// type 2 is symmetric.
    #[test]
    fn fitted_pdfs_reproduce_their_moments(d2 in 0.2f64..2.0, d4 in 0.05f64..1.0, d1 in -0.3f64..0.3, scale in 0.05f64..2.0) {
        let src = |x: f64| (-(d1 * x + d2 * x * x + d4 * x.powi(4))).exp();
        // The source moments by a fine composite Simpson rule (odd moments may vanish, which a
        // relative tolerance cannot meet).
        let simpson = |f: &dyn Fn(f64) -> f64| {
            let (n, h) = (9600usize, 24.0 / 9600.0);
            (0..=n).map(|i| {
                let w = if i == 0 || i == n { 1.0 } else if i % 2 == 1 { 4.0 } else { 2.0 };
                w * f(-12.0 + i as f64 * h)
            }).sum::<f64>() * h / 3.0
        };
        let z = simpson(&src);
        let moments: Vec<f64> = (1..=6).map(|n| simpson(&|x| (scale * x).powi(n) * src(x)) / z).collect();
        let fit = FittedPdf::fit(PdfFamily::Type1, &moments, &[1.0; 6]).unwrap();
        let span = 12.0 * scale;
        let norm = fit.moment(0, span).unwrap();
        prop_assert!((norm - 1.0).abs() < 1e-6, "normalisation {norm}, fit {fit:?}");
        for n in 1..=4 {
            let m = fit.moment(n, span).unwrap();
            prop_assert!((m - moments[n as usize - 1]).abs() < 2e-2 * scale.powi(n) , "n = {n}: {m} vs {}", moments[n as usize - 1]);
        }
        let sym = FittedPdf::fit(PdfFamily::Type2, &moments, &[1.0; 6]).unwrap();
        prop_assert!((sym.density(0.3 * scale) - sym.density(-0.3 * scale)).abs() < 1e-12);
        prop_assert!((sym.moment(0, span).unwrap() - 1.0).abs() < 1e-6);
        prop_assert!(fit.exceedance(0.0).unwrap() == 1.0 && fit.exceedance(span).unwrap() < 1e-6);
    }
}

#[test]
fn impossible_moments_are_errors() {
    assert!(FittedPdf::fit(PdfFamily::Type1, &[1.0, 0.5], &[1.0, 1.0]).is_err());
    assert!(FittedPdf::fit(PdfFamily::Type1, &[0.0, 1.0, 0.0, 0.5], &[1.0; 4]).is_err());
    assert!(FittedPdf::fit(PdfFamily::Type1, &[0.0], &[1.0]).is_err());
}

/// Rice's rate matches counting on a long Gaussian record.
#[test]
fn rice_matches_counting() {
    let sea = PiersonMoskowitz::from_hs_tp(4.0, 9.0).unwrap();
    let bins = Discretisation::equal_energy(&sea, 3000).unwrap();
    let grid = FftGrid::for_record(20.0 * 3600.0, 0.25).unwrap();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
    let wave = Superposition::new(&bins, AmplitudeRule::Rayleigh, &mut rng).snapped_to(&grid);
    let x = wave
        .sample_fft(0.0, &grid, (20.0 * 3600.0 / 0.25) as usize)
        .unwrap();
    // m2 with a cut-off at the record's Nyquist-resolved band.
    let m = SpectralMoments::of(&sea, Some(3.0)).unwrap();
    for level in [0.0, 1.0, 2.0] {
        let rice = rice_upcrossing_rate(m.m0(), m.m2().unwrap(), level).unwrap();
        let counted = counted_upcrossing_rate(&x, 0.25, level).unwrap();
        assert!(
            (counted / rice - 1.0).abs() < 0.08,
            "level {level}: counted {counted}, Rice {rice}"
        );
    }
}

#[test]
fn operational_risk() {
    assert!((scatter_rate_per_h(&[0.5, 0.5], &[0.0, 0.02]).unwrap() - 0.01).abs() < 1e-15);
    let q = DMatrix::from_row_slice(2, 2, &[-0.1, 0.1, 0.2, -0.2]);
    // Equal rates in both states: a plain Poisson process.
    let r = markov_modulated_risk(&q, &[0.01, 0.01], &[1.0, 0.0], 50.0).unwrap();
    assert!((r - probability_of_exceedance(0.01, 50.0).unwrap()).abs() < 1e-12);
    // Rates 0 and 0.02: between the extremes, and close to the stationary mixture for long T.
    let r = markov_modulated_risk(&q, &[0.0, 0.02], &[2.0 / 3.0, 1.0 / 3.0], 1000.0).unwrap();
    let mixture = probability_of_exceedance(0.02 / 3.0, 1000.0).unwrap();
    assert!((r - mixture).abs() < 0.01, "{r} vs {mixture}");
    assert!(
        markov_modulated_risk(
            &DMatrix::from_row_slice(2, 2, &[-0.1, 0.2, 0.2, -0.2]),
            &[0.0, 0.0],
            &[1.0, 0.0],
            1.0
        )
        .is_err()
    );
}

#[test]
fn p2_raw_objective_fits_gaussian_roll_moments() {
    // A Gaussian roll of σ = 0.15 rad: both objectives find the Gaussian (type 1, d2 = 1/2σ²).
    let sigma: f64 = 0.15;
    let moments = [
        0.0,
        sigma.powi(2),
        0.0,
        3.0 * sigma.powi(4),
        0.0,
        15.0 * sigma.powi(6),
    ];
    for kind in [
        pararoll_risk::FitObjective::P2Raw,
        pararoll_risk::FitObjective::Standardised,
    ] {
        let fit = FittedPdf::fit_with(PdfFamily::Type1, &moments, &[1.0; 6], kind).unwrap();
        assert_eq!(fit.objective_kind, kind);
        let d2 = fit.d[1];
        assert!(
            (d2 * 2.0 * sigma * sigma - 1.0).abs() < 0.05,
            "{kind:?}: d2 = {d2}"
        );
        assert!(fit.objective.is_finite());
    }
}

/// Identical maxima have no scale: an error, not scale 5e-324 and shape 150.
#[test]
fn extreme_fits_refuse_degenerate_samples() {
    use pararoll_risk::{ExtremeFit, ExtremeModel};
    let same = vec![3.0; 50];
    let e = ExtremeFit::fit(ExtremeModel::Gev, &same, None).unwrap_err();
    assert!(e.to_string().contains("no spread"), "{e}");
    assert!(ExtremeFit::fit(ExtremeModel::Gumbel, &same, None).is_err());
    let mut excesses = vec![1.0; 40];
    excesses.extend([0.0; 10]);
    assert!(ExtremeFit::fit(ExtremeModel::Gpd, &excesses, Some(0.5)).is_err());
}
