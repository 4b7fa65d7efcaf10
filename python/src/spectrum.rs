//! `pararoll.Spectrum`: a one-sided wave spectrum S(ω) in m²·s/rad (ω in rad/s) from the
//! spectra crate, its transforms (Grim's effective wave, encounter frequency), moments and
//! synthesis of a time series (synth crate).

use std::sync::Arc;

use numpy::{PyArray1, PyReadonlyArray1};
use pararoll_spectra::{
    EncounterSpectrum, GrimEffectiveWave, Ittc, Jonswap, JonswapNormalisation, PiersonMoskowitz,
    SpectralMoments, TabulatedSpectrum,
};
use pararoll_synth::{AmplitudeRule, Superposition};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::errors::value_error;

/// A one-sided wave spectrum S(ω), m²·s/rad, ω in rad/s.
#[pyclass(module = "pararoll", frozen)]
#[derive(Clone)]
pub struct Spectrum {
    pub inner: Arc<dyn pararoll_spectra::Spectrum>,
    name: String,
}

impl std::fmt::Debug for Spectrum {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Spectrum({})", self.name)
    }
}

impl Spectrum {
    fn new(inner: Arc<dyn pararoll_spectra::Spectrum>, name: String) -> Self {
        Self { inner, name }
    }
}

/// A NumPy array of f64 handed back to Python.
type Array<'py> = Bound<'py, PyArray1<f64>>;

/// The values of an array argument, contiguous or not.
pub fn values(a: &PyReadonlyArray1<'_, f64>) -> Vec<f64> {
    a.as_array().iter().copied().collect()
}

#[pymethods]
impl Spectrum {
    /// Pierson–Moskowitz (p1 eq 1.21) with significant wave height `hs_m` (m) and peak period
    /// `tp_s` (s).
    #[staticmethod]
    fn pierson_moskowitz(hs_m: f64, tp_s: f64) -> PyResult<Self> {
        let s = PiersonMoskowitz::from_hs_tp(hs_m, tp_s).map_err(value_error)?;
        Ok(Self::new(
            Arc::new(s),
            format!("PM(Hs={hs_m} m, Tp={tp_s} s)"),
        ))
    }

    /// JONSWAP (p1 eq 1.22) with `hs_m` (m), `tp_s` (s) and peak enhancement `gamma`. With
    /// `exact_hs` the spectrum is renormalised so that 4√m0 = Hs exactly.
    #[staticmethod]
    #[pyo3(signature = (hs_m, tp_s, gamma = 3.3, exact_hs = false))]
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

    /// ITTC two-parameter spectrum (p2 eq 1) with H1/3 `h13_m` (m) and mean period `t01_s`.
    #[staticmethod]
    fn ittc(h13_m: f64, t01_s: f64) -> PyResult<Self> {
        let s = Ittc::new(h13_m, t01_s).map_err(value_error)?;
        Ok(Self::new(
            Arc::new(s),
            format!("ITTC(H13={h13_m} m, T01={t01_s} s)"),
        ))
    }

    /// A tabulated spectrum: densities `density` (m²·s/rad) at increasing `omega_rad_s`,
    /// linear between the points and zero outside.
    #[staticmethod]
    fn tabulated(
        omega_rad_s: PyReadonlyArray1<'_, f64>,
        density: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Self> {
        let s =
            TabulatedSpectrum::new(values(&omega_rad_s), values(&density)).map_err(value_error)?;
        Ok(Self::new(Arc::new(s), "tabulated".into()))
    }

    /// From MHKiT's convention: S(f) in m²/Hz at frequencies `f_hz` (Hz), converted to
    /// S(ω) = S(f)/(2π) at ω = 2πf.
    #[staticmethod]
    fn from_hz(
        f_hz: PyReadonlyArray1<'_, f64>,
        s_m2_per_hz: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Self> {
        let s = TabulatedSpectrum::from_hz(&values(&f_hz), &values(&s_m2_per_hz))
            .map_err(value_error)?;
        Ok(Self::new(Arc::new(s), "tabulated (from Hz)".into()))
    }

    /// S(ω) in m²·s/rad at `omega_rad_s`.
    fn density<'py>(
        &self,
        py: Python<'py>,
        omega_rad_s: PyReadonlyArray1<'_, f64>,
    ) -> Bound<'py, PyArray1<f64>> {
        let s = &self.inner;
        let out: Vec<f64> = omega_rad_s
            .as_array()
            .iter()
            .map(|&w| s.density(w))
            .collect();
        PyArray1::from_vec(py, out)
    }

    /// MHKiT's convention: S(f) = 2π S(2πf) in m²/Hz at `f_hz` (Hz).
    fn density_hz<'py>(
        &self,
        py: Python<'py>,
        f_hz: PyReadonlyArray1<'_, f64>,
    ) -> Bound<'py, PyArray1<f64>> {
        let s = &self.inner;
        let out: Vec<f64> = f_hz
            .as_array()
            .iter()
            .map(|&f| pararoll_spectra::density_per_hz(s.as_ref(), f))
            .collect();
        PyArray1::from_vec(py, out)
    }

    /// Grim's effective wave (p2 eqs 2–3) for a ship of length `lpp_m` (m) at heading
    /// `heading_deg` from the wave direction (180 head seas, 0 following).
    #[pyo3(signature = (lpp_m, heading_deg = 180.0))]
    fn effective_wave(&self, lpp_m: f64, heading_deg: f64) -> PyResult<Self> {
        let s = GrimEffectiveWave::new(self.inner.clone(), lpp_m, heading_deg.to_radians())
            .map_err(value_error)?;
        Ok(Self::new(
            Arc::new(s),
            format!("effective wave of {} (L={lpp_m} m)", self.name),
        ))
    }

    /// The spectrum in encounter frequency (p2 eqs 4–6) at ship speed `speed_m_s` (m/s) and
    /// heading `heading_deg` (180 head seas, 0 following; following seas fold ω).
    #[pyo3(signature = (speed_m_s, heading_deg = 180.0))]
    fn encounter(&self, speed_m_s: f64, heading_deg: f64) -> PyResult<Self> {
        let s = EncounterSpectrum::new(self.inner.clone(), speed_m_s, heading_deg.to_radians())
            .map_err(value_error)?;
        Ok(Self::new(
            Arc::new(s),
            format!("{} in encounter (U={speed_m_s} m/s)", self.name),
        ))
    }

    /// The variance m0 = ∫ S dω, m² (one quadrature; cheaper and more robust than
    /// [`moments`](Self::moments), whose higher moments may not exist).
    fn variance_m2(&self) -> PyResult<f64> {
        SpectralMoments::moment(self.inner.as_ref(), 0, None).map_err(value_error)
    }

    /// Spectral moments and periods: m0…m4 (m²·(rad/s)^k), Hs (m), T01, Tz, Tp (s) and the
    /// bandwidth; m2…m4, Tz and bandwidth are None where the moment diverges.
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

    /// A time series of the surface (or of whatever this spectrum describes), m, sampled every
    /// `dt_s` from 0 to `duration_s`: the sum of `components` cosines at equal-energy frequencies
    /// with fixed (p2 eq 12) or Rayleigh (p1 eq 1.24) amplitudes and random phases drawn from
    /// `seed`. Returns (t_s, elevation_m).
    #[pyo3(signature = (duration_s, dt_s, components = 1000, seed = 0, rayleigh = false))]
    fn synthesise<'py>(
        &self,
        py: Python<'py>,
        duration_s: f64,
        dt_s: f64,
        components: usize,
        seed: u64,
        rayleigh: bool,
    ) -> PyResult<(Array<'py>, Array<'py>)> {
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
