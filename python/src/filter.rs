//! `pararoll.fit_filter` and `pararoll.Filter`: the 6th-order (or any even order) linear
//! filter fitted to a spectrum under the stability constraint (p2 eqs 7–11), its poles and its
//! exact stationary variance (Lyapunov).

use numpy::PyArray1;
use pararoll_filter::{FitOptions, LinearFilter};
use pyo3::prelude::*;

use crate::arguments::{MAX_POINTS, floats};
use crate::errors::value_error;
use crate::spectrum::Spectrum;

/// A continuous linear filter with denominator α and gain k (p2 eqs 7–10), driven by white
/// noise; its output stands in for the wave elevation.
///
/// Made by ``fit_filter`` or given directly.
///
/// Parameters
/// ----------
/// alpha : array_like
///     Denominator coefficients α0 … α_{n−1} of s^n + α_{n−1} s^{n−1} + … + α0 (n even).
/// k : float
///     Gain k (the numerator is k√π s^{n/2}).
///
/// Attributes
/// ----------
/// relative_l2_error : float or None
///     Relative L2 error of the fit on its band (None for a filter given directly).
/// variance_error : float or None
///     (Var_filter − Var_target)/Var_target (None for a filter given directly).
#[pyclass(module = "pararoll", frozen)]
#[derive(Debug, Clone)]
pub struct Filter {
    pub inner: LinearFilter,
    /// Relative L2 error of the fit on its band (None for a filter given directly).
    #[pyo3(get)]
    relative_l2_error: Option<f64>,
    /// (Var_filter − Var_target)/Var_target (None for a filter given directly).
    #[pyo3(get)]
    variance_error: Option<f64>,
}

#[pymethods]
impl Filter {
    #[new]
    #[pyo3(text_signature = "(alpha, k)")]
    fn new(alpha: &Bound<'_, PyAny>, k: f64) -> PyResult<Self> {
        let alpha = floats(alpha, "alpha", MAX_POINTS)?;
        Ok(Self {
            inner: LinearFilter::new(alpha, k).map_err(value_error)?,
            relative_l2_error: None,
            variance_error: None,
        })
    }

    /// Denominator coefficients α0…α_{n−1}.
    #[getter]
    fn alpha(&self) -> Vec<f64> {
        self.inner.alpha().to_vec()
    }

    /// Gain k (the numerator is k√π s^{n/2}).
    #[getter]
    fn k(&self) -> f64 {
        self.inner.k()
    }

    /// Filter order n.
    #[getter]
    fn order(&self) -> usize {
        self.inner.order()
    }

    /// Poles (p2 eq 11) as complex numbers, 1/s; all in the left half-plane.
    #[getter]
    fn poles(&self) -> Vec<num_complex_pair::Complex> {
        self.inner
            .poles()
            .iter()
            .map(|p| num_complex_pair::Complex { re: p.re, im: p.im })
            .collect()
    }

    /// Exact stationary variance of the output, from the Lyapunov equation.
    ///
    /// Returns
    /// -------
    /// float
    ///     Variance, m².
    #[pyo3(text_signature = "($self)")]
    fn stationary_variance_m2(&self) -> PyResult<f64> {
        self.inner.output_variance_m2().map_err(value_error)
    }

    /// The filter's output spectrum S(ω).
    ///
    /// Parameters
    /// ----------
    /// omega_rad_s : array_like
    ///     Frequencies ω, rad/s (finite; a scalar is one frequency; at most ``MAX_POINTS``).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     S(ω), m²·s/rad, 1-D float64.
    #[pyo3(text_signature = "($self, omega_rad_s)")]
    fn density<'py>(
        &self,
        py: Python<'py>,
        omega_rad_s: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        use pararoll_spectra::Spectrum as _;
        let w = floats(omega_rad_s, "omega_rad_s", MAX_POINTS)?;
        let out: Vec<f64> = w.iter().map(|&w| self.inner.density(w)).collect();
        Ok(PyArray1::from_vec(py, out))
    }

    fn __repr__(&self) -> String {
        format!(
            "Filter(alpha={:?}, k={})",
            self.inner.alpha(),
            self.inner.k()
        )
    }
}

/// Poles handed to Python as `complex`.
mod num_complex_pair {
    use pyo3::prelude::*;
    use pyo3::types::PyComplex;

    /// A complex number for Python.
    pub struct Complex {
        pub re: f64,
        pub im: f64,
    }

    impl<'py> IntoPyObject<'py> for Complex {
        type Target = PyComplex;
        type Output = Bound<'py, PyComplex>;
        type Error = std::convert::Infallible;
        fn into_pyobject(self, py: Python<'py>) -> Result<Self::Output, Self::Error> {
            Ok(PyComplex::from_doubles(py, self.re, self.im))
        }
    }
}

/// Fits a stable linear filter to a spectrum by weighted least squares on the spectrum's band
/// (p2 eqs 7–11).
///
/// Parameters
/// ----------
/// spectrum : Spectrum
///     The target, usually the effective wave in encounter frequency.
/// order : int, default 6
///     Even filter order n (6 in p2).
///
/// Returns
/// -------
/// Filter
///     The fitted filter, with ``relative_l2_error`` and ``variance_error``.
#[pyfunction]
#[pyo3(signature = (spectrum, order = 6), text_signature = "(spectrum, order=6)")]
pub fn fit_filter(py: Python<'_>, spectrum: &Spectrum, order: usize) -> PyResult<Filter> {
    let target = spectrum.inner.clone();
    let fit = py
        .detach(move || pararoll_filter::fit_filter(target.as_ref(), FitOptions::new(order)))
        .map_err(value_error)?;
    Ok(Filter {
        inner: fit.filter,
        relative_l2_error: Some(fit.relative_l2_error),
        variance_error: Some(fit.variance_error),
    })
}
