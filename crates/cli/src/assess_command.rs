//! `pararoll assess --config FILE.toml`: the whole chain for one ship and its sea states, run
//! by `pararoll_assess::Assessment`; this shell reads the file, shows progress, draws and
//! writes the outputs.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::Args;
use pararoll_assess::{Assessment, ResolvedInputs};
use pararoll_plot::StagedDir;

use crate::assess_figure::render_roll_pdf;
use crate::assess_report::report_markdown;

/// `pararoll assess --config FILE.toml [--out DIR]`.
#[derive(Debug, Args)]
pub struct AssessCommand {
    /// The assessment TOML (docs/assess.md, examples/assess_c11_class.toml).
    #[arg(long, value_name = "FILE")]
    config: PathBuf,
    /// Also write result.json, report.md and one roll-PDF figure per sea state (SVG and PNG)
    /// into this directory.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

impl AssessCommand {
    /// Runs the chain and prints the JSON result.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let text = std::fs::read_to_string(&self.config)
            .with_context(|| format!("reading {}", self.config.display()))?;
        let spec =
            Assessment::from_toml_str(&text).with_context(|| self.config.display().to_string())?;
        // --out is written into a staging directory that replaces it only on success, and
        // only if it is new, empty or an earlier run's output; never over an input.
        let inputs = spec
            .ship()
            .input_paths(self.config.parent().unwrap_or(Path::new(".")));
        let mut input_refs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
        input_refs.push(&self.config);
        let staged = self
            .out
            .as_deref()
            .map(|dir| StagedDir::new(dir, &input_refs))
            .transpose()?;
        let bar = crate::progress::bar(0, "realisations");
        let tell = |done: usize, total: usize| {
            bar.set_length(total as u64);
            bar.set_position(done as u64);
        };
        let base = self.config.parent().unwrap_or(Path::new("."));
        let files = ResolvedInputs::read_with(spec.ship(), base, |p| std::fs::read(p))?;
        let result = spec.run(&files, Some(&tell))?;
        bar.finish_and_clear();
        warn_of(&result);
        let mut json = serde_json::to_value(&result)?;
        if let Some(dir) = staged.as_ref().map(StagedDir::path) {
            write_out_dir(dir, &result, spec.ship(), &mut json)?;
        }
        if let Some(dir) = staged {
            dir.commit()?;
        }
        serde_json::to_writer_pretty(&mut *out, &json)?;
        writeln!(out)?;
        // Everything is written; the exit status still says that the result is incomplete.
        if !result.failed_sea_states.is_empty() {
            let ids: Vec<String> = result
                .failed_sea_states
                .iter()
                .map(|f| f.sea_state.to_string())
                .collect();
            anyhow::bail!(
                "{} sea state(s) failed (sea_states[{}]): the operational rates and risks are lower bounds",
                ids.len(),
                ids.join("], sea_states[")
            );
        }
        Ok(())
    }
}

/// Warns on stderr of each sea state whose filter fit presses on its stability margin, and of
/// each sea state that failed.
fn warn_of(result: &pararoll_assess::AssessmentResult) {
    for st in result
        .sea_states
        .iter()
        .filter(|s| s.filter.at_stability_margin)
    {
        eprintln!(
            "warning: sea_states[{}]: the filter fit presses on its stability margin (relative L2 error {:.3}); check its spectrum",
            st.sea_state, st.filter.relative_l2_error
        );
    }
    for f in &result.failed_sea_states {
        eprintln!(
            "warning: sea_states[{}] failed at its {} and counts with a rate of zero (the operational rate is a lower bound): {}",
            f.sea_state, f.stage, f.reason
        );
    }
}

/// Writes `--out`'s roll-PDF figures, `result.json` (`json`, given each figure's name) and
/// `report.md` into the staging directory `dir`.
fn write_out_dir(
    dir: &Path,
    result: &pararoll_assess::AssessmentResult,
    ship: &pararoll_assess::ShipSpec,
    json: &mut serde_json::Value,
) -> anyhow::Result<()> {
    let mut figures = Vec::new();
    for (k, st) in result.sea_states.iter().enumerate() {
        let s = st.sea_state;
        let name = format!("sea_state_{s}_roll_pdf");
        let title = format!(
            "sea state {s}: {} Hs {:?} m, roll PDF",
            st.kind,
            st.hs.unwrap_or(f64::NAN)
        );
        let variance = st.monte_carlo.e_x1_sq_rad2;
        render_roll_pdf(
            &dir.join(&name),
            &title,
            &st.histogram,
            variance,
            st.pdf.as_ref(),
        )
        .with_context(|| format!("sea_states[{s}]: roll-PDF figure"))?;
        json["sea_states"][k]["figure"] = format!("{name}.svg").into();
        figures.push(format!("{name}.svg"));
    }
    std::fs::write(
        dir.join("result.json"),
        serde_json::to_string_pretty(&*json)?,
    )?;
    std::fs::write(
        dir.join("report.md"),
        report_markdown(result, ship, &figures),
    )?;
    Ok(())
}
