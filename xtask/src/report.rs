//! REPORT.md and summary.json: our numbers beside the papers', section by section.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, bail};

/// How an item of a paper was reproduced.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Status {
    /// From the paper's own inputs.
    Reproduced,
    /// Reproduced with a documented stand-in for inputs the paper does not publish.
    StandIn(String),
    /// Part of the item is reproduced; what is still missing.
    Partial(String),
    /// Cannot be reproduced, and why.
    NotReproducible(String),
    /// Computed, but the paper's phenomenon is absent from our result, and why.
    NotReproduced(String),
}

impl Status {
    fn label(&self) -> String {
        match self {
            Status::Reproduced => "reproduced".to_owned(),
            Status::StandIn(why) => format!("reproduced with a stand-in: {why}"),
            Status::Partial(what) => format!("partly reproduced: {what}"),
            Status::NotReproducible(why) => format!("not reproducible: {why}"),
            Status::NotReproduced(why) => format!("not reproduced: {why}"),
        }
    }
}

/// One section of the report (a figure, a table or a note).
#[derive(Debug, Clone)]
pub struct Section {
    id: String,
    title: String,
    body: String,
    rows: Vec<Row>,
}

#[derive(Debug, Clone)]
struct Row {
    quantity: String,
    unit: String,
    paper: Option<f64>,
    ours: f64,
}

impl Section {
    /// Appends a paragraph of Markdown.
    pub fn text(&mut self, markdown: &str) -> &mut Self {
        self.body.push_str(markdown.trim());
        self.body.push_str("\n\n");
        self
    }

    /// Embeds `fig/<figure_id>.png`, linking the SVG and the data.
    pub fn figure(&mut self, figure_id: &str) -> &mut Self {
        let _ = write!(
            self.body,
            "![{figure_id}](fig/{figure_id}.png)\n\n([SVG](fig/{figure_id}.svg), \
             [data](data/{figure_id}.csv))\n\n"
        );
        self
    }
}

/// The whole reproduction: sections in the papers' order, a catalogue and the summary.
#[derive(Debug, Default)]
pub struct Report {
    mode: String,
    catalogue: Vec<(String, String, Status)>,
    sections: Vec<Section>,
    summary: BTreeMap<String, f64>,
    meanings: BTreeMap<String, String>,
}

impl Report {
    /// An empty report for `mode` ("quick" or "full").
    pub fn new(mode: &str) -> Self {
        Self {
            mode: mode.to_owned(),
            ..Self::default()
        }
    }

    /// Lists a paper item (figure or table) with its status in the summary table.
    pub fn catalogue(&mut self, id: &str, label: &str, status: Status) {
        self.catalogue
            .push((id.to_owned(), label.to_owned(), status));
    }

    /// The short status word of the catalogued item `id` ("reproduced", "stand-in",
    /// "partial", "not reproducible", "not reproduced"), or "section" for an uncatalogued one.
    pub fn status_word(&self, id: &str) -> &'static str {
        match self.catalogue.iter().find(|e| e.0 == id).map(|e| &e.2) {
            Some(Status::Reproduced) => "reproduced",
            Some(Status::StandIn(_)) => "stand-in",
            Some(Status::Partial(_)) => "partial",
            Some(Status::NotReproducible(_)) => "not reproducible",
            Some(Status::NotReproduced(_)) => "not reproduced",
            None => "section",
        }
    }

    /// How many catalogued items have each status word, in a fixed order.
    pub fn status_counts(&self) -> Vec<(&'static str, usize)> {
        [
            "reproduced",
            "stand-in",
            "partial",
            "not reproduced",
            "not reproducible",
        ]
        .into_iter()
        .map(|w| {
            (
                w,
                self.catalogue
                    .iter()
                    .filter(|e| self.status_word(&e.0) == w)
                    .count(),
            )
        })
        .collect()
    }

    /// Replaces the catalogued status of `id` with one judged from the result (e.g. "not
    /// reproduced" when the paper's phenomenon is absent).
    ///
    /// # Errors
    /// When `id` is not in the catalogue.
    pub fn set_status(&mut self, id: &str, status: Status) -> anyhow::Result<()> {
        let entry = self
            .catalogue
            .iter_mut()
            .find(|e| e.0 == id)
            .with_context(|| format!("set_status: `{id}` is not catalogued"))?;
        entry.2 = status;
        Ok(())
    }

    /// Starts a section and returns it for writing.
    pub fn section(&mut self, id: &str, title: &str) -> &mut Section {
        self.sections.push(Section {
            id: id.to_owned(),
            title: title.to_owned(),
            body: String::new(),
            rows: Vec::new(),
        });
        self.sections.last_mut().expect("just pushed")
    }

    /// Appends a paragraph to the last section, after what it already holds.
    pub fn text_on_last(&mut self, markdown: &str) -> anyhow::Result<()> {
        self.sections
            .last_mut()
            .context("text_on_last() before any section")?
            .text(markdown);
        Ok(())
    }

    /// Embeds a figure in the last section.
    pub fn figure_on_last(&mut self, figure_id: &str) -> anyhow::Result<()> {
        self.sections
            .last_mut()
            .context("figure_on_last() before any section")?
            .figure(figure_id);
        Ok(())
    }

    /// Records `value` under `key` in summary.json and, with the paper's value when it has
    /// one, as a row of the comparison table of the last section.
    pub fn quote(
        &mut self,
        key: &str,
        meaning: &str,
        unit: &str,
        paper: Option<f64>,
        ours: f64,
    ) -> anyhow::Result<()> {
        if !ours.is_finite() {
            bail!("{key} is not finite ({ours})");
        }
        self.summary.insert(key.to_owned(), ours);
        self.meanings.insert(key.to_owned(), meaning.to_owned());
        if let Some(p) = paper {
            let paper_key = format!("{key}.paper");
            self.summary.insert(paper_key.clone(), p);
            self.meanings
                .insert(paper_key, format!("the paper's printed value of {key}"));
        }
        let section = self
            .sections
            .last_mut()
            .context("quote() before any section")?;
        section.rows.push(Row {
            quantity: format!("{meaning} (`{key}`)"),
            unit: unit.to_owned(),
            paper,
            ours,
        });
        Ok(())
    }

    /// The summary keys and their meanings.
    #[cfg(test)]
    pub fn meanings(&self) -> &BTreeMap<String, String> {
        &self.meanings
    }

    /// Writes REPORT.md and summary.json into `dir`.
    pub fn write(&self, dir: &Path) -> anyhow::Result<()> {
        let mut md = String::new();
        md.push_str("# pararoll reproduction report\n\n");
        let _ = writeln!(
            md,
            "Mode: **{}** (`--quick` runs the same code with fewer realisations). \
             Generated by `cargo xtask reproduce-figures`. p1 = `000_f7f12e934f942ff1.txt` \
             (models of extreme roll in head waves), p2 = `001_80ec026e7026a749.txt` \
             (linear filter and moment equations).\n",
            self.mode
        );
        md.push_str("## Summary\n\n| item | status |\n|---|---|\n");
        for (id, label, status) in &self.catalogue {
            let link = if self.sections.iter().any(|s| &s.id == id) {
                format!("[{label}](#{})", anchor(id))
            } else {
                label.clone()
            };
            let _ = writeln!(md, "| {link} | {} |", status.label());
        }
        md.push('\n');
        for s in &self.sections {
            let _ = writeln!(md, "<a id=\"{}\"></a>\n## {}\n", anchor(&s.id), s.title);
            md.push_str(&s.body);
            if !s.rows.is_empty() {
                md.push_str("| quantity | unit | paper | ours | relative difference |\n");
                md.push_str("|---|---|---|---|---|\n");
                for r in &s.rows {
                    let (paper, diff) = match r.paper {
                        Some(p) if p != 0.0 => (
                            significant(p),
                            format!("{:+.2} %", 100.0 * (r.ours - p) / p.abs()),
                        ),
                        Some(p) => (format!("{p}"), "—".to_owned()),
                        None => ("—".to_owned(), "—".to_owned()),
                    };
                    let _ = writeln!(
                        md,
                        "| {} | {} | {} | {} | {} |",
                        r.quantity,
                        r.unit,
                        paper,
                        significant(r.ours),
                        diff
                    );
                }
                md.push('\n');
            }
        }
        std::fs::write(dir.join("REPORT.md"), md).context("writing REPORT.md")?;
        let json = serde_json::to_string_pretty(&self.summary)?;
        std::fs::write(dir.join("summary.json"), json + "\n").context("writing summary.json")?;
        Ok(())
    }
}

fn anchor(id: &str) -> String {
    id.replace('.', "-")
}

/// Six significant digits, for tables.
fn significant(x: f64) -> String {
    if x == 0.0 {
        return "0".to_owned();
    }
    let magnitude = x.abs().log10().floor();
    if (-3.0..6.0).contains(&magnitude) {
        let decimals = (5.0 - magnitude).max(0.0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.5e}")
    }
}
