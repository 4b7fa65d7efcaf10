//! Risk functions (risk crate): Poisson exceedance (p1 eq 1.31), rates with exact intervals,
//! extreme-value fits (GEV, Gumbel, GPD) and the non-Gaussian roll PDFs of p2 eqs 25–28.

use numpy::PyArray1;
use pararoll_risk::{ExtremeFit, ExtremeModel, FittedPdf, PdfFamily, RateEstimate, WaitingTime};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arguments::{MAX_POINTS, finite, flags, floats};
use crate::errors::value_error;

/// The probability 1 − e^{−λT} of at least one event of a Poisson process (p1 eq 1.31).
///
/// Parameters
/// ----------
/// rate_per_h : float
///     Rate λ, 1/h (≥ 0).
/// exposure_h : float
///     Exposure T, h (≥ 0).
///
/// Returns
/// -------
/// float
///     Probability of exceedance, in [0, 1].
#[pyfunction]
#[pyo3(text_signature = "(rate_per_h, exposure_h)")]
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

/// The censored-exponential rate from waiting times, each ended by the event or censored,
/// with its exact (Garwood) interval.
///
/// Parameters
/// ----------
/// durations_h : array_like
///     Time observed in each run, h (≥ 0; at most ``MAX_POINTS``).
/// events : array_like of bool
///     Whether each run ended with the event (else it was censored), as many.
/// confidence : float, default 0.95
///     Confidence level of the interval, in (0, 1).
///
/// Returns
/// -------
/// dict
///     ``rate_per_h``, ``lower_per_h``, ``upper_per_h`` (1/h), ``confidence``, ``events``
///     (count) and ``exposure_h`` (h, total).
#[pyfunction]
#[pyo3(signature = (durations_h, events, confidence = 0.95),
    text_signature = "(durations_h, events, confidence=0.95)")]
pub fn rate_from_waiting_times<'py>(
    py: Python<'py>,
    durations_h: &Bound<'py, PyAny>,
    events: &Bound<'py, PyAny>,
    confidence: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let d = floats(durations_h, "durations_h", MAX_POINTS)?;
    let events = flags(events, "events", MAX_POINTS)?;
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

/// The Poisson rate from a count of events over an exposure, with its exact (Garwood)
/// interval.
///
/// Parameters
/// ----------
/// events : int
///     Events counted (≥ 0), e.g. declustered entries of roll into |φ| > c.
/// exposure_h : float
///     Total exposure, h (> 0).
/// confidence : float, default 0.95
///     Confidence level of the interval, in (0, 1).
///
/// Returns
/// -------
/// dict
///     ``rate_per_h``, ``lower_per_h``, ``upper_per_h`` (1/h), ``confidence``, ``events``
///     and ``exposure_h`` (h).
#[pyfunction]
#[pyo3(signature = (events, exposure_h, confidence = 0.95),
    text_signature = "(events, exposure_h, confidence=0.95)")]
pub fn rate_from_counts<'py>(
    py: Python<'py>,
    events: usize,
    exposure_h: f64,
    confidence: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let r = py
        .detach(|| RateEstimate::from_counts(events, exposure_h, confidence))
        .map_err(value_error)?;
    rate_dict(py, &r)
}

/// Fits an extreme-value model by maximum likelihood.
///
/// Parameters
/// ----------
/// data : array_like
///     Block maxima ("gev", "gumbel") or the whole sample ("gpd"), in their unit (e.g. deg);
///     at most ``MAX_POINTS``.
/// model : {"gev", "gumbel", "gpd"}, default "gev"
///     The distribution.
/// threshold : float, optional
///     The GPD's threshold u (its excesses data − u > 0 are fitted); required with "gpd".
///
/// Returns
/// -------
/// dict
///     ``model``, ``location`` (unit of `data`; the threshold for "gpd"), ``scale`` (unit of
///     `data`), ``shape`` (ξ, -; 0 for "gumbel"), ``standard_errors`` (of the three),
///     ``log_likelihood`` and ``n`` (values fitted).
#[pyfunction]
#[pyo3(signature = (data, model = "gev", threshold = None),
    text_signature = "(data, model='gev', threshold=None)")]
pub fn fit_extremes<'py>(
    py: Python<'py>,
    data: &Bound<'py, PyAny>,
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
    let x = floats(data, "data", MAX_POINTS)?;
    if let Some(u) = threshold {
        finite("threshold", u)?;
    }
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

/// Fits p2's non-Gaussian PDF of roll to its raw moments by the objective of eqs 27–28.
///
/// Parameters
/// ----------
/// raw_moments : array_like
///     E[X^k], k = 1…N (2 ≤ N ≤ 6; p2 uses 6), in units of x^k (e.g.
///     ``roll_ensemble(...)["raw_roll_moments"]`` in rad^k), all weighted 1.
/// family : {1, 2}, default 2
///     p2's eq 25 (1) or eq 26 (2).
/// x : array_like, optional
///     Where to evaluate the fitted PDF and its exceedance, unit of x (at most
///     ``MAX_POINTS``).
///
/// Returns
/// -------
/// dict
///     ``d`` (d1 … d4), ``c`` (normalisation), ``objective`` (-), and with `x` the
///     ``density`` at x (1/unit of x) and ``exceedance`` P(|X| > |x|) (-).
#[pyfunction]
#[pyo3(signature = (raw_moments, family = 2, x = None),
    text_signature = "(raw_moments, family=2, x=None)")]
pub fn fit_roll_pdf<'py>(
    py: Python<'py>,
    raw_moments: &Bound<'py, PyAny>,
    family: u8,
    x: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let raw_moments = floats(raw_moments, "raw_moments", 6)?;
    let weights = vec![1.0; raw_moments.len()];
    let fam = match family {
        1 => PdfFamily::Type1,
        2 => PdfFamily::Type2,
        other => return Err(value_error(format!("family = {other}: allowed 1 or 2"))),
    };
    let xs = x.map(|x| floats(x, "x", MAX_POINTS)).transpose()?;
    let fit = py
        .detach(|| FittedPdf::fit(fam, &raw_moments, &weights))
        .map_err(value_error)?;
    let d = PyDict::new(py);
    d.set_item("d", fit.d.to_vec())?;
    d.set_item("c", fit.c)?;
    d.set_item("objective", fit.objective)?;
    if let Some(xs) = xs {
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
