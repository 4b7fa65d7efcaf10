//! Pieces of the `pararoll` command line that `cargo xtask` shares: charts rendered to SVG and
//! PNG with embedded fonts, the roll histogram behind the roll-PDF figures, and output
//! directories written atomically (a failed run leaves earlier output untouched). The science
//! lives in the layer crates; this library only counts and draws.

#![deny(missing_docs)]

pub mod chart;
pub mod roll_histogram;
pub mod staged_dir;
