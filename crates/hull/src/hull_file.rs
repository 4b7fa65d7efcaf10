//! A hull from a file's contents: an offsets CSV or an STL mesh (optionally gzip-compressed),
//! read by the caller, and the mesh's axis order from its written form (`x,-y,z`). The crate
//! opens no path: the shells read the file (or hand over their reader) and the bytes come
//! with the file's name.

use std::path::Path;

use crate::error::{Axis, HullError};
use crate::hull_geometry::HullGeometry;
use crate::mesh::{HullMesh, MeshOptions};
use crate::offsets::HullOffsets;

impl Axis {
    /// Three comma-separated axes, e.g. `x,y,z` or `x,-y,z`: which file axis becomes the hull's
    /// x, y and z ([`MeshOptions::axes`]).
    ///
    /// # Errors
    /// [`HullError::Parse`] for a list that is not three axes.
    pub fn parse_triple(text: &str) -> Result<[Axis; 3], HullError> {
        let parts: Vec<&str> = text.split(',').collect();
        if parts.len() != 3 {
            return Err(HullError::Parse {
                line: 0,
                reason: format!(
                    "axes `{text}`: allowed three comma-separated axes, e.g. x,y,z or x,-y,z"
                ),
            });
        }
        let mut out = [Axis::X; 3];
        for (k, p) in parts.iter().enumerate() {
            out[k] = p.parse()?;
        }
        Ok(out)
    }
}

/// A hull file's contents as the caller read them, with the name its errors are to carry
/// (the path as the user wrote it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HullSource<'a> {
    /// An offsets CSV ([`HullOffsets::from_csv`]).
    Offsets {
        /// The file's name, for errors.
        name: &'a str,
        /// Its bytes (UTF-8 text).
        bytes: &'a [u8],
    },
    /// An STL mesh, binary or ASCII, optionally gzip-compressed
    /// ([`HullMesh::from_stl_bytes`]).
    Mesh {
        /// The file's name, for errors.
        name: &'a str,
        /// Its bytes.
        bytes: &'a [u8],
    },
}

impl HullGeometry {
    /// The hull of whichever of `offsets` (a CSV) and `mesh` (an STL file) is given, read
    /// through the caller's `read` (e.g. `std::fs::read`: the shell does the I/O) and parsed by
    /// [`HullGeometry::from_source`]. `what` names the two inputs in the caller's words.
    ///
    /// # Errors
    /// [`HullError::ExactlyOneFile`] for none or both, [`HullError::Io`] naming the file when
    /// `read` fails, and the errors of [`HullGeometry::from_source`].
    pub fn read_with(
        offsets: Option<&Path>,
        mesh: Option<&Path>,
        options: &MeshOptions,
        what: &str,
        mut read: impl FnMut(&Path) -> std::io::Result<Vec<u8>>,
    ) -> Result<Self, HullError> {
        let (path, is_offsets) = match (offsets, mesh) {
            (Some(p), None) => (p, true),
            (None, Some(p)) => (p, false),
            _ => return Err(HullError::ExactlyOneFile { what: what.into() }),
        };
        let name = path.display().to_string();
        let bytes = read(path).map_err(|e| HullError::Io {
            path: name.clone(),
            reason: e.to_string(),
        })?;
        let source = if is_offsets {
            HullSource::Offsets {
                name: &name,
                bytes: &bytes,
            }
        } else {
            HullSource::Mesh {
                name: &name,
                bytes: &bytes,
            }
        };
        Self::from_source(source, options)
    }

    /// Sections from an offsets CSV or a mesh from an STL file (with `options`), from the
    /// file's contents.
    ///
    /// # Errors
    /// [`HullError::InFile`] naming the file when its content is not a valid hull (or an
    /// offsets file is not UTF-8).
    pub fn from_source(source: HullSource<'_>, options: &MeshOptions) -> Result<Self, HullError> {
        let in_file = |name: &str, e: HullError| HullError::InFile {
            path: name.to_owned(),
            source: Box::new(e),
        };
        match source {
            HullSource::Offsets { name, bytes } => {
                let text = std::str::from_utf8(bytes).map_err(|e| {
                    in_file(
                        name,
                        HullError::Parse {
                            line: 0,
                            reason: format!("not UTF-8 text ({e})"),
                        },
                    )
                })?;
                Ok(Self::Sections(
                    HullOffsets::from_csv(text).map_err(|e| in_file(name, e))?,
                ))
            }
            HullSource::Mesh { name, bytes } => Ok(Self::Mesh(
                HullMesh::from_stl_bytes(bytes, options).map_err(|e| in_file(name, e))?,
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_parse_with_signs_and_reject_other_lists() {
        assert_eq!(
            Axis::parse_triple("x, -y ,Z").unwrap(),
            [Axis::X, Axis::NegY, Axis::Z]
        );
        assert!(Axis::parse_triple("x,y").is_err());
        assert!(Axis::parse_triple("x,y,w").is_err());
    }

    #[test]
    fn errors_name_the_file() {
        let o = MeshOptions::default();
        let bad = HullSource::Offsets {
            name: "hulls/ship.csv",
            bytes: b"x_m,z_m,half_breadth_m\n0,nonsense,1\n",
        };
        let e = HullGeometry::from_source(bad, &o).unwrap_err();
        assert!(e.to_string().starts_with("hulls/ship.csv:"), "{e}");
        let not_text = HullSource::Offsets {
            name: "a.csv",
            bytes: &[0xff, 0xfe],
        };
        let e = HullGeometry::from_source(not_text, &o).unwrap_err();
        assert!(e.to_string().contains("UTF-8"), "{e}");
        let mesh = HullSource::Mesh {
            name: "m.stl",
            bytes: b"not a mesh",
        };
        let e = HullGeometry::from_source(mesh, &o).unwrap_err();
        assert!(e.to_string().starts_with("m.stl:"), "{e}");
        // Through a reader: the I/O error names the file, and exactly one file is needed.
        let missing = Path::new("/nonexistent/hull.csv");
        let fail = |_: &Path| Err(std::io::Error::from(std::io::ErrorKind::NotFound));
        let e =
            HullGeometry::read_with(Some(missing), None, &o, "offsets or mesh", fail).unwrap_err();
        assert!(e.to_string().starts_with("/nonexistent/hull.csv:"), "{e}");
        let e = HullGeometry::read_with(None, None, &o, "offsets or mesh", fail).unwrap_err();
        assert_eq!(e.to_string(), "offsets or mesh: give exactly one");
    }
}
