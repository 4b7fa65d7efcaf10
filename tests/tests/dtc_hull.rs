//! The DTC container ship from the repository's copy of its public mesh (data/dtc): published
//! particulars by both hydrostatics routes, the physics of GM in waves, and agreement of the
//! mesh and sliced-section routes on ΔGM.

use std::sync::OnceLock;

use pararoll_hull::{DtcParticulars, HullMesh, HullOffsets, LoadedHull, RegularWave};

fn dtc_mesh() -> &'static HullMesh {
    static MESH: OnceLock<HullMesh> = OnceLock::new();
    MESH.get_or_init(|| {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/dtc/DTC-scaled.stl.gz");
        let bytes = std::fs::read(path).expect("data/dtc/DTC-scaled.stl.gz is in the repository");
        HullMesh::from_stl_bytes(&bytes, &DtcParticulars::PUBLISHED.mesh_options()).unwrap()
    })
}

fn dtc_sections() -> &'static HullOffsets {
    static SECTIONS: OnceLock<HullOffsets> = OnceLock::new();
    SECTIONS.get_or_init(|| dtc_mesh().to_offsets(121, 60).unwrap())
}

const GM_M: f64 = 2.0;

#[test]
fn published_volume_and_block_coefficient_by_both_routes() {
    let dtc = DtcParticulars::PUBLISHED;
    assert_eq!(dtc_mesh().facet_count(), 116_062);
    let mesh = dtc.loaded(dtc_mesh().clone(), GM_M).unwrap();
    let sections = LoadedHull::with_gm(
        dtc_sections().clone(),
        dtc.perpendiculars(),
        dtc.draught_m,
        GM_M,
        1025.0,
    )
    .unwrap();
    for (route, p) in [
        ("mesh", mesh.particulars()),
        ("sections", sections.particulars()),
    ] {
        assert!(
            (p.volume_m3 / dtc.volume_m3 - 1.0).abs() < 0.005,
            "{route}: volume {} m³",
            p.volume_m3
        );
        assert!((p.cb - dtc.cb).abs() < 0.005, "{route}: Cb {}", p.cb);
        assert!(
            (p.beam_m - dtc.beam_m).abs() < 0.05,
            "{route}: B {}",
            p.beam_m
        );
        assert!((p.gm_m - GM_M).abs() < 1e-9);
    }
}

#[test]
fn a_crest_amidships_lowers_gm_and_a_trough_raises_it() {
    let dtc = DtcParticulars::PUBLISHED;
    let ship = dtc.loaded(dtc_mesh().clone(), GM_M).unwrap();
    let calm = ship.gm_m(None).unwrap();
    let mid = ship.perpendiculars().amidships_x_m();
    let gm = |crest: f64| {
        ship.gm_m(Some(&RegularWave {
            length_m: dtc.lpp_m,
            height_m: 4.0,
            crest_x_m: crest,
        }))
        .unwrap()
    };
    let (crest, trough) = (gm(mid) - calm, gm(mid + 0.5 * dtc.lpp_m) - calm);
    assert!(crest < -0.5, "ΔGM on a crest {crest}");
    assert!(trough > 0.5, "ΔGM in a trough {trough}");
}

#[test]
fn mesh_and_sections_agree_on_delta_gm_within_three_percent() {
    let dtc = DtcParticulars::PUBLISHED;
    let mesh = dtc.loaded(dtc_mesh().clone(), GM_M).unwrap();
    let sections = LoadedHull::with_gm(
        dtc_sections().clone(),
        dtc.perpendiculars(),
        dtc.draught_m,
        GM_M,
        1025.0,
    )
    .unwrap();
    let elevations: Vec<f64> = (-6..=6).filter(|&a| a != 0).map(f64::from).collect();
    let a = mesh.delta_gm_curve(&elevations, dtc.lpp_m).unwrap();
    let b = sections.delta_gm_curve(&elevations, dtc.lpp_m).unwrap();
    for (m, s) in a.iter().zip(&b) {
        assert!(
            (m.1 - s.1).abs() <= 0.03 * m.1.abs(),
            "elevation {} m: mesh {} m, sections {} m",
            m.0,
            m.1,
            s.1
        );
    }
}
