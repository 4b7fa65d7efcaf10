//! Serde helpers (feature `serde`) that read a fixed-length array of numbers and refuse any
//! other length. Serde's own `[f64; N]` stops after N elements and some formats (TOML among
//! them) do not check for more, so `[0, 0, 0, 99]` read as `[f64; 3]` silently drops the 99.
//! Use them with `#[serde(deserialize_with = "…")]`; the error names the expected length and,
//! through the format's own error, the key.

use serde::de::{Deserialize, Deserializer, Error};

/// Checks that a read list of `values` has exactly `N` entries.
fn exact<E: Error, const N: usize>(values: Vec<f64>) -> Result<[f64; N], E> {
    let len = values.len();
    <[f64; N]>::try_from(values).map_err(|_| {
        E::custom(format!(
            "{len} values: allowed exactly {N} (extra or missing values are not ignored)"
        ))
    })
}

/// `[f64; N]`, refusing a list of any other length.
///
/// # Errors
/// The format's error, naming the length read and `N`.
pub fn array<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
    exact(Vec::<f64>::deserialize(d)?)
}

/// `Option<[f64; N]>` (for a key that may be absent, with `#[serde(default)]`), refusing a
/// list of any other length.
///
/// # Errors
/// As [`array()`].
pub fn option_array<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<[f64; N]>, D::Error> {
    Option::<Vec<f64>>::deserialize(d)?.map(exact).transpose()
}

/// `Option<Vec<[f64; N]>>`: rows of a table, each of exactly `N` numbers (with
/// `#[serde(default)]`).
///
/// # Errors
/// As [`array()`], naming the row (zero-based).
pub fn option_rows<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<Vec<[f64; N]>>, D::Error> {
    let Some(rows) = Option::<Vec<Vec<f64>>>::deserialize(d)? else {
        return Ok(None);
    };
    rows.into_iter()
        .enumerate()
        .map(|(i, r)| {
            exact::<D::Error, N>(r).map_err(|e| D::Error::custom(format!("row {i}: {e}")))
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}
