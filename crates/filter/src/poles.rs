//! Roots of the filter denominator (p2 eq 11).

use pararoll_numeric::polynomial_roots;

/// A root of the denominator s^n + α_1 s^{n−1} + … + α_n (p2 eq 11).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pole {
    /// Real part, 1/s (negative for a stable filter).
    pub re: f64,
    /// Imaginary part, rad/s.
    pub im: f64,
}

impl Pole {
    /// Natural frequency |s|, rad/s.
    pub fn natural_frequency_rad_s(&self) -> f64 {
        self.re.hypot(self.im)
    }

    /// Damping ratio −Re(s)/|s| (dimensionless; 1 for a real pole).
    pub fn damping_ratio(&self) -> f64 {
        -self.re / self.natural_frequency_rad_s()
    }
}

/// Roots of s^n + α_1 s^{n−1} + … + α_n (`alpha` = α_1 … α_n) as poles, sorted by imaginary
/// part then real part (the companion-matrix eigenvalues of
/// [`pararoll_numeric::polynomial_roots`]).
pub fn poles_of(alpha: &[f64]) -> Vec<Pole> {
    polynomial_roots(alpha)
        .into_iter()
        .map(|z| Pole { re: z.re, im: z.im })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_of_a_known_quadratic_product() {
        // (s² + 0.2 s + 1)(s + 2) = s³ + 2.2 s² + 1.4 s + 2
        let r = poles_of(&[2.2, 1.4, 2.0]);
        assert_eq!(r.len(), 3);
        let real = r.iter().find(|p| p.im.abs() < 1e-9).unwrap();
        assert!((real.re + 2.0).abs() < 1e-10);
        let upper = r.iter().find(|p| p.im > 0.0).unwrap();
        assert!((upper.re + 0.1).abs() < 1e-10);
        assert!((upper.im - (1.0f64 - 0.01).sqrt()).abs() < 1e-10);
        assert!((upper.natural_frequency_rad_s() - 1.0).abs() < 1e-10);
        assert!((upper.damping_ratio() - 0.1).abs() < 1e-10);
    }
}
