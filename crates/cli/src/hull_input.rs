//! The hull a command reads: offsets CSV or an STL mesh (optionally gzip-compressed), with
//! the mesh's axes, scale and origin. Reading is the hull crate's (`HullGeometry::read`); this
//! names the flags.

use anyhow::Context;
use pararoll_hull::{Axis, MeshOptions};

/// Mesh options from an axes list such as `x,-y,z`, per-axis scales and an origin.
pub fn mesh_options(
    axes: &str,
    scale: [f64; 3],
    origin_m: [f64; 3],
    what: &str,
) -> anyhow::Result<MeshOptions> {
    Ok(MeshOptions {
        axes: Axis::parse_triple(axes).with_context(|| what.to_owned())?,
        scale,
        origin_m,
    })
}
