//! Fuzzers of every config and data reader of the command line (issue #17): the shipped
//! examples mutated at random (numbers swapped for hostile ones, lines dropped or doubled,
//! text spliced in, files cut short), and every reader must answer with a value or an error,
//! never a panic. Cases per target: $PARAROLL_FUZZ_CASES (default 256, as in CI; the closing
//! notes quote runs of 1e5).

use pararoll_hull::{HullMesh, HullOffsets, MeshOptions};
use proptest::prelude::*;

/// Numbers and tokens that have broken readers before.
const HOSTILE: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "-1",
    "0",
    "0.0",
    "-0.0",
    "1e308",
    "-1e308",
    "1e-308",
    "5e-324",
    "4294967296",
    "18446744073709551616",
    "1e9",
    "2",
    "\"x\"",
    "[]",
    "true",
    "{}",
    "1,2",
];

fn cases() -> u32 {
    std::env::var("PARAROLL_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256)
}

/// One edit: what, where (an index taken modulo the size), and with which hostile token.
fn mutation() -> impl Strategy<Value = (u8, usize, usize)> {
    (0u8..5, any::<usize>(), 0..HOSTILE.len())
}

/// Applies `edits` to `text`: 0 swaps a number, 1 drops a line, 2 doubles one, 3 splices a
/// token in, 4 cuts the text short.
fn mutate(text: &str, edits: &[(u8, usize, usize)]) -> String {
    let mut s = text.to_owned();
    for &(kind, at, token) in edits {
        let token = HOSTILE[token];
        match kind {
            0 => {
                let numbers: Vec<(usize, usize)> = number_spans(&s);
                if let Some(&(a, b)) = numbers.get(at % numbers.len().max(1)) {
                    s.replace_range(a..b, token);
                }
            }
            1 | 2 => {
                let mut lines: Vec<String> = s.lines().map(str::to_owned).collect();
                if !lines.is_empty() {
                    let i = at % lines.len();
                    if kind == 1 {
                        lines.remove(i);
                    } else {
                        let copy = lines[i].clone();
                        lines.insert(i, copy);
                    }
                }
                s = lines.join("\n");
            }
            3 => {
                let at = boundary(&s, at % (s.len() + 1));
                s.insert_str(at, token);
            }
            _ => {
                let at = boundary(&s, at % (s.len() + 1));
                s.truncate(at);
            }
        }
    }
    s
}

fn boundary(s: &str, mut at: usize) -> usize {
    while !s.is_char_boundary(at) {
        at -= 1;
    }
    at
}

/// Byte spans of the numbers in `s` (digits with sign, point and exponent).
fn number_spans(s: &str) -> Vec<(usize, usize)> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() {
            let start = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'.' || b[i] == b'-') {
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

fn example(name: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name);
    std::fs::read_to_string(path).unwrap()
}

/// A 10 m box as offsets, small enough to mutate many times.
const BOX_OFFSETS: &str = "x_m,z_m,half_breadth_m\n0,0,5\n0,6,5\n5,0,5\n5,6,5\n10,0,5\n10,6,5\n";

/// A closed box of 12 facets as binary STL.
fn box_stl() -> Vec<u8> {
    let v = |x: f32, y: f32, z: f32| [x, y, z];
    let c = [
        v(0., -1., 0.),
        v(10., -1., 0.),
        v(10., 1., 0.),
        v(0., 1., 0.),
        v(0., -1., 2.),
        v(10., -1., 2.),
        v(10., 1., 2.),
        v(0., 1., 2.),
    ];
    let faces = [
        [0, 2, 1],
        [0, 3, 2],
        [4, 5, 6],
        [4, 6, 7],
        [0, 1, 5],
        [0, 5, 4],
        [1, 2, 6],
        [1, 6, 5],
        [2, 3, 7],
        [2, 7, 6],
        [3, 0, 4],
        [3, 4, 7],
    ];
    let mut bytes = vec![0u8; 80];
    bytes.extend((faces.len() as u32).to_le_bytes());
    for f in faces {
        bytes.extend([0u8; 12]);
        for i in f {
            for x in c[i] {
                bytes.extend(x.to_le_bytes());
            }
        }
        bytes.extend([0u8; 2]);
    }
    bytes
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn assessment_files(edits in proptest::collection::vec(mutation(), 0..6), which in 0usize..2) {
        let base = ["assess_scatter_polynomials.toml", "assess_c11_class.toml"][which];
        let text = mutate(&example(base), &edits);
        if let Ok(spec) = pararoll_assess::Assessment::from_toml_str(&text)
            && spec.ship().mesh().is_none()
            && spec.ship().offsets().is_none()
        {
            let _ = spec.ship().roll_ship(&pararoll_assess::ResolvedInputs::none());
        }
    }

    #[test]
    fn moments_files(edits in proptest::collection::vec(mutation(), 0..6), which in 0usize..2) {
        let base = ["moments_roll_filter.toml", "moments_duffing.toml"][which];
        let _ = crate::moments_command::parse_config(&mutate(&example(base), &edits));
    }

    #[test]
    fn simulation_files(edits in proptest::collection::vec(mutation(), 0..6), which in 0usize..2) {
        let base = ["simulate_roll_filter.toml", "simulate_pendulum.toml"][which];
        let _ = pararoll_assess::SimulationSpec::from_toml_str(&mutate(&example(base), &edits));
    }

    #[test]
    fn numeric_csv_tables(edits in proptest::collection::vec(mutation(), 0..6), columns in 1usize..4) {
        let text = mutate("t_s,eta_m,extra\n0,1.5,2\n0.5,-2,3\n1,0.25,1e-3\n", &edits);
        let _ = crate::numeric_csv::parse(&text, columns, "t_s,eta_m");
    }

    #[test]
    fn offsets_csv(edits in proptest::collection::vec(mutation(), 0..6)) {
        if let Ok(hull) = HullOffsets::from_csv(&mutate(BOX_OFFSETS, &edits)) {
            let perp = pararoll_hull::Perpendiculars::new(0.0, 10.0).unwrap();
            let _ = pararoll_hull::LoadedHull::new(hull, perp, 2.0, 3.0, pararoll_numeric::SEA_WATER_DENSITY_KG_M3);
        }
    }

    #[test]
    fn stl_meshes(flips in proptest::collection::vec((any::<usize>(), any::<u8>()), 0..8), cut in any::<usize>()) {
        let mut bytes = box_stl();
        for (at, value) in flips {
            let i = at % bytes.len();
            bytes[i] = value;
        }
        bytes.truncate(84 + cut % (bytes.len() - 83));
        let _ = HullMesh::from_stl_bytes(&bytes, &MeshOptions::default());
    }
}
