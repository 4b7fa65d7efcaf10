//! # pararoll-assess
//!
//! The parametric-roll chain as a library, for the shells (CLI, reproduction, Python) to call
//! rather than re-implement. SI units; angles in radians; one-sided spectra.
//!
//! ## Contents
//! - [`RollShip`]: what the roll model of p2 eqs 18–21 needs of a ship.
//! - [`threshold_map`]: the significant wave height at which roll turns mean-square unstable,
//!   against mean period and speed, from the moment system's growth rate about the upright
//!   state ([`ThresholdMapSpec`] → [`ThresholdCell`]s).
//!
//! ```
//! use pararoll_assess::{RollShip, ThresholdMapSpec, threshold_map};
//! let ship = RollShip {
//!     lpp_m: 262.0, gm_m: 1.965, roll_period_s: 25.1, beta1_per_s: 3.64e-3, beta3_s_per_rad2: 4.25,
//!     gamma: [0.922, 2.717, -4.768, 2.326, -0.390], rho: vec![0.507, 0.037, -0.0095, -0.0031],
//! };
//! let spec = ThresholdMapSpec { closure_order: 2, ..ThresholdMapSpec::new(ship, vec![10.0], vec![0.0]) };
//! let cells = threshold_map(&spec, None)?;
//! assert!(cells[0].hs_threshold_m.unwrap() > 0.5);
//! # Ok::<(), pararoll_assess::AssessError>(())
//! ```
#![deny(missing_docs)]
#![doc(test(attr(deny(warnings))))]

mod error;
mod roll_ship;
mod threshold_map;

pub use error::AssessError;
pub use roll_ship::RollShip;
pub use threshold_map::{ThresholdCell, ThresholdMapSpec, threshold_map};
