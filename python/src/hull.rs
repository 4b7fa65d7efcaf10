//! `pararoll.LoadedHull`: a hull from offsets (CSV) or a mesh (STL) loaded to a draught and
//! KG or GM (hull crate): particulars, GZ, GM in a regular wave (Froude–Krylov), the ΔGM curve
//! of p2 Fig 4 and the restoring polynomials γ and ρ of p2 eqs 18–19.

use std::path::PathBuf;

use numpy::{PyArray1, PyReadonlyArray1};
use pararoll_hull::{
    Axis, HullGeometry, Loading, MeshOptions, Perpendiculars, RegularWave, RestoringSampling,
    Stability,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{hull_error, value_error};
use crate::spectrum::values;

/// A hull in sea water at a draught, with its centre of gravity.
#[pyclass(module = "pararoll", frozen)]
#[derive(Debug)]
pub struct LoadedHull {
    inner: pararoll_hull::LoadedHull<HullGeometry>,
}

#[pymethods]
impl LoadedHull {
    /// Reads `offsets` (CSV of x_m, z_m, half_breadth_m, docs/hull.md) or `mesh` (STL, ASCII
    /// or binary, optionally gzip; `mesh_axes` such as "x,-y,z", `mesh_scale` file units → m,
    /// one factor or three, `mesh_origin_m`), and loads it: draught `draught_m` (m), and either
    /// `kg_m` or `gm_m` (m); perpendiculars from `ap_x_m` over `lpp_m` (m); sea water
    /// `rho_kg_m3`.
    #[new]
    #[pyo3(signature = (*, lpp_m, draught_m, offsets = None, mesh = None, kg_m = None, gm_m = None,
        ap_x_m = 0.0, mesh_axes = "x,y,z", mesh_scale = vec![1.0], mesh_origin_m = [0.0; 3],
        rho_kg_m3 = 1025.0))]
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
        mesh_scale: Vec<f64>,
        mesh_origin_m: [f64; 3],
        rho_kg_m3: f64,
    ) -> PyResult<Self> {
        let scale = match mesh_scale[..] {
            [s] => [s; 3],
            [x, y, z] => [x, y, z],
            _ => {
                return Err(value_error(format!(
                    "mesh_scale has {} values: allowed one factor or three (x, y, z)",
                    mesh_scale.len()
                )));
            }
        };
        let options = MeshOptions {
            axes: Axis::parse_triple(mesh_axes).map_err(hull_error)?,
            scale,
            origin_m: mesh_origin_m,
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
        let loaded = py.detach(move || {
            let hull = HullGeometry::read(
                offsets.as_deref(),
                mesh.as_deref(),
                &options,
                "offsets, mesh",
            )?;
            loading.load(hull, perp)
        });
        Ok(Self {
            inner: loaded.map_err(hull_error)?,
        })
    }

    /// Calm-water particulars: draught, volume, displacement, LCB, KB, waterplane area and
    /// inertia, BM, KM, KG, GM, Cb, Lpp, beam (SI units, names with their units).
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

    /// GZ (m) at heel angles `heel_deg` (deg), with free sinkage and trim, in calm water or in
    /// a regular wave of length `wave_length_m`, height `wave_height_m` with its crest at
    /// `crest_x_m` (hull x, m).
    #[pyo3(signature = (heel_deg, wave_length_m = None, wave_height_m = 0.0, crest_x_m = 0.0))]
    fn gz_curve<'py>(
        &self,
        py: Python<'py>,
        heel_deg: PyReadonlyArray1<'_, f64>,
        wave_length_m: Option<f64>,
        wave_height_m: f64,
        crest_x_m: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let heels: Vec<f64> = values(&heel_deg).iter().map(|d| d.to_radians()).collect();
        let wave = wave_length_m.map(|length_m| RegularWave {
            length_m,
            height_m: wave_height_m,
            crest_x_m,
        });
        let gz = py
            .detach(|| self.inner.gz_curve(&heels, wave.as_ref()))
            .map_err(hull_error)?;
        Ok(PyArray1::from_vec(py, gz))
    }

    /// GM (m) in a regular wave of length `wave_length_m` (m) and height `wave_height_m` (m)
    /// for each crest position in `crest_x_m` (hull x, m): the GM-in-waves curve.
    fn gm_in_wave<'py>(
        &self,
        py: Python<'py>,
        wave_length_m: f64,
        wave_height_m: f64,
        crest_x_m: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let crests = values(&crest_x_m);
        let gm = py
            .detach(|| {
                crests
                    .iter()
                    .map(|&crest_x_m| {
                        self.inner.gm_m(Some(&RegularWave {
                            length_m: wave_length_m,
                            height_m: wave_height_m,
                            crest_x_m,
                        }))
                    })
                    .collect::<Result<Vec<f64>, _>>()
            })
            .map_err(hull_error)?;
        Ok(PyArray1::from_vec(py, gm))
    }

    /// ΔGM (m) against the effective-wave elevation amidships `elevation_m` (m; > 0 a trough
    /// amidships, < 0 a crest) for waves of length `wave_length_m` (p2 Fig 4).
    fn delta_gm_curve<'py>(
        &self,
        py: Python<'py>,
        elevation_m: PyReadonlyArray1<'_, f64>,
        wave_length_m: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let z = values(&elevation_m);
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
    /// waves of length Lpp, with `rho_order`
    /// terms. Returns a dict with `gm_m`, `gamma` (5), `rho`, the sampled `heel_rad`, `gz_m`,
    /// `elevation_m` and `delta_gm_m`.
    #[pyo3(signature = (rho_order = 12))]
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

    /// "sections" or "mesh".
    #[getter]
    fn kind(&self) -> &'static str {
        self.inner.hull().kind()
    }
}
