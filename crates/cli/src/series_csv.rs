//! Reading a two-column time series CSV (`t_s,<value>` with a header row).

use std::path::Path;

use anyhow::bail;

use crate::numeric_csv;

/// A uniformly sampled series read from CSV.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Name of the value column (from the header).
    pub name: String,
    /// Sample interval, s.
    pub dt_s: f64,
    /// The values.
    pub values: Vec<f64>,
}

/// Reads `path`: a header row, then rows `t,value` with t uniformly spaced.
pub fn read(path: &Path) -> anyhow::Result<Series> {
    let table = numeric_csv::read(path, 2, "t_s,eta_m")?;
    if !table.columns[0].to_ascii_lowercase().starts_with('t') {
        bail!(
            "{}: header column 1 is `{}`: expected the time, `t_s`",
            path.display(),
            table.columns[0]
        );
    }
    let t: Vec<f64> = table.rows.iter().map(|r| r[0]).collect();
    let values: Vec<f64> = table.rows.iter().map(|r| r[1]).collect();
    if t.len() < 2 {
        bail!("{}: need at least two samples", path.display());
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    if !(dt > 0.0) {
        bail!("{}: times must increase", path.display());
    }
    for (k, pair) in t.windows(2).enumerate() {
        if ((pair[1] - pair[0]) / dt - 1.0).abs() > 1e-6 {
            bail!(
                "{}: samples must be uniformly spaced; step {} differs from the mean step {dt} s",
                path.display(),
                k + 1
            );
        }
    }
    Ok(Series {
        name: table.columns[1].clone(),
        dt_s: dt,
        values,
    })
}
