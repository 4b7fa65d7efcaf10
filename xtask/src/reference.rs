//! The papers' printed numbers, copied into `xtask/reference/` so no build reads outside the
//! repository.

use anyhow::{Context, anyhow};
use serde_json::Value;

const P1: &str = include_str!("../reference/p1.json");
const P2: &str = include_str!("../reference/p2.json");

/// Printed numbers of both papers.
#[derive(Debug, Clone)]
pub struct Reference {
    p1: Value,
    p2: Value,
}

impl Reference {
    /// Parses the embedded JSON files.
    pub fn load() -> anyhow::Result<Self> {
        Ok(Self {
            p1: serde_json::from_str(P1).context("xtask/reference/p1.json")?,
            p2: serde_json::from_str(P2).context("xtask/reference/p2.json")?,
        })
    }

    /// A number of p1 at a `/`-separated JSON pointer, e.g. `/fig1.8/Hs_m_printed`.
    pub fn p1(&self, pointer: &str) -> anyhow::Result<f64> {
        number(&self.p1, pointer).with_context(|| format!("p1.json{pointer}"))
    }

    /// A number of p2 at a JSON pointer, e.g. `/sea_state/H13_m`.
    pub fn p2(&self, pointer: &str) -> anyhow::Result<f64> {
        number(&self.p2, pointer).with_context(|| format!("p2.json{pointer}"))
    }
}

fn number(v: &Value, pointer: &str) -> anyhow::Result<f64> {
    v.pointer(pointer)
        .and_then(Value::as_f64)
        .ok_or_else(|| anyhow!("no number at this path"))
}
