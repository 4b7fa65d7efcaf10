//! The lockstep (SIMD) ensemble against the naive reference: each path stepped alone by
//! `SdeStepper` from its own generator (ziggurat normals drawn one at a time), observed the
//! same way. Bit-identical, for a group that is not full, for 1 and 2 threads, with a trace
//! whose spacing is not the observations'.

use pararoll_assess::{
    AssessError, FilterStart, Realisations, RollEnsemble, RollEnsembleParams, RollHistogram,
    RollSummaryObserver, RollTraceObserver, SimdLevel, StateMomentsObserver, ThresholdObserver,
};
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

/// One path alone, as the ensemble documents it.
struct Reference {
    powers: [f64; 7],
    entries: (Vec<usize>, Vec<Option<f64>>),
    max: f64,
    histogram: RollHistogram,
    trace: Vec<f64>,
    moments: [RunningMoments; 3],
    clusters: Vec<usize>,
    cluster_peaks: Vec<f64>,
    halves: [f64; 2],
}

/// One path alone: the filter stationary (or at rest), roll at the start angle plus the
/// random start, the burn-in unobserved, then Euler–Maruyama observed after every
/// `record_every` steps; entries declustered by the run length.
fn reference_path(spec: &RollEnsemble, index: usize) -> Reference {
    let (m, f) = (model(), filter());
    let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&m, &f).unwrap();
    let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, spec.dt_s).unwrap();
    let mut rng = PathRng::new(spec.seed, index as u64);
    let normal = Ziggurat::new();
    let y0 = match spec.filter_start {
        FilterStart::Stationary => StationarySampler::new(&f).unwrap().sample(&mut rng),
        FilterStart::AtRest => nalgebra::DVector::zeros(6),
    };
    let (mut phi0, mut rate0) = (spec.initial_roll_rad, spec.initial_roll_rate_rad_s);
    if spec.start_spread_rad > 0.0 {
        phi0 += spec.start_spread_rad * normal.sample(&mut rng);
        rate0 += m.omega0() * spec.start_spread_rad * normal.sample(&mut rng);
    }
    let mut x = RollFilterSde::<8>::state(phi0, rate0, y0.as_slice());
    let burn = spec.burn_in_steps();
    for i in 0..burn {
        x = stepper.step_with_normals(&sde, i as f64 * spec.dt_s, &x, &[normal.sample(&mut rng)]);
    }
    let n = spec.thresholds_rad.len();
    let gap = spec.decluster_gap_for(&m);
    let lowest = (0..n).min_by(|&a, &b| spec.thresholds_rad[a].total_cmp(&spec.thresholds_rad[b]));
    let mut r = Reference {
        powers: [0.0; 7],
        entries: (vec![0; n], vec![None; n]),
        max: 0.0,
        histogram: RollHistogram::default(),
        trace: Vec::new(),
        moments: [RunningMoments::new(); 3],
        clusters: vec![0; n],
        cluster_peaks: Vec::new(),
        halves: [0.0; 2],
    };
    let (mut outside, mut last) = (vec![false; n], vec![f64::NEG_INFINITY; n]);
    let (mut half_sums, mut half_counts) = ([0.0; 2], [0usize; 2]);
    for i in 0..spec.steps() {
        let t = (burn + i) as f64 * spec.dt_s;
        x = stepper.step_with_normals(&sde, t, &x, &[normal.sample(&mut rng)]);
        if let Some(every) = spec.trace_every.filter(|_| index == 0)
            && (i + 1) % every == 0
        {
            r.trace.push(x[0]);
        }
        if i % spec.record_every != spec.record_every - 1 {
            continue;
        }
        let (phi, t_s) = (x[0], (burn + i + 1) as f64 * spec.dt_s);
        let h = usize::from(i + 1 > spec.steps() / 2);
        half_sums[h] += phi * phi;
        half_counts[h] += 1;
        for k in 0..3 {
            r.moments[k].push(x[k]);
        }
        r.histogram.add(phi);
        let mut v = 1.0;
        for p in &mut r.powers {
            *p += v;
            v *= phi;
        }
        r.max = r.max.max(phi.abs());
        for (j, c) in spec.thresholds_rad.iter().enumerate() {
            let o = phi.abs() > *c;
            // Beyond c at the first observation: under way, not an entry.
            let first = i + 1 == spec.record_every;
            if o && !outside[j] && !first {
                r.entries.0[j] += 1;
                r.entries.1[j].get_or_insert(t_s);
                if t_s - last[j] > gap {
                    r.clusters[j] += 1;
                    if lowest == Some(j) {
                        r.cluster_peaks.push(0.0);
                    }
                }
            }
            if o {
                last[j] = t_s;
                if lowest == Some(j)
                    && let Some(p) = r.cluster_peaks.last_mut()
                {
                    *p = p.max(phi.abs());
                }
            }
            outside[j] = o;
        }
    }
    r.halves = std::array::from_fn(|h| half_sums[h] / half_counts[h].max(1) as f64);
    r
}

/// Every statistic of `path` against the path alone.
fn assert_is_the_path_alone(path: &pararoll_assess::RollPath, r: &Reference, i: usize) {
    assert_eq!(path.moments, r.moments, "path {i}");
    assert_eq!(
        path.roll_powers.map(f64::to_bits),
        r.powers.map(f64::to_bits),
        "path {i}"
    );
    assert_eq!(
        (&path.entries, &path.first_entry_s),
        (&r.entries.0, &r.entries.1),
        "path {i}"
    );
    assert_eq!(path.max_abs_roll_rad.to_bits(), r.max.to_bits(), "path {i}");
    assert_eq!(path.clusters, r.clusters, "path {i}");
    assert_eq!(path.cluster_peaks_rad, r.cluster_peaks, "path {i}");
    assert_eq!(
        path.roll_sq_halves.map(f64::to_bits),
        r.halves.map(f64::to_bits),
        "path {i}"
    );
}

#[test]
fn lockstep_ensemble_equals_each_path_alone_for_any_thread_count_and_simd_level() {
    let spec = RollEnsembleParams {
        thresholds_rad: vec![3f64.to_radians(), 8f64.to_radians()],
        trace_every: Some(7),
        ..RollEnsembleParams::p2(11, 60.0, 5)
    }
    .check()
    .unwrap();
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
        let at = RollEnsembleParams {
            simd: level,
            ..spec.params().clone()
        }
        .check()
        .unwrap();
        assert_eq!(one, at.run(&m, &f, None).unwrap(), "level {}", level.name());
    }
    let mut pooled = RollHistogram::default();
    for (i, path) in one.paths.iter().enumerate() {
        let r = reference_path(&spec, i);
        assert_is_the_path_alone(path, &r, i);
        assert_eq!(path.trace, r.trace, "path {i}");
        pooled.merge(&r.histogram);
    }
    assert_eq!(one.histogram, pooled);
    assert_eq!(one.paths.len(), 11);
    assert_eq!(one.paths[0].trace.len(), 60_000 / 7);
}

/// A path started with a roll rate and the filter at rest (what `pararoll simulate` runs),
/// observed at every step, is the same path stepped alone; a shard's paths are the full run's.
#[test]
fn a_start_from_rest_and_a_shard_are_the_paths_alone() {
    let spec = RollEnsembleParams {
        thresholds_rad: vec![4f64.to_radians()],
        initial_roll_rate_rad_s: 0.02,
        filter_start: FilterStart::AtRest,
        record_every: 1,
        ..RollEnsembleParams::p2(19, 30.0, 9)
    }
    .check()
    .unwrap();
    let (m, f) = (model(), filter());
    let full = spec.run(&m, &f, None).unwrap();
    for (i, path) in full.paths.iter().enumerate() {
        assert_is_the_path_alone(path, &reference_path(&spec, i), i);
    }
    let shard = spec.run_shard(2, 3, &m, &f, None).unwrap();
    let expected: Vec<_> = full.paths.iter().skip(2).step_by(3).cloned().collect();
    assert_eq!(shard.paths, expected);
    assert!(spec.run_shard(3, 3, &m, &f, None).is_err());
}

/// The stationary protocol's pieces: a random start drawn after the filter's, a burn-in
/// before the first observation, entries declustered into clusters with their peaks, and
/// the two halves' mean squares, are each path alone, for any SIMD level and thread count;
/// and a range of realisations is the full run's.
#[test]
fn a_random_start_a_burn_in_and_the_clusters_are_the_paths_alone() {
    let spec = RollEnsembleParams {
        thresholds_rad: vec![6f64.to_radians(), 2f64.to_radians()],
        start_spread_rad: 0.5f64.to_radians(),
        burn_in_s: 37.3,
        decluster_gap_s: Some(9.0),
        ..RollEnsembleParams::p2(13, 200.0, 21)
    }
    .check()
    .unwrap();
    let (m, f) = (model(), filter());
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| spec.run(&m, &f, None).unwrap());
    assert_eq!(one, spec.run(&m, &f, None).unwrap());
    for level in SimdLevel::ALL.into_iter().filter(|l| l.arch().is_ok()) {
        let at = RollEnsembleParams {
            simd: level,
            ..spec.params().clone()
        }
        .check()
        .unwrap();
        assert_eq!(one, at.run(&m, &f, None).unwrap(), "level {}", level.name());
    }
    for (i, path) in one.paths.iter().enumerate() {
        assert_is_the_path_alone(path, &reference_path(&spec, i), i);
        assert!(path.clusters.iter().zip(&path.entries).all(|(c, e)| c <= e));
        assert!(path.first_entry_s.iter().flatten().all(|t| *t > 37.3));
    }
    // Some path has a burst: several entries in one cluster at 2°.
    assert!(
        one.paths.iter().any(|p| p.entries[1] > p.clusters[1]),
        "no bursts"
    );
    let mut parts = spec.run_range(0..5, &m, &f, None).unwrap();
    parts.extend(spec.run_range(5..13, &m, &f, None).unwrap());
    assert_eq!(parts, one);
    assert!(spec.run_range(5..14, &m, &f, None).is_err());
}

/// Observers are plug-ins: a run with only the roll's summary and the thresholds keeps the
/// standard run's values of those bit for bit (each observer sees its own path only), and a
/// tuple's results come in index order for a shard as for the whole ensemble.
#[test]
fn a_subset_of_observers_keeps_the_standard_runs_values() {
    let spec = RollEnsembleParams {
        thresholds_rad: vec![3f64.to_radians()],
        trace_every: Some(50),
        record_every: 1,
        ..RollEnsembleParams::p2(11, 20.0, 9)
    }
    .check()
    .unwrap();
    let (m, f) = (model(), filter());
    let full = spec.run(&m, &f, None).unwrap();
    let lean = (RollSummaryObserver, ThresholdObserver::new(&spec, &m));
    let all = spec
        .run_with(&Realisations::All, &lean, &m, &f, None)
        .unwrap();
    assert_eq!(all.len(), 11);
    for (p, (summary, thresholds)) in full.paths.iter().zip(&all) {
        assert_eq!(p.moments[0], summary.moments);
        assert_eq!(
            p.max_abs_roll_rad.to_bits(),
            summary.max_abs_roll_rad.to_bits()
        );
        assert_eq!(p.roll_sq_halves, summary.roll_sq_halves);
        assert_eq!(
            (&p.entries, &p.first_entry_s, &p.clusters),
            (
                &thresholds.entries,
                &thresholds.first_entry_s,
                &thresholds.clusters
            )
        );
    }
    let shard = Realisations::Shard {
        shard: 1,
        shards: 3,
    };
    let part = spec.run_with(&shard, &lean, &m, &f, None).unwrap();
    let expected: Vec<_> = all.iter().skip(1).step_by(3).cloned().collect();
    assert_eq!(part, expected);
    // Realisation 0's trace, from the trace observer alone.
    let trace = spec
        .run_with(&Realisations::Range(0..2), &RollTraceObserver, &m, &f, None)
        .unwrap();
    assert_eq!(trace[0], full.paths[0].trace);
    assert!(!trace[0].is_empty() && trace[1].is_empty());
}

/// The moments of any states, here the filter's last, against the same moments computed from
/// the ensemble's standard result where they overlap (X2, X3).
#[test]
fn state_moments_observe_the_states_they_name() {
    let spec = RollEnsembleParams::p2(9, 10.0, 4).check().unwrap();
    let (m, f) = (model(), filter());
    let full = spec.run(&m, &f, None).unwrap();
    let observer = StateMomentsObserver::new([2, 1, 7]).unwrap();
    let got = spec
        .run_with(&Realisations::All, &observer, &m, &f, None)
        .unwrap();
    for (p, [y, rate, last]) in full.paths.iter().zip(&got) {
        assert_eq!((p.moments[1], p.moments[2]), (*rate, *y));
        assert!(last.count() == y.count() && last.variance() > 0.0);
    }
    assert!(StateMomentsObserver::new([8]).is_err());
}

/// A ship that capsizes: the run fails naming the lowest realisation that left |φ| ≤ π and the
/// observation at which it did, the same at every SIMD level and in a shard, and the same as
/// each path stepped alone by the library's one-path runner with the same stream and normals.
#[test]
fn a_blown_up_path_is_named_as_the_path_alone_finds_it() {
    use pararoll_integrate::{BlowUp, SdePath, TimeGrid, run_path};
    let m = model();
    let base = filter();
    let steep = LinearFilter::new(base.alpha().to_vec(), 40.0 * base.k()).unwrap();
    let spec = RollEnsembleParams {
        filter_start: FilterStart::AtRest,
        ..RollEnsembleParams::p2(12, 300.0, 3)
    }
    .check()
    .unwrap();
    // The first realisation that blows up alone, and when (the observation after).
    let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&m, &steep).unwrap();
    let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, spec.dt_s).unwrap();
    let grid = TimeGrid::new(spec.duration_s, spec.dt_s, spec.record_every).unwrap();
    let x0 = RollFilterSde::<8>::state(spec.initial_roll_rad, 0.0, &[]);
    let alone: Vec<Option<f64>> = (0..spec.realisations)
        .map(|i| {
            let mut path = SdePath::new(&sde, stepper, spec.seed, i as u64);
            let mut guard = BlowUp::beyond(0, std::f64::consts::PI);
            run_path(&mut path, x0, &grid, &mut guard);
            guard.at_s()
        })
        .collect();
    let first = alone
        .iter()
        .position(Option::is_some)
        .expect("the steep sea capsizes a path");
    let expected = (first, alone[first].unwrap());
    for simd in [SimdLevel::Scalar, SimdLevel::Best] {
        let at = RollEnsembleParams {
            simd,
            ..spec.params().clone()
        }
        .check()
        .unwrap();
        match at.run(&m, &steep, None) {
            Err(AssessError::BlownUp { realisation, t_s }) => {
                assert_eq!(
                    (realisation, t_s.to_bits()),
                    (expected.0, expected.1.to_bits())
                );
            }
            other => panic!("expected a blow-up, got {other:?}"),
        }
    }
    // A shard holding a later blown path names that one.
    if let Some(later) = (first + 1..spec.realisations).find(|&i| alone[i].is_some()) {
        let shards = later - first;
        let shard = first % shards;
        let got = spec.run_shard(shard, shards, &m, &steep, None);
        assert!(
            matches!(got, Err(AssessError::BlownUp { realisation, .. }) if realisation == first)
        );
    }
}

/// An observer that returns one result per SIMD lane instead of per path is refused, not
/// given to the wrong realisations.
#[test]
fn an_observer_with_the_wrong_number_of_results_is_an_error() {
    use pararoll_assess::pulp::Simd;
    use pararoll_assess::{LaneObservation, LaneObserver};
    struct PerLane;
    impl LaneObserver for PerLane {
        type Group<S: Simd> = ();
        type Path = ();
        fn start<S: Simd>(&self, _: S, _: &[usize]) {}
        fn observe<S: Simd, const W: usize>(
            &self,
            _: S,
            _: &mut (),
            _: &LaneObservation<'_, S, W>,
        ) {
        }
        fn finish<S: Simd>(&self, _: (), _: usize) -> Vec<()> {
            vec![(); S::F64_LANES + 1]
        }
    }
    let spec = RollEnsembleParams::p2(3, 1.0, 1).check().unwrap();
    let got = spec.run_with(&Realisations::All, &PerLane, &model(), &filter(), None);
    assert!(matches!(got, Err(AssessError::Config(m)) if m.contains("one per live path")));
}
