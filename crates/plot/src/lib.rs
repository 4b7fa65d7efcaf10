//! # pararoll-plot
//!
//! Line charts of the parametric-roll chain, rendered to SVG and PNG with embedded DejaVu fonts
//! (no system fonts needed), and output directories written atomically (a failed run leaves
//! earlier output untouched). The science lives in the layer crates; this crate only draws and
//! writes.
//!
//! - [`LineChart`] of [`Series`]: [`LineChart::render`] (one panel) and
//!   [`LineChart::render_pdf_panels`] (a density on linear axes and with its tails on a log
//!   axis, as p2 draws its roll PDFs, Figs 3, 6, 13–16).
//! - [`HeatMap`]: values on a grid of cells (uneven spacing allowed, blank cells hatched),
//!   coloured by a [`ColourScale`] (viridis, or blue–white–red about a centre) with a colour
//!   bar, optionally each cell's value written in it; [`HeatMapPanels`] draws several side by
//!   side with one shared colour bar. Both files are drawn in full and then written
//!   atomically; a map that cannot be drawn is a [`PlotError::InvalidHeatMap`] naming the
//!   field.
//! - [`StagedDir`]: write into a staging directory, then [`StagedDir::commit`]; it replaces
//!   only a directory an earlier run wrote (its [`MANIFEST_NAME`] lists every entry) or an
//!   empty one, and refuses an output that is, or contains, an input.
//! - [`write_file_atomically`]: one output file, through a fresh temporary, never over an
//!   input, a device, a FIFO or a link.
//! - Every failure is a [`PlotError`] naming the file.
//!
//! ## Example
//!
//! ```
//! use pararoll_plot::{LineChart, Series, StagedDir};
//! let out = std::env::temp_dir().join(format!("pararoll-plot-doc-{}", std::process::id()));
//! let staged = StagedDir::new(&out, &[])?;
//! let chart = LineChart {
//!     title: "GZ curve".into(),
//!     x_label: "heel φ (deg)".into(),
//!     y_label: "GZ (m)".into(),
//!     series: vec![Series::line("calm water", vec![(0.0, 0.0), (20.0, 0.6), (40.0, 0.9)])],
//! };
//! chart.render(&staged.path().join("gz"))?;
//! assert!(!out.exists()); // nothing appears before the commit
//! staged.commit()?;
//! assert!(out.join("gz.svg").is_file() && out.join("gz.png").is_file());
//! std::fs::remove_dir_all(&out).unwrap();
//! # Ok::<(), pararoll_plot::PlotError>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod axis;
mod chart;
mod colour_scale;
mod error;
mod heat_map;
mod output_path;
mod staged_dir;

pub use chart::{LineChart, Series};
pub use error::PlotError;
pub use heat_map::{ColourScale, HeatMap, HeatMapPanels};
pub use output_path::write_file_atomically;
pub use staged_dir::{MANIFEST_NAME, StagedDir};
