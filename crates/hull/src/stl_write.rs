//! The binary STL writer: a mesh in hull axes (m) as the 80-byte header, the `u32` facet
//! count and one 50-byte record per facet (its unit normal, three vertices as `f32`, a zero
//! attribute), little-endian. [`HullMesh::from_stl_bytes`] reads it back with the default
//! [`crate::MeshOptions`].

use crate::mesh::HullMesh;

/// The header; it does not begin with `solid`, so no reader takes the file for ASCII.
const HEADER: &[u8] = b"binary STL written by pararoll-hull: hull axes, x forward, z up, metres";

impl HullMesh {
    /// The mesh as binary STL: each facet with its outward unit normal (from its f64
    /// vertices) and its vertices in hull axes, m, rounded to `f32` as the format stores them
    /// (a relative change of about 6e-8 in each coordinate). Read back with
    /// [`HullMesh::from_stl_bytes`] and the default options, it gives the same facets.
    ///
    /// # Panics
    /// If the mesh has more than `u32::MAX` facets, which binary STL cannot count.
    pub fn to_stl_bytes(&self) -> Vec<u8> {
        let facets = self.facets();
        let count = u32::try_from(facets.len()).expect("binary STL counts at most u32::MAX facets");
        let mut out = Vec::with_capacity(84 + 50 * facets.len());
        let mut header = [b' '; 80];
        header[..HEADER.len()].copy_from_slice(HEADER);
        out.extend_from_slice(&header);
        out.extend_from_slice(&count.to_le_bytes());
        for ids in facets {
            let [a, b, c] = ids.map(|i| self.vertex(i));
            for v in [unit_normal(a, b, c), a, b, c] {
                for coordinate in v {
                    out.extend_from_slice(&(coordinate as f32).to_le_bytes());
                }
            }
            out.extend_from_slice(&0u16.to_le_bytes());
        }
        out
    }
}

/// The unit normal of the triangle (a, b, c), counter-clockwise seen from outside; zero for
/// a triangle without area (a validated mesh has none).
fn unit_normal(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [f64; 3] {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let length = n.iter().map(|c| c * c).sum::<f64>().sqrt();
    if length > 0.0 {
        n.map(|c| c / length)
    } else {
        [0.0; 3]
    }
}

#[cfg(test)]
mod tests {
    use crate::{HullMesh, MeshOptions};

    /// A closed, outward-wound double pyramid (octahedron) at ship-like coordinates.
    fn octahedron() -> HullMesh {
        let (cx, cy, cz) = (131.2345, 0.0, 7.654_321);
        let (rx, ry, rz) = (131.0, 20.123, 7.5);
        let p = [
            [cx + rx, cy, cz],
            [cx - rx, cy, cz],
            [cx, cy + ry, cz],
            [cx, cy - ry, cz],
            [cx, cy, cz + rz],
            [cx, cy, cz - rz],
        ];
        let faces = [
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ];
        let triangles: Vec<[[f64; 3]; 3]> = faces.iter().map(|f| f.map(|i| p[i])).collect();
        HullMesh::from_triangles(&triangles, &MeshOptions::default()).unwrap()
    }

    #[test]
    fn a_written_mesh_reads_back_with_its_facets_and_volume() {
        let mesh = octahedron();
        let bytes = mesh.to_stl_bytes();
        assert_eq!(bytes.len(), 84 + 50 * mesh.facet_count());
        assert!(!bytes.starts_with(b"solid"));
        let back = HullMesh::from_stl_bytes(&bytes, &MeshOptions::default()).unwrap();
        assert_eq!(back.facet_count(), mesh.facet_count());
        assert_eq!(back.vertex_count(), mesh.vertex_count());
        let (v0, v1) = (mesh.enclosed_volume_m3(), back.enclosed_volume_m3());
        // (4/3) rx ry rz.
        assert!(
            (v0 - 4.0 / 3.0 * 131.0 * 20.123 * 7.5).abs() < 1e-9 * v0,
            "{v0}"
        );
        assert!((v1 / v0 - 1.0).abs() < 1e-6, "{v0} -> {v1}");
    }

    #[test]
    fn normals_are_outward_unit_vectors() {
        let bytes = octahedron().to_stl_bytes();
        let f = |k: usize| f32::from_le_bytes([bytes[k], bytes[k + 1], bytes[k + 2], bytes[k + 3]]);
        // Facet 0 is (+x, +y, +z): its normal points into that octant.
        let n = [f(84), f(88), f(92)];
        assert!(n.iter().all(|&c| c > 0.0), "{n:?}");
        assert!((n.iter().map(|c| c * c).sum::<f32>() - 1.0).abs() < 1e-6);
    }
}
