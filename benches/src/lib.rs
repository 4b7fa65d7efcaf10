//! Criterion benches live in `benches/benches/`. This library holds the systems they share
//! with `cargo xtask bench`, so that both measure the same thing.

use pararoll_filter::{FilterError, LinearFilter};
use pararoll_ship::{GmVariation, Restoring, RollModel, ShipError};

/// The roll + filter system (p2 eq 20) of the SDE benchmarks: p2's Table 1 filter and
/// damping, T = 25.1 s and GM = 1.965 m (p2 Table 3), an illustrative softening GZ and a
/// 12-term ΔGM polynomial (p2 eq 19's length).
///
/// # Errors
/// Never for these constants; the types are those of the constructors.
pub fn roll_filter_system() -> Result<(LinearFilter, RollModel), SystemError> {
    let filter = LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459)?;
    let model = RollModel::new(
        3.64e-3,
        4.25,
        std::f64::consts::TAU / 25.1,
        1.965,
        Restoring::OddPolynomial([1.0, -0.35, 0.05, -0.003, 0.0001]),
        GmVariation::Polynomial(vec![
            0.35, 0.02, -0.01, 1e-3, -1e-4, 1e-5, -1e-6, 1e-7, -1e-8, 1e-9, -1e-10, 1e-11,
        ]),
    )?;
    Ok((filter, model))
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
}
