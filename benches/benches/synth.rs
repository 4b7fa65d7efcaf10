//! Superposition synthesis: phasor path on a uniform grid, and FFT of a 3-hour record.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pararoll_spectra::{Discretisation, PiersonMoskowitz};
use pararoll_synth::{AmplitudeRule, FftGrid, Superposition};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

fn components(n: usize) -> Superposition {
    let sea = PiersonMoskowitz::from_wind(21.0).unwrap();
    let bins = Discretisation::equal_energy(&sea, n).unwrap();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng)
}

fn direct_sum(c: &mut Criterion) {
    let wave = components(1000);
    let samples = 21_600;
    let mut group = c.benchmark_group("superposition_uniform/components=1000");
    group.throughput(Throughput::Elements((samples * 1000) as u64));
    group.sample_size(10);
    group.bench_function("samples=21600", |b| {
        b.iter(|| wave.sample_uniform(0.0, black_box(0.05), samples).unwrap())
    });
    group.finish();
}

fn fft(c: &mut Criterion) {
    let (duration, dt) = (3.0 * 3600.0, 0.05);
    let samples = (duration / dt) as usize;
    let grid = FftGrid::for_record(duration, dt).unwrap();
    let wave = components(1000).snapped_to(&grid);
    let mut group = c.benchmark_group("superposition_fft/components=1000");
    group.throughput(Throughput::Elements(samples as u64));
    group.sample_size(20);
    group.bench_function("record=3h_at_20Hz_samples=216000", |b| {
        b.iter(|| wave.sample_fft(0.0, black_box(&grid), samples).unwrap())
    });
    group.finish();
}

criterion_group!(benches, direct_sum, fft);
criterion_main!(benches);
