//! `cargo xtask`: project automation. One module per command.
//!
//! - `cargo xtask reproduce-figures [--quick] [--only ID] [--out DIR]` regenerates every
//!   figure and table of both reference papers with a report (see docs/reproduction.md).
//! - `cargo xtask bench [--peers] [--python]` prints the headline performance figures.

mod bench;
mod bench_bindings;
mod best_of;
mod catalogue;
mod context;
mod csv_table;
mod figures;
mod golden;
mod record_moments;
mod reference;
mod report;
mod reproduce_figures;
mod shared_results;
mod study;

use std::path::PathBuf;

use clap::{Parser, Subcommand};

#[derive(Debug, Parser)]
#[command(name = "xtask", about = "pararoll project automation")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Regenerate every figure and table of both papers, with REPORT.md and summary.json.
    ReproduceFigures(reproduce_figures::Options),
    /// Print the headline performance figures (and, with --peers, Python/numpy peers).
    Bench(bench::Options),
}

/// The workspace root (the parent of `xtask/`).
pub fn project_root() -> PathBuf {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().map_or(manifest.clone(), PathBuf::from)
}

fn main() -> anyhow::Result<()> {
    match Cli::parse().command {
        Command::ReproduceFigures(options) => reproduce_figures::run(&options).map(|_| ()),
        Command::Bench(options) => bench::run(&options),
    }
}
