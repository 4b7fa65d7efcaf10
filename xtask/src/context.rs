//! What every figure needs: where to write, which mode, the papers' numbers.

use std::path::{Path, PathBuf};

use crate::reference::Reference;

/// The shared inputs of the figure builders.
#[derive(Debug)]
pub struct Context {
    out: PathBuf,
    /// The papers' printed numbers.
    pub reference: Reference,
}

impl Context {
    /// A context writing below `out` (which must contain `fig/` and `data/`).
    pub fn new(out: PathBuf, reference: Reference) -> Self {
        Self { out, reference }
    }

    /// `fig/<id>` without extension.
    pub fn figure_stem(&self, id: &str) -> PathBuf {
        self.out.join("fig").join(id)
    }

    /// `data/<id>.csv`.
    pub fn data_path(&self, id: &str) -> PathBuf {
        self.out.join("data").join(format!("{id}.csv"))
    }

    /// The output directory.
    pub fn out(&self) -> &Path {
        &self.out
    }
}
