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
    /// The item's code returned an error (the reason) and the run went on without it.
    Failed(String),
}

impl Status {
    fn label(&self) -> String {
        match self {
            Status::Reproduced => "reproduced".to_owned(),
            Status::StandIn(why) => format!("reproduced with a stand-in: {why}"),
            Status::Partial(what) => format!("partly reproduced: {what}"),
            Status::NotReproducible(why) => format!("not reproducible: {why}"),
            Status::NotReproduced(why) => format!("not reproduced: {why}"),
            Status::Failed(why) => format!("failed: {why}"),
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

/// p1, as cited in REPORT.md and the docs (title and authors from the paper's first lines).
pub const P1_CITATION: &str = "C. Archer, E. F. G. van Daalen, S. Dobberschütz, M.-F. Godeau, \
    J. Grasman, M. Günsing, M. Muskulus, A. Pischanskyy and M. Wakker, “Dynamical Models of \
    Extreme Rolling of Vessels in Head Waves”, Chapter 1 of the Proceedings of the 63rd \
    European Study Group Mathematics with Industry (SWI 2008), Enschede, 2008.";

/// p2, as cited in REPORT.md and the docs (title and authors from the paper's first lines).
pub const P2_CITATION: &str = "Y. Maruyama, A. Maki, L. Dostal and N. Umeda, “Application of \
    Linear Filter and Moment Equation for Parametric Rolling in Irregular Longitudinal Waves”, \
    Journal of Marine Science and Technology, 2022.";

/// The whole reproduction: sections in the papers' order, a catalogue and the summary.
#[derive(Debug, Default)]
pub struct Report {
    mode: String,
    catalogue: Vec<(String, String, Status)>,
    sections: Vec<Section>,
    /// Uncatalogued paper items whose sections stand right after a catalogued one's.
    placements: Vec<(String, String)>,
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

    /// Places the section of `id`, a paper item that is not catalogued on its own (p2 Table 6,
    /// listed with Table 5), right after the section of the catalogued item `after`.
    pub fn place_after(&mut self, id: &str, after: &str) {
        self.placements.push((id.to_owned(), after.to_owned()));
    }

    /// The sections in the papers' order: catalogued items in the catalogue's order (which is
    /// p1's, then p2's), an item placed with [`Report::place_after`] right after its
    /// companion, and everything else (beyond the papers) last, in the order it was opened.
    fn ordered_sections(&self) -> Vec<&Section> {
        let position = |id: &str| self.catalogue.iter().position(|e| e.0 == id);
        let key = |index: usize, s: &Section| match position(&s.id) {
            Some(p) => (p, 0, index),
            None => match self
                .placements
                .iter()
                .find(|(id, _)| *id == s.id)
                .and_then(|(_, after)| position(after))
            {
                Some(p) => (p, 1, index),
                None => (usize::MAX, 0, index),
            },
        };
        let mut keyed: Vec<_> = self
            .sections
            .iter()
            .enumerate()
            .map(|(i, s)| (key(i, s), s))
            .collect();
        keyed.sort_by_key(|(k, _)| *k);
        keyed.into_iter().map(|(_, s)| s).collect()
    }

    /// The ids of the sections in the order REPORT.md prints them.
    #[cfg(test)]
    pub fn section_ids(&self) -> Vec<&str> {
        self.ordered_sections()
            .into_iter()
            .map(|s| s.id.as_str())
            .collect()
    }

    /// The short status word of the catalogued item `id` ("reproduced", "stand-in",
    /// "partial", "not reproducible", "not reproduced", "failed"), or "section" for an
    /// uncatalogued one.
    pub fn status_word(&self, id: &str) -> &'static str {
        match self.catalogue.iter().find(|e| e.0 == id).map(|e| &e.2) {
            Some(Status::Reproduced) => "reproduced",
            Some(Status::StandIn(_)) => "stand-in",
            Some(Status::Partial(_)) => "partial",
            Some(Status::NotReproducible(_)) => "not reproducible",
            Some(Status::NotReproduced(_)) => "not reproduced",
            Some(Status::Failed(_)) => "failed",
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
            "failed",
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

    /// Records that item `id` failed with `reason`: its status becomes "failed" (an item not
    /// in the catalogue is added to it), its section (opened here, titled after the item, when
    /// the item had not opened one) states the failure and the reason, and summary.json gets
    /// `failed.<id>` = 1.
    pub fn mark_failed(&mut self, id: &str, reason: &str) {
        let status = Status::Failed(reason.to_owned());
        let label = match self.catalogue.iter_mut().find(|e| e.0 == id) {
            Some(entry) => {
                entry.2 = status;
                entry.1.clone()
            }
            None => {
                self.catalogue.push((id.to_owned(), id.to_owned(), status));
                id.to_owned()
            }
        };
        let note = format!("**Status: failed.** {}", reason.trim());
        match self.sections.iter_mut().find(|s| s.id == id) {
            Some(section) => {
                section.text(&note);
            }
            None => {
                self.section(id, &format!("{label} — failed")).text(&note);
            }
        }
        let key = format!("failed.{id}");
        self.summary.insert(key.clone(), 1.0);
        self.meanings
            .insert(key, format!("1 when item `{id}` failed: {}", reason.trim()));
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
             Generated by `cargo xtask reproduce-figures`. The two papers:\n\n\
             - **p1**: {P1_CITATION}\n\
             - **p2**: {P2_CITATION}\n\n\
             Sections follow the papers' order (p1, then p2, by figure and table), with the \
             items beyond the papers last.\n",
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
        for s in self.ordered_sections() {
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
                        if r.unit.is_empty() { "—" } else { &r.unit },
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The sections a full run opens, in the order it opens them: each item of
    /// `figures::ALL` in its order, followed by the sections it opens beyond its own
    /// (`figures::ALSO_OPENS`).
    fn opened() -> Vec<&'static str> {
        use crate::figures::{ALL, ALSO_OPENS};
        for (id, _) in ALSO_OPENS {
            assert!(
                ALL.iter().any(|(a, _)| a == id),
                "{id} is not in figures::ALL"
            );
        }
        ALL.iter()
            .flat_map(|(id, _)| {
                let also = ALSO_OPENS
                    .iter()
                    .find(|(a, _)| a == id)
                    .map_or(&[][..], |(_, more)| *more);
                std::iter::once(*id).chain(also.iter().copied())
            })
            .collect()
    }

    #[test]
    fn sections_are_printed_in_the_papers_order() {
        let mut report = Report::new("quick");
        crate::catalogue::list_all(&mut report);
        for id in opened() {
            report.section(id, &format!("title of {id}"));
        }
        let expected = [
            // p1, by figure (with the items p1 states without a figure where it states them)
            "p1-fig1.2",
            "p1-ince-strutt",
            "p1-fig1.5",
            "p1-sdpm-energy",
            "p1-fig1.7a",
            "p1-fig1.7b",
            "p1-fig1.8",
            "p1-fig1.8-hs",
            "p1-fig1.8-1.9-ship",
            "p1-fig1.10",
            // p2, figures and tables as p2 prints them
            "p2-table1",
            "p2-fig1",
            "p2-fig2",
            "p2-table2",
            "p2-fig3",
            "p2-fig4",
            "p2-fig5",
            "p2-table3",
            "p2-fig8",
            "p2-fig9",
            "p2-table4",
            "p2-table5",
            "p2-table6",
            "p2-fig10",
            "p2-fig12",
            "p2-fig13",
            "p2-fig14",
            "p2-fig15",
            "p2-fig16",
            "p2-fig17",
            "p2-table7",
            // beyond the papers, in the order they ran
            "hull-dtc",
            "p2-closure-mc",
            "threshold-map",
            "method-map",
        ];
        assert_eq!(report.section_ids(), expected);
        // REPORT.md prints them so.
        let dir = std::env::temp_dir().join(format!("pararoll-order-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        report.write(&dir).unwrap();
        let md = std::fs::read_to_string(dir.join("REPORT.md")).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        let printed: Vec<&str> = md
            .lines()
            .filter_map(|l| l.strip_prefix("## title of "))
            .collect();
        assert_eq!(printed, expected);
    }

    #[test]
    fn quotes_land_in_the_section_open_when_quoted() {
        let mut report = Report::new("quick");
        report.section("p2-fig13", "Figure 13");
        report
            .quote("p2.fig13.l1", "L1 of Fig 13", "—", None, 0.5)
            .unwrap();
        report.section("p2-fig15", "Figure 15");
        report
            .quote("p2.fig15.type1.l1_vs_sde", "L1 of Fig 15", "—", None, 0.25)
            .unwrap();
        let rows = |id: &str| -> Vec<String> {
            let s = report.sections.iter().find(|s| s.id == id).unwrap();
            s.rows.iter().map(|r| r.quantity.clone()).collect()
        };
        assert_eq!(rows("p2-fig13"), ["L1 of Fig 13 (`p2.fig13.l1`)"]);
        assert_eq!(
            rows("p2-fig15"),
            ["L1 of Fig 15 (`p2.fig15.type1.l1_vs_sde`)"]
        );
    }

    #[test]
    fn the_header_cites_both_papers_without_file_names() {
        let report = Report::new("quick");
        let dir = std::env::temp_dir().join(format!("pararoll-cite-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        report.write(&dir).unwrap();
        let md = std::fs::read_to_string(dir.join("REPORT.md")).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        for part in [
            "Dynamical Models of Extreme Rolling of Vessels in Head Waves",
            "Archer",
            "Grasman",
            "2008",
            "Application of Linear Filter and Moment Equation for Parametric Rolling in Irregular Longitudinal Waves",
            "Maruyama",
            "Umeda",
            "Journal of Marine Science and Technology",
            "2022",
        ] {
            assert!(md.contains(part), "{part} missing from the header");
        }
        assert!(!md.contains(".txt"), "a file name in the header");
    }

    #[test]
    fn mark_failed_sets_status_section_and_summary() {
        let mut report = Report::new("quick");
        report.catalogue("p2-fig15", "p2 Figure 15", Status::Reproduced);
        report.mark_failed("p2-fig15", "reproducing p2-fig15: no root");
        report.mark_failed("beyond-x", "broken");
        assert_eq!(report.status_word("p2-fig15"), "failed");
        assert_eq!(report.status_word("beyond-x"), "failed");
        let failed = report.status_counts().into_iter().find(|c| c.0 == "failed");
        assert_eq!(failed, Some(("failed", 2)));
        let dir = std::env::temp_dir().join(format!("pararoll-report-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        report.write(&dir).unwrap();
        let md = std::fs::read_to_string(dir.join("REPORT.md")).unwrap();
        let json = std::fs::read_to_string(dir.join("summary.json")).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        assert!(md.contains("## p2 Figure 15 — failed"), "{md}");
        assert!(md.contains("**Status: failed.** reproducing p2-fig15: no root"));
        assert!(md.contains("| failed: broken |"));
        assert!(json.contains("\"failed.p2-fig15\": 1.0"), "{json}");
        assert!(json.contains("\"failed.beyond-x\": 1.0"));
    }
}
