//! What the roll model of p2 eqs 18–21 needs of a ship.

use pararoll_filter::LinearFilter;
use pararoll_hull::{Hydrostatics, LoadedHull, RestoringSampling};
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
    /// The ship of a loaded hull: its Lpp and calm-water GM, and γ and ρ fitted to its calm GZ
    /// curve and its ΔGM curve sampled as p2 does ([`RestoringSampling::p2`], ρ with
    /// `rho_order` terms), with the given roll period (s) and damping (β1 in 1/s, β3 in
    /// s/rad², p2 eq 18).
    ///
    /// # Errors
    /// [`AssessError::Hull`] for a GM not > 0 (an upright ship, checked before any sampling),
    /// a `rho_order` outside 1..=12 or a failed fit; [`AssessError::OutOfRange`] naming the
    /// field for a roll period or damping out of [`RollShip::validate`]'s ranges.
    pub fn from_loaded_hull<H: Hydrostatics>(
        hull: &LoadedHull<H>,
        rho_order: usize,
        roll_period_s: f64,
        beta1_per_s: f64,
        beta3_s_per_rad2: f64,
    ) -> Result<Self, AssessError> {
        let lpp_m = hull.perpendiculars().lpp_m();
        let sampling = RestoringSampling {
            rho_order,
            ..RestoringSampling::p2(lpp_m)
        };
        let fit = hull.restoring_fit(&sampling)?;
        let ship = Self {
            lpp_m,
            gm_m: fit.gm_m,
            roll_period_s,
            beta1_per_s,
            beta3_s_per_rad2,
            gamma: fit.gamma(),
            rho: fit.rho_fit.coefficients,
        };
        ship.validate()?;
        Ok(ship)
    }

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
        self.roll_model_of(GmVariation::Polynomial(self.rho.clone()))
    }

    /// The roll model of p2 eq 18 with this ship's damping, GM and γ, and `gm_variation`.
    fn roll_model_of(&self, gm_variation: GmVariation) -> Result<RollModel, AssessError> {
        Ok(RollModel::new(
            self.beta1_per_s,
            self.beta3_s_per_rad2,
            self.omega0_rad_s(),
            self.gm_m,
            Restoring::OddPolynomial(self.gamma),
            gm_variation,
        )?)
    }

    /// The roll model of p2 eq 18 with `hull`'s own GM variation as a table instead of the
    /// polynomial ρ of eq 19: ΔGM of `hull` (its [`LoadedHull::delta_gm_curve`] in waves of
    /// length [`RollShip::lpp_m`]) at the effective elevations `elevations_m` (m, trough
    /// positive, increasing), interpolated between them and held beyond them
    /// ([`GmVariation::Table`]). For seas steeper than a polynomial fit's range (p1's PM seas
    /// reach past the ±6 m of p2's fit).
    ///
    /// # Errors
    /// [`AssessError::Hull`] from the ΔGM curve (an elevation too steep for a wave of length
    /// Lpp, more than the curve's limit of points) and [`AssessError::Ship`] for a table or
    /// parameters the model rejects.
    pub fn roll_model_with_hull_gm<H: Hydrostatics>(
        &self,
        hull: &LoadedHull<H>,
        elevations_m: &[f64],
    ) -> Result<RollModel, AssessError> {
        let delta_gm_m: Vec<f64> = hull
            .delta_gm_curve(elevations_m, self.lpp_m)?
            .into_iter()
            .map(|p| p.1)
            .collect();
        self.roll_model_of(GmVariation::Table {
            y_m: elevations_m.to_vec(),
            delta_gm_m,
        })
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

#[cfg(test)]
mod tests {
    use super::*;
    use pararoll_hull::{HullOffsets, Perpendiculars, Station};

    /// A 100 m × 20 m × 12 m hull with flared ends, floating at 6 m draught with GM 2 m.
    fn flared_hull() -> LoadedHull<HullOffsets> {
        let stations = (0..=10)
            .map(|i| {
                let end = (f64::from(i) - 5.0).abs() / 5.0;
                Station {
                    x_m: 10.0 * f64::from(i),
                    points: vec![(0.0, 10.0 - 6.0 * end), (12.0, 10.0 - 2.0 * end)],
                }
            })
            .collect();
        let hull = HullOffsets::new(stations).unwrap();
        let perpendiculars = Perpendiculars::new(0.0, 100.0).unwrap();
        LoadedHull::with_gm(hull, perpendiculars, 6.0, 2.0, 1025.0).unwrap()
    }

    fn ship() -> RollShip {
        RollShip {
            lpp_m: 100.0,
            gm_m: 2.0,
            roll_period_s: 15.0,
            beta1_per_s: 0.01,
            beta3_s_per_rad2: 0.1,
            gamma: [1.0, -0.2, 0.0, 0.0, 0.0],
            rho: vec![0.1],
        }
    }

    #[test]
    fn the_hull_gm_model_carries_the_hulls_delta_gm_curve_held_beyond() {
        let hull = flared_hull();
        let y = [-2.0, -1.0, 0.0, 1.0, 2.0];
        let model = ship().roll_model_with_hull_gm(&hull, &y).unwrap();
        let curve = hull.delta_gm_curve(&y, 100.0).unwrap();
        for (yi, (a, dgm)) in y.iter().zip(&curve) {
            assert_eq!(yi, a);
            assert_eq!(model.delta_gm_m(*yi), *dgm);
        }
        // Held beyond the table, and the rest of the model is the polynomial one's.
        assert_eq!(model.delta_gm_m(5.0), curve[4].1);
        assert_eq!(model.delta_gm_m(-5.0), curve[0].1);
        let poly = ship().roll_model().unwrap();
        assert_eq!(model.omega0(), poly.omega0());
        assert_eq!(model.gz_over_gm(0.3), poly.gz_over_gm(0.3));
        // A wave too steep for Lpp is the hull's error.
        assert!(matches!(
            ship().roll_model_with_hull_gm(&hull, &[0.0, 10.0]),
            Err(AssessError::Hull(_))
        ));
    }
}
