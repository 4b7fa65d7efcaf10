//! GZ curve and ΔGM curve of the C11 stand-in.

use criterion::{Criterion, criterion_group, criterion_main};
use pararoll_hull::{C11Particulars, c11_standin};

fn curves(c: &mut Criterion) {
    let ship = c11_standin(&C11Particulars::TABLE3).unwrap();
    let heels: Vec<f64> = (0..=40)
        .map(|i| (2.0 * f64::from(i)).to_radians())
        .collect();
    let elevations: Vec<f64> = (0..=40).map(|i| -6.0 + 0.3 * f64::from(i)).collect();
    let mut group = c.benchmark_group("hull_c11_standin");
    group.sample_size(20);
    group.bench_function("gz_curve_0_to_80deg_step2", |b| {
        b.iter(|| ship.gz_curve(&heels, None).unwrap())
    });
    group.bench_function("delta_gm_curve_41_elevations", |b| {
        b.iter(|| ship.delta_gm_curve(&elevations, 262.0).unwrap())
    });
    group.finish();
}

criterion_group!(benches, curves);
criterion_main!(benches);
