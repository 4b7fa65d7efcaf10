//! The files an assessment names, read by the shell: the library opens no path.

use std::path::Path;

use pararoll_hull::{HullError, HullSource};

use crate::AssessError;
use crate::ShipSpec;

/// The contents of the files a spec names (`ship.offsets` or `ship.mesh`), as the shell read
/// them. [`ResolvedInputs::read_with`] takes the shell's reader, so the shell resolves the
/// paths (against the spec's folder, or a Python caller's) and does the I/O; the assessment
/// takes these contents ([`Assessment::run`](crate::Assessment::run)).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ResolvedInputs {
    hull: Option<ResolvedHull>,
}

/// One hull file's contents.
#[derive(Debug, Clone, PartialEq)]
struct ResolvedHull {
    /// Offsets (true) or a mesh.
    offsets: bool,
    /// The path as resolved, for errors.
    name: String,
    bytes: Vec<u8>,
}

impl ResolvedInputs {
    /// No files (a ship given by tables or polynomials).
    pub fn none() -> Self {
        Self::default()
    }

    /// Reads the files `ship` names, resolved against `base` (the spec's folder), through
    /// the shell's `read`, which gets each resolved path and returns the file's bytes (e.g.
    /// `|p| std::fs::read(p)`: the I/O is the shell's). Errors name the resolved path.
    ///
    /// # Errors
    /// [`AssessError::Hull`] with [`HullError::ExactlyOneFile`] when both `ship.offsets` and
    /// `ship.mesh` are given, or [`HullError::Io`] naming the file when `read` fails.
    pub fn read_with(
        ship: &ShipSpec,
        base: &Path,
        mut read: impl FnMut(&Path) -> std::io::Result<Vec<u8>>,
    ) -> Result<Self, AssessError> {
        let (offsets, path) = match (ship.offsets(), ship.mesh()) {
            (None, None) => return Ok(Self::none()),
            (Some(p), None) => (true, p),
            (None, Some(p)) => (false, p),
            (Some(_), Some(_)) => {
                return Err(HullError::ExactlyOneFile {
                    what: "ship.offsets, ship.mesh".into(),
                }
                .into());
            }
        };
        let path = base.join(path);
        let name = path.display().to_string();
        let bytes = read(&path).map_err(|e| HullError::Io {
            path: name.clone(),
            reason: e.to_string(),
        })?;
        Ok(Self {
            hull: Some(ResolvedHull {
                offsets,
                name,
                bytes,
            }),
        })
    }

    /// The hull file's contents, if the spec names one.
    pub fn hull(&self) -> Option<HullSource<'_>> {
        self.hull.as_ref().map(|h| match h.offsets {
            true => HullSource::Offsets {
                name: &h.name,
                bytes: &h.bytes,
            },
            false => HullSource::Mesh {
                name: &h.name,
                bytes: &h.bytes,
            },
        })
    }
}
