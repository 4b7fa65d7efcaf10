//! Pieces of the `pararoll` command line that `cargo xtask` shares: charts rendered to SVG and
//! PNG with embedded fonts. The science lives in the layer crates; this library only draws.

#![deny(missing_docs)]

pub mod chart;
