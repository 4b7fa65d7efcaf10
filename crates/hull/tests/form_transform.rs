//! Lackenby's hull-form transformation: closed forms on simple hulls, proptests of the
//! targets it reaches or refuses, and the C11-class hull built from the DTC on it, checked
//! against the physics it stands in for.

use pararoll_hull::{
    C11Particulars, DtcParticulars, FormTarget, HullError, HullMesh, HullOffsets, LoadedHull,
    Perpendiculars, RegularWave, ShiftSections, Station, lackenby_transform,
};
use proptest::prelude::*;

const SEA: f64 = 1025.0;

/// Wall-sided stations from x = −L/2 to L/2 with waterline half-breadth `half_breadth(ξ)`,
/// ξ = 2x/L ∈ [−1, 1], 12 m deep.
fn wall_sided(length_m: f64, stations: usize, half_breadth: impl Fn(f64) -> f64) -> HullOffsets {
    HullOffsets::new(
        (0..stations)
            .map(|i| {
                let xi = -1.0 + 2.0 * i as f64 / (stations - 1) as f64;
                let hb = half_breadth(xi);
                Station {
                    x_m: 0.5 * length_m * xi,
                    points: vec![(0.0, hb), (12.0, hb)],
                }
            })
            .collect(),
    )
    .unwrap()
}

fn perp(length_m: f64) -> Perpendiculars {
    Perpendiculars::new(-0.5 * length_m, length_m).unwrap()
}

/// A diamond waterplane: section area falls linearly from amidships, Cb = 1/2. A shift
/// δx = L_h (1 − ξ)(a + b ξ) adds ∫(1 − ξ)(a + b ξ) dξ = a/2 + b/6 to each half's prismatic
/// coefficient (the area taken by moving sections of a linear area curve), so Cb becomes
/// 1/2 + a/2 + b/6.
#[test]
fn a_diamond_waterplane_follows_the_closed_form() {
    let hull = wall_sided(100.0, 401, |xi| 10.0 * (1.0 - xi.abs()));
    for (added_m, cb, b_expected) in [(0.0, 0.55, 0.3), (0.0, 0.45, -0.3), (10.0, 0.6, 0.3)] {
        let target = FormTarget {
            cb,
            lcb_from_ap_m: None,
            parallel_middle_body_added_m: added_m,
        };
        let t = lackenby_transform(&hull, perp(100.0), 4.0, &target).unwrap();
        assert!((t.before.cb - 0.5).abs() < 1e-9, "{:?}", t.before);
        assert!((t.after.cb - cb).abs() < 1e-7, "{:?}", t.after);
        // Symmetric hull and kept LCB: the two halves shift alike.
        assert!((t.shift.fore.b - b_expected).abs() < 3e-3, "{:?}", t.shift);
        assert!((t.shift.aft.b - b_expected).abs() < 3e-3, "{:?}", t.shift);
        assert!((t.shift.fore.a - added_m / 100.0).abs() < 1e-12);
        assert!((t.after.lcb_from_ap_m - 50.0).abs() < 1e-6, "{:?}", t.after);
        // The ends and (without an added middle body) amidships stay where they were.
        let xs: Vec<f64> = t.hull.stations().iter().map(|s| s.x_m).collect();
        assert!((xs[0] + 50.0).abs() < 1e-12 && (xs[400] - 50.0).abs() < 1e-12);
        if added_m == 0.0 {
            assert!(xs[200].abs() < 1e-12, "{}", xs[200]);
        }
    }
}

/// A box has the same section everywhere: moving sections cannot change its volume, so
/// every shift conserves it and any other Cb is refused with the reachable range.
#[test]
fn a_box_keeps_its_volume_and_refuses_another_cb() {
    let hull = wall_sided(100.0, 21, |_| 10.0);
    let shifted = hull
        .with_x_mapped(&|x| x + 0.3 * (2500.0 - x * x) / 50.0)
        .unwrap();
    let volume = |h: &HullOffsets| {
        LoadedHull::new(h.clone(), perp(100.0), 4.0, 6.0, SEA)
            .unwrap()
            .particulars()
            .volume_m3
    };
    assert!((volume(&shifted) - volume(&hull)).abs() < 1e-9 * volume(&hull));
    let e = lackenby_transform(&hull, perp(100.0), 4.0, &FormTarget::block_coefficient(0.9))
        .unwrap_err();
    let HullError::AgainstGeometry { name, allowed, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(*name, "cb");
    assert!(allowed.contains("[1.0000, 1.0000]"), "{e}");
}

#[test]
fn bad_targets_name_their_parameter() {
    let hull = wall_sided(100.0, 41, |xi| 10.0 * (1.0 - xi * xi));
    let name = |target: FormTarget, draught: f64| match lackenby_transform(
        &hull,
        perp(100.0),
        draught,
        &target,
    ) {
        Err(HullError::OutOfRange { name, .. } | HullError::AgainstGeometry { name, .. }) => name,
        other => panic!("{other:?}"),
    };
    let cb = FormTarget::block_coefficient;
    assert_eq!(name(cb(f64::NAN), 4.0), "cb");
    assert_eq!(name(cb(1.2), 4.0), "cb");
    assert_eq!(name(cb(0.05), 4.0), "cb");
    assert_eq!(name(cb(0.6), -1.0), "draught_m");
    assert_eq!(name(cb(0.6), 13.0), "draught_m");
    let with = |lcb: Option<f64>, added: f64| FormTarget {
        cb: 0.6,
        lcb_from_ap_m: lcb,
        parallel_middle_body_added_m: added,
    };
    assert_eq!(name(with(Some(90.0), 0.0), 4.0), "lcb_from_ap_m");
    assert_eq!(name(with(Some(f64::INFINITY), 0.0), 4.0), "lcb_from_ap_m");
    assert_eq!(name(with(None, -1.0), 4.0), "parallel_middle_body_added_m");
    assert_eq!(name(with(None, 60.0), 4.0), "parallel_middle_body_added_m");
}

/// A family of single-screw-like waterplanes: a parallel middle body, a fine bow and a
/// fuller stern of random lengths and powers, on random stations.
fn hull_family() -> impl Strategy<Value = HullOffsets> {
    (0.0f64..0.4, 1.2f64..3.0, 1.5f64..4.0, 21usize..81).prop_map(|(flat, bow, stern, n)| {
        wall_sided(200.0, n, move |xi| {
            let t = ((xi.abs() - flat) / (1.0 - flat)).max(0.0);
            let power = if xi > 0.0 { bow } else { stern };
            16.0 * (1.0 - t.powf(power)).max(0.0)
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// A target Cb and LCB is either met to 1e-4 (LCB to 1e-4 of Lpp), with the stations in
    /// order and the ends fixed, or refused naming `cb` or `lcb_from_ap_m` with the range
    /// the hull can reach, which then excludes the target.
    #[test]
    fn targets_are_met_or_refused_with_the_reachable_range(
        hull in hull_family(),
        dcb in -0.12f64..0.12,
        dlcb in -0.02f64..0.02,
    ) {
        let before = LoadedHull::new(hull.clone(), perp(200.0), 6.0, 6.0, SEA).unwrap();
        let p = before.particulars();
        let target = FormTarget {
            cb: p.cb + dcb,
            lcb_from_ap_m: Some(p.lcb_from_ap_m + 200.0 * dlcb),
            parallel_middle_body_added_m: 0.0,
        };
        match lackenby_transform(&hull, perp(200.0), 6.0, &target) {
            Ok(t) => {
                prop_assert!((t.after.cb - target.cb).abs() < 1e-4, "{:?}", t.after);
                let lcb = target.lcb_from_ap_m.unwrap();
                prop_assert!((t.after.lcb_from_ap_m - lcb).abs() < 1e-4 * 200.0);
                let xs: Vec<f64> = t.hull.stations().iter().map(|s| s.x_m).collect();
                prop_assert!(xs.windows(2).all(|w| w[1] > w[0]));
                prop_assert!((xs[0] + 100.0).abs() < 1e-9 && (xs[xs.len() - 1] - 100.0).abs() < 1e-9);
            }
            Err(HullError::AgainstGeometry { name, value, allowed }) => {
                prop_assert!(name == "cb" || name == "lcb_from_ap_m", "{name}");
                let range: Vec<f64> = allowed
                    .trim_start_matches('[')
                    .split([',', ']'])
                    .take(2)
                    .map(|v| v.trim().parse().unwrap())
                    .collect();
                prop_assert!(value < range[0] || value > range[1], "{value} in {allowed}");
            }
            Err(e) => prop_assert!(false, "{e}"),
        }
    }
}

fn dtc_mesh() -> HullMesh {
    let bytes = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/dtc/DTC-scaled.stl.gz"
    ))
    .unwrap();
    HullMesh::from_stl_bytes(&bytes, &DtcParticulars::PUBLISHED.mesh_options()).unwrap()
}

/// The C11-class hull: the DTC transformed to the C11's Cb, then stretched. Checked against
/// the C11's published particulars and the physics it stands in for: a crest amidships lowers
/// GM and a trough raises it (p2 Fig 4), GZ stays close to linear to about 40° (p2 Fig 9),
/// and the displacement is the C11's (about 69.4 kt).
#[test]
fn the_c11_class_hull_meets_the_c11_and_behaves_like_a_container_ship() {
    let dtc = DtcParticulars::PUBLISHED;
    let c11 = C11Particulars::TABLE3;
    let mesh = dtc_mesh();
    let (ship, shift) = dtc.transformed_to(&mesh, &c11).unwrap();
    let p = ship.particulars();
    assert!((p.cb - c11.cb).abs() < 1e-4, "{p:?}");
    let dtc_p = dtc.loaded(mesh, 2.0).unwrap().particulars();
    assert!((p.lcb_from_ap_m / c11.lpp_m - dtc_p.lcb_from_ap_m / dtc.lpp_m).abs() < 1e-4);
    let displacement_t = p.displacement_kg / 1e3;
    let c11_t = c11.cb * c11.lpp_m * c11.beam_m * c11.draught_m * SEA / 1e3;
    assert!(
        (displacement_t - c11_t).abs() < 1e-3 * c11_t,
        "{displacement_t} t"
    );
    // Finer, so both halves shift their sections towards amidships.
    assert!(shift.aft.b < 0.0 && shift.fore.b < 0.0, "{shift:?}");
    let wave = |crest_x_m| RegularWave {
        length_m: c11.lpp_m,
        height_m: 6.0,
        crest_x_m,
    };
    let calm = ship.gm_m(None).unwrap();
    let crest = ship.gm_m(Some(&wave(0.5 * c11.lpp_m))).unwrap();
    let trough = ship.gm_m(Some(&wave(0.0))).unwrap();
    assert!(
        crest < calm - 0.5 && trough > calm + 0.5,
        "{crest} {calm} {trough}"
    );
    for deg in [10.0f64, 20.0, 30.0, 40.0] {
        let ratio = ship.gz_m(deg.to_radians(), None).unwrap() / (p.gm_m * deg.to_radians());
        assert!((ratio - 1.0).abs() < 0.2, "GZ/(GM φ) = {ratio} at {deg}°");
    }
}
