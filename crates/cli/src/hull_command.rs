//! `pararoll hull …`: particulars, GZ, GM in waves, and the C11 stand-in.

use std::io::Write;
use std::path::PathBuf;

use anyhow::{Context, bail};
use clap::{Args, Subcommand};
use pararoll_hull::{
    C11Particulars, HullOffsets, LoadedHull, RegularWave, c11_standin, fit_odd_polynomial,
    fit_polynomial_without_constant,
};
use serde_json::json;

/// `pararoll hull <verb>`.
#[derive(Debug, Args)]
pub struct HullCommand {
    #[command(subcommand)]
    verb: HullVerb,
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct Loading {
    /// Offsets CSV (`x_m,z_m,half_breadth_m`; see docs/hull.md).
    #[arg(long, value_name = "FILE")]
    offsets: PathBuf,
    /// Level draught, m.
    #[arg(long)]
    draught: f64,
    /// KG above the baseline, m.
    #[arg(long)]
    kg: f64,
    /// Water density, kg/m³.
    #[arg(long, default_value_t = 1025.0)]
    rho: f64,
}

impl Loading {
    fn load(&self) -> anyhow::Result<LoadedHull> {
        let text = std::fs::read_to_string(&self.offsets)
            .with_context(|| format!("reading {}", self.offsets.display()))?;
        let hull =
            HullOffsets::from_csv(&text).with_context(|| format!("{}", self.offsets.display()))?;
        Ok(LoadedHull::new(hull, self.draught, self.kg, self.rho)?)
    }
}

#[derive(Debug, Subcommand)]
enum HullVerb {
    /// Upright particulars at a level draught: JSON.
    Particulars(Loading),
    /// GZ curve with free sinkage and trim: CSV `heel_deg,gz_m` (or JSON with the odd 9th-order fit).
    Gz {
        #[command(flatten)]
        loading: Loading,
        /// Largest heel, degrees.
        #[arg(long, default_value_t = 80.0)]
        to_deg: f64,
        /// Heel step, degrees.
        #[arg(long, default_value_t = 2.0)]
        step_deg: f64,
        /// JSON with the curve and the fit γ1…γ9 of GZ/GM.
        #[arg(long)]
        json: bool,
    },
    /// GM against crest position in a regular wave, and ΔGM against effective elevation
    /// amidships with its 12th-order fit: JSON.
    GmWave {
        #[command(flatten)]
        loading: Loading,
        /// Wave height H, m.
        #[arg(long)]
        height: f64,
        /// Wave length λ, m [default: the hull length].
        #[arg(long)]
        lambda: Option<f64>,
        /// Order of the ΔGM polynomial.
        #[arg(long, default_value_t = 12)]
        order: usize,
    },
    /// Write the offsets of the C11-class stand-in hull (p2 Table 3 particulars) as CSV.
    C11Standin {
        /// Output file.
        #[arg(long, value_name = "FILE")]
        write: PathBuf,
    },
}

fn steps(to: f64, step: f64) -> anyhow::Result<Vec<f64>> {
    if !(to.is_finite() && step.is_finite() && step > 0.0 && to > 0.0 && to <= 180.0) {
        bail!("need 0 < --step-deg and 0 < --to-deg <= 180");
    }
    Ok((0..=((to / step + 1e-9).floor() as usize))
        .map(|i| i as f64 * step)
        .collect())
}

impl HullCommand {
    /// Runs the verb, writing to `out`.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        match self.verb {
            HullVerb::Particulars(l) => {
                let p = l.load()?.particulars();
                serde_json::to_writer_pretty(
                    &mut *out,
                    &json!({
                        "draught_m": p.draught_m, "volume_m3": p.volume_m3, "displacement_kg": p.displacement_kg,
                        "lcb_m": p.lcb_m, "kb_m": p.kb_m, "waterplane_area_m2": p.waterplane_area_m2,
                        "waterplane_inertia_m4": p.waterplane_inertia_m4, "bm_m": p.bm_m, "km_m": p.km_m,
                        "gm_m": p.gm_m, "cb": p.cb, "beam_m": p.beam_m,
                    }),
                )?;
                writeln!(out)?;
            }
            HullVerb::Gz {
                loading,
                to_deg,
                step_deg,
                json,
            } => {
                let ship = loading.load()?;
                let heels_deg = steps(to_deg, step_deg)?;
                let heels: Vec<f64> = heels_deg.iter().map(|d| d.to_radians()).collect();
                let gz = ship.gz_curve(&heels, None)?;
                if json {
                    let gm = ship.particulars().gm_m;
                    let ratio: Vec<f64> = gz.iter().map(|g| g / gm).collect();
                    let fit = fit_odd_polynomial(&heels, &ratio, 5)?;
                    serde_json::to_writer_pretty(
                        &mut *out,
                        &json!({
                            "heel_deg": heels_deg, "gz_m": gz, "gm_m": gm,
                            "fit": { "gamma": fit.coefficients, "of": "GZ/GM = sum gamma_(2n-1) phi^(2n-1), phi in rad", "rms_residual": fit.rms_residual, "max_residual": fit.max_residual },
                        }),
                    )?;
                    writeln!(out)?;
                } else {
                    writeln!(out, "heel_deg,gz_m")?;
                    for (h, g) in heels_deg.iter().zip(&gz) {
                        writeln!(out, "{h},{g}")?;
                    }
                }
            }
            HullVerb::GmWave {
                loading,
                height,
                lambda,
                order,
            } => {
                let ship = loading.load()?;
                if !(height.is_finite() && height > 0.0) {
                    bail!("--height {height} m must be finite and > 0");
                }
                let lambda = lambda.unwrap_or_else(|| ship.hull().length_m());
                let st = ship.hull().stations();
                let x0 = st[0].x_m;
                let crest: Vec<f64> = (0..=40)
                    .map(|i| x0 + lambda * f64::from(i) / 40.0)
                    .collect();
                let gm: Vec<f64> = crest
                    .iter()
                    .map(|&c| {
                        ship.gm_m(Some(&RegularWave {
                            length_m: lambda,
                            height_m: height,
                            crest_x_m: c,
                        }))
                    })
                    .collect::<Result<_, _>>()?;
                let a_max = 0.5 * height;
                let elevations: Vec<f64> = (0..=40)
                    .map(|i| -a_max + 2.0 * a_max * f64::from(i) / 40.0)
                    .collect();
                let dgm = ship.delta_gm_curve(&elevations, lambda)?;
                let (a, d): (Vec<f64>, Vec<f64>) = dgm.into_iter().unzip();
                let fit = fit_polynomial_without_constant(&a, &d, order)?;
                serde_json::to_writer_pretty(
                    &mut *out,
                    &json!({
                        "wave_length_m": lambda, "wave_height_m": height, "gm_calm_m": ship.gm_m(None)?,
                        "crest_x_m": crest, "gm_m": gm,
                        "elevation_m": a, "delta_gm_m": d,
                        "fit": { "rho": fit.coefficients, "of": "delta GM = sum rho_n y^n, n = 1..order, y the effective elevation amidships (trough positive)", "rms_residual_m": fit.rms_residual, "max_residual_m": fit.max_residual },
                    }),
                )?;
                writeln!(out)?;
            }
            HullVerb::C11Standin { write } => {
                let ship = c11_standin(&C11Particulars::TABLE3)?;
                std::fs::write(&write, ship.hull().to_csv())
                    .with_context(|| format!("writing {}", write.display()))?;
                let p = ship.particulars();
                serde_json::to_writer_pretty(
                    &mut *out,
                    &json!({
                        "written": write.display().to_string(), "draught_m": p.draught_m, "kg_m": ship.kg_m(),
                        "gm_m": p.gm_m, "cb": p.cb, "displacement_kg": p.displacement_kg,
                        "note": "a stand-in built from the C11's published particulars (p2 Table 3), not the C11 hull",
                    }),
                )?;
                writeln!(out)?;
            }
        }
        Ok(())
    }
}
