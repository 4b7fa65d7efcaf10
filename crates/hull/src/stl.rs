//! The STL reader: ASCII (every `solid … endsolid` block of a file, in order) or binary (the
//! header's facet count checked against the bytes that follow it). Coordinates are read as
//! `f32`, as STL stores them, and widened to `f64`.

use crate::error::MeshError;

/// A triangle in file coordinates.
pub(crate) type Triangle = [[f64; 3]; 3];

/// Bytes of a binary STL before its first facet: an 80-byte header and a `u32` facet count.
const BINARY_HEADER_BYTES: usize = 84;

/// Bytes of one binary facet: normal and three vertices (12 `f32`) and a `u16` attribute.
const BINARY_FACET_BYTES: usize = 50;

/// The triangles of an (uncompressed) STL file, ASCII or binary.
///
/// A file is read as ASCII when it starts with the keyword `solid` and holds only ASCII text;
/// anything else is read as binary (some binary writers also begin their header with `solid`).
///
/// # Errors
/// [`MeshError::Read`] for malformed ASCII (naming the line) or a binary file shorter than its
/// header; [`MeshError::FacetCount`] for a binary file whose header count disagrees with the
/// number of facets its bytes hold.
pub(crate) fn read_stl(raw: &[u8]) -> Result<Vec<Triangle>, MeshError> {
    if looks_ascii(raw) {
        // `looks_ascii` admitted only ASCII bytes, so this cannot fail.
        let text = std::str::from_utf8(raw).map_err(|e| MeshError::Read {
            facets_read: 0,
            reason: e.to_string(),
        })?;
        read_ascii(text)
    } else {
        read_binary(raw)
    }
}

fn looks_ascii(raw: &[u8]) -> bool {
    let start = raw.trim_ascii_start();
    let keyword =
        start.starts_with(b"solid") && start.get(5).is_none_or(|b| b.is_ascii_whitespace());
    keyword
        && raw
            .iter()
            .all(|&b| b.is_ascii_graphic() || b.is_ascii_whitespace())
}

fn read_binary(raw: &[u8]) -> Result<Vec<Triangle>, MeshError> {
    if raw.len() < BINARY_HEADER_BYTES {
        return Err(MeshError::Read {
            facets_read: 0,
            reason: format!(
                "binary STL of {} bytes: shorter than its {BINARY_HEADER_BYTES}-byte header",
                raw.len()
            ),
        });
    }
    let header_facets = u32::from_le_bytes([raw[80], raw[81], raw[82], raw[83]]);
    let data = &raw[BINARY_HEADER_BYTES..];
    let (held, extra) = (
        data.len() / BINARY_FACET_BYTES,
        data.len() % BINARY_FACET_BYTES,
    );
    if held as u64 != u64::from(header_facets) || extra != 0 {
        return Err(MeshError::FacetCount {
            header_facets,
            data_facets: held as u64,
            extra_bytes: extra as u64,
        });
    }
    let f =
        |b: &[u8], k: usize| f64::from(f32::from_le_bytes([b[k], b[k + 1], b[k + 2], b[k + 3]]));
    Ok(data
        .chunks_exact(BINARY_FACET_BYTES)
        .map(|b| std::array::from_fn(|v| std::array::from_fn(|c| f(b, 12 + 12 * v + 4 * c))))
        .collect())
}

/// Where the ASCII parser is in the `solid`/`facet` grammar.
#[derive(Debug, Clone, Copy, PartialEq)]
enum State {
    /// Before a `solid` line (at the start, or after an `endsolid`).
    BetweenSolids,
    /// Inside a solid, expecting `facet` or `endsolid`.
    InSolid,
    /// After `facet normal …`, expecting `outer loop`.
    FacetOpened,
    /// Inside `outer loop`, with this many vertices read.
    Loop(usize),
    /// After the third vertex, expecting `endloop`.
    LoopFull,
    /// After `endloop`, expecting `endfacet`.
    LoopClosed,
}

fn read_ascii(text: &str) -> Result<Vec<Triangle>, MeshError> {
    let mut triangles: Vec<Triangle> = Vec::new();
    let mut current: Triangle = [[0.0; 3]; 3];
    let mut state = State::BetweenSolids;
    for (i, line) in text.lines().enumerate() {
        let tokens: Vec<&str> = line.split_ascii_whitespace().collect();
        let Some(&first) = tokens.first() else {
            continue;
        };
        let fail = |what: &str| MeshError::Read {
            facets_read: triangles.len(),
            reason: format!("ASCII STL line {}: {what}, got `{}`", i + 1, line.trim()),
        };
        state = match (state, first) {
            (State::BetweenSolids, "solid") => State::InSolid,
            (State::BetweenSolids, _) => {
                return Err(fail("expected `solid` or the end of the file"));
            }
            (State::InSolid, "endsolid") => State::BetweenSolids,
            (State::InSolid, "facet") if tokens.get(1) == Some(&"normal") && tokens.len() == 5 => {
                State::FacetOpened
            }
            (State::InSolid, _) => {
                return Err(fail("expected `facet normal nx ny nz` or `endsolid`"));
            }
            (State::FacetOpened, "outer") if tokens[1..] == ["loop"] => State::Loop(0),
            (State::FacetOpened, _) => return Err(fail("expected `outer loop`")),
            (State::Loop(k), "vertex") if tokens.len() == 4 => {
                for c in 0..3 {
                    let value: f32 = tokens[1 + c]
                        .parse()
                        .map_err(|_| fail("expected `vertex x y z` with three numbers"))?;
                    current[k][c] = f64::from(value);
                }
                if k == 2 {
                    State::LoopFull
                } else {
                    State::Loop(k + 1)
                }
            }
            (State::Loop(_), _) => return Err(fail("expected `vertex x y z`")),
            (State::LoopFull, "endloop") if tokens.len() == 1 => State::LoopClosed,
            (State::LoopFull, _) => return Err(fail("expected `endloop` after three vertices")),
            (State::LoopClosed, "endfacet") if tokens.len() == 1 => {
                triangles.push(current);
                State::InSolid
            }
            (State::LoopClosed, _) => return Err(fail("expected `endfacet`")),
        };
    }
    if state != State::BetweenSolids {
        return Err(MeshError::Read {
            facets_read: triangles.len(),
            reason: "ASCII STL ends inside a solid (no `endsolid`): truncated?".into(),
        });
    }
    Ok(triangles)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn facet(out: &mut String, v: [[f64; 3]; 3]) {
        out.push_str("facet normal 0 0 0\nouter loop\n");
        for p in v {
            out.push_str(&format!("vertex {} {} {}\n", p[0], p[1], p[2]));
        }
        out.push_str("endloop\nendfacet\n");
    }

    #[test]
    fn every_ascii_solid_is_read_in_order() {
        let mut s = String::from("solid a\n");
        facet(&mut s, [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        s.push_str("endsolid a\n\nsolid\n");
        facet(&mut s, [[5.0, 0.0, 0.0], [6.0, 0.0, 0.0], [5.0, 1.0, 0.0]]);
        facet(&mut s, [[7.0, 0.0, 0.0], [8.0, 0.0, 0.0], [7.0, 1.0, 0.5]]);
        s.push_str("endsolid\n");
        let t = read_stl(s.as_bytes()).unwrap();
        assert_eq!(t.len(), 3);
        assert_eq!(t[1][0], [5.0, 0.0, 0.0]);
        assert_eq!(t[2][2], [7.0, 1.0, 0.5]);
    }

    #[test]
    fn malformed_ascii_names_the_line() {
        let mut s = String::from("solid a\n");
        facet(&mut s, [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        let unterminated = read_stl(s.as_bytes()).unwrap_err();
        assert!(
            matches!(unterminated, MeshError::Read { facets_read: 1, .. }),
            "{unterminated}"
        );
        s.push_str("endsolid a\ngarbage\n");
        let e = read_stl(s.as_bytes()).unwrap_err().to_string();
        assert!(e.contains("line 10") && e.contains("garbage"), "{e}");
        let e = read_stl(b"solid a\nfacet normal 0 0 0\nouter loop\nvertex 1 x 2\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 4"), "{e}");
    }

    #[test]
    fn a_binary_header_count_must_match_the_bytes() {
        let mut b = vec![0u8; 80];
        b.extend_from_slice(&2u32.to_le_bytes());
        for k in 0..3u8 {
            b.extend_from_slice(&[0; 12]);
            for c in 0..9u8 {
                b.extend_from_slice(&f32::from(k * 9 + c).to_le_bytes());
            }
            b.extend_from_slice(&[0; 2]);
        }
        // The header says 2, the bytes hold 3.
        assert_eq!(
            read_stl(&b).unwrap_err(),
            MeshError::FacetCount {
                header_facets: 2,
                data_facets: 3,
                extra_bytes: 0
            }
        );
        b[80] = 3;
        let t = read_stl(&b).unwrap();
        assert_eq!(t.len(), 3);
        assert_eq!(t[2][2], [24.0, 25.0, 26.0]);
        // Truncated by 30 bytes: 2 whole facets and 20 bytes of the third.
        let e = read_stl(&b[..b.len() - 30]).unwrap_err();
        assert_eq!(
            e,
            MeshError::FacetCount {
                header_facets: 3,
                data_facets: 2,
                extra_bytes: 20
            }
        );
        assert!(
            e.to_string().contains("header says 3") && e.to_string().contains("hold 2"),
            "{e}"
        );
        assert!(matches!(read_stl(&b[..50]), Err(MeshError::Read { .. })));
        // A binary header may begin with `solid`: its non-text bytes make it binary.
        b[..6].copy_from_slice(b"solid ");
        assert_eq!(read_stl(&b).unwrap().len(), 3);
    }
}
