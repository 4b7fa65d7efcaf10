//! What every figure needs: where to write, which mode, the papers' numbers.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use crate::reference::Reference;
use crate::shared_results::{
    ClosureResults, EffectiveWaveRecords, P2EncounterFilter, P2Filter, P2Restoring, RollMoments,
};
use crate::study::P2Study;

/// The shared inputs of the figure builders.
#[derive(Debug)]
pub struct Context {
    out: PathBuf,
    /// Fewer realisations (CI); the same code runs.
    pub quick: bool,
    /// The papers' printed numbers.
    pub reference: Reference,
    /// p2's sea state, ship and damping, read once from `reference`.
    pub p2: P2Study,
    /// p2's fitted effective-wave filter, computed once for every item that uses it.
    pub p2_filter: OnceLock<P2Filter>,
    /// p2's Fn = 0.04 encounter spectrum and our filter fitted to it, computed once.
    pub p2_filter_fn004: OnceLock<P2EncounterFilter>,
    /// p2's effective-wave records (superposition and SDE), computed once.
    pub p2_records: OnceLock<EffectiveWaveRecords>,
    /// The full-scale DTC mesh, read once.
    pub dtc_mesh: OnceLock<pararoll_hull::HullMesh>,
    /// The real-lines C11-class hull and its fitted restoring terms, computed once.
    pub p2_restoring: OnceLock<P2Restoring>,
    /// Roll moments of the SDE Monte Carlo ensembles by case ("fn0", "fn004", "shared"), for
    /// the closure items to compare against.
    pub p2_monte_carlo: std::sync::Mutex<std::collections::BTreeMap<String, RollMoments>>,
    /// The moment-closure solutions of p2 Tables 5–7, computed once.
    pub p2_closure: OnceLock<ClosureResults>,
}

impl Context {
    /// A context writing below `out` (which must contain `fig/` and `data/`).
    ///
    /// # Errors
    /// When the reference lacks a number of p2's study.
    pub fn new(out: PathBuf, quick: bool, reference: Reference) -> anyhow::Result<Self> {
        Ok(Self {
            out,
            quick,
            p2: P2Study::from_reference(&reference)?,
            reference,
            p2_filter: OnceLock::new(),
            p2_filter_fn004: OnceLock::new(),
            p2_records: OnceLock::new(),
            dtc_mesh: OnceLock::new(),
            p2_restoring: OnceLock::new(),
            p2_monte_carlo: std::sync::Mutex::new(std::collections::BTreeMap::new()),
            p2_closure: OnceLock::new(),
        })
    }

    /// `full` realisations normally, `quick` with `--quick`.
    pub fn realisations(&self, full: usize, quick: usize) -> usize {
        if self.quick { quick } else { full }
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
