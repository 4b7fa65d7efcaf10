//! The continuous linear filter of even order n = 2m (p2 eqs 7–11, 29–32).

use nalgebra::{Complex, DMatrix};
use pararoll_numeric::{companion_state_space, companion_stationary_covariance, positive};
use pararoll_spectra::{SpectralShape, Spectrum};

use crate::FilterError;
use crate::poles::{Pole, poles_of};
use crate::quadratic_factors::QuadraticFactors;

/// The filter x^{(n)} + α_1 x^{(n−1)} + … + α_n x = k√π (d/dt)^{m} Ẇ, n = 2m, driven by a
/// standard Wiener process W (p2 eq 7 for n = 6; eqs 29–32 for n = 2, 4).
///
/// - Transfer function H(s) = k√π s^m / (s^n + α_1 s^{n−1} + … + α_n) (p2 eq 9).
/// - One-sided spectrum S_n(ω) = |H(iω)|²/π = k² ω^{2m} / |D(iω)|², in m²·s/rad when x is in m
///   (p2 eq 10). It implements [`Spectrum`], so moments and discretisations apply to it.
/// - State space in the observable canonical form of p2 eq 8: ẋ_i = x_{i+1} − α_i x_1 (with
///   x_{n+1} = 0) and the noise k√π dW entering state m; the output is x_1.
///
/// Construction checks that every pole (root of p2 eq 11) has a negative real part.
///
/// ```
/// use pararoll_filter::LinearFilter;
/// // p2 Table 1.
/// let f = LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459)?;
/// assert!(f.poles().iter().all(|p| p.re < 0.0));
/// assert!(f.output_variance_m2()? > 0.0);
/// # Ok::<(), pararoll_filter::FilterError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LinearFilter {
    alpha: Vec<f64>,
    k: f64,
    poles: Vec<Pole>,
}

impl LinearFilter {
    /// A filter with denominator coefficients `alpha` = α_1…α_n (n even) and gain `k`.
    ///
    /// # Errors
    /// [`FilterError::InvalidOrder`] for n = 0 or odd, [`FilterError::OutOfRange`] for a
    /// non-finite coefficient or a gain that is not finite and > 0, [`FilterError::Unstable`]
    /// when a pole has a non-negative real part.
    pub fn new(alpha: Vec<f64>, k: f64) -> Result<Self, FilterError> {
        let n = alpha.len();
        if n == 0 || n % 2 == 1 {
            return Err(FilterError::InvalidOrder { order: n });
        }
        for &a in &alpha {
            pararoll_numeric::in_range("alpha", a, .., "finite coefficients")?;
        }
        positive("k", k)?;
        let poles = poles_of(&alpha);
        if let Some(p) = poles.iter().find(|p| !(p.re < 0.0)) {
            return Err(FilterError::Unstable { re: p.re, im: p.im });
        }
        Ok(Self { alpha, k, poles })
    }

    /// The filter with the denominator Π (s² + a_j s + b_j) of `factors` (every a_j, b_j > 0)
    /// and gain `k`: the poles come from each quadratic, so rounding in a root finder can never
    /// declare the fitter's own stable result unstable.
    ///
    /// # Errors
    /// [`FilterError::OutOfRange`] for a gain that is not finite and > 0 or a non-finite
    /// coefficient, [`FilterError::Unstable`] if a factor's root is not in the left half-plane
    /// (which positive factors exclude).
    pub(crate) fn from_factors(factors: &QuadraticFactors, k: f64) -> Result<Self, FilterError> {
        positive("k", k)?;
        let alpha = factors.alpha();
        for &a in &alpha {
            pararoll_numeric::in_range("alpha", a, .., "finite coefficients")?;
        }
        let poles = factors.poles();
        if let Some(p) = poles.iter().find(|p| !(p.re < 0.0)) {
            return Err(FilterError::Unstable { re: p.re, im: p.im });
        }
        Ok(Self { alpha, k, poles })
    }

    /// Order n.
    pub fn order(&self) -> usize {
        self.alpha.len()
    }

    /// Denominator coefficients α_1…α_n.
    pub fn alpha(&self) -> &[f64] {
        &self.alpha
    }

    /// Gain k.
    pub fn k(&self) -> f64 {
        self.k
    }

    /// The poles, sorted by imaginary then real part.
    pub fn poles(&self) -> &[Pole] {
        &self.poles
    }

    /// H(s) at a complex s (p2 eq 9).
    pub fn transfer(&self, s: Complex<f64>) -> Complex<f64> {
        let m = self.order() / 2;
        let numerator = s.powu(m as u32) * self.noise_intensity();
        numerator / self.denominator(s)
    }

    fn denominator(&self, s: Complex<f64>) -> Complex<f64> {
        self.alpha
            .iter()
            .fold(Complex::new(1.0, 0.0), |acc, &a| acc * s + a)
    }

    /// The state matrix A and noise vector B of dx = A x dt + B dW (p2 eq 8), in the observer
    /// companion form of [`pararoll_numeric::companion_state_space`].
    pub fn state_space(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        companion_state_space(&self.alpha, self.noise_intensity())
            .expect("LinearFilter::new admits only even orders >= 2")
    }

    /// The noise intensity k√π entering the state space (p2 eqs 7–8).
    fn noise_intensity(&self) -> f64 {
        self.k * std::f64::consts::PI.sqrt()
    }

    /// The exact stationary covariance P of the state, from A P + P Aᵀ + B Bᵀ = 0
    /// ([`pararoll_numeric::companion_stationary_covariance`], the one source of it).
    ///
    /// # Errors
    /// [`FilterError::LinearAlgebra`] if the Lyapunov system is singular (it is not for a
    /// stable filter).
    pub fn stationary_covariance(&self) -> Result<DMatrix<f64>, FilterError> {
        companion_stationary_covariance(&self.alpha, self.noise_intensity())
            .map_err(|_| FilterError::LinearAlgebra("singular Lyapunov system"))
    }

    /// Var x_1 = P_11, which equals ∫₀^∞ S_n dω; m² for an elevation.
    ///
    /// # Errors
    /// As [`LinearFilter::stationary_covariance`].
    pub fn output_variance_m2(&self) -> Result<f64, FilterError> {
        Ok(self.stationary_covariance()?[(0, 0)])
    }
}

impl Spectrum for LinearFilter {
    fn density(&self, omega_rad_s: f64) -> f64 {
        if !(omega_rad_s > 0.0) || !omega_rad_s.is_finite() {
            return 0.0;
        }
        let d = self.denominator(Complex::new(0.0, omega_rad_s)).norm_sqr();
        let m = (self.order() / 2) as i32;
        self.k * self.k * omega_rad_s.powi(2 * m) / d
    }

    fn shape(&self) -> SpectralShape {
        // The least damped pole sets the peak.
        let peak = self
            .poles
            .iter()
            .filter(|p| p.im > 0.0)
            .min_by(|a, b| (-a.re / a.im).total_cmp(&(-b.re / b.im)))
            .map_or_else(
                || {
                    self.poles
                        .iter()
                        .map(Pole::natural_frequency_rad_s)
                        .fold(0.0, f64::max)
                },
                |p| p.im,
            );
        SpectralShape {
            peak_hint_rad_s: peak.max(1e-6),
            lower_rad_s: 0.0,
            upper_rad_s: f64::INFINITY,
            tail_exponent: self.order() as f64,
            breakpoints_rad_s: Vec::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_two_has_its_closed_form_variance() {
        // S_2 = k² ω² / ((α2 − ω²)² + α1² ω²); ∫₀^∞ = k² π/(2 α1).
        let f = LinearFilter::new(vec![0.3, 0.25], 0.2).unwrap();
        let v = f.output_variance_m2().unwrap();
        assert!((v - 0.04 * std::f64::consts::PI / 0.6).abs() < 1e-14);
    }

    #[test]
    fn density_is_the_transfer_function_squared_over_pi() {
        let f =
            LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap();
        for w in [0.2, 0.45, 0.7] {
            let h = f.transfer(Complex::new(0.0, w)).norm_sqr() / std::f64::consts::PI;
            assert!((f.density(w) / h - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn rejects_bad_filters() {
        assert!(matches!(
            LinearFilter::new(vec![], 1.0),
            Err(FilterError::InvalidOrder { order: 0 })
        ));
        assert!(matches!(
            LinearFilter::new(vec![1.0, 2.0, 3.0], 1.0),
            Err(FilterError::InvalidOrder { .. })
        ));
        assert!(matches!(
            LinearFilter::new(vec![-0.1, 1.0], 1.0),
            Err(FilterError::Unstable { .. })
        ));
        assert!(LinearFilter::new(vec![0.1, 1.0], 0.0).is_err());
        assert!(LinearFilter::new(vec![0.1, f64::NAN], 1.0).is_err());
    }
}
