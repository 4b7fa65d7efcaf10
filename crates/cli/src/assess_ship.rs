//! The restoring of the assessed ship, from one of three sources: a hull, as offsets or a mesh
//! (hydrostatics and fits by pararoll-hull), GZ and ΔGM tables, or the polynomials γ and ρ of
//! p2 eq 18–19 directly.

use std::path::Path;

use anyhow::{Context, bail};
use pararoll_hull::{
    LoadedHull, Perpendiculars, RestoringSampling, fit_odd_polynomial,
    fit_polynomial_without_constant,
};

use crate::assess_config::{MeshScale, ShipConfig};
use crate::hull_input;

/// Highest power of the ΔGM polynomial ρ (p2 eq 19).
const RHO_ORDER: usize = 12;

/// What the roll model needs of the ship.
#[derive(Debug, Clone)]
pub struct AssessedShip {
    /// Length between perpendiculars, m: Grim's effective-wave length and the Froude number.
    pub length_m: f64,
    /// Calm-water metacentric height, m.
    pub gm_m: f64,
    /// Height of the centre of gravity, m (known only from offsets).
    pub kg_m: Option<f64>,
    /// GZ/GM = γ1 φ + γ3 φ³ + … + γ9 φ⁹ (p2 eq 18), φ in rad.
    pub gamma: [f64; 5],
    /// ΔGM = ρ1 ζ + … + ρN ζᴺ (p2 eq 19), ζ effective elevation in m, ΔGM in m.
    pub rho: Vec<f64>,
    /// Where the restoring came from: "sections", "mesh", "tables" or "polynomials" (mixed as
    /// "a + b").
    pub source: String,
}

fn not_with_hull(ship: &ShipConfig) -> anyhow::Result<()> {
    for (name, given) in [
        ("gz_table", ship.gz_table.is_some()),
        ("dgm_table", ship.dgm_table.is_some()),
        ("gamma", ship.gamma.is_some()),
        ("rho", ship.rho.is_some()),
    ] {
        if given {
            bail!("ship.{name}: not allowed with ship.offsets or ship.mesh (the hull gives it)");
        }
    }
    Ok(())
}

fn from_hull(ship: &ShipConfig, base: &Path) -> anyhow::Result<AssessedShip> {
    not_with_hull(ship)?;
    let scale = match ship.mesh_scale {
        None => [1.0; 3],
        Some(MeshScale::Uniform(s)) => [s; 3],
        Some(MeshScale::PerAxis(s)) => s,
    };
    let options = hull_input::mesh_options(
        ship.mesh_axes.as_deref().unwrap_or("x,y,z"),
        scale,
        ship.mesh_origin_m.unwrap_or([0.0; 3]),
        "ship.mesh_axes",
    )?;
    let hull = hull_input::read_geometry(
        ship.offsets.as_ref().map(|p| base.join(p)).as_deref(),
        ship.mesh.as_ref().map(|p| base.join(p)).as_deref(),
        &options,
        "ship.offsets, ship.mesh",
    )?;
    let Some(draught) = ship.draught_m else {
        bail!("ship.draught_m: required with ship.offsets or ship.mesh");
    };
    let Some(lpp) = ship.lpp_m else {
        bail!("ship.lpp_m: required (length between perpendiculars, m)");
    };
    let perp = Perpendiculars::new(ship.aft_perpendicular_x_m.unwrap_or(0.0), lpp)
        .context("ship.lpp_m, ship.aft_perpendicular_x_m")?;
    let loaded = match (ship.gm_m, ship.kg_m) {
        (Some(gm), None) => LoadedHull::with_gm(hull, perp, draught, gm, 1025.0),
        (None, Some(kg)) => LoadedHull::new(hull, perp, draught, kg, 1025.0),
        _ => bail!("ship.gm_m, ship.kg_m: give exactly one with a hull"),
    }
    .context("ship")?;
    let gm = loaded.particulars().gm_m;
    if !(gm > 0.0) {
        bail!("ship: GM = {gm:.3} m from ship.kg_m: allowed a positive GM (an upright ship)");
    }
    let sampling = RestoringSampling {
        rho_order: RHO_ORDER,
        ..RestoringSampling::p2(lpp)
    };
    let fit = loaded
        .restoring_fit(&sampling)
        .context("ship: restoring curves")?;
    Ok(AssessedShip {
        length_m: lpp,
        gm_m: gm,
        kg_m: Some(loaded.kg_m()),
        gamma: fit.gamma(),
        rho: fit.rho_fit.coefficients,
        source: loaded.hull().kind().into(),
    })
}

fn gamma_from(ship: &ShipConfig, gm: f64) -> anyhow::Result<([f64; 5], &'static str)> {
    match (&ship.gz_table, &ship.gamma) {
        (Some(table), None) => {
            let heels: Vec<f64> = table.iter().map(|r| r[0].to_radians()).collect();
            let ratio: Vec<f64> = table.iter().map(|r| r[1] / gm).collect();
            let fit = fit_odd_polynomial(&heels, &ratio, 5)
                .context("ship.gz_table: [heel_deg, gz_m] rows, at least 5")?;
            Ok((std::array::from_fn(|i| fit.coefficients[i]), "tables"))
        }
        (None, Some(gamma)) => {
            let Ok(g) = <[f64; 5]>::try_from(gamma.as_slice()) else {
                bail!(
                    "ship.gamma has {} coefficients: allowed 5 (γ1, γ3, γ5, γ7, γ9)",
                    gamma.len()
                );
            };
            if g.iter().any(|c| !c.is_finite()) {
                bail!("ship.gamma: allowed finite coefficients");
            }
            Ok((g, "polynomials"))
        }
        _ => bail!("ship.gz_table, ship.gamma: give exactly one without ship.offsets"),
    }
}

fn rho_from(ship: &ShipConfig) -> anyhow::Result<(Vec<f64>, &'static str)> {
    match (&ship.dgm_table, &ship.rho) {
        (Some(table), None) => {
            let z: Vec<f64> = table.iter().map(|r| r[0]).collect();
            let d: Vec<f64> = table.iter().map(|r| r[1]).collect();
            let order = RHO_ORDER.min(table.len().saturating_sub(1)).max(1);
            let fit = fit_polynomial_without_constant(&z, &d, order)
                .context("ship.dgm_table: [elevation_m, dgm_m] rows, at least 2")?;
            Ok((fit.coefficients, "tables"))
        }
        (None, Some(rho)) => {
            if rho.is_empty() || rho.iter().any(|c| !c.is_finite()) {
                bail!("ship.rho: allowed one or more finite coefficients (ρ1, ρ2, …)");
            }
            Ok((rho.clone(), "polynomials"))
        }
        _ => bail!("ship.dgm_table, ship.rho: give exactly one without ship.offsets"),
    }
}

/// The ship's restoring from whichever source the file gives; `base` is the folder of the
/// file, against which `ship.offsets` and `ship.mesh` are resolved.
///
/// # Errors
/// A missing or conflicting field, named by its path (`ship.gm_m`, `ship.gz_table`, …);
/// hull and fit errors.
pub fn assessed_ship(ship: &ShipConfig, base: &Path) -> anyhow::Result<AssessedShip> {
    if ship.offsets.is_some() || ship.mesh.is_some() {
        return from_hull(ship, base);
    }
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
    ] {
        if given {
            bail!(
                "ship.{name}: only with ship.offsets or ship.mesh (without a hull give ship.gm_m)"
            );
        }
    }
    let (Some(length), Some(gm)) = (ship.lpp_m, ship.gm_m) else {
        bail!("ship.lpp_m, ship.gm_m: both required without a hull");
    };
    let (gamma, gz_source) = gamma_from(ship, gm)?;
    let (rho, dgm_source) = rho_from(ship)?;
    Ok(AssessedShip {
        length_m: length,
        gm_m: gm,
        kg_m: None,
        gamma,
        rho,
        source: if gz_source == dgm_source {
            gz_source.into()
        } else {
            format!("{gz_source} + {dgm_source}")
        },
    })
}
