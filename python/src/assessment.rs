//! `pararoll.assess`: the whole chain of the assess crate from an assessment given as TOML
//! text or as a dict of the same shape (docs/assess.md), returning the result as a dict.

use std::path::PathBuf;

use pararoll_assess::Assessment;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use crate::errors::{assess_error, value_error};

/// Runs an assessment. `config` is TOML text or a dict with the same tables (`ship`,
/// `sea_states`, `scatter`, `analysis`); relative hull paths resolve against `base_dir`.
/// Returns the dict of result.json (docs/assess.md).
#[pyfunction]
#[pyo3(signature = (config, base_dir = PathBuf::from(".")))]
pub fn assess<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyAny>,
    base_dir: PathBuf,
) -> PyResult<Bound<'py, PyAny>> {
    let json = py.import("json")?;
    let spec: Assessment = if let Ok(text) = config.cast::<PyString>() {
        Assessment::from_toml_str(&text.to_cow()?).map_err(assess_error)?
    } else if config.cast::<PyDict>().is_ok() {
        let text: String = json.call_method1("dumps", (config,))?.extract()?;
        let spec: Assessment = serde_json::from_str(&text)
            .map_err(|e| value_error(format!("invalid assessment: {e}")))?;
        spec.validate().map_err(assess_error)?;
        spec
    } else {
        return Err(value_error("config: allowed TOML text (str) or a dict"));
    };
    let result = py
        .detach(move || spec.run(&base_dir, None))
        .map_err(assess_error)?;
    let text = serde_json::to_string(&result).map_err(value_error)?;
    json.call_method1("loads", (text,))
}
