//! First-order stochastic averaging of the roll amplitude of [`RollModel`] excited
//! parametrically by the output y of a linear [`ShapingFilter`] (Roberts 1982, "Energy methods
//! for non-linear systems with non-white excitation"; Roberts & Spanos, "Random Vibration and
//! Statistical Linearization", and their 1986 review of stochastic averaging; Dostal & Kreuzer
//! on parametric roll in random seas). docs/theory.md, "Stochastic averaging (crate
//! pararoll-ship)", states every approximation; this module implements it as follows.
//!
//! - The GM variation is linearised statistically about the Gaussian y (variance σ_y² of the
//!   filter): ΔGM(y) ≈ E\[ΔGM\] + a y with a = E\[y ΔGM(y)\]/σ_y² (= ρ1 + 3ρ3σ_y² + … for a
//!   polynomial). The mean E\[ΔGM\]/GM = δ (= (ρ2σ_y² + 3ρ4σ_y⁴ + …)/GM) shifts the stiffness;
//!   ε(t) = a y(t)/GM is the parametric excitation.
//! - The roll is φ = A cos θ, φ̇ = −A ω(A) sin θ with the first-harmonic (harmonic-balance)
//!   frequency ω(A)² = ω0² (k(A) + δ), k(A) = (1/πA) ∫₀^{2π} GZ/GM(A cos θ) cos θ dθ.
//! - Intensity κ(A) = π ω0⁴ Φ_ε(2ω(A)) / ω(A)² with Φ_ε the two-sided density of ε; the filter
//!   crate's densities are one-sided (S_y = k² ω^{2m}/|D(iω)|², ∫₀^∞ S_y dω = σ_y²), so
//!   Φ_ε = (a/GM)² S_y/2 and κ(A) = (π/2) ω0⁴ (a/GM)² S_y(2ω(A)) / ω(A)².
//! - Itô equation dA = m(A) dt + σ(A) dB with
//!   m(A) = −β1 A/2 − (3/8) β3 ω(A)² A³ + (κ(A) A/8)(3 − d ln ω/d ln A) and σ²(A) = κ(A) A²/4.

use std::ops::Bound::{Excluded, Included};

use nalgebra::{Complex, DMatrix};
use pararoll_numeric::{above, finite, in_range, polynomial_roots, positive, solve_lyapunov};

use crate::{RollModel, ShapingFilter, ShipError};

/// Intervals N of the amplitude grid A_i = A_cap (i/N)², i = 0…N: quadratic clustering
/// resolves the A^(ν−1) behaviour at small amplitude (the first node is A_cap/N²).
pub const AMPLITUDE_GRID_INTERVALS: usize = 4000;

/// The amplitude cap is lowered to where the effective stiffness ω(A)²/ω0² falls to this
/// fraction of its upright value (the averaging needs an oscillation with a frequency).
pub const STIFFNESS_FLOOR_FRACTION: f64 = 0.01;

/// Midpoint nodes on a quarter period for the harmonic-balance integral (exact for an odd
/// polynomial GZ up to degree 4·64 − 2).
const PHASE_NODES: usize = 64;
/// Simpson intervals and half-width (in standard deviations) of the Gaussian expectations.
const GAUSS_INTERVALS: usize = 2000;
const GAUSS_HALF_WIDTH: f64 = 10.0;
/// Step of the central difference of the stiffness in A, rad.
const DERIVATIVE_STEP_RAD: f64 = 1e-6;
/// Scan steps of the stiffness-floor search below the nominal cap.
const CAP_SCAN_STEPS: usize = 400;
/// Scales tried when bracketing a threshold: \[1/2^40, 2^40\] times the current gain.
const BRACKET_DOUBLINGS: usize = 40;

/// The stationary roll predicted by stochastic averaging ([`StochasticAveraging::stationary`]).
#[derive(Debug, Clone, PartialEq)]
pub enum AveragedRoll {
    /// The almost-sure (Lyapunov) exponent of A at A → 0 is ≤ 0: the stationary density is not
    /// normalisable at A = 0, almost every path decays and the stationary roll is upright.
    Upright {
        /// λ = κ(0)/4 − β1/2, 1/s (≤ 0).
        lyapunov_exponent_per_s: f64,
    },
    /// A stationary rolling state exists (λ > 0).
    Rolling {
        /// E\[φ²\] = E\[A²\]/2, rad².
        mean_square_rad2: f64,
        /// E\[φ⁴\] = 3 E\[A⁴\]/8, rad⁴.
        fourth_moment_rad4: f64,
        /// E\[φ⁴\]/E\[φ²\]² (3 for Gaussian roll).
        kurtosis: f64,
        /// (A in rad, p(A) in 1/rad) at the grid nodes A_i > 0, normalised on \[0, A_cap\].
        amplitude_pdf: Vec<(f64, f64)>,
        /// The amplitude cap A_cap, rad (a reflecting end of the averaged equation).
        amplitude_cap_rad: f64,
        /// λ = κ(0)/4 − β1/2, 1/s (> 0).
        lyapunov_exponent_per_s: f64,
    },
}

/// Scale factors s on the filter gain k (y ∝ s, so s ∝ H1/3) at which the upright state
/// loses stability ([`StochasticAveraging::thresholds`]), relative to the current gain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExcitationThresholds {
    /// d/dt E\[A²\] = (κ(0) − β1) E\[A²\] crosses zero (κ(0) = β1).
    pub mean_square_scale: f64,
    /// The Lyapunov exponent κ(0)/4 − β1/2 crosses zero (κ(0) = 2β1).
    pub almost_sure_scale: f64,
}

/// First-order stochastic averaging of the roll amplitude A of a [`RollModel`] driven
/// parametrically by a [`ShapingFilter`]'s output (see the module notes for m(A), σ²(A)).
///
/// ```
/// use pararoll_ship::{
///     AveragedRoll, GmVariation, Restoring, RollModel, ShapingFilter, StochasticAveraging,
/// };
/// /// p2 Table 1's filter (H1/3 = 5 m).
/// struct Table1;
/// impl ShapingFilter for Table1 {
///     fn alpha(&self) -> &[f64] {
///         &[0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140]
///     }
///     fn gain(&self) -> f64 {
///         0.0459
///     }
/// }
/// let model = RollModel::new(
///     3.64e-3,
///     4.25,
///     std::f64::consts::TAU / 25.1,
///     1.965,
///     Restoring::OddPolynomial([1.0, 0.961, -1.625, 0.367, 0.0202]),
///     GmVariation::Polynomial(vec![0.610, 0.031, -0.0030, -0.00013]),
/// )?;
/// let averaging = StochasticAveraging::new(&model, &Table1)?;
/// let t = averaging.thresholds()?;
/// assert!(t.mean_square_scale < t.almost_sure_scale && t.almost_sure_scale < 1.0);
/// if let AveragedRoll::Rolling { mean_square_rad2, .. } = averaging.stationary()? {
///     assert!((mean_square_rad2 - 0.0396).abs() < 1e-3);
/// } else {
///     panic!("the C11-class ship rolls at H1/3 = 5 m");
/// }
/// # Ok::<(), pararoll_ship::ShipError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct StochasticAveraging {
    model: RollModel,
    alpha: Vec<f64>,
    gain: f64,
    requested_cap_rad: Option<f64>,
    variance_m2: f64,
    mean_shift: f64,
    modulation_per_m: f64,
    cap_rad: f64,
}

/// The coefficients of the averaged equation at one amplitude.
#[derive(Debug, Clone, Copy)]
struct Local {
    omega2: f64,
    kappa: f64,
    /// d ln ω / d ln A.
    elasticity: f64,
}

fn bad(name: &'static str, value: f64, allowed: &'static str) -> ShipError {
    ShipError::OutOfRange {
        name,
        value,
        allowed,
    }
}

/// E\[f(σ Z)\] for Z standard normal, by Simpson's rule on |Z| ≤ 10.
fn gaussian_mean(f: impl Fn(f64) -> f64, sd: f64) -> f64 {
    let h = 2.0 * GAUSS_HALF_WIDTH / GAUSS_INTERVALS as f64;
    let norm = 1.0 / (2.0 * std::f64::consts::PI).sqrt();
    let mut sum = 0.0;
    for i in 0..=GAUSS_INTERVALS {
        let z = -GAUSS_HALF_WIDTH + h * i as f64;
        let w = if i == 0 || i == GAUSS_INTERVALS {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        sum += w * f(sd * z) * norm * (-0.5 * z * z).exp();
    }
    sum * h / 3.0
}

/// ∫_a^b A^(μ−1) q(A) dA for q linear between q_a and q_b (μ > 0, 0 ≤ a < b): exact weights
/// for the power, so an integrable singularity at A = 0 costs no accuracy.
fn product_integral(a: f64, b: f64, qa: f64, qb: f64, mu: f64) -> f64 {
    let (i0, i1_minus_a_i0) = if a == 0.0 {
        (b.powf(mu) / mu, b.powf(mu + 1.0) / (mu + 1.0))
    } else {
        let l = (b / a).ln();
        let e0 = (mu * l).exp_m1() / mu;
        let e1 = ((mu + 1.0) * l).exp_m1() / (mu + 1.0);
        (a.powf(mu) * e0, a.powf(mu + 1.0) * (e1 - e0))
    };
    qa * i0 + (qb - qa) / (b - a) * i1_minus_a_i0
}

/// Checks the filter coefficients: even order ≥ 2, finite α, gain finite and > 0, every pole
/// in the left half-plane.
fn check_filter(alpha: &[f64], gain: f64) -> Result<(), ShipError> {
    let n = alpha.len();
    if n < 2 || n % 2 == 1 {
        return Err(bad("filter order", n as f64, "an even order >= 2"));
    }
    for &a in alpha {
        finite("filter alpha", a)?;
    }
    positive("filter gain k", gain)?;
    let worst = polynomial_roots(alpha)
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max);
    if !(worst < 0.0) {
        return Err(bad(
            "filter alpha",
            worst,
            "a stable filter (every pole with a negative real part)",
        ));
    }
    Ok(())
}

/// The stationary variance of the filter output, P_11 of A P + P Aᵀ + B Bᵀ = 0 in the
/// observable canonical form of p2 eq 8 (noise k√π dW into state m = n/2), m².
fn output_variance_m2(alpha: &[f64], gain: f64) -> Result<f64, ShipError> {
    let n = alpha.len();
    let mut a = DMatrix::<f64>::zeros(n, n);
    for i in 0..n {
        a[(i, 0)] = -alpha[i];
        if i + 1 < n {
            a[(i, i + 1)] = 1.0;
        }
    }
    let mut q = DMatrix::<f64>::zeros(n, n);
    q[(n / 2 - 1, n / 2 - 1)] = gain * gain * std::f64::consts::PI;
    let p = solve_lyapunov(&a, &q).map_err(|_| {
        ShipError::Inconsistent("the filter's Lyapunov equation is singular (unstable filter)")
    })?;
    Ok(above(
        "filter output variance (m^2)",
        p[(0, 0)],
        0.0,
        "a finite positive stationary variance",
    )?)
}

impl StochasticAveraging {
    /// The averaged roll amplitude of `model` driven by `filter` (any [`ShapingFilter`], e.g.
    /// `pararoll_filter::LinearFilter` with the `filter` feature). The amplitude cap is the
    /// vanishing angle of GZ ([`RollModel::vanishing_angle_rad`]), or π when GZ never
    /// vanishes, lowered to where ω(A)² falls to [`STIFFNESS_FLOOR_FRACTION`] of ω(0)².
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] naming `filter order` (not even and ≥ 2), `filter alpha`
    /// (non-finite, or a pole with a non-negative real part), `filter gain k` (not finite and
    /// positive), `filter output variance (m^2)`, `mean GM variation E[ΔGM] (m)` or
    /// `GM modulation gain (1/m)` (non-finite), or `upright stiffness` (ω(0)²/ω0² =
    /// GZ slope + E\[ΔGM\]/GM not positive).
    pub fn new<F: ShapingFilter + ?Sized>(
        model: &RollModel,
        filter: &F,
    ) -> Result<Self, ShipError> {
        Self::build(model.clone(), filter.alpha().to_vec(), filter.gain(), None)
    }

    /// The same model and filter with the filter gain multiplied by `scale` (H1/3 scales the
    /// gain linearly).
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] naming `excitation scale` unless finite and > 0, and the
    /// errors of [`StochasticAveraging::new`] at the scaled gain.
    pub fn with_excitation_scale(&self, scale: f64) -> Result<Self, ShipError> {
        positive("excitation scale", scale)?;
        Self::build(
            self.model.clone(),
            self.alpha.clone(),
            self.gain * scale,
            self.requested_cap_rad,
        )
    }

    /// The same averaging with the nominal amplitude cap `cap_rad` in (0, π] instead of the
    /// vanishing angle (still lowered by the stiffness floor).
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] naming `amplitude cap (rad)` outside (0, π].
    pub fn with_amplitude_cap_rad(&self, cap_rad: f64) -> Result<Self, ShipError> {
        let zero_to_pi = (Excluded(0.0), Included(std::f64::consts::PI));
        in_range("amplitude cap (rad)", cap_rad, zero_to_pi, "(0, pi] rad")?;
        Self::build(
            self.model.clone(),
            self.alpha.clone(),
            self.gain,
            Some(cap_rad),
        )
    }

    fn build(
        model: RollModel,
        alpha: Vec<f64>,
        gain: f64,
        requested_cap_rad: Option<f64>,
    ) -> Result<Self, ShipError> {
        check_filter(&alpha, gain)?;
        let variance_m2 = output_variance_m2(&alpha, gain)?;
        let sd = variance_m2.sqrt();
        let mean_gm = gaussian_mean(|y| model.delta_gm_m(y), sd);
        let linear_gm = gaussian_mean(|y| y * model.delta_gm_m(y), sd) / variance_m2;
        finite("mean GM variation E[ΔGM] (m)", mean_gm)?;
        finite("GM modulation gain (1/m)", linear_gm)?;
        let mut s = Self {
            mean_shift: mean_gm / model.gm_m,
            modulation_per_m: linear_gm / model.gm_m,
            model,
            alpha,
            gain,
            requested_cap_rad,
            variance_m2,
            cap_rad: 0.0,
        };
        let upright = above(
            "upright stiffness",
            s.stiffness(0.0),
            0.0,
            "GZ slope at 0 + E[ΔGM]/GM > 0 (the ship must be stable upright)",
        )?;
        s.cap_rad = s.find_cap(upright);
        Ok(s)
    }

    /// The nominal cap lowered to the first amplitude where the stiffness reaches the floor.
    fn find_cap(&self, upright: f64) -> f64 {
        let nominal = self
            .requested_cap_rad
            .or_else(|| self.model.vanishing_angle_rad())
            .unwrap_or(std::f64::consts::PI);
        let floor = STIFFNESS_FLOOR_FRACTION * upright;
        let above = |a: f64| self.stiffness(a) > floor;
        let step = nominal / CAP_SCAN_STEPS as f64;
        for i in 1..=CAP_SCAN_STEPS {
            let hi = step * i as f64;
            if !above(hi) {
                let mut lo = hi - step;
                let mut hi = hi;
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if above(mid) { lo = mid } else { hi = mid }
                }
                return lo;
            }
        }
        nominal
    }

    /// The harmonic-balance stiffness k(A) = (1/πA) ∫₀^{2π} GZ/GM(A cos θ) cos θ dθ, by the
    /// midpoint rule on a quarter period (GZ odd); its A → 0 limit is the GZ slope at 0.
    fn harmonic_stiffness(&self, a: f64) -> f64 {
        let a = a.abs().max(1e-8);
        let h = std::f64::consts::FRAC_PI_2 / PHASE_NODES as f64;
        let sum: f64 = (0..PHASE_NODES)
            .map(|j| {
                let c = ((j as f64 + 0.5) * h).cos();
                self.model.gz_over_gm(a * c) * c
            })
            .sum();
        4.0 / (std::f64::consts::PI * a) * h * sum
    }

    /// ω(A)²/ω0² = k(A) + δ.
    fn stiffness(&self, a: f64) -> f64 {
        self.harmonic_stiffness(a) + self.mean_shift
    }

    fn local(&self, a: f64) -> Local {
        let w0 = self.model.omega0;
        let k = self.stiffness(a);
        let omega2 = w0 * w0 * k;
        let h = DERIVATIVE_STEP_RAD;
        // k is even in A, so the central difference is valid down to A = 0.
        let dk =
            (self.harmonic_stiffness(a + h) - self.harmonic_stiffness((a - h).abs())) / (2.0 * h);
        let g = self.modulation_per_m;
        let kappa = 0.5
            * std::f64::consts::PI
            * w0.powi(4)
            * g
            * g
            * self.excitation_spectrum_m2_s(2.0 * omega2.sqrt())
            / omega2;
        Local {
            omega2,
            kappa,
            elasticity: a * dk / (2.0 * k),
        }
    }

    /// m(A)/A, 1/s: −β1/2 − (3/8) β3 ω² A² + κ (3 − d ln ω/d ln A)/8.
    fn drift_over_amplitude(&self, a: f64, l: &Local) -> f64 {
        -0.5 * self.model.beta1 - 0.375 * self.model.beta3 * l.omega2 * a * a
            + l.kappa * (3.0 - l.elasticity) / 8.0
    }

    fn check_amplitude(&self, a: f64) -> Result<f64, ShipError> {
        Ok(in_range(
            "amplitude (rad)",
            a,
            0.0..=self.cap_rad,
            "[0, amplitude cap] rad (see amplitude_cap_rad)",
        )?)
    }

    /// The one-sided spectral density of the filter output at the current gain,
    /// S_y(ω) = k² ω^{2m}/|D(iω)|² (the filter crate's convention: ∫₀^∞ S_y dω = σ_y²),
    /// m²·s/rad; 0 for ω ≤ 0 or non-finite ω.
    pub fn excitation_spectrum_m2_s(&self, omega_rad_s: f64) -> f64 {
        if !(omega_rad_s > 0.0 && omega_rad_s.is_finite()) {
            return 0.0;
        }
        let s = Complex::new(0.0, omega_rad_s);
        let d = self
            .alpha
            .iter()
            .fold(Complex::new(1.0, 0.0), |acc, &a| acc * s + a)
            .norm_sqr();
        let m = (self.alpha.len() / 2) as i32;
        self.gain * self.gain * omega_rad_s.powi(2 * m) / d
    }

    /// The stationary variance σ_y² of the filter output at the current gain, m².
    pub fn excitation_variance_m2(&self) -> f64 {
        self.variance_m2
    }

    /// δ = E\[ΔGM(y)\]/GM, the mean shift of the stiffness ω(A)²/ω0² (dimensionless).
    pub fn mean_stiffness_shift(&self) -> f64 {
        self.mean_shift
    }

    /// a/GM = E\[y ΔGM(y)\]/(σ_y² GM), the gain of ε = (a/GM) y, 1/m (ρ1/GM for linear ΔGM).
    pub fn modulation_gain_per_m(&self) -> f64 {
        self.modulation_per_m
    }

    /// The amplitude cap A_cap, rad.
    pub fn amplitude_cap_rad(&self) -> f64 {
        self.cap_rad
    }

    /// The harmonic-balance roll frequency ω(A) = ω0 √(k(A) + δ), rad/s.
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] naming `amplitude (rad)` outside \[0, A_cap\].
    pub fn frequency_rad_s(&self, amplitude_rad: f64) -> Result<f64, ShipError> {
        let a = self.check_amplitude(amplitude_rad)?;
        Ok(self.local(a).omega2.sqrt())
    }

    /// The parametric intensity κ(A) = (π/2) ω0⁴ (a/GM)² S_y(2ω(A))/ω(A)², 1/s.
    ///
    /// # Errors
    /// As [`StochasticAveraging::frequency_rad_s`].
    pub fn intensity_per_s(&self, amplitude_rad: f64) -> Result<f64, ShipError> {
        let a = self.check_amplitude(amplitude_rad)?;
        Ok(self.local(a).kappa)
    }

    /// The drift m(A) of the averaged Itô equation, rad/s.
    ///
    /// # Errors
    /// As [`StochasticAveraging::frequency_rad_s`].
    pub fn drift_rad_per_s(&self, amplitude_rad: f64) -> Result<f64, ShipError> {
        let a = self.check_amplitude(amplitude_rad)?;
        Ok(a * self.drift_over_amplitude(a, &self.local(a)))
    }

    /// The squared diffusion σ²(A) = κ(A) A²/4 of the averaged Itô equation, rad²/s.
    ///
    /// # Errors
    /// As [`StochasticAveraging::frequency_rad_s`].
    pub fn diffusion_squared_rad2_per_s(&self, amplitude_rad: f64) -> Result<f64, ShipError> {
        let a = self.check_amplitude(amplitude_rad)?;
        Ok(self.local(a).kappa * a * a / 4.0)
    }

    /// The almost-sure exponent of A at small amplitude, λ = κ(0)/4 − β1/2, 1/s.
    pub fn lyapunov_exponent_per_s(&self) -> f64 {
        0.25 * self.local(0.0).kappa - 0.5 * self.model.beta1
    }

    /// The growth rate of E\[A²\] at small amplitude, κ(0) − β1, 1/s.
    pub fn mean_square_growth_rate_per_s(&self) -> f64 {
        self.local(0.0).kappa - self.model.beta1
    }
}

impl StochasticAveraging {
    /// The stationary solution of the Fokker–Planck equation of the averaged amplitude,
    /// p(A) ∝ (1/σ²(A)) exp(∫ 2m/σ² dA) on \[0, A_cap\] (zero probability flux: A_cap is a
    /// reflecting end). Near A = 0, p ∝ A^(ν−1) with ν = 8λ/κ(0); it is normalisable there only
    /// for λ > 0. p is written A^(ν−1) q(A) with q smooth, q tabulated on the grid of
    /// [`AMPLITUDE_GRID_INTERVALS`] and integrated with exact weights for the power. Roll is
    /// φ = A cos θ with θ uniform, so E\[φ²\] = E\[A²\]/2 and E\[φ⁴\] = 3E\[A⁴\]/8.
    ///
    /// # Errors
    /// [`ShipError::Inconsistent`] if the coefficients or the normalisation are not finite on
    /// the grid (never silently NaN).
    pub fn stationary(&self) -> Result<AveragedRoll, ShipError> {
        let lambda = self.lyapunov_exponent_per_s();
        if !lambda.is_finite() {
            return Err(ShipError::Inconsistent(
                "the averaged Lyapunov exponent is not finite",
            ));
        }
        if lambda <= 0.0 {
            return Ok(AveragedRoll::Upright {
                lyapunov_exponent_per_s: lambda,
            });
        }
        let nu = 8.0 * lambda / self.local(0.0).kappa;
        let (nodes, ln_q) = self.smooth_factor()?;
        let shift = ln_q.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let q: Vec<f64> = ln_q.iter().map(|v| (v - shift).exp()).collect();
        let moment = |j: f64| -> f64 {
            (0..nodes.len() - 1)
                .map(|i| product_integral(nodes[i], nodes[i + 1], q[i], q[i + 1], nu + j))
                .sum()
        };
        let z = moment(0.0);
        let (a2, a4) = (moment(2.0) / z, moment(4.0) / z);
        if !(z > 0.0 && z.is_finite() && a2.is_finite() && a4.is_finite() && a2 > 0.0) {
            return Err(ShipError::Inconsistent(
                "the stationary amplitude density could not be normalised on the grid",
            ));
        }
        let amplitude_pdf = nodes
            .iter()
            .zip(&ln_q)
            .skip(1)
            .map(|(&a, &lq)| (a, ((nu - 1.0) * a.ln() + lq - shift).exp() / z))
            .collect();
        let (m2, m4) = (0.5 * a2, 0.375 * a4);
        Ok(AveragedRoll::Rolling {
            mean_square_rad2: m2,
            fourth_moment_rad4: m4,
            kurtosis: m4 / (m2 * m2),
            amplitude_pdf,
            amplitude_cap_rad: self.cap_rad,
            lyapunov_exponent_per_s: lambda,
        })
    }

    /// The grid A_i = A_cap (i/N)² and ln q(A_i) = H(A_i) − ln κ(A_i) (up to a constant), with
    /// H = ∫₀^A h, h = 2m/σ² − (ν + 1)/A = (8/A)(m/(Aκ) − m/(Aκ)|₀) regular at 0 (trapezoid).
    fn smooth_factor(&self) -> Result<(Vec<f64>, Vec<f64>), ShipError> {
        let n = AMPLITUDE_GRID_INTERVALS;
        let l0 = self.local(0.0);
        let ratio0 = self.drift_over_amplitude(0.0, &l0) / l0.kappa;
        let mut nodes = Vec::with_capacity(n + 1);
        let mut ln_q = Vec::with_capacity(n + 1);
        let (mut integral, mut h_prev, mut a_prev) = (0.0, 0.0, 0.0);
        for i in 0..=n {
            let a = self.cap_rad * (i as f64 / n as f64).powi(2);
            let (l, h) = if i == 0 {
                (l0, 0.0)
            } else {
                let l = self.local(a);
                (
                    l,
                    8.0 * (self.drift_over_amplitude(a, &l) / l.kappa - ratio0) / a,
                )
            };
            integral += 0.5 * (h + h_prev) * (a - a_prev);
            let v = integral - l.kappa.ln();
            if !v.is_finite() {
                return Err(ShipError::Inconsistent(
                    "the averaged drift or intensity is not finite on the amplitude grid",
                ));
            }
            nodes.push(a);
            ln_q.push(v);
            (h_prev, a_prev) = (h, a);
        }
        Ok((nodes, ln_q))
    }

    /// The scale factors s on the current filter gain at which the mean-square growth rate
    /// κ(0) − β1 and the Lyapunov exponent κ(0)/4 − β1/2 cross zero, each by bisection in
    /// ln s (to a relative 1e-12) after bracketing by doubling from s = 1. In the linear case
    /// (κ ∝ s², no mean shift) almost_sure_scale = √2 · mean_square_scale.
    ///
    /// # Errors
    /// [`ShipError::Inconsistent`] when no crossing lies in \[2^−40, 2^40\] (e.g. β1 = 0, or no
    /// modulation), and the errors of [`StochasticAveraging::with_excitation_scale`].
    pub fn thresholds(&self) -> Result<ExcitationThresholds, ShipError> {
        Ok(ExcitationThresholds {
            mean_square_scale: self.crossing(Self::mean_square_growth_rate_per_s)?,
            almost_sure_scale: self.crossing(Self::lyapunov_exponent_per_s)?,
        })
    }

    fn crossing(&self, rate: fn(&Self) -> f64) -> Result<f64, ShipError> {
        let at = |s: f64| -> Result<f64, ShipError> { Ok(rate(&self.with_excitation_scale(s)?)) };
        let mut hi = 1.0;
        let mut tries = 0;
        while !(at(hi)? > 0.0) {
            hi *= 2.0;
            tries += 1;
            if tries > BRACKET_DOUBLINGS {
                return Err(ShipError::Inconsistent(
                    "the upright roll stays stable up to 2^40 times the excitation: no threshold",
                ));
            }
        }
        let mut lo = 0.5 * hi;
        tries = 0;
        while at(lo)? > 0.0 {
            lo *= 0.5;
            tries += 1;
            if tries > BRACKET_DOUBLINGS {
                return Err(ShipError::Inconsistent(
                    "the upright roll is unstable down to 2^-40 times the excitation (no linear damping?): no threshold",
                ));
            }
        }
        while hi / lo - 1.0 > 1e-12 {
            let mid = (lo * hi).sqrt();
            if !(mid > lo && mid < hi) {
                break;
            }
            if at(mid)? > 0.0 { hi = mid } else { lo = mid }
        }
        Ok((lo * hi).sqrt())
    }
}
