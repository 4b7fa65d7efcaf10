//! `pararoll`: the command line of the parametric-roll chain. One subcommand per layer.
//!
//! Output goes to stdout (CSV by default, JSON with `--json`); errors go to stderr and the
//! process exits with status 1.

mod omega_grid;
mod spectrum_args;
mod spectrum_command;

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
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Spectrum(cmd) => cmd.run(&mut std::io::stdout().lock()),
    };
    if let Err(error) = result {
        eprintln!("error: {error:#}");
        std::process::exit(1);
    }
}
