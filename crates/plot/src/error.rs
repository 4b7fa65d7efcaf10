//! The error type of the plot crate.

use std::path::PathBuf;

/// Everything that can go wrong when drawing a chart or writing an output directory.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// A chart without a single finite point to draw.
    #[error("chart `{title}` has no finite (x, y) point to draw")]
    NothingToDraw {
        /// The chart's title.
        title: String,
    },
    /// The drawing backend failed (e.g. a file could not be written).
    #[error("drawing {path}: {message}")]
    Draw {
        /// The file being drawn.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
    /// A file-system operation failed.
    #[error("{action} {path}: {source}")]
    Io {
        /// What was being done ("creating", "moving aside", …).
        action: &'static str,
        /// The path it was done to.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// An output path this run may not write: it is an input or holds one, it is not a
    /// directory (or not a regular file, for a file output), or it holds files no run wrote.
    #[error("{path}: refused as an output: {reason}")]
    OutputRefused {
        /// The output path.
        path: PathBuf,
        /// Why, and what to do instead.
        reason: String,
    },
    /// The run's output could not be put in place; it is kept in its staging directory.
    #[error("{source}; this run's output is kept in {staging}")]
    OutputKept {
        /// Where the output is.
        staging: PathBuf,
        /// Why it could not be put in place.
        #[source]
        source: Box<PlotError>,
    },
    /// A heat map that cannot be drawn: an axis empty, not finite or not strictly increasing,
    /// values not of the grid's shape or not finite, or a colour scale without a range.
    #[error("heat map `{title}`: {field} {reason}")]
    InvalidHeatMap {
        /// The map's title.
        title: String,
        /// The offending field, as written in the source: `x`, `y[2]`, `values[1][3]`,
        /// `scale`, `maps[1].scale`, `columns`.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// An output path that does not end in a directory name (e.g. `/` or `..`).
    #[error("{path}: not a directory name")]
    NotADirectoryName {
        /// The rejected path.
        path: PathBuf,
    },
}

impl PlotError {
    pub(crate) fn io(
        action: &'static str,
        path: &std::path::Path,
    ) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.to_path_buf();
        move |source| Self::Io {
            action,
            path,
            source,
        }
    }
}
