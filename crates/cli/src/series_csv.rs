//! Reading a two-column time series CSV (`t_s,<value>` with a header row).

use std::path::Path;

use anyhow::{Context, bail};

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
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().context("the file is empty")?;
    let columns: Vec<&str> = header.split(',').map(str::trim).collect();
    if columns.len() < 2 {
        bail!(
            "{}: the header must name two columns, e.g. t_s,eta_m",
            path.display()
        );
    }
    let mut t = Vec::new();
    let mut values = Vec::new();
    for (i, line) in lines {
        let mut fields = line.split(',');
        let mut number = |what: &str| -> anyhow::Result<f64> {
            let field = fields
                .next()
                .with_context(|| format!("{}:{}: missing {what}", path.display(), i + 1))?;
            let v: f64 = field.trim().parse().with_context(|| {
                format!(
                    "{}:{}: {what} `{}` is not a number",
                    path.display(),
                    i + 1,
                    field.trim()
                )
            })?;
            if !v.is_finite() {
                bail!("{}:{}: {what} is not finite", path.display(), i + 1);
            }
            Ok(v)
        };
        t.push(number("time")?);
        values.push(number("value")?);
    }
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
        name: columns[1].to_owned(),
        dt_s: dt,
        values,
    })
}
