//! GM in a regular wave against the crest position over one wave length, and ΔGM against the
//! effective-wave elevation amidships (p2 Fig 4) with its fit ρ of p2 eq 19: what
//! `pararoll hull gm-wave` prints. The sampling is checked once, where its values enter.

use crate::fit::{MAX_FIT_TERMS, PolynomialFit, fit_polynomial_without_constant};
use crate::hydrostatics::Hydrostatics;
use crate::{HullError, LoadedHull, RegularWave};
use pararoll_numeric::positive;

/// Points of each curve of a [`GmWaveScan`]: 41 crest positions over one wave length from
/// the aft perpendicular (both ends included), and 41 elevations over ±H/2.
pub const GM_WAVE_SCAN_POINTS: usize = 41;

/// What a [`GmWaveScan`] samples: a regular wave of height H (its length λ, by default the
/// ship's Lpp as in p2) and the highest power of the ΔGM polynomial ρ (p2 eq 19).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GmWaveSampling {
    height_m: f64,
    length_m: Option<f64>,
    order: usize,
}

impl GmWaveSampling {
    /// A wave of height `height_m` (m, crest to trough) and length `length_m` (m; `None`: the
    /// Lpp of the hull scanned), with ΔGM fitted by ρ1 y + … + ρN yᴺ, N = `order`.
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] naming `height_m` for a height that is not finite and > 0,
    /// `length_m` for a length that is not finite and > 0, the wave's steepness for
    /// H/λ above [`crate::MAX_WAVE_STEEPNESS`] (1/7; with the default length, checked against
    /// the Lpp by [`LoadedHull::gm_wave_scan`]), and `order` for an order outside 1 to
    /// [`MAX_FIT_TERMS`] (24).
    ///
    /// ```
    /// use pararoll_hull::GmWaveSampling;
    /// assert!(GmWaveSampling::new(4.0, None, 12).is_ok());
    /// assert!(GmWaveSampling::new(4.0, Some(20.0), 12).is_err()); // H/λ = 1/5: breaks
    /// assert!(GmWaveSampling::new(4.0, None, 0).is_err());
    /// ```
    pub fn new(height_m: f64, length_m: Option<f64>, order: usize) -> Result<Self, HullError> {
        let allowed = "1 to 24 (the highest power of the ΔGM polynomial)";
        pararoll_numeric::count_within("order", order, 1..=MAX_FIT_TERMS, allowed)?;
        let height_m = positive("height_m", height_m)?;
        if let Some(length_m) = length_m {
            RegularWave::new(positive("length_m", length_m)?, height_m, 0.0)?;
        }
        Ok(Self {
            height_m,
            length_m,
            order,
        })
    }

    /// Wave height H, m.
    pub fn height_m(&self) -> f64 {
        self.height_m
    }

    /// Wave length λ, m, if given (`None`: the hull's Lpp).
    pub fn length_m(&self) -> Option<f64> {
        self.length_m
    }

    /// Highest power N of the ΔGM polynomial.
    pub fn order(&self) -> usize {
        self.order
    }
}

/// GM against crest position and ΔGM against effective elevation, with the fit ρ
/// ([`LoadedHull::gm_wave_scan`]).
#[derive(Debug, Clone, PartialEq)]
pub struct GmWaveScan {
    /// Wave length λ, m.
    pub wave_length_m: f64,
    /// Wave height H, m.
    pub wave_height_m: f64,
    /// Calm-water GM as GM in waves measures it (GZ(2°)/sin 2°, [`LoadedHull::gm_m`]), m.
    pub gm_calm_m: f64,
    /// Crest positions x_AP + λ i/40, i = 0…40, m on the hull's x axis.
    pub crest_x_m: Vec<f64>,
    /// GM with the crest at each position, m.
    pub gm_m: Vec<f64>,
    /// Effective elevations amidships −H/2 + H i/40, i = 0…40, m (trough positive).
    pub elevations_m: Vec<f64>,
    /// ΔGM = GM(wave) − GM(calm) at each elevation ([`LoadedHull::delta_gm_curve`]), m.
    pub delta_gm_m: Vec<f64>,
    /// ΔGM ≈ ρ1 y + … + ρN yᴺ (p2 eq 19), y the elevation in m, ΔGM in m.
    pub rho_fit: PolynomialFit,
}

impl<H: Hydrostatics> LoadedHull<H> {
    /// Scans GM in waves as `sampling` says: GM with the crest at [`GM_WAVE_SCAN_POINTS`]
    /// positions over one wave length from the aft perpendicular, ΔGM at as many effective
    /// elevations amidships over ±H/2 (p2 Fig 4), and ρ fitted to it (p2 eq 19).
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for a wave steeper than H/λ = 1/7 with the default length
    /// (the Lpp), before any solve; as [`LoadedHull::gm_m`] and
    /// [`LoadedHull::delta_gm_curve`] (no floating position); as
    /// [`fit_polynomial_without_constant`].
    pub fn gm_wave_scan(&self, sampling: &GmWaveSampling) -> Result<GmWaveScan, HullError> {
        let lambda = sampling
            .length_m
            .unwrap_or_else(|| self.perpendiculars().lpp_m());
        let height = sampling.height_m;
        let x0 = self.perpendiculars().aft_x_m();
        let wave = RegularWave::new(lambda, height, x0)?;
        let last = (GM_WAVE_SCAN_POINTS - 1) as f64;
        let crest_x_m: Vec<f64> = (0..GM_WAVE_SCAN_POINTS)
            .map(|i| x0 + lambda * i as f64 / last)
            .collect();
        let gm_m = crest_x_m
            .iter()
            .map(|&crest_x_m| self.gm_m(Some(&RegularWave { crest_x_m, ..wave })))
            .collect::<Result<Vec<f64>, _>>()?;
        let a_max = 0.5 * height;
        let elevations_m: Vec<f64> = (0..GM_WAVE_SCAN_POINTS)
            .map(|i| -a_max + 2.0 * a_max * i as f64 / last)
            .collect();
        let delta_gm_m: Vec<f64> = self
            .delta_gm_curve(&elevations_m, lambda)?
            .into_iter()
            .map(|(_, d)| d)
            .collect();
        let rho_fit = fit_polynomial_without_constant(&elevations_m, &delta_gm_m, sampling.order)?;
        Ok(GmWaveScan {
            wave_length_m: lambda,
            wave_height_m: height,
            gm_calm_m: self.gm_m(None)?,
            crest_x_m,
            gm_m,
            elevations_m,
            delta_gm_m,
            rho_fit,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{HullOffsets, Perpendiculars, Station};
    use proptest::prelude::*;

    /// A box barge l × b × d (m), 11 stations from x = 0, floating at draught t with KG 6 m.
    fn box_ship(l: f64, b: f64, d: f64, t: f64) -> LoadedHull {
        let stations = (0..=10)
            .map(|i| Station {
                x_m: l * f64::from(i) / 10.0,
                points: vec![(0.0, 0.5 * b), (d, 0.5 * b)],
            })
            .collect();
        let hull = HullOffsets::new(stations).unwrap();
        LoadedHull::new(hull, Perpendiculars::new(0.0, l).unwrap(), t, 6.0, 1025.0).unwrap()
    }

    /// ΔGM of a wall-sided box in a wave of its own length with a crest or a trough
    /// amidships: volume, waterplane and trim stay; at the probe heel φ = 2° (GM = GZ/sin φ)
    /// each section's draught varies by η/cos φ, so KB rises by the mean of η²/(2T cos² φ)
    /// and ΔGM = H²/(16 T cos² φ) (exact under the trapezoidal rule over the 10 intervals of
    /// one period).
    fn box_delta_gm(h_m: f64, t_m: f64) -> f64 {
        h_m * h_m / (16.0 * t_m * crate::GM_PROBE_HEEL_DEG.to_radians().cos().powi(2))
    }

    #[test]
    fn a_box_in_a_wave_of_its_length_gains_h_squared_over_16_t() {
        let (l, b, d, t, h) = (100.0, 20.0, 12.0, 5.0, 3.0);
        let ship = box_ship(l, b, d, t);
        let sampling = GmWaveSampling::new(h, None, 2).unwrap();
        let scan = ship.gm_wave_scan(&sampling).unwrap();
        assert_eq!(scan.wave_length_m, l);
        assert_eq!(scan.crest_x_m.len(), GM_WAVE_SCAN_POINTS);
        assert_eq!(
            (scan.crest_x_m[0], scan.crest_x_m[20], scan.crest_x_m[40]),
            (0.0, 50.0, 100.0)
        );
        // Crest at the AP (trough amidships), amidships, and at the FP.
        for i in [0, 20, 40] {
            let dgm = scan.gm_m[i] - scan.gm_calm_m;
            assert!(
                (dgm - box_delta_gm(h, t)).abs() < 1e-9,
                "crest {i}: ΔGM {dgm}"
            );
        }
        assert_eq!(scan.elevations_m[0], -0.5 * h);
        assert_eq!(scan.elevations_m[20], 0.0);
        assert_eq!(scan.elevations_m[40], 0.5 * h);
        for (a, dgm) in scan.elevations_m.iter().zip(&scan.delta_gm_m) {
            assert!(
                (dgm - box_delta_gm(2.0 * a, t)).abs() < 1e-9,
                "a = {a}: ΔGM {dgm}"
            );
        }
        // ΔGM = y²/(4T cos² φ): ρ1 = 0, ρ2 = 1/(4T cos² φ).
        let rho = &scan.rho_fit.coefficients;
        assert!(rho[0].abs() < 1e-9, "{rho:?}");
        assert!((rho[1] - box_delta_gm(2.0, t)).abs() < 1e-9, "{rho:?}");
        assert!(scan.rho_fit.max_residual < 1e-9, "{:?}", scan.rho_fit);
    }

    #[test]
    fn bad_samplings_are_refused_naming_the_parameter() {
        let name = |r: Result<GmWaveSampling, HullError>| match r {
            Err(HullError::OutOfRange { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(name(GmWaveSampling::new(4.0, None, 0)), "order");
        assert_eq!(name(GmWaveSampling::new(4.0, None, 25)), "order");
        assert_eq!(name(GmWaveSampling::new(0.0, None, 4)), "height_m");
        assert_eq!(name(GmWaveSampling::new(f64::NAN, None, 4)), "height_m");
        assert_eq!(name(GmWaveSampling::new(4.0, Some(0.0), 4)), "length_m");
        assert_eq!(
            name(GmWaveSampling::new(4.0, Some(27.0), 4)),
            "wave steepness height_m/length_m"
        );
        // With the default length the steepness is checked against the Lpp, before any solve.
        let steep = GmWaveSampling::new(20.0, None, 4).unwrap();
        let ship = box_ship(100.0, 20.0, 12.0, 5.0);
        assert!(matches!(
            ship.gm_wave_scan(&steep),
            Err(HullError::OutOfRange {
                name: "wave steepness height_m/length_m",
                ..
            })
        ));
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(12))]

        /// For any box in a wave of its length low enough to keep its deck dry and bilge wet,
        /// ΔGM at each elevation y is y²/(4T cos² φ), and the grids span one wave length and
        /// ±H/2.
        #[test]
        fn boxes_in_waves_of_their_length(
            l in 60.0f64..200.0,
            b in 10.0f64..30.0,
            t in 4.0f64..8.0,
            h_over_t in 0.1f64..0.8,
        ) {
            let h = h_over_t * t;
            let ship = box_ship(l, b, 2.5 * t, t);
            let scan = ship.gm_wave_scan(&GmWaveSampling::new(h, None, 4).unwrap()).unwrap();
            prop_assert_eq!(scan.crest_x_m[0], 0.0);
            prop_assert!((scan.crest_x_m[40] - l).abs() <= 1e-12 * l);
            for j in 0..GM_WAVE_SCAN_POINTS {
                let a = scan.elevations_m[j];
                prop_assert!((a + scan.elevations_m[40 - j]).abs() < 1e-12);
                let expected = box_delta_gm(2.0 * a, t);
                prop_assert!((scan.delta_gm_m[j] - expected).abs() < 1e-9, "{} vs {expected}", scan.delta_gm_m[j]);
            }
        }
    }
}
