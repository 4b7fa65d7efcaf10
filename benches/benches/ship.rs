//! The 8-state roll + filter Itô system (p2 eq 20) with Euler–Maruyama, one path and ensembles.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pararoll_filter::LinearFilter;
use pararoll_integrate::{Ensemble, SdeScheme, SdeStepper};
use pararoll_ship::{RollFilterSde, RollModel};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

const STEPS: usize = 1_000_000;

fn model() -> RollModel {
    // Twelve ΔGM coefficients, as p2 eq 19.
    pararoll_benches::roll_filter_system().unwrap().1
}

fn path(sde: &RollFilterSde<'_, 8>, rng: &mut Xoshiro256PlusPlus, steps: usize) -> f64 {
    let mut x = [5f64.to_radians(), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, 0.001).unwrap();
    let mut acc = 0.0;
    for i in 0..steps {
        x = stepper.step(sde, i as f64 * 0.001, &x, rng);
        acc += x[0] * x[0];
    }
    acc
}

fn single_path(c: &mut Criterion) {
    let filter =
        LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
    let model = model();
    let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&model, &filter).unwrap();
    let mut group = c.benchmark_group("em_c11_8state");
    group.throughput(Throughput::Elements(STEPS as u64));
    group.bench_function("steps=1e6", |b| {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
        b.iter(|| path(black_box(&sde), &mut rng, STEPS))
    });
    group.finish();
}

/// `P` independent paths stepped in lockstep, each with its own generator: the same numbers
/// as stepping them one after another, with the paths' dependency chains overlapping.
fn lockstep<const P: usize>(
    sde: &RollFilterSde<'_, 8>,
    rngs: &mut [Xoshiro256PlusPlus; P],
    steps: usize,
) -> f64 {
    let mut x = [[5f64.to_radians(), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]; P];
    let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, 0.001).unwrap();
    let mut acc = 0.0;
    for i in 0..steps {
        let t = i as f64 * 0.001;
        for p in 0..P {
            x[p] = stepper.step(sde, t, &x[p], &mut rngs[p]);
            acc += x[p][0] * x[p][0];
        }
    }
    acc
}

fn lockstep_paths(c: &mut Criterion) {
    let filter =
        LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
    let model = model();
    let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&model, &filter).unwrap();
    let mut group = c.benchmark_group("em_c11_8state_lockstep");
    group.throughput(Throughput::Elements(STEPS as u64));
    group.bench_function("paths=4_path_steps=1e6", |b| {
        let mut rngs: [Xoshiro256PlusPlus; 4] =
            std::array::from_fn(|i| Xoshiro256PlusPlus::seed_from_u64(i as u64));
        b.iter(|| lockstep(black_box(&sde), &mut rngs, STEPS / 4))
    });
    group.finish();
}

fn ensemble_scaling(c: &mut Criterion) {
    let filter =
        LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
    let model = model();
    let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&model, &filter).unwrap();
    let ensemble = Ensemble {
        realisations: 8,
        seed: 5,
    };
    let steps = 250_000;
    let mut group = c.benchmark_group("em_c11_8state_ensemble/realisations=8_steps=2.5e5");
    group.throughput(Throughput::Elements((8 * steps) as u64));
    group.sample_size(10);
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        group.bench_function(format!("threads={threads}"), |b| {
            b.iter(|| pool.install(|| ensemble.run(|_, rng| path(&sde, rng, steps), None)))
        });
    }
    group.finish();
}

criterion_group!(benches, single_path, lockstep_paths, ensemble_scaling);
criterion_main!(benches);
