//! Sparse multivariate polynomials with f64 coefficients.

use std::collections::BTreeMap;
use std::fmt;

/// Exponents of a monomial x_1^{c_1} … x_n^{c_n}.
pub type Exponents = Vec<u8>;

/// Σ coef · x^exponents over a fixed number of variables.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Polynomial {
    n_vars: usize,
    terms: BTreeMap<Exponents, f64>,
}

impl Polynomial {
    /// The zero polynomial in `n_vars` variables.
    pub fn zero(n_vars: usize) -> Self {
        Self {
            n_vars,
            terms: BTreeMap::new(),
        }
    }

    /// The constant `c`.
    pub fn constant(n_vars: usize, c: f64) -> Self {
        let mut p = Self::zero(n_vars);
        p.add_term(vec![0; n_vars], c);
        p
    }

    /// The variable x_`index` (0-based).
    pub fn variable(n_vars: usize, index: usize) -> Self {
        let mut e = vec![0; n_vars];
        e[index] = 1;
        let mut p = Self::zero(n_vars);
        p.add_term(e, 1.0);
        p
    }

    /// c · x^exponents.
    pub fn monomial(exponents: Exponents, c: f64) -> Self {
        let mut p = Self::zero(exponents.len());
        p.add_term(exponents, c);
        p
    }

    /// Number of variables.
    pub fn n_vars(&self) -> usize {
        self.n_vars
    }

    /// The non-zero terms, in graded-lexicographic-independent (map) order.
    pub fn terms(&self) -> impl Iterator<Item = (&Exponents, f64)> {
        self.terms.iter().map(|(e, c)| (e, *c))
    }

    /// Adds c·x^e (dropping exact zeros).
    pub fn add_term(&mut self, e: Exponents, c: f64) {
        if c == 0.0 {
            return;
        }
        let entry = self.terms.entry(e.clone()).or_insert(0.0);
        *entry += c;
        if *entry == 0.0 {
            self.terms.remove(&e);
        }
    }

    /// self + other.
    pub fn add(&self, other: &Self) -> Self {
        let mut p = self.clone();
        for (e, c) in other.terms() {
            p.add_term(e.clone(), c);
        }
        p
    }

    /// c · self.
    pub fn scale(&self, c: f64) -> Self {
        let mut p = Self::zero(self.n_vars);
        for (e, v) in self.terms() {
            p.add_term(e.clone(), c * v);
        }
        p
    }

    /// self · other.
    pub fn mul(&self, other: &Self) -> Self {
        let mut p = Self::zero(self.n_vars);
        for (a, ca) in self.terms() {
            for (b, cb) in other.terms() {
                let e: Exponents = a.iter().zip(b).map(|(x, y)| x + y).collect();
                p.add_term(e, ca * cb);
            }
        }
        p
    }

    /// ∂/∂x_`index`.
    pub fn derivative(&self, index: usize) -> Self {
        let mut p = Self::zero(self.n_vars);
        for (e, c) in self.terms() {
            if e[index] > 0 {
                let mut d = e.clone();
                d[index] -= 1;
                p.add_term(d, c * f64::from(e[index]));
            }
        }
        p
    }

    /// Value at `x`.
    pub fn evaluate(&self, x: &[f64]) -> f64 {
        self.terms()
            .map(|(e, c)| {
                c * e
                    .iter()
                    .zip(x)
                    .map(|(&k, &v)| v.powi(i32::from(k)))
                    .product::<f64>()
            })
            .sum()
    }

    /// Total degree (0 for the zero polynomial).
    pub fn degree(&self) -> usize {
        self.terms().map(|(e, _)| order(e)).max().unwrap_or(0)
    }
}

/// Total order |c| of a monomial.
pub fn order(e: &[u8]) -> usize {
    e.iter().map(|&k| usize::from(k)).sum()
}

impl fmt::Display for Polynomial {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.terms.is_empty() {
            return write!(f, "0");
        }
        let mut first = true;
        for (e, c) in self.terms() {
            if !first {
                write!(f, " + ")?;
            }
            first = false;
            write!(f, "{c}")?;
            for (i, &k) in e.iter().enumerate() {
                match k {
                    0 => {}
                    1 => write!(f, "·x{}", i + 1)?,
                    _ => write!(f, "·x{}^{k}", i + 1)?,
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn algebra() {
        let x = Polynomial::variable(2, 0);
        let y = Polynomial::variable(2, 1);
        let p = x.add(&y).mul(&x.add(&y)); // x² + 2xy + y²
        assert!((p.evaluate(&[1.5, -0.5]) - 1.0).abs() < 1e-15);
        let dx = p.derivative(0); // 2x + 2y
        assert!((dx.evaluate(&[1.0, 2.0]) - 6.0).abs() < 1e-15);
        assert_eq!(p.degree(), 2);
        assert_eq!(p.add(&p.scale(-1.0)).terms().count(), 0);
        assert_eq!(format!("{}", x.scale(2.0)), "2·x1");
    }
}
