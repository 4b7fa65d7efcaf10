//! Inputs checked against the geometry (issue #24): every solid and facet of an STL or a
//! refusal, the perpendiculars, keel, draught, Cb, beam, LCB and symmetry against the hull,
//! and the wave steepness; the real DTC hull stays accepted.

use pararoll_hull::{
    Axis, C11Particulars, DtcParticulars, HullError, HullMesh, HullOffsets, LoadedHull, MeshError,
    MeshOptions, Perpendiculars, RegularWave, Station,
};

type Tri = [[f64; 3]; 3];

/// A closed box [x0, x0 + l] × [−b/2, b/2] × [0, d], wound outward, two triangles a face.
fn box_triangles(x0: f64, l: f64, b: f64, d: f64) -> Vec<Tri> {
    let (x1, y0, y1) = (x0 + l, -0.5 * b, 0.5 * b);
    let c = |i: usize| -> [f64; 3] {
        [
            if i & 1 == 0 { x0 } else { x1 },
            if i & 2 == 0 { y0 } else { y1 },
            if i & 4 == 0 { 0.0 } else { d },
        ]
    };
    // Faces as corner indices, counter-clockwise seen from outside.
    let faces = [
        [0, 2, 3, 1], // bottom (−z)
        [4, 5, 7, 6], // top (+z)
        [0, 1, 5, 4], // −y
        [2, 6, 7, 3], // +y
        [0, 4, 6, 2], // −x
        [1, 3, 7, 5], // +x
    ];
    faces
        .iter()
        .flat_map(|f| [[c(f[0]), c(f[1]), c(f[2])], [c(f[0]), c(f[2]), c(f[3])]])
        .collect()
}

fn ascii_solid(name: &str, tris: &[Tri]) -> String {
    let mut s = format!("solid {name}\n");
    for t in tris {
        s.push_str("  facet normal 0 0 0\n    outer loop\n");
        for v in t {
            s.push_str(&format!("      vertex {} {} {}\n", v[0], v[1], v[2]));
        }
        s.push_str("    endloop\n  endfacet\n");
    }
    s.push_str(&format!("endsolid {name}\n"));
    s
}

fn binary_stl(header_count: u32, tris: &[Tri]) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&header_count.to_le_bytes());
    for t in tris {
        b.extend_from_slice(&[0u8; 12]);
        for v in t {
            for c in v {
                b.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        b.extend_from_slice(&[0u8; 2]);
    }
    b
}

fn box_offsets(l: f64, b: f64, d: f64) -> HullOffsets {
    HullOffsets::new(
        (0..=10)
            .map(|i| Station {
                x_m: l * f64::from(i) / 10.0,
                points: vec![(0.0, 0.5 * b), (d, 0.5 * b)],
            })
            .collect(),
    )
    .unwrap()
}

/// A 100 m × 20 m × 30 m box.
fn box_mesh(options: &MeshOptions) -> HullMesh {
    HullMesh::from_triangles(&box_triangles(0.0, 100.0, 20.0, 30.0), options).unwrap()
}

/// The name of an [`HullError::AgainstGeometry`], or a panic.
fn refused_name<H: std::fmt::Debug>(r: Result<H, HullError>) -> &'static str {
    match r {
        Err(HullError::AgainstGeometry { name, allowed, .. }) => {
            assert!(!allowed.is_empty());
            name
        }
        other => panic!("expected AgainstGeometry, got {other:?}"),
    }
}

fn perp(ap: f64, lpp: f64) -> Perpendiculars {
    Perpendiculars::new(ap, lpp).unwrap()
}

#[test]
fn an_ascii_stl_with_two_solids_reads_both_bodies() {
    let (a, b) = (
        box_triangles(0.0, 1.0, 1.0, 1.0),
        box_triangles(3.0, 1.0, 1.0, 1.0),
    );
    let one =
        HullMesh::from_stl_bytes(ascii_solid("a", &a).as_bytes(), &MeshOptions::default()).unwrap();
    let text = ascii_solid("a", &a) + &ascii_solid("b", &b);
    let two = HullMesh::from_stl_bytes(text.as_bytes(), &MeshOptions::default()).unwrap();
    assert_eq!(two.facet_count(), 2 * one.facet_count());
    assert!((one.enclosed_volume_m3() - 1.0).abs() < 1e-12);
    assert!((two.enclosed_volume_m3() - 2.0).abs() < 1e-12);
}

#[test]
fn a_binary_stl_whose_header_count_disagrees_is_refused_with_both_counts() {
    let mut tris = box_triangles(0.0, 1.0, 1.0, 1.0);
    tris.extend(box_triangles(3.0, 1.0, 1.0, 1.0));
    assert_eq!(tris.len(), 24);
    let opts = MeshOptions::default();
    let whole = HullMesh::from_stl_bytes(&binary_stl(24, &tris), &opts).unwrap();
    assert!((whole.enclosed_volume_m3() - 2.0).abs() < 1e-12);
    let e = HullMesh::from_stl_bytes(&binary_stl(12, &tris), &opts).unwrap_err();
    assert_eq!(
        e,
        HullError::Mesh(MeshError::FacetCount {
            header_facets: 12,
            data_facets: 24,
            extra_bytes: 0
        })
    );
    let text = e.to_string();
    assert!(text.contains("12") && text.contains("24"), "{text}");
}

#[test]
fn the_dtc_hull_and_its_sister_stay_accepted() {
    let dtc = DtcParticulars::PUBLISHED;
    let bytes = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/dtc/DTC-scaled.stl.gz"
    ))
    .unwrap();
    let mesh = HullMesh::from_stl_bytes(&bytes, &dtc.mesh_options()).unwrap();
    let sister = dtc.scaled_to(&mesh, &C11Particulars::TABLE3).unwrap();
    assert!((sister.particulars().cb - dtc.cb).abs() < 5e-3);
    let ship = dtc.loaded(mesh, 2.0).unwrap();
    let p = ship.particulars();
    assert!((p.cb - dtc.cb).abs() < 5e-3, "{p:?}");
    // GZ upright is the centre of buoyancy's offset: the mesh is symmetric to well within
    // the 1e-3 B the check allows.
    let gz0 = ship.gz_m(0.0, None).unwrap();
    assert!(gz0.abs() < 1e-4 * p.beam_m, "GZ(0) = {gz0} m");
}

#[test]
fn lpp_far_from_the_hull_length_is_refused() {
    let hull = box_offsets(100.0, 20.0, 10.0);
    // --lpp-m 1e-3 gave Cb 234 480.
    let r = LoadedHull::new(hull.clone(), perp(0.0, 1e-3), 4.0, 6.0, 1025.0);
    assert_eq!(refused_name(r), "lpp_m");
    let r = LoadedHull::new(hull.clone(), perp(0.0, 200.0), 4.0, 6.0, 1025.0);
    assert_eq!(refused_name(r), "lpp_m");
    // A mesh read 1000 times too large (--mesh-scale 59407 for 59.407) against the true Lpp.
    let big = box_mesh(&MeshOptions::uniform_scale(1000.0));
    let r = LoadedHull::new(big, perp(0.0, 100.0), 4.0, 6.0, 1025.0);
    assert_eq!(refused_name(r), "lpp_m");
    // The limits themselves are accepted.
    assert!(LoadedHull::new(hull, perp(0.0, 100.0), 4.0, 6.0, 1025.0).is_ok());
}

#[test]
fn swapped_axes_are_refused_by_the_length_or_the_beam() {
    let swapped = MeshOptions {
        axes: [Axis::Y, Axis::X, Axis::Z],
        ..MeshOptions::default()
    };
    // The hull is now 20 m long and 100 m broad: Lpp 100 m does not fit its length …
    let r = LoadedHull::new(box_mesh(&swapped), perp(-10.0, 100.0), 4.0, 6.0, 1025.0);
    assert_eq!(refused_name(r), "lpp_m");
    // … and with an Lpp that fits, the beam exceeds it.
    let r = LoadedHull::new(box_mesh(&swapped), perp(-10.0, 20.0), 4.0, 6.0, 1025.0);
    assert_eq!(refused_name(r), "beam_m (waterline breadth)");
}

#[test]
fn perpendiculars_beyond_the_hull_are_refused() {
    let hull = box_offsets(100.0, 20.0, 10.0);
    // The hull entirely aft of the AP.
    let r = LoadedHull::new(hull.clone(), perp(100.0, 100.0), 4.0, 6.0, 1025.0);
    assert_eq!(refused_name(r), "aft_perpendicular_x_m");
    // The hull entirely forward of the FP.
    let r = LoadedHull::new(hull.clone(), perp(-100.0, 100.0), 4.0, 6.0, 1025.0);
    assert_eq!(refused_name(r), "aft_perpendicular_x_m");
    // Perpendiculars inside the hull but the LCB far from amidships.
    let r = LoadedHull::new(hull, perp(-10.0, 50.0), 4.0, 6.0, 1025.0);
    assert_eq!(refused_name(r), "lcb_from_ap_m");
}

#[test]
fn a_keel_below_the_baseline_is_refused() {
    // The origin 10 m above the keel: the keel at z = −10 m (KB was −1 m).
    let low = box_mesh(&MeshOptions {
        origin_m: [0.0, 0.0, 10.0],
        ..MeshOptions::default()
    });
    let r = LoadedHull::new(low, perp(0.0, 100.0), 4.0, 6.0, 1025.0);
    assert_eq!(
        refused_name(r),
        "keel z_m (the hull's lowest point above the baseline)"
    );
    // A keel dipping 0.1 m below the baseline at 4 m draught is within the tolerance,
    // 0.05 T = 0.2 m; 0.3 m is not.
    let dipping = |keel_m: f64| {
        HullOffsets::new(
            (0..=10)
                .map(|i| {
                    let hb = 10.0 - (f64::from(i) - 5.0).abs();
                    let z0 = if i == 5 { keel_m } else { 0.0 };
                    Station {
                        x_m: 10.0 * f64::from(i),
                        points: vec![(z0, hb), (10.0, hb)],
                    }
                })
                .collect(),
        )
        .unwrap()
    };
    assert!(LoadedHull::new(dipping(-0.1), perp(0.0, 100.0), 4.0, 6.0, 1025.0).is_ok());
    let r = LoadedHull::new(dipping(-0.3), perp(0.0, 100.0), 4.0, 6.0, 1025.0);
    assert_eq!(
        refused_name(r),
        "keel z_m (the hull's lowest point above the baseline)"
    );
}

#[test]
fn a_barely_wet_hull_is_refused() {
    // draught_m = 0.001 gave γ1 = −29 984; the least immersion here is 0.05 × 10 m.
    let r = LoadedHull::new(
        box_offsets(100.0, 20.0, 10.0),
        perp(0.0, 100.0),
        0.001,
        0.0,
        1025.0,
    );
    assert_eq!(refused_name(r), "draught_m");
    let r = LoadedHull::with_gm(
        box_mesh(&MeshOptions::default()),
        perp(0.0, 100.0),
        0.001,
        2.0,
        1025.0,
    );
    assert_eq!(refused_name(r), "draught_m");
}

#[test]
fn a_block_coefficient_outside_0_3_to_1_is_refused() {
    // Lpp 0.6 of the box's length: Cb = 1/0.6.
    let r = LoadedHull::new(
        box_offsets(100.0, 20.0, 10.0),
        perp(20.0, 60.0),
        4.0,
        6.0,
        1025.0,
    );
    assert_eq!(refused_name(r), "cb (block coefficient)");
    // V sections on a diamond waterplane: Cb = 1/2 × 1/2 = 0.25.
    let diamond = HullOffsets::new(
        (0..=10)
            .map(|i| {
                let hb = 10.0 * (1.0 - (f64::from(i) - 5.0).abs() / 5.0);
                Station {
                    x_m: 10.0 * f64::from(i),
                    points: vec![(0.0, 0.0), (10.0, hb)],
                }
            })
            .collect(),
    )
    .unwrap();
    match LoadedHull::new(diamond, perp(0.0, 100.0), 4.0, 1.0, 1025.0) {
        Err(HullError::AgainstGeometry { name, value, .. }) => {
            assert_eq!(name, "cb (block coefficient)");
            assert!((value - 0.25).abs() < 0.02, "Cb {value}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_asymmetric_hull_is_refused() {
    // The box moved to starboard, y from 0 to 20 m: BM about the centreline and GZ(0) = 10 m.
    let off_centre = box_mesh(&MeshOptions {
        origin_m: [0.0, -10.0, 0.0],
        ..MeshOptions::default()
    });
    match LoadedHull::new(off_centre, perp(0.0, 100.0), 4.0, 6.0, 1025.0) {
        Err(HullError::Asymmetric { ycb_m, .. }) => assert!((ycb_m - 10.0).abs() < 1e-9),
        other => panic!("{other:?}"),
    }
}

#[test]
fn waves_steeper_than_one_seventh_are_refused() {
    let ship = LoadedHull::new(
        box_offsets(100.0, 20.0, 20.0),
        perp(0.0, 100.0),
        8.0,
        6.0,
        1025.0,
    )
    .unwrap();
    let wave = |height_m: f64| RegularWave {
        length_m: 100.0,
        height_m,
        crest_x_m: 50.0,
    };
    assert!(ship.gm_m(Some(&wave(14.0))).is_ok());
    for bad in [wave(15.0), wave(4000.0 * 100.0), wave(-1.0), wave(f64::NAN)] {
        match ship.gm_m(Some(&bad)) {
            Err(HullError::OutOfRange { name, .. }) => assert!(name.starts_with("wave"), "{name}"),
            other => panic!("{bad:?}: {other:?}"),
        }
    }
    // Heels beyond ±180° (Python's gz_curve(1e308) gave −4.07 m).
    for heel in [1e308, -3.2, f64::INFINITY] {
        match ship.gz_m(heel, None) {
            Err(HullError::OutOfRange { name, .. }) => assert_eq!(name, "heel_rad"),
            other => panic!("{heel}: {other:?}"),
        }
    }
    assert!(ship.gz_m(std::f64::consts::PI, None).is_ok());
    let e = ship.gz_curve(&[0.0, 0.1], Some(&wave(20.0))).unwrap_err();
    assert!(e.to_string().contains("1/7"), "{e}");
    // ΔGM at an effective elevation of 8 m needs H = 16 m, too steep for λ = 100 m.
    assert!(ship.delta_gm_curve(&[7.0], 100.0).is_ok());
    assert!(ship.delta_gm_curve(&[8.0], 100.0).is_err());
    assert!(RegularWave::new(100.0, 15.0, 0.0).is_err());
    assert_eq!(RegularWave::new(100.0, 14.0, 50.0).unwrap(), wave(14.0));
}

#[test]
fn a_negative_scale_mirrors_its_axis_like_a_reversed_axis() {
    let tris = box_triangles(0.0, 100.0, 20.0, 30.0);
    let by_axis = HullMesh::from_triangles(
        &tris,
        &MeshOptions {
            axes: [Axis::NegX, Axis::Y, Axis::Z],
            ..MeshOptions::default()
        },
    )
    .unwrap();
    let by_scale = HullMesh::from_triangles(
        &tris,
        &MeshOptions {
            scale: [-1.0, 1.0, 1.0],
            ..MeshOptions::default()
        },
    )
    .unwrap();
    assert_eq!(by_axis, by_scale);
    assert!((by_scale.enclosed_volume_m3() - 60_000.0).abs() < 1e-6);
    assert_eq!(by_scale.bounding_box_m().0[0], -100.0);
    let e = HullMesh::from_triangles(&tris, &MeshOptions::uniform_scale(f64::NAN)).unwrap_err();
    assert!(e.to_string().contains("scale[0]"), "{e}");
}

#[test]
fn curves_beyond_the_point_cap_are_refused_before_any_solve() {
    let hull = LoadedHull::new(
        box_offsets(100.0, 20.0, 30.0),
        perp(0.0, 100.0),
        10.0,
        6.0,
        1025.0,
    )
    .unwrap();
    let heels = vec![0.1; pararoll_hull::MAX_CURVE_POINTS + 1];
    assert!(matches!(
        hull.gz_curve(&heels, None),
        Err(HullError::OutOfRange {
            name: "heels_rad",
            ..
        })
    ));
    assert!(matches!(
        hull.delta_gm_curve(&heels, 100.0),
        Err(HullError::OutOfRange {
            name: "elevations_m",
            ..
        })
    ));
    assert_eq!(hull.gz_curve(&[0.1, 0.2], None).unwrap().len(), 2);
}
