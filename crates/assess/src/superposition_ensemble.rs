//! The roll model of p2 eq 18 driven by a synthesised effective wave instead of the filter:
//! p2 §4.2's superposition Monte Carlo. Each realisation draws its own record, a sum of cosines
//! of the spectrum's equal-energy components with random phases (p1 eq 1.23) summed by FFT,
//! and steps (φ, φ̇) by RK4 through it, [`LANES`] paths at a time in SIMD lanes, observed by
//! the same plug-ins as the filter-driven ensemble ([`LaneObserver`]), so that both columns of
//! p2 Tables 4–6 come out as a [`RollEnsembleResult`] and are summarised by the same code.

use pararoll_integrate::{Ensemble, realisation_rng};
use pararoll_ship::RollModel;
use pararoll_spectra::{Discretisation, Spectrum};
use pararoll_synth::{AmplitudeRule, FftGrid, Superposition};
use rand_distr::{Distribution, StandardNormal};

use crate::lane_observer::{LaneObserver, LaneWatch, to_lanes, to_vector};
use crate::roll_ensemble::{LANES, RollEnsemble};
use crate::roll_ensemble_result::RollEnsembleResult;
use crate::{AssessError, ROLL_FILTER_STATES};

/// Realisations run in parallel before they are folded into the result.
const BLOCK: usize = 64;

/// The most samples of one path's record (at half the time step, burn-in included): 2²³, about
/// 23 h of path at p2's dt = 0.02 s. Each worker thread holds one record and the interleaved
/// records of a SIMD sub-group: at the limit 0.4 GB under AVX2, 0.6 GB under AVX-512, plus
/// the FFT's buffers.
pub const MAX_SUPERPOSITION_SAMPLES: usize = 1 << 23;

/// The excitation of a superposition run: the components of a spectrum of the effective wave
/// (or of any elevation the roll model takes as y, m), each realisation with its own phases.
#[derive(Debug, Clone)]
pub struct SuperpositionWave {
    bins: Discretisation,
}

impl SuperpositionWave {
    /// `components` components of `spectrum` at its equal-energy frequencies, each with
    /// the amplitude of its share of the variance (p2 §4.2 uses 1000).
    ///
    /// # Errors
    /// [`AssessError::Spectrum`] for a component count out of the discretisation's range or a
    /// spectrum without energy.
    pub fn equal_energy<S: Spectrum + ?Sized>(
        spectrum: &S,
        components: usize,
    ) -> Result<Self, AssessError> {
        Ok(Self {
            bins: Discretisation::equal_energy(spectrum, components)?,
        })
    }

    /// The number of components.
    pub fn components(&self) -> usize {
        self.bins.omega_rad_s().len()
    }

    /// Variance of the record, m² (the sum of the components' variances).
    pub fn variance_m2(&self) -> f64 {
        self.bins.bin_variance_m2().iter().sum()
    }
}

impl RollEnsemble {
    /// Runs the ensemble of `model` driven by `wave` instead of a filter: realisation i draws
    /// its phases from its own stream (the ensemble's seed and i, `realisation_rng`), sums its
    /// record by one inverse FFT at half the time step (each component's frequency snapped to
    /// the FFT grid, which makes the sum exact; the half step puts RK4's stages on samples),
    /// and steps (φ, φ̇) by RK4 at `dt_s` from the ensemble's start (its spread drawn after the
    /// phases), observed by the standard observers ([`RollEnsemble::observers`]) after the
    /// burn-in, every `record_every` steps. X3 of an observation is the record's elevation, m;
    /// X4…X8 are 0 (a record has no filter states), and `filter_start` does not apply.
    /// [`LANES`] paths step in lockstep, in SIMD lanes of the ensemble's `simd` level, each
    /// lane doing the operations of the path alone (RK4 by `pararoll_integrate::rk4_step`'s
    /// formula, the acceleration of [`RollModel::acceleration_simd`]), so the result is
    /// bit-identical for any thread count and dispatch level on one machine.
    /// `progress(done, total)` after each group of paths.
    ///
    /// # Errors
    /// [`AssessError::Config`] naming `dt_s` for a step over a twentieth of the roll period
    /// ([`RollEnsemble::check_step_for`]); [`AssessError::TooMuchWork`] for a path whose record would pass
    /// [`MAX_SUPERPOSITION_SAMPLES`] (checked before any allocation);
    /// [`AssessError::Integrate`] for a `simd` level the CPU lacks; [`AssessError::BlownUp`]
    /// when a path leaves |φ| ≤ π (or turns non-finite) at an observation, naming the lowest
    /// such realisation.
    pub fn run_superposition(
        &self,
        model: &RollModel,
        wave: &SuperpositionWave,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<RollEnsembleResult, AssessError> {
        self.check_step_for(model)?;
        let (burn_in, steps) = (self.burn_in_steps(), self.steps());
        check_record_samples(2.0 * (burn_in + steps) as f64 + 1.0)?;
        let arch = self.simd.arch()?;
        let observers = self.observers(model);
        let record_dt_s = 0.5 * self.dt_s;
        // One sample past the last stage, so that the grid's period covers it.
        let span_s = (burn_in + steps) as f64 * self.dt_s + record_dt_s;
        let grid = FftGrid::for_record(span_s, record_dt_s)?;
        let records = Records {
            bins: &wave.bins,
            grid: &grid,
            samples: (2 * (burn_in + steps) + 1).min(grid.samples()),
            ensemble: self,
            omega0: model.omega0(),
        };
        let total = self.realisations;
        let group = |g: usize, _: &mut _| -> Result<Vec<(_, Option<f64>)>, AssessError> {
            let first = g * LANES;
            let realisations: Vec<usize> = (first..total.min(first + LANES)).collect();
            arch.dispatch(DrivenLanes {
                model,
                observer: &observers,
                records: &records,
                realisations: &realisations,
                burn_in,
                steps,
                every: self.record_every,
                trace_every: self.trace_every.filter(|_| first == 0),
                dt_s: self.dt_s,
            })
        };
        let tell = |groups_done: usize, _: usize| {
            if let Some(p) = progress {
                p((groups_done * LANES).min(total), total);
            }
        };
        let mut failed: Option<AssessError> = None;
        let result = Ensemble {
            realisations: total.div_ceil(LANES),
            seed: self.seed,
        }
        .run_folded(
            BLOCK / LANES,
            RollEnsembleResult::empty(),
            group,
            |acc, g, paths| match paths {
                Ok(paths) => {
                    for (l, (p, left)) in paths.into_iter().enumerate() {
                        match left {
                            Some(t_s) => {
                                let realisation = g * LANES + l;
                                failed.get_or_insert(AssessError::BlownUp { realisation, t_s });
                            }
                            None if failed.is_none() => acc.push(p),
                            None => {}
                        }
                    }
                }
                Err(e) => {
                    failed.get_or_insert(e);
                }
            },
            Some(&tell),
        );
        match failed {
            Some(e) => Err(e),
            None => Ok(result),
        }
    }

    /// A superposition path's start (φ, φ̇): the ensemble's, with its random spread drawn from
    /// the path's stream after the record's phases.
    fn superposition_start<R: rand::Rng + ?Sized>(&self, rng: &mut R, omega0: f64) -> [f64; 2] {
        let (roll, rate, spread) = (
            self.initial_roll_rad,
            self.initial_roll_rate_rad_s,
            self.start_spread_rad,
        );
        if spread > 0.0 {
            let z1: f64 = StandardNormal.sample(rng);
            let z2: f64 = StandardNormal.sample(rng);
            [roll + spread * z1, rate + omega0 * spread * z2]
        } else {
            [roll, rate]
        }
    }
}

/// A record of `samples` samples per path against [`MAX_SUPERPOSITION_SAMPLES`].
fn check_record_samples(samples: f64) -> Result<(), AssessError> {
    if samples > MAX_SUPERPOSITION_SAMPLES as f64 {
        return Err(AssessError::TooMuchWork {
            what: "record samples per path (2 (burn_in_s + duration_s) / dt_s + 1)",
            requested: samples,
            limit: MAX_SUPERPOSITION_SAMPLES as f64,
            hint: "shorter paths and more realisations",
        });
    }
    Ok(())
}

/// Each path's result of a group and the time it left |φ| ≤ π, if it did.
type GroupResults<O> = Result<Vec<(<O as LaneObserver>::Path, Option<f64>)>, AssessError>;

/// How each path's record and start are made: its phases and then its start spread from its
/// own stream, its record by one inverse FFT on `grid`.
struct Records<'a> {
    bins: &'a Discretisation,
    grid: &'a FftGrid,
    /// Samples of each record, at t = 0, dt/2, dt, …
    samples: usize,
    ensemble: &'a RollEnsemble,
    omega0: f64,
}

impl Records<'_> {
    /// The records of the paths `realisations` (at most W) interleaved (sample j of lane l at
    /// j·W + l, so that one sample of every lane is one vector), lanes past them repeating
    /// them, and each lane's start (φ, φ̇). One record is held apart at a time. Kept out of
    /// the SIMD stepping function (four alternated `cargo xtask bench` runs: 13.4–15.2 ms per
    /// path, against 13.2–14.1 when every record of a group was made before the dispatch).
    #[inline(never)]
    fn interleaved<const W: usize>(
        &self,
        realisations: &[usize],
    ) -> Result<(Vec<f64>, [[f64; 2]; W]), AssessError> {
        let (n, live) = (self.samples, realisations.len());
        let mut out = vec![0.0; n * W];
        let mut starts = [[0.0; 2]; W];
        for (l, &i) in realisations.iter().enumerate() {
            let mut rng = realisation_rng(self.ensemble.seed, i as u64);
            let phases = Superposition::new(self.bins, AmplitudeRule::Fixed, &mut rng);
            let record = phases.snapped_to(self.grid).sample_fft(0.0, self.grid, n)?;
            for (j, y) in record.iter().enumerate() {
                out[j * W + l] = *y;
            }
            starts[l] = self.ensemble.superposition_start(&mut rng, self.omega0);
        }
        for l in live..W {
            starts[l] = starts[l % live];
            for j in 0..n {
                out[j * W + l] = out[j * W + l % live];
            }
        }
        Ok((out, starts))
    }
}

/// A group of up to [`LANES`] superposition paths stepped to the end and observed, written as
/// a [`pulp::WithSimd`] whose body is inlined into each dispatch level's `#[target_feature]`
/// function; the paths go in sub-groups of the level's f64 vector width.
struct DrivenLanes<'a, O> {
    model: &'a RollModel,
    observer: &'a O,
    records: &'a Records<'a>,
    /// The group's realisations, ascending.
    realisations: &'a [usize],
    burn_in: usize,
    steps: usize,
    every: usize,
    /// Steps between trace points of realisation 0 (`None`: none, or not this group).
    trace_every: Option<usize>,
    dt_s: f64,
}

impl<O: LaneObserver> pulp::WithSimd for DrivenLanes<'_, O> {
    type Output = GroupResults<O>;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) -> Self::Output {
        match S::F64_LANES {
            8 => self.run::<S, 8>(simd),
            4 => self.run::<S, 4>(simd),
            2 => self.run::<S, 2>(simd),
            1 => self.run::<S, 1>(simd),
            _ => self.run::<pulp::Scalar, 1>(pulp::Scalar),
        }
    }
}

impl<O: LaneObserver> DrivenLanes<'_, O> {
    /// One RK4 step of the W lanes (φ, φ̇) with the record's samples `y(j)` at the stage
    /// times (2n, 2n + 1 and 2n + 2 for the step from n·dt): `rk4_step`'s operations in its
    /// order, lane by lane.
    #[inline(always)]
    fn rk4<S: pulp::Simd>(
        &self,
        simd: S,
        (phi, rate): (S::f64s, S::f64s),
        n: usize,
        y: impl Fn(usize) -> S::f64s,
    ) -> (S::f64s, S::f64s) {
        let (add, mul, k) = (
            |a, b| simd.add_f64s(a, b),
            |a, b| simd.mul_f64s(a, b),
            |v: f64| simd.splat_f64s(v),
        );
        let (half_h, h, sixth, two) =
            (k(0.5 * self.dt_s), k(self.dt_s), k(self.dt_s / 6.0), k(2.0));
        let acc = |p, r, j| self.model.acceleration_simd(simd, p, r, y(j));
        let k1 = (rate, acc(phi, rate, 2 * n));
        let a = (add(phi, mul(half_h, k1.0)), add(rate, mul(half_h, k1.1)));
        let k2 = (a.1, acc(a.0, a.1, 2 * n + 1));
        let b = (add(phi, mul(half_h, k2.0)), add(rate, mul(half_h, k2.1)));
        let k3 = (b.1, acc(b.0, b.1, 2 * n + 1));
        let c = (add(phi, mul(h, k3.0)), add(rate, mul(h, k3.1)));
        let k4 = (c.1, acc(c.0, c.1, 2 * n + 2));
        let combine = |x, k1, k2, k3, k4| {
            add(
                x,
                mul(sixth, add(add(add(k1, mul(two, k2)), mul(two, k3)), k4)),
            )
        };
        (
            combine(phi, k1.0, k2.0, k3.0, k4.0),
            combine(rate, k1.1, k2.1, k3.1, k4.1),
        )
    }

    /// The group in sub-groups of W paths, W the f64 lanes of `S` (the caller's match makes
    /// them equal). The burn-in is stepped unobserved; the observations go through a
    /// [`LaneWatch`], which catches a path outside |φ| ≤ π, after which the sub-group is only
    /// stepped, to find when its other paths leave.
    #[inline(always)]
    fn run<S: pulp::Simd, const W: usize>(self, simd: S) -> GroupResults<O> {
        let mut results = Vec::with_capacity(self.realisations.len());
        for sub in (0..self.realisations.len()).step_by(W) {
            let live = (self.realisations.len() - sub).min(W);
            let (record, starts) = self
                .records
                .interleaved::<W>(&self.realisations[sub..sub + live])?;
            let last = record.len() / W - 1;
            let y = |j: usize| -> S::f64s {
                let j = j.min(last);
                to_vector::<S, W>(std::array::from_fn(|l| record[j * W + l]))
            };
            let start = |k: usize| to_vector::<S, W>(std::array::from_fn(|l| starts[l][k]));
            let mut x = (start(0), start(1));
            let mut group = self
                .observer
                .start(simd, &self.realisations[sub..sub + live]);
            let trace = self.trace_every.filter(|_| sub == 0);
            let mut watch = LaneWatch::<W>::new(live);
            let zero = simd.splat_f64s(0.0);
            for n in 0..self.burn_in + self.steps {
                x = self.rk4(simd, x, n, y);
                let Some(done) = (n + 1).checked_sub(self.burn_in).filter(|&d| d > 0) else {
                    continue;
                };
                if done % self.every == 0 {
                    let mut state = [zero; ROLL_FILTER_STATES];
                    (state[0], state[1], state[2]) = (x.0, x.1, y(2 * (n + 1)));
                    let t_s = (n + 1) as f64 * self.dt_s;
                    let second_half = done > self.steps / 2;
                    watch.observe(simd, self.observer, &mut group, &state, t_s, second_half);
                }
                if watch.intact && trace.is_some_and(|t| done % t == 0) {
                    self.observer.trace(&mut group, to_lanes::<S, W>(x.0)[0]);
                }
            }
            let paths = self.observer.finish(group, live);
            results.extend(paths.into_iter().zip(watch.left_at_s));
        }
        Ok(results)
    }
}
