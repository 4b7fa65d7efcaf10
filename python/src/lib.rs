//! The `pararoll` Python extension: thin bindings over the pararoll crates, NumPy arrays in
//! and out. Every computation is the crates'; this layer converts arguments, releases the
//! interpreter during long work, and turns the crates' typed errors into Python exceptions
//! with the same message.

use pyo3::prelude::*;

mod arguments;
mod assessment;
mod errors;
mod filter;
mod hull;
mod mesh_preset;
mod risk;
mod roll;
mod spectrum;

/// The compiled module `pararoll._pararoll`; the package `pararoll` re-exports it.
#[pymodule]
fn _pararoll(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("MAX_POINTS", arguments::MAX_POINTS)?;
    m.add("MAX_HULL_POINTS", arguments::MAX_HULL_POINTS)?;
    m.add("MAX_THRESHOLDS", arguments::MAX_THRESHOLDS)?;
    m.add_class::<spectrum::Spectrum>()?;
    m.add_class::<filter::Filter>()?;
    m.add_function(wrap_pyfunction!(filter::fit_filter, m)?)?;
    m.add_class::<hull::LoadedHull>()?;
    m.add_class::<mesh_preset::MeshPreset>()?;
    m.add("DTC", mesh_preset::MeshPreset::dtc())?;
    m.add_class::<roll::RollShip>()?;
    m.add_function(wrap_pyfunction!(roll::roll_ensemble, m)?)?;
    m.add_function(wrap_pyfunction!(roll::roll_superposition_ensemble, m)?)?;
    m.add_function(wrap_pyfunction!(roll::closure_steady_state, m)?)?;
    m.add_function(wrap_pyfunction!(risk::probability_of_exceedance, m)?)?;
    m.add_function(wrap_pyfunction!(risk::rate_from_waiting_times, m)?)?;
    m.add_function(wrap_pyfunction!(risk::rate_from_counts, m)?)?;
    m.add_function(wrap_pyfunction!(risk::fit_extremes, m)?)?;
    m.add_function(wrap_pyfunction!(risk::fit_roll_pdf, m)?)?;
    m.add_function(wrap_pyfunction!(assessment::assess, m)?)?;
    Ok(())
}
