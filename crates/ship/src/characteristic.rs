//! Mathieu characteristic values a_n(q), b_n(q) from Fourier-series eigenproblems.

use nalgebra::DMatrix;
use pararoll_numeric::{count_within, finite};

use crate::ShipError;

/// Terms kept in each Fourier series; enough for n ≤ 20 and |q| ≤ 100 to 1e-12.
const TERMS: usize = 60;

/// Which family of periodic Mathieu solutions of y'' + (a − 2q cos 2x) y = 0 (p1 eq 1.15).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MathieuFamily {
    /// Even solutions ce_n, characteristic values a_n (n ≥ 0).
    Even,
    /// Odd solutions se_n, characteristic values b_n (n ≥ 1).
    Odd,
}

/// The characteristic value a_n(q) (even family) or b_n(q) (odd family): the values of a for
/// which the Mathieu equation has a periodic solution (period π for even n, 2π for odd n).
/// They are the boundaries of the stability regions of the undamped equation.
///
/// Each is an eigenvalue of a symmetric tridiagonal matrix on the cosine or sine basis of the
/// right parity: for a_{2r}, diag (2k)² with the first off-diagonal element √2·q; for a_{2r+1},
/// diag (2k+1)² with 1 + q in the first place; for b_{2r+1}, the same with 1 − q; for b_{2r+2},
/// diag (2k+2)²; all other off-diagonal elements q. The n-th value is the n-th eigenvalue in
/// ascending order of its matrix.
///
/// # Errors
/// [`ShipError::OutOfRange`] for a non-finite q, n > 40, or n = 0 for the odd family.
pub fn mathieu_characteristic(family: MathieuFamily, n: usize, q: f64) -> Result<f64, ShipError> {
    finite("q", q)?;
    let lowest = usize::from(family == MathieuFamily::Odd);
    count_within("order", n, lowest..=40, "0..=40 for a_n, 1..=40 for b_n")?;
    let even_index = n.is_multiple_of(2);
    let mut m = DMatrix::<f64>::zeros(TERMS, TERMS);
    let wave = |k: usize| -> f64 {
        match (family, even_index) {
            (MathieuFamily::Even, true) => (2 * k) as f64,
            (MathieuFamily::Even, false) | (MathieuFamily::Odd, false) => (2 * k + 1) as f64,
            (MathieuFamily::Odd, true) => (2 * k + 2) as f64,
        }
    };
    for k in 0..TERMS {
        m[(k, k)] = wave(k).powi(2);
        if k + 1 < TERMS {
            m[(k, k + 1)] = q;
            m[(k + 1, k)] = q;
        }
    }
    match (family, even_index) {
        (MathieuFamily::Even, true) => {
            m[(0, 1)] = std::f64::consts::SQRT_2 * q;
            m[(1, 0)] = std::f64::consts::SQRT_2 * q;
        }
        (MathieuFamily::Even, false) => m[(0, 0)] += q,
        (MathieuFamily::Odd, false) => m[(0, 0)] -= q,
        (MathieuFamily::Odd, true) => {}
    }
    let mut eig: Vec<f64> = m.symmetric_eigenvalues().iter().copied().collect();
    eig.sort_by(f64::total_cmp);
    let index = match family {
        MathieuFamily::Even => n / 2,
        MathieuFamily::Odd => (n - 1) / 2,
    };
    Ok(eig[index])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_q_expansions() {
        // a0 ≈ −q²/2, a1 ≈ 1 + q − q²/8, b1 ≈ 1 − q − q²/8, b2 ≈ 4 − q²/12.
        let q = 0.01;
        let a0 = mathieu_characteristic(MathieuFamily::Even, 0, q).unwrap();
        assert!((a0 + q * q / 2.0).abs() < 1e-8);
        let a1 = mathieu_characteristic(MathieuFamily::Even, 1, q).unwrap();
        // The next terms are ∓q³/64.
        assert!((a1 - (1.0 + q - q * q / 8.0 - q * q * q / 64.0)).abs() < 1e-10);
        let b1 = mathieu_characteristic(MathieuFamily::Odd, 1, q).unwrap();
        assert!((b1 - (1.0 - q - q * q / 8.0 + q * q * q / 64.0)).abs() < 1e-10);
        let b2 = mathieu_characteristic(MathieuFamily::Odd, 2, q).unwrap();
        assert!((b2 - (4.0 - q * q / 12.0)).abs() < 1e-8);
        // Tabulated a0(1) = −0.4551386, b1(1) = −0.1102488 (Abramowitz & Stegun table 20.1).
        assert!(
            (mathieu_characteristic(MathieuFamily::Even, 0, 1.0).unwrap() + 0.455_138_6).abs()
                < 1e-6
        );
        assert!(
            (mathieu_characteristic(MathieuFamily::Odd, 1, 1.0).unwrap() + 0.110_248_8).abs()
                < 1e-6
        );
        assert!(mathieu_characteristic(MathieuFamily::Odd, 0, 1.0).is_err());
    }
}
