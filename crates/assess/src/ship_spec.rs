//! `[ship]` of an assessment: the restoring source (a hull as offsets or a mesh, GZ and ΔGM
//! tables, or the polynomials γ and ρ of p2 eqs 18–19), the loading, the roll period and
//! damping, the speed and the heading. It is read from the file's `[ship]` table and checked
//! once, each field named by its path in the file; a [`ShipSpec`] cannot hold a value out of
//! its range.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::AssessError;
use crate::field_check::check;
use crate::roll_ship::{MAX_GM_M, MAX_LPP_M, MAX_ROLL_PERIOD_S};

/// The `[ship]` table as written (docs/assess.md), before its check.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ShipToml {
    /// Offsets CSV of the hull (docs/hull.md), relative to the assessment file.
    pub(crate) offsets: Option<PathBuf>,
    /// STL mesh of the hull (ASCII or binary, optionally gzip), relative to the assessment file.
    pub(crate) mesh: Option<PathBuf>,
    /// Which file axes become the hull's x, y, z, e.g. `x,-y,z` (default `x,y,z`).
    pub(crate) mesh_axes: Option<String>,
    /// Mesh scale, file units → m: one factor or one per hull axis (default 1).
    pub(crate) mesh_scale: Option<MeshScale>,
    /// Hull-frame point (after scaling), m, that becomes the origin (default 0); exactly 3
    /// values.
    #[serde(
        default,
        deserialize_with = "pararoll_numeric::exact_length::option_array"
    )]
    pub(crate) mesh_origin_m: Option<[f64; 3]>,
    /// Block coefficient to transform the hull to before loading, by Lackenby's method
    /// (`pararoll_hull::lackenby_transform`: sections move along the length, LCB/Lpp and the
    /// midship section kept), at `draught_m`; with a hull only. E.g. 0.562 takes the DTC's
    /// lines (Cb 0.661) to the C11's fullness.
    pub(crate) lackenby_cb: Option<f64>,
    /// Length between perpendiculars, m (Grim's effective wave, Froude number); required.
    pub(crate) lpp_m: Option<f64>,
    /// x of the aft perpendicular in hull axes, m (default 0; with a hull only).
    pub(crate) aft_perpendicular_x_m: Option<f64>,
    /// Draught, m (with a hull only).
    pub(crate) draught_m: Option<f64>,
    /// Calm-water metacentric height, m (or `kg_m` with a hull).
    pub(crate) gm_m: Option<f64>,
    /// Height of the centre of gravity above the baseline, m (with a hull, instead of `gm_m`).
    pub(crate) kg_m: Option<f64>,
    /// GZ table `[heel_deg, gz_m]` rows, fitted by γ (p2 eq 18); without a hull.
    #[serde(
        default,
        deserialize_with = "pararoll_numeric::exact_length::option_rows"
    )]
    pub(crate) gz_table: Option<Vec<[f64; 2]>>,
    /// ΔGM table `[elevation_m, dgm_m]` rows, fitted by ρ (p2 eq 19); without a hull.
    #[serde(
        default,
        deserialize_with = "pararoll_numeric::exact_length::option_rows"
    )]
    pub(crate) dgm_table: Option<Vec<[f64; 2]>>,
    /// γ1, γ3, γ5, γ7, γ9 of GZ/GM (p2 eq 18, φ in rad); without a hull.
    pub(crate) gamma: Option<Vec<f64>>,
    /// ρ1, ρ2, … of ΔGM in m against the effective elevation in m (p2 eq 19); without a hull.
    pub(crate) rho: Option<Vec<f64>>,
    /// Natural roll period, s (ω0 = 2π/T).
    pub(crate) roll_period_s: f64,
    /// Linear roll damping β1, 1/s (p2 eq 18).
    pub(crate) beta1: f64,
    /// Cubic roll damping β3, s/rad² (p2 eq 18).
    pub(crate) beta3: f64,
    /// Ship speed, m/s (default 0).
    #[serde(default)]
    pub(crate) speed_m_s: f64,
    /// Heading from the wave direction, deg: 180 head seas (default), 0 following.
    #[serde(default = "head_seas")]
    pub(crate) heading_deg: f64,
}

/// `ship.mesh_scale`: one factor for all axes, or `[x, y, z]` (an affine stretch; a negative
/// factor mirrors its axis). A list of any other length is refused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MeshScale {
    /// The same factor on every axis.
    Uniform(f64),
    /// One factor per hull axis.
    PerAxis([f64; 3]),
}

impl<'de> Deserialize<'de> for MeshScale {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            One(f64),
            Many(Vec<f64>),
        }
        match Raw::deserialize(d) {
            Ok(Raw::One(s)) => Ok(Self::Uniform(s)),
            Ok(Raw::Many(v)) => match <[f64; 3]>::try_from(v) {
                Ok(a) => Ok(Self::PerAxis(a)),
                Err(v) => Err(serde::de::Error::custom(format!(
                    "{} values: allowed one factor or exactly 3 (x, y, z)",
                    v.len()
                ))),
            },
            Err(_) => Err(serde::de::Error::custom(
                "allowed one factor or a list of exactly 3 (x, y, z)",
            )),
        }
    }
}

fn head_seas() -> f64 {
    180.0
}

/// `[ship]`, checked: Lpp in (0, 1000] m, GM in (0, 100] m, the draught and KG positive, the aft
/// perpendicular finite, the roll period in [1, 600] s, β1 in [0, 10] 1/s, β3 and the speed ≥ 0
/// and the heading in [0, 360]° but not beam seas. Whether the restoring
/// sources fit together (a hull or tables or polynomials, not two) is checked by
/// [`ShipSpec::roll_ship`], which builds the ship from them. Made only by
/// [`ShipSpec::from_assessment_toml`] or as part of an [`crate::Assessment`].
#[derive(Debug, Clone, PartialEq)]
pub struct ShipSpec(ShipToml);

/// An assessment file read for its `[ship]` table alone: the other tables of an assessment are
/// not read, and any other table is refused (a typo is not ignored).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ShipOnly {
    ship: ShipToml,
    #[serde(rename = "sea_states")]
    _sea_states: Option<toml::Value>,
    #[serde(rename = "scatter")]
    _scatter: Option<toml::Value>,
    #[serde(rename = "analysis")]
    _analysis: Option<toml::Value>,
}

impl ShipSpec {
    /// Checks the `[ship]` table's numeric fields, named `ship.…`.
    pub(crate) fn check(s: ShipToml) -> Result<Self, AssessError> {
        // Lpp and GM in the roll model's ship's domain (RollShipParams): ships, not arbitrary
        // numbers.
        for (name, value, max, allowed) in [
            ("ship.lpp_m", s.lpp_m, MAX_LPP_M, "(0, 1000] m"),
            ("ship.draught_m", s.draught_m, f64::INFINITY, "(0, inf) m"),
            ("ship.gm_m", s.gm_m, MAX_GM_M, "(0, 100] m"),
            ("ship.kg_m", s.kg_m, f64::INFINITY, "(0, inf) m"),
        ] {
            if let Some(v) = value {
                check(name, v, v > 0.0 && v <= max, allowed)?;
            }
        }
        if let Some(v) = s.aft_perpendicular_x_m {
            check(
                "ship.aft_perpendicular_x_m",
                v,
                v.is_finite(),
                "any finite m",
            )?;
        }
        // Tighter than the roll model's ship, because an assessment's Monte Carlo steps at p2's
        // dt = 0.001 s: below 1 s the step would resolve a roll period by fewer than 1000 steps,
        // and a damping above 10/s decays within 100 steps; there Euler–Maruyama, not the
        // ship, would decide the result.
        check(
            "ship.roll_period_s",
            s.roll_period_s,
            (1.0..=MAX_ROLL_PERIOD_S).contains(&s.roll_period_s),
            "[1, 600] s (ships roll in 5–60 s)",
        )?;
        check(
            "ship.beta1",
            s.beta1,
            (0.0..=10.0).contains(&s.beta1),
            "[0, 10] 1/s (ships: 0.001–0.1)",
        )?;
        check("ship.beta3", s.beta3, s.beta3 >= 0.0, "[0, inf) s/rad^2")?;
        check(
            "ship.speed_m_s",
            s.speed_m_s,
            s.speed_m_s >= 0.0,
            "[0, inf) m/s",
        )?;
        check(
            "ship.heading_deg",
            s.heading_deg,
            (0.0..=360.0).contains(&s.heading_deg),
            "[0, 360] deg",
        )?;
        check(
            "ship.heading_deg",
            s.heading_deg,
            s.heading_deg.to_radians().cos().abs() >= pararoll_spectra::BEAM_SEAS_COS,
            "a heading other than 90 or 270 deg (beam seas: Grim's effective wave vanishes, so \
             there is no parametric excitation to assess)",
        )?;
        Ok(Self(s))
    }

    /// The `[ship]` table of an assessment file (docs/assess.md), checked; the file's other
    /// tables are not read, so a file without sea states serves (`pararoll threshold`).
    ///
    /// # Errors
    /// [`AssessError::Toml`] for text whose `[ship]` is not a valid table (unknown or missing
    /// fields, wrong types, with the line); [`AssessError::Config`] for a value out of its
    /// range, named `ship.…`.
    pub fn from_assessment_toml(text: &str) -> Result<Self, AssessError> {
        crate::reject_non_finite(text)?;
        let only: ShipOnly = toml::from_str(text).map_err(|e| AssessError::Toml(e.to_string()))?;
        Self::check(only.ship)
    }

    /// The fields as written, for the crate's builders of the ship.
    pub(crate) fn fields(&self) -> &ShipToml {
        &self.0
    }

    /// `ship.offsets`: the offsets CSV of the hull, relative to the assessment file.
    pub fn offsets(&self) -> Option<&Path> {
        self.0.offsets.as_deref()
    }

    /// `ship.mesh`: the STL mesh of the hull, relative to the assessment file.
    pub fn mesh(&self) -> Option<&Path> {
        self.0.mesh.as_deref()
    }

    /// `ship.lpp_m`: the length between perpendiculars, m.
    pub fn lpp_m(&self) -> Option<f64> {
        self.0.lpp_m
    }

    /// `ship.draught_m`: the draught, m (with a hull).
    pub fn draught_m(&self) -> Option<f64> {
        self.0.draught_m
    }

    /// `ship.gm_m`: the calm-water metacentric height as given, m.
    pub fn gm_m(&self) -> Option<f64> {
        self.0.gm_m
    }

    /// `ship.kg_m`: the height of the centre of gravity as given, m (with a hull).
    pub fn kg_m(&self) -> Option<f64> {
        self.0.kg_m
    }

    /// `ship.roll_period_s`: the natural roll period, s.
    pub fn roll_period_s(&self) -> f64 {
        self.0.roll_period_s
    }

    /// `ship.beta1`: the linear roll damping β1, 1/s (p2 eq 18).
    pub fn beta1_per_s(&self) -> f64 {
        self.0.beta1
    }

    /// `ship.beta3`: the cubic roll damping β3, s/rad² (p2 eq 18).
    pub fn beta3_s_per_rad2(&self) -> f64 {
        self.0.beta3
    }

    /// `ship.speed_m_s`: the ship speed, m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.0.speed_m_s
    }

    /// `ship.heading_deg`: the heading from the wave direction, deg (180 head seas).
    pub fn heading_deg(&self) -> f64 {
        self.0.heading_deg
    }
}
