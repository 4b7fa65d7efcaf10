//! A closed triangle mesh of the hull surface, read from STL (ASCII or binary, optionally
//! gzip-compressed) and validated: finite vertices, no degenerate facets, every edge shared by
//! exactly two facets running it in opposite directions, and outward winding.

use std::collections::HashMap;
use std::io::Read;

use crate::HullError;
use crate::error::{Axis, MeshError};
use pararoll_numeric::{finite, positive};

/// How file coordinates become hull coordinates: first the axes are picked (and possibly
/// reversed), then each is multiplied by its scale, then `origin_m` is subtracted.
/// Hull axes: x forward, y athwartships, z up from the baseline; metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshOptions {
    /// Which file axis becomes the hull's x, y and z.
    pub axes: [Axis; 3],
    /// Scale of each hull axis (file units → m); unequal scales stretch the hull affinely, and
    /// a negative scale mirrors its axis (the winding is corrected, as for a reversed axis).
    pub scale: [f64; 3],
    /// The hull-frame point (after scaling), m, that becomes the origin.
    pub origin_m: [f64; 3],
}

impl Default for MeshOptions {
    /// File axes as they are, metres, no shift.
    fn default() -> Self {
        Self {
            axes: [Axis::X, Axis::Y, Axis::Z],
            scale: [1.0; 3],
            origin_m: [0.0; 3],
        }
    }
}

impl MeshOptions {
    /// The same scale on all three axes (e.g. a model-scale mesh to full scale).
    pub fn uniform_scale(scale: f64) -> Self {
        Self {
            scale: [scale; 3],
            ..Self::default()
        }
    }
}

/// A closed, outward-wound triangle mesh of a hull, in hull axes (m).
#[derive(Debug, Clone, PartialEq)]
pub struct HullMesh {
    x: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    facets: Vec<[u32; 3]>,
}

impl HullMesh {
    /// Reads STL bytes (ASCII or binary; gzip-compressed if they start with the gzip magic
    /// number) and builds a validated mesh with `options`. An ASCII file may hold several
    /// `solid … endsolid` blocks: the facets of all of them make the mesh.
    ///
    /// # Errors
    /// [`MeshError::Read`] for a truncated or malformed file, [`MeshError::FacetCount`] for a
    /// binary file whose header's facet count disagrees with its length, and every error of
    /// [`HullMesh::from_triangles`].
    pub fn from_stl_bytes(bytes: &[u8], options: &MeshOptions) -> Result<Self, HullError> {
        let unzipped;
        let raw = if bytes.starts_with(&[0x1f, 0x8b]) {
            let mut out = Vec::new();
            flate2::read::MultiGzDecoder::new(bytes)
                .read_to_end(&mut out)
                .map_err(|e| MeshError::Read {
                    facets_read: 0,
                    reason: format!("gzip: {e}"),
                })?;
            unzipped = out;
            &unzipped[..]
        } else {
            bytes
        };
        if raw.iter().all(u8::is_ascii_whitespace) {
            return Err(MeshError::Empty.into());
        }
        let triangles = crate::stl::read_stl(raw)?;
        Self::from_triangles(&triangles, options)
    }

    /// Builds a validated mesh from triangles in file coordinates (each three vertices,
    /// counter-clockwise seen from outside). Vertices are merged where their coordinates are
    /// bit-identical, as STL writers emit them.
    ///
    /// # Errors
    /// [`MeshError::Empty`], [`MeshError::NonFiniteVertex`], [`MeshError::DegenerateFacet`]
    /// (area below 1e-12 of the squared bounding-box diagonal, or a repeated vertex),
    /// [`MeshError::OpenSurface`], [`MeshError::InconsistentOrientation`],
    /// [`MeshError::InwardOrientation`], [`MeshError::AxisOrder`]; [`HullError::OutOfRange`]
    /// for a scale that is zero or not finite (a negative scale mirrors its axis, as a
    /// reversed axis does) or a non-finite origin.
    pub fn from_triangles(
        triangles: &[[[f64; 3]; 3]],
        options: &MeshOptions,
    ) -> Result<Self, HullError> {
        let mut seen = [false; 3];
        for a in options.axes {
            seen[a.index_sign().0] = true;
        }
        if seen.contains(&false) {
            return Err(MeshError::AxisOrder(options.axes).into());
        }
        for (k, name) in ["scale[0]", "scale[1]", "scale[2]"].into_iter().enumerate() {
            let s = options.scale[k];
            if !(s.is_finite() && s != 0.0) {
                return Err(HullError::OutOfRange {
                    name,
                    value: s,
                    allowed: "a finite non-zero factor (negative mirrors the axis)",
                });
            }
        }
        for (k, name) in ["origin_m[0]", "origin_m[1]", "origin_m[2]"]
            .into_iter()
            .enumerate()
        {
            finite(name, options.origin_m[k])?;
        }
        if triangles.is_empty() {
            return Err(MeshError::Empty.into());
        }
        let map = |p: [f64; 3]| -> [f64; 3] {
            std::array::from_fn(|k| {
                let (i, s) = options.axes[k].index_sign();
                s * p[i] * options.scale[k] - options.origin_m[k]
            })
        };
        // A reflection (odd number of reversed or swapped axes and negative scales) turns
        // outward winding inward.
        let parity = {
            let idx = options.axes.map(|a| a.index_sign().0);
            let swaps = (idx[0] > idx[1]) as u8 + (idx[0] > idx[2]) as u8 + (idx[1] > idx[2]) as u8;
            let flips = options
                .axes
                .iter()
                .filter(|a| a.index_sign().1 < 0.0)
                .count() as u8
                + options.scale.iter().filter(|s| **s < 0.0).count() as u8;
            (swaps + flips) % 2 == 1
        };
        let mut index: HashMap<[u64; 3], u32> = HashMap::with_capacity(triangles.len() / 2 + 8);
        let (mut x, mut y, mut z) = (Vec::new(), Vec::new(), Vec::new());
        let mut facets = Vec::with_capacity(triangles.len());
        for (f, tri) in triangles.iter().enumerate() {
            if tri.iter().flatten().any(|c| !c.is_finite()) {
                return Err(MeshError::NonFiniteVertex { facet: f }.into());
            }
            let mut ids = [0u32; 3];
            for (k, v) in tri.iter().enumerate() {
                let key = v.map(f64::to_bits);
                let next = x.len() as u32;
                let id = *index.entry(key).or_insert(next);
                if id == next {
                    let p = map(*v);
                    x.push(p[0]);
                    y.push(p[1]);
                    z.push(p[2]);
                }
                ids[k] = id;
            }
            if parity {
                ids.swap(1, 2);
            }
            facets.push(ids);
        }
        let mesh = Self { x, y, z, facets };
        mesh.validate()?;
        Ok(mesh)
    }

    fn validate(&self) -> Result<(), HullError> {
        let (lo, hi) = self.bounding_box_m();
        let diag2: f64 = (0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum();
        for (f, ids) in self.facets.iter().enumerate() {
            let area = self
                .area_vector(f)
                .iter()
                .map(|c| c * c)
                .sum::<f64>()
                .sqrt();
            if ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2] || area <= 1e-12 * diag2 {
                return Err(MeshError::DegenerateFacet {
                    facet: f,
                    area_m2: area,
                }
                .into());
            }
        }
        // Each undirected edge: the facets that run it forward (a < b) and backward.
        let mut edges: HashMap<(u32, u32), (Vec<u32>, Vec<u32>)> =
            HashMap::with_capacity(self.facets.len() * 3 / 2 + 8);
        for (f, ids) in self.facets.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (ids[k], ids[(k + 1) % 3]);
                let e = edges.entry((a.min(b), a.max(b))).or_default();
                if a < b { &mut e.0 } else { &mut e.1 }.push(f as u32);
            }
        }
        let mut problems: Vec<(u32, HullError)> = Vec::new();
        for (&(a, b), (fwd, back)) in &edges {
            let count = fwd.len() + back.len();
            if count != 2 {
                let facet = *fwd.iter().chain(back).min().unwrap_or(&0);
                problems.push((
                    facet,
                    MeshError::OpenSurface {
                        facet: facet as usize,
                        a: self.vertex(a),
                        b: self.vertex(b),
                        count,
                    }
                    .into(),
                ));
            } else if fwd.len() != 1 {
                let pair = if fwd.len() == 2 { fwd } else { back };
                let (f0, f1) = (pair[0].min(pair[1]), pair[0].max(pair[1]));
                problems.push((
                    f1,
                    MeshError::InconsistentOrientation {
                        facet: f1 as usize,
                        neighbour: f0 as usize,
                    }
                    .into(),
                ));
            }
        }
        // Report the problem at the lowest facet, so the message does not depend on hashing.
        if let Some((_, e)) = problems.into_iter().min_by_key(|p| p.0) {
            return Err(e);
        }
        let volume = self.enclosed_volume_m3();
        if !(volume > 0.0) {
            return Err(MeshError::InwardOrientation { volume_m3: volume }.into());
        }
        Ok(())
    }

    pub(crate) fn vertex(&self, i: u32) -> [f64; 3] {
        let i = i as usize;
        [self.x[i], self.y[i], self.z[i]]
    }

    /// ½ (b − a) × (c − a) of facet `f`, m².
    fn area_vector(&self, f: usize) -> [f64; 3] {
        let [a, b, c] = self.facets[f].map(|i| self.vertex(i));
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        [
            0.5 * (u[1] * v[2] - u[2] * v[1]),
            0.5 * (u[2] * v[0] - u[0] * v[2]),
            0.5 * (u[0] * v[1] - u[1] * v[0]),
        ]
    }

    /// The volume the surface encloses, m³ (divergence theorem; positive when wound outward).
    pub fn enclosed_volume_m3(&self) -> f64 {
        self.facets
            .iter()
            .map(|ids| {
                let [a, b, c] = ids.map(|i| self.vertex(i));
                a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0])
            })
            .sum::<f64>()
            / 6.0
    }

    /// Number of facets.
    pub fn facet_count(&self) -> usize {
        self.facets.len()
    }

    /// Number of distinct vertices.
    pub fn vertex_count(&self) -> usize {
        self.x.len()
    }

    /// The axis-aligned bounding box, (min, max), m.
    pub fn bounding_box_m(&self) -> ([f64; 3], [f64; 3]) {
        let mm = |v: &[f64]| {
            v.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &c| {
                    (l.min(c), h.max(c))
                })
        };
        let (a, b, c) = (mm(&self.x), mm(&self.y), mm(&self.z));
        ([a.0, b.0, c.0], [a.1, b.1, c.1])
    }

    /// The same surface stretched by `scale` along (x, y, z) about the origin: an affine
    /// scaling, e.g. one hull's lines to another's Lpp, B and T.
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for a scale not > 0.
    pub fn scaled(&self, scale: [f64; 3]) -> Result<Self, HullError> {
        for (k, name) in ["scale[0]", "scale[1]", "scale[2]"].into_iter().enumerate() {
            positive(name, scale[k])?;
        }
        Ok(Self {
            x: self.x.iter().map(|v| v * scale[0]).collect(),
            y: self.y.iter().map(|v| v * scale[1]).collect(),
            z: self.z.iter().map(|v| v * scale[2]).collect(),
            facets: self.facets.clone(),
        })
    }

    /// The same surface moved by `shift_m` (m).
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for a non-finite shift.
    pub fn translated(&self, shift_m: [f64; 3]) -> Result<Self, HullError> {
        for (k, name) in ["shift_m[0]", "shift_m[1]", "shift_m[2]"]
            .into_iter()
            .enumerate()
        {
            finite(name, shift_m[k])?;
        }
        Ok(Self {
            x: self.x.iter().map(|v| v + shift_m[0]).collect(),
            y: self.y.iter().map(|v| v + shift_m[1]).collect(),
            z: self.z.iter().map(|v| v + shift_m[2]).collect(),
            facets: self.facets.clone(),
        })
    }

    /// The same facets with every vertex's x replaced by `map(x)` (a strictly increasing
    /// map keeps the surface closed, outward-wound and free of self-intersections).
    pub(crate) fn mapped_along_x(&self, map: &dyn Fn(f64) -> f64) -> Self {
        Self {
            x: self.x.iter().map(|&v| map(v)).collect(),
            y: self.y.clone(),
            z: self.z.clone(),
            facets: self.facets.clone(),
        }
    }

    pub(crate) fn coordinates(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.x, &self.y, &self.z)
    }

    pub(crate) fn facets(&self) -> &[[u32; 3]] {
        &self.facets
    }
}
