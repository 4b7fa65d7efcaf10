//! SIMD lanes at each dispatch level (scalar, AVX2, AVX-512 where the CPU has them): the
//! ziggurat normals alone, the roll + filter step alone (p2 eq 20), and the user's path
//! `RollEnsemble::run` (normals, steps and observers), per path-step.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pararoll_assess::{RollEnsembleParams, SimdLevel};
use pararoll_filter::LinearFilter;
use pararoll_integrate::{LaneRng, PathRng, Ziggurat};
use pararoll_ship::{RollFilterSde, RollModel};

const W: usize = 8;
const STEPS: usize = 100_000;

fn system() -> (LinearFilter, RollModel) {
    pararoll_benches::roll_filter_system().unwrap()
}

fn levels() -> impl Iterator<Item = SimdLevel> {
    [SimdLevel::Scalar, SimdLevel::Avx2, SimdLevel::Avx512]
        .into_iter()
        .filter(|l| l.arch().is_ok())
}

/// STEPS × W normal draws through the lanes, summed per lane.
struct Normals<'a>(&'a mut LaneRng<W>);

impl pulp::WithSimd for Normals<'_> {
    type Output = [f64; W];
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) -> [f64; W] {
        let z = Ziggurat::new();
        let mut acc = [0.0; W];
        for _ in 0..STEPS {
            let d = z.sample_lanes(self.0);
            for l in 0..W {
                acc[l] += d[l];
            }
        }
        acc
    }
}

/// STEPS lockstep steps of 8 paths with fixed normals (the step's arithmetic alone), in
/// 8 / (f64 lanes) vectors of paths one after another.
struct Steps<'a, 'm> {
    sde: &'a RollFilterSde<'m, 8>,
    z: f64,
}

impl pulp::WithSimd for Steps<'_, '_> {
    type Output = f64;
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) -> f64 {
        let mut sum = 0.0;
        for _ in 0..(W / S::F64_LANES).max(1) {
            let mut x = [simd.splat_f64s(0.0); 8];
            x[0] = simd.splat_f64s(5f64.to_radians());
            let z = simd.splat_f64s(self.z);
            for _ in 0..STEPS {
                x = self
                    .sde
                    .euler_maruyama_simd(simd, &x, z, 0.001, 0.001f64.sqrt());
            }
            sum += simd.reduce_sum_f64s(x[0]);
        }
        sum
    }
}

fn lanes(c: &mut Criterion) {
    let (filter, model) = system();
    let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&model, &filter).unwrap();
    let mut group = c.benchmark_group("lanes");
    group.throughput(Throughput::Elements((STEPS * W) as u64));
    for level in levels() {
        let arch = level.arch().unwrap();
        let mut rng = LaneRng::from_paths(&std::array::from_fn(|l| PathRng::new(1, l as u64)));
        group.bench_function(format!("ziggurat_normals/{}", level.name()), |b| {
            b.iter(|| arch.dispatch(Normals(&mut rng)))
        });
        group.bench_function(format!("roll_filter_step/{}", level.name()), |b| {
            b.iter(|| {
                arch.dispatch(Steps {
                    sde: black_box(&sde),
                    z: 0.3,
                })
            })
        });
    }
    group.finish();
}

fn roll_ensemble(c: &mut Criterion) {
    let (filter, model) = system();
    let mut group = c.benchmark_group("roll_ensemble_run/realisations=8_duration=60s");
    group.throughput(Throughput::Elements(8 * 60_000));
    group.sample_size(20);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    for level in levels() {
        let spec = RollEnsembleParams {
            thresholds_rad: vec![10f64.to_radians(), 20f64.to_radians()],
            simd: level,
            ..RollEnsembleParams::p2(8, 60.0, 1)
        }
        .check()
        .unwrap();
        group.bench_function(format!("threads=1/{}", level.name()), |b| {
            b.iter(|| pool.install(|| spec.run(&model, &filter, None).unwrap()))
        });
    }
    group.finish();
}

criterion_group!(benches, lanes, roll_ensemble);
criterion_main!(benches);
