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
    fn a_pole_knows_its_natural_frequency_and_damping_ratio() {
        // s² + 2ζω s + ω² with ω = 1.5 rad/s, ζ = 0.2: poles −ζω ± iω√(1 − ζ²).
        let (w, zeta) = (1.5f64, 0.2f64);
        let poles = poles_of(&[2.0 * zeta * w, w * w]);
        assert_eq!(poles.len(), 2);
        assert!(
            poles[0].im < 0.0 && poles[1].im > 0.0,
            "sorted by imaginary part"
        );
        for p in poles {
            assert!((p.natural_frequency_rad_s() - w).abs() < 1e-12);
            assert!((p.damping_ratio() - zeta).abs() < 1e-12);
        }
    }
}
