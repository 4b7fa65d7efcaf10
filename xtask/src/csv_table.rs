//! The `data/<id>.csv` files: the exact numbers behind each figure.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, bail};

/// A table of named columns (names carry units, e.g. `omega_rad_s`).
#[derive(Debug, Clone, Default)]
pub struct CsvTable {
    columns: Vec<(String, Vec<f64>)>,
}

impl CsvTable {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a column; all columns must have the same length when written.
    pub fn column(mut self, name: impl Into<String>, values: Vec<f64>) -> Self {
        self.columns.push((name.into(), values));
        self
    }

    /// Writes the table with a header row.
    pub fn write(&self, path: &Path) -> anyhow::Result<()> {
        let rows = self.columns.first().map_or(0, |c| c.1.len());
        if let Some((name, _)) = self.columns.iter().find(|c| c.1.len() != rows) {
            bail!("column {name} of {} has the wrong length", path.display());
        }
        let mut text = String::new();
        let header: Vec<&str> = self.columns.iter().map(|c| c.0.as_str()).collect();
        text.push_str(&header.join(","));
        text.push('\n');
        for r in 0..rows {
            for (i, (_, values)) in self.columns.iter().enumerate() {
                if i > 0 {
                    text.push(',');
                }
                write!(text, "{}", values[r])?;
            }
            text.push('\n');
        }
        std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
    }
}
