//! The `START:STOP:COUNT` option of chart grids.

use anyhow::{Context, bail};

/// `count` evenly spaced values from `start` to `stop` inclusive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearRange {
    /// First value.
    pub start: f64,
    /// Last value.
    pub stop: f64,
    /// Number of values (≥ 2).
    pub count: usize,
}

impl std::str::FromStr for LinearRange {
    type Err = anyhow::Error;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let parts: Vec<&str> = text.split(':').collect();
        if parts.len() != 3 {
            bail!("expected START:STOP:COUNT, e.g. 0:5:101, got `{text}`");
        }
        let start: f64 = parts[0]
            .trim()
            .parse()
            .with_context(|| format!("START `{}`", parts[0]))?;
        let stop: f64 = parts[1]
            .trim()
            .parse()
            .with_context(|| format!("STOP `{}`", parts[1]))?;
        let count: usize = parts[2]
            .trim()
            .parse()
            .with_context(|| format!("COUNT `{}`", parts[2]))?;
        if !(start.is_finite() && stop.is_finite() && stop > start) {
            bail!("need finite START < STOP, got {start}:{stop}");
        }
        if !(2..=2000).contains(&count) {
            bail!("COUNT = {count} must be between 2 and 2000");
        }
        Ok(Self { start, stop, count })
    }
}
