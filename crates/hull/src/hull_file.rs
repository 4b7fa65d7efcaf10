//! Reading a hull from files: an offsets CSV or an STL mesh (optionally gzip-compressed), and
//! the mesh's axis order from its written form (`x,-y,z`).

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

impl HullGeometry {
    /// Reads sections from an offsets CSV ([`HullOffsets::from_csv`]) or a mesh from an STL
    /// file ([`HullMesh::from_stl_bytes`] with `options`); exactly one path must be given.
    /// `what` names the two inputs in the caller's words for the error.
    ///
    /// # Errors
    /// [`HullError::ExactlyOneFile`] for none or both, [`HullError::Io`] when a file cannot be
    /// read, [`HullError::InFile`] (naming the file) when its content is not a valid hull.
    pub fn read(
        offsets: Option<&Path>,
        mesh: Option<&Path>,
        options: &MeshOptions,
        what: &str,
    ) -> Result<Self, HullError> {
        let io = |path: &Path, e: std::io::Error| HullError::Io {
            path: path.display().to_string(),
            reason: e.to_string(),
        };
        let in_file = |path: &Path, e: HullError| HullError::InFile {
            path: path.display().to_string(),
            source: Box::new(e),
        };
        match (offsets, mesh) {
            (Some(path), None) => {
                let text = std::fs::read_to_string(path).map_err(|e| io(path, e))?;
                Ok(Self::Sections(
                    HullOffsets::from_csv(&text).map_err(|e| in_file(path, e))?,
                ))
            }
            (None, Some(path)) => {
                let bytes = std::fs::read(path).map_err(|e| io(path, e))?;
                Ok(Self::Mesh(
                    HullMesh::from_stl_bytes(&bytes, options).map_err(|e| in_file(path, e))?,
                ))
            }
            _ => Err(HullError::ExactlyOneFile { what: what.into() }),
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
    fn reading_names_the_file_and_needs_exactly_one() {
        let o = MeshOptions::default();
        let missing = Path::new("/nonexistent/hull.csv");
        let e = HullGeometry::read(Some(missing), None, &o, "offsets or mesh").unwrap_err();
        assert!(e.to_string().starts_with("/nonexistent/hull.csv:"), "{e}");
        let e = HullGeometry::read(None, None, &o, "offsets or mesh").unwrap_err();
        assert_eq!(e.to_string(), "offsets or mesh: give exactly one");
    }
}
