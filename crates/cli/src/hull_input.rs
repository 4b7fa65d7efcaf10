//! The hull a command reads: offsets CSV or an STL mesh (optionally gzip-compressed), with
//! the mesh's axes, scale and origin and the ship's perpendiculars. Shared by `pararoll hull`
//! and `pararoll assess`.

use std::path::Path;

use anyhow::{Context, bail};
use pararoll_hull::{Axis, HullGeometry, HullMesh, HullOffsets, MeshOptions};

/// Reads offsets (`offsets`) or a mesh (`mesh`, with `options`); exactly one must be given.
/// `what` names the inputs in errors (e.g. `--offsets/--mesh` or `ship.offsets/ship.mesh`).
pub fn read_geometry(
    offsets: Option<&Path>,
    mesh: Option<&Path>,
    options: &MeshOptions,
    what: &str,
) -> anyhow::Result<HullGeometry> {
    match (offsets, mesh) {
        (Some(path), None) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("reading {}", path.display()))?;
            Ok(HullGeometry::Sections(
                HullOffsets::from_csv(&text).with_context(|| path.display().to_string())?,
            ))
        }
        (None, Some(path)) => {
            let bytes =
                std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
            Ok(HullGeometry::Mesh(
                HullMesh::from_stl_bytes(&bytes, options)
                    .with_context(|| path.display().to_string())?,
            ))
        }
        _ => bail!("{what}: give exactly one"),
    }
}

/// Mesh options from an axes list such as `x,-y,z`, per-axis scales and an origin.
pub fn mesh_options(
    axes: &str,
    scale: [f64; 3],
    origin_m: [f64; 3],
    what: &str,
) -> anyhow::Result<MeshOptions> {
    let parts: Vec<&str> = axes.split(',').collect();
    if parts.len() != 3 {
        bail!("{what} `{axes}`: allowed three comma-separated axes, e.g. x,y,z or x,-y,z");
    }
    let mut out = [Axis::X; 3];
    for (k, p) in parts.iter().enumerate() {
        out[k] = p.parse().with_context(|| what.to_owned())?;
    }
    Ok(MeshOptions {
        axes: out,
        scale,
        origin_m,
    })
}
