//! Superposition synthesis on a uniform grid.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pararoll_spectra::{Discretisation, PiersonMoskowitz};
use pararoll_synth::{AmplitudeRule, Superposition};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

fn direct_sum(c: &mut Criterion) {
    let sea = PiersonMoskowitz::from_wind(21.0).unwrap();
    let bins = Discretisation::equal_energy(&sea, 1000).unwrap();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng);
    let samples = 21_600;
    let mut group = c.benchmark_group("superposition_uniform/components=1000");
    group.throughput(Throughput::Elements((samples * 1000) as u64));
    group.sample_size(10);
    group.bench_function("samples=21600", |b| {
        b.iter(|| wave.sample_uniform(0.0, black_box(0.05), samples).unwrap())
    });
    group.finish();
}

criterion_group!(benches, direct_sum);
criterion_main!(benches);
