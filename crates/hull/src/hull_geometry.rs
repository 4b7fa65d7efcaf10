//! A hull geometry chosen at run time: offsets or a mesh, behind the one interface.

use crate::hydrostatics::{FreeSurface, Hydrostatics, Immersion, Waterplane};
use crate::mesh::HullMesh;
use crate::offsets::HullOffsets;

/// Either geometry, for callers that learn which from their input (a CSV of offsets or an STL
/// mesh). Every [`Hydrostatics`] method forwards to the one it holds.
#[derive(Debug, Clone, PartialEq)]
pub enum HullGeometry {
    /// Transverse sections.
    Sections(HullOffsets),
    /// A closed triangle mesh.
    Mesh(HullMesh),
}

impl HullGeometry {
    /// "sections" or "mesh".
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Sections(_) => "sections",
            Self::Mesh(_) => "mesh",
        }
    }
}

impl Hydrostatics for HullGeometry {
    fn x_extent_m(&self) -> (f64, f64) {
        match self {
            Self::Sections(h) => h.x_extent_m(),
            Self::Mesh(h) => h.x_extent_m(),
        }
    }
    fn lowest_top_m(&self) -> f64 {
        match self {
            Self::Sections(h) => h.lowest_top_m(),
            Self::Mesh(h) => h.lowest_top_m(),
        }
    }
    fn keel_m(&self) -> f64 {
        match self {
            Self::Sections(h) => h.keel_m(),
            Self::Mesh(h) => h.keel_m(),
        }
    }
    fn immersion(&self, surface: &FreeSurface) -> Immersion {
        match self {
            Self::Sections(h) => h.immersion(surface),
            Self::Mesh(h) => h.immersion(surface),
        }
    }
    fn waterplane(&self, draught_m: f64) -> Waterplane {
        match self {
            Self::Sections(h) => h.waterplane(draught_m),
            Self::Mesh(h) => h.waterplane(draught_m),
        }
    }
}
