//! The restoring of the assessed ship, from one of three sources: hull offsets (hydrostatics
//! by pararoll-hull), GZ and ΔGM tables, or the polynomials γ and ρ of p2 eq 18–19 directly.

use std::path::Path;

use anyhow::{Context, bail};
use pararoll_hull::{HullOffsets, LoadedHull, fit_odd_polynomial, fit_polynomial_without_constant};

use crate::assess_config::ShipConfig;

/// Heels of the GZ curve computed from offsets, rad (0° to 80° by 2°).
fn heels_rad() -> Vec<f64> {
    (0..=40)
        .map(|i| (2.0 * f64::from(i)).to_radians())
        .collect()
}

/// Effective-wave elevations of the ΔGM curve computed from offsets, m (−6 m to 6 m).
fn elevations_m() -> Vec<f64> {
    (0..=40).map(|i| -6.0 + 0.3 * f64::from(i)).collect()
}

/// Highest power of the ΔGM polynomial ρ (p2 eq 19).
const RHO_ORDER: usize = 12;

/// What the roll model needs of the ship.
#[derive(Debug, Clone)]
pub struct AssessedShip {
    /// Length for Grim's effective wave, m.
    pub length_m: f64,
    /// Calm-water metacentric height, m.
    pub gm_m: f64,
    /// Height of the centre of gravity, m (known only from offsets).
    pub kg_m: Option<f64>,
    /// GZ/GM = γ1 φ + γ3 φ³ + … + γ9 φ⁹ (p2 eq 18), φ in rad.
    pub gamma: [f64; 5],
    /// ΔGM = ρ1 ζ + … + ρN ζᴺ (p2 eq 19), ζ effective elevation in m, ΔGM in m.
    pub rho: Vec<f64>,
    /// Where the restoring came from: "offsets", "tables" or "polynomials" (mixed as "a + b").
    pub source: String,
}

fn not_with_offsets(ship: &ShipConfig) -> anyhow::Result<()> {
    for (name, given) in [
        ("length_m", ship.length_m.is_some()),
        ("gz_table", ship.gz_table.is_some()),
        ("dgm_table", ship.dgm_table.is_some()),
        ("gamma", ship.gamma.is_some()),
        ("rho", ship.rho.is_some()),
    ] {
        if given {
            bail!("ship.{name}: not allowed with ship.offsets (the hull gives it)");
        }
    }
    Ok(())
}

fn from_offsets(ship: &ShipConfig, offsets: &Path, base: &Path) -> anyhow::Result<AssessedShip> {
    not_with_offsets(ship)?;
    let path = base.join(offsets);
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("ship.offsets: reading {}", path.display()))?;
    let hull = HullOffsets::from_csv(&text).context("ship.offsets")?;
    let Some(draught) = ship.draught_m else {
        bail!("ship.draught_m: required with ship.offsets");
    };
    let loaded = match (ship.gm_m, ship.kg_m) {
        (Some(gm), None) => LoadedHull::with_gm(hull, draught, gm, 1025.0),
        (None, Some(kg)) => LoadedHull::new(hull, draught, kg, 1025.0),
        _ => bail!("ship.gm_m, ship.kg_m: give exactly one with ship.offsets"),
    }
    .context("ship")?;
    let gm = loaded.particulars().gm_m;
    if !(gm > 0.0) {
        bail!("ship: GM = {gm:.3} m from ship.kg_m: allowed a positive GM (an upright ship)");
    }
    let length = loaded.hull().length_m();
    let heels = heels_rad();
    let gz = loaded.gz_curve(&heels, None).context("ship: GZ curve")?;
    let gz_fit = fit_odd_polynomial(&heels, &gz.iter().map(|g| g / gm).collect::<Vec<_>>(), 5)?;
    let elevations = elevations_m();
    let dgm = loaded
        .delta_gm_curve(&elevations, length)
        .context("ship: ΔGM curve")?;
    let rho = fit_polynomial_without_constant(
        &elevations,
        &dgm.iter().map(|d| d.1).collect::<Vec<_>>(),
        RHO_ORDER,
    )?;
    Ok(AssessedShip {
        length_m: length,
        gm_m: gm,
        kg_m: Some(loaded.kg_m()),
        gamma: std::array::from_fn(|i| gz_fit.coefficients[i]),
        rho: rho.coefficients,
        source: "offsets".into(),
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
/// file, against which `ship.offsets` is resolved.
///
/// # Errors
/// A missing or conflicting field, named by its path (`ship.gm_m`, `ship.gz_table`, …);
/// hull and fit errors.
pub fn assessed_ship(ship: &ShipConfig, base: &Path) -> anyhow::Result<AssessedShip> {
    if let Some(offsets) = &ship.offsets {
        return from_offsets(ship, offsets, base);
    }
    for (name, given) in [
        ("draught_m", ship.draught_m.is_some()),
        ("kg_m", ship.kg_m.is_some()),
    ] {
        if given {
            bail!("ship.{name}: only with ship.offsets (without a hull give ship.gm_m)");
        }
    }
    let (Some(length), Some(gm)) = (ship.length_m, ship.gm_m) else {
        bail!("ship.length_m, ship.gm_m: both required without ship.offsets");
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
