//! `pararoll.RollShip`, `pararoll.roll_ensemble` and `pararoll.closure_steady_state`: the roll
//! model of p2 eqs 18–21 coupled with a fitted filter (eq 20), simulated as an ensemble of
//! 8-state Itô paths (assess crate) or solved for its steady moments by the cumulant-neglect
//! closure (closure crate, eqs 13–24).

use numpy::PyArray1;
use pararoll_assess::RollEnsemble;
use pararoll_closure::{SteadySource, SteadyStateOptions, moment_name};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::errors::{assess_error, value_error};
use crate::filter::Filter;

/// What the roll model needs of a ship (p2 eqs 18–19).
#[pyclass(module = "pararoll", frozen)]
#[derive(Debug, Clone)]
pub struct RollShip {
    inner: pararoll_assess::RollShip,
}

#[pymethods]
impl RollShip {
    /// Lpp `lpp_m` (m), calm GM `gm_m` (m), natural roll period `roll_period_s` (s), damping
    /// `beta1_per_s` (1/s) and `beta3_s_per_rad2` (s/rad²), GZ/GM coefficients `gamma`
    /// (γ1, γ3, γ5, γ7, γ9; φ in rad) and ΔGM coefficients `rho` (ρ1, ρ2, …; m per m^k).
    #[new]
    #[pyo3(signature = (*, lpp_m, gm_m, roll_period_s, beta1_per_s, beta3_s_per_rad2, gamma, rho))]
    fn new(
        lpp_m: f64,
        gm_m: f64,
        roll_period_s: f64,
        beta1_per_s: f64,
        beta3_s_per_rad2: f64,
        gamma: [f64; 5],
        rho: Vec<f64>,
    ) -> PyResult<Self> {
        let inner = pararoll_assess::RollShip {
            lpp_m,
            gm_m,
            roll_period_s,
            beta1_per_s,
            beta3_s_per_rad2,
            gamma,
            rho,
        };
        inner.validate().map_err(value_error)?;
        Ok(Self { inner })
    }

    /// Natural roll frequency 2π/T, rad/s.
    #[getter]
    fn omega0_rad_s(&self) -> f64 {
        self.inner.omega0_rad_s()
    }

    fn __repr__(&self) -> String {
        let s = &self.inner;
        format!(
            "RollShip(lpp_m={}, gm_m={}, roll_period_s={}, beta1_per_s={}, beta3_s_per_rad2={}, gamma={:?}, rho={:?})",
            s.lpp_m, s.gm_m, s.roll_period_s, s.beta1_per_s, s.beta3_s_per_rad2, s.gamma, s.rho
        )
    }
}

/// Monte Carlo of the roll + filter system (p2 eq 20) by Euler–Maruyama at `dt_s`, observed
/// every `record_every` steps: `realisations` paths of `duration_s` from roll
/// `initial_roll_deg` with the filter stationary, realisation i seeded by (seed, i);
/// bit-identical for any thread count. Returns a dict: `raw_roll_moments` (E[φ^k], k = 1…6,
/// rad^k), `e_x1_sq_rad2`, `kurtosis`, `entries` (into |φ| > c per threshold), `exposure_h`,
/// `max_abs_roll_deg` per path, and the pooled histogram `histogram_deg` (bin centres, deg)
/// with `histogram_density_per_deg`.
#[pyfunction]
#[pyo3(signature = (ship, filter, *, realisations = 20, duration_s = 1800.0, seed = 0,
    thresholds_deg = vec![], dt_s = 0.001, record_every = 20, initial_roll_deg = 5.0))]
#[allow(clippy::too_many_arguments)]
pub fn roll_ensemble<'py>(
    py: Python<'py>,
    ship: &RollShip,
    filter: &Filter,
    realisations: usize,
    duration_s: f64,
    seed: u64,
    thresholds_deg: Vec<f64>,
    dt_s: f64,
    record_every: usize,
    initial_roll_deg: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let ensemble = RollEnsemble {
        realisations,
        seed,
        duration_s,
        dt_s,
        record_every,
        initial_roll_rad: initial_roll_deg.to_radians(),
        initial_roll_rate_rad_s: 0.0,
        filter_start: pararoll_assess::FilterStart::Stationary,
        thresholds_rad: thresholds_deg.iter().map(|d| d.to_radians()).collect(),
        trace_every: None,
        simd: pararoll_assess::SimdLevel::Best,
        observables: pararoll_assess::Observables::All,
    };
    let model = ship.inner.roll_model().map_err(assess_error)?;
    let lf = filter.inner.clone();
    let result = py
        .detach(move || ensemble.run(&model, &lf, None))
        .map_err(assess_error)?;
    let raw = result.raw_roll_moments();
    let d = PyDict::new(py);
    d.set_item("raw_roll_moments", PyArray1::from_slice(py, &raw))?;
    d.set_item("e_x1_sq_rad2", raw[1])?;
    d.set_item("kurtosis", raw[3] / (raw[1] * raw[1]))?;
    let entries: Vec<usize> = (0..thresholds_deg.len())
        .map(|j| result.entries(j))
        .collect();
    d.set_item("thresholds_deg", thresholds_deg)?;
    d.set_item("entries", entries)?;
    d.set_item("exposure_h", realisations as f64 * duration_s / 3600.0)?;
    let max_deg: Vec<f64> = result
        .paths
        .iter()
        .map(|p| p.max_abs_roll_rad.to_degrees())
        .collect();
    d.set_item("max_abs_roll_deg", PyArray1::from_vec(py, max_deg))?;
    let (centres, density): (Vec<f64>, Vec<f64>) = result
        .histogram
        .density_per_deg(60.0, 1200)
        .into_iter()
        .unzip();
    d.set_item("histogram_deg", PyArray1::from_vec(py, centres))?;
    d.set_item("histogram_density_per_deg", PyArray1::from_vec(py, density))?;
    Ok(d)
}

/// The steady moments of the roll + filter system at closure order `order` (p2 eqs 13–24,
/// cumulants above `order` neglected) from the consistent start (roll Gaussian with
/// variance (`start_roll_deg`)², the filter stationary), with the stability of every root.
/// Returns a dict: `moments` (name → value, e.g. "E[X1^2]"), `e_x1_sq_rad2`, `stable_root`,
/// `source`, `equations`, `roots` (each with `e_x1_sq_rad2`, `largest_growth_rate_per_s`,
/// `stable`) and `notes`.
#[pyfunction]
#[pyo3(signature = (ship, filter, order = 3, start_roll_deg = 5.0))]
pub fn closure_steady_state<'py>(
    py: Python<'py>,
    ship: &RollShip,
    filter: &Filter,
    order: usize,
    start_roll_deg: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let coefficients = ship.inner.roll_filter_coefficients(&filter.inner);
    let (system, steady) = py
        .detach(move || {
            coefficients.consistent_steady_state(
                order,
                start_roll_deg.to_radians().powi(2),
                &SteadyStateOptions::default(),
            )
        })
        .map_err(value_error)?;
    let roll = system.position(&[2, 0, 0, 0, 0, 0, 0, 0]);
    let d = PyDict::new(py);
    let moments = PyDict::new(py);
    for (c, v) in system.indices().iter().zip(&steady.moments) {
        moments.set_item(moment_name(c), *v)?;
    }
    d.set_item("moments", moments)?;
    d.set_item("e_x1_sq_rad2", roll.map(|i| steady.moments[i]))?;
    d.set_item(
        "stable_root",
        matches!(steady.source, SteadySource::Root(_)),
    )?;
    d.set_item(
        "source",
        match steady.source {
            SteadySource::Root(_) => "stable root",
            SteadySource::StationaryTransient => "stationary transient",
        },
    )?;
    d.set_item("equations", system.len())?;
    let roots = PyList::empty(py);
    for r in &steady.roots {
        let rd = PyDict::new(py);
        rd.set_item("e_x1_sq_rad2", roll.map(|i| r.moments[i]))?;
        rd.set_item("largest_growth_rate_per_s", r.largest_growth_rate_per_s)?;
        rd.set_item("stable", r.stable)?;
        roots.append(rd)?;
    }
    d.set_item("roots", roots)?;
    d.set_item("notes", steady.notes.clone())?;
    Ok(d)
}
