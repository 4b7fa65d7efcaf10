//! The stable parameterisation of a filter denominator as a product of quadratics.

/// Denominator D(s) = Π_j (s² + a_j s + b_j) with a_j = e^{θ_{2j}}, b_j = e^{θ_{2j+1}}.
///
/// Every a_j, b_j > 0 makes each quadratic, and so the product, strictly stable; every stable
/// real polynomial of even degree has such a factorisation (pair complex roots with their
/// conjugates and real roots with each other). Optimising θ without bounds therefore keeps
/// every iterate stable.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct QuadraticFactors {
    a: Vec<f64>,
    b: Vec<f64>,
}

impl QuadraticFactors {
    pub(crate) fn from_log_params(theta: &[f64]) -> Self {
        let (a, b) = theta.chunks(2).map(|c| (c[0].exp(), c[1].exp())).unzip();
        Self { a, b }
    }

    /// |D(iω)|² = Π ((b_j − ω²)² + a_j² ω²), real arithmetic.
    pub(crate) fn magnitude_squared(&self, omega: f64) -> f64 {
        let w2 = omega * omega;
        self.a
            .iter()
            .zip(&self.b)
            .map(|(a, b)| {
                let re = b - w2;
                re * re + a * a * w2
            })
            .product()
    }

    /// α_1…α_n of s^n + α_1 s^{n−1} + … + α_n, by multiplying the factors out.
    pub(crate) fn alpha(&self) -> Vec<f64> {
        let mut poly = vec![1.0];
        for (a, b) in self.a.iter().zip(&self.b) {
            let mut next = vec![0.0; poly.len() + 2];
            for (i, c) in poly.iter().enumerate() {
                next[i] += c;
                next[i + 1] += c * a;
                next[i + 2] += c * b;
            }
            poly = next;
        }
        poly.split_off(1)
    }

    /// θ for factors with natural frequencies `omega_n` and damping ratios `zeta`.
    pub(crate) fn log_params(omega_n: &[f64], zeta: f64) -> Vec<f64> {
        omega_n
            .iter()
            .flat_map(|w| [(2.0 * zeta * w).ln(), (w * w).ln()])
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multiplies_out() {
        let q = QuadraticFactors::from_log_params(&[
            0.5f64.ln(),
            2.0f64.ln(),
            0.1f64.ln(),
            3.0f64.ln(),
        ]);
        // (s² + 0.5 s + 2)(s² + 0.1 s + 3) = s⁴ + 0.6 s³ + 5.05 s² + 1.7 s + 6
        let alpha = q.alpha();
        let expected = [0.6, 5.05, 1.7, 6.0];
        for (a, e) in alpha.iter().zip(expected) {
            assert!((a - e).abs() < 1e-12);
        }
        let w: f64 = 0.7;
        let d = nalgebra::Complex::new(0.0, w);
        let direct = alpha
            .iter()
            .fold(nalgebra::Complex::new(1.0, 0.0), |acc, &c| acc * d + c);
        assert!((direct.norm_sqr() / q.magnitude_squared(w) - 1.0).abs() < 1e-12);
    }
}
