//! The damped Mathieu equation (p1 eqs 1.3–1.4) and its Floquet multipliers.

use nalgebra::{Complex, Matrix2};
use pararoll_integrate::rk4_step;

use crate::ShipError;
use pararoll_numeric::{finite, non_negative, positive};

/// φ̈ + b φ̇ + (c + d cos ωt) φ = 0 (p1 eq 1.3): b damping (1/s), c restoring (1/s²), d its
/// periodic modulation (1/s²), ω the modulation (encounter) frequency (rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedMathieu {
    /// Damping b, 1/s.
    pub b: f64,
    /// Mean restoring c, 1/s².
    pub c: f64,
    /// Modulation amplitude d, 1/s².
    pub d: f64,
    /// Modulation frequency ω, rad/s.
    pub omega: f64,
}

/// The two Floquet multipliers of a periodic linear system (eigenvalues of the monodromy
/// matrix over one period).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloquetMultipliers {
    /// The multipliers.
    pub values: [Complex<f64>; 2],
}

impl FloquetMultipliers {
    /// Largest modulus: the motion grows when it exceeds 1.
    pub fn spectral_radius(&self) -> f64 {
        self.values[0].norm().max(self.values[1].norm())
    }

    /// True when no multiplier lies outside the unit circle (to 1e-9).
    pub fn is_stable(&self) -> bool {
        self.spectral_radius() <= 1.0 + 1e-9
    }

    /// Product of the multipliers (= det of the monodromy matrix = e^{−bT}).
    pub fn product(&self) -> Complex<f64> {
        self.values[0] * self.values[1]
    }
}

impl DampedMathieu {
    /// The equation with the given coefficients.
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] for b < 0, non-finite c or d, or ω not > 0.
    pub fn new(b: f64, c: f64, d: f64, omega: f64) -> Result<Self, ShipError> {
        Ok(Self {
            b: non_negative("b", b)?,
            c: finite("c", c)?,
            d: finite("d", d)?,
            omega: positive("omega", omega)?,
        })
    }

    /// Natural frequency ω0 = √(c − b²/4) of the unmodulated equation (p1 eq 1.4), rad/s;
    /// `None` when c ≤ b²/4 (no oscillation).
    pub fn natural_frequency(&self) -> Option<f64> {
        let w2 = self.c - 0.25 * self.b * self.b;
        (w2 > 0.0).then(|| w2.sqrt())
    }

    /// (φ̇, φ̈) at (t, φ, φ̇).
    pub fn rhs(&self, t: f64, x: &[f64; 2]) -> [f64; 2] {
        [
            x[1],
            -self.b * x[1] - (self.c + self.d * (self.omega * t).cos()) * x[0],
        ]
    }

    /// The monodromy matrix over one period 2π/ω by RK4 with `steps_per_period` steps
    /// (400 gives about 1e-10 for the charts' parameter ranges).
    pub fn monodromy(&self, steps_per_period: usize) -> Matrix2<f64> {
        let period = std::f64::consts::TAU / self.omega;
        let n = steps_per_period.max(8);
        let h = period / n as f64;
        let sys = |t: f64, x: &[f64; 2]| self.rhs(t, x);
        let mut columns = [[1.0, 0.0], [0.0, 1.0]];
        for col in &mut columns {
            for i in 0..n {
                *col = rk4_step(&sys, i as f64 * h, col, h);
            }
        }
        Matrix2::new(columns[0][0], columns[1][0], columns[0][1], columns[1][1])
    }

    /// Floquet multipliers from [`DampedMathieu::monodromy`], with at least 400 steps per
    /// period and at least 100 per unit of (fastest frequency × time), so that RK4 resolves
    /// both slow modulations and stiff restoring.
    pub fn floquet_multipliers(&self) -> FloquetMultipliers {
        let period = std::f64::consts::TAU / self.omega;
        let fastest = (self.c.abs() + self.d.abs()).sqrt() + self.b;
        let steps = ((100.0 * period * fastest).ceil() as usize).clamp(400, 2_000_000);
        let m = self.monodromy(steps);
        let tr = m.trace();
        let det = m.determinant();
        let disc = Complex::new(tr * tr - 4.0 * det, 0.0).sqrt();
        FloquetMultipliers {
            values: [
                (Complex::new(tr, 0.0) + disc) * 0.5,
                (Complex::new(tr, 0.0) - disc) * 0.5,
            ],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn undamped_multipliers_have_product_one_and_damped_decay_by_liouville() {
        let m = DampedMathieu::new(0.0, 1.0, 0.3, 1.7).unwrap();
        let p = m.floquet_multipliers().product();
        assert!((p.re - 1.0).abs() < 1e-10 && p.im.abs() < 1e-10);
        let d = DampedMathieu::new(0.1, 1.0, 0.3, 1.7).unwrap();
        let expected = (-0.1 * std::f64::consts::TAU / 1.7).exp();
        assert!((d.floquet_multipliers().product().re - expected).abs() < 1e-10);
    }

    #[test]
    fn principal_resonance_is_unstable_and_off_resonance_stable() {
        // ω = 2ω0 with modulation above the threshold: unstable.
        assert!(
            !DampedMathieu::new(0.02, 1.0, 0.2, 2.0)
                .unwrap()
                .floquet_multipliers()
                .is_stable()
        );
        assert!(
            DampedMathieu::new(0.02, 1.0, 0.2, 3.0)
                .unwrap()
                .floquet_multipliers()
                .is_stable()
        );
        assert!(
            (DampedMathieu::new(0.2, 1.0, 0.0, 1.0)
                .unwrap()
                .natural_frequency()
                .unwrap()
                - 0.99f64.sqrt())
            .abs()
                < 1e-12
        );
    }
}
