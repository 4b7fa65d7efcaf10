//! Running a roll model to a diagnosed outcome: survived, exceeded a threshold, or capsized.

use std::ops::ControlFlow;

use pararoll_integrate::{IntegrateError, OdeSystem, rk4_integrate};

use crate::ShipError;

/// How a realisation ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RollOutcome {
    /// Reached the end time with |φ| below the threshold; the largest |φ|, rad.
    Survived {
        /// Largest |roll|, rad.
        max_roll_rad: f64,
    },
    /// |φ| reached the threshold at this time.
    ExceededThreshold {
        /// Time of the first exceedance, s.
        t_s: f64,
    },
    /// |φ| passed the vanishing angle of the GZ curve, or the state blew up (never NaN).
    Capsized {
        /// Time of capsize, s.
        t_s: f64,
    },
}

/// Integrates a roll system whose first state is φ (rad) with RK4 at `dt_s` up to `t_end_s`,
/// stopping at |φ| ≥ `threshold_rad` or beyond `vanishing_rad`.
///
/// # Errors
/// [`ShipError::OutOfRange`] for a step not > 0; a blow-up is reported as a capsize.
pub fn run_to_outcome<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &S,
    x0: [f64; N],
    dt_s: f64,
    t_end_s: f64,
    threshold_rad: f64,
    vanishing_rad: Option<f64>,
) -> Result<RollOutcome, ShipError> {
    let steps = (t_end_s / dt_s).ceil().max(0.0) as usize;
    let mut max_roll: f64 = x0[0].abs();
    let mut outcome = None;
    let result = rk4_integrate(system, 0.0, x0, dt_s, steps, |t, x| {
        let roll = x[0].abs();
        max_roll = max_roll.max(roll);
        if vanishing_rad.is_some_and(|v| roll > v) {
            outcome = Some(RollOutcome::Capsized { t_s: t });
            return ControlFlow::Break(());
        }
        if roll >= threshold_rad {
            outcome = Some(RollOutcome::ExceededThreshold { t_s: t });
            return ControlFlow::Break(());
        }
        ControlFlow::Continue(())
    });
    match result {
        Ok(_) => Ok(outcome.unwrap_or(RollOutcome::Survived {
            max_roll_rad: max_roll,
        })),
        Err(IntegrateError::NonFiniteState { t_s }) => Ok(RollOutcome::Capsized { t_s }),
        Err(e) => Err(e.into()),
    }
}
