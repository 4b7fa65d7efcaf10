//! Risk functions (risk crate): Poisson exceedance (p1 eq 1.31), rates with exact intervals,
//! extreme-value fits (GEV, Gumbel, GPD) and the non-Gaussian roll PDFs of p2 eqs 25–28.

use numpy::{PyArray1, PyReadonlyArray1};
use pararoll_risk::{ExtremeFit, ExtremeModel, FittedPdf, PdfFamily, RateEstimate, WaitingTime};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::value_error;
use crate::spectrum::values;

/// 1 − e^{−λT}: the probability of at least one event at rate `rate_per_h` (1/h) over
/// `exposure_h` hours (p1 eq 1.31).
#[pyfunction]
pub fn probability_of_exceedance(rate_per_h: f64, exposure_h: f64) -> PyResult<f64> {
    pararoll_risk::probability_of_exceedance(rate_per_h, exposure_h).map_err(value_error)
}

fn rate_dict<'py>(py: Python<'py>, r: &RateEstimate) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("rate_per_h", r.rate_per_h)?;
    d.set_item("lower_per_h", r.lower_per_h)?;
    d.set_item("upper_per_h", r.upper_per_h)?;
    d.set_item("confidence", r.confidence)?;
    d.set_item("events", r.events)?;
    d.set_item("exposure_h", r.exposure_h)?;
    Ok(d)
}

/// The censored-exponential rate from waiting times `durations_h` (h), each ended by the
/// event (`events[i]` true) or censored, with its exact (Garwood) interval at `confidence`.
#[pyfunction]
#[pyo3(signature = (durations_h, events, confidence = 0.95))]
pub fn rate_from_waiting_times<'py>(
    py: Python<'py>,
    durations_h: PyReadonlyArray1<'_, f64>,
    events: Vec<bool>,
    confidence: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let d = values(&durations_h);
    if d.len() != events.len() {
        return Err(value_error(format!(
            "durations_h has {} values and events {}: allowed the same length",
            d.len(),
            events.len()
        )));
    }
    let obs: Vec<WaitingTime> = d
        .iter()
        .zip(&events)
        .map(|(&duration_h, &event)| WaitingTime { duration_h, event })
        .collect();
    let r = RateEstimate::censored_mle(&obs, confidence).map_err(value_error)?;
    rate_dict(py, &r)
}

/// The Poisson rate from `events` counted over `exposure_h` hours, with its exact interval.
#[pyfunction]
#[pyo3(signature = (events, exposure_h, confidence = 0.95))]
pub fn rate_from_counts<'py>(
    py: Python<'py>,
    events: usize,
    exposure_h: f64,
    confidence: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let r = RateEstimate::from_counts(events, exposure_h, confidence).map_err(value_error)?;
    rate_dict(py, &r)
}

/// Fits an extreme-value `model` ("gev", "gumbel" on block maxima; "gpd" on the excesses of
/// `data` over `threshold`) by maximum likelihood. Returns location, scale, shape, their
/// standard errors, the log-likelihood and n.
#[pyfunction]
#[pyo3(signature = (data, model = "gev", threshold = None))]
pub fn fit_extremes<'py>(
    py: Python<'py>,
    data: PyReadonlyArray1<'_, f64>,
    model: &str,
    threshold: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let m = match model {
        "gev" => ExtremeModel::Gev,
        "gumbel" => ExtremeModel::Gumbel,
        "gpd" => ExtremeModel::Gpd,
        other => {
            return Err(value_error(format!(
                "model = {other:?}: allowed \"gev\", \"gumbel\" or \"gpd\""
            )));
        }
    };
    let x = values(&data);
    let fit = py
        .detach(|| ExtremeFit::fit(m, &x, threshold))
        .map_err(value_error)?;
    let d = PyDict::new(py);
    d.set_item("model", model)?;
    d.set_item("location", fit.location)?;
    d.set_item("scale", fit.scale)?;
    d.set_item("shape", fit.shape)?;
    d.set_item("standard_errors", fit.standard_errors.to_vec())?;
    d.set_item("log_likelihood", fit.log_likelihood)?;
    d.set_item("n", fit.n)?;
    Ok(d)
}

/// Fits p2's non-Gaussian PDF of `family` (1: eq 25, 2: eq 26) to the raw moments
/// E[X^k], k = 1…6 (`raw_moments`, units of x^k) by the objective of eqs 27–28. Returns `d`
/// (d1…d4), `c`, `objective`, and with `x` the density at x and P(|X| > x).
#[pyfunction]
#[pyo3(signature = (raw_moments, family = 2, x = None))]
pub fn fit_roll_pdf<'py>(
    py: Python<'py>,
    raw_moments: Vec<f64>,
    family: u8,
    x: Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let fam = match family {
        1 => PdfFamily::Type1,
        2 => PdfFamily::Type2,
        other => return Err(value_error(format!("family = {other}: allowed 1 or 2"))),
    };
    let fit = py
        .detach(|| FittedPdf::fit(fam, &raw_moments, &[1.0; 6]))
        .map_err(value_error)?;
    let d = PyDict::new(py);
    d.set_item("d", fit.d.to_vec())?;
    d.set_item("c", fit.c)?;
    d.set_item("objective", fit.objective)?;
    if let Some(x) = x {
        let xs = values(&x);
        let density: Vec<f64> = xs.iter().map(|&v| fit.density(v)).collect();
        let exceedance = xs
            .iter()
            .map(|&v| fit.exceedance(v.abs()))
            .collect::<Result<Vec<f64>, _>>()
            .map_err(value_error)?;
        d.set_item("density", PyArray1::from_vec(py, density))?;
        d.set_item("exceedance", PyArray1::from_vec(py, exceedance))?;
    }
    Ok(d)
}
