//! Moment equations of p2 eq 20 (8 states, 12th-order ΔGM): generate, close and solve to the
//! steady state by Newton, at closure orders 2, 3 and 4.

use criterion::{Criterion, criterion_group, criterion_main};
use pararoll_closure::{ClosedMomentSystem, RollFilterCoefficients};
use pararoll_filter::LinearFilter;

/// Gaussian moments with the filter at its stationary covariance and a (5°)² roll variance.
fn gaussian_start(sys: &ClosedMomentSystem) -> Vec<f64> {
    let f = LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
    let mut cov = nalgebra::DMatrix::<f64>::zeros(8, 8);
    cov[(0, 0)] = 5f64.to_radians().powi(2);
    cov.view_mut((2, 2), (6, 6))
        .copy_from(&f.stationary_covariance().unwrap());
    sys.gaussian_moments(&[0.0; 8], &cov).unwrap()
}

fn coefficients() -> RollFilterCoefficients {
    RollFilterCoefficients {
        beta1: 3.64e-3,
        beta3: 4.25,
        omega0: std::f64::consts::TAU / 25.1,
        gm_m: 1.965,
        // The C11-class stand-in hull's fits, rounded.
        gamma: [1.016, 2.652, -5.440, 3.102, -0.601],
        rho: vec![
            0.02385, 0.03819, 0.002684, -0.002935, 0.0001551, 0.0002012, -1.2e-05, -7.668e-06,
            3.125e-07, 1.521e-07, -2.91e-09, -1.211e-09,
        ],
        alpha: vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140],
        k: 0.0459,
    }
}

fn generate_and_solve(c: &mut Criterion) {
    let sde = coefficients().sde().unwrap();
    let mut group = c.benchmark_group("closure_c11_8state");
    group.sample_size(10);
    for (k, label) in [
        (2usize, "order=2_equations=44"),
        (3, "order=3_equations=164"),
        (4, "order=4_equations=494"),
    ] {
        group.bench_function(label, |b| {
            b.iter(|| {
                let sys = ClosedMomentSystem::new(&sde, k).unwrap();
                let start = gaussian_start(&sys);
                sys.steady_newton(&start).unwrap()
            })
        });
    }
    group.finish();
}

criterion_group!(benches, generate_and_solve);
criterion_main!(benches);
