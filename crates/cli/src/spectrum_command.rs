//! `pararoll spectrum`: S(ω) on a grid, and `pararoll spectrum moments`.

use std::io::Write;

use clap::{Args, Subcommand};
use pararoll_spectra::SpectralMoments;
use serde::Serialize;

use crate::omega_grid::OmegaGrid;
use crate::spectrum_args::SpectrumArgs;

/// `pararoll spectrum [moments] --kind … [options]`.
#[derive(Debug, Args)]
#[command(
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true,
    allow_negative_numbers = true
)]
pub struct SpectrumCommand {
    #[command(subcommand)]
    verb: Option<SpectrumVerb>,
    #[command(flatten)]
    grid: GridArgs,
}

#[derive(Debug, Subcommand)]
enum SpectrumVerb {
    /// Print m0…m4, Hs, T01, Tz, Tp and the bandwidth as JSON.
    Moments(MomentsArgs),
}

#[derive(Debug, Args)]
struct GridArgs {
    #[command(flatten)]
    spectrum: SpectrumArgs,
    /// Frequency grid START:STOP:STEP, rad/s.
    #[arg(long, default_value = "0.05:3.0:0.01", value_name = "START:STOP:STEP")]
    omega: OmegaGrid,
    /// Print JSON instead of CSV.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct MomentsArgs {
    #[command(flatten)]
    spectrum: SpectrumArgs,
    /// Upper cut-off frequency for the moments, rad/s (makes m4 of an ω⁻⁵ tail finite).
    #[arg(long, value_name = "RAD_S")]
    cutoff: Option<f64>,
}

#[derive(Debug, Serialize)]
struct MomentsReport {
    m0_m2: f64,
    m1_m2_rad_s: f64,
    m2_m2_rad2_s2: Option<f64>,
    m3_m2_rad3_s3: Option<f64>,
    m4_m2_rad4_s4: Option<f64>,
    hs_m: f64,
    t01_s: f64,
    tz_s: Option<f64>,
    tp_s: f64,
    peak_rad_s: f64,
    bandwidth_nu: Option<f64>,
    cutoff_rad_s: Option<f64>,
}

#[derive(Debug, Serialize)]
struct Point {
    omega_rad_s: f64,
    s_m2s_rad: f64,
}

impl SpectrumCommand {
    /// Runs the command, writing to `out`.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        match (self.verb, self.grid) {
            (Some(SpectrumVerb::Moments(args)), _) => {
                let spectrum = args.spectrum.build()?;
                let m = SpectralMoments::of(&spectrum, args.cutoff)?;
                let report = MomentsReport {
                    m0_m2: m.m0(),
                    m1_m2_rad_s: m.m1(),
                    m2_m2_rad2_s2: m.m2(),
                    m3_m2_rad3_s3: m.m3(),
                    m4_m2_rad4_s4: m.m4(),
                    hs_m: m.hs_m(),
                    t01_s: m.t01_s(),
                    tz_s: m.tz_s(),
                    tp_s: m.tp_s(),
                    peak_rad_s: m.peak_rad_s(),
                    bandwidth_nu: m.bandwidth(),
                    cutoff_rad_s: m.cutoff_rad_s(),
                };
                serde_json::to_writer_pretty(&mut *out, &report)?;
                writeln!(out)?;
            }
            (None, grid) => {
                let spectrum = grid.spectrum.build()?;
                let points = grid.omega.points().map(|w| Point {
                    omega_rad_s: w,
                    s_m2s_rad: spectrum.density(w),
                });
                if grid.json {
                    serde_json::to_writer_pretty(&mut *out, &points.collect::<Vec<_>>())?;
                    writeln!(out)?;
                } else {
                    writeln!(out, "omega_rad_s,s_m2s_rad")?;
                    for p in points {
                        writeln!(out, "{},{}", p.omega_rad_s, p.s_m2s_rad)?;
                    }
                }
            }
        }
        Ok(())
    }
}
