//! Arguments from Python, checked before any work: array-likes (lists, tuples, scalars,
//! ints, float32, pandas Series, Index or a one-column DataFrame, xarray) go through
//! `numpy.asarray(x, dtype=float64)` and a shape check; every value must be finite; arrays
//! longer than their budget are refused with the number and the limit. Every error names the
//! argument.

use numpy::{PyArrayDyn, PyArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Most values in one array argument that is evaluated point by point at little cost
/// (spectral densities, tabulated spectra, data for a fit, a PDF's abscissae): 10⁷.
pub const MAX_POINTS: usize = 10_000_000;

/// Most points of one hull curve (`gz_curve` heels, `gm_in_wave` crests, `delta_gm_curve`
/// elevations), each a hydrostatic solve: the hull crate's `MAX_CURVE_POINTS` (10 000), which
/// the CLI's `pararoll hull gz` shares.
pub const MAX_HULL_POINTS: usize = pararoll_hull::MAX_CURVE_POINTS;

/// The shape of an array as Python prints it: `(2, 3)`, `(4,)`, `()`.
fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// Most roll thresholds of one ensemble (each is counted at every observation of every path).
pub const MAX_THRESHOLDS: usize = pararoll_assess::MAX_THRESHOLDS;

/// A `TypeError` or `ValueError` (as numpy raised it) naming the argument, caused by `e`.
fn conversion_error(py: Python<'_>, name: &str, e: PyErr) -> PyErr {
    let cause = e
        .value(py)
        .str()
        .map_or_else(|_| e.to_string(), |s| s.to_string());
    let message = format!("{name}: expected a 1-D array of finite floats: {cause}");
    let err = if e.is_instance_of::<PyTypeError>(py) {
        PyTypeError::new_err(message)
    } else {
        PyValueError::new_err(message)
    };
    err.set_cause(py, Some(e));
    err
}

/// `numpy.asarray(x, dtype)`.
fn asarray<'py>(x: &Bound<'py, PyAny>, dtype: &str) -> PyResult<Bound<'py, PyAny>> {
    let py = x.py();
    let kwargs = PyDict::new(py);
    kwargs.set_item("dtype", dtype)?;
    py.import("numpy")?
        .getattr("asarray")?
        .call((x,), Some(&kwargs))
}

/// The values of array-like `x` (argument `name`) as 1-D float64: a scalar is one value, a
/// column (shape (n, 1), such as a one-column DataFrame) is squeezed; at most `max_len`
/// values, all finite.
///
/// # Errors
/// `TypeError`/`ValueError` naming the argument: not convertible to float64, another shape,
/// too many values, or a NaN or infinite value (with its index).
pub fn floats(x: &Bound<'_, PyAny>, name: &str, max_len: usize) -> PyResult<Vec<f64>> {
    let py = x.py();
    let array = asarray(x, "float64").map_err(|e| conversion_error(py, name, e))?;
    let array = array
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|e| conversion_error(py, name, e.into()))?;
    let view = array.readonly();
    let view = view.as_array();
    let shape = view.shape();
    if !matches!(shape, [] | [_] | [_, 1]) {
        return Err(PyValueError::new_err(format!(
            "{name}: expected a 1-D array of finite floats, got shape {}",
            shape_text(shape)
        )));
    }
    if view.len() > max_len {
        return Err(PyValueError::new_err(format!(
            "{name}: {} values: allowed at most {max_len}",
            view.len()
        )));
    }
    let values: Vec<f64> = view.iter().copied().collect();
    if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(PyValueError::new_err(if shape.is_empty() {
            format!("{name} = {v:?}: expected finite floats")
        } else {
            format!("{name}[{i}] = {v:?}: expected finite floats")
        }));
    }
    Ok(values)
}

/// [`floats`] of exactly `N` values.
///
/// # Errors
/// As [`floats`], and another number of values.
pub fn floats_n<const N: usize>(
    x: &Bound<'_, PyAny>,
    name: &str,
    what: &str,
) -> PyResult<[f64; N]> {
    let v = floats(x, name, N.max(1))?;
    <[f64; N]>::try_from(v.as_slice()).map_err(|_| {
        PyValueError::new_err(format!("{name}: {} values: allowed {N} ({what})", v.len()))
    })
}

/// The flags of array-like `x` (argument `name`): booleans, or integers 0 and 1, 1-D (a
/// scalar is one flag), at most `max_len`.
///
/// # Errors
/// `TypeError`/`ValueError` naming the argument.
pub fn flags(x: &Bound<'_, PyAny>, name: &str, max_len: usize) -> PyResult<Vec<bool>> {
    let py = x.py();
    let raw = py
        .import("numpy")?
        .getattr("asarray")?
        .call1((x,))
        .map_err(|e| conversion_error(py, name, e))?;
    let kind: String = raw.getattr("dtype")?.getattr("kind")?.extract()?;
    let values = floats(&raw, name, max_len)?;
    if !matches!(kind.as_str(), "b" | "i" | "u") || values.iter().any(|&v| v != 0.0 && v != 1.0) {
        return Err(PyValueError::new_err(format!(
            "{name}: expected a 1-D array of booleans (or of the integers 0 and 1)"
        )));
    }
    Ok(values.into_iter().map(|v| v == 1.0).collect())
}

/// `v` if finite.
///
/// # Errors
/// `ValueError` naming the argument.
pub fn finite(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(PyValueError::new_err(format!(
            "{name} = {v:?}: allowed a finite number"
        )))
    }
}

/// `v` if finite and > 0.
///
/// # Errors
/// `ValueError` naming the argument.
pub fn positive(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(PyValueError::new_err(format!(
            "{name} = {v:?}: allowed (0, inf), finite"
        )))
    }
}

/// `v` if finite and ≥ 0.
///
/// # Errors
/// `ValueError` naming the argument.
pub fn non_negative(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(PyValueError::new_err(format!(
            "{name} = {v:?}: allowed [0, inf), finite"
        )))
    }
}
