//! [`Hydrostatics`] of a triangle mesh by integrating hydrostatic pressure over the wetted
//! surface, clipped at the heeled, trimmed, sunk (and possibly wavy) water surface.
//!
//! In the heeled frame (x, y_e, ζ) with ζ vertical, write f = ζ − h(x) for a point's height
//! above the water surface h(x) = ζ0 + θ (x − x_ref) + η(x). The immersed region V lies
//! below h, closed on top by the water surface, where f = 0. Because h does not depend on ζ,
//! the fields (0, 0, f), (0, 0, x f), (0, 0, y_e f) and (0, 0, f (ζ + h)/2) have divergences
//! 1, x, y_e and ζ, and all of them vanish on the water surface. By the divergence theorem
//! ∇, ∫x dV, ∫y_e dV and ∫ζ dV are therefore integrals over the *wetted hull surface only*,
//! of f n_ζ times 1, x, y_e and (ζ + h)/2: exactly the vertical force of hydrostatic pressure
//! under the wave profile, ρ g ∫ (h − ζ)(−n_ζ) dS, and its moments (no e^{kz} decay, so not
//! the incident wave's Froude–Krylov pressure). The derivatives with respect to ζ0 and θ are
//! −∫ n_ζ (1, x − x_ref) (1, x) dS, waterplane integrals, given to the equilibrium solver.
//!
//! On each facet f is taken linear (exact in calm water, where h is linear in x; in a wave
//! the surface's curvature over one facet is neglected), so the clipping at f = 0 is exact
//! and the integrands are quadratic: the three-edge-midpoint rule integrates them exactly.

use crate::hydrostatics::{FreeSurface, Hydrostatics, Immersion, Waterplane};
use crate::mesh::HullMesh;

/// A vertex in the heeled frame with its height f above the water surface.
#[derive(Debug, Clone, Copy)]
pub(crate) struct P {
    pub(crate) x: f64,
    pub(crate) ye: f64,
    pub(crate) ze: f64,
    pub(crate) f: f64,
}

impl P {
    fn lerp(a: P, b: P) -> P {
        // The point on a–b where f = 0.
        let t = a.f / (a.f - b.f);
        P {
            x: a.x + t * (b.x - a.x),
            ye: a.ye + t * (b.ye - a.ye),
            ze: a.ze + t * (b.ze - a.ze),
            f: 0.0,
        }
    }
    pub(crate) fn mid(a: P, b: P) -> P {
        P {
            x: 0.5 * (a.x + b.x),
            ye: 0.5 * (a.ye + b.ye),
            ze: 0.5 * (a.ze + b.ze),
            f: 0.5 * (a.f + b.f),
        }
    }
}

/// Running sums over wetted sub-triangles.
#[derive(Debug, Clone, Copy, Default)]
struct Sums {
    volume: f64,
    mx: f64,
    mye: f64,
    mze: f64,
    /// −∫ n_ζ dS, −∫ x n_ζ dS, −∫ x² n_ζ dS.
    a0: f64,
    a1: f64,
    a2: f64,
    /// −∫ y_e² n_ζ dS (the waterplane's transverse inertia, upright).
    iyy: f64,
    /// Largest |y_e| on the waterline.
    breadth: f64,
}

impl Sums {
    #[inline]
    fn triangle(&mut self, a: P, b: P, c: P) {
        // ζ-component of ½ (b − a) × (c − a): the signed horizontal projection.
        let an = 0.5 * ((b.x - a.x) * (c.ye - a.ye) - (b.ye - a.ye) * (c.x - a.x));
        let w = an / 3.0;
        let (m1, m2, m3) = (P::mid(a, b), P::mid(b, c), P::mid(c, a));
        let mut s = [0.0; 7];
        for m in [m1, m2, m3] {
            let h = m.ze - m.f;
            s[0] += m.f;
            s[1] += m.x * m.f;
            s[2] += m.ye * m.f;
            s[3] += 0.5 * m.f * (m.ze + h);
            s[4] += m.x;
            s[5] += m.x * m.x;
            s[6] += m.ye * m.ye;
        }
        self.volume += w * s[0];
        self.mx += w * s[1];
        self.mye += w * s[2];
        self.mze += w * s[3];
        self.a0 -= an;
        self.a1 -= w * s[4];
        self.a2 -= w * s[5];
        self.iyy -= w * s[6];
    }
}

impl HullMesh {
    /// The vertices in the heeled frame with their height above `surface`.
    fn heeled_points(&self, surface: &FreeSurface) -> Vec<P> {
        use rayon::prelude::*;
        let (s, c) = surface.heel_rad.sin_cos();
        let (x, y, z) = self.coordinates();
        (0..x.len())
            .into_par_iter()
            .map(|i| {
                let ze = z[i] * c - y[i] * s;
                P {
                    x: x[i],
                    ye: y[i] * c + z[i] * s,
                    ze,
                    f: ze - surface.level_m(x[i]),
                }
            })
            .collect()
    }

    /// Calls `each` with every wetted triangle (f ≤ 0) in the heeled frame, wound as the
    /// facets are, and `waterline` with every point where a facet edge crosses f = 0.
    #[inline]
    pub(crate) fn for_each_wetted_triangle(
        &self,
        surface: &FreeSurface,
        each: impl FnMut(P, P, P),
        waterline: impl FnMut(P),
    ) {
        let pts = self.heeled_points(surface);
        wetted_triangles(&pts, self.facets(), each, waterline);
    }

    /// Integrates over the part of the surface where f ≤ 0: in parallel over fixed chunks of
    /// facets, summed in chunk order, so the result is the same for any thread count.
    fn wetted_sums(&self, surface: &FreeSurface) -> Sums {
        use rayon::prelude::*;
        let pts = self.heeled_points(surface);
        let partial: Vec<(Sums, f64)> = self
            .facets()
            .par_chunks(FACETS_PER_CHUNK)
            .map(|chunk| {
                let mut sums = Sums::default();
                let mut breadth: f64 = 0.0;
                wetted_triangles(
                    &pts,
                    chunk,
                    |a, b, c| sums.triangle(a, b, c),
                    |p| breadth = breadth.max(p.ye.abs()),
                );
                (sums, breadth)
            })
            .collect();
        let mut total = Sums::default();
        for (p, breadth) in partial {
            total.volume += p.volume;
            total.mx += p.mx;
            total.mye += p.mye;
            total.mze += p.mze;
            total.a0 += p.a0;
            total.a1 += p.a1;
            total.a2 += p.a2;
            total.iyy += p.iyy;
            total.breadth = total.breadth.max(breadth);
        }
        total
    }
}

/// Facets per parallel chunk (fixed, so sums do not depend on the thread count).
const FACETS_PER_CHUNK: usize = 8192;

/// The wetted parts (f ≤ 0) of `facets` over the vertices `pts`, clipped by
/// Sutherland–Hodgman into a triangle or a quadrilateral and fanned.
#[inline]
fn wetted_triangles(
    pts: &[P],
    facets: &[[u32; 3]],
    mut each: impl FnMut(P, P, P),
    mut waterline: impl FnMut(P),
) {
    let Some(&first) = pts.first() else {
        return;
    };
    let mut poly = [first; 4];
    for ids in facets {
        let v = ids.map(|i| pts[i as usize]);
        let dry = (v[0].f > 0.0) as u8 + (v[1].f > 0.0) as u8 + (v[2].f > 0.0) as u8;
        if dry == 3 {
            continue;
        }
        if dry == 0 {
            each(v[0], v[1], v[2]);
            continue;
        }
        let mut n = 0;
        for k in 0..3 {
            let (a, b) = (v[k], v[(k + 1) % 3]);
            if a.f <= 0.0 {
                poly[n] = a;
                n += 1;
            }
            if (a.f <= 0.0) != (b.f <= 0.0) {
                let p = P::lerp(a, b);
                waterline(p);
                poly[n] = p;
                n += 1;
            }
        }
        for k in 1..n.saturating_sub(1) {
            each(poly[0], poly[k], poly[k + 1]);
        }
    }
}

impl Hydrostatics for HullMesh {
    fn x_extent_m(&self) -> (f64, f64) {
        let (lo, hi) = self.bounding_box_m();
        (lo[0], hi[0])
    }

    /// For a mesh, the top of the bounding box: a guard against absurd draughts only.
    fn lowest_top_m(&self) -> f64 {
        self.bounding_box_m().1[2]
    }

    fn keel_m(&self) -> f64 {
        self.bounding_box_m().0[2]
    }

    fn immersion(&self, surface: &FreeSurface) -> Immersion {
        let sums = self.wetted_sums(surface);
        let (s, c) = surface.heel_rad.sin_cos();
        let xr = surface.x_ref_m;
        Immersion {
            volume_m3: sums.volume,
            moment_x_m4: sums.mx,
            // Back from the heeled frame: y = y_e cos φ − ζ sin φ, z = y_e sin φ + ζ cos φ.
            moment_y_m4: c * sums.mye - s * sums.mze,
            moment_z_m4: s * sums.mye + c * sums.mze,
            jacobian: Some([
                [sums.a0, sums.a1 - xr * sums.a0],
                [sums.a1, sums.a2 - xr * sums.a1],
            ]),
        }
    }

    fn waterplane(&self, draught_m: f64) -> Waterplane {
        let sums = self.wetted_sums(&FreeSurface {
            heel_rad: 0.0,
            zeta0_m: draught_m,
            trim_rad: 0.0,
            x_ref_m: 0.0,
            wave: None,
        });
        Waterplane {
            area_m2: sums.a0,
            inertia_t_m4: sums.iyy,
            breadth_m: 2.0 * sums.breadth,
        }
    }
}
