//! The one range check of an assessment's fields, each named by its path in the file
//! (`ship.beta1`, `sea_states[2].hs`, …), as the user wrote it.

use crate::AssessError;

/// A [`AssessError::Config`] with `message` (which starts with the field's path).
pub(crate) fn config<T>(message: String) -> Result<T, AssessError> {
    Err(AssessError::Config(message))
}

/// Fails unless `value` is finite and `ok`; the message names `path` and `allowed`, and shows
/// the value as written (in exponent form when it is very large or very small).
pub(crate) fn check(path: &str, value: f64, ok: bool, allowed: &str) -> Result<(), AssessError> {
    if !(value.is_finite() && ok) {
        let shown = if value != 0.0 && !(1e-4..1e6).contains(&value.abs()) {
            format!("{value:e}")
        } else {
            format!("{value}")
        };
        return config(format!("{path} = {shown}: allowed {allowed}"));
    }
    Ok(())
}
