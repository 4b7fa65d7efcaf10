//! The results several items share, computed once per run and held by the
//! `Context`: their types only. The figure modules compute them
//! (p2_shared, closure_cases, p2_monte_carlo) and read them through the context, which
//! depends on nothing but these types, so no module imports back the one that imports it.

use std::collections::HashMap;

use pararoll_assess::RollHistogram;
use pararoll_filter::{FilterFit, FitOptions, LinearFilter};
use pararoll_hull::{HullMesh, LoadedHull};
use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, Ittc};

/// The sea state, its effective wave, our 6th-order fit and p2's Table 1 filter.
#[derive(Debug)]
pub struct P2Filter {
    /// ITTC spectrum, H1/3 = 5 m, T01 = 9.99 s.
    pub sea: Ittc,
    /// Grim's effective wave for p2's L (Lpp), head seas, Fn = 0.
    pub effective: GrimEffectiveWave<Ittc>,
    /// The options of the fit (defaults of `FitOptions::new(6)`).
    pub options: FitOptions,
    /// Our fit.
    pub fit: FilterFit,
    /// Wall time of the fit, s.
    pub fit_seconds: f64,
    /// p2 Table 1's coefficients as a filter.
    pub paper: LinearFilter,
}

/// 100 (quick: 10) one-hour effective-wave records by superposition and by the SDE.
#[derive(Debug)]
pub struct EffectiveWaveRecords {
    /// Sample interval of the records, s.
    pub dt_s: f64,
    /// Superposition records (p2 eq 12, 1000 equal-energy components, FFT evaluation).
    pub superposition: Vec<Vec<f64>>,
    /// SDE records (our filter, Euler–Maruyama at 0.001 s, kept every 0.1 s).
    pub sde: Vec<Vec<f64>>,
}

/// The C11-class hull from real lines (the DTC transformed to the C11's Cb by Lackenby's method,
/// scaled affinely to its Lpp, B and T and
/// loaded to its GM), its GZ and ΔGM curves and their fits (γ of p2 eq 18, ρ of eq 19).
#[derive(Debug)]
pub struct P2Restoring {
    /// The hull, loaded to p2's draught and GM.
    pub ship: LoadedHull<HullMesh>,
    /// The Lackenby shift that took the DTC's lines to the C11's Cb, in the DTC's axes.
    pub shift: pararoll_hull::SectionShift,
    /// The DTC's LCB forward of AP over its Lpp, the fraction the transformation keeps.
    pub dtc_lcb_fraction: f64,
    /// Heel angles of the GZ curve, rad.
    pub heels_rad: Vec<f64>,
    /// GZ at those heels, m.
    pub gz_m: Vec<f64>,
    /// Odd 9th-order fit of GZ/GM (γ1…γ9).
    pub gz_fit: pararoll_hull::PolynomialFit,
    /// Effective-wave elevations amidships, m (trough positive).
    pub elevations_m: Vec<f64>,
    /// ΔGM at those elevations, m.
    pub delta_gm_m: Vec<f64>,
    /// 12th-order fit of ΔGM (ρ1…ρ12).
    pub dgm_fit: pararoll_hull::PolynomialFit,
    /// Wall time of transforming and loading the mesh and of the two curves with their
    /// fits, s.
    pub seconds: (f64, f64),
}

/// One closure solution.
#[derive(Debug, Clone)]
pub struct Case {
    /// Equations and higher moments per evaluation.
    pub equations: usize,
    /// Higher moments computed per evaluation (0 when the solve failed).
    pub higher: usize,
    /// The moments of `closure_cases::TABLE_MOMENTS`.
    pub moments: [f64; 6],
    /// E[X1ᵏ], k = 1…6, from the closure's cumulants (those above K zero).
    pub roll_raw: [f64; 6],
    /// How the state was obtained, in words.
    pub method: String,
    /// A stable root (not a time average or a stationary transient).
    pub stable_root: bool,
    /// Largest growth rate at the returned root and at the upright root, 1/s.
    pub growth_root_per_s: Option<f64>,
    /// Largest growth rate at the upright root, 1/s.
    pub growth_upright_per_s: Option<f64>,
    /// Relative peak-to-peak of E[X1²] over the last window of the transient.
    pub oscillation: f64,
    /// Wall time, s.
    pub seconds: f64,
    /// E[X1²] over time for the figures: (t_s, the six table moments).
    pub transient: Option<(Vec<f64>, Vec<[f64; 6]>)>,
}

/// Every case: key (system, start, K) with system `fn0`, `fn0_paper`, `fn004`, `shared` and
/// start `consistent` or `p2`.
#[derive(Debug, Default)]
pub struct ClosureResults {
    /// The solutions.
    pub cases: HashMap<(String, String, usize), Case>,
}

/// E[X1²], E[X1⁴] and the kurtosis E[X1⁴]/E[X1²]² of an ensemble, each (value, 95 % half-width):
/// moments over all samples, intervals from the spread between realisations (the kurtosis's
/// by the jackknife over realisations).
#[derive(Debug, Clone)]
pub struct RollMoments {
    /// E[X1²], rad².
    pub ex2: (f64, f64),
    /// E[X1⁴], rad⁴.
    pub ex4: (f64, f64),
    /// Kurtosis (3 for a Gaussian).
    pub kurtosis: (f64, f64),
    /// Realisations.
    pub realisations: usize,
    /// The pooled histogram of X1.
    pub histogram: RollHistogram,
}

/// The Fn = 0.04 case of p2 Table 6: Grim's effective wave in head seas at the encounter
/// frequency of Fn = 0.04, and our 6th-order fit to it.
#[derive(Debug)]
pub struct P2EncounterFilter {
    /// The encounter spectrum of the effective wave, Fn = 0.04, head seas.
    pub encounter: EncounterSpectrum<GrimEffectiveWave<Ittc>>,
    /// Our fit (defaults of `FitOptions::new(6)`).
    pub fit: FilterFit,
}
