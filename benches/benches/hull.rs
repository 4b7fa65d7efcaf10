//! Hull hydrostatics on the real DTC mesh (116 062 facets, full scale): the calm GZ curve, one
//! GM-in-wave point and the ΔGM curve; and the same curves on the sections sliced from it.

use criterion::{Criterion, criterion_group, criterion_main};
use pararoll_hull::{DtcParticulars, HullMesh, LoadedHull, RegularWave};

fn curves(c: &mut Criterion) {
    let dtc = DtcParticulars::PUBLISHED;
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/dtc/DTC-scaled.stl.gz");
    let bytes = std::fs::read(path).unwrap();
    let mesh = HullMesh::from_stl_bytes(&bytes, &dtc.mesh_options()).unwrap();
    let sections = mesh.to_offsets(121, 60).unwrap();
    let by_mesh = dtc.loaded(mesh, 2.0).unwrap();
    let by_sections = LoadedHull::with_gm(
        sections,
        dtc.perpendiculars(),
        dtc.draught_m,
        2.0,
        pararoll_numeric::SEA_WATER_DENSITY_KG_M3,
    )
    .unwrap();
    let heels: Vec<f64> = (0..=40)
        .map(|i| (2.0 * f64::from(i)).to_radians())
        .collect();
    let elevations: Vec<f64> = (0..=40).map(|i| -6.0 + 0.3 * f64::from(i)).collect();
    let wave = RegularWave {
        length_m: dtc.lpp_m,
        height_m: 4.0,
        crest_x_m: 0.5 * dtc.lpp_m,
    };
    let mut group = c.benchmark_group("hull_dtc_mesh_116k_facets");
    group.sample_size(10);
    group.bench_function("read_stl_gz", |b| {
        b.iter(|| HullMesh::from_stl_bytes(&bytes, &dtc.mesh_options()).unwrap())
    });
    group.bench_function("gz_curve_0_to_80deg_step2", |b| {
        b.iter(|| by_mesh.gz_curve(&heels, None).unwrap())
    });
    group.bench_function("gm_in_wave_one_point", |b| {
        b.iter(|| by_mesh.gm_m(Some(&wave)).unwrap())
    });
    group.bench_function("delta_gm_curve_41_elevations", |b| {
        b.iter(|| by_mesh.delta_gm_curve(&elevations, dtc.lpp_m).unwrap())
    });
    group.finish();
    let mut group = c.benchmark_group("hull_dtc_sections_121x60");
    group.sample_size(10);
    group.bench_function("gz_curve_0_to_80deg_step2", |b| {
        b.iter(|| by_sections.gz_curve(&heels, None).unwrap())
    });
    group.bench_function("delta_gm_curve_41_elevations", |b| {
        b.iter(|| by_sections.delta_gm_curve(&elevations, dtc.lpp_m).unwrap())
    });
    group.finish();
}

criterion_group!(benches, curves);
criterion_main!(benches);
