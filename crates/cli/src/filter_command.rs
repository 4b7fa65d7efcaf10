//! `pararoll filter fit` and `pararoll filter simulate`.

use std::io::Write;
use std::path::PathBuf;

use anyhow::Context;
use clap::{Args, Subcommand, ValueEnum};
use pararoll_filter::{FitOptions, LinearFilter, RecordPlan, SimulationScheme, Start, fit_filter};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

use crate::spectrum_args::SpectrumArgs;

/// `pararoll filter <verb>`.
#[derive(Debug, Args)]
pub struct FilterCommand {
    #[command(subcommand)]
    verb: FilterVerb,
}

#[derive(Debug, Subcommand)]
enum FilterVerb {
    /// Fit a stable linear filter to a spectrum; prints JSON (α, k, poles, errors).
    Fit(FitArgs),
    /// Simulate a filter from a coefficients JSON (as `fit` prints); prints CSV `t_s,x1`.
    Simulate(SimulateArgs),
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct FitArgs {
    /// Filter order (even, >= 2); p2 uses 6.
    #[arg(long, default_value_t = 6)]
    order: usize,
    #[command(flatten)]
    spectrum: SpectrumArgs,
    /// Fitting band A:B in rad/s [default: energy quantiles 0.001 to 0.999 of the target].
    #[arg(long, value_name = "A:B")]
    band: Option<String>,
    /// Set k so that the filter's variance equals the target's.
    #[arg(long)]
    match_variance: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Scheme {
    /// Euler–Maruyama (p2 uses dt = 0.001 s).
    EulerMaruyama,
    /// Exact discretisation (unbiased for any dt).
    Exact,
}

#[derive(Debug, Args)]
struct SimulateArgs {
    /// JSON file with `alpha` (array) and `k`, e.g. the output of `pararoll filter fit`.
    #[arg(long, value_name = "FILE")]
    coefficients: PathBuf,
    /// Output interval, s.
    #[arg(long, default_value_t = 0.1)]
    dt: f64,
    /// Record length, s.
    #[arg(long, default_value_t = 3600.0)]
    duration: f64,
    /// Random seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Integration scheme.
    #[arg(long, value_enum, default_value = "exact")]
    scheme: Scheme,
    /// Euler–Maruyama internal step, s (the output keeps every dt).
    #[arg(long, default_value_t = 0.001)]
    em_step: f64,
}

#[derive(Debug, Serialize, Deserialize)]
struct Coefficients {
    alpha: Vec<f64>,
    k: f64,
}

#[derive(Debug, Serialize)]
struct PoleReport {
    re: f64,
    im: f64,
    natural_frequency_rad_s: f64,
    damping_ratio: f64,
}

#[derive(Debug, Serialize)]
struct FitReport {
    order: usize,
    alpha: Vec<f64>,
    k: f64,
    poles: Vec<PoleReport>,
    objective: f64,
    relative_l2_error: f64,
    variance_error: f64,
    variance_m2: f64,
    band_rad_s: (f64, f64),
    iterations: u64,
    starts: usize,
}

fn parse_band(text: &str) -> anyhow::Result<(f64, f64)> {
    let (a, b) = text
        .split_once(':')
        .with_context(|| format!("--band expects A:B in rad/s, got `{text}`"))?;
    let a: f64 = a
        .trim()
        .parse()
        .with_context(|| format!("--band lower edge `{a}`"))?;
    let b: f64 = b
        .trim()
        .parse()
        .with_context(|| format!("--band upper edge `{b}`"))?;
    Ok((a, b))
}

impl FilterCommand {
    /// Runs the verb, writing to `out`.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        match self.verb {
            FilterVerb::Fit(args) => args.run(out),
            FilterVerb::Simulate(args) => args.run(out),
        }
    }
}

impl FitArgs {
    /// Fits the filter and prints the report as JSON.
    fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let target = self.spectrum.build()?;
        let mut options = FitOptions::new(self.order);
        options.band_rad_s = self.band.as_deref().map(parse_band).transpose()?;
        options.match_variance = self.match_variance;
        let fit = fit_filter(&target, options)?;
        let f = &fit.filter;
        let report = FitReport {
            order: f.order(),
            alpha: f.alpha().to_vec(),
            k: f.k(),
            poles: f
                .poles()
                .iter()
                .map(|p| PoleReport {
                    re: p.re,
                    im: p.im,
                    natural_frequency_rad_s: p.natural_frequency_rad_s(),
                    damping_ratio: p.damping_ratio(),
                })
                .collect(),
            objective: fit.objective,
            relative_l2_error: fit.relative_l2_error,
            variance_error: fit.variance_error,
            variance_m2: f.output_variance_m2()?,
            band_rad_s: fit.band_rad_s,
            iterations: fit.iterations,
            starts: fit.starts,
        };
        serde_json::to_writer_pretty(&mut *out, &report)?;
        writeln!(out)?;
        Ok(())
    }
}

impl SimulateArgs {
    /// Simulates the filter in the coefficients file and prints `t_s,x1` rows.
    fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let text = std::fs::read_to_string(&self.coefficients)
            .with_context(|| format!("reading {}", self.coefficients.display()))?;
        let c: Coefficients = serde_json::from_str(&text).with_context(|| {
            format!(
                "{}: expected a JSON object with `alpha` (array) and `k`",
                self.coefficients.display()
            )
        })?;
        let filter = LinearFilter::new(c.alpha, c.k)?;
        let (scheme, flags) = match self.scheme {
            Scheme::Exact => (SimulationScheme::Exact, "--duration, --dt"),
            Scheme::EulerMaruyama => (
                SimulationScheme::EulerMaruyama {
                    em_step_s: self.em_step,
                },
                "--duration, --dt, --em-step",
            ),
        };
        let plan = RecordPlan::new(self.duration, self.dt, scheme).context(flags)?;
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(self.seed);
        let x = filter.simulate_record(&plan, Start::Stationary, &mut rng)?;
        writeln!(out, "t_s,x1")?;
        for (j, v) in x.iter().enumerate() {
            writeln!(out, "{},{}", plan.time_s(j), v)?;
        }
        Ok(())
    }
}
