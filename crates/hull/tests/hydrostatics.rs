//! Closed forms (box barge, circular cylinder, box in a wave), symmetry, the stand-in hull.

use pararoll_hull::{
    C11Particulars, HullOffsets, LoadedHull, Perpendiculars, RegularWave, Station, c11_standin,
    fit_odd_polynomial,
};

fn perp(lpp_m: f64) -> Perpendiculars {
    Perpendiculars::new(0.0, lpp_m).unwrap()
}
use proptest::prelude::*;

fn box_barge(l: f64, b: f64, d: f64) -> HullOffsets {
    let stations = (0..=10)
        .map(|i| Station {
            x_m: l * f64::from(i) / 10.0,
            points: vec![(0.0, 0.5 * b), (d, 0.5 * b)],
        })
        .collect();
    HullOffsets::new(stations).unwrap()
}

fn cylinder(l: f64, r: f64, n: usize) -> HullOffsets {
    let stations = (0..=4)
        .map(|i| Station {
            x_m: l * f64::from(i) / 4.0,
            points: (0..=n)
                .map(|j| {
                    let theta = std::f64::consts::PI * j as f64 / n as f64;
                    (r * (1.0 - theta.cos()), r * theta.sin())
                })
                .collect(),
        })
        .collect();
    HullOffsets::new(stations).unwrap()
}

#[test]
fn box_barge_particulars_and_wall_sided_gz() {
    let (l, b, d, t, kg) = (100.0, 20.0, 10.0, 4.0, 6.0);
    let ship = LoadedHull::new(box_barge(l, b, d), perp(l), t, kg, 1025.0).unwrap();
    let p = ship.particulars();
    assert!((p.volume_m3 - l * b * t).abs() < 1e-8);
    assert!((p.kb_m - t / 2.0).abs() < 1e-12);
    let bm = b * b / (12.0 * t);
    assert!((p.bm_m - bm).abs() < 1e-10);
    assert!((p.gm_m - (t / 2.0 + bm - kg)).abs() < 1e-10);
    assert!((p.cb - 1.0).abs() < 1e-12);
    // Wall-sided formula while the deck edge stays dry and the bilge wet: tan φ < t/(b/2) → φ < 21.8°.
    for deg in [5.0f64, 10.0, 15.0, 21.0] {
        let phi = deg.to_radians();
        let expected = (p.gm_m + 0.5 * bm * phi.tan().powi(2)) * phi.sin();
        let gz = ship.gz_m(phi, None).unwrap();
        assert!((gz - expected).abs() < 1e-6, "{deg}°: {gz} vs {expected}");
    }
    // Symmetry and slope.
    let g5 = ship.gz_m(5f64.to_radians(), None).unwrap();
    assert!((ship.gz_m(-5f64.to_radians(), None).unwrap() + g5).abs() < 1e-9);
    let slope = ship.gz_m(1e-3, None).unwrap() / 1e-3;
    assert!((slope - p.gm_m).abs() < 1e-4);
}

#[test]
fn floating_cylinder_has_gz_km_minus_kg_times_sin() {
    let r = 5.0;
    let ship = LoadedHull::new(cylinder(50.0, r, 720), perp(50.0), 4.0, 3.0, 1025.0).unwrap();
    let km = ship.particulars().km_m;
    assert!((km - r).abs() < 1e-3, "KM {km}");
    for deg in [10.0f64, 40.0, 80.0, 120.0] {
        let phi = deg.to_radians();
        let gz = ship.gz_m(phi, None).unwrap();
        assert!((gz - (r - 3.0) * phi.sin()).abs() < 2e-3, "{deg}°: {gz}");
    }
}

#[test]
fn box_in_a_wave_of_its_length() {
    // λ = L: the wave adds no volume; KB rises by H²/(16 T), the waterplane is unchanged.
    let (l, b, d, t) = (100.0, 20.0, 12.0, 5.0);
    let ship = LoadedHull::new(box_barge(l, b, d), perp(l), t, 6.0, 1025.0).unwrap();
    let calm = ship.gm_m(None).unwrap();
    let h = 3.0;
    let wave = RegularWave {
        length_m: l,
        height_m: h,
        crest_x_m: 50.0,
    };
    let gm = ship.gm_m(Some(&wave)).unwrap();
    // Trapezoidal integration over 10 stations of cos²: exact for this sampling of one period.
    assert!(
        (gm - calm - h * h / (16.0 * t)).abs() < 2e-3,
        "ΔGM {}",
        gm - calm
    );
}

#[test]
fn standin_meets_the_c11_particulars() {
    let p = C11Particulars::TABLE3;
    let ship = c11_standin(&p).unwrap();
    let q = ship.particulars();
    assert!((q.cb / p.cb - 1.0).abs() < 0.01, "Cb {}", q.cb);
    let displacement = 1025.0 * p.cb * p.lpp_m * p.beam_m * p.draught_m;
    assert!((q.displacement_kg / displacement - 1.0).abs() < 0.01);
    assert!((q.gm_m / p.gm_m - 1.0).abs() < 0.01, "GM {}", q.gm_m);
    assert!((q.beam_m - p.beam_m).abs() < 1e-9);
    // Its GZ can be fitted by an odd 9th-order polynomial.
    let heels: Vec<f64> = (0..=40)
        .map(|i| (2.0 * f64::from(i)).to_radians())
        .collect();
    let gz = ship.gz_curve(&heels, None).unwrap();
    let ratio: Vec<f64> = gz.iter().map(|g| g / q.gm_m).collect();
    let fit = fit_odd_polynomial(&heels, &ratio, 5).unwrap();
    assert!(fit.rms_residual < 0.05, "{fit:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Displacement and centroid do not depend on the order stations are given in, and GZ is
    /// continuous in heel.
    #[test]
    fn random_hulls(seed in 0u64..10_000, widths in proptest::collection::vec(2.0f64..10.0, 5), rev in proptest::bool::ANY) {
        let mut stations: Vec<Station> = widths.iter().enumerate().map(|(i, &w)| Station {
            x_m: 10.0 * i as f64,
            points: vec![(0.0, 0.3 * w), (3.0, 0.9 * w), (6.0, w), (9.0, w * (1.0 + (seed % 7) as f64 * 0.02))],
        }).collect();
        let a = LoadedHull::new(HullOffsets::new(stations.clone()).unwrap(), perp(40.0), 4.0, 3.0, 1025.0).unwrap();
        if rev { stations.reverse(); } else { stations.rotate_left(2); }
        let b = LoadedHull::new(HullOffsets::new(stations).unwrap(), perp(40.0), 4.0, 3.0, 1025.0).unwrap();
        let (pa, pb) = (a.particulars(), b.particulars());
        prop_assert!((pa.volume_m3 - pb.volume_m3).abs() < 1e-9 * pa.volume_m3);
        prop_assert!((pa.lcb_m - pb.lcb_m).abs() < 1e-9 * 40.0);
        prop_assert!((pa.kb_m - pb.kb_m).abs() < 1e-12);
        let heels: Vec<f64> = (0..=60).map(|i| f64::from(i).to_radians()).collect();
        let gz = a.gz_curve(&heels, None).unwrap();
        for w in gz.windows(2) {
            prop_assert!((w[1] - w[0]).abs() < 0.05 * (1.0 + pa.gm_m.abs()), "jump {} -> {}", w[0], w[1]);
        }
    }
}

#[test]
fn invalid_offsets_name_the_station() {
    let good = |x: f64| Station {
        x_m: x,
        points: vec![(0.0, 1.0), (2.0, 1.0)],
    };
    assert!(HullOffsets::new(vec![good(0.0), good(1.0)]).is_err());
    let bad = Station {
        x_m: 5.0,
        points: vec![(0.0, -1.0), (2.0, 1.0)],
    };
    let err = HullOffsets::new(vec![good(0.0), bad, good(10.0)]).unwrap_err();
    assert!(err.to_string().contains("station 1"), "{err}");
    let flat = Station {
        x_m: 5.0,
        points: vec![(1.0, 1.0), (1.0, 1.0)],
    };
    assert!(HullOffsets::new(vec![good(0.0), flat, good(10.0)]).is_err());
    assert!(HullOffsets::new(vec![good(0.0), good(0.0), good(10.0)]).is_err());
    assert!(
        HullOffsets::from_csv("x_m,z_m,half_breadth_m\n0,0,1\n0,x,1\n")
            .unwrap_err()
            .to_string()
            .contains("line 3")
    );
}

#[test]
fn csv_comments_before_the_header_are_ignored_and_the_header_is_required() {
    let body = "0,0,1\n0,2,1\n5,0,1\n5,2,1\n10,0,1\n10,2,1\n";
    let with = format!("# sliced from a mesh\n\n# second comment\nx_m,z_m,half_breadth_m\n{body}");
    let hull = HullOffsets::from_csv(&with).unwrap();
    assert_eq!(hull.stations().len(), 3);
    // Round trip through the commented writer.
    let again = HullOffsets::from_csv(&hull.to_csv_with_comments(&["provenance"])).unwrap();
    assert_eq!(again, hull);
    // Without a header the first row would be lost: an error naming line 1.
    let err = HullOffsets::from_csv(body).unwrap_err().to_string();
    assert!(err.contains("line 1") && err.contains("header"), "{err}");
}
