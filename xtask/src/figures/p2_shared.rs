//! Results several p2 items share: the fitted effective-wave filter and the effective-wave
//! records, each computed once per run.

use std::f64::consts::PI;
use std::time::Instant;

use anyhow::Context as _;
use pararoll_filter::{FitOptions, LinearFilter, Recording, Start, fit_filter};
use pararoll_hull::{DtcParticulars, HullMesh, RestoringSampling};
use pararoll_spectra::{Discretisation, EncounterSpectrum, GrimEffectiveWave};
use pararoll_synth::{AmplitudeRule, FftGrid, Superposition};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::context::Context;
use crate::shared_results::{EffectiveWaveRecords, P2EncounterFilter, P2Filter, P2Restoring};

/// The DTC mesh shipped in the repository (data/dtc, provenance in docs/hull.md).
pub fn dtc_mesh_path() -> std::path::PathBuf {
    crate::project_root().join("data/dtc/DTC-scaled.stl.gz")
}

/// The full-scale DTC mesh, read once per run.
pub fn dtc_mesh(ctx: &Context) -> anyhow::Result<&HullMesh> {
    if let Some(m) = ctx.dtc_mesh.get() {
        return Ok(m);
    }
    let path = dtc_mesh_path();
    let bytes = std::fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
    let mesh = HullMesh::from_stl_bytes(&bytes, &DtcParticulars::PUBLISHED.mesh_options())?;
    let _ = ctx.dtc_mesh.set(mesh);
    ctx.dtc_mesh.get().context("mesh cache")
}

/// The shared restoring terms of the real-lines C11-class hull, computed on first use and
/// written to `data/c11-class-restoring.json` for the crates downstream.
pub fn p2_restoring(ctx: &Context) -> anyhow::Result<&P2Restoring> {
    if let Some(r) = ctx.p2_restoring.get() {
        return Ok(r);
    }
    let start = Instant::now();
    let target = ctx.p2.c11;
    let dtc = DtcParticulars::PUBLISHED;
    let (ship, shift) = dtc.transformed_to(dtc_mesh(ctx)?, &target)?;
    let dtc_lcb_fraction = dtc
        .loaded(dtc_mesh(ctx)?.clone(), target.gm_m)?
        .particulars()
        .lcb_from_ap_m
        / dtc.lpp_m;
    let t_mesh = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let fit = ship.restoring_fit(&RestoringSampling::p2(target.lpp_m))?;
    let t_fit = start.elapsed().as_secs_f64();
    let restoring = serde_json::json!({
        "note": format!(
            "C11-class hull from real lines: the DTC transformed by Lackenby's method to the C11's Cb {} (its LCB/Lpp {dtc_lcb_fraction:.4} kept), then scaled affinely to the C11's Lpp, B and T, loaded to GM {} m",
            target.cb,
            target.gm_m
        ),
        "lpp_m": target.lpp_m,
        "gm_m": fit.gm_m,
        "kg_m": ship.kg_m(),
        "gamma": fit.gamma_fit.coefficients,
        "gamma_of": "GZ/GM = sum gamma_(2n-1) phi^(2n-1), phi in rad, n = 1..5, gamma_1 = 1 (GZ'(0) = GM)",
        "rho": fit.rho_fit.coefficients,
        "rho_of": "delta GM (m) = sum rho_n y^n, n = 1..12, y effective elevation amidships (m, trough positive)",
    });
    std::fs::write(
        ctx.data_path("c11-class-restoring").with_extension("json"),
        serde_json::to_string_pretty(&restoring)?,
    )?;
    let _ = ctx.p2_restoring.set(P2Restoring {
        ship,
        shift,
        dtc_lcb_fraction,
        heels_rad: fit.sampling.heels_rad.clone(),
        gz_m: fit.gz_m,
        gz_fit: fit.gamma_fit,
        elevations_m: fit.sampling.elevations_m,
        delta_gm_m: fit.delta_gm_m,
        dgm_fit: fit.rho_fit,
        seconds: (t_mesh, t_fit),
    });
    ctx.p2_restoring.get().context("restoring cache")
}

/// The roll model's ship from the C11-class hull's fits (γ of Fig 9, ρ of Fig 4) with p2's
/// roll period and damping at Fn = 0: the ship of the threshold map, its Monte Carlo check
/// and the method map.
pub fn c11_roll_ship(ctx: &Context) -> anyhow::Result<pararoll_assess::RollShip> {
    let r = p2_restoring(ctx)?;
    Ok(pararoll_assess::RollShipParams {
        lpp_m: r.ship.perpendiculars().lpp_m(),
        gm_m: r.ship.particulars().gm_m,
        roll_period_s: ctx.p2.roll_period_s,
        beta1_per_s: ctx.p2.damping_fn0.beta1_per_s,
        beta3_s_per_rad2: ctx.p2.damping_fn0.beta3_s_per_rad2,
        gamma: std::array::from_fn(|i| r.gz_fit.coefficients[i]),
        rho: r.dgm_fit.coefficients.clone(),
    }
    .check()?)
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
    let sea = ctx.p2.sea()?;
    let effective = GrimEffectiveWave::new(sea, ctx.p2.effective_wave_length_m, PI)?;
    let options = FitOptions::new(pararoll_assess::FILTER_ORDER);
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

/// The Fn = 0.04 encounter spectrum (Lpp of p2, head seas) and our fit to it, on first use.
pub fn p2_filter_fn004(ctx: &Context) -> anyhow::Result<&P2EncounterFilter> {
    if let Some(f) = ctx.p2_filter_fn004.get() {
        return Ok(f);
    }
    let lpp = ctx.p2.effective_wave_length_m;
    let speed = pararoll_spectra::speed_from_froude_m_s(0.04, lpp);
    let encounter =
        EncounterSpectrum::new(GrimEffectiveWave::new(ctx.p2.sea()?, lpp, PI)?, speed, PI)?;
    let fit = fit_filter(&encounter, FitOptions::new(pararoll_assess::FILTER_ORDER))?;
    let _ = ctx
        .p2_filter_fn004
        .set(P2EncounterFilter { encounter, fit });
    ctx.p2_filter_fn004.get().context("Fn = 0.04 filter cache")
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
