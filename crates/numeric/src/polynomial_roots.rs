//! Roots of a monic polynomial.

use nalgebra::{Complex, DMatrix};

/// Roots of s^n + c_1 s^{n−1} + … + c_n (`coefficients` = c_1 … c_n), from the eigenvalues of
/// its companion matrix, sorted by imaginary part then real part. No coefficient: no root.
/// Non-finite coefficients give non-finite roots; the caller validates.
pub fn polynomial_roots(coefficients: &[f64]) -> Vec<Complex<f64>> {
    let n = coefficients.len();
    if n == 0 {
        return Vec::new();
    }
    let mut companion = DMatrix::<f64>::zeros(n, n);
    for (j, c) in coefficients.iter().enumerate() {
        companion[(0, j)] = -c;
    }
    for i in 1..n {
        companion[(i, i - 1)] = 1.0;
    }
    let mut roots: Vec<Complex<f64>> = companion.complex_eigenvalues().iter().copied().collect();
    roots.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    roots
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn roots_of_a_known_quadratic_product() {
        // (s² + 0.2 s + 1)(s + 2) = s³ + 2.2 s² + 1.4 s + 2
        let r = polynomial_roots(&[2.2, 1.4, 2.0]);
        assert_eq!(r.len(), 3);
        let real = r.iter().find(|p| p.im.abs() < 1e-9).unwrap();
        assert!((real.re + 2.0).abs() < 1e-10);
        let upper = r.iter().find(|p| p.im > 0.0).unwrap();
        assert!((upper.re + 0.1).abs() < 1e-10);
        assert!((upper.im - (1.0f64 - 0.01).sqrt()).abs() < 1e-10);
        assert!(polynomial_roots(&[]).is_empty());
    }

    proptest! {
        /// The polynomial rebuilt from its roots, Π (s − r), has the given coefficients.
        #[test]
        fn the_roots_rebuild_the_polynomial(
            roots in proptest::collection::vec(-3.0f64..3.0, 1..7),
        ) {
            // Coefficients of Π (s − r) for real roots r.
            let mut c = vec![1.0];
            for r in &roots {
                let mut next = vec![0.0; c.len() + 1];
                for (i, ci) in c.iter().enumerate() {
                    next[i] += ci;
                    next[i + 1] -= ci * r;
                }
                c = next;
            }
            let found = polynomial_roots(&c[1..]);
            prop_assert_eq!(found.len(), roots.len());
            let mut p = vec![Complex::new(1.0, 0.0)];
            for z in &found {
                let mut next = vec![Complex::new(0.0, 0.0); p.len() + 1];
                for (i, pi) in p.iter().enumerate() {
                    next[i] += pi;
                    next[i + 1] -= pi * z;
                }
                p = next;
            }
            let scale = c.iter().map(|v: &f64| v.abs()).fold(1.0, f64::max);
            for (a, b) in p.iter().zip(&c) {
                prop_assert!((a.re - b).abs() < 1e-6 * scale && a.im.abs() < 1e-6 * scale, "{p:?} vs {c:?}");
            }
        }
    }
}
