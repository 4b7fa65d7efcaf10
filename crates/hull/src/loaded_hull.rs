//! A hull at a loading condition: equilibrium with free sinkage and trim, GZ, GM in waves.
//! One implementation for every [`Hydrostatics`] (sections or mesh).

use crate::HullError;
use crate::hydrostatics::{FreeSurface, Hydrostatics, Immersion, Particulars, particulars_and_ycb};
use crate::loading_checks::{check_extent, check_particulars};
use crate::offsets::HullOffsets;
use pararoll_numeric::{at_least, count_within, finite, in_range, positive};

/// A regular wave along the hull (head or following seas): η(x) = (H/2) cos(2π(x − x_c)/λ), m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegularWave {
    /// Wave length λ, m.
    pub length_m: f64,
    /// Height H (crest to trough), m.
    pub height_m: f64,
    /// Crest position x_c on the hull's x axis, m.
    pub crest_x_m: f64,
}

/// The most points one curve of [`LoadedHull::gz_curve`] or [`LoadedHull::delta_gm_curve`] may
/// ask for, each a hydrostatic solve: 10 000 (a 0.01° step over 0–100° of heel). The CLI and
/// the Python package refuse larger requests with this number before any work.
pub const MAX_CURVE_POINTS: usize = 10_000;

/// Refuses more than [`MAX_CURVE_POINTS`] points in the argument `name`.
fn check_curve_points(name: &'static str, points: usize) -> Result<(), HullError> {
    count_within(
        name,
        points,
        ..=MAX_CURVE_POINTS,
        "at most MAX_CURVE_POINTS = 10000 points per curve",
    )?;
    Ok(())
}

/// The steepest regular wave taken, H/λ = 1/7: the limiting steepness of a Stokes wave in
/// deep water (Michell 1893), beyond which a wave breaks. GM and GZ in waves refuse steeper.
pub const MAX_WAVE_STEEPNESS: f64 = 1.0 / 7.0;

impl RegularWave {
    /// A regular wave of length `length_m` (m), height `height_m` (m, crest to trough) with
    /// its crest at `crest_x_m` (m on the hull's x axis), checked as [`RegularWave::check`].
    ///
    /// # Errors
    /// As [`RegularWave::check`].
    pub fn new(length_m: f64, height_m: f64, crest_x_m: f64) -> Result<Self, HullError> {
        let wave = Self {
            length_m,
            height_m,
            crest_x_m,
        };
        wave.check()?;
        Ok(wave)
    }

    /// Checks the wave (its fields are public, so every use in waves checks it again).
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for a length not > 0, a height not >= 0, a non-finite crest
    /// position, or a steepness H/λ above [`MAX_WAVE_STEEPNESS`] (1/7).
    pub fn check(&self) -> Result<(), HullError> {
        positive("wave length_m", self.length_m)?;
        at_least(
            "wave height_m",
            self.height_m,
            0.0,
            "[0, inf) m (crest to trough)",
        )?;
        finite("wave crest_x_m", self.crest_x_m)?;
        let steepness = self.height_m / self.length_m;
        in_range(
            "wave steepness height_m/length_m",
            steepness,
            ..=MAX_WAVE_STEEPNESS,
            "[0, 1/7]: a regular wave breaks beyond H/λ = 1/7",
        )?;
        Ok(())
    }

    /// Elevation at x, m.
    pub fn elevation_m(&self, x_m: f64) -> f64 {
        0.5 * self.height_m * (std::f64::consts::TAU * (x_m - self.crest_x_m) / self.length_m).cos()
    }
}

/// Where the perpendiculars are: the aft perpendicular on the hull's x axis and the length
/// between perpendiculars. Cb, amidships (the ΔGM curve's reference, p2 Fig 4), Grim's
/// effective-wave length and the Froude number all use Lpp, never the span of the geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Perpendiculars {
    aft_x_m: f64,
    lpp_m: f64,
}

impl Perpendiculars {
    /// The aft perpendicular at `aft_x_m` (m, hull x axis) and Lpp `lpp_m` (m).
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for a non-finite `aft_x_m` or an `lpp_m` not > 0.
    pub fn new(aft_x_m: f64, lpp_m: f64) -> Result<Self, HullError> {
        Ok(Self {
            aft_x_m: finite("aft_perpendicular_x_m", aft_x_m)?,
            lpp_m: positive("lpp_m", lpp_m)?,
        })
    }

    /// Aft perpendicular, m on the hull's x axis.
    pub fn aft_x_m(&self) -> f64 {
        self.aft_x_m
    }

    /// Forward perpendicular, m on the hull's x axis.
    pub fn forward_x_m(&self) -> f64 {
        self.aft_x_m + self.lpp_m
    }

    /// Amidships (halfway between the perpendiculars), m on the hull's x axis.
    pub fn amidships_x_m(&self) -> f64 {
        self.aft_x_m + 0.5 * self.lpp_m
    }

    /// Length between perpendiculars, m.
    pub fn lpp_m(&self) -> f64 {
        self.lpp_m
    }
}

/// The hull floating at a level draught with a given KG, in water of a given density:
/// displacement and LCG follow from the upright level draught (the ship floats level in calm
/// water). `H` is the geometry: [`HullOffsets`] (the default) or [`crate::HullMesh`].
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedHull<H = HullOffsets> {
    hull: H,
    perpendiculars: Perpendiculars,
    kg_m: f64,
    rho_kg_m3: f64,
    calm: Particulars,
}

/// Heel used for GM in waves: GM = GZ(φ)/sin φ at φ = 2°, as p2 §2 computes it.
pub const GM_PROBE_HEEL_DEG: f64 = 2.0;

impl<H: Hydrostatics> LoadedHull<H> {
    /// `hull` at level draught `draught_m` (m) with KG `kg_m` (m above baseline) in water of
    /// density `rho_kg_m3` (kg/m³), with its perpendiculars.
    ///
    /// The loading is checked against the hull's own geometry, so that a wrong scale, axis
    /// order, origin or Lpp is refused rather than giving numbers without meaning:
    /// - Lpp within 0.5 to 1.1 times the hull's length (its extent along x), and each
    ///   perpendicular at most 0.1 of that length beyond the hull's end;
    /// - the keel (the hull's lowest point) no deeper than 0.05 T below the baseline z = 0;
    /// - an immersion T − z_keel of at least 0.05 of the depth (keel to the lowest deck point);
    /// - Cb = ∇/(Lpp B T) within [0.3, 1.0], the waterline beam at most Lpp, and the LCB
    ///   within 0.25 to 0.75 of Lpp forward of the AP;
    /// - port–starboard symmetry: the upright centre of buoyancy within 0.001 B of y = 0
    ///   (BM is taken about the centreline, and GZ upright must be 0).
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for a draught not > 0 (or at or above the lowest deck point),
    /// a non-finite KG or a density not > 0; [`HullError::AgainstGeometry`] naming the first
    /// check above that fails, with its range for this hull; [`HullError::Asymmetric`] for a
    /// hull that is not symmetric about y = 0.
    pub fn new(
        hull: H,
        perpendiculars: Perpendiculars,
        draught_m: f64,
        kg_m: f64,
        rho_kg_m3: f64,
    ) -> Result<Self, HullError> {
        let t = positive("draught_m", draught_m)?;
        if t >= hull.lowest_top_m() {
            return Err(HullError::OutOfRange {
                name: "draught_m",
                value: t,
                allowed: "below the lowest deck point",
            });
        }
        let kg = finite("kg_m", kg_m)?;
        let rho = positive("rho_kg_m3", rho_kg_m3)?;
        check_extent(&hull, &perpendiculars, t)?;
        let (calm, ycb_m) = particulars_and_ycb(
            &hull,
            t,
            kg,
            rho,
            perpendiculars.aft_x_m,
            perpendiculars.lpp_m,
        );
        if !(calm.volume_m3 > 0.0) {
            return Err(HullError::OutOfRange {
                name: "draught_m",
                value: t,
                allowed: "a draught that immerses the hull",
            });
        }
        check_particulars(&calm, ycb_m)?;
        Ok(Self {
            hull,
            perpendiculars,
            kg_m: kg,
            rho_kg_m3: rho,
            calm,
        })
    }

    /// A hull loaded so that its calm-water GM is `gm_m` (m; KG = KM − GM).
    ///
    /// # Errors
    /// As [`LoadedHull::new`].
    pub fn with_gm(
        hull: H,
        perpendiculars: Perpendiculars,
        draught_m: f64,
        gm_m: f64,
        rho_kg_m3: f64,
    ) -> Result<Self, HullError> {
        let t = positive("draught_m", draught_m)?;
        let gm = finite("gm_m", gm_m)?;
        // One pass of the hydrostatics: KM does not depend on KG, so the particulars at
        // KG = 0 give KG = KM − GM, and only GM changes with it.
        let at_keel = Self::new(hull, perpendiculars, t, 0.0, rho_kg_m3)?;
        let kg = at_keel.calm.km_m - gm;
        Ok(Self {
            kg_m: kg,
            calm: Particulars {
                gm_m: gm,
                ..at_keel.calm
            },
            ..at_keel
        })
    }

    /// The geometry.
    pub fn hull(&self) -> &H {
        &self.hull
    }

    /// The perpendiculars.
    pub fn perpendiculars(&self) -> Perpendiculars {
        self.perpendiculars
    }

    /// Calm-water upright particulars.
    pub fn particulars(&self) -> Particulars {
        self.calm
    }

    /// KG, m.
    pub fn kg_m(&self) -> f64 {
        self.kg_m
    }

    /// Water density, kg/m³.
    pub fn rho_kg_m3(&self) -> f64 {
        self.rho_kg_m3
    }

    /// The floating position (sinkage and trim) at heel `heel_rad` in `wave`, with the same
    /// displacement and LCB = LCG as upright in calm water, by damped Newton from `start`
    /// (ζ0 at the LCG, θ).
    fn solve(
        &self,
        heel_rad: f64,
        wave: Option<RegularWave>,
        start: (f64, f64),
    ) -> Result<(FreeSurface, Immersion), HullError> {
        let (x0, x1) = self.hull.x_extent_m();
        let eq = Equilibrium {
            hull: &self.hull,
            heel_rad,
            wave,
            target: self.calm.volume_m3,
            lcg: self.calm.lcb_m,
            length: x1 - x0,
        };
        let (mut z0, mut th) = start;
        let (mut r, mut im, mut w) = eq.residual(z0, th);
        for _ in 0..60 {
            let norm = r[0].hypot(r[1]);
            if norm < 1e-11 {
                return Ok((w, im));
            }
            let j = eq.jacobian(&im, r, z0, th);
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if !(det.abs() > 0.0) || !det.is_finite() {
                return Err(HullError::NoEquilibrium {
                    heel_deg: heel_rad.to_degrees(),
                    reason: "singular Jacobian (the waterline left the hull)",
                });
            }
            let sz = -(r[0] * j[1][1] - r[1] * j[0][1]) / det;
            let st = -(j[0][0] * r[1] - j[1][0] * r[0]) / det;
            // Backtracking: halve the step until the residual falls.
            let mut lambda = 1.0;
            loop {
                let (rn, imn, wn) = eq.residual(z0 + lambda * sz, th + lambda * st);
                if rn[0].hypot(rn[1]) < norm || lambda < 1e-4 {
                    z0 += lambda * sz;
                    th += lambda * st;
                    r = rn;
                    im = imn;
                    w = wn;
                    break;
                }
                lambda *= 0.5;
            }
        }
        if r[0].hypot(r[1]) < 1e-8 {
            return Ok((w, im));
        }
        Err(HullError::NoEquilibrium {
            heel_deg: heel_rad.to_degrees(),
            reason: "Newton did not converge in 60 iterations",
        })
    }

    /// GZ (m) at heel `heel_rad` with free sinkage and trim, in calm water or in `wave`.
    /// GZ = y_B cos φ + z_B sin φ − KG sin φ, positive when righting.
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for a heel that is not finite or outside [−π, π] (±180°), or
    /// a wave that fails
    /// [`RegularWave::check`] (steeper than H/λ = 1/7, a negative height, …);
    /// [`HullError::NoEquilibrium`] when no floating position exists (e.g. the hull is swamped).
    pub fn gz_m(&self, heel_rad: f64, wave: Option<&RegularWave>) -> Result<f64, HullError> {
        self.gz_from(heel_rad, wave, None).map(|(gz, _)| gz)
    }

    fn gz_from(
        &self,
        heel_rad: f64,
        wave: Option<&RegularWave>,
        start: Option<(f64, f64)>,
    ) -> Result<(f64, (f64, f64)), HullError> {
        let heel_rad = finite("heel_rad", heel_rad)?;
        let pi = std::f64::consts::PI;
        in_range("heel_rad", heel_rad, -pi..=pi, "[-pi, pi] rad (±180°)")?;
        if let Some(w) = wave {
            w.check()?;
        }
        let start = start.unwrap_or((self.calm.draught_m * heel_rad.cos(), 0.0));
        let (w, im) = self.solve(heel_rad, wave.copied(), start)?;
        let (s, c) = heel_rad.sin_cos();
        Ok((
            im.ycb_m() * c + im.kb_m() * s - self.kg_m * s,
            (w.zeta0_m, w.trim_rad),
        ))
    }

    /// The GZ curve at heel angles `heels_rad` (each solve starts from the previous one), m.
    ///
    /// # Errors
    /// As [`LoadedHull::gz_m`]; [`HullError::OutOfRange`] for more than [`MAX_CURVE_POINTS`]
    /// heels, before any solve.
    pub fn gz_curve(
        &self,
        heels_rad: &[f64],
        wave: Option<&RegularWave>,
    ) -> Result<Vec<f64>, HullError> {
        check_curve_points("heels_rad", heels_rad.len())?;
        // Each solve starts from the previous heel's position, extrapolated linearly through
        // the one before (a secant predictor).
        let mut previous: Vec<(f64, (f64, f64))> = Vec::new();
        heels_rad
            .iter()
            .map(|&h| {
                let start = match previous[..] {
                    [.., (h0, s0), (h1, s1)] if (h1 - h0).abs() > 0.0 => {
                        let r = (h - h1) / (h1 - h0);
                        Some((s1.0 + r * (s1.0 - s0.0), s1.1 + r * (s1.1 - s0.1)))
                    }
                    [.., (_, s1)] => Some(s1),
                    [] => None,
                };
                let (gz, s) = self.gz_from(h, wave, start)?;
                previous.push((h, s));
                Ok(gz)
            })
            .collect()
    }

    /// GM in `wave` (or calm water) as GZ(2°)/sin 2°, m.
    ///
    /// # Errors
    /// As [`LoadedHull::gz_m`].
    pub fn gm_m(&self, wave: Option<&RegularWave>) -> Result<f64, HullError> {
        let heel = GM_PROBE_HEEL_DEG.to_radians();
        Ok(self.gz_m(heel, wave)? / heel.sin())
    }

    /// ΔGM = GM(wave) − GM(calm) against the effective-wave elevation amidships (halfway
    /// between the perpendiculars), the way p2 Fig 4 defines it: for elevation a > 0 a wave of
    /// height 2a (length `length_m`) with a trough amidships; for a < 0 a crest amidships.
    /// Returns (a, ΔGM) pairs, m.
    ///
    /// # Errors
    /// As [`LoadedHull::gz_m`], and [`HullError::OutOfRange`] for a wave length not > 0, a
    /// non-finite elevation, an elevation whose wave (height 2|a|) is steeper than
    /// H/λ = 1/7, or more than [`MAX_CURVE_POINTS`] elevations (before any solve).
    pub fn delta_gm_curve(
        &self,
        elevations_m: &[f64],
        length_m: f64,
    ) -> Result<Vec<(f64, f64)>, HullError> {
        check_curve_points("elevations_m", elevations_m.len())?;
        let lambda = positive("length_m", length_m)?;
        let calm = self.gm_m(None)?;
        let mid = self.perpendiculars.amidships_x_m();
        elevations_m
            .iter()
            .map(|&a| {
                let a = finite("elevation_m", a)?;
                if a == 0.0 {
                    return Ok((a, 0.0));
                }
                let crest = if a > 0.0 { mid + 0.5 * lambda } else { mid };
                let wave = RegularWave {
                    length_m: lambda,
                    height_m: 2.0 * a.abs(),
                    crest_x_m: crest,
                };
                Ok((a, self.gm_m(Some(&wave))? - calm))
            })
            .collect()
    }
}

/// The floating-position problem of [`LoadedHull`]'s Newton solve: at heel `heel_rad` in
/// `wave`, the displacement `target` (m³) with its centre at `lcg` (m), moments scaled by
/// the hull's `length` (m).
struct Equilibrium<'a, H> {
    hull: &'a H,
    heel_rad: f64,
    wave: Option<RegularWave>,
    target: f64,
    lcg: f64,
    length: f64,
}

impl<H: Hydrostatics> Equilibrium<'_, H> {
    /// The scaled residuals (volume, longitudinal moment) at sinkage `z0` (m at the LCG) and
    /// trim `th` (rad), with the immersion and the free surface there.
    fn residual(&self, z0: f64, th: f64) -> ([f64; 2], Immersion, FreeSurface) {
        let (target, lcg, length) = (self.target, self.lcg, self.length);
        let w = FreeSurface {
            heel_rad: self.heel_rad,
            zeta0_m: z0,
            trim_rad: th,
            x_ref_m: lcg,
            wave: self.wave,
        };
        let im = self.hull.immersion(&w);
        (
            [
                (im.volume_m3 - target) / target,
                (im.moment_x_m4 - lcg * im.volume_m3) / (target * length),
            ],
            im,
            w,
        )
    }

    /// The residuals' Jacobian in (z0, th) at residual `r`: from the immersion's own
    /// derivatives when it has them, else by forward differences (10⁻⁴ m, 10⁻⁷ rad).
    fn jacobian(&self, im: &Immersion, r: [f64; 2], z0: f64, th: f64) -> [[f64; 2]; 2] {
        let (target, lcg, length) = (self.target, self.lcg, self.length);
        match im.jacobian {
            Some(d) => [
                [d[0][0] / target, d[0][1] / target],
                [
                    (d[1][0] - lcg * d[0][0]) / (target * length),
                    (d[1][1] - lcg * d[0][1]) / (target * length),
                ],
            ],
            None => {
                let (dz, dt) = (1e-4, 1e-7);
                let (rz, _, _) = self.residual(z0 + dz, th);
                let (rt, _, _) = self.residual(z0, th + dt);
                [
                    [(rz[0] - r[0]) / dz, (rt[0] - r[0]) / dt],
                    [(rz[1] - r[1]) / dz, (rt[1] - r[1]) / dt],
                ]
            }
        }
    }
}
