//! Moment equations of p2 eq 20 (8 states) with restoring fitted to real container-ship lines
//! (examples/moments_roll_c11_class.toml): generate, close, and solve from a consistent start
//! to a stable steady state, the stability check (Jacobian eigenvalues at both roots)
//! included — the user's path of `pararoll moments`.

use criterion::{Criterion, criterion_group, criterion_main};
use pararoll_closure::{SteadySource, SteadyStateOptions};
use pararoll_ship::RollFilterCoefficients;

/// The shipped examples/moments_roll_c11_class.toml.
fn coefficients() -> RollFilterCoefficients {
    #[derive(serde::Deserialize)]
    struct File {
        roll_filter: RollFilterCoefficients,
    }
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/moments_roll_c11_class.toml"
    );
    toml::from_str::<File>(&std::fs::read_to_string(path).unwrap())
        .unwrap()
        .roll_filter
}

fn generate_and_solve(c: &mut Criterion) {
    let coefficients = coefficients();
    let mut group = c.benchmark_group("closure_parametric_roll_8state");
    group.sample_size(10);
    for (k, label) in [
        (2usize, "order=2_equations=44_to_steady"),
        (3, "order=3_equations=164_to_stable_root"),
        (4, "order=4_equations=494_to_stable_root"),
    ] {
        group.bench_function(label, |b| {
            b.iter(|| {
                let (_, s) = coefficients
                    .consistent_steady_state(
                        k,
                        5f64.to_radians().powi(2),
                        &SteadyStateOptions::default(),
                    )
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
