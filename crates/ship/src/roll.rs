//! Roll with a polynomial GZ curve and GM variation driven by an excitation (p2 eqs 18–21,
//! p1 eq 1.28).

use pararoll_integrate::{OdeSystem, SdeSystem};

use crate::roll_algebra::{RollAlgebra, ScalarAlgebra, estrin16, horner};
use crate::{ShapingFilter, ShipError};
use pararoll_numeric::{above, finite, in_range, interpolate_held, non_negative, positive};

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

fn check_table(name: &'static str, x: &[f64], y: &[f64]) -> Result<(), ShipError> {
    let bad = |value: f64, allowed: &'static str| {
        Err(ShipError::OutOfRange {
            name,
            value,
            allowed,
        })
    };
    if x.len() != y.len() || x.len() < 2 {
        return bad(
            x.len() as f64,
            "a table of >= 2 points, as many values as abscissae",
        );
    }
    for &v in x.iter().chain(y) {
        in_range(name, v, .., "finite abscissae and values")?;
    }
    if let Some(w) = x.windows(2).find(|w| !(w[1] > w[0])) {
        return bad(
            w[1],
            "strictly increasing abscissae (no repeated or falling entry)",
        );
    }
    Ok(())
}

/// Largest |GZ(0)| (in the table's units: GZ/GM, or m) a restoring table may have.
pub const TABLE_ZERO_TOLERANCE: f64 = 1e-6;

/// Checks a tabulated GZ (or GZ/GM) curve against heel: at least 2 finite points, heels
/// strictly increasing within [−π, π] rad (±180°), and GZ(0) = 0 (the value interpolated at
/// φ = 0, when the table spans it, within [`TABLE_ZERO_TOLERANCE`]: an upright ship has no
/// heeling arm). `name` names the table in the caller's words.
///
/// # Errors
/// [`ShipError::OutOfRange`] naming `name` and the allowed range of the first check that fails.
pub fn check_gz_table(name: &'static str, heels_rad: &[f64], gz: &[f64]) -> Result<(), ShipError> {
    check_table(name, heels_rad, gz)?;
    let pi = std::f64::consts::PI;
    for &h in heels_rad {
        in_range(name, h, -pi..=pi, "heels within [-pi, pi] rad (±180°)")?;
    }
    let (first, last) = (heels_rad[0], heels_rad[heels_rad.len() - 1]);
    if first <= 0.0 && last >= 0.0 {
        in_range(
            name,
            interpolate_held(heels_rad, gz, 0.0),
            -TABLE_ZERO_TOLERANCE..=TABLE_ZERO_TOLERANCE,
            "GZ(0) = 0 within 1e-6 (an upright ship has no heeling arm)",
        )?;
    }
    Ok(())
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
    /// non-finite coefficients or invalid tables: a restoring table as [`check_gz_table`]
    /// (heels strictly increasing in [0, π], GZ(0) = 0) and starting at φ = 0; a GM table
    /// with strictly increasing elevations and ΔGM(0) = 0 (to 1e-6 m).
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
                for &v in g {
                    in_range("gamma", v, .., "finite coefficients")?;
                }
            }
            Restoring::Table {
                phi_rad,
                gz_over_gm,
            } => {
                check_gz_table("restoring table", phi_rad, gz_over_gm)?;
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
                for &v in r {
                    in_range("rho", v, .., "finite coefficients")?;
                }
            }
            GmVariation::Table { y_m, delta_gm_m } => {
                check_table("gm variation table", y_m, delta_gm_m)?;
                in_range(
                    "gm variation table",
                    interpolate_held(y_m, delta_gm_m, 0.0),
                    -TABLE_ZERO_TOLERANCE..=TABLE_ZERO_TOLERANCE,
                    "ΔGM(0) = 0 within 1e-6 m (no wave, no GM change; the table held at its ends must still give 0 at y = 0)",
                )?;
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
            gm_m: above(
                "gm_m",
                gm_m,
                0.0,
                "(0, inf) m, finite: an upright ship (GM > 0 is stable in calm water)",
            )?,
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
        self.gz_over_gm_in(&ScalarAlgebra, &phi)
    }

    /// ΔGM(y), m.
    #[inline(always)]
    pub fn delta_gm_m(&self, y: f64) -> f64 {
        self.delta_gm_in(&ScalarAlgebra, &y)
    }

    /// Roll acceleration φ̈ (rad/s²) at (φ, φ̇) for effective-wave elevation y (p2 eqs 20–21).
    #[inline(always)]
    pub fn acceleration(&self, phi: f64, phi_dot: f64, y: f64) -> f64 {
        self.acceleration_in(&ScalarAlgebra, &phi, &phi_dot, &y)
    }

    /// GZ(φ)/GM in any [`RollAlgebra`] (p2 eq 18): the odd polynomial by Estrin's scheme in φ²
    /// (a short dependency chain), a table lane by lane (odd-extended, held beyond its end).
    #[inline(always)]
    pub fn gz_over_gm_in<A: RollAlgebra>(&self, alg: &A, phi: &A::Value) -> A::Value {
        match &self.restoring {
            Restoring::OddPolynomial(g) => {
                let p2 = alg.mul(phi, phi);
                let p4 = alg.mul(&p2, &p2);
                let low = alg.add(&alg.constant(g[0]), &alg.mul(&alg.constant(g[1]), &p2));
                let high = alg.add(
                    &alg.add(&alg.constant(g[2]), &alg.mul(&alg.constant(g[3]), &p2)),
                    &alg.mul(&alg.constant(g[4]), &p4),
                );
                alg.mul(phi, &alg.add(&low, &alg.mul(&high, &p4)))
            }
            Restoring::Table {
                phi_rad,
                gz_over_gm,
            } => alg.map(phi, |p| {
                p.signum() * interpolate_held(phi_rad, gz_over_gm, p.abs())
            }),
        }
    }

    /// ΔGM(y) (m) in any [`RollAlgebra`] (p2 eq 19): y times the polynomial (Estrin's scheme up
    /// to 16 coefficients, Horner's rule beyond), or a table lane by lane.
    #[inline(always)]
    pub fn delta_gm_in<A: RollAlgebra>(&self, alg: &A, y: &A::Value) -> A::Value {
        if let Some(c) = &self.gm_fast {
            return alg.mul(y, &estrin16(alg, c, y));
        }
        match &self.gm_variation {
            GmVariation::Polynomial(r) => alg.mul(y, &horner(alg, r, y)),
            GmVariation::Table { y_m, delta_gm_m } => {
                alg.map(y, |v| interpolate_held(y_m, delta_gm_m, v))
            }
        }
    }

    /// p2 eqs 18–21 once, in any [`RollAlgebra`]: the roll acceleration
    /// φ̈ = −(β1 φ̇ + β3 φ̇³ + ω0² GZ(φ)/GM) − (ω0²/GM) ΔGM(y) φ (rad/s²) at roll `phi` (rad),
    /// roll rate `phi_dot` (rad/s) and effective elevation `y` (m). The one-path step, the
    /// SIMD lanes and the closure's polynomial drift all come from this function.
    #[inline(always)]
    pub fn acceleration_in<A: RollAlgebra>(
        &self,
        alg: &A,
        phi: &A::Value,
        phi_dot: &A::Value,
        y: &A::Value,
    ) -> A::Value {
        let w2 = self.omega0 * self.omega0;
        let gz = self.gz_over_gm_in(alg, phi);
        let dgm = self.delta_gm_in(alg, y);
        let cube = alg.mul(
            &alg.mul(&alg.mul(&alg.constant(self.beta3), phi_dot), phi_dot),
            phi_dot,
        );
        let damping = alg.add(&alg.mul(&alg.constant(self.beta1), phi_dot), &cube);
        let g = alg.add(&damping, &alg.mul(&alg.constant(w2), &gz));
        alg.sub(
            &alg.neg(&g),
            &alg.mul(&alg.mul(&alg.constant(w2 / self.gm_m), &dgm), phi),
        )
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
    /// [`ShipError::Inconsistent`] unless N = 2 + filter order and the order is even and
    /// ≥ 2; [`ShipError::OutOfRange`] for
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
        crate::shaping_filter::check_filter_order(filter.order())?;
        for &a in filter.alpha() {
            finite("filter alpha", a)?;
        }
        let gain = positive("filter gain k", filter.gain())?;
        let mut alpha = [0.0; N];
        alpha[..N - 2].copy_from_slice(filter.alpha());
        Ok(Self {
            model,
            alpha,
            noise: noise_intensity(gain),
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

/// The state row the filter's white noise enters: filter state n/2 of a filter of order n
/// (p2 eq 8), state 2 + n/2 − 1 of the roll + filter system.
#[inline(always)]
pub(crate) const fn noise_row(filter_order: usize) -> usize {
    2 + pararoll_numeric::companion_noise_row(filter_order)
}

/// The noise intensity k√π of a filter of gain k (p2 eq 7).
#[inline(always)]
pub(crate) fn noise_intensity(gain: f64) -> f64 {
    gain * std::f64::consts::PI.sqrt()
}

/// p2 eq 20's drift once, in any [`RollAlgebra`]: `out[0]` = X2, `out[1]` = the roll
/// acceleration of `model` with y = X3, and the filter rows `out[2 + i]` = X_{3+i} − α_i X3
/// (the last −α_n X3), for the state `x` = (φ, φ̇, filter states) of length 2 + `alpha.len()`.
#[inline(always)]
pub(crate) fn roll_filter_drift<A: RollAlgebra>(
    model: &RollModel,
    alpha: &[f64],
    alg: &A,
    x: &[A::Value],
    out: &mut [A::Value],
) {
    let n = x.len();
    out[0] = x[1].clone();
    out[1] = model.acceleration_in(alg, &x[0], &x[1], &x[2]);
    for i in 2..n {
        let a = alg.constant(alpha[i - 2]);
        out[i] = if i + 1 < n {
            alg.sub(&x[i + 1], &alg.mul(&a, &x[2]))
        } else {
            alg.mul(&alg.neg(&a), &x[2])
        };
    }
}

impl<const N: usize> RollFilterSde<'_, N> {
    /// The drift of p2 eq 20 in any [`RollAlgebra`] (the one definition behind the one-path
    /// [`SdeSystem::drift`], the SIMD lanes and the closure's polynomial SDE).
    #[inline(always)]
    pub fn drift_in<A: RollAlgebra>(&self, alg: &A, x: &[A::Value; N]) -> [A::Value; N] {
        let mut out = x.clone();
        roll_filter_drift(self.model, &self.alpha[..N - 2], alg, x, &mut out);
        out
    }
}

impl<const N: usize> SdeSystem<N, 1> for RollFilterSde<'_, N> {
    #[inline(always)]
    fn drift(&self, _t: f64, x: &[f64; N]) -> [f64; N] {
        self.drift_in(&ScalarAlgebra, x)
    }

    #[inline(always)]
    fn diffusion_times(&self, _t: f64, _x: &[f64; N], dw: &[f64; 1]) -> [f64; N] {
        let mut b = [0.0; N];
        b[noise_row(N - 2)] = self.noise * dw[0];
        b
    }

    fn additive(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with_restoring(phi_rad: Vec<f64>, gz_over_gm: Vec<f64>) -> Result<RollModel, ShipError> {
        RollModel::new(
            0.004,
            4.25,
            0.25,
            1.965,
            Restoring::Table {
                phi_rad,
                gz_over_gm,
            },
            GmVariation::Polynomial(vec![0.35]),
        )
    }

    fn with_gm_table(y_m: Vec<f64>, delta_gm_m: Vec<f64>) -> Result<RollModel, ShipError> {
        RollModel::new(
            0.004,
            4.25,
            0.25,
            1.965,
            Restoring::OddPolynomial([1.0, 0.0, 0.0, 0.0, 0.0]),
            GmVariation::Table { y_m, delta_gm_m },
        )
    }

    fn allowed(r: Result<RollModel, ShipError>) -> (&'static str, &'static str) {
        match r {
            Err(ShipError::OutOfRange { name, allowed, .. }) => (name, allowed),
            other => panic!("expected OutOfRange, got {other:?}"),
        }
    }

    #[test]
    fn restoring_tables_need_increasing_heels_within_pi_and_zero_gz_upright() {
        assert!(with_restoring(vec![0.0, 0.5, 1.0], vec![0.0, 0.45, 0.6]).is_ok());
        assert!(with_restoring(vec![0.0, 0.5, PI], vec![0.0, 0.45, 0.0]).is_ok());
        // Duplicate heels.
        let (name, why) = allowed(with_restoring(
            vec![0.0, 0.5, 0.5, 1.0],
            vec![0.0, 0.4, 0.5, 0.6],
        ));
        assert_eq!(name, "restoring table");
        assert!(why.contains("strictly increasing"), "{why}");
        // Heels up to 400°.
        let (_, why) = allowed(with_restoring(
            vec![0.0, 1.0, 400f64.to_radians()],
            vec![0.0, 0.6, 0.1],
        ));
        assert!(why.contains("[-pi, pi]"), "{why}");
        // GZ ≠ 0 at φ = 0.
        let (_, why) = allowed(with_restoring(vec![0.0, 0.5, 1.0], vec![0.1, 0.45, 0.6]));
        assert!(why.contains("GZ(0) = 0"), "{why}");
        // A table that does not start at 0.
        let (_, why) = allowed(with_restoring(vec![0.1, 0.5, 1.0], vec![0.1, 0.45, 0.6]));
        assert!(why.contains("first heel angle of 0"), "{why}");
    }

    #[test]
    fn a_gz_table_spanning_zero_is_interpolated_there() {
        let pi = PI;
        // Through zero between two points: accepted.
        assert!(check_gz_table("t", &[-0.5, 0.5], &[-0.4, 0.4]).is_ok());
        // Off by 0.1 at zero.
        assert!(check_gz_table("t", &[-0.5, 0.5], &[-0.3, 0.5]).is_err());
        // Not spanning zero: the fit through the origin takes care of GZ(0).
        assert!(check_gz_table("t", &[0.1, 0.5], &[0.1, 0.4]).is_ok());
        assert!(check_gz_table("t", &[-pi, 0.0, pi], &[0.0, 0.0, 0.0]).is_ok());
        assert!(check_gz_table("t", &[0.0, 3.2], &[0.0, 0.0]).is_err());
        assert!(check_gz_table("t", &[0.0, f64::NAN], &[0.0, 0.0]).is_err());
        assert!(check_gz_table("t", &[0.0], &[0.0]).is_err());
        assert!(check_gz_table("t", &[0.0, 1.0], &[0.0]).is_err());
    }

    #[test]
    fn gm_tables_need_increasing_elevations_and_zero_change_at_zero() {
        assert!(with_gm_table(vec![-2.0, 2.0], vec![0.5, -0.5]).is_ok());
        let (name, why) = allowed(with_gm_table(vec![-2.0, -2.0, 2.0], vec![0.5, 0.4, -0.5]));
        assert_eq!(name, "gm variation table");
        assert!(why.contains("strictly increasing"), "{why}");
        let (_, why) = allowed(with_gm_table(vec![1.0, 2.0], vec![0.5, -0.5]));
        assert!(why.contains("ΔGM(0) = 0"), "{why}");
    }

    use std::f64::consts::PI;
}
