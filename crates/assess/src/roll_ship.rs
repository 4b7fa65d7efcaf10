//! What the roll model of p2 eqs 18–21 needs of a ship.

use pararoll_filter::LinearFilter;
use pararoll_ship::{GmVariation, Restoring, RollFilterCoefficients, RollModel};

use crate::AssessError;

/// The order of the shaping filter fitted to each sea state's effective-wave spectrum
/// (p2 eq 7: p2's 6th order).
pub const FILTER_ORDER: usize = 6;

/// The states of the roll + filter system (p2 eq 20): φ, φ̇ and the [`FILTER_ORDER`] filter
/// states.
pub const ROLL_FILTER_STATES: usize = 2 + FILTER_ORDER;

/// A ship as the roll model sees it: length for Grim's effective wave and the Froude number,
/// calm-water GM, roll period, damping (p2 eq 18), and the restoring polynomials γ (GZ/GM,
/// p2 eq 18) and ρ (ΔGM against the effective elevation amidships, eq 19).
#[derive(Debug, Clone, PartialEq)]
pub struct RollShip {
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Calm-water metacentric height, m.
    pub gm_m: f64,
    /// Natural roll period, s (ω0 = 2π/T).
    pub roll_period_s: f64,
    /// Linear roll damping β1, 1/s.
    pub beta1_per_s: f64,
    /// Cubic roll damping β3, s/rad².
    pub beta3_s_per_rad2: f64,
    /// γ1, γ3, γ5, γ7, γ9 of GZ/GM (φ in rad).
    pub gamma: [f64; 5],
    /// ρ1…ρN of ΔGM (m) in the effective elevation (m, trough positive).
    pub rho: Vec<f64>,
}

impl RollShip {
    /// Checks every field.
    ///
    /// # Errors
    /// [`AssessError::OutOfRange`] naming the field.
    pub fn validate(&self) -> Result<(), AssessError> {
        let positive = |name, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(AssessError::OutOfRange {
                    name,
                    value: v,
                    allowed: "(0, inf), finite",
                })
            }
        };
        positive("lpp_m", self.lpp_m)?;
        positive("gm_m", self.gm_m)?;
        positive("roll_period_s", self.roll_period_s)?;
        // Domain limits: ships, not arbitrary numbers (a roll period of 1e308 s is no ship and
        // would report zero risk from a model with no restoring).
        for (name, v, max, allowed) in [
            ("lpp_m", self.lpp_m, 1000.0, "(0, 1000] m"),
            ("gm_m", self.gm_m, 100.0, "(0, 100] m"),
            (
                "roll_period_s",
                self.roll_period_s,
                600.0,
                "(0, 600] s (ships roll in 5–60 s)",
            ),
        ] {
            if v > max {
                return Err(AssessError::OutOfRange {
                    name,
                    value: v,
                    allowed,
                });
            }
        }
        for (name, v) in [
            ("beta1_per_s", self.beta1_per_s),
            ("beta3_s_per_rad2", self.beta3_s_per_rad2),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(AssessError::OutOfRange {
                    name,
                    value: v,
                    allowed: "[0, inf), finite",
                });
            }
        }
        if let Some(&bad) = self.gamma.iter().chain(&self.rho).find(|v| !v.is_finite()) {
            return Err(AssessError::OutOfRange {
                name: "gamma/rho",
                value: bad,
                allowed: "finite coefficients",
            });
        }
        if self.rho.is_empty() {
            return Err(AssessError::OutOfRange {
                name: "rho",
                value: 0.0,
                allowed: "at least one coefficient",
            });
        }
        Ok(())
    }
}

impl RollShip {
    /// Natural roll frequency ω0 = 2π/T, rad/s.
    pub fn omega0_rad_s(&self) -> f64 {
        std::f64::consts::TAU / self.roll_period_s
    }

    /// The roll model of p2 eqs 18–19 (odd-polynomial GZ, polynomial ΔGM), for the SDE
    /// ensemble ([`pararoll_ship::RollFilterSde`]).
    ///
    /// # Errors
    /// [`AssessError::Ship`] for parameters the model rejects.
    pub fn roll_model(&self) -> Result<RollModel, AssessError> {
        Ok(RollModel::new(
            self.beta1_per_s,
            self.beta3_s_per_rad2,
            self.omega0_rad_s(),
            self.gm_m,
            Restoring::OddPolynomial(self.gamma),
            GmVariation::Polynomial(self.rho.clone()),
        )?)
    }

    /// The same model coupled with `filter` as the polynomial Itô system of p2 eq 20, for the
    /// moment equations: the drift agrees with [`RollShip::roll_model`] driven by the filter
    /// (tested in the workspace's `roll_filter_models_agree`).
    pub fn roll_filter_coefficients(&self, filter: &LinearFilter) -> RollFilterCoefficients {
        RollFilterCoefficients {
            beta1: self.beta1_per_s,
            beta3: self.beta3_s_per_rad2,
            omega0: self.omega0_rad_s(),
            gm_m: self.gm_m,
            gamma: self.gamma,
            rho: self.rho.clone(),
            alpha: filter.alpha().to_vec(),
            k: filter.k(),
        }
    }
}
