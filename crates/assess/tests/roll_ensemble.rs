//! The lockstep (SIMD) ensemble against the naive reference: each path stepped alone by
//! `SdeStepper` from its own generator (ziggurat normals drawn one at a time), observed the
//! same way. Bit-identical, for a group that is not full, for 1 and 2 threads, with a trace
//! whose spacing is not the observations'.

use pararoll_assess::{FilterStart, Observables, RollEnsemble, RollHistogram, SimdLevel};
use pararoll_filter::{LinearFilter, StationarySampler};
use pararoll_integrate::{PathRng, RunningMoments, SdeScheme, SdeStepper, Ziggurat};
use pararoll_ship::{GmVariation, Restoring, RollFilterSde, RollModel};

fn model() -> RollModel {
    RollModel::new(
        3.64e-3,
        4.25,
        std::f64::consts::TAU / 25.1,
        1.965,
        Restoring::OddPolynomial([0.922, 2.717, -4.768, 2.326, -0.390]),
        GmVariation::Polynomial(vec![0.507, 0.037, -0.0095, -0.0031]),
    )
    .unwrap()
}

fn filter() -> LinearFilter {
    LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459).unwrap()
}

/// One path alone: the filter stationary, roll at the start angle, Euler–Maruyama, observed
/// after every `record_every` steps; (Σ φᵏ, entries with their first times, max |φ|,
/// histogram, trace, moments).
#[allow(clippy::type_complexity)]
fn reference_path(
    spec: &RollEnsemble,
    index: usize,
) -> (
    [f64; 7],
    (Vec<usize>, Vec<Option<f64>>),
    f64,
    RollHistogram,
    Vec<f64>,
    [RunningMoments; 3],
) {
    let (m, f) = (model(), filter());
    let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&m, &f).unwrap();
    let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, spec.dt_s).unwrap();
    let mut rng = PathRng::new(spec.seed, index as u64);
    let normal = Ziggurat::new();
    let mut trace = Vec::new();
    let mut moments = [RunningMoments::new(); 3];
    let y0 = match spec.filter_start {
        FilterStart::Stationary => StationarySampler::new(&f).unwrap().sample(&mut rng),
        FilterStart::AtRest => nalgebra::DVector::zeros(6),
    };
    let mut x = RollFilterSde::<8>::state(
        spec.initial_roll_rad,
        spec.initial_roll_rate_rad_s,
        y0.as_slice(),
    );
    let (mut powers, mut max, mut h) = ([0.0; 7], 0.0f64, RollHistogram::default());
    let mut entries = vec![0; spec.thresholds_rad.len()];
    let mut first = vec![None; spec.thresholds_rad.len()];
    let mut outside = vec![false; spec.thresholds_rad.len()];
    for i in 0..spec.steps() {
        x = stepper.step_with_normals(&sde, i as f64 * spec.dt_s, &x, &[normal.sample(&mut rng)]);
        if let Some(t) = spec.trace_every.filter(|_| index == 0)
            && (i + 1) % t == 0
        {
            trace.push(x[0]);
        }
        if i % spec.record_every == spec.record_every - 1 {
            let phi = x[0];
            for k in 0..3 {
                moments[k].push(x[k]);
            }
            h.add(phi);
            let mut v = 1.0;
            for p in &mut powers {
                *p += v;
                v *= phi;
            }
            max = max.max(phi.abs());
            for (j, c) in spec.thresholds_rad.iter().enumerate() {
                let o = phi.abs() > *c;
                if o && !outside[j] {
                    entries[j] += 1;
                    first[j].get_or_insert((i + 1) as f64 * spec.dt_s);
                }
                outside[j] = o;
            }
        }
    }
    (powers, (entries, first), max, h, trace, moments)
}

#[test]
fn lockstep_ensemble_equals_each_path_alone_for_any_thread_count_and_simd_level() {
    let spec = RollEnsemble {
        thresholds_rad: vec![3f64.to_radians(), 8f64.to_radians()],
        trace_every: Some(7),
        ..RollEnsemble::p2(11, 60.0, 5)
    };
    let (m, f) = (model(), filter());
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| spec.run(&m, &f, None).unwrap())
    };
    let one = run(1);
    assert_eq!(one, run(2));
    // Every SIMD level this CPU has gives the same bits (no fused multiply-adds anywhere).
    for level in SimdLevel::ALL.into_iter().filter(|l| l.arch().is_ok()) {
        let at = RollEnsemble {
            simd: level,
            ..spec.clone()
        };
        assert_eq!(one, at.run(&m, &f, None).unwrap(), "level {}", level.name());
    }
    let mut pooled = RollHistogram::default();
    for (i, path) in one.paths.iter().enumerate() {
        let (powers, entries, max, h, trace, moments) = reference_path(&spec, i);
        assert_eq!(path.moments, moments, "path {i}");
        assert_eq!(path.trace, trace, "path {i}");
        for k in 0..7 {
            assert_eq!(
                path.roll_powers[k].to_bits(),
                powers[k].to_bits(),
                "path {i}, power {k}"
            );
        }
        assert_eq!(
            (&path.entries, &path.first_entry_s),
            (&entries.0, &entries.1),
            "path {i}"
        );
        assert_eq!(path.max_abs_roll_rad.to_bits(), max.to_bits(), "path {i}");
        pooled.merge(&h);
    }
    assert_eq!(one.histogram, pooled);
    assert_eq!(one.paths.len(), 11);
    assert_eq!(one.paths[0].trace.len(), 60_000 / 7);
}

/// A path started with a roll rate and the filter at rest (what `pararoll simulate` runs),
/// observed at every step, is the same path stepped alone; a shard's paths are the full run's.
#[test]
fn a_start_from_rest_and_a_shard_are_the_paths_alone() {
    let spec = RollEnsemble {
        thresholds_rad: vec![4f64.to_radians()],
        initial_roll_rate_rad_s: 0.02,
        filter_start: FilterStart::AtRest,
        record_every: 1,
        ..RollEnsemble::p2(19, 30.0, 9)
    };
    let (m, f) = (model(), filter());
    let full = spec.run(&m, &f, None).unwrap();
    for (i, path) in full.paths.iter().enumerate() {
        let (powers, entries, max, _, _, moments) = reference_path(&spec, i);
        assert_eq!(path.moments, moments, "path {i}");
        assert_eq!(
            path.roll_powers.map(f64::to_bits),
            powers.map(f64::to_bits),
            "path {i}"
        );
        assert_eq!(
            (&path.entries, &path.first_entry_s),
            (&entries.0, &entries.1),
            "path {i}"
        );
        assert_eq!(path.max_abs_roll_rad.to_bits(), max.to_bits(), "path {i}");
    }
    let shard = spec.run_shard(2, 3, &m, &f, None).unwrap();
    let expected: Vec<_> = full.paths.iter().skip(2).step_by(3).cloned().collect();
    assert_eq!(shard.paths, expected);
    assert!(spec.run_shard(3, 3, &m, &f, None).is_err());
}

/// Keeping only the roll statistics changes none of them: the roll's moments, largest value,
/// threshold entries and trace are the full run's bit for bit, and the rest stays empty.
#[test]
fn roll_only_observation_keeps_the_roll_statistics_unchanged() {
    let full = RollEnsemble {
        thresholds_rad: vec![3f64.to_radians()],
        trace_every: Some(50),
        record_every: 1,
        ..RollEnsemble::p2(11, 20.0, 9)
    };
    let lean = RollEnsemble {
        observables: Observables::RollOnly,
        ..full.clone()
    };
    let (a, b) = (
        full.run(&model(), &filter(), None).unwrap(),
        lean.run(&model(), &filter(), None).unwrap(),
    );
    for (p, q) in a.paths.iter().zip(&b.paths) {
        assert_eq!(p.moments[0], q.moments[0]);
        assert_eq!(p.max_abs_roll_rad.to_bits(), q.max_abs_roll_rad.to_bits());
        assert_eq!(
            (&p.entries, &p.first_entry_s),
            (&q.entries, &q.first_entry_s)
        );
        assert_eq!(p.trace, q.trace);
        assert_eq!((q.moments[1].count(), q.moments[2].count()), (0, 0));
        assert_eq!(q.roll_powers, [0.0; 7]);
        assert!(p.moments[1].count() > 0 && p.roll_powers[0] > 0.0);
    }
    assert_eq!(b.histogram.total(), 0);
    assert!(a.histogram.total() > 0);
}
