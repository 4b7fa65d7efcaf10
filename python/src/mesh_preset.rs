//! `pararoll.MeshPreset`: a published hull's mesh file with its frame, scale and particulars
//! (``pararoll.DTC``), and the C11-class hull made from it by Lackenby's transformation.

use std::path::PathBuf;

use pararoll_hull::{Axis, C11Particulars, DtcParticulars, HullGeometry, MeshOptions};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arguments::{finite, positive};
use crate::errors::hull_error;
use crate::hull::{LoadedHull, shift_dict};

/// `x`, `-y`, … as `MeshOptions::axes` reads them.
fn axis_text(a: Axis) -> &'static str {
    match a {
        Axis::X => "x",
        Axis::Y => "y",
        Axis::Z => "z",
        Axis::NegX => "-x",
        Axis::NegY => "-y",
        Axis::NegZ => "-z",
    }
}

/// How a published hull's mesh file is read at full scale, with its particulars: the frame
/// and scale to pass to ``LoadedHull`` (``mesh_kwargs()``) and the perpendiculars and design
/// draught that go with them. ``pararoll.DTC`` is the Duisburg Test Case
/// (``data/dtc/DTC-scaled.stl.gz``, el Moctar, Shigunov & Zorn 2012).
///
/// Attributes
/// ----------
/// name : str
///     The hull's name.
/// mesh_axes : str
///     Which file axis becomes the hull's x (forward), y (to port) and z (up), e.g. "x,y,z".
/// mesh_scale : tuple of float
///     Scale of each hull axis, file units → m.
/// mesh_origin_m : tuple of float
///     Hull-frame point (after scaling), m, that becomes the origin.
/// lpp_m : float
///     Length between perpendiculars, m.
/// ap_x_m : float
///     x of the aft perpendicular, m.
/// beam_m : float
///     Beam, m.
/// draught_m : float
///     Design draught, m.
/// volume_m3 : float
///     Displaced volume at the design draught, m³ (published).
/// cb : float
///     Block coefficient ∇/(Lpp B T) (published).
#[pyclass(module = "pararoll", frozen, get_all)]
#[derive(Debug, Clone)]
pub struct MeshPreset {
    pub(crate) name: String,
    pub(crate) mesh_axes: String,
    pub(crate) mesh_scale: (f64, f64, f64),
    pub(crate) mesh_origin_m: (f64, f64, f64),
    pub(crate) lpp_m: f64,
    pub(crate) ap_x_m: f64,
    pub(crate) beam_m: f64,
    pub(crate) draught_m: f64,
    pub(crate) volume_m3: f64,
    pub(crate) cb: f64,
}

impl MeshPreset {
    /// The DTC's published particulars and the frame of its mesh (hull crate).
    pub fn dtc() -> Self {
        let p = DtcParticulars::PUBLISHED;
        let o = p.mesh_options();
        let perp = p.perpendiculars();
        Self {
            name: "DTC".into(),
            mesh_axes: o.axes.map(axis_text).join(","),
            mesh_scale: o.scale.into(),
            mesh_origin_m: o.origin_m.into(),
            lpp_m: p.lpp_m,
            ap_x_m: perp.aft_x_m(),
            beam_m: p.beam_m,
            draught_m: p.draught_m,
            volume_m3: p.volume_m3,
            cb: p.cb,
        }
    }
}

#[pymethods]
impl MeshPreset {
    /// The keyword arguments of ``LoadedHull`` that read the mesh in this frame.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``mesh_axes``, ``mesh_scale`` (3 factors) and ``mesh_origin_m`` (m).
    #[pyo3(text_signature = "($self)")]
    fn mesh_kwargs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("mesh_axes", &self.mesh_axes)?;
        d.set_item("mesh_scale", self.mesh_scale)?;
        d.set_item("mesh_origin_m", self.mesh_origin_m)?;
        Ok(d)
    }

    /// A sister hull from the same lines stretched affinely (x by Lpp, y by beam, z by
    /// draught), as the reproduction builds p2's C11-class ship from the DTC. Coefficients of
    /// form (Cb) are kept; the volume scales with the three ratios.
    ///
    /// Parameters
    /// ----------
    /// lpp_m : float
    ///     Target length between perpendiculars, m (> 0).
    /// beam_m : float
    ///     Target beam, m (> 0).
    /// draught_m : float
    ///     Target design draught, m (> 0).
    ///
    /// Returns
    /// -------
    /// MeshPreset
    ///     The stretched preset (per-axis ``mesh_scale``).
    #[pyo3(text_signature = "($self, lpp_m, beam_m, draught_m)")]
    fn scaled_to(&self, lpp_m: f64, beam_m: f64, draught_m: f64) -> PyResult<Self> {
        let rx = positive("lpp_m", lpp_m)? / self.lpp_m;
        let ry = positive("beam_m", beam_m)? / self.beam_m;
        let rz = positive("draught_m", draught_m)? / self.draught_m;
        let (sx, sy, sz) = self.mesh_scale;
        let (ox, oy, oz) = self.mesh_origin_m;
        Ok(Self {
            name: format!("{} scaled to {lpp_m} × {beam_m} × {draught_m} m", self.name),
            mesh_axes: self.mesh_axes.clone(),
            mesh_scale: (sx * rx, sy * ry, sz * rz),
            mesh_origin_m: (ox * rx, oy * ry, oz * rz),
            lpp_m,
            ap_x_m: self.ap_x_m * rx,
            beam_m,
            draught_m,
            volume_m3: self.volume_m3 * rx * ry * rz,
            cb: self.cb,
        })
    }

    /// A sister hull of another fullness, as ``DtcParticulars::transformed_to`` (hull crate)
    /// builds p2's C11-class ship from the DTC: the preset's lines transformed by Lackenby's
    /// method (1950) to `cb` at the preset's design draught, keeping its LCB/Lpp and midship
    /// section, then stretched affinely to `lpp_m`, `beam_m` and `draught_m` (which keeps Cb
    /// and LCB/Lpp) and loaded to `gm_m` in sea water (1025 kg/m³). The hull's AP is at x = 0.
    ///
    /// Parameters
    /// ----------
    /// mesh : str or os.PathLike
    ///     The preset's mesh file (the DTC's is ``data/dtc/DTC-scaled.stl.gz``).
    /// lpp_m : float
    ///     Target length between perpendiculars, m (> 0).
    /// beam_m : float
    ///     Target beam, m (> 0).
    /// draught_m : float
    ///     Target design draught, m (> 0).
    /// cb : float
    ///     Target block coefficient, in (0, 1] and within what the lines reach (a ValueError
    ///     names ``cb`` and the reachable range otherwise).
    /// gm_m : float
    ///     Calm-water metacentric height, m.
    ///
    /// Returns
    /// -------
    /// tuple of (LoadedHull, dict)
    ///     The loaded hull, and the shift in the preset's frame: ``amidships_x_m`` (m) and,
    ///     for ``aft`` and ``fore``, ``half_length_m`` (m), ``a`` and ``b`` of
    ///     δx = L_h (1 − ξ)(a + b ξ).
    #[pyo3(text_signature = "($self, mesh, lpp_m, beam_m, draught_m, cb, gm_m)")]
    #[allow(clippy::too_many_arguments)]
    fn transformed_to<'py>(
        &self,
        py: Python<'py>,
        mesh: PathBuf,
        lpp_m: f64,
        beam_m: f64,
        draught_m: f64,
        cb: f64,
        gm_m: f64,
    ) -> PyResult<(LoadedHull, Bound<'py, PyDict>)> {
        let target = C11Particulars {
            lpp_m: positive("lpp_m", lpp_m)?,
            beam_m: positive("beam_m", beam_m)?,
            // Not used by `transformed_to`.
            depth_m: f64::NAN,
            draught_m: positive("draught_m", draught_m)?,
            cb: finite("cb", cb)?,
            gm_m: finite("gm_m", gm_m)?,
        };
        // The preset's lines with its AP moved to x = 0, the frame `DtcParticulars` uses.
        let (sx, sy, sz) = self.mesh_scale;
        let (ox, oy, oz) = self.mesh_origin_m;
        let options = MeshOptions {
            axes: Axis::parse_triple(&self.mesh_axes).map_err(hull_error)?,
            scale: [sx, sy, sz],
            origin_m: [ox + self.ap_x_m, oy, oz],
        };
        let lines = DtcParticulars {
            lpp_m: self.lpp_m,
            beam_m: self.beam_m,
            draught_m: self.draught_m,
            volume_m3: self.volume_m3,
            cb: self.cb,
            mesh_scale: sx,
        };
        let source = mesh.clone();
        let built = py.detach(move || {
            let HullGeometry::Mesh(m) =
                HullGeometry::read_with(None, Some(&mesh), &options, "mesh", |p| std::fs::read(p))?
            else {
                unreachable!("a mesh path reads as a mesh");
            };
            lines.transformed_to(&m, &target)
        });
        let (ship, shift) = built.map_err(hull_error)?;
        // The same hull behind the geometry the class holds.
        let inner = pararoll_hull::LoadedHull::with_gm(
            HullGeometry::Mesh(ship.hull().clone()),
            ship.perpendiculars(),
            ship.particulars().draught_m,
            gm_m,
            ship.rho_kg_m3(),
        )
        .map_err(hull_error)?;
        Ok((LoadedHull { inner, source }, shift_dict(py, &shift)?))
    }

    fn __repr__(&self) -> String {
        format!(
            "MeshPreset(name={:?}, mesh_axes={:?}, mesh_scale={:?}, mesh_origin_m={:?}, lpp_m={}, ap_x_m={}, beam_m={}, draught_m={})",
            self.name,
            self.mesh_axes,
            self.mesh_scale,
            self.mesh_origin_m,
            self.lpp_m,
            self.ap_x_m,
            self.beam_m,
            self.draught_m
        )
    }
}
