//! Linear systems are exact at every closure order; Duffing's closure error falls with K;
//! moment–cumulant round trips; Isserlis; the generator against Monte Carlo.

use std::collections::HashMap;

use nalgebra::DMatrix;
use pararoll_closure::{
    ClosedMomentSystem, Polynomial, PolynomialSde, cumulants_from_moments, moments_from_cumulants,
    up_to_order,
};
use pararoll_filter::LinearFilter;
use proptest::prelude::*;

/// dX = A X dt + B dW as a polynomial SDE.
fn linear_sde(a: &DMatrix<f64>, b: &DMatrix<f64>) -> PolynomialSde {
    let n = a.nrows();
    let drift = (0..n)
        .map(|i| {
            (0..n).fold(Polynomial::zero(n), |p, j| {
                p.add(&Polynomial::variable(n, j).scale(a[(i, j)]))
            })
        })
        .collect();
    PolynomialSde::new(drift, b.clone()).unwrap()
}

fn steady(sys: &ClosedMomentSystem, dt: f64, t_end: f64) -> Vec<f64> {
    let init = vec![0.01; sys.len()];
    let tr = sys.transient(&init, dt, t_end, 100).unwrap();
    let (avg, _) = tr.average_from(0.8 * t_end);
    sys.steady_newton(&avg).unwrap().0
}

#[test]
fn linear_systems_are_exact_at_every_order() {
    let filter =
        LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
    let (a, b) = filter.state_space();
    let p = filter.stationary_covariance().unwrap();
    let sde = linear_sde(&a, &b);
    for k in 2..=4 {
        let sys = ClosedMomentSystem::new(&sde, k).unwrap();
        let m = steady(&sys, 0.05, 600.0);
        for i in 0..6 {
            for j in i..6 {
                let mut e = vec![0u8; 6];
                e[i] += 1;
                e[j] += 1;
                let v = m[sys.position(&e).unwrap()];
                assert!(
                    (v - p[(i, j)]).abs() < 1e-8 * (1.0 + p[(i, i)].abs()),
                    "K={k} ({i},{j}): {v} vs {}",
                    p[(i, j)]
                );
            }
        }
        assert!(sys.diagnose(&m).negative_variances.is_empty());
    }
    // A linear oscillator forced additively by the filter output: 8 states, still linear.
    let mut a8 = DMatrix::<f64>::zeros(8, 8);
    a8.view_mut((2, 2), (6, 6)).copy_from(&a);
    let w0: f64 = 0.25;
    a8[(0, 1)] = 1.0;
    a8[(1, 0)] = -w0 * w0;
    a8[(1, 1)] = -0.02;
    a8[(1, 2)] = 0.05;
    let mut b8 = DMatrix::<f64>::zeros(8, 1);
    b8[(4, 0)] = b[(2, 0)];
    let exact = pararoll_numeric::solve_lyapunov(&a8, &(&b8 * b8.transpose())).unwrap();
    let sde8 = linear_sde(&a8, &b8);
    for k in [2usize, 3] {
        let sys = ClosedMomentSystem::new(&sde8, k).unwrap();
        let m = sys.steady_newton(&vec![0.0; sys.len()]).unwrap().0;
        let mut e = vec![0u8; 8];
        e[0] = 2;
        let v = m[sys.position(&e).unwrap()];
        assert!(
            (v - exact[(0, 0)]).abs() < 1e-8 * exact[(0, 0)],
            "K={k}: {v} vs {}",
            exact[(0, 0)]
        );
    }
}

/// x'' + 2ζω x' + ω²(x + εx³) = σ ξ has p(x) ∝ exp(−(2ζω/σ²)·ω²(x² + εx⁴/2)).
#[test]
fn duffing_closure_error_falls_with_order() {
    let (zeta, omega, eps, sigma) = (0.1f64, 1.0f64, 0.5f64, 0.6f64);
    let c = 2.0 * zeta * omega / (sigma * sigma) * omega * omega;
    let weight = |x: f64| (-c * (x * x + 0.5 * eps * x.powi(4))).exp();
    let q = |f: &dyn Fn(f64) -> f64| {
        pararoll_numeric::integrate(
            |x| f(x) * weight(x) + f(-x) * weight(-x),
            0.0,
            f64::INFINITY,
            1e-12,
        )
        .unwrap()
        .value
    };
    let z = q(&|_| 1.0);
    let exact_x2 = q(&|x| x * x) / z;
    let x = Polynomial::variable(2, 0);
    let v = Polynomial::variable(2, 1);
    let drift = vec![
        v.clone(),
        v.scale(-2.0 * zeta * omega)
            .add(&x.scale(-omega * omega))
            .add(&x.mul(&x).mul(&x).scale(-omega * omega * eps)),
    ];
    let sde = PolynomialSde::new(drift, DMatrix::from_row_slice(2, 1, &[0.0, sigma])).unwrap();
    let mut errors = Vec::new();
    for k in 2..=4 {
        let sys = ClosedMomentSystem::new(&sde, k).unwrap();
        let m = steady(&sys, 0.01, 200.0);
        let x2 = m[sys.position(&[2, 0]).unwrap()];
        errors.push(((x2 - exact_x2) / exact_x2).abs());
    }
    eprintln!("Duffing E[x^2] closure errors K = 2, 3, 4: {errors:?} (exact {exact_x2})");
    assert!(errors[2] < errors[0], "errors {errors:?}");
    assert!(errors[0] < 0.2, "Gaussian closure error {errors:?}");
}

fn small_index_set(n: usize, k: usize) -> Vec<Vec<u8>> {
    up_to_order(n, k)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn moment_cumulant_round_trip(values in proptest::collection::vec(-1.0f64..1.0, 34)) {
        let idx = small_index_set(2, 7);
        let kappa: HashMap<Vec<u8>, f64> = idx.iter().cloned().zip(values.iter().copied().cycle()).collect();
        let m = moments_from_cumulants(&idx, &kappa);
        let back = cumulants_from_moments(&idx, &m);
        for c in &idx {
            prop_assert!((back[c] - kappa[c]).abs() < 1e-9 * (1.0 + m[c].abs()), "{c:?}");
        }
    }

    /// With only second cumulants (a zero-mean Gaussian), moments follow Isserlis' theorem.
    #[test]
    fn gaussian_moments_are_isserlis(s11 in 0.1f64..2.0, s22 in 0.1f64..2.0, rho in -0.9f64..0.9) {
        let s12 = rho * (s11 * s22).sqrt();
        let kappa: HashMap<Vec<u8>, f64> = [(vec![2, 0], s11), (vec![0, 2], s22), (vec![1, 1], s12)].into_iter().collect();
        let idx = vec![vec![2, 2], vec![4, 0], vec![3, 1], vec![6, 0], vec![1, 0], vec![2, 1]];
        let m = moments_from_cumulants(&idx, &kappa);
        prop_assert!((m[&vec![2, 2]] - (s11 * s22 + 2.0 * s12 * s12)).abs() < 1e-12);
        prop_assert!((m[&vec![4, 0]] - 3.0 * s11 * s11).abs() < 1e-12);
        prop_assert!((m[&vec![3, 1]] - 3.0 * s11 * s12).abs() < 1e-12);
        prop_assert!((m[&vec![6, 0]] - 15.0 * s11.powi(3)).abs() < 1e-10);
        prop_assert!(m[&vec![1, 0]].abs() < 1e-15 && m[&vec![2, 1]].abs() < 1e-15);
    }

    /// E[L f(X)] from the generated polynomial equals the Monte Carlo derivative
    /// (E[f(X_dt)] − E[f(X_0)])/dt of one Euler–Maruyama step from the same points.
    #[test]
    fn generator_matches_monte_carlo(a1 in -1.0f64..1.0, a2 in -1.0f64..1.0, s in 0.1f64..1.0, seed in 0u64..1000) {
        use rand::SeedableRng;
        use rand_distr::{Distribution, StandardNormal};
        let x = Polynomial::variable(2, 0);
        let y = Polynomial::variable(2, 1);
        let drift = vec![y.clone().add(&x.mul(&x).scale(a1)), x.scale(-1.0).add(&x.mul(&y).scale(a2))];
        let sde = PolynomialSde::new(drift.clone(), DMatrix::from_row_slice(2, 1, &[0.0, s])).unwrap();
        let c = vec![2u8, 1];
        let lf = sde.generator(&c);
        let f = Polynomial::monomial(c, 1.0);
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
        let (dt, n) = (1e-4, 20_000);
        let (mut lhs, mut rhs) = (0.0, 0.0);
        for _ in 0..n {
            let p = [StandardNormal.sample(&mut rng), StandardNormal.sample(&mut rng)];
            let z: f64 = StandardNormal.sample(&mut rng);
            // Antithetic pair removes the O(1/√dt) noise of the increment.
            let mut mc = 0.0;
            for sign in [1.0, -1.0] {
                let q = [p[0] + drift[0].evaluate(&p) * dt, p[1] + drift[1].evaluate(&p) * dt + s * sign * z * dt.sqrt()];
                mc += 0.5 * (f.evaluate(&q) - f.evaluate(&p)) / dt;
            }
            lhs += mc;
            rhs += lf.evaluate(&p);
        }
        let (lhs, rhs) = (lhs / n as f64, rhs / n as f64);
        prop_assert!((lhs - rhs).abs() < 0.02 * (1.0 + rhs.abs()), "MC {lhs} vs generator {rhs}");
    }
}
