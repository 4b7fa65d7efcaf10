//! A parametric post-Panamax container-ship hull meeting the published C11 particulars.
//! **Unrepresentative: GM rises on a crest**, where real container ships lose it; kept for
//! tests of the section hydrostatics only. Real lines: [`crate::DtcParticulars::scaled_to`].

use crate::hydrostatics::particulars;
use crate::offsets::{HullOffsets, Station};
use crate::{HullError, LoadedHull, Perpendiculars};
use pararoll_numeric::SEA_WATER_DENSITY_KG_M3;

/// Published particulars of the C11 class (p2 Table 3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct C11Particulars {
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Beam, m.
    pub beam_m: f64,
    /// Depth, m.
    pub depth_m: f64,
    /// Draught, m.
    pub draught_m: f64,
    /// Block coefficient.
    pub cb: f64,
    /// Metacentric height, m.
    pub gm_m: f64,
}

impl C11Particulars {
    /// The values of p2 Table 3.
    pub const TABLE3: Self = Self {
        lpp_m: 262.0,
        beam_m: 40.0,
        depth_m: 24.45,
        draught_m: 11.5,
        cb: 0.562,
        gm_m: 1.965,
    };
}

/// Stations and points of the stand-in.
const STATIONS: usize = 61;
const POINTS_BELOW: usize = 24;
const POINTS_ABOVE: usize = 12;

/// The hull for a fineness f ∈ [0, 1] (longer end tapers as f grows).
fn hull_for(p: &C11Particulars, fineness: f64) -> Result<HullOffsets, HullError> {
    let (l, b, d, t) = (p.lpp_m, p.beam_m, p.depth_m, p.draught_m);
    // The tapers never meet, so a parallel midbody of full beam remains.
    let stern_end = 0.12 + 0.23 * fineness; // end of the stern taper, fraction of L
    let bow_start = 0.65 - 0.30 * fineness; // start of the bow taper
    let bow_power = 1.6 - 0.5 * fineness; // waterline taper exponent
    let stations = (0..STATIONS)
        .map(|i| {
            let xi = i as f64 / (STATIONS - 1) as f64;
            // Waterline half-breadth fraction: a wide transom aft, a fine bow forward.
            let w = if xi < stern_end {
                0.75 + 0.25 * (1.0 - ((stern_end - xi) / stern_end).powi(2))
            } else if xi > bow_start {
                (1.0 - ((xi - bow_start) / (1.0 - bow_start)).powf(bow_power)).max(0.0)
            } else {
                1.0
            };
            // Bottom: flat keel, rising aft to a flat transom 0.85 T above the base.
            let rise_end = 0.12 + 0.18 * fineness;
            let z_bottom = if xi < rise_end {
                0.85 * t * ((rise_end - xi) / rise_end).powf(1.4)
            } else {
                0.0
            };
            // Section fullness: full (flat-bottomed) amidships, V-shaped towards the bow.
            let m = if xi > bow_start {
                5.0 - 3.7 * ((xi - bow_start) / (1.0 - bow_start))
            } else {
                5.0
            };
            // Flare above the waterline: strong at the bow, some at the stern, wall-sided amidships.
            let flare_deg = if xi > 0.7 {
                40.0 * ((xi - 0.7) / 0.3)
            } else if xi < 0.2 {
                12.0 * ((0.2 - xi) / 0.2)
            } else {
                0.0
            };
            let hb_t = 0.5 * b * w;
            let mut points = Vec::with_capacity(POINTS_BELOW + POINTS_ABOVE);
            for j in 0..POINTS_BELOW {
                let s = j as f64 / (POINTS_BELOW - 1) as f64;
                let z = z_bottom + (t - z_bottom) * s;
                let hb = hb_t * (1.0 - (1.0 - s).powf(m)).max(0.0).powf(1.0 / m);
                points.push((z, hb));
            }
            for j in 1..=POINTS_ABOVE {
                let z = t + (d - t) * j as f64 / POINTS_ABOVE as f64;
                let hb = (hb_t + (z - t) * flare_deg.to_radians().tan()).min(0.5 * b);
                points.push((z, hb));
            }
            Station {
                x_m: xi * l,
                points,
            }
        })
        .collect();
    HullOffsets::new(stations)
}

/// A stand-in for the C11 hull built only from its published particulars: length, beam,
/// depth and draught as given, a wide flat transom stern and a fine bow with strong flare,
/// and an end-taper fineness solved by bisection so that Cb matches; KG is then set so that
/// GM matches. **Unrepresentative: GM rises on a crest** (+0.05 m for a 3 m crest
/// amidships, where container ships lose GM), so it cannot roll parametrically; it is kept as a
/// test case of the section hydrostatics. **It is not the C11 hull** (whose offsets are not public) and it is never tuned
/// to any roll result. Returns the loaded hull (ρ = 1025 kg/m³).
///
/// # Errors
/// [`HullError::Fit`] if no fineness in [0, 1] reaches the block coefficient, and the errors of
/// [`LoadedHull::with_gm`].
pub fn c11_standin(p: &C11Particulars) -> Result<LoadedHull, HullError> {
    let cb_at = |f: f64| -> Result<f64, HullError> {
        Ok(particulars(
            &hull_for(p, f)?,
            p.draught_m,
            0.0,
            SEA_WATER_DENSITY_KG_M3,
            0.0,
            p.lpp_m,
        )
        .cb)
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    let (c_lo, c_hi) = (cb_at(lo)?, cb_at(hi)?);
    if !((c_lo - p.cb) * (c_hi - p.cb) <= 0.0) {
        return Err(HullError::Fit(
            "the stand-in family cannot reach the requested block coefficient",
        ));
    }
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if (cb_at(mid)? - p.cb) * (c_lo - p.cb) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    LoadedHull::with_gm(
        hull_for(p, 0.5 * (lo + hi))?,
        Perpendiculars::new(0.0, p.lpp_m)?,
        p.draught_m,
        p.gm_m,
        SEA_WATER_DENSITY_KG_M3,
    )
}
