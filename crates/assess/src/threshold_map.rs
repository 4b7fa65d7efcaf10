//! The stochastic threshold of parametric roll: the significant wave height at which the
//! upright state turns mean-square unstable, against mean period and speed.

use rayon::prelude::*;

use pararoll_filter::{FitOptions, fit_filter};
use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, Ittc};

use crate::{AssessError, FILTER_ORDER, RollShip};

/// A map over ITTC sea states of unit height: each cell's effective wave (Grim, Lpp), its
/// encounter spectrum at the Froude number, the 6th-order filter fitted to it, and then the
/// wave-height factor at which the growth rate of the closed moment equations about the upright
/// state crosses zero. The spectrum goes as H², so the filter gain as H: one fit per cell.
#[derive(Debug, Clone, PartialEq)]
pub struct ThresholdMapSpec {
    /// The ship.
    pub ship: RollShip,
    /// Mean periods T01, s.
    pub t01_s: Vec<f64>,
    /// Froude numbers U/√(g Lpp).
    pub froude: Vec<f64>,
    /// Heading, rad (π: head seas).
    pub heading_rad: f64,
    /// Closure order of the growth rate (3 by default; 2 is faster and cruder).
    pub closure_order: usize,
    /// Highest significant wave height searched, (0.1, 100] m.
    pub hs_max_m: f64,
}

impl ThresholdMapSpec {
    /// Head seas, closure order 3, wave heights up to 20 m.
    pub fn new(ship: RollShip, t01_s: Vec<f64>, froude: Vec<f64>) -> Self {
        Self {
            ship,
            t01_s,
            froude,
            heading_rad: std::f64::consts::PI,
            closure_order: 3,
            hs_max_m: 20.0,
        }
    }
}

/// One cell of the map.
#[derive(Debug, Clone, PartialEq)]
pub struct ThresholdCell {
    /// Mean period, s.
    pub t01_s: f64,
    /// Froude number.
    pub froude: f64,
    /// The significant wave height H1/3 (m) above which roll is mean-square unstable; `None`
    /// when stable up to [`ThresholdMapSpec::hs_max_m`] or when the cell failed.
    pub hs_threshold_m: Option<f64>,
    /// Why the cell has no value, when its spectrum, filter fit or closure failed: a failed
    /// cell is a diagnosed blank, and the rest of the map stands.
    pub failure: Option<String>,
}

/// The ratio of the almost-sure (Lyapunov) to the mean-square threshold in H1/3 for the
/// stochastically averaged linear roll equation with parametric excitation: with averaged
/// amplitude drift −ζω0 + 3κ/8 and diffusion κ/4 (κ ∝ ω0² S(2ω0) ∝ H1/3², the parametric intensity at twice the roll frequency),
/// E\[A²\] grows when κ > 2ζω0 and A itself only when κ > 4ζω0, so the intensities differ by 2
/// and the wave heights by √2. docs/theory.md, "Two thresholds".
pub const ALMOST_SURE_OVER_MEAN_SQUARE_HS: f64 = std::f64::consts::SQRT_2;

impl ThresholdCell {
    /// The H1/3 (m) above which roll grows almost surely (every path, not only the second
    /// moment) and a stationary rolling state exists, estimated as
    /// [`ALMOST_SURE_OVER_MEAN_SQUARE_HS`] × the mean-square threshold: exact for the averaged
    /// linear system, an estimate for the closure's. Between the two, roll is intermittent:
    /// its mean square grows on rare large excursions while most paths decay.
    pub fn hs_almost_sure_estimate_m(&self) -> Option<f64> {
        self.hs_threshold_m
            .map(|h| h * ALMOST_SURE_OVER_MEAN_SQUARE_HS)
    }
}

/// The most single-core seconds one map may ask for, estimated before any work from the cells
/// and [`estimated_cell_seconds`]: half an hour of one core (the cells run in parallel, so
/// the wall time is about that over the number of cores).
pub const MAX_MAP_ESTIMATED_S: f64 = 1800.0;

/// The estimated single-core cost of one cell at closure order `order`, s, as measured on
/// the C11-class ship (docs/moments.md): order 2 about 10 ms, order 3 about 0.4 s (the filter
/// fit and the bisection), order 4 about 8.5 s.
pub fn estimated_cell_seconds(order: usize) -> f64 {
    match order {
        0..=2 => 0.01,
        3 => 0.4,
        _ => 8.5,
    }
}

/// Computes every cell (T01 outer, Fn inner), in parallel; `progress(done, total)` after each.
/// A cell whose spectrum, filter fit or closure fails is returned with
/// [`ThresholdCell::failure`] set, never as an error of the whole map.
///
/// # Errors
/// [`AssessError::OutOfRange`] for an empty or invalid grid or a closure order outside 2..=4
/// (the ship is valid by construction); [`AssessError::TooMuchWork`] when the cells'
/// [`estimated_cell_seconds`] exceed [`MAX_MAP_ESTIMATED_S`], before any work.
pub fn threshold_map(
    spec: &ThresholdMapSpec,
    progress: Option<&(dyn Fn(usize, usize) + Sync)>,
) -> Result<Vec<ThresholdCell>, AssessError> {
    use pararoll_numeric::{above, count_at_least, count_within, in_range};
    let periods = "one or more periods in (0, inf) s";
    count_at_least("t01_s", spec.t01_s.len(), 1, periods)?;
    for &t in &spec.t01_s {
        above("t01_s", t, 0.0, periods)?;
    }
    let froudes = "one or more Froude numbers in [0, 0.5]";
    count_at_least("froude", spec.froude.len(), 1, froudes)?;
    for &f in &spec.froude {
        in_range("froude", f, 0.0..=0.5, froudes)?;
    }
    count_within(
        "closure_order",
        spec.closure_order,
        2..=4,
        "2..=4 (higher orders take minutes per cell)",
    )?;
    let open_at_tenth = (
        std::ops::Bound::Excluded(0.1),
        std::ops::Bound::Included(100.0),
    );
    in_range("hs_max_m", spec.hs_max_m, open_at_tenth, "(0.1, 100] m")?;
    let work =
        (spec.t01_s.len() * spec.froude.len()) as f64 * estimated_cell_seconds(spec.closure_order);
    if !(work <= MAX_MAP_ESTIMATED_S) {
        return Err(AssessError::TooMuchWork {
            what: "estimated single-core seconds of the threshold map (cells × cost per cell at the closure order)",
            requested: work,
            limit: MAX_MAP_ESTIMATED_S,
            hint: "fewer periods or Froude numbers, or a lower closure order",
        });
    }
    let cells: Vec<(f64, f64)> = spec
        .t01_s
        .iter()
        .flat_map(|&t| spec.froude.iter().map(move |&f| (t, f)))
        .collect();
    let total = cells.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    Ok(cells
        .par_iter()
        .map(|&(t01_s, froude)| {
            let out = cell(spec, t01_s, froude).unwrap_or_else(|e| ThresholdCell {
                t01_s,
                froude,
                hs_threshold_m: None,
                failure: Some(e.to_string()),
            });
            if let Some(p) = progress {
                p(
                    done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1,
                    total,
                );
            }
            out
        })
        .collect())
}

fn cell(spec: &ThresholdMapSpec, t01_s: f64, froude: f64) -> Result<ThresholdCell, AssessError> {
    let s = &spec.ship;
    let sea = Ittc::new(1.0, t01_s)?;
    let effective = GrimEffectiveWave::new(sea, s.lpp_m(), spec.heading_rad)?;
    let speed = pararoll_spectra::speed_from_froude_m_s(froude, s.lpp_m());
    let encounter = EncounterSpectrum::new(effective, speed, spec.heading_rad)?;
    let fit = fit_filter(&encounter, FitOptions::new(FILTER_ORDER))?;
    let coefficients = s.roll_filter_coefficients(&fit.filter)?;
    let scale = coefficients.upright_threshold_scale(spec.closure_order, 0.02, spec.hs_max_m)?;
    Ok(ThresholdCell {
        t01_s,
        froude,
        hs_threshold_m: scale,
        failure: None,
    })
}
