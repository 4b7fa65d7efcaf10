//! Filter fitting and simulation.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pararoll_filter::{FitOptions, LinearFilter, Recording, Start, fit_filter};
use pararoll_spectra::{GrimEffectiveWave, Ittc};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

fn fitting(c: &mut Criterion) {
    let sea = Ittc::new(5.0, 9.99).unwrap();
    let target = GrimEffectiveWave::new(sea, 262.0, std::f64::consts::PI).unwrap();
    let mut group = c.benchmark_group("filter_fit/p2_effective_wave");
    group.sample_size(10);
    group.bench_function("order=6", |b| {
        b.iter(|| fit_filter(black_box(&target), FitOptions::new(6)).unwrap())
    });
    group.finish();
}

fn simulation(c: &mut Criterion) {
    let f = LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
    let steps = 1_000_000;
    let mut group = c.benchmark_group("filter_simulate/order=6");
    group.throughput(Throughput::Elements((steps * 6) as u64));
    group.bench_function("euler_maruyama/state_steps=6e6", |b| {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
        b.iter(|| {
            f.simulate_euler_maruyama(
                Recording {
                    dt_s: 0.001,
                    steps,
                    record_every: 100,
                },
                Start::Zero,
                &mut rng,
            )
            .unwrap()
        })
    });
    let exact = f.exact_discretisation(0.1).unwrap();
    group.bench_function("exact/state_steps=6e6", |b| {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(2);
        b.iter(|| exact.simulate(&f, steps, Start::Zero, &mut rng).unwrap())
    });
    group.finish();
}

criterion_group!(benches, fitting, simulation);
criterion_main!(benches);
