//! The Monte Carlo of the roll + filter system (p2 eq 20): an ensemble of 8-state Itô paths by
//! Euler–Maruyama, each observed at a fixed spacing for its moments, its roll histogram, its
//! entries into |φ| > c and its largest roll, and folded in index order in streaming memory.

use std::f64::consts::PI;

use pararoll_filter::{LinearFilter, StationarySampler};
use pararoll_integrate::{Ensemble, RunningMoments, SdeScheme, SdeStepper};
use pararoll_ship::{RollFilterSde, RollModel};

use crate::AssessError;
use crate::roll_histogram::RollHistogram;

/// Most path-steps (realisations × steps) one ensemble may ask for: about an hour of one core.
pub const MAX_PATH_STEPS: f64 = 2e11;
/// Most realisations one ensemble may ask for (each keeps a summary of a few hundred bytes).
pub const MAX_REALISATIONS: usize = 1_000_000;
/// Realisations run in parallel before they are folded into the totals.
const BLOCK: usize = 256;

/// An ensemble of roll + filter paths: the filter starts from its stationary distribution,
/// roll at `initial_roll_rad` with zero rate (p2 §4.2); the state is observed every
/// `record_every` steps (at t = k · record_every · dt_s, k ≥ 1).
#[derive(Debug, Clone, PartialEq)]
pub struct RollEnsemble {
    /// Number of realisations; realisation i uses the generator of (seed, i).
    pub realisations: usize,
    /// Master seed.
    pub seed: u64,
    /// Length of each path, s.
    pub duration_s: f64,
    /// Euler–Maruyama step, s.
    pub dt_s: f64,
    /// Steps between observations.
    pub record_every: usize,
    /// Initial roll, rad.
    pub initial_roll_rad: f64,
    /// Roll thresholds c, rad: entries of |φ| into (c, ∞) are counted at the observations.
    pub thresholds_rad: Vec<f64>,
    /// Spacing of the roll trace kept from realisation 0, in steps; `None` keeps none.
    pub trace_every: Option<usize>,
}

impl RollEnsemble {
    /// p2's set-up: dt = 0.001 s, observed every 20 steps (0.02 s), roll starting at 5°.
    pub fn p2(realisations: usize, duration_s: f64, seed: u64) -> Self {
        Self {
            realisations,
            seed,
            duration_s,
            dt_s: 0.001,
            record_every: 20,
            initial_roll_rad: 5f64.to_radians(),
            thresholds_rad: Vec::new(),
            trace_every: None,
        }
    }
}

/// What one path leaves behind.
#[derive(Debug, Clone, PartialEq)]
pub struct RollPath {
    /// Running moments of the observed X1 (roll, rad), X2 (roll rate, rad/s) and X3 (the
    /// filter's first state, the effective elevation, m).
    pub moments: [RunningMoments; 3],
    /// Σ X1ᵏ over the observations, k = 0…6 (k = 0 counts them).
    pub roll_powers: [f64; 7],
    /// Entries into |φ| > c, one count per threshold.
    pub entries: Vec<usize>,
    /// Largest observed |φ|, rad.
    pub max_abs_roll_rad: f64,
    /// The roll trace of realisation 0, rad (empty otherwise).
    pub trace: Vec<f64>,
}

/// The ensemble's paths in index order and the pooled histogram of roll.
#[derive(Debug, Clone, PartialEq)]
pub struct RollEnsembleResult {
    /// One summary per realisation.
    pub paths: Vec<RollPath>,
    /// Histogram of the observed roll over all paths.
    pub histogram: RollHistogram,
}

impl RollEnsembleResult {
    /// E\[X1ᵏ\], k = 1…6, over all observations of all paths (rad^k).
    pub fn raw_roll_moments(&self) -> [f64; 6] {
        let count: f64 = self.paths.iter().map(|p| p.roll_powers[0]).sum();
        std::array::from_fn(|k| {
            self.paths.iter().map(|p| p.roll_powers[k + 1]).sum::<f64>() / count
        })
    }

    /// Entries into |φ| > c over all paths, for threshold `j`.
    pub fn entries(&self, j: usize) -> usize {
        self.paths
            .iter()
            .map(|p| p.entries.get(j).copied().unwrap_or(0))
            .sum()
    }
}

fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    allowed: &'static str,
) -> Result<(), AssessError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(AssessError::OutOfRange {
            name,
            value,
            allowed,
        })
    }
}

impl RollEnsemble {
    /// Steps per path.
    pub fn steps(&self) -> usize {
        (self.duration_s / self.dt_s) as usize
    }

    /// Checks the set-up and its size against [`MAX_PATH_STEPS`] and [`MAX_REALISATIONS`]
    /// before any work.
    ///
    /// # Errors
    /// [`AssessError::OutOfRange`] naming the field; [`AssessError::TooMuchWork`].
    pub fn validate(&self) -> Result<(), AssessError> {
        check("dt_s", self.dt_s, self.dt_s > 0.0, "(0, inf) s")?;
        check(
            "duration_s",
            self.duration_s,
            self.duration_s >= self.dt_s * self.record_every.max(1) as f64,
            "at least one observation (record_every × dt_s) s",
        )?;
        check(
            "initial_roll_rad",
            self.initial_roll_rad,
            self.initial_roll_rad.abs() < PI,
            "(-π, π) rad",
        )?;
        if self.record_every == 0 {
            return Err(AssessError::OutOfRange {
                name: "record_every",
                value: 0.0,
                allowed: "1 or more steps",
            });
        }
        for c in &self.thresholds_rad {
            check("thresholds_rad", *c, *c > 0.0 && *c < PI, "(0, π) rad")?;
        }
        if self.realisations == 0 || self.realisations > MAX_REALISATIONS {
            return Err(AssessError::TooMuchWork {
                what: "realisations",
                requested: self.realisations as f64,
                limit: MAX_REALISATIONS as f64,
                hint: "at least 1; run larger ensembles as shards",
            });
        }
        let path_steps = self.realisations as f64 * (self.duration_s / self.dt_s);
        if !(path_steps <= MAX_PATH_STEPS) {
            return Err(AssessError::TooMuchWork {
                what: "path-steps (realisations × duration_s / dt_s)",
                requested: path_steps,
                limit: MAX_PATH_STEPS,
                hint: "fewer or shorter realisations, or shards",
            });
        }
        Ok(())
    }

    /// Runs the ensemble of `model` driven by `filter` (the 8-state system of p2 eq 20).
    /// Bit-identical for any thread count. `progress(done, total)` after each realisation.
    ///
    /// # Errors
    /// As [`RollEnsemble::validate`]; [`AssessError::Ship`] or [`AssessError::Filter`] for a
    /// filter that is not 6th order or not stable; [`AssessError::BlownUp`] when a path
    /// leaves |φ| ≤ π (or turns non-finite) at an observation.
    pub fn run(
        &self,
        model: &RollModel,
        filter: &LinearFilter,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<RollEnsembleResult, AssessError> {
        self.validate()?;
        let sde: RollFilterSde<'_, 8> = RollFilterSde::new(model, filter)?;
        let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, self.dt_s)?;
        let stationary = StationarySampler::new(filter)?;
        let steps = self.steps();
        let every = self.record_every;
        let path = |index: usize, rng: &mut _| -> (RollPath, RollHistogram, Option<f64>) {
            let y0 = stationary.sample(rng);
            let mut x = RollFilterSde::<8>::state(self.initial_roll_rad, 0.0, y0.as_slice());
            let mut out = RollPath {
                moments: [RunningMoments::new(); 3],
                roll_powers: [0.0; 7],
                entries: vec![0; self.thresholds_rad.len()],
                max_abs_roll_rad: 0.0,
                trace: Vec::new(),
            };
            let mut histogram = RollHistogram::default();
            let mut outside = vec![false; self.thresholds_rad.len()];
            let trace_every = self.trace_every.filter(|_| index == 0);
            for i in 0..steps {
                x = stepper.step(&sde, i as f64 * self.dt_s, &x, rng);
                if i % every == every - 1 {
                    let phi = x[0];
                    if !(phi.abs() <= PI) {
                        return (out, histogram, Some((i + 1) as f64 * self.dt_s));
                    }
                    out.moments[0].push(phi);
                    out.moments[1].push(x[1]);
                    out.moments[2].push(x[2]);
                    histogram.add(phi);
                    let mut v = 1.0;
                    for p in &mut out.roll_powers {
                        *p += v;
                        v *= phi;
                    }
                    out.max_abs_roll_rad = out.max_abs_roll_rad.max(phi.abs());
                    for (j, c) in self.thresholds_rad.iter().enumerate() {
                        let o = phi.abs() > *c;
                        if o && !outside[j] {
                            out.entries[j] += 1;
                        }
                        outside[j] = o;
                    }
                }
                if let Some(t) = trace_every
                    && i % t == t - 1
                {
                    out.trace.push(x[0]);
                }
            }
            (out, histogram, None)
        };
        let mut blown: Option<(usize, f64)> = None;
        let folded = Ensemble {
            realisations: self.realisations,
            seed: self.seed,
        }
        .run_folded(
            BLOCK,
            RollEnsembleResult {
                paths: Vec::with_capacity(self.realisations),
                histogram: RollHistogram::default(),
            },
            path,
            |acc, index, (p, h, failed)| {
                if let Some(t_s) = failed {
                    blown.get_or_insert((index, t_s));
                }
                acc.histogram.merge(&h);
                acc.paths.push(p);
            },
            progress,
        );
        match blown {
            Some((realisation, t_s)) => Err(AssessError::BlownUp { realisation, t_s }),
            None => Ok(folded),
        }
    }
}
