//! Mesh → offsets: transverse sections cut from a [`HullMesh`], written as [`HullOffsets`].

use crate::HullError;
use crate::mesh::HullMesh;
use crate::offsets::{HullOffsets, Station};

impl HullMesh {
    /// Cuts `stations` transverse sections, evenly spaced from just inside the aft end of the
    /// mesh to just inside its forward end, and describes each by its half-breadth at
    /// `points` heights evenly spaced from the section's lowest to its highest point. The
    /// half-breadth at a height is the largest |y| of the section contour there, so a hollow
    /// (between a bulb and the hull above it) is filled: the offsets format holds one
    /// half-breadth per height.
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for stations outside 3..=10 000 or points outside
    /// 2..=10 000 (beyond, the offsets are larger than any hydrostatics needs); the
    /// validation of [`HullOffsets::new`].
    pub fn to_offsets(&self, stations: usize, points: usize) -> Result<HullOffsets, HullError> {
        pararoll_numeric::count_within("stations", stations, 3..=10_000, "3 to 10000")?;
        pararoll_numeric::count_within("points", points, 2..=10_000, "2 to 10000")?;
        let (lo, hi) = self.bounding_box_m();
        let inset = 1e-6 * (hi[0] - lo[0]);
        let (x0, x1) = (lo[0] + inset, hi[0] - inset);
        let mut out = Vec::with_capacity(stations);
        for k in 0..stations {
            let xs = x0 + (x1 - x0) * k as f64 / (stations - 1) as f64;
            let segments = self.section_segments(xs);
            if segments.is_empty() {
                continue;
            }
            let zmin = segments
                .iter()
                .map(|s| s[0].1.min(s[1].1))
                .fold(f64::INFINITY, f64::min);
            let zmax = segments
                .iter()
                .map(|s| s[0].1.max(s[1].1))
                .fold(f64::NEG_INFINITY, f64::max);
            if !(zmax > zmin) {
                continue;
            }
            let pts = (0..points)
                .map(|j| {
                    let z = zmin + (zmax - zmin) * j as f64 / (points - 1) as f64;
                    (z, half_breadth_at(&segments, z))
                })
                .collect();
            out.push(Station {
                x_m: xs,
                points: pts,
            });
        }
        HullOffsets::new(out)
    }

    /// The segments (y, z)–(y, z) where the plane x = `xs` cuts the facets.
    fn section_segments(&self, xs: f64) -> Vec<[(f64, f64); 2]> {
        let (x, y, z) = self.coordinates();
        let mut segs = Vec::new();
        for ids in self.facets() {
            let v = ids.map(|i| {
                let i = i as usize;
                (x[i] - xs, y[i], z[i])
            });
            let mut ends = [(0.0, 0.0); 2];
            let mut n = 0;
            for k in 0..3 {
                let (a, b) = (v[k], v[(k + 1) % 3]);
                if (a.0 >= 0.0) != (b.0 >= 0.0) && n < 2 {
                    let t = a.0 / (a.0 - b.0);
                    ends[n] = (a.1 + t * (b.1 - a.1), a.2 + t * (b.2 - a.2));
                    n += 1;
                }
            }
            if n == 2 {
                segs.push(ends);
            }
        }
        segs
    }
}

/// Largest |y| of the segments at height z (0 if none reaches it).
fn half_breadth_at(segments: &[[(f64, f64); 2]], z: f64) -> f64 {
    let mut best: f64 = 0.0;
    for &[(ya, za), (yb, zb)] in segments {
        let (zl, zh) = (za.min(zb), za.max(zb));
        if z < zl || z > zh {
            continue;
        }
        let y = if zh - zl <= 1e-12 * (1.0 + zh.abs()) {
            ya.abs().max(yb.abs())
        } else {
            (ya + (yb - ya) * (z - za) / (zb - za)).abs()
        };
        best = best.max(y);
    }
    best
}
