//! The `--omega START:STOP:STEP` frequency grid option.

use anyhow::{Context, bail};

/// A uniform frequency grid in rad/s, both ends included when STOP falls on the grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OmegaGrid {
    start: f64,
    stop: f64,
    step: f64,
}

impl OmegaGrid {
    /// The grid points, rad/s.
    pub fn points(&self) -> impl Iterator<Item = f64> {
        let n = ((self.stop - self.start) / self.step + 1e-9).floor() as usize;
        let (start, step) = (self.start, self.step);
        (0..=n).map(move |i| start + step * i as f64)
    }
}

impl std::str::FromStr for OmegaGrid {
    type Err = anyhow::Error;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let parts: Vec<&str> = text.split(':').collect();
        if parts.len() != 3 {
            bail!("expected START:STOP:STEP in rad/s, e.g. 0.05:3:0.01, got `{text}`");
        }
        let parse = |name: &str, s: &str| -> anyhow::Result<f64> {
            s.trim()
                .parse::<f64>()
                .with_context(|| format!("{name} `{s}` is not a number"))
        };
        let (start, stop, step) = (
            parse("START", parts[0])?,
            parse("STOP", parts[1])?,
            parse("STEP", parts[2])?,
        );
        if !(start.is_finite() && start >= 0.0) {
            bail!("START = {start} rad/s must be finite and >= 0");
        }
        if !(stop.is_finite() && stop > start) {
            bail!("STOP = {stop} rad/s must be finite and > START = {start}");
        }
        if !(step.is_finite() && step > 0.0) {
            bail!("STEP = {step} rad/s must be finite and > 0");
        }
        if (stop - start) / step > 1e7 {
            bail!("the grid would have more than 1e7 points; use a larger STEP");
        }
        Ok(Self { start, stop, step })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_includes_the_stop() {
        let g: OmegaGrid = "0.1:0.5:0.1".parse().unwrap();
        let p: Vec<f64> = g.points().collect();
        assert_eq!(p.len(), 5);
        assert!((p[4] - 0.5).abs() < 1e-12);
    }

    #[test]
    fn rejects_nonsense() {
        for bad in ["1:0:0.1", "0:1", "0:1:0", "a:1:0.1", "-1:1:0.1", "0:inf:1"] {
            assert!(bad.parse::<OmegaGrid>().is_err(), "{bad}");
        }
    }
}
