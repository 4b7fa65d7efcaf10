//! `cargo xtask reproduce-figures`: every figure and table of both papers, with a report.

use std::io::IsTerminal;
use std::path::PathBuf;

use anyhow::{Context as _, bail};
use indicatif::{ProgressBar, ProgressStyle};

use crate::context::Context;
use crate::figures;
use crate::reference::Reference;
use crate::report::Report;

/// Options of `reproduce-figures`.
#[derive(Debug, clap::Args)]
pub struct Options {
    /// Fewer realisations (for CI); the same code runs.
    #[arg(long)]
    pub quick: bool,
    /// Only the figures whose id starts with this (e.g. `p2-fig1`, `p1`).
    #[arg(long, value_name = "ID")]
    pub only: Option<String>,
    /// Output directory [default: target/reproduction].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// With `--quick` and every item: fail unless every number of summary.json is its
    /// golden value (xtask/golden/quick-summary.json, to the tolerances of
    /// docs/reproduction.md), every key is documented there, and the report's files are
    /// written (what `.ci/run` runs).
    #[arg(long)]
    pub check: bool,
}

/// Builds every selected item in turn, one line each on stderr (id, status as judged from the
/// result, seconds) under a progress bar on a terminal. An item that fails is marked in the
/// report and the rest go on; returns the bar and the failed ids.
fn build_items(
    selected: &[&(&'static str, figures::Build)],
    ctx: &Context,
    report: &mut Report,
) -> (ProgressBar, Vec<&'static str>) {
    let progress = if std::io::stderr().is_terminal() && std::env::var_os("CI").is_none() {
        ProgressBar::new(selected.len() as u64)
    } else {
        ProgressBar::hidden()
    };
    progress.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let mut failed = Vec::new();
    for (id, build) in selected.iter().copied() {
        progress.set_message(*id);
        let started = std::time::Instant::now();
        if let Err(e) = build(ctx, report) {
            let reason = format!("{e:#}");
            progress.suspend(|| eprintln!("{id}: failed: {reason}"));
            report.mark_failed(id, &reason);
            failed.push(*id);
        }
        progress.suspend(|| {
            eprintln!(
                "{id:<22} {:<17} {:>7.1} s",
                report.status_word(id),
                started.elapsed().as_secs_f64()
            )
        });
        progress.inc(1);
    }
    (progress, failed)
}

/// Runs the reproduction and returns the report (also written to disk). An item that fails is
/// marked in the report and the rest go on: the finished items are written, and the run then
/// returns an error naming the failed ones.
pub fn run(options: &Options) -> anyhow::Result<Report> {
    if options.check && (!options.quick || options.only.is_some()) {
        bail!("--check needs --quick and every item (the golden copy is of the whole quick run)");
    }
    let selected: Vec<_> = figures::ALL
        .iter()
        .filter(|(id, _)| options.only.as_deref().is_none_or(|p| id.starts_with(p)))
        .collect();
    if selected.is_empty() {
        let ids: Vec<&str> = figures::ALL.iter().map(|(id, _)| *id).collect();
        bail!(
            "--only {:?} matches no figure; ids are: {}",
            options.only.as_deref().unwrap_or(""),
            ids.join(", ")
        );
    }
    let out = options
        .out
        .clone()
        .unwrap_or_else(|| crate::project_root().join("target").join("reproduction"));
    // Everything goes into a staging directory that replaces `out` when the run ends: a run
    // that stops early (an error outside the items, or an interrupt) leaves the previous
    // report untouched.
    // The repository's own data and sources are inputs: `--out .` or `--out data` is refused.
    let root = crate::project_root();
    let inputs = [root.join("data"), root.join("xtask"), root.join("crates")];
    let inputs: Vec<&std::path::Path> = inputs.iter().map(PathBuf::as_path).collect();
    let staged = pararoll_plot::StagedDir::new(&out, &inputs)?;
    for sub in ["fig", "data"] {
        std::fs::create_dir_all(staged.path().join(sub))
            .with_context(|| format!("creating {}", staged.path().join(sub).display()))?;
    }
    let ctx = Context::new(
        staged.path().to_path_buf(),
        options.quick,
        Reference::load()?,
    )?;
    let mut report = Report::new(if options.quick { "quick" } else { "full" });
    crate::catalogue::list_all(&mut report);

    eprintln!(
        "reproducing {} items ({} mode) into {}",
        selected.len(),
        if options.quick { "quick" } else { "full" },
        ctx.out().display()
    );
    let (progress, failed) = build_items(&selected, &ctx, &mut report);
    progress.finish_and_clear();
    report.write(ctx.out())?;
    drop(ctx);
    staged.commit()?;
    let counts: Vec<String> = report
        .status_counts()
        .into_iter()
        .filter(|(_, n)| *n > 0)
        .map(|(w, n)| format!("{n} {w}"))
        .collect();
    eprintln!(
        "wrote {} — papers' items: {}",
        out.join("REPORT.md").display(),
        counts.join(", ")
    );
    if !failed.is_empty() {
        bail!(
            "{} item(s) failed and are marked in the report: {}",
            failed.len(),
            failed.join(", ")
        );
    }
    if options.check {
        check_quick_output(&report, &out)?;
    }
    Ok(report)
}

/// The checks of `--check` on a quick run's output in `dir`: every summary key documented
/// in docs/reproduction.md, every number at its golden value (value stability), the report's
/// files written.
fn check_quick_output(report: &Report, dir: &std::path::Path) -> anyhow::Result<()> {
    let docs = std::fs::read_to_string(crate::project_root().join("docs/reproduction.md"))?;
    let missing: Vec<&String> = report
        .meanings()
        .keys()
        .filter(|k| !docs.contains(&format!("`{k}`")))
        .collect();
    if !missing.is_empty() {
        bail!("summary keys not documented in docs/reproduction.md: {missing:?}");
    }
    let read = |path: &std::path::Path| -> anyhow::Result<std::collections::BTreeMap<String, f64>> {
        let text = std::fs::read_to_string(path).with_context(|| path.display().to_string())?;
        Ok(serde_json::from_str(&text)?)
    };
    let golden = crate::project_root().join("xtask/golden/quick-summary.json");
    let moved = crate::golden::differences(&read(&golden)?, &read(&dir.join("summary.json"))?);
    if !moved.is_empty() {
        bail!(
            "the quick reproduction's numbers moved from {} (update it in the same commit and say why):\n{}",
            golden.display(),
            moved.join("\n")
        );
    }
    for f in [
        "REPORT.md",
        "summary.json",
        "fig/p2-fig1.png",
        "fig/p2-fig1.svg",
        "data/p2-fig1.csv",
    ] {
        if !dir.join(f).is_file() {
            bail!("{f} missing from {}", dir.display());
        }
    }
    eprintln!("checked: every key documented, every number at its golden value, the files written");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The golden copy is of the whole quick run: `--check` on anything else is refused
    /// before any work. (The check itself runs in `.ci/run`: `reproduce-figures --quick
    /// --check`.)
    #[test]
    fn check_needs_the_whole_quick_run() {
        for (quick, only) in [(false, None), (true, Some("p1".to_owned()))] {
            let e = run(&Options {
                quick,
                only,
                out: None,
                check: true,
            })
            .unwrap_err();
            assert!(e.to_string().contains("--check needs --quick"), "{e}");
        }
    }
}
