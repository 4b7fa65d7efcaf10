//! `pararoll.RollShip`, `pararoll.roll_ensemble` and `pararoll.closure_steady_state`: the roll
//! model of p2 eqs 18–21 coupled with a fitted filter (eq 20), simulated as an ensemble of
//! 8-state Itô paths (assess crate) or solved for its steady moments by the cumulant-neglect
//! closure (closure crate, eqs 13–24).

use numpy::PyArray1;
use pararoll_assess::RollEnsembleParams;
use pararoll_closure::{SteadySource, SteadyStateOptions, moment_name};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::arguments::{MAX_POINTS, MAX_THRESHOLDS, floats, floats_n};
use crate::errors::{assess_error, value_error};
use crate::filter::Filter;
use crate::hull::LoadedHull;

/// What the roll model needs of a ship (p2 eqs 18–19): the roll equation
/// φ̈ + 2β1 φ̇ + β3 φ̇³ + ω0² (1 + ΔGM(ζ)/GM) GZ(φ)/GM = 0 with GZ/GM an odd polynomial in φ
/// (γ) and ΔGM a polynomial in the effective elevation ζ (ρ).
///
/// Parameters
/// ----------
/// lpp_m : float
///     Length between perpendiculars, m (0 to 1000).
/// gm_m : float
///     Calm-water metacentric height, m (0 to 100).
/// roll_period_s : float
///     Natural roll period T, s (0 to 600); ω0 = 2π/T.
/// beta1_per_s : float
///     Linear roll damping β1, 1/s (≥ 0).
/// beta3_s_per_rad2 : float
///     Cubic roll damping β3, s/rad² (≥ 0).
/// gamma : array_like
///     γ1, γ3, γ5, γ7, γ9 of GZ/GM (φ in rad), 5 values.
/// rho : array_like
///     ρ1, ρ2, … of ΔGM, m per m^k (at least one).
///
/// See Also
/// --------
/// RollShip.from_hull : γ, ρ and GM fitted from a ``LoadedHull``.
#[pyclass(module = "pararoll", frozen)]
#[derive(Debug, Clone)]
pub struct RollShip {
    inner: pararoll_assess::RollShip,
}

#[pymethods]
impl RollShip {
    #[new]
    #[pyo3(signature = (*, lpp_m, gm_m, roll_period_s, beta1_per_s, beta3_s_per_rad2, gamma, rho),
        text_signature = "(*, lpp_m, gm_m, roll_period_s, beta1_per_s, beta3_s_per_rad2, gamma, rho)")]
    fn new(
        lpp_m: f64,
        gm_m: f64,
        roll_period_s: f64,
        beta1_per_s: f64,
        beta3_s_per_rad2: f64,
        gamma: &Bound<'_, PyAny>,
        rho: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let gamma = floats_n::<5>(gamma, "gamma", "γ1, γ3, γ5, γ7, γ9")?;
        let rho = floats(rho, "rho", MAX_POINTS)?;
        let inner = pararoll_assess::RollShipParams {
            lpp_m,
            gm_m,
            roll_period_s,
            beta1_per_s,
            beta3_s_per_rad2,
            gamma,
            rho,
        }
        .check()
        .map_err(value_error)?;
        Ok(Self { inner })
    }

    /// The roll ship of a hull: GM, γ and ρ fitted from its GZ curve and ΔGM curve the way p2
    /// does and ``pararoll.assess`` does for a ship given by offsets or a mesh (p2 eqs 18–19:
    /// γ from 0° to 80° heel, ρ from −6 m to 6 m of effective elevation in waves of length
    /// Lpp), with the roll period and damping, which a hull does not give.
    ///
    /// Parameters
    /// ----------
    /// hull : LoadedHull
    ///     The loaded hull (its Lpp and calm GM are used; GM must be > 0).
    /// roll_period_s : float
    ///     Natural roll period T, s (0 to 600).
    /// beta1_per_s : float
    ///     Linear roll damping β1, 1/s (≥ 0).
    /// beta3_s_per_rad2 : float
    ///     Cubic roll damping β3, s/rad² (≥ 0).
    /// rho_order : int, default 12
    ///     Number of terms of the ΔGM polynomial (assess uses 12).
    ///
    /// Returns
    /// -------
    /// RollShip
    ///     The ship with ``lpp_m``, ``gm_m``, ``gamma`` and ``rho`` from the hull.
    #[staticmethod]
    #[pyo3(signature = (hull, roll_period_s, beta1_per_s, beta3_s_per_rad2, *, rho_order = 12),
        text_signature = "(hull, roll_period_s, beta1_per_s, beta3_s_per_rad2, *, rho_order=12)")]
    fn from_hull(
        py: Python<'_>,
        hull: &LoadedHull,
        roll_period_s: f64,
        beta1_per_s: f64,
        beta3_s_per_rad2: f64,
        rho_order: usize,
    ) -> PyResult<Self> {
        let inner = py
            .detach(|| {
                pararoll_assess::RollShip::from_loaded_hull(
                    &hull.inner,
                    rho_order,
                    roll_period_s,
                    beta1_per_s,
                    beta3_s_per_rad2,
                )
            })
            .map_err(assess_error)?;
        Ok(Self { inner })
    }

    /// Length between perpendiculars, m.
    #[getter]
    fn lpp_m(&self) -> f64 {
        self.inner.lpp_m()
    }

    /// Calm-water metacentric height, m.
    #[getter]
    fn gm_m(&self) -> f64 {
        self.inner.gm_m()
    }

    /// Natural roll period, s.
    #[getter]
    fn roll_period_s(&self) -> f64 {
        self.inner.roll_period_s()
    }

    /// Linear roll damping β1, 1/s.
    #[getter]
    fn beta1_per_s(&self) -> f64 {
        self.inner.beta1_per_s()
    }

    /// Cubic roll damping β3, s/rad².
    #[getter]
    fn beta3_s_per_rad2(&self) -> f64 {
        self.inner.beta3_s_per_rad2()
    }

    /// γ1, γ3, γ5, γ7, γ9 of GZ/GM (φ in rad).
    #[getter]
    fn gamma(&self) -> Vec<f64> {
        self.inner.gamma().to_vec()
    }

    /// ρ1, ρ2, … of ΔGM, m per m^k.
    #[getter]
    fn rho(&self) -> Vec<f64> {
        self.inner.rho().to_vec()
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
            s.lpp_m(),
            s.gm_m(),
            s.roll_period_s(),
            s.beta1_per_s(),
            s.beta3_s_per_rad2(),
            s.gamma(),
            s.rho()
        )
    }
}

/// Monte Carlo of the roll + filter system (p2 eq 20) by Euler–Maruyama: independent paths
/// from a given roll with the filter stationary, realisation i seeded by (seed, i);
/// bit-identical for any thread count. At most 2e11 path-steps.
///
/// Parameters
/// ----------
/// ship : RollShip
///     The roll model.
/// filter : Filter
///     The wave filter (``fit_filter`` of the effective wave in encounter frequency).
/// realisations : int, default 20
///     Number of independent paths.
/// duration_s : float, default 1800.0
///     Length of each path, s.
/// seed : int, default 0
///     Seed of the ensemble.
/// thresholds_deg : array_like, default ()
///     Roll thresholds c, degrees in (0, 180): entries into |φ| > c are counted (at most
///     ``MAX_THRESHOLDS``).
/// dt_s : float, default 0.001
///     Time step, s.
/// record_every : int, default 20
///     Observe every this many steps (moments, histogram, entries).
/// initial_roll_deg : float, default 5.0
///     Roll at t = 0, degrees (roll rate 0): p2's start. For stationary statistics give
///     ``start_spread_deg`` > 0 and a ``burn_in_s``, or use ``assess`` (whose default
///     protocol chooses both and the number of paths).
/// start_spread_deg : float, default 0.0
///     Standard deviation of a random roll start added to ``initial_roll_deg``, degrees
///     (the rate gets ω0 times it), drawn from each path's own stream.
/// burn_in_s : float, default 0.0
///     Time simulated before the first observation, s.
///
/// Returns
/// -------
/// dict
///     ``raw_roll_moments`` (E[φ^k], k = 1…6, rad^k), ``e_x1_sq_rad2`` (E[φ²], rad²),
///     ``kurtosis`` (-, None for a roll that stays 0), ``thresholds_deg`` (deg),
///     ``entries`` (raw up-crossings per
///     threshold), ``clusters`` (entries declustered by runs of two roll periods),
///     ``clusters_per_path`` (one row per path),
///     ``exposure_h`` (h, all paths), ``max_abs_roll_deg`` (deg, per path), and the pooled
///     histogram ``histogram_deg`` (bin centres, deg) with ``histogram_density_per_deg``
///     (1/deg).
#[pyfunction]
#[pyo3(signature = (ship, filter, *, realisations = 20, duration_s = 1800.0, seed = 0,
    thresholds_deg = None, dt_s = 0.001, record_every = 20, initial_roll_deg = 5.0,
    start_spread_deg = 0.0, burn_in_s = 0.0),
    text_signature = "(ship, filter, *, realisations=20, duration_s=1800.0, seed=0, thresholds_deg=(), dt_s=0.001, record_every=20, initial_roll_deg=5.0, start_spread_deg=0.0, burn_in_s=0.0)")]
#[allow(clippy::too_many_arguments)]
pub fn roll_ensemble<'py>(
    py: Python<'py>,
    ship: &RollShip,
    filter: &Filter,
    realisations: usize,
    duration_s: f64,
    seed: u64,
    thresholds_deg: Option<&Bound<'py, PyAny>>,
    dt_s: f64,
    record_every: usize,
    initial_roll_deg: f64,
    start_spread_deg: f64,
    burn_in_s: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let settings = EnsembleSettings {
        realisations,
        duration_s,
        seed,
        dt_s,
        record_every,
        initial_roll_deg,
        start_spread_deg,
        burn_in_s,
    };
    let (ensemble, thresholds_deg) = settings.check(thresholds_deg)?;
    let model = ship.inner.roll_model().map_err(assess_error)?;
    let lf = filter.inner.clone();
    let exposure_h = ensemble.exposure_h();
    let result = py
        .detach(move || ensemble.run(&model, &lf, None))
        .map_err(assess_error)?;
    ensemble_dict(py, &result, thresholds_deg, exposure_h)
}

/// p2's superposition Monte Carlo (p2 §4.2): the roll model driven, instead of by the
/// filter, by a record per path summed from ``components`` equal-energy components of
/// ``spectrum`` with random phases (realisation i's phases from the stream of (seed, i)),
/// stepped by RK4, in SIMD lanes; bit-identical for any thread count. The same observers and
/// result as ``roll_ensemble``. At most 2e11 path-steps, and at most 2**23 record samples per
/// path (2 (burn_in_s + duration_s) / dt_s + 1: 23 h of path at dt_s = 0.02).
///
/// Parameters
/// ----------
/// ship : RollShip
///     The roll model.
/// spectrum : Spectrum
///     The spectrum of the elevation the roll model takes (Grim's effective wave in encounter
///     frequency, m² s/rad).
/// components : int, default 1000
///     Number of equal-energy components (p2: 1000).
/// realisations : int, default 20
///     Number of independent paths.
/// duration_s : float, default 1800.0
///     Length of each path, s.
/// seed : int, default 0
///     Seed of the ensemble.
/// thresholds_deg : array_like, default ()
///     Roll thresholds c, degrees in (0, 180): entries into |φ| > c are counted (at most
///     ``MAX_THRESHOLDS``).
/// dt_s : float, default 0.02
///     RK4 time step, s (p2: 0.02); the record is summed at half of it.
/// record_every : int, default 1
///     Observe every this many steps (p2: every 0.02 s).
/// initial_roll_deg : float, default 5.0
///     Roll at t = 0, degrees (roll rate 0): p2's start.
/// start_spread_deg : float, default 0.0
///     Standard deviation of a random roll start added to ``initial_roll_deg``, degrees
///     (the rate gets ω0 times it), drawn from each path's own stream after its phases.
/// burn_in_s : float, default 0.0
///     Time simulated before the first observation, s.
///
/// Returns
/// -------
/// dict
///     As ``roll_ensemble``.
#[pyfunction]
#[pyo3(signature = (ship, spectrum, *, components = 1000, realisations = 20, duration_s = 1800.0,
    seed = 0, thresholds_deg = None, dt_s = 0.02, record_every = 1, initial_roll_deg = 5.0,
    start_spread_deg = 0.0, burn_in_s = 0.0),
    text_signature = "(ship, spectrum, *, components=1000, realisations=20, duration_s=1800.0, seed=0, thresholds_deg=(), dt_s=0.02, record_every=1, initial_roll_deg=5.0, start_spread_deg=0.0, burn_in_s=0.0)")]
#[allow(clippy::too_many_arguments)]
pub fn roll_superposition_ensemble<'py>(
    py: Python<'py>,
    ship: &RollShip,
    spectrum: &crate::spectrum::Spectrum,
    components: usize,
    realisations: usize,
    duration_s: f64,
    seed: u64,
    thresholds_deg: Option<&Bound<'py, PyAny>>,
    dt_s: f64,
    record_every: usize,
    initial_roll_deg: f64,
    start_spread_deg: f64,
    burn_in_s: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let settings = EnsembleSettings {
        realisations,
        duration_s,
        seed,
        dt_s,
        record_every,
        initial_roll_deg,
        start_spread_deg,
        burn_in_s,
    };
    let (ensemble, thresholds_deg) = settings.check(thresholds_deg)?;
    let model = ship.inner.roll_model().map_err(assess_error)?;
    let wave =
        pararoll_assess::SuperpositionWave::equal_energy(spectrum.inner.as_ref(), components)
            .map_err(assess_error)?;
    let exposure_h = ensemble.exposure_h();
    let result = py
        .detach(move || ensemble.run_superposition(&model, &wave, None))
        .map_err(assess_error)?;
    ensemble_dict(py, &result, thresholds_deg, exposure_h)
}

/// The ensemble settings both Monte Carlo functions take, in the user's units.
struct EnsembleSettings {
    realisations: usize,
    duration_s: f64,
    seed: u64,
    dt_s: f64,
    record_every: usize,
    initial_roll_deg: f64,
    start_spread_deg: f64,
    burn_in_s: f64,
}

impl EnsembleSettings {
    /// The checked ensemble and the thresholds in degrees.
    fn check(
        self,
        thresholds_deg: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<(pararoll_assess::RollEnsemble, Vec<f64>)> {
        let thresholds_deg = match thresholds_deg {
            Some(t) => floats(t, "thresholds_deg", MAX_THRESHOLDS)?,
            None => Vec::new(),
        };
        let ensemble = RollEnsembleParams {
            realisations: self.realisations,
            seed: self.seed,
            duration_s: self.duration_s,
            dt_s: self.dt_s,
            record_every: self.record_every,
            initial_roll_rad: self.initial_roll_deg.to_radians(),
            initial_roll_rate_rad_s: 0.0,
            start_spread_rad: self.start_spread_deg.to_radians(),
            burn_in_s: self.burn_in_s,
            decluster_gap_s: None,
            filter_start: pararoll_assess::FilterStart::Stationary,
            thresholds_rad: thresholds_deg.iter().map(|d| d.to_radians()).collect(),
            trace_every: None,
            simd: pararoll_assess::SimdLevel::Best,
        }
        .check()
        .map_err(assess_error)?;
        Ok((ensemble, thresholds_deg))
    }
}

/// What both Monte Carlo functions return (see ``roll_ensemble``).
fn ensemble_dict<'py>(
    py: Python<'py>,
    result: &pararoll_assess::RollEnsembleResult,
    thresholds_deg: Vec<f64>,
    exposure_h: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let raw = result.raw_roll_moments();
    let d = PyDict::new(py);
    d.set_item("raw_roll_moments", PyArray1::from_slice(py, &raw))?;
    d.set_item("e_x1_sq_rad2", raw[1])?;
    d.set_item("kurtosis", result.roll_kurtosis())?;
    let entries: Vec<usize> = (0..thresholds_deg.len())
        .map(|j| result.entries(j))
        .collect();
    let entries_len = entries.len();
    d.set_item("thresholds_deg", thresholds_deg)?;
    d.set_item("entries", entries)?;
    let clusters: Vec<usize> = (0..entries_len).map(|j| result.clusters(j)).collect();
    d.set_item("clusters", clusters)?;
    let per_path: Vec<Vec<usize>> = result.paths.iter().map(|p| p.clusters.clone()).collect();
    d.set_item("clusters_per_path", per_path)?;
    d.set_item("exposure_h", exposure_h)?;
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

/// The steady moments of the roll + filter system by cumulant-neglect closure (p2 eqs
/// 13–24: cumulants above `order` neglected), from the consistent start (roll Gaussian with
/// standard deviation `start_roll_deg`, the filter stationary), with the stability of every
/// root.
///
/// Parameters
/// ----------
/// ship : RollShip
///     The roll model.
/// filter : Filter
///     The wave filter.
/// order : int, default 3
///     Closure order K (2 Gaussian, 3 or 4 non-Gaussian).
/// start_roll_deg : float, default 5.0
///     Standard deviation of the starting roll, degrees.
///
/// Returns
/// -------
/// dict
///     ``moments`` (name → value, e.g. "E[X1^2]" in rad², X1 the roll in rad),
///     ``e_x1_sq_rad2`` (E[φ²], rad²), ``stable_root`` (bool), ``source`` ("stable root" or
///     "stationary transient"), ``equations`` (int), ``roots`` (each with ``e_x1_sq_rad2``,
///     ``largest_growth_rate_per_s`` in 1/s and ``stable``) and ``notes`` (str list).
#[pyfunction]
#[pyo3(signature = (ship, filter, order = 3, start_roll_deg = 5.0),
    text_signature = "(ship, filter, order=3, start_roll_deg=5.0)")]
pub fn closure_steady_state<'py>(
    py: Python<'py>,
    ship: &RollShip,
    filter: &Filter,
    order: usize,
    start_roll_deg: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let coefficients = ship
        .inner
        .roll_filter_coefficients(&filter.inner)
        .map_err(value_error)?;
    let (system, steady) = py
        .detach(move || {
            coefficients.consistent_steady_state(
                order,
                start_roll_deg.to_radians().powi(2),
                &SteadyStateOptions::default(),
            )
        })
        .map_err(value_error)?;
    let roll = system.moment_position(&[(0, 2)]);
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
