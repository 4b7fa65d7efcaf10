//! Pieces of the `pararoll` command line that `cargo xtask` shares: charts rendered to SVG and
//! PNG with embedded fonts, and output directories written atomically (a failed run leaves
//! earlier output untouched). The science lives in the layer crates; this library only draws.

#![deny(missing_docs)]

pub mod chart;
pub mod staged_dir;
