//! Pieces of the `pararoll` command line that `cargo xtask` shares: charts rendered to SVG and
//! PNG with embedded fonts, and the roll histogram behind the roll-PDF figures. The science
//! lives in the layer crates; this library only counts and draws.

#![deny(missing_docs)]

pub mod chart;
pub mod roll_histogram;
