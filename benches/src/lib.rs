//! Criterion benches live in `benches/benches/`. This library holds the systems they share
//! with `cargo xtask bench`, so that both measure the same thing.

use pararoll_filter::{FilterError, LinearFilter};
use pararoll_ship::{RollFilterCoefficients, RollModel, ShipError};

/// The roll + filter system (p2 eq 20) of the SDE benchmarks, `benches/roll_filter_system.toml`
/// (read by `cargo xtask bench` too): p2's Table 1 filter and damping, T = 25.1 s and
/// GM = 1.965 m (p2 Table 3), an illustrative softening GZ and a 12-term ΔGM polynomial
/// (p2 eq 19's length).
///
/// # Errors
/// Never for the committed file; the types are those of the parser and the constructors.
pub fn roll_filter_system() -> Result<(LinearFilter, RollModel), SystemError> {
    #[derive(serde::Deserialize)]
    struct File {
        roll_filter: RollFilterCoefficients,
    }
    let c = toml::from_str::<File>(include_str!("../roll_filter_system.toml"))?.roll_filter;
    Ok((LinearFilter::new(c.alpha.clone(), c.k)?, c.model().clone()))
}

/// Why [`roll_filter_system`] could not be built.
#[derive(Debug, thiserror::Error)]
pub enum SystemError {
    /// The filter.
    #[error(transparent)]
    Filter(#[from] FilterError),
    /// The roll model.
    #[error(transparent)]
    Ship(#[from] ShipError),
    /// The TOML file.
    #[error(transparent)]
    Toml(#[from] toml::de::Error),
}
