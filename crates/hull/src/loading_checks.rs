//! Sanity of a loaded hull against its own geometry: the perpendiculars against the hull's
//! length and ends, the keel against the baseline, the draught against the depth, Cb, beam and
//! LCB against physical ranges, and port–starboard symmetry. Each catches a class of input
//! mistakes that otherwise give numbers without meaning: a scale off by 1000 (Lpp far from the
//! hull's length), swapped axes (beam larger than Lpp, an off-centre buoyancy), an origin
//! below the keel, or a hull that is barely wet.

use crate::HullError;
use crate::hydrostatics::{Hydrostatics, Particulars};
use crate::loaded_hull::Perpendiculars;

/// Lpp may lie between these fractions of the hull's length (its extent along x): Lpp is
/// rarely below 0.8 of the length overall, and never above the length of the hull.
pub(crate) const LPP_OVER_LENGTH: (f64, f64) = (0.5, 1.1);

/// How far (as a fraction of the hull's length) a perpendicular may lie beyond the hull's end.
pub(crate) const PERPENDICULAR_OVERHANG: f64 = 0.1;

/// How far below the baseline (as a fraction of the draught) the keel may reach.
pub(crate) const KEEL_BELOW_BASELINE: f64 = 0.05;

/// The smallest immersion (draught above the keel) as a fraction of the depth (keel to the
/// lowest deck point): below it the hull is barely wet and BM = I/∇ is without meaning.
pub(crate) const MIN_DRAUGHT_OVER_DEPTH: f64 = 0.05;

/// The range of the block coefficient ∇/(Lpp B T) of a displacement hull.
pub(crate) const CB_RANGE: (f64, f64) = (0.3, 1.0);

/// The range of the LCB forward of the AP, as fractions of Lpp.
pub(crate) const LCB_OVER_LPP: (f64, f64) = (0.25, 0.75);

/// The largest upright transverse centre of buoyancy, as a fraction of the beam.
pub(crate) const ASYMMETRY_TOLERANCE: f64 = 1e-3;

fn refuse(name: &'static str, value: f64, allowed: String) -> Result<(), HullError> {
    Err(HullError::AgainstGeometry {
        name,
        value,
        allowed,
    })
}

/// The perpendiculars, the keel and the draught against the hull's extent, before any
/// hydrostatics: [`HullError::AgainstGeometry`] naming the first that does not fit.
pub(crate) fn check_extent<H: Hydrostatics + ?Sized>(
    hull: &H,
    perpendiculars: &Perpendiculars,
    draught_m: f64,
) -> Result<(), HullError> {
    let (x0, x1) = hull.x_extent_m();
    let length = x1 - x0;
    let lpp = perpendiculars.lpp_m();
    let (lo, hi) = (LPP_OVER_LENGTH.0 * length, LPP_OVER_LENGTH.1 * length);
    if !(lpp >= lo && lpp <= hi) {
        return refuse(
            "lpp_m",
            lpp,
            format!(
                "[{lo:.3}, {hi:.3}] m: {} to {} times the hull's length {length:.3} m (x from {x0:.3} to {x1:.3} m); check Lpp, the mesh's scale and its axes",
                LPP_OVER_LENGTH.0, LPP_OVER_LENGTH.1
            ),
        );
    }
    let overhang = PERPENDICULAR_OVERHANG * length;
    let (ap, fp) = (perpendiculars.aft_x_m(), perpendiculars.forward_x_m());
    if !(ap >= x0 - overhang) {
        return refuse(
            "aft_perpendicular_x_m",
            ap,
            format!(
                ">= {:.3} m: at most {PERPENDICULAR_OVERHANG} of the hull's length aft of its aft end x = {x0:.3} m",
                x0 - overhang
            ),
        );
    }
    if !(fp <= x1 + overhang) {
        return refuse(
            "aft_perpendicular_x_m",
            ap,
            format!(
                "<= {:.3} m: the forward perpendicular (AP + Lpp = {fp:.3} m) at most {PERPENDICULAR_OVERHANG} of the hull's length forward of its fore end x = {x1:.3} m",
                x1 + overhang - lpp
            ),
        );
    }
    let keel = hull.keel_m();
    let deepest = -KEEL_BELOW_BASELINE * draught_m;
    if !(keel >= deepest) {
        return refuse(
            "keel z_m (the hull's lowest point above the baseline)",
            keel,
            format!(
                ">= {deepest:.3} m: the baseline (z = 0) through the keel, within {KEEL_BELOW_BASELINE} of the draught; check the mesh's origin"
            ),
        );
    }
    let depth = hull.lowest_top_m() - keel;
    let least = keel + MIN_DRAUGHT_OVER_DEPTH * depth;
    if !(draught_m >= least) {
        return refuse(
            "draught_m",
            draught_m,
            format!(
                ">= {least:.3} m: an immersion of at least {MIN_DRAUGHT_OVER_DEPTH} of the depth {depth:.3} m above the keel at z = {keel:.3} m (a barely wet hull has no meaningful BM)"
            ),
        );
    }
    Ok(())
}

/// The calm-water particulars against physical ranges (LCB between the perpendiculars, Cb,
/// beam against Lpp) and the upright centre of buoyancy against the centreline.
pub(crate) fn check_particulars(calm: &Particulars, ycb_m: f64) -> Result<(), HullError> {
    let (a, b) = (LCB_OVER_LPP.0 * calm.lpp_m, LCB_OVER_LPP.1 * calm.lpp_m);
    if !(calm.lcb_from_ap_m >= a && calm.lcb_from_ap_m <= b) {
        return refuse(
            "lcb_from_ap_m",
            calm.lcb_from_ap_m,
            format!(
                "[{a:.3}, {b:.3}] m: {} to {} of Lpp forward of the AP; check the aft perpendicular and the mesh's axes",
                LCB_OVER_LPP.0, LCB_OVER_LPP.1
            ),
        );
    }
    let (lo, hi) = CB_RANGE;
    // Rounding of a box's volume may give Cb a hair above 1.
    if !(calm.cb >= lo && calm.cb <= hi * (1.0 + 1e-9)) {
        return refuse(
            "cb (block coefficient)",
            calm.cb,
            format!(
                "[{lo:.3}, {hi:.3}] for a displacement hull: Cb = ∇/(Lpp B T) = {:.1} m³ / ({:.3} m × {:.3} m × {:.3} m); check Lpp, the draught, the mesh's scale and its axes",
                calm.volume_m3, calm.lpp_m, calm.beam_m, calm.draught_m
            ),
        );
    }
    if !(calm.beam_m <= calm.lpp_m) {
        return refuse(
            "beam_m (waterline breadth)",
            calm.beam_m,
            format!(
                "<= Lpp = {:.3} m: a ship is longer than it is broad; check the mesh's axes",
                calm.lpp_m
            ),
        );
    }
    let allowed_m = ASYMMETRY_TOLERANCE * calm.beam_m;
    if !(ycb_m.abs() <= allowed_m) {
        return Err(HullError::Asymmetric {
            ycb_m,
            allowed_m,
            beam_m: calm.beam_m,
        });
    }
    Ok(())
}
