//! `pararoll.Spectrum`: a one-sided wave spectrum S(ω) in m²·s/rad (ω in rad/s) from the
//! spectra crate, its transforms (Grim's effective wave, encounter frequency), moments and
//! synthesis of a time series (synth crate).
//!
//! The transforms do not commute and are not idempotent: Grim's effective wave is defined on
//! the sea's ω, so the order is `effective_wave` then `encounter`, each once. A spectrum
//! remembers which it has had, and a second `effective_wave`, an `effective_wave` after
//! `encounter` or a second `encounter` is refused unless `force=True`.

use std::sync::Arc;

use numpy::PyArray1;
use pararoll_spectra::{
    EncounterSpectrum, GrimEffectiveWave, Ittc, Jonswap, JonswapNormalisation, PiersonMoskowitz,
    SpectralMoments, TabulatedSpectrum,
};
use pararoll_synth::{AmplitudeRule, MAX_RECORD_SAMPLES, MAX_RECORD_WORK, Superposition};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::arguments::{MAX_POINTS, floats};
use crate::errors::value_error;

/// A one-sided wave spectrum S(ω), m²·s/rad, ω in rad/s.
///
/// Made by the static constructors (``pierson_moskowitz``, ``jonswap``, ``ittc``,
/// ``tabulated``, ``from_hz``) and transformed by ``effective_wave`` and ``encounter``, in that
/// order and each once (a wrong order or a repeat is refused unless ``force=True``).
///
/// Attributes
/// ----------
/// transforms : list of str
///     The transforms applied to the sea spectrum so far, in order.
#[pyclass(module = "pararoll", frozen)]
#[derive(Clone)]
pub struct Spectrum {
    pub inner: Arc<dyn pararoll_spectra::Spectrum>,
    name: String,
    /// The transforms applied so far, as `effective_wave(...)`, `encounter(...)`.
    transforms: Vec<String>,
    /// Grim's effective wave has been applied.
    effective: bool,
    /// The spectrum is in encounter frequency.
    encounter: bool,
}

impl std::fmt::Debug for Spectrum {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Spectrum({})", self.name)
    }
}

impl Spectrum {
    fn new(inner: Arc<dyn pararoll_spectra::Spectrum>, name: String) -> Self {
        Self {
            inner,
            name,
            transforms: Vec::new(),
            effective: false,
            encounter: false,
        }
    }

    /// This spectrum transformed into `inner`, named `name`, with `transform` recorded.
    fn transformed(
        &self,
        inner: Arc<dyn pararoll_spectra::Spectrum>,
        name: String,
        transform: String,
    ) -> Self {
        let mut transforms = self.transforms.clone();
        transforms.push(transform);
        Self {
            inner,
            name,
            transforms,
            effective: self.effective,
            encounter: self.encounter,
        }
    }
}

/// A NumPy array of f64 handed back to Python.
type Array<'py> = Bound<'py, PyArray1<f64>>;

#[pymethods]
impl Spectrum {
    /// Pierson–Moskowitz spectrum (p1 eq 1.21).
    ///
    /// Parameters
    /// ----------
    /// hs_m : float
    ///     Significant wave height Hs, m (> 0).
    /// tp_s : float
    ///     Peak period Tp, s (> 0).
    ///
    /// Returns
    /// -------
    /// Spectrum
    ///     S(ω) in m²·s/rad.
    #[staticmethod]
    #[pyo3(text_signature = "(hs_m, tp_s)")]
    fn pierson_moskowitz(hs_m: f64, tp_s: f64) -> PyResult<Self> {
        let s = PiersonMoskowitz::from_hs_tp(hs_m, tp_s).map_err(value_error)?;
        Ok(Self::new(
            Arc::new(s),
            format!("PM(Hs={hs_m} m, Tp={tp_s} s)"),
        ))
    }

    /// JONSWAP spectrum (p1 eq 1.22).
    ///
    /// Parameters
    /// ----------
    /// hs_m : float
    ///     Significant wave height Hs, m (> 0).
    /// tp_s : float
    ///     Peak period Tp, s (> 0).
    /// gamma : float, default 3.3
    ///     Peak enhancement factor γ (≥ 1). The default is the mean JONSWAP value; MHKiT's
    ///     ``jonswap_spectrum`` instead derives γ from Tp/√Hs when none is given (DNV-RP-C205),
    ///     so pass its γ to compare.
    /// exact_hs : bool, default False
    ///     Renormalise so that 4√m0 = Hs exactly.
    ///
    /// Returns
    /// -------
    /// Spectrum
    ///     S(ω) in m²·s/rad.
    #[staticmethod]
    #[pyo3(signature = (hs_m, tp_s, gamma = 3.3, exact_hs = false),
        text_signature = "(hs_m, tp_s, gamma=3.3, exact_hs=False)")]
    fn jonswap(hs_m: f64, tp_s: f64, gamma: f64, exact_hs: bool) -> PyResult<Self> {
        let n = if exact_hs {
            JonswapNormalisation::Exact
        } else {
            JonswapNormalisation::Standard
        };
        let s = Jonswap::from_hs_tp(hs_m, tp_s, gamma, n).map_err(value_error)?;
        Ok(Self::new(
            Arc::new(s),
            format!("JONSWAP(Hs={hs_m} m, Tp={tp_s} s, gamma={gamma})"),
        ))
    }

    /// ITTC two-parameter spectrum (p2 eq 1).
    ///
    /// Parameters
    /// ----------
    /// h13_m : float
    ///     Significant wave height H1/3, m (> 0).
    /// t01_s : float
    ///     Mean period T01 = 2π m0/m1, s (> 0).
    ///
    /// Returns
    /// -------
    /// Spectrum
    ///     S(ω) in m²·s/rad.
    #[staticmethod]
    #[pyo3(text_signature = "(h13_m, t01_s)")]
    fn ittc(h13_m: f64, t01_s: f64) -> PyResult<Self> {
        let s = Ittc::new(h13_m, t01_s).map_err(value_error)?;
        Ok(Self::new(
            Arc::new(s),
            format!("ITTC(H13={h13_m} m, T01={t01_s} s)"),
        ))
    }

    /// A tabulated spectrum, linear between the points and zero outside them.
    ///
    /// Parameters
    /// ----------
    /// omega_rad_s : array_like
    ///     Frequencies ω, rad/s, strictly increasing, ≥ 0 (at least 2, at most ``MAX_POINTS``).
    /// density : array_like
    ///     S(ω) at those frequencies, m²·s/rad (≥ 0), as many.
    ///
    /// Returns
    /// -------
    /// Spectrum
    ///     The table as a spectrum.
    #[staticmethod]
    #[pyo3(text_signature = "(omega_rad_s, density)")]
    fn tabulated(omega_rad_s: &Bound<'_, PyAny>, density: &Bound<'_, PyAny>) -> PyResult<Self> {
        let w = floats(omega_rad_s, "omega_rad_s", MAX_POINTS)?;
        let d = floats(density, "density", MAX_POINTS)?;
        let s = TabulatedSpectrum::new(w, d).map_err(value_error)?;
        Ok(Self::new(Arc::new(s), "tabulated".into()))
    }

    /// A tabulated spectrum from MHKiT's convention, S(f) in m²/Hz, converted to
    /// S(ω) = S(f)/(2π) at ω = 2πf.
    ///
    /// Parameters
    /// ----------
    /// f_hz : array_like
    ///     Frequencies f, Hz, strictly increasing, ≥ 0 (a pandas Index works).
    /// s_m2_per_hz : array_like
    ///     S(f), m²/Hz (≥ 0), as many (a pandas Series or one-column DataFrame works).
    ///
    /// Returns
    /// -------
    /// Spectrum
    ///     The table as a spectrum in ω.
    #[staticmethod]
    #[pyo3(text_signature = "(f_hz, s_m2_per_hz)")]
    fn from_hz(f_hz: &Bound<'_, PyAny>, s_m2_per_hz: &Bound<'_, PyAny>) -> PyResult<Self> {
        let f = floats(f_hz, "f_hz", MAX_POINTS)?;
        let d = floats(s_m2_per_hz, "s_m2_per_hz", MAX_POINTS)?;
        let s = TabulatedSpectrum::from_hz(&f, &d).map_err(value_error)?;
        Ok(Self::new(Arc::new(s), "tabulated (from Hz)".into()))
    }

    /// The spectral density S(ω).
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
    ) -> PyResult<Array<'py>> {
        let w = floats(omega_rad_s, "omega_rad_s", MAX_POINTS)?;
        let s = &self.inner;
        let out: Vec<f64> = w.iter().map(|&w| s.density(w)).collect();
        Ok(PyArray1::from_vec(py, out))
    }

    /// The density in MHKiT's convention, S(f) = 2π S(2πf).
    ///
    /// Parameters
    /// ----------
    /// f_hz : array_like
    ///     Frequencies f, Hz (finite; a scalar is one frequency; at most ``MAX_POINTS``).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     S(f), m²/Hz, 1-D float64.
    #[pyo3(text_signature = "($self, f_hz)")]
    fn density_hz<'py>(&self, py: Python<'py>, f_hz: &Bound<'py, PyAny>) -> PyResult<Array<'py>> {
        let f = floats(f_hz, "f_hz", MAX_POINTS)?;
        let s = &self.inner;
        let out: Vec<f64> = f
            .iter()
            .map(|&f| pararoll_spectra::density_per_hz(s.as_ref(), f))
            .collect();
        Ok(PyArray1::from_vec(py, out))
    }

    /// Grim's effective wave (p2 eqs 2–3): the spectrum of the equivalent wave's elevation
    /// amidships for a ship of length `lpp_m`.
    ///
    /// Apply it to the sea spectrum, before ``encounter``, and once: it is defined on the
    /// sea's ω and does not commute with the encounter transform.
    ///
    /// Parameters
    /// ----------
    /// lpp_m : float
    ///     Ship length Lpp, m (> 0).
    /// heading_deg : float, default 180.0
    ///     Heading from the wave direction, degrees (180 head seas, 0 following seas).
    /// force : bool, default False
    ///     Apply it even to a spectrum that is already an effective wave or in encounter
    ///     frequency (otherwise refused, since the result is not the effective wave of the sea).
    ///
    /// Returns
    /// -------
    /// Spectrum
    ///     The effective wave's spectrum, m²·s/rad.
    #[pyo3(signature = (lpp_m, heading_deg = 180.0, force = false),
        text_signature = "($self, lpp_m, heading_deg=180.0, force=False)")]
    fn effective_wave(&self, lpp_m: f64, heading_deg: f64, force: bool) -> PyResult<Self> {
        if !force {
            if self.encounter {
                return Err(value_error(format!(
                    "effective_wave: {} is already in encounter frequency; Grim's effective wave \
                     is defined on the sea's frequency, so apply effective_wave first and then \
                     encounter (p2 eqs 2-6), or pass force=True to apply it anyway",
                    self.name
                )));
            }
            if self.effective {
                return Err(value_error(format!(
                    "effective_wave: {} is already an effective wave; applying it twice filters \
                     the waves twice (a lower variance); pass force=True to apply it anyway",
                    self.name
                )));
            }
        }
        let s = GrimEffectiveWave::new(self.inner.clone(), lpp_m, heading_deg.to_radians())
            .map_err(value_error)?;
        let mut out = self.transformed(
            Arc::new(s),
            format!("effective wave of {} (L={lpp_m} m)", self.name),
            format!("effective_wave(lpp_m={lpp_m}, heading_deg={heading_deg})"),
        );
        out.effective = true;
        Ok(out)
    }

    /// The spectrum in encounter frequency (p2 eqs 4–6) seen from a ship under way; following
    /// seas fold ω.
    ///
    /// Apply it last (after ``effective_wave``) and once.
    ///
    /// Parameters
    /// ----------
    /// speed_m_s : float
    ///     Ship speed U, m/s (≥ 0).
    /// heading_deg : float, default 180.0
    ///     Heading from the wave direction, degrees (180 head seas, 0 following seas).
    /// force : bool, default False
    ///     Apply it even to a spectrum that is already in encounter frequency.
    ///
    /// Returns
    /// -------
    /// Spectrum
    ///     S_e(ωe), m²·s/rad, ωe in rad/s; the variance is kept.
    #[pyo3(signature = (speed_m_s, heading_deg = 180.0, force = false),
        text_signature = "($self, speed_m_s, heading_deg=180.0, force=False)")]
    fn encounter(&self, speed_m_s: f64, heading_deg: f64, force: bool) -> PyResult<Self> {
        if self.encounter && !force {
            return Err(value_error(format!(
                "encounter: {} is already in encounter frequency; pass force=True to apply \
                 the transform again",
                self.name
            )));
        }
        let s = EncounterSpectrum::new(self.inner.clone(), speed_m_s, heading_deg.to_radians())
            .map_err(value_error)?;
        let mut out = self.transformed(
            Arc::new(s),
            format!("{} in encounter (U={speed_m_s} m/s)", self.name),
            format!("encounter(speed_m_s={speed_m_s}, heading_deg={heading_deg})"),
        );
        out.encounter = true;
        Ok(out)
    }

    /// The transforms applied to the sea spectrum, in order (e.g.
    /// ``["effective_wave(lpp_m=262, heading_deg=180)", "encounter(speed_m_s=5, heading_deg=180)"]``).
    #[getter]
    fn transforms(&self) -> Vec<String> {
        self.transforms.clone()
    }

    /// The variance m0 = ∫ S dω, by one quadrature (cheaper and more robust than
    /// ``moments``, whose higher moments may not exist).
    ///
    /// Returns
    /// -------
    /// float
    ///     m0, m².
    #[pyo3(text_signature = "($self)")]
    fn variance_m2(&self) -> PyResult<f64> {
        SpectralMoments::moment(self.inner.as_ref(), 0, None).map_err(value_error)
    }

    /// Spectral moments and periods.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``m0`` … ``m4`` (m²·(rad/s)^k), ``hs_m`` (m), ``t01_s``, ``tz_s``, ``tp_s`` (s) and
    ///     ``bandwidth`` (-); ``m2`` … ``m4``, ``tz_s`` and ``bandwidth`` are None where the
    ///     moment diverges.
    #[pyo3(text_signature = "($self)")]
    fn moments<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = SpectralMoments::of(self.inner.as_ref(), None).map_err(value_error)?;
        let d = PyDict::new(py);
        d.set_item("m0", m.m0())?;
        d.set_item("m1", m.m1())?;
        d.set_item("m2", m.m2())?;
        d.set_item("m3", m.m3())?;
        d.set_item("m4", m.m4())?;
        d.set_item("hs_m", m.hs_m())?;
        d.set_item("t01_s", m.t01_s())?;
        d.set_item("tz_s", m.tz_s())?;
        d.set_item("tp_s", m.tp_s())?;
        d.set_item("bandwidth", m.bandwidth())?;
        Ok(d)
    }

    /// A time series of the surface (or of whatever this spectrum describes): the sum of
    /// `components` cosines at equal-energy frequencies with fixed (p2 eq 12) or Rayleigh
    /// (p1 eq 1.24) amplitudes and random phases.
    ///
    /// Parameters
    /// ----------
    /// duration_s : float
    ///     Length of the record, s (≥ 0); samples at 0, `dt_s`, … up to `duration_s`.
    /// dt_s : float
    ///     Sampling interval, s (> 0). At most 1e8 samples and 1e11 samples × components.
    /// components : int, default 1000
    ///     Number of cosines (1 to ``MAX_POINTS``).
    /// seed : int, default 0
    ///     Seed of the phases (and amplitudes): the record is a function of it.
    /// rayleigh : bool, default False
    ///     Rayleigh-distributed amplitudes instead of fixed ones.
    ///
    /// Returns
    /// -------
    /// t_s : numpy.ndarray
    ///     Times, s.
    /// elevation_m : numpy.ndarray
    ///     The series, m.
    #[pyo3(signature = (duration_s, dt_s, components = 1000, seed = 0, rayleigh = false),
        text_signature = "($self, duration_s, dt_s, components=1000, seed=0, rayleigh=False)")]
    fn synthesise<'py>(
        &self,
        py: Python<'py>,
        duration_s: f64,
        dt_s: f64,
        components: usize,
        seed: u64,
        rayleigh: bool,
    ) -> PyResult<(Array<'py>, Array<'py>)> {
        if !(1..=MAX_POINTS).contains(&components) {
            return Err(value_error(format!(
                "components = {components}: allowed 1 to {MAX_POINTS}"
            )));
        }
        // The record's budget is checked before the discretisation, not after it.
        let samples = (duration_s / dt_s).floor() + 1.0;
        if dt_s > 0.0 && duration_s >= 0.0 && samples.is_finite() {
            if samples > MAX_RECORD_SAMPLES as f64 {
                return Err(value_error(format!(
                    "duration_s / dt_s + 1 = {samples:e} samples: allowed at most {MAX_RECORD_SAMPLES:e}"
                )));
            }
            if samples * components as f64 > MAX_RECORD_WORK {
                return Err(value_error(format!(
                    "samples × components = {:e}: allowed at most {MAX_RECORD_WORK:e}",
                    samples * components as f64
                )));
            }
        }
        let spectrum = self.inner.clone();
        let (t, eta) = py
            .detach(move || {
                let bins =
                    pararoll_spectra::Discretisation::equal_energy(spectrum.as_ref(), components)
                        .map_err(|e| e.to_string())?;
                let rule = if rayleigh {
                    AmplitudeRule::Rayleigh
                } else {
                    AmplitudeRule::Fixed
                };
                let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
                let wave = Superposition::new(&bins, rule, &mut rng);
                let eta = wave
                    .sample_record(duration_s, dt_s)
                    .map_err(|e| e.to_string())?;
                let t: Vec<f64> = (0..eta.len()).map(|i| i as f64 * dt_s).collect();
                Ok::<_, String>((t, eta))
            })
            .map_err(value_error)?;
        Ok((PyArray1::from_vec(py, t), PyArray1::from_vec(py, eta)))
    }

    fn __repr__(&self) -> String {
        format!("Spectrum({})", self.name)
    }
}
