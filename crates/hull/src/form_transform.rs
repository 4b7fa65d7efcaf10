//! Lackenby's systematic variation of a hull form (H. Lackenby, "On the systematic
//! geometrical variation of ship forms", Trans. INA 92, 1950): every transverse section keeps
//! its shape and moves along the length, the aft and the fore body each by its own smooth
//! shift, so that the block coefficient and the LCB reach targets at one draught.
//!
//! In each half body, ξ ∈ [0, 1] is the distance from amidships over that half's length L_h
//! (amidships to the hull's end). A point at ξ moves outward by
//! δx = L_h (1 − ξ)(a + b ξ): the end stays where it is, amidships moves by a L_h (a > 0
//! inserts a parallel middle body of length a (L_aft + L_fore)), and b makes the body fuller
//! (b > 0, sections move towards the end) or finer (b < 0). The map x → x + δx keeps a slope
//! of at least [`MIN_SPACING_RATIO`], so sections never cross or bunch.

use crate::hydrostatics::{Hydrostatics, particulars};
use crate::{HullError, HullGeometry, HullMesh, HullOffsets, Perpendiculars, Station};
use pararoll_numeric::{SEA_WATER_DENSITY_KG_M3, bracketed_root, non_negative, positive};

/// Smallest slope the shift leaves to x → x + δx: a run of stations is never compressed to
/// less than this fraction of its spacing, which bounds b to |b| ≤ 1 − a − this.
pub const MIN_SPACING_RATIO: f64 = 0.1;

/// Tolerance of the shift coefficients b, on which Cb and LCB/Lpp depend with a slope below
/// about 0.3: both are met to about 1e-8 (the tests ask 1e-4).
const COEFFICIENT_TOLERANCE: f64 = 1e-9;

/// A hull whose points can be moved along its length.
pub trait ShiftSections: Hydrostatics + Sized {
    /// The same hull with each point's x (m) replaced by `map(x)`, a strictly increasing map:
    /// stations of offsets move, and so do the vertices of a mesh.
    ///
    /// # Errors
    /// Those of the geometry's own validation, e.g. two stations mapped to one x.
    fn with_x_mapped(&self, map: &dyn Fn(f64) -> f64) -> Result<Self, HullError>;
}

impl ShiftSections for HullOffsets {
    fn with_x_mapped(&self, map: &dyn Fn(f64) -> f64) -> Result<Self, HullError> {
        HullOffsets::new(
            self.stations()
                .iter()
                .map(|s| Station {
                    x_m: map(s.x_m),
                    points: s.points.clone(),
                })
                .collect(),
        )
    }
}

impl ShiftSections for HullMesh {
    fn with_x_mapped(&self, map: &dyn Fn(f64) -> f64) -> Result<Self, HullError> {
        Ok(self.mapped_along_x(map))
    }
}

impl ShiftSections for HullGeometry {
    fn with_x_mapped(&self, map: &dyn Fn(f64) -> f64) -> Result<Self, HullError> {
        Ok(match self {
            Self::Sections(h) => Self::Sections(h.with_x_mapped(map)?),
            Self::Mesh(h) => Self::Mesh(h.with_x_mapped(map)?),
        })
    }
}

/// What a Lackenby transformation is asked to reach, at the draught it is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FormTarget {
    /// Block coefficient ∇/(Lpp B T), in (0, 1].
    pub cb: f64,
    /// LCB forward of the aft perpendicular, m; `None` keeps the hull's LCB/Lpp.
    pub lcb_from_ap_m: Option<f64>,
    /// Length of parallel middle body to insert amidships, m (≥ 0; 0 keeps the midship
    /// section in place). The hull must be prismatic where it crosses amidships, since facets
    /// or station intervals across it are stretched.
    pub parallel_middle_body_added_m: f64,
}

impl FormTarget {
    /// A target block coefficient, keeping LCB/Lpp and the midship section in place.
    pub fn block_coefficient(cb: f64) -> Self {
        Self {
            cb,
            lcb_from_ap_m: None,
            parallel_middle_body_added_m: 0.0,
        }
    }
}

/// The shift of one half body: δx = `half_length_m` (1 − ξ)(`a` + `b` ξ), outward.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfBodyShift {
    /// From amidships to the hull's end, m.
    pub half_length_m: f64,
    /// Outward move of amidships over the half length (the inserted middle body).
    pub a: f64,
    /// Fullness coefficient: > 0 fuller, < 0 finer.
    pub b: f64,
}

impl HalfBodyShift {
    /// Outward shift at ξ ∈ [0, 1], m.
    pub fn shift_m(&self, xi: f64) -> f64 {
        self.half_length_m * (1.0 - xi) * (self.a + self.b * xi)
    }
}

/// The whole shift: amidships and the two half bodies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionShift {
    /// Amidships, m on the hull's x axis (halfway between the perpendiculars).
    pub amidships_x_m: f64,
    /// Aft body (x below amidships).
    pub aft: HalfBodyShift,
    /// Fore body (x at or above amidships).
    pub fore: HalfBodyShift,
}

impl SectionShift {
    /// Where the point at `x_m` moves to, m. Points beyond a hull's ends do not move.
    pub fn map_x_m(&self, x_m: f64) -> f64 {
        let d = x_m - self.amidships_x_m;
        let (half, sign) = if d >= 0.0 {
            (&self.fore, 1.0)
        } else {
            (&self.aft, -1.0)
        };
        let xi = (d.abs() / half.half_length_m).min(1.0);
        x_m + sign * half.shift_m(xi)
    }
}

/// Block coefficient, LCB and volume at one draught.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FormCoefficients {
    /// ∇/(Lpp B T).
    pub cb: f64,
    /// LCB forward of the aft perpendicular, m.
    pub lcb_from_ap_m: f64,
    /// Displaced volume ∇, m³.
    pub volume_m3: f64,
}

/// A transformed hull, the shift that made it, and its coefficients before and after.
#[derive(Debug, Clone, PartialEq)]
pub struct FormTransform<H> {
    /// The transformed hull, in the same axes.
    pub hull: H,
    /// The shift applied.
    pub shift: SectionShift,
    /// Coefficients of the hull given.
    pub before: FormCoefficients,
    /// Coefficients of the transformed hull.
    pub after: FormCoefficients,
}

/// Lackenby's transformation of `hull` to `target` at level draught `draught_m` (m), Lpp and
/// amidships from `perpendiculars`. The aft and fore shift coefficients are solved so that
/// Cb and LCB match (to about 1e-8): for each fore coefficient the aft one that meets Cb,
/// and the fore one that then meets the LCB, both by bracketed root finding.
///
/// # Errors
/// - [`HullError::OutOfRange`]: `cb` not in (0, 1], a negative or non-finite middle body, a
///   draught not > 0.
/// - [`HullError::AgainstGeometry`]: a draught outside the hull's keel and deck; amidships
///   outside the hull; a middle body longer than half the hull; a Cb or an LCB this hull
///   cannot reach with its spacing kept ≥ [`MIN_SPACING_RATIO`], naming the reachable range.
/// - [`HullError::Fit`] if the hull's Cb does not grow with the shift (an unusual section
///   area curve).
pub fn lackenby_transform<H: ShiftSections>(
    hull: &H,
    perpendiculars: Perpendiculars,
    draught_m: f64,
    target: &FormTarget,
) -> Result<FormTransform<H>, HullError> {
    let problem = Problem::new(hull, perpendiculars, draught_m, target)?;
    let before = problem.coefficients_of(hull);
    let lcb_target_m = target.lcb_from_ap_m.unwrap_or(before.lcb_from_ap_m);
    let (b_aft, b_fore) = problem.solve(lcb_target_m)?;
    let shift = problem.shift(b_aft, b_fore);
    let shifted = hull.with_x_mapped(&|x| shift.map_x_m(x))?;
    let after = problem.coefficients_of(&shifted);
    Ok(FormTransform {
        hull: shifted,
        shift,
        before,
        after,
    })
}

/// A validated transformation problem.
struct Problem<'h, H> {
    hull: &'h H,
    perpendiculars: Perpendiculars,
    draught_m: f64,
    cb: f64,
    a: f64,
    aft_half_m: f64,
    fore_half_m: f64,
    b_max: f64,
}

impl<'h, H: ShiftSections> Problem<'h, H> {
    fn new(
        hull: &'h H,
        perpendiculars: Perpendiculars,
        draught_m: f64,
        target: &FormTarget,
    ) -> Result<Self, HullError> {
        let draught_m = positive("draught_m", draught_m)?;
        let open_at_zero = (
            std::ops::Bound::Excluded(0.0),
            std::ops::Bound::Included(1.0),
        );
        pararoll_numeric::in_range("cb", target.cb, open_at_zero, "(0, 1]")?;
        let added = non_negative(
            "parallel_middle_body_added_m",
            target.parallel_middle_body_added_m,
        )?;
        let (keel, top) = (hull.keel_m(), hull.lowest_top_m());
        if !(draught_m > keel && draught_m < top) {
            return Err(HullError::AgainstGeometry {
                name: "draught_m",
                value: draught_m,
                allowed: format!("({keel}, {top}): between the keel and the deck"),
            });
        }
        let (x0, x1) = hull.x_extent_m();
        let mid = perpendiculars.amidships_x_m();
        if !(mid > x0 && mid < x1) {
            return Err(HullError::AgainstGeometry {
                name: "amidships_x_m",
                value: mid,
                allowed: format!("({x0}, {x1}): inside the hull"),
            });
        }
        let (aft_half_m, fore_half_m) = (mid - x0, x1 - mid);
        let a = added / (aft_half_m + fore_half_m);
        if a > 0.5 {
            return Err(HullError::AgainstGeometry {
                name: "parallel_middle_body_added_m",
                value: added,
                allowed: format!("[0, {}]: half the hull's length", 0.5 * (x1 - x0)),
            });
        }
        if let Some(lcb) = target.lcb_from_ap_m {
            pararoll_numeric::in_range("lcb_from_ap_m", lcb, .., "a finite distance, m")?;
        }
        Ok(Self {
            hull,
            perpendiculars,
            draught_m,
            cb: target.cb,
            a,
            aft_half_m,
            fore_half_m,
            b_max: 1.0 - a - MIN_SPACING_RATIO,
        })
    }

    fn shift(&self, b_aft: f64, b_fore: f64) -> SectionShift {
        let half = |half_length_m, b| HalfBodyShift {
            half_length_m,
            a: self.a,
            b,
        };
        SectionShift {
            amidships_x_m: self.perpendiculars.amidships_x_m(),
            aft: half(self.aft_half_m, b_aft),
            fore: half(self.fore_half_m, b_fore),
        }
    }

    fn coefficients_of(&self, hull: &H) -> FormCoefficients {
        let p = particulars(
            hull,
            self.draught_m,
            0.0,
            SEA_WATER_DENSITY_KG_M3,
            self.perpendiculars.aft_x_m(),
            self.perpendiculars.lpp_m(),
        );
        FormCoefficients {
            cb: p.cb,
            lcb_from_ap_m: p.lcb_from_ap_m,
            volume_m3: p.volume_m3,
        }
    }

    /// Cb and LCB (m from AP) of the hull shifted by (b_aft, b_fore); NaN if the shift fails.
    fn evaluate(&self, b_aft: f64, b_fore: f64) -> (f64, f64) {
        let shift = self.shift(b_aft, b_fore);
        match self.hull.with_x_mapped(&|x| shift.map_x_m(x)) {
            Ok(h) => {
                let c = self.coefficients_of(&h);
                (c.cb, c.lcb_from_ap_m)
            }
            Err(_) => (f64::NAN, f64::NAN),
        }
    }

    /// The aft coefficient meeting Cb at `b_fore`, if one lies in [−b_max, b_max].
    fn aft_for_cb(&self, b_fore: f64) -> Option<f64> {
        let m = self.b_max;
        bracketed_root(
            |b| self.evaluate(b, b_fore).0 - self.cb,
            -m,
            m,
            COEFFICIENT_TOLERANCE,
        )
    }

    /// [`Self::aft_for_cb`], or the bound nearest to it when the root lies at or past one
    /// (at the ends of the set that meets Cb, rounding can put it just outside).
    fn aft_for_cb_clamped(&self, b_fore: f64) -> f64 {
        self.aft_for_cb(b_fore).unwrap_or_else(|| {
            if self.evaluate(-self.b_max, b_fore).0 > self.cb {
                -self.b_max
            } else {
                self.b_max
            }
        })
    }

    /// The fore coefficient meeting Cb at `b_aft`.
    fn fore_for_cb(&self, b_aft: f64) -> Option<f64> {
        let m = self.b_max;
        bracketed_root(
            |b| self.evaluate(b_aft, b).0 - self.cb,
            -m,
            m,
            COEFFICIENT_TOLERANCE,
        )
    }

    /// The ends of the set of shifts that meet Cb, as (b_aft, b_fore): the one with the
    /// fore body fullest (LCB furthest forward) and the one with the aft body fullest.
    fn iso_cb_ends(&self) -> Result<[(f64, f64); 2], HullError> {
        let m = self.b_max;
        let (low, high) = (self.evaluate(-m, -m).0, self.evaluate(m, m).0);
        if !(self.cb >= low && self.cb <= high) {
            return Err(HullError::AgainstGeometry {
                name: "cb",
                value: self.cb,
                allowed: format!(
                    "[{low:.4}, {high:.4}]: the block coefficients a Lackenby shift of this hull reaches with station spacing kept >= {MIN_SPACING_RATIO}"
                ),
            });
        }
        let no_root = || HullError::Fit("the hull's Cb does not grow with the Lackenby shift");
        let forward = match self.aft_for_cb(m) {
            Some(b_aft) => (b_aft, m),
            None => (-m, self.fore_for_cb(-m).ok_or_else(no_root)?),
        };
        let aft = match self.fore_for_cb(m) {
            Some(b_fore) => (m, b_fore),
            None => (self.aft_for_cb(-m).ok_or_else(no_root)?, -m),
        };
        Ok([forward, aft])
    }

    fn solve(&self, lcb_target_m: f64) -> Result<(f64, f64), HullError> {
        let [forward, aft] = self.iso_cb_ends()?;
        let lcb_at = |(b_aft, b_fore): (f64, f64)| self.evaluate(b_aft, b_fore).1;
        let (lcb_low, lcb_high) = (lcb_at(aft), lcb_at(forward));
        if !(lcb_target_m >= lcb_low.min(lcb_high) && lcb_target_m <= lcb_low.max(lcb_high)) {
            return Err(HullError::AgainstGeometry {
                name: "lcb_from_ap_m",
                value: lcb_target_m,
                allowed: format!(
                    "[{:.3}, {:.3}] m: the LCBs a Lackenby shift of this hull reaches at Cb {}",
                    lcb_low.min(lcb_high),
                    lcb_low.max(lcb_high),
                    self.cb
                ),
            });
        }
        let b_fore = bracketed_root(
            |b_fore| lcb_at((self.aft_for_cb_clamped(b_fore), b_fore)) - lcb_target_m,
            aft.1.min(forward.1),
            aft.1.max(forward.1),
            COEFFICIENT_TOLERANCE,
        )
        .ok_or(HullError::Fit(
            "the LCB of the Lackenby shift is not continuous at this Cb",
        ))?;
        let b_aft = self.aft_for_cb_clamped(b_fore);
        Ok((b_aft, b_fore))
    }
}
