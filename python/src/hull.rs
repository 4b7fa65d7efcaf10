//! `pararoll.LoadedHull`: a hull from offsets (CSV) or a mesh (STL) loaded to a draught and
//! KG or GM (hull crate): particulars, GZ, GM in a regular wave (hydrostatic pressure under the wave profile), the ΔGM curve
//! of p2 Fig 4 and the restoring polynomials γ and ρ of p2 eqs 18–19.

use std::path::PathBuf;

use numpy::PyArray1;
use pararoll_hull::{
    Axis, FormCoefficients, FormTarget, FormTransform, HalfBodyShift, HullGeometry, Loading,
    MeshOptions, Perpendiculars, RegularWave, RestoringSampling, SectionShift, Stability,
    lackenby_transform,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arguments::{MAX_HULL_POINTS, finite, floats, floats_n, non_negative, positive};
use crate::errors::{hull_error, value_error};
use crate::mesh_preset::MeshPreset;

/// A regular wave for the hull's curves, its length and height checked.
fn regular_wave(length_m: f64, height_m: f64, crest_x_m: f64) -> PyResult<RegularWave> {
    Ok(RegularWave {
        length_m: positive("wave_length_m", length_m)?,
        height_m: non_negative("wave_height_m", height_m)?,
        crest_x_m: finite("crest_x_m", crest_x_m)?,
    })
}

/// A Lackenby shift as a dict: ``amidships_x_m`` (m) and, for ``aft`` and ``fore``,
/// ``half_length_m`` (m), ``a`` and ``b`` of δx = L_h (1 − ξ)(a + b ξ).
pub(crate) fn shift_dict<'py>(py: Python<'py>, s: &SectionShift) -> PyResult<Bound<'py, PyDict>> {
    let half = |h: &HalfBodyShift| -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("half_length_m", h.half_length_m)?;
        d.set_item("a", h.a)?;
        d.set_item("b", h.b)?;
        Ok(d)
    };
    let d = PyDict::new(py);
    d.set_item("amidships_x_m", s.amidships_x_m)?;
    d.set_item("aft", half(&s.aft)?)?;
    d.set_item("fore", half(&s.fore)?)?;
    Ok(d)
}

/// Cb, LCB from the AP (m) and volume (m³) as a dict.
fn coefficients_dict<'py>(py: Python<'py>, c: &FormCoefficients) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("cb", c.cb)?;
    d.set_item("lcb_from_ap_m", c.lcb_from_ap_m)?;
    d.set_item("volume_m3", c.volume_m3)?;
    Ok(d)
}

/// A hull in sea water at a draught, with its centre of gravity (hull crate): offsets (CSV of
/// ``x_m, z_m, half_breadth_m``, docs/hull.md) or a closed mesh (STL, ASCII or binary,
/// optionally gzip), loaded with free sinkage and trim.
///
/// Parameters
/// ----------
/// lpp_m : float
///     Length between perpendiculars, m (> 0).
/// draught_m : float
///     Draught at the design trim, m (> 0).
/// offsets : str or os.PathLike, optional
///     Offsets CSV; give exactly one of `offsets` and `mesh`.
/// mesh : str or os.PathLike, optional
///     STL mesh (``.stl`` or ``.stl.gz``).
/// kg_m : float, optional
///     Height of the centre of gravity above the keel, m; give exactly one of `kg_m` and
///     `gm_m`.
/// gm_m : float, optional
///     Calm-water metacentric height, m (KG follows from it).
/// ap_x_m : float, default 0.0
///     x of the aft perpendicular in the hull frame, m.
/// mesh_axes : str, default "x,y,z"
///     Which file axis becomes the hull's x (forward), y and z (up), e.g. "x,-y,z".
/// mesh_scale : float or array_like, default 1.0
///     File units → m: one factor for all three axes, or three (x, y, z).
/// mesh_origin_m : array_like, default (0.0, 0.0, 0.0)
///     Hull-frame point (after scaling), m, that becomes the origin.
/// rho_kg_m3 : float, default 1025.0
///     Water density, kg/m³.
///
/// See Also
/// --------
/// LoadedHull.from_preset : a published hull (``pararoll.DTC``) with its frame and scale.
#[pyclass(module = "pararoll", frozen)]
#[derive(Debug)]
pub struct LoadedHull {
    pub inner: pararoll_hull::LoadedHull<HullGeometry>,
    /// The file it was read from, for the repr.
    pub(crate) source: PathBuf,
}

#[pymethods]
impl LoadedHull {
    #[new]
    #[pyo3(signature = (*, lpp_m, draught_m, offsets = None, mesh = None, kg_m = None, gm_m = None,
        ap_x_m = 0.0, mesh_axes = "x,y,z", mesh_scale = None, mesh_origin_m = None,
        rho_kg_m3 = 1025.0),
        text_signature = "(*, lpp_m, draught_m, offsets=None, mesh=None, kg_m=None, gm_m=None, ap_x_m=0.0, mesh_axes='x,y,z', mesh_scale=1.0, mesh_origin_m=(0.0, 0.0, 0.0), rho_kg_m3=1025.0)")]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        lpp_m: f64,
        draught_m: f64,
        offsets: Option<PathBuf>,
        mesh: Option<PathBuf>,
        kg_m: Option<f64>,
        gm_m: Option<f64>,
        ap_x_m: f64,
        mesh_axes: &str,
        mesh_scale: Option<&Bound<'_, PyAny>>,
        mesh_origin_m: Option<&Bound<'_, PyAny>>,
        rho_kg_m3: f64,
    ) -> PyResult<Self> {
        let scale = match mesh_scale {
            None => [1.0; 3],
            Some(x) => match floats(x, "mesh_scale", 3)?[..] {
                [s] => [s; 3],
                [x, y, z] => [x, y, z],
                ref other => {
                    return Err(value_error(format!(
                        "mesh_scale: {} values: allowed one factor (all three axes) or three (x, y, z)",
                        other.len()
                    )));
                }
            },
        };
        let origin_m = match mesh_origin_m {
            None => [0.0; 3],
            Some(x) => floats_n::<3>(x, "mesh_origin_m", "x, y, z in m")?,
        };
        let options = MeshOptions {
            axes: Axis::parse_triple(mesh_axes).map_err(hull_error)?,
            scale,
            origin_m,
        };
        let perp = Perpendiculars::new(ap_x_m, lpp_m).map_err(hull_error)?;
        let Some(stability) = Stability::from_kg_or_gm(kg_m, gm_m) else {
            return Err(value_error("kg_m, gm_m: give exactly one"));
        };
        let loading = Loading {
            draught_m,
            stability,
            rho_kg_m3,
        };
        let source = offsets.clone().or_else(|| mesh.clone()).unwrap_or_default();
        let loaded = py.detach(move || {
            let hull = HullGeometry::read_with(
                offsets.as_deref(),
                mesh.as_deref(),
                &options,
                "offsets, mesh",
                |p| std::fs::read(p),
            )?;
            loading.load(hull, perp)
        });
        Ok(Self {
            inner: loaded.map_err(hull_error)?,
            source,
        })
    }

    /// A published hull's mesh read in its frame and scale (``pararoll.DTC``), with its
    /// perpendiculars and, unless given, its design draught.
    ///
    /// Parameters
    /// ----------
    /// preset : MeshPreset
    ///     The frame, scale and particulars, e.g. ``pararoll.DTC`` or
    ///     ``pararoll.DTC.scaled_to(262.0, 40.0, 11.5)``.
    /// mesh : str or os.PathLike
    ///     The preset's mesh file (the DTC's is ``data/dtc/DTC-scaled.stl.gz``).
    /// kg_m : float, optional
    ///     Height of the centre of gravity, m; give exactly one of `kg_m` and `gm_m`.
    /// gm_m : float, optional
    ///     Calm-water metacentric height, m.
    /// draught_m : float, optional
    ///     Draught, m; default the preset's design draught.
    /// rho_kg_m3 : float, default 1025.0
    ///     Water density, kg/m³.
    ///
    /// Returns
    /// -------
    /// LoadedHull
    ///     The loaded hull.
    #[staticmethod]
    #[pyo3(signature = (preset, mesh, *, kg_m = None, gm_m = None, draught_m = None, rho_kg_m3 = 1025.0),
        text_signature = "(preset, mesh, *, kg_m=None, gm_m=None, draught_m=None, rho_kg_m3=1025.0)")]
    fn from_preset(
        py: Python<'_>,
        preset: &MeshPreset,
        mesh: PathBuf,
        kg_m: Option<f64>,
        gm_m: Option<f64>,
        draught_m: Option<f64>,
        rho_kg_m3: f64,
    ) -> PyResult<Self> {
        let (sx, sy, sz) = preset.mesh_scale;
        let (ox, oy, oz) = preset.mesh_origin_m;
        let options = MeshOptions {
            axes: Axis::parse_triple(&preset.mesh_axes).map_err(hull_error)?,
            scale: [sx, sy, sz],
            origin_m: [ox, oy, oz],
        };
        let perp = Perpendiculars::new(preset.ap_x_m, preset.lpp_m).map_err(hull_error)?;
        let Some(stability) = Stability::from_kg_or_gm(kg_m, gm_m) else {
            return Err(value_error("kg_m, gm_m: give exactly one"));
        };
        let loading = Loading {
            draught_m: draught_m.unwrap_or(preset.draught_m),
            stability,
            rho_kg_m3,
        };
        let source = mesh.clone();
        let loaded = py.detach(move || {
            let hull =
                HullGeometry::read_with(None, Some(&mesh), &options, "mesh", |p| std::fs::read(p))?;
            loading.load(hull, perp)
        });
        Ok(Self {
            inner: loaded.map_err(hull_error)?,
            source,
        })
    }

    /// Calm-water particulars.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``draught_m`` (m), ``volume_m3`` (m³), ``displacement_kg`` (kg), ``lcb_m`` (LCB,
    ///     hull x, m), ``lcb_from_ap_m`` (m), ``kb_m`` (m), ``waterplane_area_m2`` (m²),
    ///     ``waterplane_inertia_m4`` (m⁴), ``bm_m``, ``km_m``, ``kg_m``, ``gm_m`` (m), ``cb``
    ///     (-), ``lpp_m`` and ``beam_m`` (m).
    #[pyo3(text_signature = "($self)")]
    fn particulars<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let p = self.inner.particulars();
        let d = PyDict::new(py);
        for (k, v) in [
            ("draught_m", p.draught_m),
            ("volume_m3", p.volume_m3),
            ("displacement_kg", p.displacement_kg),
            ("lcb_m", p.lcb_m),
            ("lcb_from_ap_m", p.lcb_from_ap_m),
            ("kb_m", p.kb_m),
            ("waterplane_area_m2", p.waterplane_area_m2),
            ("waterplane_inertia_m4", p.waterplane_inertia_m4),
            ("bm_m", p.bm_m),
            ("km_m", p.km_m),
            ("kg_m", self.inner.kg_m()),
            ("gm_m", p.gm_m),
            ("cb", p.cb),
            ("lpp_m", p.lpp_m),
            ("beam_m", p.beam_m),
        ] {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    /// The righting arm GZ with free sinkage and trim, in calm water or in a regular wave.
    ///
    /// Parameters
    /// ----------
    /// heel_deg : array_like
    ///     Heel angles, degrees, in [-180, 180] (a scalar is one angle; at most
    ///     ``MAX_HULL_POINTS``).
    /// wave_length_m : float, optional
    ///     Length λ of a regular wave, m (> 0); None for calm water.
    /// wave_height_m : float, default 0.0
    ///     Its height H, crest to trough, m (≥ 0).
    /// crest_x_m : float, default 0.0
    ///     Hull x of a crest, m.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     GZ, m, one per heel.
    #[pyo3(signature = (heel_deg, wave_length_m = None, wave_height_m = 0.0, crest_x_m = 0.0),
        text_signature = "($self, heel_deg, wave_length_m=None, wave_height_m=0.0, crest_x_m=0.0)")]
    fn gz_curve<'py>(
        &self,
        py: Python<'py>,
        heel_deg: &Bound<'py, PyAny>,
        wave_length_m: Option<f64>,
        wave_height_m: f64,
        crest_x_m: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let heels = floats(heel_deg, "heel_deg", MAX_HULL_POINTS)?;
        if let Some((i, h)) = heels.iter().enumerate().find(|(_, h)| h.abs() > 180.0) {
            return Err(value_error(format!(
                "heel_deg[{i}] = {h:?}: allowed [-180, 180] degrees"
            )));
        }
        let heels: Vec<f64> = heels.iter().map(|d| d.to_radians()).collect();
        let wave = match wave_length_m {
            Some(length_m) => Some(regular_wave(length_m, wave_height_m, crest_x_m)?),
            None => {
                non_negative("wave_height_m", wave_height_m)?;
                finite("crest_x_m", crest_x_m)?;
                if wave_height_m > 0.0 {
                    return Err(value_error(
                        "wave_height_m > 0 needs wave_length_m (None is calm water)",
                    ));
                }
                None
            }
        };
        let gz = py
            .detach(|| self.inner.gz_curve(&heels, wave.as_ref()))
            .map_err(hull_error)?;
        Ok(PyArray1::from_vec(py, gz))
    }

    /// GM in a regular wave for each crest position: the GM-in-waves curve (hydrostatic pressure under the wave profile).
    ///
    /// Parameters
    /// ----------
    /// wave_length_m : float
    ///     Wave length λ, m (> 0).
    /// wave_height_m : float
    ///     Wave height H, crest to trough, m (≥ 0).
    /// crest_x_m : array_like
    ///     Hull x of the crest, m, one per GM (at most ``MAX_HULL_POINTS``).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     GM, m, one per crest position.
    #[pyo3(text_signature = "($self, wave_length_m, wave_height_m, crest_x_m)")]
    fn gm_in_wave<'py>(
        &self,
        py: Python<'py>,
        wave_length_m: f64,
        wave_height_m: f64,
        crest_x_m: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let crests = floats(crest_x_m, "crest_x_m", MAX_HULL_POINTS)?;
        let wave = regular_wave(wave_length_m, wave_height_m, 0.0)?;
        let gm = py
            .detach(|| {
                crests
                    .iter()
                    .map(|&crest_x_m| self.inner.gm_m(Some(&RegularWave { crest_x_m, ..wave })))
                    .collect::<Result<Vec<f64>, _>>()
            })
            .map_err(hull_error)?;
        Ok(PyArray1::from_vec(py, gm))
    }

    /// ΔGM against the effective-wave elevation amidships (p2 Fig 4): for elevation a > 0 a
    /// wave of height 2a with a trough amidships, for a < 0 a crest amidships.
    ///
    /// Parameters
    /// ----------
    /// elevation_m : array_like
    ///     Effective elevation amidships a, m (> 0 trough, < 0 crest; at most
    ///     ``MAX_HULL_POINTS``).
    /// wave_length_m : float
    ///     Wave length λ, m (> 0; p2 uses Lpp).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     ΔGM = GM(wave) − GM(calm), m, one per elevation.
    #[pyo3(text_signature = "($self, elevation_m, wave_length_m)")]
    fn delta_gm_curve<'py>(
        &self,
        py: Python<'py>,
        elevation_m: &Bound<'py, PyAny>,
        wave_length_m: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let z = floats(elevation_m, "elevation_m", MAX_HULL_POINTS)?;
        positive("wave_length_m", wave_length_m)?;
        let curve = py
            .detach(|| self.inner.delta_gm_curve(&z, wave_length_m))
            .map_err(hull_error)?;
        Ok(PyArray1::from_vec(
            py,
            curve.into_iter().map(|(_, d)| d).collect(),
        ))
    }

    /// The roll model's restoring fitted from this hull the way p2 does (p2 eqs 18–19): γ of
    /// GZ/GM from 0° to 80° heel and ρ of ΔGM from −6 m to 6 m of effective elevation in
    /// waves of length Lpp.
    ///
    /// Parameters
    /// ----------
    /// rho_order : int, default 12
    ///     Number of terms ρ1 … ρN of the ΔGM polynomial.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``gm_m`` (calm GM, m), ``gamma`` (γ1, γ3, γ5, γ7, γ9 of GZ/GM, φ in rad), ``rho``
    ///     (ρ1 … ρN, m per m^k), and the samples fitted: ``heel_rad`` (rad), ``gz_m`` (m),
    ///     ``elevation_m`` (m) and ``delta_gm_m`` (m).
    #[pyo3(signature = (rho_order = 12), text_signature = "($self, rho_order=12)")]
    fn restoring_fit<'py>(
        &self,
        py: Python<'py>,
        rho_order: usize,
    ) -> PyResult<Bound<'py, PyDict>> {
        let sampling = RestoringSampling {
            rho_order,
            ..RestoringSampling::p2(self.inner.perpendiculars().lpp_m())
        };
        let fit = py
            .detach(|| self.inner.restoring_fit(&sampling))
            .map_err(hull_error)?;
        let d = PyDict::new(py);
        d.set_item("gm_m", fit.gm_m)?;
        d.set_item("gamma", fit.gamma().to_vec())?;
        d.set_item("rho", fit.rho_fit.coefficients.clone())?;
        d.set_item(
            "heel_rad",
            PyArray1::from_slice(py, &fit.sampling.heels_rad),
        )?;
        d.set_item("gz_m", PyArray1::from_slice(py, &fit.gz_m))?;
        d.set_item(
            "elevation_m",
            PyArray1::from_slice(py, &fit.sampling.elevations_m),
        )?;
        d.set_item("delta_gm_m", PyArray1::from_slice(py, &fit.delta_gm_m))?;
        Ok(d)
    }

    /// Lackenby's transformation of this hull (1950; hull crate ``lackenby_transform``):
    /// every section keeps its shape and moves along the length, the aft and fore bodies each
    /// by its own smooth shift, so that Cb and the LCB reach their targets at this hull's
    /// draught and perpendiculars. The new hull is loaded at the same draught, perpendiculars
    /// and water density, with this hull's KG unless `kg_m` or `gm_m` is given.
    ///
    /// Parameters
    /// ----------
    /// cb : float
    ///     Target block coefficient ∇/(Lpp B T), in (0, 1] and within what a shift of this
    ///     hull reaches (a ValueError names ``cb`` and the reachable range otherwise).
    /// lcb_from_ap_m : float, optional
    ///     Target LCB forward of the aft perpendicular, m; None keeps this hull's LCB/Lpp.
    /// parallel_middle_body_added_m : float, default 0.0
    ///     Parallel middle body to insert amidships, m (≥ 0; the hull must be prismatic where
    ///     it crosses amidships).
    /// kg_m : float, optional
    ///     KG of the new hull, m; give at most one of `kg_m` and `gm_m`.
    /// gm_m : float, optional
    ///     Calm-water GM of the new hull, m.
    ///
    /// Returns
    /// -------
    /// tuple of (LoadedHull, dict)
    ///     The transformed hull, and ``before`` and ``after`` (each ``cb``,
    ///     ``lcb_from_ap_m`` in m and ``volume_m3`` in m³) with ``shift``
    ///     (``amidships_x_m`` in m and, for ``aft`` and ``fore``, ``half_length_m`` in m,
    ///     ``a`` and ``b`` of δx = L_h (1 − ξ)(a + b ξ)).
    #[pyo3(signature = (cb, *, lcb_from_ap_m = None, parallel_middle_body_added_m = 0.0,
        kg_m = None, gm_m = None),
        text_signature = "($self, cb, *, lcb_from_ap_m=None, parallel_middle_body_added_m=0.0, kg_m=None, gm_m=None)")]
    fn transformed<'py>(
        &self,
        py: Python<'py>,
        cb: f64,
        lcb_from_ap_m: Option<f64>,
        parallel_middle_body_added_m: f64,
        kg_m: Option<f64>,
        gm_m: Option<f64>,
    ) -> PyResult<(Self, Bound<'py, PyDict>)> {
        let stability = match (kg_m, gm_m) {
            (None, None) => Stability::Kg {
                kg_m: self.inner.kg_m(),
            },
            (kg, gm) => Stability::from_kg_or_gm(kg, gm)
                .ok_or_else(|| value_error("kg_m, gm_m: give at most one"))?,
        };
        let target = FormTarget {
            cb,
            lcb_from_ap_m,
            parallel_middle_body_added_m,
        };
        let perp = self.inner.perpendiculars();
        let loading = Loading {
            draught_m: self.inner.particulars().draught_m,
            stability,
            rho_kg_m3: self.inner.rho_kg_m3(),
        };
        let (inner, (before, after, shift)) = py
            .detach(|| {
                let FormTransform {
                    hull,
                    shift,
                    before,
                    after,
                } = lackenby_transform(self.inner.hull(), perp, loading.draught_m, &target)?;
                Ok((loading.load(hull, perp)?, (before, after, shift)))
            })
            .map_err(hull_error)?;
        let d = PyDict::new(py);
        d.set_item("before", coefficients_dict(py, &before)?)?;
        d.set_item("after", coefficients_dict(py, &after)?)?;
        d.set_item("shift", shift_dict(py, &shift)?)?;
        let source = PathBuf::from(format!("{} (Lackenby to Cb {cb})", self.source.display()));
        Ok((Self { inner, source }, d))
    }

    /// "sections" (offsets) or "mesh".
    #[getter]
    fn kind(&self) -> &'static str {
        self.inner.hull().kind()
    }

    /// Length between perpendiculars, m.
    #[getter]
    fn lpp_m(&self) -> f64 {
        self.inner.perpendiculars().lpp_m()
    }

    fn __repr__(&self) -> String {
        let p = self.inner.particulars();
        format!(
            "LoadedHull(kind={:?}, source={:?}, lpp_m={}, draught_m={}, kg_m={:.4}, gm_m={:.4}, displacement_kg={:.6e})",
            self.inner.hull().kind(),
            self.source.display().to_string(),
            p.lpp_m,
            p.draught_m,
            self.inner.kg_m(),
            p.gm_m,
            p.displacement_kg
        )
    }
}
