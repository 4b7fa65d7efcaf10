//! # pararoll-hull
//!
//! Hydrostatics of a hull for parametric-roll models, from offsets (sections) or a closed
//! triangle mesh (STL): calm-water particulars and GZ with free sinkage and trim, GM in regular
//! waves by hydrostatic pressure under the wave profile (no e^{kz} decay, so not the
//! Froude–Krylov pressure), ΔGM
//! against the effective-wave elevation amidships (p2 Fig 4), and the polynomial fits the roll
//! model takes (γ_n of p2 eq 18, ρ_n of eq 19). SI units; heel in radians, positive to
//! starboard; x forward along the hull's axis, z up from the baseline.
//!
//! ## Contents
//! - Geometry: [`HullOffsets`] ([`Station`]s of (z, half-breadth), CSV in and out) and
//!   [`HullMesh`] (STL in, [`MeshOptions`] for axes, scale and origin, validated; sliced to
//!   offsets by [`HullMesh::to_offsets`], written as binary STL by [`HullMesh::to_stl_bytes`]);
//!   [`HullGeometry`] holds either.
//! - One interface, [`Hydrostatics`] ([`FreeSurface`] → [`Immersion`], [`Waterplane`]), and
//!   on it [`LoadedHull`]: [`Particulars`], [`LoadedHull::gz_m`], [`LoadedHull::gz_curve`],
//!   [`LoadedHull::gm_m`] in a [`RegularWave`], [`LoadedHull::delta_gm_curve`], with
//!   [`Perpendiculars`] given explicitly. Loading checks the hull's geometry first (Lpp and
//!   the perpendiculars against its extent, the keel against the baseline, the draught
//!   against the depth, LCB, Cb and beam against physical ranges, port–starboard symmetry:
//!   [`HullError::AgainstGeometry`], [`HullError::Asymmetric`]); waves are limited to
//!   [`MAX_WAVE_STEEPNESS`].
//! - Fits: [`fit_gz_over_gm`] (γ of p2 eq 18 with γ1 = 1), [`fit_odd_polynomial`], [`fit_polynomial_without_constant`] (at most
//!   [`MAX_FIT_TERMS`] terms), and the roll model's
//!   restoring from a loaded hull, [`LoadedHull::restoring_fit`] ([`RestoringSampling`] →
//!   [`RestoringFit`]).
//! - Scans, their grids checked where they enter: [`LoadedHull::gz_scan`] (a [`HeelGrid`] →
//!   [`GzScan`], with [`GzScan::gamma_fit`]) and [`LoadedHull::gm_wave_scan`] (a
//!   [`GmWaveSampling`] → [`GmWaveScan`]: GM against crest position over one wave length,
//!   ΔGM against elevation and its fit ρ), what `pararoll hull gz` and `hull gm-wave` print.
//! - Form variation: [`lackenby_transform`] moves sections along the length to a target Cb
//!   and LCB ([`FormTarget`]), on offsets or a mesh ([`ShiftSections`]); affine scaling is
//!   [`HullMesh::scaled`].
//! - Real lines: [`DtcParticulars`] (the DTC container ship and sisters scaled from it).
//! - [`c11_standin`]: a synthetic hull meeting the C11's published particulars;
//!   unrepresentative (GM rises on a crest), kept as a test case.
//!
//! ```
//! use pararoll_hull::{HullOffsets, LoadedHull, Perpendiculars, Station};
//! // A 100 m × 20 m box barge at 4 m draught with KG 6 m: GM = T/2 + B²/(12 T) − KG.
//! let stations = (0..=10)
//!     .map(|i| Station { x_m: 10.0 * f64::from(i), points: vec![(0.0, 10.0), (10.0, 10.0)] })
//!     .collect();
//! let hull = HullOffsets::new(stations)?;
//! let ship = LoadedHull::new(hull, Perpendiculars::new(0.0, 100.0)?, 4.0, 6.0, 1025.0)?;
//! assert!((ship.particulars().gm_m - (2.0 + 400.0 / 48.0 - 6.0)).abs() < 1e-9);
//! # Ok::<(), pararoll_hull::HullError>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod c11_standin;
mod dtc;
mod error;
mod fit;
mod form_transform;
mod froude_krylov;
mod gm_wave_scan;
mod gz_scan;
mod hull_file;
mod hull_geometry;
mod hydrostatics;
mod loaded_hull;
mod loading;
mod loading_checks;
mod mesh;
mod mesh_hydrostatics;
mod offsets;
mod polygon;
mod restoring_fit;
mod section_hydrostatics;
mod slicing;
mod stl;
mod stl_write;

pub use c11_standin::{C11Particulars, c11_standin};
pub use dtc::DtcParticulars;
pub use error::{Axis, HullError, MeshError};
pub use fit::{
    MAX_FIT_TERMS, PolynomialFit, fit_gz_over_gm, fit_odd_polynomial,
    fit_polynomial_without_constant,
};
pub use form_transform::{
    FormCoefficients, FormTarget, FormTransform, HalfBodyShift, MIN_SPACING_RATIO, SectionShift,
    ShiftSections, lackenby_transform,
};
pub use gm_wave_scan::{GM_WAVE_SCAN_POINTS, GmWaveSampling, GmWaveScan};
pub use gz_scan::{GzScan, HeelGrid, MAX_GRID_HEEL_DEG};
pub use hull_file::HullSource;
pub use hull_geometry::HullGeometry;
pub use hydrostatics::{FreeSurface, Hydrostatics, Immersion, Particulars, Waterplane};
pub use loaded_hull::{
    GM_PROBE_HEEL_DEG, LoadedHull, MAX_CURVE_POINTS, MAX_WAVE_STEEPNESS, Perpendiculars,
    RegularWave,
};
pub use loading::{Loading, Stability};
pub use mesh::{HullMesh, MeshOptions};
pub use offsets::{HullOffsets, Station};
pub use restoring_fit::{RestoringFit, RestoringSampling};
