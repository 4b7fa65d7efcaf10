//! Immersed volume and centroids at any waterline, heel and trim; calm-water particulars.

use crate::offsets::HullOffsets;
use crate::polygon::{area_moments, clip_below};

/// A waterline in ship axes: the free surface at station x is ζ = ζ0 + θ (x − x_ref) + η(x),
/// where ζ is the earth-vertical coordinate of a ship point (y, z) heeled by φ:
/// ζ = z cos φ − y sin φ (positive φ puts starboard, +y, down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Waterline {
    pub heel_rad: f64,
    pub zeta0: f64,
    pub trim: f64,
    pub x_ref: f64,
}

/// Immersed volume, its centroid and the waterplane quantities of upright flotation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Immersion {
    pub volume: f64,
    pub moment_x: f64,
    pub moment_y: f64,
    pub moment_z: f64,
}

impl Immersion {
    pub fn lcb(&self) -> f64 {
        self.moment_x / self.volume
    }
    pub fn ycb(&self) -> f64 {
        self.moment_y / self.volume
    }
    pub fn kb(&self) -> f64 {
        self.moment_z / self.volume
    }
}

/// The immersed part of the hull below `w` plus the wave elevation `eta(x)`.
pub(crate) fn immersion(hull: &HullOffsets, w: &Waterline, eta: &dyn Fn(f64) -> f64) -> Immersion {
    let (s, c) = w.heel_rad.sin_cos();
    let normal = (-s, c);
    let stations = hull.stations();
    let per: Vec<(f64, [f64; 3])> = stations
        .iter()
        .zip(hull.sections())
        .map(|(st, poly)| {
            let level = w.zeta0 + w.trim * (st.x_m - w.x_ref) + eta(st.x_m);
            let m = area_moments(&clip_below(poly, normal, level));
            (st.x_m, [m.area, m.moment_y, m.moment_z])
        })
        .collect();
    let mut out = Immersion::default();
    for pair in per.windows(2) {
        let (x0, a) = pair[0];
        let (x1, b) = pair[1];
        let h = x1 - x0;
        out.volume += 0.5 * h * (a[0] + b[0]);
        // ∫ x A dx, exact for A linear in x between stations.
        out.moment_x += h / 6.0 * (a[0] * (2.0 * x0 + x1) + b[0] * (x0 + 2.0 * x1));
        out.moment_y += 0.5 * h * (a[1] + b[1]);
        out.moment_z += 0.5 * h * (a[2] + b[2]);
    }
    out
}

/// Calm-water upright particulars at a level draught (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particulars {
    /// Draught T, m.
    pub draught_m: f64,
    /// Displaced volume ∇, m³.
    pub volume_m3: f64,
    /// Displacement ρ∇, kg.
    pub displacement_kg: f64,
    /// Longitudinal centre of buoyancy, m (station x axis).
    pub lcb_m: f64,
    /// Height of the centre of buoyancy above the baseline, m.
    pub kb_m: f64,
    /// Waterplane area, m².
    pub waterplane_area_m2: f64,
    /// Transverse second moment of the waterplane, m⁴.
    pub waterplane_inertia_m4: f64,
    /// BM = I_T/∇, m.
    pub bm_m: f64,
    /// KM = KB + BM, m.
    pub km_m: f64,
    /// GM = KM − KG, m.
    pub gm_m: f64,
    /// Block coefficient ∇/(L B T) with L the station span and B the largest waterline breadth.
    pub cb: f64,
    /// Largest waterline breadth, m.
    pub beam_m: f64,
}

/// The particulars at level draught `draught_m` with centre of gravity at `kg_m` above the
/// baseline, in water of density `rho_kg_m3`.
pub(crate) fn particulars(
    hull: &HullOffsets,
    draught_m: f64,
    kg_m: f64,
    rho_kg_m3: f64,
) -> Particulars {
    let w = Waterline {
        heel_rad: 0.0,
        zeta0: draught_m,
        trim: 0.0,
        x_ref: 0.0,
    };
    let im = immersion(hull, &w, &|_| 0.0);
    let hb: Vec<(f64, f64)> = hull
        .stations()
        .iter()
        .enumerate()
        .map(|(i, st)| (st.x_m, hull.half_breadth_m(i, draught_m)))
        .collect();
    let (mut area, mut inertia) = (0.0, 0.0);
    for pair in hb.windows(2) {
        let h = pair[1].0 - pair[0].0;
        area += h * (pair[0].1 + pair[1].1);
        inertia += h * (2.0 / 3.0) * 0.5 * (pair[0].1.powi(3) + pair[1].1.powi(3));
    }
    let beam = 2.0 * hb.iter().map(|p| p.1).fold(0.0, f64::max);
    let bm = inertia / im.volume;
    let km = im.kb() + bm;
    Particulars {
        draught_m,
        volume_m3: im.volume,
        displacement_kg: rho_kg_m3 * im.volume,
        lcb_m: im.lcb(),
        kb_m: im.kb(),
        waterplane_area_m2: area,
        waterplane_inertia_m4: inertia,
        bm_m: bm,
        km_m: km,
        gm_m: km - kg_m,
        cb: im.volume / (hull.length_m() * beam * draught_m),
        beam_m: beam,
    }
}
