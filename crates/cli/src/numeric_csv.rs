//! The one CSV reader of the command line's numeric inputs (series, waiting times, maxima):
//! `#` comment lines, then a required header naming the columns, then rows of finite numbers
//! with exactly as many fields as the header. Every error names the file and the line.

use std::path::Path;

use anyhow::{Context, bail};

/// A table of finite numbers with its column names.
#[derive(Debug, Clone, PartialEq)]
pub struct NumericTable {
    /// Column names from the header.
    pub columns: Vec<String>,
    /// The rows, each with one value per column.
    pub rows: Vec<Vec<f64>>,
}

/// Reads `path`, which must have `columns` columns named in its header (`example` shows one,
/// e.g. `duration_h,event`, for the message when the header is missing).
pub fn read(path: &Path, columns: usize, example: &str) -> anyhow::Result<NumericTable> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    parse(&text, columns, example).with_context(|| path.display().to_string())
}

/// As [`read`], from text.
pub fn parse(text: &str, columns: usize, example: &str) -> anyhow::Result<NumericTable> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let Some((h, header)) = lines.next() else {
        bail!("the file has no header and no data: expected a header `{example}`");
    };
    let names: Vec<String> = header.split(',').map(|f| f.trim().to_owned()).collect();
    if names.iter().any(|n| n.parse::<f64>().is_ok()) {
        bail!(
            "line {}: `{}` looks like data, not a header: the first line must name the columns, e.g. `{example}`",
            h + 1,
            header.trim()
        );
    }
    if names.len() != columns {
        bail!(
            "line {}: the header names {} column(s): expected {columns}, e.g. `{example}`",
            h + 1,
            names.len()
        );
    }
    let mut rows = Vec::new();
    for (i, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != columns {
            bail!(
                "line {}: {} field(s): expected {columns} ({})",
                i + 1,
                fields.len(),
                names.join(",")
            );
        }
        let row = fields
            .iter()
            .zip(&names)
            .map(|(f, name)| match f.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => bail!("line {}: {name} `{f}` is not finite", i + 1),
                Err(_) => bail!("line {}: {name} `{f}` is not a number", i + 1),
            })
            .collect::<anyhow::Result<Vec<f64>>>()?;
        rows.push(row);
    }
    Ok(NumericTable {
        columns: names,
        rows,
    })
}

impl NumericTable {
    /// Checks the header against the names a reader needs, column by column (`None`: any
    /// name), so that columns given in another order or unit are refused, not misread.
    pub fn expect_names(&self, names: &[Option<&str>]) -> anyhow::Result<()> {
        for (i, (got, want)) in self.columns.iter().zip(names).enumerate() {
            if let Some(want) = want
                && !got.eq_ignore_ascii_case(want)
            {
                bail!("header column {} is `{got}`: expected `{want}`", i + 1);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_header_is_required_and_rows_are_checked() {
        let t = parse("# made by hand\nt_s,eta_m\n0,1\n0.5,2\n", 2, "t_s,eta_m").unwrap();
        assert_eq!(t.rows, vec![vec![0.0, 1.0], vec![0.5, 2.0]]);
        let e = parse("0,1\n0.5,2\n", 2, "t_s,eta_m")
            .unwrap_err()
            .to_string();
        assert!(e.contains("looks like data"), "{e}");
        let e = parse("a,b\n1,2,3\n", 2, "a,b").unwrap_err().to_string();
        assert!(e.contains("line 2: 3 field(s)"), "{e}");
        let e = parse("a,b\n1,nan\n", 2, "a,b").unwrap_err().to_string();
        assert!(e.contains("b `nan` is not finite"), "{e}");
        assert!(parse("", 1, "x").is_err());
        let t = parse("hours,event\n1,0\n", 2, "duration_h,event").unwrap();
        let e = t
            .expect_names(&[Some("duration_h"), Some("event")])
            .unwrap_err();
        assert!(
            e.to_string().contains("`hours`: expected `duration_h`"),
            "{e}"
        );
    }
}
