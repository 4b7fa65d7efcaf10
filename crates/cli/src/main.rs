//! `pararoll`: the command line of the parametric-roll chain. One subcommand per layer.
//!
//! Output goes to stdout (CSV by default, JSON with `--json`); errors go to stderr and the
//! process exits with status 1.

mod analysis_command;
mod assess_command;
mod assess_figure;
mod assess_report;
mod filter_command;
#[cfg(test)]
mod fuzz;
mod hull_command;
mod hull_input;
mod hull_transform;
mod linear_range;
mod mathieu_command;
mod merge_command;
mod moments_command;
mod numeric_csv;
mod omega_grid;
mod progress;
mod risk_command;
mod series_csv;
mod simulate_command;
mod spectrum_args;
mod spectrum_command;
mod synth_command;
mod threshold_command;

use clap::{Parser, Subcommand};

/// Parametric roll of ships in irregular head and following seas: from the wave spectrum
/// to the risk of dangerous roll.
#[derive(Debug, Parser)]
#[command(name = "pararoll", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Wave spectra: print S(ω) on a grid, or its moments with `spectrum moments`.
    Spectrum(spectrum_command::SpectrumCommand),
    /// Wave time series from a spectrum: CSV `t_s,eta_m`.
    Synth(synth_command::SynthCommand),
    /// Welch power spectral density of a series CSV: CSV `omega_rad_s,s_m2s_rad`.
    Psd(analysis_command::PsdCommand),
    /// Mean, variance, skewness and kurtosis of a series CSV, with standard errors (JSON).
    Stats(analysis_command::StatsCommand),
    /// Linear (ARMA) filters: fit to a spectrum, simulate.
    Filter(filter_command::FilterCommand),
    /// Mathieu equation: stability charts and characteristic values.
    Mathieu(mathieu_command::MathieuCommand),
    /// Simulate a ship model described in a TOML file: CSV per realisation or JSON summary.
    Simulate(simulate_command::SimulateCommand),
    /// Hull hydrostatics from offsets (CSV) or a mesh (STL, ASCII or binary, optionally
    /// gzip): particulars, GZ, GM in waves, slicing a mesh to offsets, the C11 stand-in.
    Hull(hull_command::HullCommand),
    /// Moment equations of a polynomial Itô SDE with cumulant-neglect closure: JSON.
    Moments(moments_command::MomentsCommand),
    /// Risk statistics: Poisson risk, waiting times, extremes, PDF fits.
    Risk(risk_command::RiskCommand),
    /// Merge the partial results of `pararoll simulate --shard I/N` into one summary.
    Merge(merge_command::MergeCommand),
    /// The whole chain for one ship over its sea states: filter, restoring, closure, Monte
    /// Carlo, PDF and risk (JSON; --out writes result.json and report.md).
    Assess(assess_command::AssessCommand),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Spectrum(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Synth(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Psd(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Stats(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Filter(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Mathieu(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Simulate(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Hull(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Moments(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Risk(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Merge(cmd) => cmd.run(&mut std::io::stdout().lock()),
        Command::Assess(cmd) => cmd.run(&mut std::io::stdout().lock()),
    };
    if let Err(error) = result {
        // A closed pipe (e.g. `| head`) is the reader's choice, not an error.
        let broken_pipe = error.chain().any(|e| {
            e.downcast_ref::<std::io::Error>()
                .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
                || e.downcast_ref::<serde_json::Error>()
                    .is_some_and(|j| j.io_error_kind() == Some(std::io::ErrorKind::BrokenPipe))
        });
        if broken_pipe {
            return;
        }
        eprintln!("error: {}", message(&error));
        std::process::exit(1);
    }
}

/// The error and its causes joined by ": ", each cause once: the library errors already say
/// what they wrap, so a cause whose text the message holds is not repeated.
fn message(error: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in error.chain() {
        let part = cause.to_string();
        if !text.contains(&part) {
            if !text.is_empty() {
                text.push_str(": ");
            }
            text.push_str(&part);
        }
    }
    text
}
