//! Moment equations of p2 eq 20 (8 states) with restoring fitted to real container-ship lines
//! (examples/moments_roll_dtc_c11dims.toml): generate, close, and solve from a consistent start
//! to a stable steady state, the stability check (Jacobian eigenvalues at both roots)
//! included — the user's path of `pararoll moments`.

use criterion::{Criterion, criterion_group, criterion_main};
use pararoll_closure::{
    ClosedMomentSystem, RollFilterCoefficients, RollFilterStart, SteadySource, SteadyStateOptions,
};
use pararoll_filter::LinearFilter;

fn coefficients() -> RollFilterCoefficients {
    RollFilterCoefficients {
        beta1: 3.64e-3,
        beta3: 4.25,
        omega0: 0.25032610785576037,
        gm_m: 1.965,
        gamma: [
            0.92223160868961,
            2.717172646314807,
            -4.768372186061043,
            2.325787960972929,
            -0.3902885592215802,
        ],
        rho: vec![
            0.5067800529675122,
            0.03696167555810305,
            -0.009462440343715996,
            -0.003102332263786892,
        ],
        alpha: vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140],
        k: 0.0459,
    }
}

fn generate_and_solve(c: &mut Criterion) {
    let coefficients = coefficients();
    let sde = coefficients.sde().unwrap();
    let filter = LinearFilter::new(coefficients.alpha.clone(), coefficients.k).unwrap();
    let p = filter.stationary_covariance().unwrap();
    let mut group = c.benchmark_group("closure_parametric_roll_8state");
    group.sample_size(10);
    for (k, label) in [
        (2usize, "order=2_equations=44_to_steady"),
        (3, "order=3_equations=164_to_stable_root"),
        (4, "order=4_equations=494_to_stable_root"),
    ] {
        group.bench_function(label, |b| {
            b.iter(|| {
                let sys = ClosedMomentSystem::new(&sde, k).unwrap();
                let start = |v: f64| {
                    coefficients
                        .start(
                            &sys,
                            &RollFilterStart::Consistent {
                                roll_variance_rad2: v,
                                filter_covariance: p.clone(),
                                even_perturbation: 0.0,
                            },
                        )
                        .unwrap()
                };
                let options = SteadyStateOptions {
                    extra_starts: vec![start(0.0)],
                    ..SteadyStateOptions::default()
                };
                let s = sys
                    .steady_state(&start(5f64.to_radians().powi(2)), &options)
                    .unwrap();
                if k >= 3 {
                    assert!(matches!(s.source, SteadySource::Root(_)));
                }
                s
            })
        });
    }
    group.finish();
}

criterion_group!(benches, generate_and_solve);
criterion_main!(benches);
