//! The `[sde]` table of a moments TOML (docs/moments.md), read straight into a checked
//! [`PolynomialSde`] (the `serde` feature): `variables`, one `drift` row of terms per
//! variable (each term a coefficient and one exponent per variable) and a constant
//! `diffusion` matrix.

use nalgebra::DMatrix;

use crate::{ClosureError, Polynomial, PolynomialSde};

/// The table as written.
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SdeTable {
    variables: usize,
    diffusion: Vec<Vec<f64>>,
    drift: Vec<DriftRow>,
}

/// One drift row: Σ coef · Π x_j^powers\[j\].
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct DriftRow {
    terms: Vec<Term>,
}

#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Term {
    coef: f64,
    powers: Vec<u8>,
}

impl TryFrom<SdeTable> for PolynomialSde {
    type Error = ClosureError;

    fn try_from(s: SdeTable) -> Result<Self, ClosureError> {
        let bad = |m: String| Err(ClosureError::Inconsistent(m));
        if s.drift.len() != s.variables || s.diffusion.len() != s.variables {
            return bad(format!(
                "sde: `drift` and `diffusion` need one row per variable ({})",
                s.variables
            ));
        }
        let cols = s.diffusion.first().map_or(0, Vec::len);
        if cols == 0 || s.diffusion.iter().any(|r| r.len() != cols) {
            return bad(
                "sde.diffusion: every row needs the same, non-zero number of columns".into(),
            );
        }
        let mut drift = Vec::new();
        for (i, row) in s.drift.iter().enumerate() {
            let mut p = Polynomial::zero(s.variables);
            for (j, t) in row.terms.iter().enumerate() {
                if t.powers.len() != s.variables {
                    return bad(format!(
                        "sde.drift[{i}].terms[{j}].powers: need {} exponents",
                        s.variables
                    ));
                }
                p.add_term(t.powers.clone(), t.coef);
            }
            drift.push(p);
        }
        let b = DMatrix::from_fn(s.variables, cols, |i, j| s.diffusion[i][j]);
        PolynomialSde::new(drift, b)
    }
}

#[cfg(test)]
mod tests {
    use crate::PolynomialSde;

    #[test]
    fn a_table_reads_into_the_sde_or_names_the_row() {
        // dX = −X dt + 0.5 dW.
        let ok = "variables = 1\ndiffusion = [[0.5]]\n[[drift]]\nterms = [{ coef = -1.0, powers = [1] }]\n";
        let sde: PolynomialSde = toml::from_str(ok).unwrap();
        assert_eq!(sde.dimension(), 1);
        let short = ok.replace("powers = [1]", "powers = [1, 0]");
        let e = toml::from_str::<PolynomialSde>(&short)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("sde.drift[0].terms[0].powers: need 1 exponents"),
            "{e}"
        );
        let rows = "variables = 2\ndiffusion = [[0.5]]\n[[drift]]\nterms = []\n";
        let e = toml::from_str::<PolynomialSde>(rows)
            .unwrap_err()
            .to_string();
        assert!(e.contains("one row per variable (2)"), "{e}");
    }
}
