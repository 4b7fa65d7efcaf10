//! The mesh route: closed forms on a triangulated box, agreement with the section route, every
//! malformed mesh's typed error, STL reading (ASCII, binary, gzip), and invariance under a
//! rigid shift.

use std::io::Write;

use pararoll_hull::{
    Axis, HullError, HullMesh, HullOffsets, LoadedHull, MeshError, MeshOptions, Perpendiculars,
    RegularWave, Station,
};
use proptest::prelude::*;

type Tri = [[f64; 3]; 3];

/// A quad a–b–c–d (counter-clockwise seen from outside) split into n × m × 2 triangles.
fn quad(out: &mut Vec<Tri>, a: [f64; 3], b: [f64; 3], d: [f64; 3], n: usize, m: usize) {
    let at = |i: usize, j: usize| -> [f64; 3] {
        let (u, v) = (i as f64 / n as f64, j as f64 / m as f64);
        std::array::from_fn(|k| a[k] + u * (b[k] - a[k]) + v * (d[k] - a[k]))
    };
    for i in 0..n {
        for j in 0..m {
            let (p, q, r, s) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            out.push([p, q, r]);
            out.push([p, r, s]);
        }
    }
}

/// A closed box [0, l] × [−b/2, b/2] × [0, d], outward, with n cells along x.
fn box_triangles(l: f64, b: f64, d: f64, n: usize) -> Vec<Tri> {
    let (y0, y1) = (-0.5 * b, 0.5 * b);
    let mut t = Vec::new();
    let k = 6;
    // bottom (normal −z), top (+z), sides (±y), ends (±x); each quad a, b, d with (b−a)×(d−a) outward.
    quad(&mut t, [0.0, y0, 0.0], [0.0, y1, 0.0], [l, y0, 0.0], k, n);
    quad(&mut t, [0.0, y0, d], [l, y0, d], [0.0, y1, d], n, k);
    quad(&mut t, [0.0, y0, 0.0], [l, y0, 0.0], [0.0, y0, d], n, k);
    quad(&mut t, [0.0, y1, 0.0], [0.0, y1, d], [l, y1, 0.0], k, n);
    quad(&mut t, [0.0, y0, 0.0], [0.0, y0, d], [0.0, y1, 0.0], k, k);
    quad(&mut t, [l, y0, 0.0], [l, y1, 0.0], [l, y0, d], k, k);
    t
}

fn ascii_stl(tris: &[Tri]) -> Vec<u8> {
    let mut s = String::from("solid test\n");
    for t in tris {
        s.push_str(" facet normal 0 0 0\n  outer loop\n");
        for v in t {
            s.push_str(&format!("   vertex {} {} {}\n", v[0], v[1], v[2]));
        }
        s.push_str("  endloop\n endfacet\n");
    }
    s.push_str("endsolid test\n");
    s.into_bytes()
}

fn binary_stl(tris: &[Tri]) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&(tris.len() as u32).to_le_bytes());
    for t in tris {
        for _ in 0..3 {
            b.extend_from_slice(&0f32.to_le_bytes());
        }
        for v in t {
            for c in v {
                b.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        b.extend_from_slice(&0u16.to_le_bytes());
    }
    b
}

fn mesh_error(r: Result<HullMesh, HullError>) -> MeshError {
    match r {
        Err(HullError::Mesh(e)) => e,
        other => panic!("expected a mesh error, got {other:?}"),
    }
}

#[test]
fn box_mesh_matches_the_closed_forms() {
    let (l, b, d, t, kg) = (100.0, 20.0, 10.0, 4.0, 6.0);
    let mesh =
        HullMesh::from_triangles(&box_triangles(l, b, d, 40), &MeshOptions::default()).unwrap();
    assert!((mesh.enclosed_volume_m3() - l * b * d).abs() < 1e-6);
    let ship = LoadedHull::new(mesh, Perpendiculars::new(0.0, l).unwrap(), t, kg, 1025.0).unwrap();
    let p = ship.particulars();
    let bm = b * b / (12.0 * t);
    assert!((p.volume_m3 - l * b * t).abs() < 1e-6, "{p:?}");
    assert!((p.kb_m - t / 2.0).abs() < 1e-10);
    assert!((p.bm_m - bm).abs() < 1e-10);
    assert!((p.cb - 1.0).abs() < 1e-12 && (p.beam_m - b).abs() < 1e-12);
    assert!((p.waterplane_area_m2 - l * b).abs() < 1e-8);
    for deg in [5.0f64, 10.0, 15.0, 21.0] {
        let phi = deg.to_radians();
        let expected = (p.gm_m + 0.5 * bm * phi.tan().powi(2)) * phi.sin();
        let gz = ship.gz_m(phi, None).unwrap();
        assert!((gz - expected).abs() < 1e-9, "{deg}°: {gz} vs {expected}");
    }
    // λ = L: KB rises by H²/(16 T); on 40 cells the facet-linear surface is within 1e-3 m.
    let calm = ship.gm_m(None).unwrap();
    let wave = RegularWave {
        length_m: l,
        height_m: 3.0,
        crest_x_m: 50.0,
    };
    let dgm = ship.gm_m(Some(&wave)).unwrap() - calm;
    assert!((dgm - 9.0 / 64.0).abs() < 1e-3, "ΔGM {dgm}");
}

#[test]
fn mesh_and_sections_agree_on_a_prismatic_hull() {
    // The box as offsets and as a mesh: every quantity to round-off, heeled past the deck edge.
    let (l, b, d) = (60.0, 12.0, 8.0);
    let mesh =
        HullMesh::from_triangles(&box_triangles(l, b, d, 12), &MeshOptions::default()).unwrap();
    let sections = mesh.to_offsets(13, 9).unwrap();
    let reference = HullOffsets::new(
        (0..=12)
            .map(|i| Station {
                x_m: l * f64::from(i) / 12.0,
                points: vec![(0.0, 0.5 * b), (d, 0.5 * b)],
            })
            .collect(),
    )
    .unwrap();
    // Slicing found the box's sections (up to the 1e-6 L inset of the end stations).
    for (s, r) in sections.stations().iter().zip(reference.stations()) {
        let hb = s.points.iter().map(|p| p.1).fold(0.0, f64::max);
        assert!((hb - 0.5 * b).abs() < 1e-9 && (s.x_m - r.x_m).abs() < 1e-4);
    }
    let perp = Perpendiculars::new(0.0, l).unwrap();
    let a = LoadedHull::new(mesh, perp, 3.0, 4.0, 1025.0).unwrap();
    let s = LoadedHull::new(reference, perp, 3.0, 4.0, 1025.0).unwrap();
    for deg in [0.0f64, 10.0, 30.0, 50.0, 70.0] {
        let (ga, gs) = (
            a.gz_m(deg.to_radians(), None).unwrap(),
            s.gz_m(deg.to_radians(), None).unwrap(),
        );
        assert!((ga - gs).abs() < 1e-7, "{deg}°: mesh {ga}, sections {gs}");
    }
}

#[test]
fn stl_ascii_binary_and_gzip_read_the_same_mesh() {
    let tris = box_triangles(10.0, 4.0, 3.0, 4);
    let opts = MeshOptions::default();
    let a = HullMesh::from_stl_bytes(&ascii_stl(&tris), &opts).unwrap();
    let b = HullMesh::from_stl_bytes(&binary_stl(&tris), &opts).unwrap();
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    gz.write_all(&binary_stl(&tris)).unwrap();
    let c = HullMesh::from_stl_bytes(&gz.finish().unwrap(), &opts).unwrap();
    assert_eq!(a.facet_count(), tris.len());
    assert_eq!(a, b);
    assert_eq!(b, c);
}

#[test]
fn options_reorder_scale_and_shift_the_axes() {
    // The box written rotated, (file x, y, z) = (hull z, hull x, hull y), read back.
    let tris: Vec<Tri> = box_triangles(10.0, 4.0, 3.0, 4)
        .into_iter()
        .map(|t| t.map(|v| [v[2], v[0], v[1]]))
        .collect();
    let opts = MeshOptions {
        axes: [Axis::Y, Axis::Z, Axis::X],
        scale: [2.0, 1.0, 1.0],
        origin_m: [1.0, 0.0, 0.0],
    };
    let m = HullMesh::from_triangles(&tris, &opts).unwrap();
    let (lo, hi) = m.bounding_box_m();
    assert_eq!(lo, [-1.0, -2.0, 0.0]);
    assert_eq!(hi, [19.0, 2.0, 3.0]);
    assert!((m.enclosed_volume_m3() - 240.0).abs() < 1e-9);
    // A mirrored file (y reversed, winding reversed so it is outward in its own axes) read
    // with `-y` gives back the original mesh.
    let original = box_triangles(10.0, 4.0, 3.0, 4);
    let mirrored: Vec<Tri> = original
        .iter()
        .map(|t| [t[0], t[2], t[1]].map(|v| [v[0], -v[1], v[2]]))
        .collect();
    let back = HullMesh::from_triangles(
        &mirrored,
        &MeshOptions {
            axes: [Axis::X, Axis::NegY, Axis::Z],
            ..MeshOptions::default()
        },
    )
    .unwrap();
    assert!((back.enclosed_volume_m3() - 120.0).abs() < 1e-9);
    assert_eq!(back.bounding_box_m(), ([0.0, -2.0, 0.0], [10.0, 2.0, 3.0]));
    let bad = MeshOptions {
        axes: [Axis::X, Axis::NegX, Axis::Z],
        ..MeshOptions::default()
    };
    assert!(matches!(
        mesh_error(HullMesh::from_triangles(&tris, &bad)),
        MeshError::AxisOrder(_)
    ));
}

#[test]
fn every_malformed_mesh_gets_its_typed_error() {
    let good = box_triangles(10.0, 4.0, 3.0, 4);
    let opts = MeshOptions::default();
    // Open: one facet missing.
    let mut open = good.clone();
    open.remove(7);
    assert!(matches!(
        mesh_error(HullMesh::from_triangles(&open, &opts)),
        MeshError::OpenSurface { count: 1, .. }
    ));
    // One facet wound the wrong way.
    let mut flipped = good.clone();
    flipped[5].swap(1, 2);
    match mesh_error(HullMesh::from_triangles(&flipped, &opts)) {
        MeshError::InconsistentOrientation { facet, neighbour } => {
            assert!(facet == 5 || neighbour == 5, "{facet} {neighbour}")
        }
        e => panic!("{e:?}"),
    }
    // All wound inward.
    let inward: Vec<Tri> = good.iter().map(|t| [t[0], t[2], t[1]]).collect();
    assert!(matches!(
        mesh_error(HullMesh::from_triangles(&inward, &opts)),
        MeshError::InwardOrientation { .. }
    ));
    // NaN and infinity name the facet.
    let mut nan = good.clone();
    nan[3][1][2] = f64::NAN;
    assert_eq!(
        mesh_error(HullMesh::from_triangles(&nan, &opts)),
        MeshError::NonFiniteVertex { facet: 3 }
    );
    let mut inf = good.clone();
    inf[9][0][0] = f64::INFINITY;
    assert_eq!(
        mesh_error(HullMesh::from_triangles(&inf, &opts)),
        MeshError::NonFiniteVertex { facet: 9 }
    );
    // A facet with a repeated vertex.
    let mut degenerate = good.clone();
    degenerate.push([good[0][0], good[0][0], good[0][1]]);
    assert!(matches!(
        mesh_error(HullMesh::from_triangles(&degenerate, &opts)),
        MeshError::DegenerateFacet { facet, .. } if facet == good.len()
    ));
    // Empty input, empty file, truncated ASCII, truncated binary, not STL.
    assert_eq!(
        mesh_error(HullMesh::from_triangles(&[], &opts)),
        MeshError::Empty
    );
    assert_eq!(
        mesh_error(HullMesh::from_stl_bytes(b"", &opts)),
        MeshError::Empty
    );
    let ascii = ascii_stl(&good);
    assert!(matches!(
        mesh_error(HullMesh::from_stl_bytes(&ascii[..ascii.len() / 2], &opts)),
        MeshError::Read { .. }
    ));
    let binary = binary_stl(&good);
    assert_eq!(
        mesh_error(HullMesh::from_stl_bytes(
            &binary[..binary.len() - 30],
            &opts
        )),
        MeshError::FacetCount {
            header_facets: good.len() as u32,
            data_facets: good.len() as u64 - 1,
            extra_bytes: 20
        }
    );
    assert!(matches!(
        mesh_error(HullMesh::from_stl_bytes(&[0x1f, 0x8b, 1, 2, 3], &opts)),
        MeshError::Read { .. }
    ));
    // A scale that is not positive is a range error naming it.
    let err = HullMesh::from_triangles(&good, &MeshOptions::uniform_scale(0.0)).unwrap_err();
    assert!(err.to_string().contains("scale[0]"), "{err}");
}

/// A closed hull lofted through rings of section points: station i at x_i with starboard
/// half-breadths (z, y) from keel to deck, mirrored to port; quads between rings, fans at the
/// ends; wound outward.
fn lofted(stations: &[(f64, Vec<(f64, f64)>)]) -> Vec<Tri> {
    let ring = |x: f64, pts: &[(f64, f64)]| -> Vec<[f64; 3]> {
        let mut r: Vec<[f64; 3]> = pts.iter().map(|&(z, y)| [x, y, z]).collect();
        r.extend(pts.iter().rev().map(|&(z, y)| [x, -y, z]));
        r
    };
    let rings: Vec<Vec<[f64; 3]>> = stations.iter().map(|(x, p)| ring(*x, p)).collect();
    let n = rings[0].len();
    let mut t = Vec::new();
    for w in rings.windows(2) {
        for k in 0..n {
            let (a, b, c, d) = (w[0][k], w[0][(k + 1) % n], w[1][(k + 1) % n], w[1][k]);
            t.push([a, b, c]);
            t.push([a, c, d]);
        }
    }
    for (r, aft) in [(&rings[0], true), (&rings[rings.len() - 1], false)] {
        let c: [f64; 3] = std::array::from_fn(|k| r.iter().map(|p| p[k]).sum::<f64>() / n as f64);
        for k in 0..n {
            let (a, b) = (r[k], r[(k + 1) % n]);
            t.push(if aft { [c, b, a] } else { [c, a, b] });
        }
    }
    let vol: f64 = t
        .iter()
        .map(|[a, b, c]| {
            a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0])
        })
        .sum();
    if vol < 0.0 {
        t.iter_mut().for_each(|tri| tri.swap(1, 2));
    }
    t
}

/// A 40 m hull with a fine bow and a flared, raked stern, for shift tests.
fn hull_triangles(bow: f64) -> Vec<Tri> {
    let stations: Vec<(f64, Vec<(f64, f64)>)> = (0..=20)
        .map(|i| {
            let u = f64::from(i) / 20.0;
            let x = 40.0 * u;
            let w = 5.0 * (1.0 - u.powf(bow / 4.0)).max(0.05).sqrt();
            let pts = (0..=8)
                .map(|j| {
                    let z = 7.0 * f64::from(j) / 8.0;
                    (z, w * (0.4 + 0.6 * (z / 7.0).powf(0.3)) * (1.0 + 0.02 * z))
                })
                .collect();
            (x, pts)
        })
        .collect();
    lofted(&stations)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// A rigid shift of the mesh along x and z (given as an origin, with the perpendiculars,
    /// draught and KG moved with it) leaves GZ unchanged, calm and in a wave. The keel may sit
    /// at most 0.05 T below the baseline, and a keel high above it makes Cb (with T from the
    /// baseline) too small: dz stays within what `LoadedHull::new` accepts.
    #[test]
    fn rigid_shift_leaves_gz_unchanged(
        dx in -500.0f64..500.0,
        dz in -0.14f64..1.0,
        heel_deg in 1.0f64..60.0,
        bow in 2.0f64..12.0,
    ) {
        let tris = hull_triangles(bow);
        let a = HullMesh::from_triangles(&tris, &MeshOptions::default()).unwrap();
        let shifted = HullMesh::from_triangles(&tris, &MeshOptions {
            origin_m: [-dx, 0.0, -dz],
            ..MeshOptions::default()
        }).unwrap();
        let sa = LoadedHull::new(a, Perpendiculars::new(0.0, 40.0).unwrap(), 3.0, 4.0, 1025.0).unwrap();
        let sb = LoadedHull::new(shifted, Perpendiculars::new(dx, 40.0).unwrap(), 3.0 + dz, 4.0 + dz, 1025.0);
        let sb = sb.unwrap();
        let phi = heel_deg.to_radians();
        let (ga, gb) = (sa.gz_m(phi, None).unwrap(), sb.gz_m(phi, None).unwrap());
        prop_assert!((ga - gb).abs() < 1e-8, "calm: {ga} vs {gb}");
        let wave = |x0: f64| RegularWave { length_m: 40.0, height_m: 2.0, crest_x_m: x0 + 20.0 };
        let (wa, wb) = (sa.gz_m(phi, Some(&wave(0.0))).unwrap(), sb.gz_m(phi, Some(&wave(dx))).unwrap());
        prop_assert!((wa - wb).abs() < 1e-7, "wave: {wa} vs {wb}");
    }
}

#[test]
fn heave_froude_krylov_of_a_box_is_the_closed_form() {
    let (l, b, d, t) = (100.0, 20.0, 10.0, 4.0);
    let mesh =
        HullMesh::from_triangles(&box_triangles(l, b, d, 200), &MeshOptions::default()).unwrap();
    let ks = [0.0, 0.01, 0.05, std::f64::consts::TAU / l, 0.1];
    let f = mesh.heave_froude_krylov_n_per_m(t, &ks, 1025.0).unwrap();
    for (k, got) in ks.iter().zip(&f) {
        let x = 0.5 * k * l;
        let sinc = if x == 0.0 { 1.0 } else { x.sin() / x };
        let want = 1025.0 * 9.81 * l * b * (-k * t).exp() * sinc.abs();
        // Midpoint quadrature of e^{ikx} on 200 cells: relative error ~ (k h)²/24.
        assert!(
            (got - want).abs() <= 1e-4 * 1025.0 * 9.81 * l * b,
            "k {k}: {got} vs {want}"
        );
    }
    assert!(
        mesh.heave_froude_krylov_n_per_m(t, &[-1.0], 1025.0)
            .is_err()
    );
}

#[test]
fn mesh_sums_are_bit_identical_for_any_thread_count() {
    // More facets than one parallel chunk, so the chunked sum is exercised.
    let tris = box_triangles(100.0, 20.0, 10.0, 800);
    let mesh = HullMesh::from_triangles(&tris, &MeshOptions::default()).unwrap();
    assert!(mesh.facet_count() > 20_000);
    let ship = LoadedHull::new(
        mesh,
        Perpendiculars::new(0.0, 100.0).unwrap(),
        4.0,
        6.0,
        1025.0,
    )
    .unwrap();
    let wave = RegularWave {
        length_m: 100.0,
        height_m: 3.0,
        crest_x_m: 20.0,
    };
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| ship.gz_m(0.3, Some(&wave)).unwrap())
    };
    assert_eq!(run(1).to_bits(), run(2).to_bits());
    assert_eq!(run(1).to_bits(), run(3).to_bits());
}
