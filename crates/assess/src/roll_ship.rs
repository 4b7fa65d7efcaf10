//! What the roll model of p2 eqs 18–21 needs of a ship.

use pararoll_filter::LinearFilter;
use pararoll_hull::{Hydrostatics, LoadedHull, RestoringSampling};
use pararoll_ship::{
    GmVariation, Restoring, RollFilterCoefficients, RollFilterParams, RollModel, ShipError,
};

use crate::AssessError;

/// The order of the shaping filter fitted to each sea state's effective-wave spectrum
/// (p2 eq 7: p2's 6th order).
pub const FILTER_ORDER: usize = 6;

/// The states of the roll + filter system (p2 eq 20): φ, φ̇ and the [`FILTER_ORDER`] filter
/// states.
pub const ROLL_FILTER_STATES: usize = 2 + FILTER_ORDER;

/// Longest Lpp of a ship, m: a domain limit, not a modelling one.
pub(crate) const MAX_LPP_M: f64 = 1000.0;
/// Largest calm-water GM of a ship, m.
pub(crate) const MAX_GM_M: f64 = 100.0;
/// Longest natural roll period, s (ships roll in 5–60 s).
pub(crate) const MAX_ROLL_PERIOD_S: f64 = 600.0;

/// The parameters of a [`RollShip`], unchecked: fill the fields, then [`RollShipParams::check`]
/// them once into a ship (or edit a ship's [`RollShip::params`] and check again).
///
/// ```
/// use pararoll_assess::{AssessError, RollShipParams};
/// let params = RollShipParams {
///     lpp_m: 262.0,
///     gm_m: 1.965,
///     roll_period_s: 25.1,
///     beta1_per_s: 3.64e-3,
///     beta3_s_per_rad2: 4.25,
///     gamma: [1.0, 0.961, -1.625, 0.367, 0.0202],
///     rho: vec![0.610, 0.031, -0.0030, -0.00013],
/// };
/// let ship = params.clone().check()?;
/// assert_eq!(ship.gm_m(), 1.965);
/// // A GM of zero is no ship: the error names the field.
/// let upright = RollShipParams { gm_m: 0.0, ..params };
/// assert!(matches!(upright.check(), Err(AssessError::OutOfRange { name: "gm_m", .. })));
/// # Ok::<(), AssessError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RollShipParams {
    /// Length between perpendiculars, m: (0, 1000].
    pub lpp_m: f64,
    /// Calm-water metacentric height, m: (0, 100].
    pub gm_m: f64,
    /// Natural roll period, s (ω0 = 2π/T): (0, 600].
    pub roll_period_s: f64,
    /// Linear roll damping β1, 1/s (p2 eq 18): ≥ 0, finite.
    pub beta1_per_s: f64,
    /// Cubic roll damping β3, s/rad² (p2 eq 18): ≥ 0, finite.
    pub beta3_s_per_rad2: f64,
    /// γ1, γ3, γ5, γ7, γ9 of GZ/GM (φ in rad, p2 eq 18): finite.
    pub gamma: [f64; 5],
    /// ρ1…ρN of ΔGM (m) in the effective elevation (m, trough positive, p2 eq 19): at least
    /// one, finite.
    pub rho: Vec<f64>,
}

impl RollShipParams {
    /// The ship of these parameters, once every field is checked: Lpp, GM and the roll period
    /// positive, finite and at most 1000 m, 100 m and 600 s; β1 and β3 ≥ 0 and finite; γ and ρ
    /// finite, with at least one ρ.
    ///
    /// # Errors
    /// [`AssessError::OutOfRange`] naming the field (`lpp_m`, `gm_m`, `roll_period_s`,
    /// `beta1_per_s`, `beta3_s_per_rad2`, `gamma/rho`, `rho`) and its range.
    pub fn check(self) -> Result<RollShip, AssessError> {
        self.check_ranges()?;
        Ok(RollShip {
            lpp_m: self.lpp_m,
            gm_m: self.gm_m,
            roll_period_s: self.roll_period_s,
            beta1_per_s: self.beta1_per_s,
            beta3_s_per_rad2: self.beta3_s_per_rad2,
            gamma: self.gamma,
            rho: self.rho,
        })
    }

    fn check_ranges(&self) -> Result<(), AssessError> {
        use pararoll_numeric::{count_at_least, in_range, non_negative, positive};
        // Domain limits: ships, not arbitrary numbers (a roll period of 1e308 s is no ship and
        // would report zero risk from a model with no restoring).
        for (name, v, max, allowed) in [
            ("lpp_m", self.lpp_m, MAX_LPP_M, "(0, 1000] m"),
            ("gm_m", self.gm_m, MAX_GM_M, "(0, 100] m"),
            (
                "roll_period_s",
                self.roll_period_s,
                MAX_ROLL_PERIOD_S,
                "(0, 600] s (ships roll in 5–60 s)",
            ),
        ] {
            positive(name, v)?;
            in_range(name, v, ..=max, allowed)?;
        }
        non_negative("beta1_per_s", self.beta1_per_s)?;
        non_negative("beta3_s_per_rad2", self.beta3_s_per_rad2)?;
        for &c in self.gamma.iter().chain(&self.rho) {
            in_range("gamma/rho", c, .., "finite coefficients")?;
        }
        count_at_least("rho", self.rho.len(), 1, "at least one coefficient")?;
        Ok(())
    }
}

/// A ship as the roll model sees it: length for Grim's effective wave and the Froude number,
/// calm-water GM, roll period, damping (p2 eq 18), and the restoring polynomials γ (GZ/GM,
/// p2 eq 18) and ρ (ΔGM against the effective elevation amidships, eq 19).
///
/// Always valid: made only by [`RollShipParams::check`] (or [`RollShip::new`]) and
/// [`RollShip::from_loaded_hull`], read through getters. A ship cannot be written as a literal
/// nor have a field changed in place:
///
/// ```compile_fail,E0451
/// let _ship = pararoll_assess::RollShip {
///     lpp_m: 262.0,
///     gm_m: -1.0,
///     roll_period_s: 25.1,
///     beta1_per_s: 3.64e-3,
///     beta3_s_per_rad2: 4.25,
///     gamma: [1.0, 0.0, 0.0, 0.0, 0.0],
///     rho: vec![0.6],
/// };
/// ```
///
/// ```compile_fail,E0616
/// # #[allow(dead_code)]
/// fn edit(ship: &mut pararoll_assess::RollShip) {
///     ship.gm_m = -1.0;
/// }
/// ```
///
/// To change a field, edit [`RollShip::params`] and check again.
#[derive(Debug, Clone, PartialEq)]
pub struct RollShip {
    lpp_m: f64,
    gm_m: f64,
    roll_period_s: f64,
    beta1_per_s: f64,
    beta3_s_per_rad2: f64,
    gamma: [f64; 5],
    rho: Vec<f64>,
}

impl RollShip {
    /// The ship of `params`, checked: the same as [`RollShipParams::check`].
    ///
    /// # Errors
    /// [`AssessError::OutOfRange`] naming the field, as [`RollShipParams::check`].
    pub fn new(params: RollShipParams) -> Result<Self, AssessError> {
        params.check()
    }

    /// This ship's parameters, to edit and [`RollShipParams::check`] again.
    pub fn params(&self) -> RollShipParams {
        RollShipParams {
            lpp_m: self.lpp_m,
            gm_m: self.gm_m,
            roll_period_s: self.roll_period_s,
            beta1_per_s: self.beta1_per_s,
            beta3_s_per_rad2: self.beta3_s_per_rad2,
            gamma: self.gamma,
            rho: self.rho.clone(),
        }
    }

    /// Length between perpendiculars, m.
    pub fn lpp_m(&self) -> f64 {
        self.lpp_m
    }

    /// Calm-water metacentric height, m.
    pub fn gm_m(&self) -> f64 {
        self.gm_m
    }

    /// Natural roll period, s (ω0 = 2π/T, [`RollShip::omega0_rad_s`]).
    pub fn roll_period_s(&self) -> f64 {
        self.roll_period_s
    }

    /// Linear roll damping β1, 1/s (p2 eq 18).
    pub fn beta1_per_s(&self) -> f64 {
        self.beta1_per_s
    }

    /// Cubic roll damping β3, s/rad² (p2 eq 18).
    pub fn beta3_s_per_rad2(&self) -> f64 {
        self.beta3_s_per_rad2
    }

    /// γ1, γ3, γ5, γ7, γ9 of GZ/GM (φ in rad, p2 eq 18).
    pub fn gamma(&self) -> [f64; 5] {
        self.gamma
    }

    /// ρ1…ρN of ΔGM (m) in the effective elevation (m, trough positive, p2 eq 19).
    pub fn rho(&self) -> &[f64] {
        &self.rho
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
    /// field for a roll period or damping out of [`RollShipParams::check`]'s ranges.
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
        RollShipParams {
            lpp_m,
            gm_m: fit.gm_m,
            roll_period_s,
            beta1_per_s,
            beta3_s_per_rad2,
            gamma: fit.gamma(),
            rho: fit.rho_fit.coefficients,
        }
        .check()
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
    ///
    /// # Errors
    /// The errors of [`RollFilterParams::check`] (for this ship only a filter whose order is
    /// not even and ≥ 2).
    pub fn roll_filter_coefficients(
        &self,
        filter: &LinearFilter,
    ) -> Result<RollFilterCoefficients, ShipError> {
        RollFilterParams {
            beta1: self.beta1_per_s,
            beta3: self.beta3_s_per_rad2,
            omega0: self.omega0_rad_s(),
            gm_m: self.gm_m,
            gamma: self.gamma,
            rho: self.rho.clone(),
            alpha: filter.alpha().to_vec(),
            k: filter.k(),
        }
        .check()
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

    fn params() -> RollShipParams {
        RollShipParams {
            lpp_m: 100.0,
            gm_m: 2.0,
            roll_period_s: 15.0,
            beta1_per_s: 0.01,
            beta3_s_per_rad2: 0.1,
            gamma: [1.0, -0.2, 0.0, 0.0, 0.0],
            rho: vec![0.1],
        }
    }

    fn ship() -> RollShip {
        params().check().unwrap()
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

    /// A change to valid parameters.
    type Edit = fn(&mut RollShipParams);

    /// Every field out of its range is an [`AssessError::OutOfRange`] naming it, with the
    /// value and the range; a valid ship's parameters check back into the same ship.
    #[test]
    fn invalid_params_are_the_typed_error_naming_the_field() {
        let out_of_range = |edit: Edit| {
            let mut p = params();
            edit(&mut p);
            match p.check() {
                Err(AssessError::OutOfRange {
                    name,
                    value,
                    allowed,
                }) => (name, value, allowed),
                other => panic!("expected OutOfRange, got {other:?}"),
            }
        };
        let cases: [(Edit, &str, &str); 10] = [
            (|p| p.lpp_m = 0.0, "lpp_m", "(0, inf), finite"),
            (|p| p.lpp_m = 1001.0, "lpp_m", "(0, 1000] m"),
            (|p| p.gm_m = -1.0, "gm_m", "(0, inf), finite"),
            (|p| p.gm_m = 101.0, "gm_m", "(0, 100] m"),
            (
                |p| p.roll_period_s = f64::NAN,
                "roll_period_s",
                "(0, inf), finite",
            ),
            (
                |p| p.roll_period_s = 1e308,
                "roll_period_s",
                "(0, 600] s (ships roll in 5–60 s)",
            ),
            (|p| p.beta1_per_s = -1e-3, "beta1_per_s", "[0, inf), finite"),
            (
                |p| p.beta3_s_per_rad2 = f64::INFINITY,
                "beta3_s_per_rad2",
                "[0, inf), finite",
            ),
            (
                |p| p.gamma[2] = f64::NAN,
                "gamma/rho",
                "finite coefficients",
            ),
            (|p| p.rho.clear(), "rho", "at least one coefficient"),
        ];
        for (edit, name, allowed) in cases {
            let got = out_of_range(edit);
            assert_eq!((got.0, got.2), (name, allowed));
        }
        assert_eq!(out_of_range(|p| p.gm_m = -1.0).1, -1.0);
        assert_eq!(out_of_range(|p| p.rho.push(f64::INFINITY)).0, "gamma/rho");
        let ship = ship();
        assert_eq!(ship.params(), params());
        assert_eq!(RollShip::new(ship.params()).unwrap(), ship);
        assert_eq!(
            (ship.lpp_m(), ship.gm_m(), ship.roll_period_s()),
            (100.0, 2.0, 15.0)
        );
        assert_eq!((ship.beta1_per_s(), ship.beta3_s_per_rad2()), (0.01, 0.1));
        assert_eq!(ship.gamma(), [1.0, -0.2, 0.0, 0.0, 0.0]);
        assert_eq!(ship.rho(), &[0.1]);
    }

    /// The hull's ship goes through the same check: a roll period out of range is refused.
    #[test]
    fn the_hulls_ship_is_checked() {
        let hull = flared_hull();
        assert!(matches!(
            RollShip::from_loaded_hull(&hull, 4, 0.0, 0.01, 0.1),
            Err(AssessError::OutOfRange {
                name: "roll_period_s",
                ..
            })
        ));
        let ship = RollShip::from_loaded_hull(&hull, 4, 15.0, 0.01, 0.1).unwrap();
        assert_eq!(ship.lpp_m(), 100.0);
        assert_eq!(ship.rho().len(), 4);
    }
}
