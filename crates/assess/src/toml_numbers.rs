//! TOML allows `nan` and `inf` as floats; no pararoll input means either. This finds the
//! first one in a parsed file, by its path, so that every config reader can refuse it before
//! it reaches a model.

/// The path (`model.initial[0]`) of the first NaN or infinite number in `value`, if any.
pub fn first_non_finite(value: &toml::Value) -> Option<String> {
    fn walk(v: &toml::Value, path: &str) -> Option<String> {
        match v {
            toml::Value::Float(f) if !f.is_finite() => Some(format!("{path} = {f}")),
            toml::Value::Array(items) => items
                .iter()
                .enumerate()
                .find_map(|(i, x)| walk(x, &format!("{path}[{i}]"))),
            toml::Value::Table(t) => t.iter().find_map(|(k, x)| {
                walk(
                    x,
                    &if path.is_empty() {
                        k.clone()
                    } else {
                        format!("{path}.{k}")
                    },
                )
            }),
            _ => None,
        }
    }
    walk(value, "")
}

/// Refuses TOML text holding a NaN or infinite number, naming it.
///
/// # Errors
/// [`crate::AssessError::Toml`] for text that is not TOML; [`crate::AssessError::Config`]
/// naming the first non-finite number (`model.initial[0] = NaN: allowed finite numbers`).
pub fn reject_non_finite(text: &str) -> Result<(), crate::AssessError> {
    let value: toml::Value =
        toml::from_str(text).map_err(|e| crate::AssessError::Toml(e.to_string()))?;
    match first_non_finite(&value) {
        Some(what) => Err(crate::AssessError::Config(format!(
            "{what}: allowed finite numbers only"
        ))),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_nan_and_inf_by_path() {
        let e = reject_non_finite("[model]\ninitial = [nan, 0.0]\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "model.initial[0] = NaN: allowed finite numbers only"
        );
        let e = reject_non_finite("beta3 = inf\n").unwrap_err();
        assert!(e.to_string().starts_with("beta3 = inf"), "{e}");
        assert!(reject_non_finite("a = 1.0\n[b]\nc = [1, 2.5]\n").is_ok());
    }
}
