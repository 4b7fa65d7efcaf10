//! One validator set for scalar parameters, with one error shape, shared by every layer's
//! constructors.

/// A scalar parameter that is NaN, infinite or outside its allowed range.
///
/// Every layer crate has an `OutOfRange { name, value, allowed }` variant of this same shape in
/// its own error type, and converts from this one, so `positive("hs_m", hs)?` works in any of
/// them.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
pub struct OutOfRange {
    /// Name of the parameter, with its unit (`hs_m`, `dt_s`).
    pub name: &'static str,
    /// The rejected value.
    pub value: f64,
    /// The allowed range, in words (`(0, inf), finite`).
    pub allowed: &'static str,
}

/// `value` when `ok`, else the error naming `name` with `allowed`.
fn accept<T>(
    ok: bool,
    value: T,
    name: &'static str,
    as_f64: f64,
    allowed: &'static str,
) -> Result<T, OutOfRange> {
    if ok {
        Ok(value)
    } else {
        Err(OutOfRange {
            name,
            value: as_f64,
            allowed,
        })
    }
}

/// Accepts a finite value strictly greater than zero.
///
/// # Errors
/// [`OutOfRange`] naming `name`, allowed "(0, inf), finite".
pub fn positive(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    let ok = value.is_finite() && value > 0.0;
    accept(ok, value, name, value, "(0, inf), finite")
}

/// Accepts a finite value greater than or equal to zero.
///
/// # Errors
/// [`OutOfRange`] naming `name`, allowed "[0, inf), finite".
pub fn non_negative(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    at_least(name, value, 0.0, "[0, inf), finite")
}

/// Accepts any finite value.
///
/// # Errors
/// [`OutOfRange`] naming `name`, allowed "any finite number".
pub fn finite(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    accept(value.is_finite(), value, name, value, "any finite number")
}

/// Accepts a finite value of at least `minimum`; `allowed` says so in the caller's words.
///
/// # Errors
/// [`OutOfRange`] naming `name` with `allowed`.
pub fn at_least(
    name: &'static str,
    value: f64,
    minimum: f64,
    allowed: &'static str,
) -> Result<f64, OutOfRange> {
    let ok = value.is_finite() && value >= minimum;
    accept(ok, value, name, value, allowed)
}

/// Accepts a count of at least `minimum`; `allowed` says so in the caller's words.
///
/// # Errors
/// [`OutOfRange`] naming `name` with `allowed` (the count as an f64).
pub fn count_at_least(
    name: &'static str,
    value: usize,
    minimum: usize,
    allowed: &'static str,
) -> Result<usize, OutOfRange> {
    accept(value >= minimum, value, name, value as f64, allowed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn the_edges_and_the_non_finite_values() {
        assert!(positive("x", 0.0).is_err());
        assert_eq!(positive("x", f64::MIN_POSITIVE), Ok(f64::MIN_POSITIVE));
        assert_eq!(non_negative("x", 0.0), Ok(0.0));
        assert!(non_negative("x", -0.0 - f64::MIN_POSITIVE).is_err());
        assert_eq!(at_least("n", 1.0, 1.0, "at least 1"), Ok(1.0));
        assert_eq!(count_at_least("n", 3, 3, "at least 3"), Ok(3));
        assert_eq!(
            count_at_least("n", 2, 3, "at least 3").unwrap_err().value,
            2.0
        );
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(positive("x", bad).is_err());
            assert!(non_negative("x", bad).is_err());
            assert!(finite("x", bad).is_err());
            assert!(at_least("x", bad, f64::NEG_INFINITY, "any").is_err());
        }
        let e = positive("hs_m", -1.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "parameter `hs_m` = -1 is out of range: allowed (0, inf), finite"
        );
    }

    proptest! {
        #[test]
        fn a_value_is_returned_unchanged_or_named_in_the_error(v in proptest::num::f64::ANY) {
            for (result, accepts) in [
                (positive("v", v), v.is_finite() && v > 0.0),
                (non_negative("v", v), v.is_finite() && v >= 0.0),
                (finite("v", v), v.is_finite()),
            ] {
                match result {
                    Ok(x) => prop_assert!(accepts && x.to_bits() == v.to_bits()),
                    Err(e) => prop_assert!(
                        !accepts && e.name == "v" && (e.value.to_bits() == v.to_bits())
                    ),
                }
            }
        }
    }
}
