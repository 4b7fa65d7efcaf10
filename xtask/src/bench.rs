//! `cargo xtask bench [--peers]`: the headline performance figures in one table, and the same
//! work in plain Python/numpy beside them.

use crate::best_of::best_of;
use std::process::Command;

use anyhow::Context as _;
use pararoll_closure::ClosedMomentSystem;
use pararoll_filter::{FitOptions, LinearFilter, fit_filter};
use pararoll_integrate::{SdeScheme, SdeStepper};
use pararoll_ship::{RollFilterCoefficients, RollFilterParams};
use pararoll_ship::{RollFilterSde, RollModel};
use pararoll_spectra::{Discretisation, GrimEffectiveWave, Ittc, PiersonMoskowitz};
use pararoll_synth::{AmplitudeRule, FftGrid, Superposition};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

/// Options of `bench`.
#[derive(Debug, clap::Args)]
pub struct Options {
    /// Also run the Python/numpy peers under benches/peers/ and print the ratios.
    #[arg(long)]
    pub peers: bool,
    /// Also time the same calls through the Python package (`pip install ./python`; the
    /// interpreter is $PARAROLL_PYTHON or python3) and print the binding overhead.
    #[arg(long)]
    pub python: bool,
}

/// The roll + filter system of the SDE rows, the criterion benches' own
/// (`benches/roll_filter_system.toml`).
fn bench_system() -> anyhow::Result<(LinearFilter, RollModel)> {
    #[derive(serde::Deserialize)]
    struct File {
        roll_filter: RollFilterCoefficients,
    }
    let path = crate::project_root().join("benches/roll_filter_system.toml");
    let c = toml::from_str::<File>(&std::fs::read_to_string(&path)?)?.roll_filter;
    Ok((LinearFilter::new(c.alpha.clone(), c.k)?, c.model().clone()))
}

fn sde_path_steps_per_s() -> anyhow::Result<f64> {
    let (filter, model) = bench_system()?;
    let sde: RollFilterSde<'_, { pararoll_assess::ROLL_FILTER_STATES }> =
        RollFilterSde::new(&model, &filter)?;
    let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, 0.001)?;
    let steps = 2_000_000;
    let t = best_of(3, || {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
        let mut x = [5f64.to_radians(), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        for i in 0..steps {
            x = stepper.step(&sde, i as f64 * 0.001, &x, &mut rng);
        }
        x[0]
    });
    Ok(steps as f64 / t)
}

fn synthesis_seconds() -> anyhow::Result<f64> {
    let sea = PiersonMoskowitz::from_wind(21.0)?;
    let bins = Discretisation::equal_energy(&sea, 1000)?;
    let grid = FftGrid::for_record(3.0 * 3600.0, 0.05)?;
    let wave = Superposition::new(
        &bins,
        AmplitudeRule::Fixed,
        &mut Xoshiro256PlusPlus::seed_from_u64(1),
    )
    .snapped_to(&grid);
    let mut err = None;
    let t = best_of(5, || {
        if let Err(e) = wave.sample_fft(0.0, &grid, 216_000) {
            err = Some(e);
        }
    });
    match err {
        Some(e) => Err(e.into()),
        None => Ok(t),
    }
}

fn closure_seconds(k: usize) -> anyhow::Result<f64> {
    let c = RollFilterParams {
        beta1: 3.64e-3,
        beta3: 4.25,
        omega0: std::f64::consts::TAU / 25.1,
        gm_m: 1.965,
        gamma: [1.016, 2.652, -5.440, 3.102, -0.601],
        rho: vec![
            0.02385, 0.03819, 0.002684, -0.002935, 0.0001551, 0.0002012, -1.2e-05, -7.668e-06,
            3.125e-07, 1.521e-07, -2.91e-09, -1.211e-09,
        ],
        alpha: vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140],
        k: 0.0459,
    }
    .check()?;
    let sde = c.sde();
    let mut out = Ok(());
    let t = best_of(3, || {
        let sys = ClosedMomentSystem::new(sde, k).expect("valid closure order");
        let start = vec![0.0; sys.len()];
        if let Err(e) = sys.steady_newton(&start) {
            out = Err(e);
        }
    });
    out?;
    Ok(t)
}

fn peer(script: &str) -> Result<f64, String> {
    peer_with(script, &[])
}

/// Runs `benches/peers/<script> <args>` and reads its `RESULT <value>` line.
fn peer_with(script: &str, args: &[&str]) -> Result<f64, String> {
    let path = crate::project_root().join("benches/peers").join(script);
    let python = std::env::var("PARAROLL_PYTHON").unwrap_or_else(|_| "python3".to_owned());
    let output = Command::new(&python)
        .arg(&path)
        .args(args)
        .output()
        .map_err(|_| "python3 is missing".to_owned())?;
    if !output.status.success() {
        let err = String::from_utf8_lossy(&output.stderr);
        return Err(if err.contains("No module named 'numpy'") {
            "numpy is not installed (pip install numpy)".to_owned()
        } else if err.contains("No module named 'pararoll'") {
            "the pararoll package is not installed (pip install ./python)".to_owned()
        } else if err.contains("No module named 'numba'") {
            "numba is not installed (pip install numba)".to_owned()
        } else {
            format!("{script} failed: {}", err.lines().last().unwrap_or(""))
        });
    }
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .find_map(|l| {
            l.strip_prefix("RESULT ")
                .and_then(|v| v.trim().parse().ok())
        })
        .ok_or_else(|| format!("{script} printed no RESULT line"))
}

/// Runs the headline benchmarks and prints them.
/// Path-steps per second of the product's ensemble (`RollEnsemble::run`, lockstep SIMD
/// lanes, observers every 20 steps) with the same model as [`sde_path_steps_per_s`], on
/// `threads` threads.
fn ensemble_path_steps_per_s(
    threads: usize,
    simd: pararoll_assess::SimdLevel,
) -> anyhow::Result<f64> {
    let (filter, model) = bench_system()?;
    let spec = pararoll_assess::RollEnsembleParams {
        thresholds_rad: vec![10f64.to_radians(), 20f64.to_radians()],
        simd,
        ..pararoll_assess::RollEnsembleParams::p2(16 * threads, 600.0, 1)
    }
    .check()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    let mut failed = None;
    // Best of 9 (about 0.4 s of ensembles): on this shared VM a stretch of a few tenths of a
    // second can run 20 % slow, which best of 5 did not always get past.
    let t = best_of(9, || {
        pool.install(|| {
            if let Err(e) = spec.run(&model, &filter, None) {
                failed = Some(e);
            }
        })
    });
    if let Some(e) = failed {
        return Err(e.into());
    }
    Ok(spec.realisations as f64 * spec.steps() as f64 / t)
}

/// p2's superposition Monte Carlo through the product (`RollEnsemble::run_superposition`:
/// 1 h paths, 1000 equal-energy components of p2's effective wave, RK4 at 0.02 s), one
/// thread: ms per path, and ms per path of its record alone (the FFT synthesis at 0.01 s).
fn superposition_ms_per_path() -> anyhow::Result<(f64, f64)> {
    let (_, model) = bench_system()?;
    let effective = GrimEffectiveWave::new(Ittc::new(5.0, 9.99)?, 262.0, std::f64::consts::PI)?;
    let wave = pararoll_assess::SuperpositionWave::equal_energy(&effective, 1000)?;
    let spec = pararoll_assess::RollEnsembleParams {
        dt_s: 0.02,
        record_every: 1,
        ..pararoll_assess::RollEnsembleParams::p2(4, 3600.0, 1)
    }
    .check()?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let mut failed = None;
    let t = best_of(3, || {
        pool.install(|| {
            if let Err(e) = spec.run_superposition(&model, &wave, None) {
                failed = Some(e);
            }
        })
    });
    if let Some(e) = failed {
        return Err(e.into());
    }
    let bins = Discretisation::equal_energy(&effective, 1000)?;
    let grid = FftGrid::for_record(3600.0, 0.01)?;
    let record = best_of(3, || {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
        let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng).snapped_to(&grid);
        wave.sample_fft(0.0, &grid, 360_002).map(|y| y[0])
    });
    Ok((1e3 * t / spec.realisations as f64, 1e3 * record))
}

pub fn run(options: &Options) -> anyhow::Result<()> {
    let (ensemble_one_thread, synth) = headline()?;
    if options.peers {
        peers(ensemble_one_thread, synth);
    }
    if options.python {
        bindings()?;
    }
    Ok(())
}

/// The headline table; returns the one-thread `RollEnsemble::run` rate (path-steps/s) and
/// the synthesis time (s), which the peers are compared with.
fn headline() -> anyhow::Result<(f64, f64)> {
    let sde = sde_path_steps_per_s().context("8-state SDE")?;
    let synth = synthesis_seconds().context("synthesis")?;
    let fit = best_of(3, || {
        let target = GrimEffectiveWave::new(
            Ittc::new(5.0, 9.99).expect("valid"),
            262.0,
            std::f64::consts::PI,
        )
        .expect("valid");
        fit_filter(&target, FitOptions::new(6)).map(|f| f.objective)
    });
    let closures: Vec<(usize, f64)> = (2..=4)
        .map(|k| Ok((k, closure_seconds(k)?)))
        .collect::<anyhow::Result<_>>()?;
    println!("| headline (one core unless stated) | pararoll |");
    println!("|---|---|");
    println!(
        "| 8-state roll + filter SDE, Euler–Maruyama, one path alone (`SdeStepper`, rand_distr normals) | {:.1} M path-steps/s ({:.1} ns/step) |",
        sde / 1e6,
        1e9 / sde
    );
    let best = pararoll_assess::SimdLevel::detected();
    let mut ensemble_rate = [0.0; 2];
    for threads in [1, 2] {
        let rate = ensemble_path_steps_per_s(threads, pararoll_assess::SimdLevel::Best)
            .context("ensemble")?;
        ensemble_rate[threads - 1] = rate;
        println!(
            "| the same through `RollEnsemble::run` (assess path: lockstep lanes, ziggurat normals, observers; {}), {threads} thread(s) | {:.1} M path-steps/s ({:.2} ns/step per core) |",
            best.name(),
            rate / 1e6,
            1e9 * threads as f64 / rate
        );
    }
    println!(
        "| two threads over one | {:.2}× |",
        ensemble_rate[1] / ensemble_rate[0]
    );
    for level in [
        pararoll_assess::SimdLevel::Scalar,
        pararoll_assess::SimdLevel::Avx2,
        pararoll_assess::SimdLevel::Avx512,
    ] {
        match ensemble_path_steps_per_s(1, level) {
            Ok(rate) => println!(
                "| `RollEnsemble::run` dispatched at {}, 1 thread | {:.2} ns/step |",
                level.name(),
                1e9 / rate
            ),
            Err(e) => println!("| `RollEnsemble::run` at {} | {e} |", level.name()),
        }
    }
    let (per_path_ms, record_ms) = superposition_ms_per_path().context("superposition")?;
    println!(
        "| p2's superposition Monte Carlo through `RollEnsemble::run_superposition` (1 h, 1000 components, RK4 at 0.02 s), 1 thread | {per_path_ms:.1} ms/path, of which the record {record_ms:.1} ms |"
    );
    println!(
        "| 3 h at 20 Hz from 1000 components (FFT) | {:.2} ms |",
        1e3 * synth
    );
    println!(
        "| 6th-order filter fit to p2's effective wave | {:.1} ms |",
        1e3 * fit
    );
    for (k, t) in &closures {
        println!(
            "| closure order {k}: generate + Newton steady state | {:.1} ms |",
            1e3 * t
        );
    }
    Ok((ensemble_rate[0], synth))
}

/// The Python peers of benches/peers beside our one-thread ensemble and synthesis.
fn peers(ensemble_one_thread: f64, synth: f64) {
    println!();
    println!(
        "| peer (benches/peers, Python; one thread, roll observed every 20 steps) | peer | pararoll | ratio |"
    );
    println!("|---|---|---|---|");
    // Ours per core: `RollEnsemble::run` on one thread, observers included, as the
    // peers observe too.
    let ours_ns = 1e9 / ensemble_one_thread;
    for (script, what) in [
        (
            "sde_ensemble.py",
            "8-state SDE, numpy vectorised over 10 000 paths, in place, block normals",
        ),
        (
            "sde_ensemble_numba.py",
            "8-state SDE, numba fastmath loop, scalar state, block normals",
        ),
    ] {
        match peer(script) {
            Ok(p) => println!(
                "| {what} | {:.1} ns/path-step | {ours_ns:.2} ns/path-step | pararoll {:.1}× |",
                1e9 / p,
                1e9 / p / ours_ns
            ),
            Err(e) => println!("| {what} | {e} | {ours_ns:.2} ns/path-step | — |"),
        }
    }
    match peer("synthesis.py") {
        Ok(p) => println!(
            "| 3 h at 20 Hz, numpy irfft | {:.2} ms | {:.2} ms | pararoll {:.1}× |",
            1e3 * p,
            1e3 * synth,
            p / synth
        ),
        Err(e) => println!("| 3 h at 20 Hz | {e} | {:.2} ms | — |", 1e3 * synth),
    }
}

/// The cost of calling through the Python bindings against the same work in Rust.
fn bindings() -> anyhow::Result<()> {
    println!();
    println!("| binding overhead (best of 5) | Rust | Python | Python / Rust |");
    println!("|---|---|---|---|");
    for (case, what, rust) in crate::bench_bindings::rust_cases()? {
        match peer_with("binding_overhead.py", &[case]) {
            Ok(py) => println!(
                "| {what} | {:.2} ms | {:.2} ms | {:.3} |",
                1e3 * rust,
                1e3 * py,
                py / rust
            ),
            Err(e) => println!("| {what} | {:.2} ms | {e} | — |", 1e3 * rust),
        }
    }
    Ok(())
}
