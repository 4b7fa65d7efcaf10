//! Convergence orders, tolerances, SDE variance and thread-count independence.

use std::ops::ControlFlow;

use pararoll_integrate::{
    DormandPrince, Ensemble, RunningMoments, SdeScheme, SdeSystem, rk4_integrate, sde_step,
};
use proptest::prelude::*;

fn oscillator(omega: f64) -> impl Fn(f64, &[f64; 2]) -> [f64; 2] + Sync {
    move |_t, x| [x[1], -omega * omega * x[0]]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// Halving the step divides the RK4 error by about 2⁴.
    #[test]
    fn rk4_converges_at_order_four(omega in 0.3f64..3.0, t_end in 2.0f64..10.0) {
        let sys = oscillator(omega);
        let err = |steps: usize| {
            let h = t_end / steps as f64;
            let (_, x) = rk4_integrate(&sys, 0.0, [1.0, 0.0], h, steps, |_, _| ControlFlow::Continue(())).unwrap();
            // The error vector's norm (velocity scaled by 1/ω) avoids chance cancellations.
            let e0 = x[0] - (omega * t_end).cos();
            let e1 = (x[1] + omega * (omega * t_end).sin()) / omega;
            e0.hypot(e1)
        };
        let n = (40.0 * omega * t_end) as usize + 20;
        let ratio = err(n) / err(2 * n);
        prop_assert!((ratio.log2() - 4.0).abs() < 0.3, "observed order {}", ratio.log2());
    }

    /// Dormand–Prince meets its tolerance on a closed-form problem: x' = −λ x + cos t.
    #[test]
    fn dormand_prince_meets_its_tolerance(lambda in 0.1f64..5.0, rel_tol in 1e-10f64..1e-5) {
        let sys = move |t: f64, x: &[f64; 1]| [-lambda * x[0] + t.cos()];
        let dp = DormandPrince { rel_tol, abs_tol: rel_tol * 1e-2, ..Default::default() };
        let t_end = 15.0;
        let sol = dp.solve(&sys, 0.0, [1.0], t_end, &[], false).unwrap();
        // Exact: x = (λ cos t + sin t)/(1 + λ²) + (1 − λ/(1 + λ²)) e^{−λt}.
        let l2 = 1.0 + lambda * lambda;
        let exact = (lambda * t_end.cos() + t_end.sin()) / l2 + (1.0 - lambda / l2) * (-lambda * t_end).exp();
        prop_assert!((sol.x[0] - exact).abs() < 50.0 * rel_tol * (1.0 + exact.abs()), "{} vs {exact}", sol.x[0]);
    }
}

/// dX = −θ X dt + σ dW.
struct OrnsteinUhlenbeck {
    theta: f64,
    sigma: f64,
}

impl SdeSystem<1, 1> for OrnsteinUhlenbeck {
    fn drift(&self, _t: f64, x: &[f64; 1]) -> [f64; 1] {
        [-self.theta * x[0]]
    }
    fn diffusion_times(&self, _t: f64, _x: &[f64; 1], dw: &[f64; 1]) -> [f64; 1] {
        [self.sigma * dw[0]]
    }
    fn additive(&self) -> bool {
        true
    }
}

fn ou_variance(scheme: SdeScheme, threads: usize, seed: u64) -> RunningMoments {
    let ou = OrnsteinUhlenbeck {
        theta: 0.5,
        sigma: 0.8,
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let ensemble = Ensemble {
        realisations: 64,
        seed,
    };
    let per: Vec<RunningMoments> = pool.install(|| {
        ensemble.run(
            |_, rng| {
                let mut x = [0.0];
                let mut m = RunningMoments::new();
                let dt = 0.01;
                for step in 0..40_000 {
                    x = sde_step(&ou, scheme, step as f64 * dt, &x, dt, rng);
                    if step >= 2000 && step % 10 == 0 {
                        m.push(x[0]);
                    }
                }
                m
            },
            None,
        )
    });
    per.iter()
        .fold(RunningMoments::new(), |acc, m| acc.merge(m))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(6))]

    /// Euler–Maruyama and Heun on an Ornstein–Uhlenbeck process have its variance σ²/(2θ)
    /// within the Monte Carlo band (EM's O(dt) bias is 0.25 % here).
    #[test]
    fn ornstein_uhlenbeck_variance(seed in 0u64..1_000_000, heun in proptest::bool::ANY) {
        let scheme = if heun { SdeScheme::AdditiveHeun } else { SdeScheme::EulerMaruyama };
        let m = ou_variance(scheme, 2, seed);
        let exact = 0.64 / 1.0;
        // 64 paths × 380 s / (2 s correlation) ≈ 12 000 independent samples: 1.3 % s.e.
        prop_assert!((m.variance() / exact - 1.0).abs() < 0.06, "{} vs {exact}", m.variance());
    }
}

#[test]
fn ensembles_are_bit_identical_for_any_thread_count() {
    let one = ou_variance(SdeScheme::EulerMaruyama, 1, 7);
    let two = ou_variance(SdeScheme::EulerMaruyama, 2, 7);
    assert_eq!(one, two);
    let shards: Vec<(usize, u64)> = (0..3)
        .flat_map(|s| {
            Ensemble {
                realisations: 10,
                seed: 3,
            }
            .run_shard(
                s,
                3,
                |i, rng| {
                    use rand::Rng;
                    (i as u64) ^ rng.next_u64()
                },
                None,
            )
        })
        .collect();
    let mut merged = shards.clone();
    merged.sort_by_key(|(i, _)| *i);
    let full = Ensemble {
        realisations: 10,
        seed: 3,
    }
    .run(
        |i, rng| {
            use rand::Rng;
            (i as u64) ^ rng.next_u64()
        },
        None,
    );
    assert_eq!(merged.into_iter().map(|(_, v)| v).collect::<Vec<_>>(), full);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// The streaming fold sees every realisation once, in index order, with the same
    /// generator as the collecting run, for any block size and thread count.
    #[test]
    fn folded_ensembles_equal_the_collected_run(
        realisations in 0usize..40,
        block in 0usize..50,
        threads in 1usize..4,
        seed in 0u64..1000,
    ) {
        use rand::Rng;
        let ensemble = Ensemble { realisations, seed };
        let draw = |i: usize, rng: &mut rand_xoshiro::Xoshiro256PlusPlus| (i, rng.next_u64());
        let full = ensemble.run(draw, None);
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        let folded = pool.install(|| {
            ensemble.run_folded(block, Vec::new(), draw, |acc: &mut Vec<(usize, u64)>, i, r| {
                assert_eq!(i, r.0);
                acc.push(r);
            }, None)
        });
        prop_assert_eq!(folded, full);
    }
}
