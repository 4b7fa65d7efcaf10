//! The DTC container ship from its public mesh: particulars against the published values,
//! GM on a crest and in a trough, and the same from sections sliced from the mesh.
//!
//! `cargo run --release -p pararoll-hull --example dtc [-- PATH/TO/DTC-scaled.stl.gz]`

use pararoll_numeric::SEA_WATER_DENSITY_KG_M3;
use std::time::Instant;

use pararoll_hull::{DtcParticulars, HullMesh, LoadedHull, RegularWave};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).unwrap_or_else(|| {
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../data/dtc/DTC-scaled.stl.gz"
        )
        .to_owned()
    });
    let dtc = DtcParticulars::PUBLISHED;
    let t = Instant::now();
    let mesh = HullMesh::from_stl_bytes(&std::fs::read(&path)?, &dtc.mesh_options())?;
    println!(
        "read {} facets, {} vertices in {:.2} s; enclosed volume {:.0} m³",
        mesh.facet_count(),
        mesh.vertex_count(),
        t.elapsed().as_secs_f64(),
        mesh.enclosed_volume_m3()
    );
    let sections = mesh.to_offsets(121, 60)?;
    let by_mesh = dtc.loaded(mesh, 2.0)?;
    let by_sections = LoadedHull::with_gm(
        sections,
        dtc.perpendiculars(),
        dtc.draught_m,
        2.0,
        SEA_WATER_DENSITY_KG_M3,
    )?;
    for (name, p) in [
        ("mesh", by_mesh.particulars()),
        ("sections", by_sections.particulars()),
    ] {
        println!(
            "{name:>8}: ∇ {:.0} m³ (published {:.0}), Cb {:.4} (published {}), B {:.2} m, LCB {:.2} m fwd of AP, KB {:.3} m, BM {:.3} m, KG {:.3} m",
            p.volume_m3,
            dtc.volume_m3,
            p.cb,
            dtc.cb,
            p.beam_m,
            p.lcb_from_ap_m,
            p.kb_m,
            p.bm_m,
            p.km_m - p.gm_m
        );
    }
    let lpp = dtc.lpp_m;
    for h in [4.0, 8.0, 12.0] {
        let t = Instant::now();
        let m = by_mesh.delta_gm_curve(&[-h / 2.0, h / 2.0], lpp)?;
        let dt = t.elapsed().as_secs_f64();
        let s = by_sections.delta_gm_curve(&[-h / 2.0, h / 2.0], lpp)?;
        println!(
            "H = {h:>4} m, λ = Lpp: ΔGM crest {:+.3} m (sections {:+.3}), trough {:+.3} m (sections {:+.3}); mesh {:.0} ms",
            m[0].1,
            s[0].1,
            m[1].1,
            s[1].1,
            dt * 1e3
        );
    }
    let heels: Vec<f64> = (0..=40)
        .map(|i| (2.0 * f64::from(i)).to_radians())
        .collect();
    let t = Instant::now();
    let gz = by_mesh.gz_curve(&heels, None)?;
    let dt = t.elapsed().as_secs_f64();
    let gzs = by_sections.gz_curve(&heels, None)?;
    println!("GZ 0–80° by 2° (mesh, {:.0} ms):", dt * 1e3);
    for i in (0..heels.len()).step_by(5) {
        println!(
            "  {:>4.0}°  {:.3} m  (sections {:.3} m)",
            heels[i].to_degrees(),
            gz[i],
            gzs[i]
        );
    }
    let wave = RegularWave {
        length_m: lpp,
        height_m: 4.0,
        crest_x_m: 0.5 * lpp,
    };
    let t = Instant::now();
    let gm = by_mesh.gm_m(Some(&wave))?;
    println!(
        "GM with a 4 m crest amidships: {gm:.3} m in {:.1} ms",
        t.elapsed().as_secs_f64() * 1e3
    );
    Ok(())
}
