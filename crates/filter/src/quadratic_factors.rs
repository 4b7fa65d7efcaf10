//! The stable parameterisation of a filter denominator as a product of quadratics.

use crate::Pole;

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

    /// Over the poles of every factor ([`QuadraticFactors::poles`]): the smallest damping
    /// ratio −Re p/|p| (1 for a real pole) and the smallest and largest natural frequency |p|,
    /// rad/s.
    pub(crate) fn pole_extent(&self) -> (f64, f64, f64) {
        // The objective asks this at every iterate of the margin-constrained search: the
        // factors' roots one pair at a time, with nothing allocated or sorted.
        self.a
            .iter()
            .zip(&self.b)
            .flat_map(|(&a, &b)| factor_roots(a, b))
            .fold(
                (f64::INFINITY, f64::INFINITY, 0.0f64),
                |(zeta, lo, hi), p| {
                    let w = p.re.hypot(p.im);
                    (zeta.min(-p.re / w), lo.min(w), hi.max(w))
                },
            )
    }

    /// The roots of every factor, each from its own quadratic (not from the multiplied-out
    /// polynomial), so a stable factor always gives roots with negative real parts
    /// ([`factor_roots`]). Sorted as [`crate::poles_of`] sorts (imaginary part, then real
    /// part).
    pub(crate) fn poles(&self) -> Vec<Pole> {
        let mut poles: Vec<Pole> = self
            .a
            .iter()
            .zip(&self.b)
            .flat_map(|(&a, &b)| factor_roots(a, b))
            .collect();
        poles.sort_by(|p, q| p.im.total_cmp(&q.im).then(p.re.total_cmp(&q.re)));
        poles
    }

    /// θ for factors with natural frequencies `omega_n` and damping ratios `zeta`.
    pub(crate) fn log_params(omega_n: &[f64], zeta: f64) -> Vec<f64> {
        omega_n
            .iter()
            .flat_map(|w| [(2.0 * zeta * w).ln(), (w * w).ln()])
            .collect()
    }
}

/// The roots of s² + a s + b: a complex pair −a/2 ± i√(b − a²/4), or the real roots
/// −(a + √(a² − 4b))/2 and b over it (the second without cancellation).
fn factor_roots(a: f64, b: f64) -> [Pole; 2] {
    let disc = a * a - 4.0 * b;
    if disc < 0.0 {
        let im = 0.5 * (-disc).sqrt();
        [
            Pole { re: -0.5 * a, im },
            Pole {
                re: -0.5 * a,
                im: -im,
            },
        ]
    } else {
        let r1 = -0.5 * (a + disc.sqrt());
        [
            Pole { re: r1, im: 0.0 },
            Pole {
                re: b / r1,
                im: 0.0,
            },
        ]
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

    #[test]
    fn factor_poles_are_the_roots_of_the_product() {
        // One complex pair (a² < 4b) and one pair of real roots (a² > 4b).
        let q = QuadraticFactors::from_log_params(&[
            0.3f64.ln(),
            2.0f64.ln(),
            3.0f64.ln(),
            0.5f64.ln(),
        ]);
        let exact = q.poles();
        let companion = crate::poles_of(&q.alpha());
        assert_eq!(exact.len(), 4);
        for (p, c) in exact.iter().zip(&companion) {
            assert!((p.re - c.re).abs() < 1e-10 && (p.im - c.im).abs() < 1e-10);
            assert!(p.re < 0.0);
        }
        // Real roots of s² + 3s + 0.5: (−3 ± √7)/2; the pair of s² + 0.3s + 2 has |p| = √2.
        let (zeta, lo, hi) = q.pole_extent();
        assert!((lo - (3.0 - 7.0f64.sqrt()) / 2.0).abs() < 1e-12);
        assert!((hi - (3.0 + 7.0f64.sqrt()) / 2.0).abs() < 1e-12);
        assert!((zeta - 0.3 / (2.0 * 2.0f64.sqrt())).abs() < 1e-15);
    }

    #[test]
    fn a_nearly_undamped_factor_keeps_a_negative_real_part() {
        // The companion matrix of such a product can put the root on the wrong side of the
        // axis by rounding; the factor's own formula cannot.
        let q = QuadraticFactors::from_log_params(&[-45.0, 7.585f64.ln(), 0.2f64.ln(), 1.0]);
        assert!(q.poles().iter().all(|p| p.re < 0.0));
    }
}
