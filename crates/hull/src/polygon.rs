//! Section polygons: clipping at an inclined waterline, area and centroid.

/// A closed polygon in the section plane (y to starboard, z up from the keel), m.
pub(crate) type Polygon = Vec<(f64, f64)>;

/// Area and first moments of a simple polygon (shoelace), m² and m³.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct AreaMoments {
    /// Area, m².
    pub area: f64,
    /// ∫ y dA, m³.
    pub moment_y: f64,
    /// ∫ z dA, m³.
    pub moment_z: f64,
}

pub(crate) fn area_moments(poly: &[(f64, f64)]) -> AreaMoments {
    let n = poly.len();
    if n < 3 {
        return AreaMoments::default();
    }
    let (mut a, mut my, mut mz) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (y0, z0) = poly[i];
        let (y1, z1) = poly[(i + 1) % n];
        let cross = y0 * z1 - y1 * z0;
        a += cross;
        my += (y0 + y1) * cross;
        mz += (z0 + z1) * cross;
    }
    // Counter-clockwise polygons have positive area; the sign cancels in centroids.
    let sign = if a < 0.0 { -1.0 } else { 1.0 };
    AreaMoments {
        area: sign * 0.5 * a,
        moment_y: sign * my / 6.0,
        moment_z: sign * mz / 6.0,
    }
}

/// The part of `poly` where n·p ≤ c, by Sutherland–Hodgman against one half-plane.
pub(crate) fn clip_below(poly: &[(f64, f64)], n: (f64, f64), c: f64) -> Polygon {
    let inside = |p: (f64, f64)| n.0 * p.0 + n.1 * p.1 - c;
    let mut out = Vec::with_capacity(poly.len() + 4);
    let len = poly.len();
    for i in 0..len {
        let p = poly[i];
        let q = poly[(i + 1) % len];
        let (dp, dq) = (inside(p), inside(q));
        if dp <= 0.0 {
            out.push(p);
        }
        if (dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0) {
            let t = dp / (dp - dq);
            out.push((p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1)));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_square_clipped_diagonally() {
        let sq = vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
        let m = area_moments(&sq);
        assert!((m.area - 1.0).abs() < 1e-15 && (m.moment_y - 0.5).abs() < 1e-15);
        // Below z = 0.25.
        let below = clip_below(&sq, (0.0, 1.0), 0.25);
        assert!((area_moments(&below).area - 0.25).abs() < 1e-15);
        // Below the diagonal y + z = 1: a triangle of area ½ with centroid (1/3, 1/3).
        let tri = clip_below(&sq, (1.0, 1.0), 1.0);
        let t = area_moments(&tri);
        assert!((t.area - 0.5).abs() < 1e-15);
        assert!((t.moment_y / t.area - 1.0 / 3.0).abs() < 1e-14);
    }
}
