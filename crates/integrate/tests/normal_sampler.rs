//! The ziggurat standard normal against the normal distribution itself (statrs): raw moments to
//! the 6th, a Kolmogorov–Smirnov test, tail frequencies to 5σ over all draws and to 6σ in the
//! tail sampler.

use pararoll_integrate::{LaneRng, PathRng, Ziggurat};
use statrs::distribution::{ContinuousCDF, Normal};

/// `n` draws through 8 lanes from streams (seed, 0..8).
fn draws(seed: u64, n: usize) -> Vec<f64> {
    let z = Ziggurat::new();
    let mut lanes =
        LaneRng::<8>::from_paths(&std::array::from_fn(|l| PathRng::new(seed, l as u64)));
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        out.extend_from_slice(&z.sample_lanes(&mut lanes));
    }
    out.truncate(n);
    out
}

#[test]
fn raw_moments_to_the_sixth() {
    let n = 10_000_000;
    let x = draws(11, n);
    // E Z^k and the standard error of the sample mean of Z^k: sqrt((E Z^2k − (E Z^k)²)/n).
    let exact = [0.0, 1.0, 0.0, 3.0, 0.0, 15.0];
    let even = [1.0, 1.0, 3.0, 15.0, 105.0, 945.0, 10395.0]; // E Z^(2j)
    for k in 1..=6 {
        let m = x.iter().map(|v| v.powi(k as i32)).sum::<f64>() / n as f64;
        let se = ((even[k] - exact[k - 1] * exact[k - 1]) / n as f64).sqrt();
        assert!(
            (m - exact[k - 1]).abs() < 5.0 * se,
            "E Z^{k} = {m}, expected {} ± {se}",
            exact[k - 1]
        );
    }
}

#[test]
fn kolmogorov_smirnov_against_the_normal_cdf() {
    let n = 1_000_000;
    let mut x = draws(12, n);
    x.sort_by(f64::total_cmp);
    let normal = Normal::standard();
    let d = x
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let f = normal.cdf(*v);
            (f - i as f64 / n as f64).max((i + 1) as f64 / n as f64 - f)
        })
        .fold(0.0, f64::max);
    // The 0.1 % critical value of the KS statistic is 1.95/√n.
    assert!(d < 1.95 / (n as f64).sqrt(), "KS distance {d}");
}

/// |count − expected| within 5 Poisson standard deviations (and a floor of 3 counts).
fn assert_count(what: &str, count: usize, expected: f64) {
    let tol = 5.0 * expected.sqrt().max(1.0) + 3.0;
    assert!(
        (count as f64 - expected).abs() < tol,
        "{what}: {count} draws, expected {expected:.1} ± {tol:.1}"
    );
}

#[test]
fn tail_frequencies_to_five_sigma() {
    let n = 100_000_000;
    let x = draws(13, n);
    let normal = Normal::standard();
    for k in 1..=5 {
        let c = k as f64;
        let count = x.iter().filter(|v| v.abs() > c).count();
        assert_count(&format!("|Z| > {k}"), count, n as f64 * 2.0 * normal.sf(c));
        let upper = x.iter().filter(|v| **v > c).count();
        assert_count(&format!("Z > {k}"), upper, n as f64 * normal.sf(c));
    }
}

#[test]
fn tail_sampler_to_six_sigma() {
    // Conditional on Z > r (r ≈ 4.1 for 1024 layers), P(Z > c) = Q(c)/Q(r): at c = 6,
    // about 5e-5.
    let z = Ziggurat::new();
    let r = z.tail_start();
    let mut rng = PathRng::new(14, 0);
    let n = 10_000_000;
    let x: Vec<f64> = (0..n).map(|_| z.sample_tail(&mut rng)).collect();
    assert!(x.iter().all(|v| *v > r));
    let normal = Normal::standard();
    for c in [4.0, 4.5, 5.0, 5.5, 6.0].into_iter().filter(|c| *c > r) {
        let count = x.iter().filter(|v| **v > c).count();
        assert_count(
            &format!("tail > {c}"),
            count,
            n as f64 * normal.sf(c) / normal.sf(r),
        );
    }
}
