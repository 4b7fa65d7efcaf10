//! [`Hydrostatics`] of offsets: each station's section polygon clipped at the heeled water
//! line, integrated along x by the trapezoidal rule.

use crate::hydrostatics::{FreeSurface, Hydrostatics, Immersion, Waterplane};
use crate::offsets::HullOffsets;
use crate::polygon::{area_moments, clip_below};

impl Hydrostatics for HullOffsets {
    fn x_extent_m(&self) -> (f64, f64) {
        let st = self.stations();
        (st[0].x_m, st[st.len() - 1].x_m)
    }

    fn lowest_top_m(&self) -> f64 {
        self.stations()
            .iter()
            .map(|s| s.points[s.points.len() - 1].0)
            .fold(f64::INFINITY, f64::min)
    }

    fn keel_m(&self) -> f64 {
        self.stations()
            .iter()
            .map(|s| s.points[0].0)
            .fold(f64::INFINITY, f64::min)
    }

    fn immersion(&self, surface: &FreeSurface) -> Immersion {
        let (s, c) = surface.heel_rad.sin_cos();
        let normal = (-s, c);
        let per: Vec<(f64, [f64; 3])> = self
            .stations()
            .iter()
            .zip(self.sections())
            .map(|(st, poly)| {
                let m = area_moments(&clip_below(poly, normal, surface.level_m(st.x_m)));
                (st.x_m, [m.area, m.moment_y, m.moment_z])
            })
            .collect();
        let mut out = Immersion::default();
        for pair in per.windows(2) {
            let (x0, a) = pair[0];
            let (x1, b) = pair[1];
            let h = x1 - x0;
            out.volume_m3 += 0.5 * h * (a[0] + b[0]);
            // ∫ x A dx, exact for A linear in x between stations.
            out.moment_x_m4 += h / 6.0 * (a[0] * (2.0 * x0 + x1) + b[0] * (x0 + 2.0 * x1));
            out.moment_y_m4 += 0.5 * h * (a[1] + b[1]);
            out.moment_z_m4 += 0.5 * h * (a[2] + b[2]);
        }
        out
    }

    fn waterplane(&self, draught_m: f64) -> Waterplane {
        let hb: Vec<(f64, f64)> = self
            .stations()
            .iter()
            .enumerate()
            .map(|(i, st)| (st.x_m, self.half_breadth_m(i, draught_m)))
            .collect();
        let (mut area, mut inertia) = (0.0, 0.0);
        for pair in hb.windows(2) {
            let h = pair[1].0 - pair[0].0;
            area += h * (pair[0].1 + pair[1].1);
            inertia += h * (2.0 / 3.0) * 0.5 * (pair[0].1.powi(3) + pair[1].1.powi(3));
        }
        Waterplane {
            area_m2: area,
            inertia_t_m4: inertia,
            breadth_m: 2.0 * hb.iter().map(|p| p.1).fold(0.0, f64::max),
        }
    }
}
