//! Spectrum evaluation and spectral-moment quadrature.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pararoll_spectra::{
    GrimEffectiveWave, Ittc, Jonswap, JonswapNormalisation, PiersonMoskowitz, SpectralMoments,
    Spectrum,
};

const EVALUATIONS: usize = 1_000_000;

fn evaluate<S: Spectrum>(s: &S, omega: &[f64]) -> f64 {
    omega.iter().map(|&w| s.density(w)).sum()
}

fn evaluation(c: &mut Criterion) {
    let omega: Vec<f64> = (0..EVALUATIONS)
        .map(|i| 0.05 + 3.0 * i as f64 / EVALUATIONS as f64)
        .collect();
    let mut group = c.benchmark_group("spectrum_density/evaluations=1e6");
    group.throughput(Throughput::Elements(EVALUATIONS as u64));
    let pm = PiersonMoskowitz::from_hs_tp(5.0, 10.0).unwrap();
    let jonswap = Jonswap::from_hs_tp(5.0, 10.0, 3.3, JonswapNormalisation::Standard).unwrap();
    let ittc = Ittc::new(5.0, 9.99).unwrap();
    let grim = GrimEffectiveWave::new(ittc, 262.0, std::f64::consts::PI).unwrap();
    group.bench_function("pierson_moskowitz", |b| {
        b.iter(|| evaluate(black_box(&pm), &omega))
    });
    group.bench_function("jonswap", |b| {
        b.iter(|| evaluate(black_box(&jonswap), &omega))
    });
    group.bench_function("ittc", |b| b.iter(|| evaluate(black_box(&ittc), &omega)));
    group.bench_function("grim_effective_ittc", |b| {
        b.iter(|| evaluate(black_box(&grim), &omega))
    });
    group.finish();
}

fn moments(c: &mut Criterion) {
    let mut group = c.benchmark_group("spectral_moment/rel_tol=1e-10");
    let jonswap = Jonswap::from_hs_tp(5.0, 10.0, 3.3, JonswapNormalisation::Standard).unwrap();
    group.bench_function("jonswap_m0", |b| {
        b.iter(|| SpectralMoments::moment(black_box(&jonswap), 0, None).unwrap())
    });
    let grim =
        GrimEffectiveWave::new(Ittc::new(5.0, 9.99).unwrap(), 262.0, std::f64::consts::PI).unwrap();
    group.bench_function("grim_effective_ittc_m0", |b| {
        b.iter(|| SpectralMoments::moment(black_box(&grim), 0, None).unwrap())
    });
    group.finish();
}

criterion_group!(benches, evaluation, moments);
criterion_main!(benches);
