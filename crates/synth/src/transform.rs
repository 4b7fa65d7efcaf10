//! Non-memory (pointwise) transformations y = g(x) of a series (p2 §2), e.g. the effective
//! wave elevation amidships into a GM variation.

use crate::SynthError;
use pararoll_numeric::{count_at_least, in_range};

/// A memoryless map y = g(x) applied sample by sample.
#[derive(Debug, Clone, PartialEq)]
pub enum NonMemoryTransform {
    /// y = Σ_n c_n xⁿ with c_0 first (the ρ_n of p2's ΔGM polynomial).
    Polynomial(Vec<f64>),
    /// Linear interpolation in a table (x_i strictly increasing), held constant beyond the
    /// first and last points (no extrapolation of a fitted curve outside its data).
    Tabulated {
        /// Abscissae, strictly increasing.
        x: Vec<f64>,
        /// Ordinates.
        y: Vec<f64>,
    },
}

impl NonMemoryTransform {
    /// A polynomial with coefficients `c` = c_0, c_1, ….
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] (parameter `coefficients`) when `c` is empty or holds a
    /// non-finite value.
    pub fn polynomial(c: Vec<f64>) -> Result<Self, SynthError> {
        let allowed = "at least one finite coefficient";
        count_at_least("coefficients", c.len(), 1, allowed)?;
        for &v in &c {
            in_range("coefficients", v, .., allowed)?;
        }
        Ok(Self::Polynomial(c))
    }

    /// A table of at least two points.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] for columns of different length, fewer than two points,
    /// non-finite values or abscissae that are not strictly increasing (parameter `x`, the
    /// offending value).
    pub fn tabulated(x: Vec<f64>, y: Vec<f64>) -> Result<Self, SynthError> {
        let bad = |value: f64, allowed| SynthError::OutOfRange {
            name: "x",
            value,
            allowed,
        };
        if x.len() != y.len() || x.len() < 2 {
            return Err(bad(
                x.len() as f64,
                "x and y of equal length, at least two points",
            ));
        }
        for (i, (&xi, &yi)) in x.iter().zip(&y).enumerate() {
            if !xi.is_finite() || !yi.is_finite() {
                return Err(bad(xi, "finite x and y"));
            }
            if i > 0 && xi <= x[i - 1] {
                return Err(bad(xi, "strictly increasing x"));
            }
        }
        Ok(Self::Tabulated { x, y })
    }

    /// g(x).
    pub fn apply(&self, value: f64) -> f64 {
        match self {
            Self::Polynomial(c) => c.iter().rev().fold(0.0, |acc, &ci| acc * value + ci),
            Self::Tabulated { x, y } => pararoll_numeric::interpolate_held(x, y, value),
        }
    }

    /// g applied to every sample.
    pub fn apply_series(&self, samples: &[f64]) -> Vec<f64> {
        samples.iter().map(|&v| self.apply(v)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomial_by_horner() {
        let g = NonMemoryTransform::polynomial(vec![1.0, -2.0, 3.0]).unwrap();
        assert_eq!(g.apply(2.0), 1.0 - 4.0 + 12.0);
        assert!(NonMemoryTransform::polynomial(vec![]).is_err());
    }

    #[test]
    fn table_interpolates_and_holds() {
        let g = NonMemoryTransform::tabulated(vec![-1.0, 0.0, 2.0], vec![4.0, 0.0, 1.0]).unwrap();
        assert_eq!(g.apply(-5.0), 4.0);
        assert!((g.apply(1.0) - 0.5).abs() < 1e-15);
        assert_eq!(g.apply(9.0), 1.0);
        assert!(NonMemoryTransform::tabulated(vec![0.0, 0.0], vec![1.0, 1.0]).is_err());
    }
}
