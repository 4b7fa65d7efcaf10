//! `pararoll.assess`: the whole chain of the assess crate from an assessment given as TOML
//! text or as a dict of the same shape (docs/assess.md), returning the result as a dict.
//!
//! A dict is converted to JSON value by value (numpy arrays and scalars, tuples and paths
//! allowed), refusing NaN, infinities and other types by their key path; an error of the
//! assessment's shape (a wrong type, an unknown or missing key) is then named by its key path
//! too (`sea_states[2].hs: invalid type: …`), found from the position serde_json reports in the
//! JSON text this module wrote, never by a position in a text the user did not write.

use std::path::PathBuf;

use pararoll_assess::{Assessment, ResolvedInputs};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::Value;

use crate::errors::{assess_error, value_error};

/// Deepest nesting of a dict config (the assessment's is 3; this stops a cyclic dict).
const MAX_DEPTH: usize = 32;

/// `path.key`, or `key` at the top.
fn join_key(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_owned()
    } else {
        format!("{path}.{key}")
    }
}

/// The JSON value of `obj`, at key path `path` (for the errors).
fn to_json(obj: &Bound<'_, PyAny>, path: &str, depth: usize) -> PyResult<Value> {
    let at = if path.is_empty() { "config" } else { path };
    if depth > MAX_DEPTH {
        return Err(value_error(format!(
            "{at}: nested deeper than {MAX_DEPTH} levels"
        )));
    }
    if obj.is_none() {
        return Err(value_error(format!(
            "{at}: None is not a value (leave the key out for its default)"
        )));
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if obj.cast::<PyInt>().is_ok() {
        if let Ok(i) = obj.extract::<i64>() {
            return Ok(Value::from(i));
        }
        if let Ok(u) = obj.extract::<u64>() {
            return Ok(Value::from(u));
        }
        return Err(value_error(format!(
            "{at} = {obj}: allowed integers that fit in 64 bits"
        )));
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        let v = f.value();
        return serde_json::Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| value_error(format!("{at} = {v}: allowed finite numbers only")));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.to_cow()?.into_owned()));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = serde_json::Map::new();
        for (k, v) in d.iter() {
            let Ok(key) = k.cast::<PyString>() else {
                return Err(PyTypeError::new_err(format!(
                    "{at}: key {k:?} is not a string",
                    k = k.repr()?.to_cow()?
                )));
            };
            let key = key.to_cow()?.into_owned();
            let value = to_json(&v, &join_key(path, &key), depth + 1)?;
            map.insert(key, value);
        }
        return Ok(Value::Object(map));
    }
    if obj.cast::<PyList>().is_ok() || obj.cast::<PyTuple>().is_ok() {
        let items = obj
            .try_iter()?
            .enumerate()
            .map(|(i, item)| to_json(&item?, &format!("{path}[{i}]"), depth + 1))
            .collect::<PyResult<Vec<Value>>>()?;
        return Ok(Value::Array(items));
    }
    // numpy arrays and scalars, pandas Series: their Python values.
    if obj.hasattr("tolist")? {
        let plain = obj.call_method0("tolist")?;
        if !plain.is(obj) {
            return to_json(&plain, path, depth + 1);
        }
    }
    // Paths.
    if obj.hasattr("__fspath__")? {
        let s: String = obj
            .py()
            .import("os")?
            .call_method1("fspath", (obj,))?
            .extract()?;
        return Ok(Value::String(s));
    }
    Err(PyTypeError::new_err(format!(
        "{at}: a value of type {} is not allowed (allowed dict, list, tuple, str, int, float, bool, numpy arrays)",
        obj.get_type().name()?
    )))
}

/// A container being read by [`key_path_at`].
enum Frame {
    /// An object, with the key whose value is being read, if any.
    Object(Option<String>),
    /// An array, with the index of the item being read.
    Array(usize),
}

/// The key path (`sea_states[2].hs`) of the value being read at byte `offset` of the compact
/// JSON text `json`, as a streaming reader stopped there sees it.
fn key_path_at(json: &str, offset: usize) -> String {
    let bytes = json.as_bytes();
    let end = offset.min(bytes.len());
    let mut stack: Vec<Frame> = Vec::new();
    let mut i = 0;
    while i < end {
        match bytes[i] {
            b'{' => stack.push(Frame::Object(None)),
            b'[' => stack.push(Frame::Array(0)),
            b'}' | b']' => {
                stack.pop();
            }
            b',' => match stack.last_mut() {
                Some(Frame::Object(key)) => *key = None,
                Some(Frame::Array(index)) => *index += 1,
                None => {}
            },
            b'"' => {
                let start = i + 1;
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                if let Some(Frame::Object(key @ None)) = stack.last_mut() {
                    let raw = &json[start..i.min(bytes.len())];
                    *key = Some(
                        serde_json::from_str::<String>(&format!("\"{raw}\""))
                            .unwrap_or_else(|_| raw.to_owned()),
                    );
                }
            }
            _ => {}
        }
        i += 1;
    }
    let mut path = String::new();
    for frame in &stack {
        match frame {
            Frame::Object(Some(key)) => path = join_key(&path, key),
            Frame::Object(None) => {}
            Frame::Array(index) => path.push_str(&format!("[{index}]")),
        }
    }
    path
}

/// The byte offset of serde_json's (line, column) in `text` (1-based; column 0 is before the
/// line's first byte).
fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let line_start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    line_start + column
}

/// The assessment of a dict config, its shape errors named by key path.
fn from_dict(config: &Bound<'_, PyDict>) -> PyResult<Assessment> {
    let value = to_json(config.as_any(), "", 0)?;
    let text = serde_json::to_string(&value).map_err(value_error)?;
    let mut deserializer = serde_json::Deserializer::from_str(&text);
    let checked = Assessment::from_deserializer(&mut deserializer).map_err(|e| {
        let path = key_path_at(&text, offset_of(&text, e.line(), e.column()));
        let full = e.to_string();
        let message = full
            .rsplit_once(" at line ")
            .map_or(full.as_str(), |(m, _)| m);
        let at = if path.is_empty() {
            "config".to_owned()
        } else {
            path
        };
        value_error(format!("invalid assessment: {at}: {message}"))
    })?;
    checked.map_err(assess_error)
}

/// Runs an assessment: sea states or a scatter diagram, filter fits, closure and Monte Carlo
/// of the roll, and the risk (docs/assess.md).
///
/// Parameters
/// ----------
/// config : str or dict
///     TOML text, or a dict of the same tables (``ship``, ``sea_states``, ``scatter``,
///     ``analysis``); lists may be tuples or numpy arrays. Errors name the key path
///     (``sea_states[2].hs: …``).
/// base_dir : str or os.PathLike, default "."
///     Folder against which relative hull paths (``ship.offsets``, ``ship.mesh``) resolve.
///
/// Returns
/// -------
/// dict
///     The content of ``result.json`` (docs/assess.md): per sea state the filter, the
///     closure's E[φ²] (rad²), the Monte Carlo moments, rates (1/h) and risks, with the
///     timings ``elapsed_s`` and ``monte_carlo_s`` (s).
#[pyfunction]
#[pyo3(signature = (config, base_dir = PathBuf::from(".")),
    text_signature = "(config, base_dir='.')")]
pub fn assess<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyAny>,
    base_dir: PathBuf,
) -> PyResult<Bound<'py, PyAny>> {
    let spec: Assessment = if let Ok(text) = config.cast::<PyString>() {
        Assessment::from_toml_str(&text.to_cow()?).map_err(assess_error)?
    } else if let Ok(dict) = config.cast::<PyDict>() {
        from_dict(dict)?
    } else {
        return Err(PyTypeError::new_err(format!(
            "config: allowed TOML text (str) or a dict, got {}",
            config.get_type().name()?
        )));
    };
    let result = py
        .detach(move || {
            let files = ResolvedInputs::read_with(spec.ship(), &base_dir, |p| std::fs::read(p))?;
            spec.run(&files, None)
        })
        .map_err(assess_error)?;
    let text = serde_json::to_string(&result).map_err(value_error)?;
    py.import("json")?.call_method1("loads", (text,))
}
