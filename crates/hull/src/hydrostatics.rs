//! The one hydrostatics interface that sections and meshes implement: the immersed volume and
//! its centroid below a heeled, trimmed, sunk (and possibly wavy) water surface, and the
//! calm-water particulars built on it.

use crate::RegularWave;

/// A water surface in ship axes. A ship point (x, y, z) heeled by φ has the earth-vertical
/// coordinate ζ = z cos φ − y sin φ (positive φ puts starboard, +y, down); it is wet when
/// ζ ≤ ζ0 + θ (x − x_ref) + η(x), with η the elevation of `wave` (0 in calm water).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeSurface {
    /// Heel φ, rad.
    pub heel_rad: f64,
    /// Water level ζ0 at x = `x_ref`, m above the baseline (sinkage).
    pub zeta0_m: f64,
    /// Trim θ, the slope of the water level along x (rad, small-angle; bow down positive).
    pub trim_rad: f64,
    /// Pivot of the trim, m on the hull's x axis.
    pub x_ref_m: f64,
    /// The regular wave along the hull, if any.
    pub wave: Option<RegularWave>,
}

impl FreeSurface {
    /// The surface height ζ0 + θ (x − x_ref) + η(x) at x, m.
    pub fn level_m(&self, x_m: f64) -> f64 {
        self.zeta0_m
            + self.trim_rad * (x_m - self.x_ref_m)
            + self.wave.map_or(0.0, |w| w.elevation_m(x_m))
    }
}

/// The immersed volume and its first moments, in ship axes (x, y, z), below a [`FreeSurface`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Immersion {
    /// Immersed volume ∇, m³.
    pub volume_m3: f64,
    /// ∫ x dV, m⁴.
    pub moment_x_m4: f64,
    /// ∫ y dV, m⁴.
    pub moment_y_m4: f64,
    /// ∫ z dV, m⁴.
    pub moment_z_m4: f64,
    /// Derivatives ∂(∇, ∫x dV)/∂(ζ0, θ) when the implementation gives them exactly (the mesh
    /// does: they are waterplane integrals); `None` makes the equilibrium solver difference.
    pub jacobian: Option<[[f64; 2]; 2]>,
}

impl Immersion {
    /// Longitudinal centre of buoyancy, m.
    pub fn lcb_m(&self) -> f64 {
        self.moment_x_m4 / self.volume_m3
    }
    /// Transverse centre of buoyancy (ship axes), m.
    pub fn ycb_m(&self) -> f64 {
        self.moment_y_m4 / self.volume_m3
    }
    /// Vertical centre of buoyancy above the baseline (ship axes), m.
    pub fn kb_m(&self) -> f64 {
        self.moment_z_m4 / self.volume_m3
    }
}

/// The upright waterplane at a level draught.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Waterplane {
    /// Area, m².
    pub area_m2: f64,
    /// Transverse second moment about the centreline, m⁴.
    pub inertia_t_m4: f64,
    /// Largest breadth, m.
    pub breadth_m: f64,
}

/// Hydrostatics of a hull shape, whatever it is made of ([`crate::HullOffsets`] or
/// [`crate::HullMesh`]). [`crate::LoadedHull`] builds the equilibrium, GZ, GM in waves and the
/// ΔGM curve on these three methods only, so every result downstream takes either.
pub trait Hydrostatics {
    /// The hull's extent along x, (min, max), m.
    fn x_extent_m(&self) -> (f64, f64);
    /// The lowest height of the hull's top (deck edge) above the baseline, m: no level draught
    /// may reach it.
    fn lowest_top_m(&self) -> f64;
    /// The lowest point of the hull (its keel), m above the baseline: 0 when the baseline is
    /// drawn through the keel, as [`crate::LoadedHull`] requires (to a tolerance).
    fn keel_m(&self) -> f64;
    /// The immersed volume and its moments below `surface`.
    fn immersion(&self, surface: &FreeSurface) -> Immersion;
    /// The upright waterplane at level draught `draught_m`.
    fn waterplane(&self, draught_m: f64) -> Waterplane;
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
    /// Longitudinal centre of buoyancy, m (hull x axis).
    pub lcb_m: f64,
    /// Longitudinal centre of buoyancy forward of the aft perpendicular, m.
    pub lcb_from_ap_m: f64,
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
    /// Block coefficient ∇/(Lpp B T), with B the largest waterline breadth.
    pub cb: f64,
    /// Length between perpendiculars used for Cb, m.
    pub lpp_m: f64,
    /// Largest waterline breadth, m.
    pub beam_m: f64,
}

/// The particulars of `hull` at level draught `draught_m` with the centre of gravity at `kg_m`
/// above the baseline, in water of density `rho_kg_m3`, with the perpendiculars at
/// `ap_x_m` and `ap_x_m + lpp_m`.
pub(crate) fn particulars<H: Hydrostatics + ?Sized>(
    hull: &H,
    draught_m: f64,
    kg_m: f64,
    rho_kg_m3: f64,
    ap_x_m: f64,
    lpp_m: f64,
) -> Particulars {
    particulars_and_ycb(hull, draught_m, kg_m, rho_kg_m3, ap_x_m, lpp_m).0
}

/// [`particulars`] and the upright transverse centre of buoyancy, m (0 for a symmetric hull).
pub(crate) fn particulars_and_ycb<H: Hydrostatics + ?Sized>(
    hull: &H,
    draught_m: f64,
    kg_m: f64,
    rho_kg_m3: f64,
    ap_x_m: f64,
    lpp_m: f64,
) -> (Particulars, f64) {
    let im = hull.immersion(&FreeSurface {
        heel_rad: 0.0,
        zeta0_m: draught_m,
        trim_rad: 0.0,
        x_ref_m: 0.0,
        wave: None,
    });
    let wp = hull.waterplane(draught_m);
    let bm = wp.inertia_t_m4 / im.volume_m3;
    let km = im.kb_m() + bm;
    let calm = Particulars {
        draught_m,
        volume_m3: im.volume_m3,
        displacement_kg: rho_kg_m3 * im.volume_m3,
        lcb_m: im.lcb_m(),
        lcb_from_ap_m: im.lcb_m() - ap_x_m,
        kb_m: im.kb_m(),
        waterplane_area_m2: wp.area_m2,
        waterplane_inertia_m4: wp.inertia_t_m4,
        bm_m: bm,
        km_m: km,
        gm_m: km - kg_m,
        cb: im.volume_m3 / (lpp_m * wp.breadth_m * draught_m),
        lpp_m,
        beam_m: wp.breadth_m,
    };
    (calm, im.ycb_m())
}
