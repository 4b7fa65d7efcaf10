//! The superposition ensemble (`RollEnsemble::run_superposition`) against what it documents: a
//! naive reference (the record summed component by component at each sample, a plain RK4
//! loop), the damped oscillator's closed form when the waves cannot reach the roll, the
//! record's variance as the X3 moment, SIMD lanes against one path per vector, thread-count
//! independence and a blow-up named.

use pararoll_assess::{
    AssessError, RollEnsemble, RollEnsembleParams, SimdLevel, SuperpositionWave,
};
use pararoll_integrate::realisation_rng;
use pararoll_ship::{GmVariation, Restoring, RollModel};
use pararoll_spectra::{Discretisation, Ittc};
use pararoll_synth::{AmplitudeRule, FftGrid, Superposition};

const COMPONENTS: usize = 200;

fn model(rho: Vec<f64>) -> RollModel {
    RollModel::new(
        3.64e-3,
        4.25,
        std::f64::consts::TAU / 25.1,
        1.965,
        Restoring::OddPolynomial([0.922, 2.717, -4.768, 2.326, -0.390]),
        GmVariation::Polynomial(rho),
    )
    .unwrap()
}

fn sea() -> Ittc {
    Ittc::new(2.0, 9.99).unwrap()
}

fn ensemble(realisations: usize, duration_s: f64) -> RollEnsemble {
    RollEnsembleParams {
        dt_s: 0.02,
        record_every: 2,
        burn_in_s: 10.0,
        thresholds_rad: vec![2f64.to_radians()],
        trace_every: Some(25),
        ..RollEnsembleParams::p2(realisations, duration_s, 11)
    }
    .check()
    .unwrap()
}

/// What the reference keeps of one path: Σ φ², the largest |φ|, Σ y² over the observations,
/// the trace, and the time of the first observation outside |φ| ≤ π.
struct Reference {
    sums: [f64; 3],
    trace: Vec<f64>,
    left_at_s: Option<f64>,
}

/// One path as documented: its phases from realisation i's stream, the components snapped to
/// the FFT grid of dt/2 and summed directly at each sample (no FFT), RK4 written out, the
/// burn-in unobserved, then every `record_every` steps: Σ φ², the largest |φ|, Σ y² and the
/// trace; the path stops at the first observation outside |φ| ≤ π.
fn reference_path(spec: &RollEnsemble, m: &RollModel, spectrum: &Ittc, i: usize) -> Reference {
    let h = 0.5 * spec.dt_s;
    let burn = (spec.burn_in_s / spec.dt_s).round() as usize;
    let steps = (spec.duration_s / spec.dt_s) as usize;
    let span_s = (burn + steps) as f64 * spec.dt_s + h;
    let grid = FftGrid::for_record(span_s, h).unwrap();
    let bins = Discretisation::equal_energy(spectrum, COMPONENTS).unwrap();
    let mut rng = realisation_rng(spec.seed, i as u64);
    let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng).snapped_to(&grid);
    let y = |t: f64| {
        let k = (t / h).round();
        wave.elevation_m(k * h)
    };
    let f = |t: f64, x: [f64; 2]| [x[1], m.acceleration(x[0], x[1], y(t))];
    let (mut x, dt) = (
        [spec.initial_roll_rad, spec.initial_roll_rate_rad_s],
        spec.dt_s,
    );
    let mut out = Reference {
        sums: [0.0; 3],
        trace: Vec::new(),
        left_at_s: None,
    };
    for n in 1..=burn + steps {
        let t = (n - 1) as f64 * dt;
        let k1 = f(t, x);
        let k2 = f(
            t + 0.5 * dt,
            [x[0] + 0.5 * dt * k1[0], x[1] + 0.5 * dt * k1[1]],
        );
        let k3 = f(
            t + 0.5 * dt,
            [x[0] + 0.5 * dt * k2[0], x[1] + 0.5 * dt * k2[1]],
        );
        let k4 = f(t + dt, [x[0] + dt * k3[0], x[1] + dt * k3[1]]);
        for s in 0..2 {
            x[s] += dt / 6.0 * (k1[s] + 2.0 * k2[s] + 2.0 * k3[s] + k4[s]);
        }
        let Some(done) = n.checked_sub(burn).filter(|&d| d > 0) else {
            continue;
        };
        if done % spec.record_every == 0 {
            if !(x[0].abs() <= std::f64::consts::PI) {
                out.left_at_s = Some(n as f64 * dt);
                return out;
            }
            out.sums[0] += x[0] * x[0];
            out.sums[1] = out.sums[1].max(x[0].abs());
            out.sums[2] += y(n as f64 * dt).powi(2);
        }
        if spec.trace_every.is_some_and(|e| done % e == 0) {
            out.trace.push(x[0]);
        }
    }
    out
}

/// Each listed path of `spec` against the reference: its observation count, Σ φ², largest
/// |φ|, Σ y² and (realisation 0) its trace.
fn check_against_reference(spec: &RollEnsemble, m: &RollModel, paths: &[usize]) {
    let wave = SuperpositionWave::equal_energy(&sea(), COMPONENTS).unwrap();
    let result = spec.run_superposition(m, &wave, None).unwrap();
    assert_eq!(result.paths.len(), spec.realisations);
    let observations = (spec.duration_s / spec.dt_s) as usize / spec.record_every;
    for &i in paths {
        let r = reference_path(spec, m, &sea(), i);
        let p = &result.paths[i];
        assert_eq!(p.roll_powers[0], observations as f64);
        assert!(
            close(p.roll_powers[2], r.sums[0], 1e-9),
            "{i}: Σφ² {} against {}",
            p.roll_powers[2],
            r.sums[0]
        );
        assert!(close(p.max_abs_roll_rad, r.sums[1], 1e-9));
        let e_y2 = p.moments[2].second_moment() * observations as f64;
        assert!(
            close(e_y2, r.sums[2], 1e-9),
            "{i}: Σy² {e_y2} against {}",
            r.sums[2]
        );
        if i == 0 {
            assert_eq!(p.trace.len(), r.trace.len());
            for (a, b) in p.trace.iter().zip(&r.trace) {
                assert!(close(*a, *b, 1e-9), "trace {a} against {b}");
            }
        } else {
            assert!(p.trace.is_empty());
        }
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

#[test]
fn each_path_is_the_documented_record_and_rk4_loop() {
    let m = model(vec![0.507, 0.037, -0.0095, -0.0031]);
    // Two groups of lanes (path 9 is the second group's second), a burn-in and a trace.
    check_against_reference(&ensemble(11, 120.0), &m, &[0, 2, 9]);
    // 1024 steps: twice that is a power of two, so the record's grid must reach one sample
    // past the last stage (the last step's k4 and the last observation's y).
    let whole = RollEnsembleParams {
        dt_s: 0.02,
        record_every: 1,
        trace_every: Some(64),
        ..RollEnsembleParams::p2(2, 20.48, 4)
    }
    .check()
    .unwrap();
    assert_eq!(whole.steps(), 1024);
    check_against_reference(&whole, &m, &[0, 1]);
}

#[test]
fn without_gm_variation_the_roll_is_the_damped_oscillators_decay() {
    let beta1 = 0.02;
    let omega0 = std::f64::consts::TAU / 25.1;
    let m = RollModel::new(
        beta1,
        0.0,
        omega0,
        1.965,
        Restoring::OddPolynomial([1.0, 0.0, 0.0, 0.0, 0.0]),
        GmVariation::Polynomial(vec![0.0]),
    )
    .unwrap();
    let spec = RollEnsembleParams {
        dt_s: 0.02,
        record_every: 1,
        trace_every: Some(50),
        ..RollEnsembleParams::p2(2, 200.0, 3)
    }
    .check()
    .unwrap();
    let wave = SuperpositionWave::equal_energy(&sea(), COMPONENTS).unwrap();
    let result = spec.run_superposition(&m, &wave, None).unwrap();
    let (phi0, wd) = (
        5f64.to_radians(),
        (omega0 * omega0 - beta1 * beta1 / 4.0).sqrt(),
    );
    let exact = |t: f64| {
        phi0 * (-beta1 * t / 2.0).exp() * ((wd * t).cos() + beta1 / (2.0 * wd) * (wd * t).sin())
    };
    let trace = &result.paths[0].trace;
    assert_eq!(trace.len(), 200);
    for (k, phi) in trace.iter().enumerate() {
        let t = (k + 1) as f64;
        assert!(
            (phi - exact(t)).abs() < 1e-9,
            "t = {t}: {phi} against {}",
            exact(t)
        );
    }
    // The elevation is still the record's: its time-averaged square near the variance of
    // the components (orthogonal over the record, so within the window's leakage).
    let e_y2: f64 = result
        .paths
        .iter()
        .map(|p| p.moments[2].second_moment())
        .sum::<f64>()
        / 2.0;
    assert!(
        close(e_y2, wave.variance_m2(), 0.1),
        "E[y²] {e_y2} against {}",
        wave.variance_m2()
    );
}

#[test]
fn the_result_does_not_depend_on_the_thread_count() {
    let (spec, m) = (
        ensemble(5, 60.0),
        model(vec![0.507, 0.037, -0.0095, -0.0031]),
    );
    let wave = SuperpositionWave::equal_energy(&sea(), COMPONENTS).unwrap();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| spec.run_superposition(&m, &wave, None).unwrap())
    };
    assert_eq!(run(1), run(2));
}

/// Lanes at the CPU's widest level against one path per vector (scalar), 11 paths so that the
/// last group is not full, with a burn-in, thresholds and a trace: the same bits.
#[test]
fn the_lanes_are_the_paths_alone_bit_for_bit() {
    let m = model(vec![0.507, 0.037, -0.0095, -0.0031]);
    let wave = SuperpositionWave::equal_energy(&sea(), COMPONENTS).unwrap();
    let at = |simd: SimdLevel| {
        RollEnsembleParams {
            simd,
            start_spread_rad: 0.01,
            ..ensemble(11, 90.0).params().clone()
        }
        .check()
        .unwrap()
        .run_superposition(&m, &wave, None)
        .unwrap()
    };
    let (scalar, best) = (at(SimdLevel::Scalar), at(SimdLevel::Best));
    assert_eq!(scalar.paths.len(), 11);
    assert!(!scalar.paths[0].trace.is_empty());
    assert_eq!(scalar, best);
}

#[test]
fn a_path_that_leaves_the_physical_range_is_named_as_the_reference_finds_it() {
    let m = model(vec![40.0]);
    let spec = RollEnsembleParams {
        dt_s: 0.02,
        record_every: 1,
        ..RollEnsembleParams::p2(10, 600.0, 5)
    }
    .check()
    .unwrap();
    let rough = Ittc::new(8.0, 9.99).unwrap();
    let wave = SuperpositionWave::equal_energy(&rough, COMPONENTS).unwrap();
    let first = (0..10)
        .find_map(|i| {
            reference_path(&spec, &m, &rough, i)
                .left_at_s
                .map(|t| (i, t))
        })
        .expect("the reference blows up");
    match spec.run_superposition(&m, &wave, None) {
        Err(AssessError::BlownUp { realisation, t_s }) => {
            assert_eq!(realisation, first.0);
            assert!((t_s - first.1).abs() < 1e-9, "{t_s} against {}", first.1);
        }
        other => panic!("expected a blow-up, got {other:?}"),
    }
}

#[test]
fn a_record_past_its_limit_is_refused_before_any_allocation() {
    let m = model(vec![0.5]);
    let spec = RollEnsembleParams {
        dt_s: 0.0001,
        ..RollEnsembleParams::p2(1, 3600.0, 1)
    }
    .check()
    .unwrap();
    let wave = SuperpositionWave::equal_energy(&sea(), COMPONENTS).unwrap();
    let e = spec.run_superposition(&m, &wave, None).unwrap_err();
    assert!(matches!(e, AssessError::TooMuchWork { .. }), "{e}");
    assert!(e.to_string().contains("record samples per path"), "{e}");
}

#[test]
fn a_step_that_resolves_no_roll_cycle_is_refused_by_name() {
    let m = model(vec![0.5]);
    let spec = RollEnsembleParams {
        dt_s: 5.0,
        record_every: 1,
        ..RollEnsembleParams::p2(1, 3600.0, 1)
    }
    .check()
    .unwrap();
    let wave = SuperpositionWave::equal_energy(&sea(), COMPONENTS).unwrap();
    let e = spec
        .run_superposition(&m, &wave, None)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("dt_s = 5 s") && e.contains("twentieth"),
        "{e}"
    );
}

#[test]
fn a_wave_without_components_is_refused_by_name() {
    let e = SuperpositionWave::equal_energy(&sea(), 0).unwrap_err();
    assert!(matches!(e, AssessError::Spectrum(_)), "{e}");
}
