//! The restoring of the assessed ship, from one of three sources: a hull, as offsets or a mesh
//! (hydrostatics and fits by pararoll-hull), GZ and ΔGM tables, or the polynomials γ and ρ of
//! p2 eqs 18–19 directly.

use std::path::Path;

use pararoll_hull::{
    Axis, FormTarget, HullGeometry, Loading, MeshOptions, Perpendiculars, RestoringSampling,
    Stability, fit_gz_over_gm, fit_polynomial_without_constant, lackenby_transform,
};
use serde::Serialize;

use crate::field_check::config;
use crate::ship_spec::{MeshScale, ShipSpec, ShipToml};
use crate::{AssessError, ResolvedInputs, RollShip, RollShipParams};

/// Highest power of the ΔGM polynomial ρ (p2 eq 19).
const RHO_ORDER: usize = 12;

/// Density of sea water, kg/m³, for the hydrostatics of an assessed hull.
const RHO_SEA_KG_M3: f64 = pararoll_numeric::SEA_WATER_DENSITY_KG_M3;

/// Where the roll model's restoring came from, for the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RestoringProvenance {
    /// Height of the centre of gravity, m (known only with a hull).
    pub kg_m: Option<f64>,
    /// "sections", "mesh", "tables" or "polynomials" (mixed as "a + b").
    pub source: String,
}

/// Adds the file's field names to an error of a layer crate.
fn at(path: &str) -> impl Fn(AssessError) -> AssessError + '_ {
    move |e| AssessError::Config(format!("{path}: {e}"))
}

fn not_with_hull(ship: &ShipToml) -> Result<(), AssessError> {
    for (name, given) in [
        ("gz_table", ship.gz_table.is_some()),
        ("dgm_table", ship.dgm_table.is_some()),
        ("gamma", ship.gamma.is_some()),
        ("rho", ship.rho.is_some()),
    ] {
        if given {
            return config(format!(
                "ship.{name}: not allowed with ship.offsets or ship.mesh (the hull gives it)"
            ));
        }
    }
    Ok(())
}

fn from_hull(
    ship: &ShipToml,
    inputs: &ResolvedInputs,
) -> Result<([f64; 5], Vec<f64>, f64, RestoringProvenance), AssessError> {
    not_with_hull(ship)?;
    let scale = match ship.mesh_scale {
        None => [1.0; 3],
        Some(MeshScale::Uniform(s)) => [s; 3],
        Some(MeshScale::PerAxis(s)) => s,
    };
    let options = MeshOptions {
        axes: Axis::parse_triple(ship.mesh_axes.as_deref().unwrap_or("x,y,z"))
            .map_err(|e| at("ship.mesh_axes")(e.into()))?,
        scale,
        origin_m: ship.mesh_origin_m.unwrap_or([0.0; 3]),
    };
    let Some(source) = inputs.hull() else {
        return config(
            "ship.offsets, ship.mesh: the hull file was not read (ResolvedInputs::read_with)"
                .into(),
        );
    };
    let hull = HullGeometry::from_source(source, &options)?;
    let Some(draught) = ship.draught_m else {
        return config("ship.draught_m: required with ship.offsets or ship.mesh".into());
    };
    let Some(lpp) = ship.lpp_m else {
        return config("ship.lpp_m: required (length between perpendiculars, m)".into());
    };
    let perp = Perpendiculars::new(ship.aft_perpendicular_x_m.unwrap_or(0.0), lpp)
        .map_err(|e| at("ship.lpp_m, ship.aft_perpendicular_x_m")(e.into()))?;
    let hull = match ship.lackenby_cb {
        None => hull,
        Some(cb) => {
            lackenby_transform(&hull, perp, draught, &FormTarget::block_coefficient(cb))
                .map_err(|e| at("ship.lackenby_cb")(e.into()))?
                .hull
        }
    };
    let Some(stability) = Stability::from_kg_or_gm(ship.kg_m, ship.gm_m) else {
        return config("ship.gm_m, ship.kg_m: give exactly one with a hull".into());
    };
    let loading = Loading {
        draught_m: draught,
        stability,
        rho_kg_m3: RHO_SEA_KG_M3,
    };
    let loaded = loading.load(hull, perp)?;
    let gm = loaded.particulars().gm_m;
    if !(gm > 0.0) {
        return config(format!(
            "ship: GM = {gm:.3} m from ship.kg_m: allowed a positive GM (an upright ship)"
        ));
    }
    let sampling = RestoringSampling {
        rho_order: RHO_ORDER,
        ..RestoringSampling::p2(lpp)
    };
    let fit = loaded
        .restoring_fit(&sampling)
        .map_err(|e| at("ship: restoring curves")(e.into()))?;
    let provenance = RestoringProvenance {
        kg_m: Some(loaded.kg_m()),
        source: loaded.hull().kind().into(),
    };
    Ok((fit.gamma(), fit.rho_fit.coefficients, gm, provenance))
}

fn gamma_from(ship: &ShipToml, gm: f64) -> Result<([f64; 5], &'static str), AssessError> {
    match (&ship.gz_table, &ship.gamma) {
        (Some(table), None) => {
            // γ1 = 1 and four more coefficients (p2 eq 18): with the upright row, five rows.
            if table.len() < 5 {
                return config(format!(
                    "ship.gz_table has {} rows: allowed at least 5 [heel_deg, gz_m] rows",
                    table.len()
                ));
            }
            let heels: Vec<f64> = table.iter().map(|r| r[0].to_radians()).collect();
            let gz: Vec<f64> = table.iter().map(|r| r[1]).collect();
            pararoll_ship::check_gz_table("ship.gz_table (heels in rad)", &heels, &gz)?;
            let fit = fit_gz_over_gm(&heels, &gz, gm)
                .map_err(|e| at("ship.gz_table: [heel_deg, gz_m] rows, at least 5")(e.into()))?;
            Ok((std::array::from_fn(|i| fit.coefficients[i]), "tables"))
        }
        (None, Some(gamma)) => {
            let Ok(g) = <[f64; 5]>::try_from(gamma.as_slice()) else {
                return config(format!(
                    "ship.gamma has {} coefficients: allowed 5 (γ1, γ3, γ5, γ7, γ9)",
                    gamma.len()
                ));
            };
            if g.iter().any(|c| !c.is_finite()) {
                return config("ship.gamma: allowed finite coefficients".into());
            }
            Ok((g, "polynomials"))
        }
        _ => config("ship.gz_table, ship.gamma: give exactly one without ship.offsets".into()),
    }
}

fn rho_from(ship: &ShipToml) -> Result<(Vec<f64>, &'static str), AssessError> {
    match (&ship.dgm_table, &ship.rho) {
        (Some(table), None) => {
            let z: Vec<f64> = table.iter().map(|r| r[0]).collect();
            let d: Vec<f64> = table.iter().map(|r| r[1]).collect();
            let order = RHO_ORDER.min(table.len().saturating_sub(1)).max(1);
            let fit = fit_polynomial_without_constant(&z, &d, order).map_err(|e| {
                at("ship.dgm_table: [elevation_m, dgm_m] rows, at least 2")(e.into())
            })?;
            Ok((fit.coefficients, "tables"))
        }
        (None, Some(rho)) => {
            if rho.is_empty() || rho.iter().any(|c| !c.is_finite()) {
                return config(
                    "ship.rho: allowed one or more finite coefficients (ρ1, ρ2, …)".into(),
                );
            }
            Ok((rho.clone(), "polynomials"))
        }
        _ => config("ship.dgm_table, ship.rho: give exactly one without ship.offsets".into()),
    }
}

impl ShipSpec {
    /// The files the spec reads (`offsets`, `mesh`), resolved against `base` as
    /// [`ShipSpec::roll_ship`] resolves them: what an output path must never be or contain.
    pub fn input_paths(&self, base: &Path) -> Vec<std::path::PathBuf> {
        [self.offsets(), self.mesh()]
            .into_iter()
            .flatten()
            .map(|p| base.join(p))
            .collect()
    }

    /// The roll model's ship from whichever restoring source the spec gives; `inputs` holds
    /// the contents of the hull file it names (`offsets` or `mesh`), read by the shell.
    ///
    /// # Errors
    /// [`AssessError::Config`] for a missing or conflicting field, named by its path
    /// (`ship.gm_m`, `ship.gz_table`, …); [`AssessError::Hull`] for a hull that cannot be read
    /// or loaded, naming the file.
    pub fn roll_ship(
        &self,
        inputs: &ResolvedInputs,
    ) -> Result<(RollShip, RestoringProvenance), AssessError> {
        let s = self.fields();
        let (gamma, rho, gm, provenance) = if s.offsets.is_some() || s.mesh.is_some() {
            from_hull(s, inputs)?
        } else {
            without_hull(s)?
        };
        let ship = RollShipParams {
            lpp_m: s.lpp_m.unwrap_or(f64::NAN),
            gm_m: gm,
            roll_period_s: s.roll_period_s,
            beta1_per_s: s.beta1,
            beta3_s_per_rad2: s.beta3,
            gamma,
            rho,
        }
        .check()
        .map_err(at("ship"))?;
        Ok((ship, provenance))
    }
}

fn without_hull(
    ship: &ShipToml,
) -> Result<([f64; 5], Vec<f64>, f64, RestoringProvenance), AssessError> {
    for (name, given) in [
        ("draught_m", ship.draught_m.is_some()),
        ("kg_m", ship.kg_m.is_some()),
        (
            "aft_perpendicular_x_m",
            ship.aft_perpendicular_x_m.is_some(),
        ),
        ("mesh_axes", ship.mesh_axes.is_some()),
        ("mesh_scale", ship.mesh_scale.is_some()),
        ("mesh_origin_m", ship.mesh_origin_m.is_some()),
        ("lackenby_cb", ship.lackenby_cb.is_some()),
    ] {
        if given {
            return config(format!(
                "ship.{name}: only with ship.offsets or ship.mesh (without a hull give ship.gm_m)"
            ));
        }
    }
    let (Some(_), Some(gm)) = (ship.lpp_m, ship.gm_m) else {
        return config("ship.lpp_m, ship.gm_m: both required without a hull".into());
    };
    let (gamma, gz_source) = gamma_from(ship, gm)?;
    let (rho, dgm_source) = rho_from(ship)?;
    let source = if gz_source == dgm_source {
        gz_source.into()
    } else {
        format!("{gz_source} + {dgm_source}")
    };
    Ok((gamma, rho, gm, RestoringProvenance { kg_m: None, source }))
}
