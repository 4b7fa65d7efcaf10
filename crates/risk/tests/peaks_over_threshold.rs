//! Peaks over threshold: coverage of the profile interval by repetition on a GPD whose truth is
//! known, bad input, and invariants of the tail rate.

use pararoll_risk::{PeaksOverThreshold, RiskError};
use proptest::prelude::*;
use rand::{Rng, RngExt, SeedableRng};
use rand_distr::{Distribution, Poisson};
use rand_xoshiro::Xoshiro256PlusPlus;

const U: f64 = 0.3;
const SIGMA: f64 = 0.05;
const XI: f64 = 0.1;

/// `n` peaks u + y, y drawn from GPD(σ, ξ) by inversion.
fn gpd_peaks(n: usize, sigma: f64, xi: f64, rng: &mut impl Rng) -> Vec<f64> {
    (0..n)
        .map(|_| {
            let v: f64 = 1.0 - rng.random::<f64>();
            let y = if xi == 0.0 {
                -sigma * v.ln()
            } else {
                sigma / xi * (v.powf(-xi) - 1.0)
            };
            U + y
        })
        .collect()
}

/// The level where the true S = `s`.
fn level_at(s: f64) -> f64 {
    U + SIGMA / XI * (s.powf(-XI) - 1.0)
}

/// Fraction of `reps` seeded samples of 100 peaks whose 95 % profile interval of S covers the
/// true S = 0.05.
fn survival_coverage(reps: u64) -> f64 {
    let c = level_at(0.05);
    let mut covered = 0;
    for seed in 0..reps {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let peaks = gpd_peaks(100, SIGMA, XI, &mut rng);
        let fit = PeaksOverThreshold::fit(&peaks, U, 50.0, None).unwrap();
        let (lo, hi) = fit.survival_interval(c, 0.95).unwrap();
        covered += usize::from(lo <= 0.05 && 0.05 <= hi);
    }
    let coverage = covered as f64 / reps as f64;
    eprintln!("S interval coverage in {reps} repetitions: {coverage}");
    coverage
}

/// The fast version of [`survival_profile_interval_covers_in_200_repetitions`].
#[test]
fn survival_profile_interval_covers_in_40_repetitions() {
    let coverage = survival_coverage(40);
    assert!(coverage >= 0.85, "coverage {coverage}");
}

/// 200 repetitions (about 0.3 s in the test profile, so not ignored).
#[test]
fn survival_profile_interval_covers_in_200_repetitions() {
    let coverage = survival_coverage(200);
    assert!(coverage >= 0.90, "coverage {coverage}");
}

/// The combined interval of λ(c) (Poisson cluster count × GPD peaks, each at √0.95) covers
/// the true λ_u S at least at its nominal 95 % (it is conservative).
#[test]
fn tail_rate_interval_covers_in_200_repetitions() {
    let (rate_u, hours) = (2.0, 40.0);
    let c = level_at(0.05);
    let truth = rate_u * 0.05;
    let mut covered = 0;
    for seed in 0..200u64 {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(1000 + seed);
        let n = Poisson::new(rate_u * hours).unwrap().sample(&mut rng) as usize;
        let peaks = gpd_peaks(n, SIGMA, XI, &mut rng);
        let fit = PeaksOverThreshold::fit(&peaks, U, hours, None).unwrap();
        let r = fit.rate_interval(c, 0.95).unwrap();
        covered += usize::from(r.lower_per_h <= truth && truth <= r.upper_per_h);
    }
    let coverage = covered as f64 / 200.0;
    eprintln!("λ(c) interval coverage in 200 repetitions: {coverage}");
    assert!(coverage >= 0.93, "coverage {coverage}");
}

fn out_of_range_name(e: RiskError) -> &'static str {
    match e {
        RiskError::OutOfRange { name, .. } => name,
        other => panic!("expected OutOfRange, got {other:?}"),
    }
}

#[test]
fn bad_input_gives_typed_errors() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
    let peaks = gpd_peaks(30, SIGMA, XI, &mut rng);
    let fit = |p: &[f64], u: f64, h: f64| PeaksOverThreshold::fit(p, u, h, None);
    let mut bad = peaks.clone();
    bad[4] = f64::NAN;
    assert_eq!(
        out_of_range_name(fit(&bad, U, 10.0).unwrap_err()),
        "peaks_rad"
    );
    bad[4] = U;
    assert_eq!(
        out_of_range_name(fit(&bad, U, 10.0).unwrap_err()),
        "peaks_rad"
    );
    assert_eq!(
        out_of_range_name(fit(&peaks, U, 0.0).unwrap_err()),
        "observed_h"
    );
    assert_eq!(
        out_of_range_name(fit(&peaks, U, f64::INFINITY).unwrap_err()),
        "observed_h"
    );
    assert_eq!(
        out_of_range_name(fit(&peaks, f64::NAN, 1.0).unwrap_err()),
        "threshold_rad"
    );
    assert_eq!(
        fit(&peaks[..9], U, 10.0).unwrap_err(),
        RiskError::TooFewData {
            what: "peaks_rad (declustered peaks over the threshold)",
            needed: PeaksOverThreshold::MIN_PEAKS,
            got: 9
        }
    );
    let ok = fit(&peaks, U, 10.0).unwrap();
    assert_eq!(
        out_of_range_name(ok.rate_per_h(U - 0.01).unwrap_err()),
        "level_rad"
    );
    assert_eq!(
        out_of_range_name(ok.rate_per_h(f64::NAN).unwrap_err()),
        "level_rad"
    );
    for conf in [0.0, 1.0, f64::NAN] {
        assert_eq!(
            out_of_range_name(ok.rate_interval(0.5, conf).unwrap_err()),
            "confidence"
        );
        assert_eq!(
            out_of_range_name(ok.survival_interval(0.5, conf).unwrap_err()),
            "confidence"
        );
    }
    assert_eq!(
        out_of_range_name(ok.mean_excess_check(&[0.0]).unwrap_err()),
        "level_rad"
    );
    let wrong_sum = [10usize, 10, 9];
    assert_eq!(
        out_of_range_name(PeaksOverThreshold::fit(&peaks, U, 10.0, Some(&wrong_sum)).unwrap_err()),
        "per_path_counts (sum)"
    );
    assert!(matches!(
        PeaksOverThreshold::fit(&peaks, U, 10.0, Some(&[30])),
        Err(RiskError::TooFewData {
            needed: 2,
            got: 1,
            ..
        })
    ));
}

/// Over-dispersed per-path counts widen λ_u's interval (quasi-Poisson); under-dispersed ones
/// leave the Poisson interval.
#[test]
fn over_dispersion_widens_the_cluster_rate_interval() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(5);
    let peaks = gpd_peaks(40, SIGMA, XI, &mut rng);
    let plain = PeaksOverThreshold::fit(&peaks, U, 20.0, None).unwrap();
    let even = PeaksOverThreshold::fit(&peaks, U, 20.0, Some(&[10, 10, 10, 10])).unwrap();
    let lumpy = PeaksOverThreshold::fit(&peaks, U, 20.0, Some(&[0, 2, 30, 8])).unwrap();
    assert_eq!(plain.dispersion, 1.0);
    assert_eq!(even.dispersion, 1.0);
    // Counts 0, 2, 30, 8: mean 10, sample variance (100 + 64 + 400 + 4)/3.
    assert!((lumpy.dispersion - 568.0 / 30.0).abs() < 1e-12);
    let a = plain.cluster_rate_interval_per_h(0.95).unwrap();
    assert_eq!(a, even.cluster_rate_interval_per_h(0.95).unwrap());
    let b = lumpy.cluster_rate_interval_per_h(0.95).unwrap();
    assert!(b.0 < a.0 && a.1 < b.1, "{a:?} {b:?}");
    assert_eq!(plain.cluster_rate_per_h(), lumpy.cluster_rate_per_h());
    let ra = plain.rate_interval(0.5, 0.95).unwrap();
    let rb = lumpy.rate_interval(0.5, 0.95).unwrap();
    assert_eq!(ra.rate_per_h, rb.rate_per_h);
    assert!(rb.lower_per_h < ra.lower_per_h && ra.upper_per_h < rb.upper_per_h);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// λ(c) is non-increasing in c, λ(u) = λ_u, the interval contains the estimate, and the
    /// same peaks seen twice over twice the hours (equal rate, more data) give a narrower
    /// interval inside the first.
    #[test]
    fn tail_rate_invariants(
        seed in 0u64..10_000,
        n in 10usize..60,
        xi in -0.3f64..0.6,
        hours in 1.0f64..1000.0,
        a in 0.0f64..1.0,
        b in 0.0f64..1.0,
    ) {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let peaks = gpd_peaks(n, SIGMA, xi, &mut rng);
        let fit = PeaksOverThreshold::fit(&peaks, U, hours, None).unwrap();
        let lambda_u = n as f64 / hours;
        prop_assert_eq!(fit.rate_per_h(U).unwrap(), lambda_u);
        let top = peaks.iter().copied().fold(U, f64::max);
        let (c1, c2) = (U + a.min(b) * 2.0 * (top - U), U + a.max(b) * 2.0 * (top - U));
        prop_assert!(fit.rate_per_h(c1).unwrap() >= fit.rate_per_h(c2).unwrap());
        for c in [U, c1, c2] {
            let r = fit.rate_interval(c, 0.95).unwrap();
            prop_assert!(r.lower_per_h.is_finite() && r.upper_per_h.is_finite(), "{:?}", r);
            prop_assert!(r.lower_per_h <= r.rate_per_h && r.rate_per_h <= r.upper_per_h, "{:?}", r);
        }
        let twice: Vec<f64> = peaks.iter().chain(&peaks).copied().collect();
        let more = PeaksOverThreshold::fit(&twice, U, 2.0 * hours, None).unwrap();
        prop_assert_eq!(more.cluster_rate_per_h(), lambda_u);
        let (r1, r2) = (fit.rate_interval(c2, 0.95).unwrap(), more.rate_interval(c2, 0.95).unwrap());
        let tol = 1e-6 * r1.upper_per_h;
        prop_assert!(r1.lower_per_h <= r2.lower_per_h + tol, "{:?} {:?}", r1, r2);
        prop_assert!(r2.upper_per_h <= r1.upper_per_h + tol, "{:?} {:?}", r1, r2);
        prop_assert!(r2.upper_per_h - r2.lower_per_h <= r1.upper_per_h - r1.lower_per_h + tol, "{:?} {:?}", r1, r2);
    }
}

/// Awkward but valid input gives finite numbers, never NaN: identical peaks, a level a hair
/// above u, a level far beyond the data, heavy and short tails.
#[test]
fn awkward_input_gives_finite_answers() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
    let samples = [
        vec![U + 0.01; 12],
        gpd_peaks(15, SIGMA, 0.9, &mut rng),
        gpd_peaks(15, SIGMA, -0.45, &mut rng),
        gpd_peaks(500, 1e-9, 0.0, &mut rng),
    ];
    for peaks in &samples {
        let fit = PeaksOverThreshold::fit(peaks, U, 3.0, Some(&[peaks.len() - 4, 4])).unwrap();
        assert!(fit.scale_rad > 0.0 && fit.shape.is_finite(), "{fit:?}");
        for c in [U, U + 1e-300, U + 1e-12, U + 0.05, U + 1.0, 1e6] {
            let r = fit.rate_interval(c, 0.95).unwrap();
            let all = [r.rate_per_h, r.lower_per_h, r.upper_per_h, r.survival];
            assert!(
                all.iter().all(|v| v.is_finite() && *v >= 0.0),
                "c = {c}: {r:?}"
            );
            assert!(
                r.lower_per_h <= r.rate_per_h && r.rate_per_h <= r.upper_per_h,
                "{r:?}"
            );
            assert!(r.survival_interval.1 <= 1.0, "{r:?}");
        }
    }
}
