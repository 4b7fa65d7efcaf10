//! Roll with a polynomial GZ curve and GM variation driven by an excitation (p2 eqs 18–21,
//! p1 eq 1.28).

use pararoll_integrate::{OdeSystem, SdeSystem};

use crate::{ShapingFilter, ShipError};
use pararoll_numeric::{finite, non_negative, positive};

/// The calm-water restoring curve GZ(φ)/GM as a function of roll φ (rad).
#[derive(Debug, Clone, PartialEq)]
pub enum Restoring {
    /// GZ/GM = Σ_{n=1..5} γ_{2n−1} φ^{2n−1} (p2 eq 18; γ_1 = 1 for a curve whose slope is GM).
    OddPolynomial([f64; 5]),
    /// A table of GZ/GM at φ ≥ 0 (strictly increasing, first point 0), linearly interpolated,
    /// odd-extended to φ < 0 and held constant beyond the last point.
    Table {
        /// Heel angles, rad.
        phi_rad: Vec<f64>,
        /// GZ/GM at each angle.
        gz_over_gm: Vec<f64>,
    },
}

/// The GM variation ΔGM(y) in m as a function of the effective-wave elevation y (m).
#[derive(Debug, Clone, PartialEq)]
pub enum GmVariation {
    /// ΔGM = Σ_{n=1..N} ρ_n yⁿ, ρ_1 first (p2 eq 19).
    Polynomial(Vec<f64>),
    /// A table of ΔGM (m) against y (m), strictly increasing y, linearly interpolated and held
    /// constant beyond its ends.
    Table {
        /// Elevations, m.
        y_m: Vec<f64>,
        /// ΔGM, m.
        delta_gm_m: Vec<f64>,
    },
}

/// Σ_{i<16} c_i yⁱ by Estrin's scheme, fully unrolled: pairs c_{2i} + c_{2i+1} y, then pairs
/// of pairs with y², y⁴, y⁸. The same value as Horner's rule to rounding, with a dependency
/// chain of four multiply-adds instead of sixteen: on the hot path of an ensemble the latency
/// of Horner's chain, not the arithmetic, sets the speed.
#[inline(always)]
pub(crate) fn estrin16(c: &[f64; 16], y: f64) -> f64 {
    let y2 = y * y;
    let y4 = y2 * y2;
    let y8 = y4 * y4;
    let p = |i: usize| c[2 * i] + c[2 * i + 1] * y;
    let q0 = p(0) + p(1) * y2;
    let q1 = p(2) + p(3) * y2;
    let q2 = p(4) + p(5) * y2;
    let q3 = p(6) + p(7) * y2;
    (q0 + q1 * y4) + (q2 + q3 * y4) * y8
}

fn interpolate(x: &[f64], y: &[f64], v: f64) -> f64 {
    let last = x.len() - 1;
    if v <= x[0] {
        return y[0];
    }
    if v >= x[last] {
        return y[last];
    }
    let hi = x.partition_point(|&xi| xi <= v).min(last);
    let lo = hi - 1;
    y[lo] + (y[hi] - y[lo]) * (v - x[lo]) / (x[hi] - x[lo])
}

fn check_table(name: &'static str, x: &[f64], y: &[f64]) -> Result<(), ShipError> {
    let ok = x.len() == y.len()
        && x.len() >= 2
        && x.iter().chain(y).all(|v| v.is_finite())
        && x.windows(2).all(|w| w[1] > w[0]);
    if ok {
        Ok(())
    } else {
        Err(ShipError::OutOfRange {
            name,
            value: x.len() as f64,
            allowed: "a table of >= 2 finite points with strictly increasing abscissae",
        })
    }
}

/// p2 eq 18: φ̈ + β1 φ̇ + β3 φ̇³ + ω0² GZ(φ)/GM + F(y) φ = 0 with F(y) = (ω0²/GM) ΔGM(y)
/// (p2 eq 19); β1 in 1/s, β3 in s/rad², ω0 in rad/s, GM in m.
#[derive(Debug, Clone, PartialEq)]
pub struct RollModel {
    pub(crate) beta1: f64,
    pub(crate) beta3: f64,
    pub(crate) omega0: f64,
    pub(crate) gm_m: f64,
    pub(crate) restoring: Restoring,
    pub(crate) gm_variation: GmVariation,
    /// ρ_1…ρ_16 zero-padded, when the GM polynomial has at most 16 coefficients.
    pub(crate) gm_fast: Option<[f64; 16]>,
}

impl RollModel {
    /// A roll model.
    ///
    /// # Errors
    /// [`ShipError::OutOfRange`] for negative or non-finite damping, ω0 or GM not > 0,
    /// non-finite coefficients or invalid tables (a restoring table must start at φ = 0).
    pub fn new(
        beta1: f64,
        beta3: f64,
        omega0: f64,
        gm_m: f64,
        restoring: Restoring,
        gm_variation: GmVariation,
    ) -> Result<Self, ShipError> {
        match &restoring {
            Restoring::OddPolynomial(g) => {
                if g.iter().any(|v| !v.is_finite()) {
                    return Err(ShipError::OutOfRange {
                        name: "gamma",
                        value: f64::NAN,
                        allowed: "finite coefficients",
                    });
                }
            }
            Restoring::Table {
                phi_rad,
                gz_over_gm,
            } => {
                check_table("restoring table", phi_rad, gz_over_gm)?;
                if phi_rad[0] != 0.0 {
                    return Err(ShipError::OutOfRange {
                        name: "restoring table",
                        value: phi_rad[0],
                        allowed: "a first heel angle of 0",
                    });
                }
            }
        }
        match &gm_variation {
            GmVariation::Polynomial(r) => {
                if let Some(bad) = r.iter().find(|v| !v.is_finite()) {
                    return Err(ShipError::OutOfRange {
                        name: "rho",
                        value: *bad,
                        allowed: "finite coefficients",
                    });
                }
            }
            GmVariation::Table { y_m, delta_gm_m } => {
                check_table("gm variation table", y_m, delta_gm_m)?
            }
        }
        let gm_fast = match &gm_variation {
            GmVariation::Polynomial(r) if r.len() <= 16 => {
                let mut c = [0.0; 16];
                c[..r.len()].copy_from_slice(r);
                Some(c)
            }
            _ => None,
        };
        Ok(Self {
            gm_fast,
            beta1: non_negative("beta1", beta1)?,
            beta3: non_negative("beta3", beta3)?,
            omega0: positive("omega0", omega0)?,
            gm_m: positive("gm_m", gm_m)?,
            restoring,
            gm_variation,
        })
    }

    /// Natural roll frequency ω0, rad/s.
    pub fn omega0(&self) -> f64 {
        self.omega0
    }

    /// GZ(φ)/GM.
    #[inline(always)]
    pub fn gz_over_gm(&self, phi: f64) -> f64 {
        match &self.restoring {
            Restoring::OddPolynomial(g) => {
                // Estrin in φ²: a short dependency chain (see `estrin16`).
                let p2 = phi * phi;
                let p4 = p2 * p2;
                let low = g[0] + g[1] * p2;
                let high = g[2] + g[3] * p2 + g[4] * p4;
                phi * (low + high * p4)
            }
            Restoring::Table {
                phi_rad,
                gz_over_gm,
            } => phi.signum() * interpolate(phi_rad, gz_over_gm, phi.abs()),
        }
    }

    /// ΔGM(y), m.
    #[inline(always)]
    pub fn delta_gm_m(&self, y: f64) -> f64 {
        if let Some(c) = &self.gm_fast {
            return y * estrin16(c, y);
        }
        match &self.gm_variation {
            GmVariation::Polynomial(r) => y * r.iter().rev().fold(0.0, |acc, &c| acc * y + c),
            GmVariation::Table { y_m, delta_gm_m } => interpolate(y_m, delta_gm_m, y),
        }
    }

    /// Roll acceleration φ̈ at (φ, φ̇) for effective-wave elevation y (p2 eqs 20–21).
    #[inline(always)]
    pub fn acceleration(&self, phi: f64, phi_dot: f64, y: f64) -> f64 {
        let w2 = self.omega0 * self.omega0;
        let g = self.beta1 * phi_dot
            + self.beta3 * phi_dot * phi_dot * phi_dot
            + w2 * self.gz_over_gm(phi);
        -g - w2 / self.gm_m * self.delta_gm_m(y) * phi
    }

    /// The vanishing angle: the smallest φ in (0, π] where GZ falls back to zero, found by a
    /// 0.5° scan and bisection; `None` if GZ stays positive (no capsize angle).
    pub fn vanishing_angle_rad(&self) -> Option<f64> {
        let step = 0.5f64.to_radians();
        let mut a = step;
        while a < std::f64::consts::PI {
            let b = a + step;
            if self.gz_over_gm(b) <= 0.0 && self.gz_over_gm(a) > 0.0 {
                let (mut lo, mut hi) = (a, b);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if self.gz_over_gm(mid) > 0.0 {
                        lo = mid
                    } else {
                        hi = mid
                    }
                }
                return Some(0.5 * (lo + hi));
            }
            a = b;
        }
        None
    }
}

/// The roll model driven by a given excitation y(t) (a synthesised effective wave, or any
/// function of time): state (φ, φ̇). Used with RK4 (p2 uses dt = 0.02 s).
#[derive(Debug, Clone)]
pub struct DrivenRoll<'a, E> {
    /// The model.
    pub model: &'a RollModel,
    /// y(t), m.
    pub excitation: E,
}

impl<E: Fn(f64) -> f64 + Sync> OdeSystem<2> for DrivenRoll<'_, E> {
    #[inline]
    fn rhs(&self, t: f64, x: &[f64; 2]) -> [f64; 2] {
        [
            x[1],
            self.model.acceleration(x[0], x[1], (self.excitation)(t)),
        ]
    }
}

/// Roll and its excitation filter as one Itô system (p2 eq 20): X1 = φ, X2 = φ̇, X3… = the
/// filter state with y = X3; N = 2 + filter order (8 for p2's 6th-order filter).
#[derive(Debug, Clone)]
pub struct RollFilterSde<'a, const N: usize> {
    pub(crate) model: &'a RollModel,
    /// α_1…α_n in the first N − 2 places.
    pub(crate) alpha: [f64; N],
    pub(crate) noise: f64,
}

impl<'a, const N: usize> RollFilterSde<'a, N> {
    /// Couples `model` with `filter` (any [`ShapingFilter`], e.g. a fitted
    /// `pararoll_filter::LinearFilter` with the `filter` feature).
    ///
    /// # Errors
    /// [`ShipError::Inconsistent`] unless N = 2 + filter order; [`ShipError::OutOfRange`] for
    /// a non-finite coefficient or a gain that is not finite and > 0.
    pub fn new<F: ShapingFilter + ?Sized>(
        model: &'a RollModel,
        filter: &F,
    ) -> Result<Self, ShipError> {
        if N != 2 + filter.order() {
            return Err(ShipError::Inconsistent(
                "the state size must be 2 + the filter order",
            ));
        }
        for &a in filter.alpha() {
            finite("filter alpha", a)?;
        }
        let gain = positive("filter gain k", filter.gain())?;
        let mut alpha = [0.0; N];
        alpha[..N - 2].copy_from_slice(filter.alpha());
        Ok(Self {
            model,
            alpha,
            noise: gain * std::f64::consts::PI.sqrt(),
        })
    }

    /// The state [φ (rad), φ̇ (rad/s), y_1 … y_{N−2}] from the roll and the filter state
    /// (e.g. a stationary draw of the filter); filter entries beyond N − 2 are ignored and
    /// missing ones are 0.
    pub fn state(roll_rad: f64, roll_rate_rad_s: f64, filter_state: &[f64]) -> [f64; N] {
        let mut x = [0.0; N];
        x[0] = roll_rad;
        x[1] = roll_rate_rad_s;
        for (xi, yi) in x[2..].iter_mut().zip(filter_state) {
            *xi = *yi;
        }
        x
    }
}

impl<const N: usize> SdeSystem<N, 1> for RollFilterSde<'_, N> {
    #[inline(always)]
    fn drift(&self, _t: f64, x: &[f64; N]) -> [f64; N] {
        let mut a = [0.0; N];
        a[0] = x[1];
        a[1] = self.model.acceleration(x[0], x[1], x[2]);
        let y = x[2];
        for i in 2..N - 1 {
            a[i] = x[i + 1] - self.alpha[i - 2] * y;
        }
        a[N - 1] = -self.alpha[N - 3] * y;
        a
    }

    #[inline(always)]
    fn diffusion_times(&self, _t: f64, _x: &[f64; N], dw: &[f64; 1]) -> [f64; N] {
        let mut b = [0.0; N];
        b[2 + (N - 2) / 2 - 1] = self.noise * dw[0];
        b
    }

    fn additive(&self) -> bool {
        true
    }
}
