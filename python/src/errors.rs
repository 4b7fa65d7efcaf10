//! The crates' errors as Python exceptions: a value out of its range, a bad file content or a
//! failed computation is a `ValueError`; a file that cannot be read is an `OSError`. The
//! message is the crate's, unchanged.

use pyo3::PyErr;
use pyo3::exceptions::{PyOSError, PyValueError};

/// A `ValueError` with the error's own message.
pub fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Hull errors: unreadable files are `OSError`, everything else `ValueError`.
pub fn hull_error(e: pararoll_hull::HullError) -> PyErr {
    match e {
        pararoll_hull::HullError::Io { .. } => PyOSError::new_err(e.to_string()),
        other => value_error(other),
    }
}

/// Assessment errors: unreadable hull files are `OSError`, everything else `ValueError`.
pub fn assess_error(e: pararoll_assess::AssessError) -> PyErr {
    match &e {
        pararoll_assess::AssessError::Hull(pararoll_hull::HullError::Io { .. }) => {
            PyOSError::new_err(e.to_string())
        }
        _ => value_error(e),
    }
}
