//! Pieces of the `pararoll` command line that `cargo xtask` shares: charts rendered to SVG and
//! PNG with embedded fonts, and output directories written atomically (a failed run leaves
//! earlier output untouched). The science lives in the layer crates; this library only draws.
//!
//! ## Example
//!
//! ```
//! use pararoll_cli::staged_dir::StagedDir;
//! let out = std::env::temp_dir().join(format!("pararoll-doc-{}", std::process::id()));
//! let staged = StagedDir::new(&out)?;
//! std::fs::write(staged.path().join("result.json"), "{}")?;
//! assert!(!out.exists()); // nothing appears before the commit
//! staged.commit()?;
//! assert!(out.join("result.json").is_file());
//! std::fs::remove_dir_all(&out)?;
//! # Ok::<(), anyhow::Error>(())
//! ```

#![deny(missing_docs)]

pub mod chart;
pub mod staged_dir;
