//! The calm-water GZ curve on an even grid of heels and its fit γ of p2 eq 18: what
//! `pararoll hull gz` prints. The grid is checked once, where its values enter.

use crate::fit::{PolynomialFit, fit_gz_over_gm};
use crate::hydrostatics::Hydrostatics;
use crate::loaded_hull::MAX_CURVE_POINTS;
use crate::{HullError, LoadedHull};

/// The largest heel a [`HeelGrid`] may reach, degrees: beyond 180° a heel is one to the
/// other side.
pub const MAX_GRID_HEEL_DEG: f64 = 180.0;

/// Heels 0, s, 2s, … up to the largest heel at or below `to_deg`, in degrees: the grid of a
/// GZ curve (p2 Fig 9 samples 0° to 80° by 2°).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeelGrid {
    to_deg: f64,
    step_deg: f64,
    intervals: usize,
}

impl HeelGrid {
    /// Heels from 0° by `step_deg` (degrees) up to `to_deg` (degrees); the last heel is the
    /// largest whole number of steps at or below `to_deg` (within 10⁻⁹ of a step).
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] naming `to_deg` for a largest heel not in (0, 180] degrees;
    /// [`HullError::InvalidGrid`] naming `step_deg` for a step that is not finite and > 0 or
    /// that gives more than [`MAX_CURVE_POINTS`] heels up to `to_deg` (the range says the
    /// smallest step allowed).
    ///
    /// ```
    /// use pararoll_hull::HeelGrid;
    /// let grid = HeelGrid::new(80.0, 2.0)?;
    /// assert_eq!(grid.heels_deg().len(), 41);
    /// assert!(HeelGrid::new(80.0, 1e-308).is_err());
    /// # Ok::<(), pararoll_hull::HullError>(())
    /// ```
    pub fn new(to_deg: f64, step_deg: f64) -> Result<Self, HullError> {
        let up_to_half_turn = (
            std::ops::Bound::Excluded(0.0),
            std::ops::Bound::Included(MAX_GRID_HEEL_DEG),
        );
        pararoll_numeric::in_range("to_deg", to_deg, up_to_half_turn, "(0, 180] degrees")?;
        // Heels are the intervals + 1 grid points, at most MAX_CURVE_POINTS.
        let max_intervals = (MAX_CURVE_POINTS - 1) as f64;
        let intervals = (to_deg / step_deg + 1e-9).floor();
        if !(step_deg.is_finite() && step_deg > 0.0 && intervals <= max_intervals) {
            return Err(HullError::InvalidGrid {
                name: "step_deg",
                value: step_deg,
                allowed: format!(
                    "a step > 0 that gives at most {MAX_CURVE_POINTS} heels from 0 to `to_deg` = {to_deg} (>= {} degrees)",
                    to_deg / max_intervals
                ),
            });
        }
        Ok(Self {
            to_deg,
            step_deg,
            intervals: intervals as usize,
        })
    }

    /// The largest heel asked for, degrees.
    pub fn to_deg(&self) -> f64 {
        self.to_deg
    }

    /// The step, degrees.
    pub fn step_deg(&self) -> f64 {
        self.step_deg
    }

    /// The heels, degrees: i · `step_deg` for i = 0, 1, … (at most [`MAX_CURVE_POINTS`]).
    pub fn heels_deg(&self) -> Vec<f64> {
        (0..=self.intervals)
            .map(|i| i as f64 * self.step_deg)
            .collect()
    }
}

/// A calm-water GZ curve sampled on a [`HeelGrid`] ([`LoadedHull::gz_scan`]).
#[derive(Debug, Clone, PartialEq)]
pub struct GzScan {
    /// The heels, degrees ([`HeelGrid::heels_deg`]).
    pub heels_deg: Vec<f64>,
    /// The same heels, rad.
    pub heels_rad: Vec<f64>,
    /// GZ at each heel with free sinkage and trim, m.
    pub gz_m: Vec<f64>,
    /// Calm-water GM of the loading, m (the particulars' GM, which the fit divides by).
    pub gm_m: f64,
}

impl GzScan {
    /// γ of p2 eq 18 fitted to GZ/GM with γ1 = 1: GZ/GM ≈ φ + γ3 φ³ + … + γ9 φ⁹, φ in rad
    /// ([`fit_gz_over_gm`]).
    ///
    /// # Errors
    /// As [`fit_gz_over_gm`]: a GM not > 0, fewer than 4 heels.
    pub fn gamma_fit(&self) -> Result<PolynomialFit, HullError> {
        fit_gz_over_gm(&self.heels_rad, &self.gz_m, self.gm_m)
    }
}

impl<H: Hydrostatics> LoadedHull<H> {
    /// The calm-water GZ curve at the heels of `grid` ([`LoadedHull::gz_curve`]).
    ///
    /// # Errors
    /// As [`LoadedHull::gz_curve`] (no floating position at a heel).
    pub fn gz_scan(&self, grid: &HeelGrid) -> Result<GzScan, HullError> {
        let heels_deg = grid.heels_deg();
        let heels_rad: Vec<f64> = heels_deg.iter().map(|d| d.to_radians()).collect();
        let gz_m = self.gz_curve(&heels_rad, None)?;
        Ok(GzScan {
            heels_deg,
            heels_rad,
            gz_m,
            gm_m: self.particulars().gm_m,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{HullOffsets, Perpendiculars, Station};
    use proptest::prelude::*;

    /// A box barge l × b × d (m), 11 stations.
    fn box_barge(l: f64, b: f64, d: f64) -> HullOffsets {
        let stations = (0..=10)
            .map(|i| Station {
                x_m: l * f64::from(i) / 10.0,
                points: vec![(0.0, 0.5 * b), (d, 0.5 * b)],
            })
            .collect();
        HullOffsets::new(stations).unwrap()
    }

    #[test]
    fn a_box_follows_the_wall_sided_formula_and_its_fit_has_gamma1_one() {
        let (l, b, d, t, kg) = (100.0, 20.0, 10.0, 4.0, 6.0);
        let perp = Perpendiculars::new(0.0, l).unwrap();
        let ship = LoadedHull::new(box_barge(l, b, d), perp, t, kg, 1025.0).unwrap();
        // Deck edge dry and bilge wet below tan φ = t/(b/2): φ < 21.8°.
        let scan = ship.gz_scan(&HeelGrid::new(21.0, 3.0).unwrap()).unwrap();
        assert_eq!(scan.heels_deg, [0.0, 3.0, 6.0, 9.0, 12.0, 15.0, 18.0, 21.0]);
        let bm = b * b / (12.0 * t);
        let gm = t / 2.0 + bm - kg;
        assert!((scan.gm_m - gm).abs() < 1e-10);
        for (phi, gz) in scan.heels_rad.iter().zip(&scan.gz_m) {
            let expected = (gm + 0.5 * bm * phi.tan().powi(2)) * phi.sin();
            assert!((gz - expected).abs() < 1e-6, "{phi}: {gz} vs {expected}");
        }
        let fit = scan.gamma_fit().unwrap();
        assert_eq!(fit.coefficients.len(), 5);
        assert_eq!(fit.coefficients[0], 1.0);
        assert!(fit.rms_residual < 1e-3, "{fit:?}");
    }

    #[test]
    fn bad_grids_are_refused_naming_the_parameter() {
        for to in [0.0, -1.0, 180.5, f64::NAN, f64::INFINITY] {
            match HeelGrid::new(to, 2.0) {
                Err(HullError::OutOfRange { name, .. }) => assert_eq!(name, "to_deg"),
                other => panic!("to_deg {to}: {other:?}"),
            }
        }
        for step in [0.0, -2.0, 1e-308, f64::NAN, f64::INFINITY, 80.0 / 10_000.0] {
            match HeelGrid::new(80.0, step) {
                Err(e @ HullError::InvalidGrid { name, .. }) => {
                    assert_eq!(name, "step_deg");
                    assert!(e.to_string().contains("at most 10000 heels"), "{e}");
                }
                other => panic!("step_deg {step}: {other:?}"),
            }
        }
        // The smallest step allowed gives exactly MAX_CURVE_POINTS heels.
        let finest = HeelGrid::new(80.0, 80.0 / 9999.0).unwrap();
        assert_eq!(finest.heels_deg().len(), MAX_CURVE_POINTS);
        // A largest heel of 180° is allowed; a step beyond it gives the upright heel alone.
        assert_eq!(HeelGrid::new(180.0, 200.0).unwrap().heels_deg(), [0.0]);
    }

    proptest! {
        /// The grid starts upright, steps evenly, ends within a step of `to_deg` without
        /// passing it, and never holds more than MAX_CURVE_POINTS heels.
        #[test]
        fn grids_cover_zero_to_the_largest_heel(to in 0.1f64..180.0, count in 1usize..10_000) {
            let step = to / count as f64;
            let grid = HeelGrid::new(to, step).unwrap();
            let heels = grid.heels_deg();
            prop_assert!(heels.len() <= MAX_CURVE_POINTS);
            prop_assert_eq!(heels[0], 0.0);
            let last = *heels.last().unwrap();
            prop_assert!(last <= to * (1.0 + 1e-12), "{last} > {to}");
            prop_assert!(last + step > to * (1.0 - 1e-12), "{last} + {step} <= {to}");
            for (i, h) in heels.iter().enumerate() {
                prop_assert_eq!(*h, i as f64 * step);
            }
        }
    }
}
