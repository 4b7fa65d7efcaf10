//! The Duisburg Test Case (DTC) post-Panamax container ship: its published particulars, the
//! axes of its public bare-hull mesh, and sister hulls from its lines: scaled affinely, or
//! first transformed to another block coefficient (Lackenby) and then scaled.

use crate::form_transform::{FormTarget, SectionShift, lackenby_transform};
use crate::mesh::{HullMesh, MeshOptions};
use crate::{C11Particulars, HullError, LoadedHull, Perpendiculars};
use pararoll_numeric::SEA_WATER_DENSITY_KG_M3;

/// Published full-scale particulars of the DTC (el Moctar, Shigunov & Zorn 2012, Ship
/// Technology Research 59(3)) and the frame of its mesh (`data/dtc/DTC-scaled.stl.gz`, from
/// the OpenFOAM tutorials): model scale, x forward with the aft perpendicular at x = 0, y
/// athwartships, z up from the keel, metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DtcParticulars {
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Beam, m.
    pub beam_m: f64,
    /// Design draught, m.
    pub draught_m: f64,
    /// Displaced volume at the design draught, m³.
    pub volume_m3: f64,
    /// Block coefficient ∇/(Lpp B T).
    pub cb: f64,
    /// Model scale of the mesh (full = model × this).
    pub mesh_scale: f64,
}

impl DtcParticulars {
    /// The published values.
    pub const PUBLISHED: Self = Self {
        lpp_m: 355.0,
        beam_m: 51.0,
        draught_m: 14.5,
        volume_m3: 173_467.0,
        cb: 0.661,
        mesh_scale: 59.407,
    };

    /// Options that read the model-scale mesh at full scale (AP stays at x = 0).
    pub fn mesh_options(&self) -> MeshOptions {
        MeshOptions::uniform_scale(self.mesh_scale)
    }

    /// The perpendiculars at full scale: AP at x = 0, Lpp.
    pub fn perpendiculars(&self) -> Perpendiculars {
        Perpendiculars::new(0.0, self.lpp_m).expect("published Lpp is positive")
    }

    /// The full-scale DTC at its design draught loaded to calm-water GM `gm_m` (m), ρ =
    /// 1025 kg/m³. `mesh` is the DTC read with [`DtcParticulars::mesh_options`].
    ///
    /// # Errors
    /// As [`LoadedHull::with_gm`].
    pub fn loaded(&self, mesh: HullMesh, gm_m: f64) -> Result<LoadedHull<HullMesh>, HullError> {
        LoadedHull::with_gm(
            mesh,
            self.perpendiculars(),
            self.draught_m,
            gm_m,
            SEA_WATER_DENSITY_KG_M3,
        )
    }

    /// A sister hull from the DTC's lines, stretched affinely (x by Lpp, y by B, z by T) to
    /// `target`'s Lpp, beam and draught and loaded to its GM at its draught, ρ = 1025 kg/m³.
    /// Cb stays the DTC's (0.661): an affine stretch keeps every coefficient of form. `mesh`
    /// is the full-scale DTC ([`DtcParticulars::mesh_options`]).
    ///
    /// # Errors
    /// As [`HullMesh::scaled`] and [`LoadedHull::with_gm`].
    pub fn scaled_to(
        &self,
        mesh: &HullMesh,
        target: &C11Particulars,
    ) -> Result<LoadedHull<HullMesh>, HullError> {
        let scaled = mesh.scaled([
            target.lpp_m / self.lpp_m,
            target.beam_m / self.beam_m,
            target.draught_m / self.draught_m,
        ])?;
        LoadedHull::with_gm(
            scaled,
            Perpendiculars::new(0.0, target.lpp_m)?,
            target.draught_m,
            target.gm_m,
            SEA_WATER_DENSITY_KG_M3,
        )
    }

    /// A sister hull of another fullness: the DTC's lines transformed by Lackenby's method
    /// ([`lackenby_transform`]) to `target.cb` at the DTC's design draught, keeping the DTC's
    /// LCB/Lpp and its midship section, then stretched affinely to `target`'s Lpp, beam and
    /// draught (which keeps Cb and LCB/Lpp) and loaded to its GM, ρ = 1025 kg/m³. This is
    /// how the C11-class hull is built (docs/hull.md): the C11's own lines are not public,
    /// and its LCB is not published, so the DTC's LCB/Lpp stands in. `mesh` is the full-scale
    /// DTC ([`DtcParticulars::mesh_options`]). Also returns the shift, in the DTC's axes.
    ///
    /// # Errors
    /// As [`lackenby_transform`] (e.g. a Cb the DTC's lines cannot reach), [`HullMesh::scaled`]
    /// and [`LoadedHull::with_gm`].
    pub fn transformed_to(
        &self,
        mesh: &HullMesh,
        target: &C11Particulars,
    ) -> Result<(LoadedHull<HullMesh>, SectionShift), HullError> {
        let transform = lackenby_transform(
            mesh,
            self.perpendiculars(),
            self.draught_m,
            &FormTarget::block_coefficient(target.cb),
        )?;
        let scaled = transform.hull.scaled([
            target.lpp_m / self.lpp_m,
            target.beam_m / self.beam_m,
            target.draught_m / self.draught_m,
        ])?;
        let ship = LoadedHull::with_gm(
            scaled,
            Perpendiculars::new(0.0, target.lpp_m)?,
            target.draught_m,
            target.gm_m,
            SEA_WATER_DENSITY_KG_M3,
        )?;
        Ok((ship, transform.shift))
    }
}
