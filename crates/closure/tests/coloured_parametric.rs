//! Oracle (b): x″ + 2ζωx′ + ω²(1 + ξ)x = 0 with ξ coloured by the 2nd-order filter
//! dξ = (η − a1 ξ) dt, dη = −a2 ξ dt + √π k dW. The mean-square stability threshold in k three
//! ways: cumulant-neglect closure of order 3 and 4 (the growth rate of the upright root),
//! stochastic averaging (Roberts & Spanos; docs/theory.md), and — in the ignored slow test —
//! Monte Carlo growth rates.

use pararoll_closure::{ClosedMomentSystem, Polynomial, PolynomialSde};

const ZETA: f64 = 0.02;
const OMEGA: f64 = 1.0;
/// The filter peaks near twice the oscillator's frequency, where it pumps.
const A1: f64 = 0.5;
const A2: f64 = 4.0;

fn sde(k: f64) -> PolynomialSde {
    let x = |i: usize| Polynomial::variable(4, i);
    let drift = vec![
        x(1),
        x(1).scale(-2.0 * ZETA * OMEGA)
            .add(&x(0).scale(-OMEGA * OMEGA))
            .add(&x(0).mul(&x(2)).scale(-OMEGA * OMEGA)),
        x(3).add(&x(2).scale(-A1)),
        x(2).scale(-A2),
    ];
    let mut b = nalgebra::DMatrix::zeros(4, 1);
    b[(3, 0)] = std::f64::consts::PI.sqrt() * k;
    PolynomialSde::new(drift, b).unwrap()
}

/// The upright state: x = x′ = 0, the filter at its stationary moments (from the closure's own
/// exact linear equations for the filter block).
fn growth_rate(order: usize, k: f64) -> f64 {
    let sys = ClosedMomentSystem::new(&sde(k), order).unwrap();
    let mut start = vec![0.0; sys.len()];
    // Filter-only stationary moments: Newton on the full system from zero converges to the
    // upright root, whose roll moments are exactly zero.
    let (root, _) = sys.steady_newton(&start).unwrap();
    start.copy_from_slice(&root);
    sys.largest_growth_rate_per_s(&start).unwrap()
}

fn threshold(order: usize) -> f64 {
    let (mut lo, mut hi) = (1e-3, 1.0);
    assert!(
        growth_rate(order, lo) < 0.0 && growth_rate(order, hi) > 0.0,
        "K = {order}"
    );
    for _ in 0..40 {
        let mid = (lo * hi).sqrt();
        if growth_rate(order, mid) < 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    lo
}

/// Stochastic averaging: mean-square threshold where π ω² Φ(2ω) = 2ζω. The noise enters η,
/// so ξ = W/(s² + a1 s + a2) and the two-sided spectral density of ξ is
/// Φ(ν) = (k²/2)/((a2 − ν²)² + a1² ν²) (white √π k dW has density π k²/2π).
fn averaging_threshold() -> f64 {
    let nu = 2.0 * OMEGA;
    let d = (A2 - nu * nu).powi(2) + A1 * A1 * nu * nu;
    (2.0 * ZETA * OMEGA * d / (std::f64::consts::PI * OMEGA * OMEGA * 0.5)).sqrt()
}

#[test]
fn closure_thresholds_agree_with_stochastic_averaging() {
    let avg = averaging_threshold();
    let (k3, k4) = (threshold(3), threshold(4));
    println!("k_crit: averaging {avg:.5}, K = 3 {k3:.5}, K = 4 {k4:.5}");
    for (k, name) in [(k3, "K = 3"), (k4, "K = 4")] {
        // Both are approximations (averaging to first order in ζ and the noise intensity), so
        // they agree to the order of the neglected terms, not to rounding.
        assert!(
            (k / avg - 1.0).abs() < 0.10,
            "{name}: {k} vs averaging {avg}"
        );
    }
}

/// Monte Carlo growth rate of the mean energy E[x² + x′²/ω²] at coupling `k`: `paths` paths by
/// Euler–Maruyama (dt = 0.01 s) from x = 1 with the filter stationary, the slope of ln E over
/// [100 s, 600 s], and its 95 % interval by a bootstrap over paths.
fn monte_carlo_growth(k: f64, paths: usize, seed: u64) -> (f64, f64, f64) {
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};
    // Stationary filter covariance from the exact K = 2 moments of the filter alone.
    let sys = ClosedMomentSystem::new(&sde(k), 2).unwrap();
    let (root, _) = sys.steady_newton(&vec![0.0; sys.len()]).unwrap();
    let at = |e: [u8; 4]| root[sys.position(&e).unwrap()];
    let (p11, p12, p22) = (at([0, 0, 2, 0]), at([0, 0, 1, 1]), at([0, 0, 0, 2]));
    let l11 = p11.sqrt();
    let l21 = p12 / l11;
    let l22 = (p22 - l21 * l21).max(0.0).sqrt();
    let dt: f64 = 0.01;
    let sq = dt.sqrt();
    let (t0, t1) = (100.0, 600.0);
    let samples: Vec<usize> = (0..=50)
        .map(|i| ((t0 + (t1 - t0) * i as f64 / 50.0) / dt) as usize)
        .collect();
    let steps = *samples.last().unwrap();
    let mut energy = vec![vec![0.0; samples.len()]; paths];
    for (p, e) in energy.iter_mut().enumerate() {
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(
            seed.wrapping_mul(1_000_003) + p as u64,
        );
        let (g1, g2): (f64, f64) = (
            StandardNormal.sample(&mut rng),
            StandardNormal.sample(&mut rng),
        );
        let (mut x, mut v, mut xi, mut eta) = (1.0, 0.0, l11 * g1, l21 * g1 + l22 * g2);
        let mut next = 0;
        for step in 1..=steps {
            let dw: f64 = StandardNormal.sample(&mut rng);
            let a = -2.0 * ZETA * OMEGA * v - OMEGA * OMEGA * (1.0 + xi) * x;
            let (nx, nv) = (x + v * dt, v + a * dt);
            let nxi = xi + (eta - A1 * xi) * dt;
            let neta = eta - A2 * xi * dt + std::f64::consts::PI.sqrt() * k * sq * dw;
            (x, v, xi, eta) = (nx, nv, nxi, neta);
            if step == samples[next] {
                e[next] = x * x + v * v / (OMEGA * OMEGA);
                next += 1;
            }
        }
    }
    let slope = |idx: &[usize]| {
        let n = samples.len();
        let ts: Vec<f64> = samples.iter().map(|&s| s as f64 * dt).collect();
        let ys: Vec<f64> = (0..n)
            .map(|j| (idx.iter().map(|&p| energy[p][j]).sum::<f64>() / idx.len() as f64).ln())
            .collect();
        let (mt, my) = (
            ts.iter().sum::<f64>() / n as f64,
            ys.iter().sum::<f64>() / n as f64,
        );
        let cov: f64 = ts.iter().zip(&ys).map(|(t, y)| (t - mt) * (y - my)).sum();
        let var: f64 = ts.iter().map(|t| (t - mt).powi(2)).sum();
        cov / var
    };
    let all: Vec<usize> = (0..paths).collect();
    let lambda = slope(&all);
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed ^ 0xB007);
    let mut boots: Vec<f64> = (0..200)
        .map(|_| {
            let idx: Vec<usize> = (0..paths)
                .map(|_| rand::RngExt::random_range(&mut rng, 0..paths))
                .collect();
            slope(&idx)
        })
        .collect();
    boots.sort_by(f64::total_cmp);
    (lambda, boots[5], boots[194])
}

/// Slow: `cargo test --release -p pararoll-closure --test coloured_parametric -- --ignored
/// --nocapture` (about 5 s on two cores, release). Monte Carlo mean-square growth rates at 0.7, 0.85
/// and 1.0 × the K = 4 threshold, with bootstrap intervals, and the Monte Carlo threshold by
/// interpolation. Measured (docs/theory.md): the mean square decays at 0.7 × and already grows
/// at 1.0 ×, so the true threshold lies below all three approximations (averaging, K = 3,
/// K = 4), which agree with one another within 7 % — the test asserts exactly that bracket.
#[test]
#[ignore]
fn monte_carlo_growth_rates_bracket_the_thresholds() {
    let k4 = threshold(4);
    let mut rows = Vec::new();
    for (i, f) in [0.7, 0.85, 1.0].into_iter().enumerate() {
        let (l, lo, hi) = monte_carlo_growth(f * k4, 4000, 7 + i as u64);
        println!(
            "k = {:.4} ({f} × K=4): λ = {l:+.4e} 1/s, 95 % [{lo:+.3e}, {hi:+.3e}]",
            f * k4
        );
        rows.push((f * k4, l, lo, hi));
    }
    assert!(
        rows[0].3 < 0.0,
        "at 0.7 × the mean square must decay: {:?}",
        rows[0]
    );
    assert!(
        rows[2].2 > 0.0,
        "at the K = 4 threshold it grows: {:?}",
        rows[2]
    );
    // Zero crossing by linear interpolation between neighbours of opposite sign, and its range
    // from the interval ends.
    let cross = |pick: fn(&(f64, f64, f64, f64)) -> f64| {
        rows.windows(2)
            .find(|w| pick(&w[0]) < 0.0 && pick(&w[1]) >= 0.0)
            .map(|w| w[0].0 + (w[1].0 - w[0].0) * (-pick(&w[0])) / (pick(&w[1]) - pick(&w[0])))
    };
    println!(
        "k_crit: Monte Carlo {:?} (from the interval ends: {:?} to {:?}), averaging {:.5}, K = 3 {:.5}, K = 4 {k4:.5}",
        cross(|r| r.1),
        cross(|r| r.3),
        cross(|r| r.2),
        averaging_threshold(),
        threshold(3)
    );
}
