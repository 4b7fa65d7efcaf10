//! `pararoll psd FILE.csv` and `pararoll stats FILE.csv`.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;
use pararoll_synth::{SampleMoments, WelchOptions, WelchPsd};
use serde::Serialize;

use crate::series_csv;

/// `pararoll psd FILE.csv [--segment S]`: Welch PSD, CSV `omega_rad_s,s_m2s_rad`.
#[derive(Debug, Args)]
pub struct PsdCommand {
    /// A CSV with a header and columns t_s,value (uniform t).
    file: PathBuf,
    /// Segment length, s (Hann window, 50 % overlap).
    #[arg(long, default_value_t = 256.0)]
    segment: f64,
}

impl PsdCommand {
    /// Writes the PSD; the number of averaged segments goes to stderr.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let series = series_csv::read(&self.file)?;
        if !(self.segment.is_finite() && self.segment > 0.0) {
            anyhow::bail!("--segment {} s must be finite and > 0", self.segment);
        }
        let len = (self.segment / series.dt_s).round() as usize;
        let psd = WelchPsd::estimate(&series.values, series.dt_s, WelchOptions::new(len))?;
        eprintln!(
            "read {} rows; averaged {} segments of {len} samples",
            series.values.len(),
            psd.averages
        );
        writeln!(out, "omega_rad_s,s_m2s_rad")?;
        for (w, s) in psd.omega_rad_s.iter().zip(&psd.density) {
            writeln!(out, "{w},{s}")?;
        }
        Ok(())
    }
}

/// `pararoll stats FILE.csv`: sample moments with standard errors, JSON.
#[derive(Debug, Args)]
pub struct StatsCommand {
    /// A CSV with a header and columns t_s,value (uniform t).
    file: PathBuf,
}

#[derive(Debug, Serialize)]
struct StatsReport {
    column: String,
    count: usize,
    dt_s: f64,
    mean: f64,
    mean_se: f64,
    variance: f64,
    variance_se: f64,
    skewness: f64,
    skewness_se: f64,
    kurtosis: f64,
    kurtosis_se: f64,
    standard_errors: &'static str,
}

impl StatsCommand {
    /// Writes the JSON report.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let series = series_csv::read(&self.file)?;
        let m = SampleMoments::of(&series.values)?;
        let report = StatsReport {
            column: series.name,
            count: m.count,
            dt_s: series.dt_s,
            mean: m.mean,
            mean_se: m.mean_se,
            variance: m.variance,
            variance_se: m.variance_se,
            skewness: m.skewness,
            skewness_se: m.skewness_se,
            kurtosis: m.kurtosis,
            kurtosis_se: m.kurtosis_se,
            standard_errors: "independent-sample formulas; lower bounds for a correlated record",
        };
        serde_json::to_writer_pretty(&mut *out, &report)?;
        writeln!(out)?;
        Ok(())
    }
}
