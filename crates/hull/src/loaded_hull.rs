//! A hull at a loading condition: equilibrium with free sinkage and trim, GZ, GM in waves.

use crate::HullError;
use crate::error::{finite, positive};
use crate::hydrostatics::{Immersion, Particulars, Waterline, immersion, particulars};
use crate::offsets::HullOffsets;

/// A regular wave along the hull (head or following seas): η(x) = (H/2) cos(2π(x − x_c)/λ), m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegularWave {
    /// Wave length λ, m.
    pub length_m: f64,
    /// Height H (crest to trough), m.
    pub height_m: f64,
    /// Crest position x_c on the station axis, m.
    pub crest_x_m: f64,
}

impl RegularWave {
    /// Elevation at x, m.
    pub fn elevation_m(&self, x_m: f64) -> f64 {
        0.5 * self.height_m * (std::f64::consts::TAU * (x_m - self.crest_x_m) / self.length_m).cos()
    }
}

/// The hull floating at a draught with a given KG, in water of a given density: displacement
/// and LCG follow from the upright level draught (the ship floats level in calm water).
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedHull {
    hull: HullOffsets,
    kg_m: f64,
    rho_kg_m3: f64,
    calm: Particulars,
}

/// Heel used for GM in waves: GM = GZ(φ)/sin φ at φ = 2°, as p2 §2 computes it.
pub const GM_PROBE_HEEL_DEG: f64 = 2.0;

impl LoadedHull {
    /// `hull` at level draught `draught_m` (m) with KG `kg_m` (m above baseline) in water of
    /// density `rho_kg_m3`.
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for a draught not > 0 (or above the deepest station point),
    /// a non-finite KG or a density not > 0.
    pub fn new(
        hull: HullOffsets,
        draught_m: f64,
        kg_m: f64,
        rho_kg_m3: f64,
    ) -> Result<Self, HullError> {
        let t = positive("draught_m", draught_m)?;
        let top = hull
            .stations()
            .iter()
            .map(|s| s.points[s.points.len() - 1].0)
            .fold(f64::INFINITY, f64::min);
        if t >= top {
            return Err(HullError::OutOfRange {
                name: "draught_m",
                value: t,
                allowed: "below the lowest deck point",
            });
        }
        let kg = finite("kg_m", kg_m)?;
        let rho = positive("rho_kg_m3", rho_kg_m3)?;
        let calm = particulars(&hull, t, kg, rho);
        if !(calm.volume_m3 > 0.0) {
            return Err(HullError::OutOfRange {
                name: "draught_m",
                value: t,
                allowed: "a draught that immerses the hull",
            });
        }
        Ok(Self {
            hull,
            kg_m: kg,
            rho_kg_m3: rho,
            calm,
        })
    }

    /// A hull loaded so that its calm-water GM is `gm_m` (KG = KM − GM).
    ///
    /// # Errors
    /// As [`LoadedHull::new`].
    pub fn with_gm(
        hull: HullOffsets,
        draught_m: f64,
        gm_m: f64,
        rho_kg_m3: f64,
    ) -> Result<Self, HullError> {
        let p = particulars(
            &hull,
            positive("draught_m", draught_m)?,
            0.0,
            positive("rho_kg_m3", rho_kg_m3)?,
        );
        Self::new(hull, draught_m, p.km_m - finite("gm_m", gm_m)?, rho_kg_m3)
    }

    /// The offsets.
    pub fn hull(&self) -> &HullOffsets {
        &self.hull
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

    fn solve(
        &self,
        heel_rad: f64,
        eta: &dyn Fn(f64) -> f64,
        start: (f64, f64),
    ) -> Result<(Waterline, Immersion), HullError> {
        let target = self.calm.volume_m3;
        let lcg = self.calm.lcb_m;
        let length = self.hull.length_m();
        let residual = |z0: f64, th: f64| -> ([f64; 2], Immersion, Waterline) {
            let w = Waterline {
                heel_rad,
                zeta0: z0,
                trim: th,
                x_ref: lcg,
            };
            let im = immersion(&self.hull, &w, eta);
            (
                [
                    (im.volume - target) / target,
                    (im.moment_x - lcg * im.volume) / (target * length),
                ],
                im,
                w,
            )
        };
        let (mut z0, mut th) = start;
        let (mut r, mut im, mut w) = residual(z0, th);
        for _ in 0..60 {
            let norm = r[0].hypot(r[1]);
            if norm < 1e-11 {
                return Ok((w, im));
            }
            let (dz, dt) = (1e-4, 1e-7);
            let (rz, _, _) = residual(z0 + dz, th);
            let (rt, _, _) = residual(z0, th + dt);
            let j = [
                [(rz[0] - r[0]) / dz, (rt[0] - r[0]) / dt],
                [(rz[1] - r[1]) / dz, (rt[1] - r[1]) / dt],
            ];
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
                let (rn, imn, wn) = residual(z0 + lambda * sz, th + lambda * st);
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
    /// [`HullError::NoEquilibrium`] when no floating position exists (e.g. the hull is
    /// swamped).
    pub fn gz_m(&self, heel_rad: f64, wave: Option<&RegularWave>) -> Result<f64, HullError> {
        self.gz_from(heel_rad, wave, None).map(|(gz, _)| gz)
    }

    fn gz_from(
        &self,
        heel_rad: f64,
        wave: Option<&RegularWave>,
        start: Option<(f64, f64)>,
    ) -> Result<(f64, (f64, f64)), HullError> {
        let eta = |x: f64| wave.map_or(0.0, |w| w.elevation_m(x));
        let start = start.unwrap_or((self.calm.draught_m * heel_rad.cos(), 0.0));
        let (w, im) = self.solve(heel_rad, &eta, start)?;
        let (s, c) = heel_rad.sin_cos();
        Ok((
            im.ycb() * c + im.kb() * s - self.kg_m * s,
            (w.zeta0, w.trim),
        ))
    }

    /// The GZ curve at heel angles `heels_rad` (each solve starts from the previous one), m.
    ///
    /// # Errors
    /// As [`LoadedHull::gz_m`].
    pub fn gz_curve(
        &self,
        heels_rad: &[f64],
        wave: Option<&RegularWave>,
    ) -> Result<Vec<f64>, HullError> {
        let mut start = None;
        heels_rad
            .iter()
            .map(|&h| {
                let (gz, s) = self.gz_from(h, wave, start)?;
                start = Some(s);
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

    /// ΔGM = GM(wave) − GM(calm) against the effective-wave elevation at amidships, the way
    /// p2 Fig 4 defines it: for elevation a > 0 a wave of height 2a (length `length_m`) with a
    /// trough amidships; for a < 0 a crest amidships. Returns (a, ΔGM) pairs, m.
    ///
    /// # Errors
    /// As [`LoadedHull::gz_m`], and [`HullError::OutOfRange`] for a wave length not > 0.
    pub fn delta_gm_curve(
        &self,
        elevations_m: &[f64],
        length_m: f64,
    ) -> Result<Vec<(f64, f64)>, HullError> {
        let lambda = positive("length_m", length_m)?;
        let calm = self.gm_m(None)?;
        let st = self.hull.stations();
        let mid = 0.5 * (st[0].x_m + st[st.len() - 1].x_m);
        elevations_m
            .iter()
            .map(|&a| {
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
