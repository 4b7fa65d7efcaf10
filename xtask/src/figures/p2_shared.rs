//! Results several p2 items share: the fitted effective-wave filter and the effective-wave
//! records, each computed once per run.

use std::f64::consts::PI;
use std::time::Instant;

use anyhow::Context as _;
use pararoll_filter::{FilterFit, FitOptions, LinearFilter, Recording, Start, fit_filter};
use pararoll_spectra::{Discretisation, GrimEffectiveWave, Ittc};
use pararoll_synth::{AmplitudeRule, FftGrid, Superposition};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::context::Context;

/// The sea state, its effective wave, our 6th-order fit and p2's Table 1 filter.
#[derive(Debug)]
pub struct P2Filter {
    /// ITTC spectrum, H1/3 = 5 m, T01 = 9.99 s.
    pub sea: Ittc,
    /// Grim's effective wave, L = 262 m, head seas, Fn = 0.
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

/// The C11 stand-in hull, its GZ and ΔGM curves and their fits (γ of p2 eq 18, ρ of eq 19).
#[derive(Debug)]
pub struct P2Restoring {
    /// The stand-in, loaded to p2's draught and GM.
    pub ship: pararoll_hull::LoadedHull,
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
    /// Wall time of the GZ curve and of the ΔGM curve, s.
    pub seconds: (f64, f64),
}

/// Largest |elevation| of the ΔGM curve, m.
pub const DGM_ELEVATION_MAX_M: f64 = 6.0;

/// The shared stand-in restoring terms, computed on first use and written to
/// `data/c11-standin-restoring.json` for the crates downstream.
pub fn p2_restoring(ctx: &Context) -> anyhow::Result<&P2Restoring> {
    if let Some(r) = ctx.p2_restoring.get() {
        return Ok(r);
    }
    let ship = pararoll_hull::c11_standin(&pararoll_hull::C11Particulars::TABLE3)?;
    let heels_rad: Vec<f64> = (0..=40)
        .map(|i| (2.0 * f64::from(i)).to_radians())
        .collect();
    let start = Instant::now();
    let gz_m = ship.gz_curve(&heels_rad, None)?;
    let t_gz = start.elapsed().as_secs_f64();
    let gm = ship.particulars().gm_m;
    let ratio: Vec<f64> = gz_m.iter().map(|g| g / gm).collect();
    let gz_fit = pararoll_hull::fit_odd_polynomial(&heels_rad, &ratio, 5)?;
    let elevations_m: Vec<f64> = (0..=40)
        .map(|i| -DGM_ELEVATION_MAX_M + 0.3 * f64::from(i))
        .collect();
    let start = Instant::now();
    let curve = ship.delta_gm_curve(&elevations_m, ship.hull().length_m())?;
    let t_dgm = start.elapsed().as_secs_f64();
    let delta_gm_m: Vec<f64> = curve.iter().map(|c| c.1).collect();
    let dgm_fit = pararoll_hull::fit_polynomial_without_constant(&elevations_m, &delta_gm_m, 12)?;
    let restoring = serde_json::json!({
        "note": "C11-class stand-in built from p2 Table 3 particulars; not the C11 hull",
        "gm_m": gm,
        "kg_m": ship.kg_m(),
        "gamma": gz_fit.coefficients,
        "gamma_of": "GZ/GM = sum gamma_(2n-1) phi^(2n-1), phi in rad, n = 1..5",
        "rho": dgm_fit.coefficients,
        "rho_of": "delta GM (m) = sum rho_n y^n, n = 1..12, y effective elevation amidships (m, trough positive)",
    });
    std::fs::write(
        ctx.data_path("c11-standin-restoring")
            .with_extension("json"),
        serde_json::to_string_pretty(&restoring)?,
    )?;
    let _ = ctx.p2_restoring.set(P2Restoring {
        ship,
        heels_rad,
        gz_m,
        gz_fit,
        elevations_m,
        delta_gm_m,
        dgm_fit,
        seconds: (t_gz, t_dgm),
    });
    ctx.p2_restoring.get().context("restoring cache")
}

/// Record length, s (p2 §4.2).
pub const RECORD_S: f64 = 3600.0;
/// Sample interval kept, s.
pub const RECORD_DT_S: f64 = 0.1;
/// Euler–Maruyama step, s (p2 §2).
pub const EM_DT_S: f64 = 0.001;
/// Superposition components.
pub const COMPONENTS: usize = 1000;

/// The shared filter, fitted on first use.
pub fn p2_filter(ctx: &Context) -> anyhow::Result<&P2Filter> {
    if let Some(f) = ctx.p2_filter.get() {
        return Ok(f);
    }
    let r = &ctx.reference;
    let sea = Ittc::new(r.p2("/sea_state/H13_m")?, r.p2("/sea_state/T01_s")?)?;
    let effective = GrimEffectiveWave::new(sea, r.p2("/sea_state/effective_wave_length_m")?, PI)?;
    let options = FitOptions::new(6);
    let start = Instant::now();
    let fit = fit_filter(&effective, options)?;
    let fit_seconds = start.elapsed().as_secs_f64();
    let alpha = (1..=6)
        .map(|i| r.p2(&format!("/table1_arma6/alpha{i}")))
        .collect::<anyhow::Result<Vec<f64>>>()?;
    let paper = LinearFilter::new(alpha, r.p2("/table1_arma6/k")?)?;
    let _ = ctx.p2_filter.set(P2Filter {
        sea,
        effective,
        options,
        fit,
        fit_seconds,
        paper,
    });
    ctx.p2_filter.get().context("filter cache")
}

/// The shared records, simulated on first use, in parallel over realisations; each record is
/// a function of its own seed only, so the result does not depend on the thread count.
pub fn effective_wave_records(ctx: &Context) -> anyhow::Result<&EffectiveWaveRecords> {
    if let Some(r) = ctx.p2_records.get() {
        return Ok(r);
    }
    let p2 = p2_filter(ctx)?;
    let realisations = ctx.realisations(100, 10);
    let n = (RECORD_S / RECORD_DT_S) as usize;
    let grid = FftGrid::for_record(RECORD_S, RECORD_DT_S)?;
    let bins = Discretisation::equal_energy(&p2.effective, COMPONENTS)?;
    let every = (RECORD_DT_S / EM_DT_S).round() as usize;
    let superposition = parallel_map(realisations, |i| {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(10_000 + i as u64);
        let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng).snapped_to(&grid);
        Ok(wave.sample_fft(0.0, &grid, n)?)
    })?;
    let sde = parallel_map(realisations, |i| {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(20_000 + i as u64);
        let plan = Recording {
            dt_s: EM_DT_S,
            steps: n * every,
            record_every: every,
        };
        Ok(p2
            .fit
            .filter
            .simulate_euler_maruyama(plan, Start::Stationary, &mut rng)?)
    })?;
    let _ = ctx.p2_records.set(EffectiveWaveRecords {
        dt_s: RECORD_DT_S,
        superposition,
        sde,
    });
    ctx.p2_records.get().context("records cache")
}

/// `f(0..count)` on all cores, results in index order.
fn parallel_map<T: Send>(
    count: usize,
    f: impl Fn(usize) -> anyhow::Result<T> + Sync,
) -> anyhow::Result<Vec<T>> {
    let workers = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(count.max(1));
    let mut slots: Vec<Option<anyhow::Result<T>>> = (0..count).map(|_| None).collect();
    std::thread::scope(|scope| {
        let chunks: Vec<_> = slots
            .chunks_mut(count.div_ceil(workers).max(1))
            .enumerate()
            .collect();
        let size = count.div_ceil(workers).max(1);
        for (c, chunk) in chunks {
            let f = &f;
            scope.spawn(move || {
                for (j, slot) in chunk.iter_mut().enumerate() {
                    *slot = Some(f(c * size + j));
                }
            });
        }
    });
    slots
        .into_iter()
        .map(|s| s.context("a worker did not finish")?)
        .collect()
}
