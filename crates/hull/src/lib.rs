//! # pararoll-hull
//!
//! Hydrostatics from hull offsets for parametric-roll models: calm-water particulars and GZ
//! with free sinkage and trim, GM in regular waves under the Froude–Krylov (hydrostatic
//! pressure under the wave profile) assumption, ΔGM against the effective-wave elevation
//! amidships (p2 Fig 4), and the polynomial fits the roll model takes (γ_n of p2 eq 18, ρ_n of
//! eq 19). SI units; heel in radians, positive to starboard; x along the station axis.
//!
//! ## Contents
//! - [`HullOffsets`] ([`Station`]s of (z, half-breadth), CSV in and out).
//! - [`LoadedHull`]: [`Particulars`], [`LoadedHull::gz_m`], [`LoadedHull::gz_curve`],
//!   [`LoadedHull::gm_m`] in a [`RegularWave`], [`LoadedHull::delta_gm_curve`].
//! - Fits: [`fit_odd_polynomial`], [`fit_polynomial_without_constant`].
//! - [`c11_standin`]: a hull meeting the C11's published particulars (not the C11 hull).
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod c11_standin;
mod error;
mod fit;
mod hydrostatics;
mod loaded_hull;
mod offsets;
mod polygon;

pub use c11_standin::{C11Particulars, c11_standin};
pub use error::HullError;
pub use fit::{PolynomialFit, fit_odd_polynomial, fit_polynomial_without_constant};
pub use hydrostatics::Particulars;
pub use loaded_hull::{GM_PROBE_HEEL_DEG, LoadedHull, RegularWave};
pub use offsets::{HullOffsets, Station};
