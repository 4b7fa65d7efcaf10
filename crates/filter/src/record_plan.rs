//! A record of a filter's output x_1 (p2 eq 8) at a fixed interval over a duration, by the
//! exact discretisation or by Euler–Maruyama: the plan `pararoll filter simulate` runs,
//! checked once, where its values enter.

use pararoll_numeric::positive;
use rand::Rng;

use crate::simulation::MAX_STEPS;
use crate::{FilterError, LinearFilter, MAX_SAMPLES, Recording, Start};

/// How a record's steps are taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SimulationScheme {
    /// The exact discretisation at the record's interval
    /// ([`LinearFilter::exact_discretisation`]; unbiased for any interval).
    Exact,
    /// Euler–Maruyama ([`LinearFilter::simulate_euler_maruyama`]) at `em_step_s` (s), keeping
    /// every record interval, which must be a whole multiple of it (p2: 0.001 s).
    EulerMaruyama {
        /// The Euler–Maruyama step, s.
        em_step_s: f64,
    },
}

/// The stepping a [`RecordPlan`] resolved its scheme to.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Stepping {
    Exact,
    EulerMaruyama(Recording),
}

/// A checked record: ⌊duration / dt⌋ samples of x_1, one every `dt_s`, the first at t = dt_s
/// (one interval after the start), by a [`SimulationScheme`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordPlan {
    duration_s: f64,
    dt_s: f64,
    samples: usize,
    stepping: Stepping,
}

impl RecordPlan {
    /// A record `duration_s` long (s) sampled every `dt_s` (s) by `scheme`.
    ///
    /// # Errors
    /// [`FilterError::OutOfRange`] naming `duration_s`, `dt_s` or (Euler–Maruyama)
    /// `em_step_s` for a value that is not finite and > 0;
    /// [`FilterError::TooManySamples`] for more than [`MAX_SAMPLES`] samples;
    /// [`FilterError::NotWholeMultiple`] for a `dt_s` that is not a whole multiple of the
    /// Euler–Maruyama step (to 1e-9); [`FilterError::TooManySteps`] for more than 1e11
    /// Euler–Maruyama steps. All before any allocation.
    ///
    /// ```
    /// use pararoll_filter::{RecordPlan, SimulationScheme};
    /// let plan = RecordPlan::new(3600.0, 0.1, SimulationScheme::EulerMaruyama { em_step_s: 0.001 })?;
    /// assert_eq!(plan.samples(), 36_000);
    /// let bad = RecordPlan::new(10.0, 0.1, SimulationScheme::EulerMaruyama { em_step_s: 0.03 });
    /// assert!(bad.is_err()); // 0.1 s is not a whole number of 0.03 s steps
    /// # Ok::<(), pararoll_filter::FilterError>(())
    /// ```
    pub fn new(duration_s: f64, dt_s: f64, scheme: SimulationScheme) -> Result<Self, FilterError> {
        let duration_s = positive("duration_s", duration_s)?;
        let dt_s = positive("dt_s", dt_s)?;
        let samples = (duration_s / dt_s).floor();
        if samples > MAX_SAMPLES as f64 {
            return Err(FilterError::TooManySamples {
                duration_s,
                dt_s,
                samples,
            });
        }
        let samples = samples as usize;
        let stepping = match scheme {
            SimulationScheme::Exact => Stepping::Exact,
            SimulationScheme::EulerMaruyama { em_step_s } => {
                let em_step_s = positive("em_step_s", em_step_s)?;
                let every = (dt_s / em_step_s).round().max(1.0) as usize;
                if ((every as f64 * em_step_s) / dt_s - 1.0).abs() > 1e-9 {
                    return Err(FilterError::NotWholeMultiple { dt_s, em_step_s });
                }
                let Some(steps) = samples
                    .checked_mul(every)
                    .filter(|s| *s as f64 <= MAX_STEPS)
                else {
                    return Err(FilterError::TooManySteps {
                        duration_s,
                        em_step_s,
                        steps: samples as f64 * every as f64,
                    });
                };
                Stepping::EulerMaruyama(Recording {
                    dt_s: em_step_s,
                    steps,
                    record_every: every,
                })
            }
        };
        Ok(Self {
            duration_s,
            dt_s,
            samples,
            stepping,
        })
    }

    /// Record length asked for, s.
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// Output interval, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Samples in the record, ⌊duration_s / dt_s⌋.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// Time of sample `index` (from 0), s: (index + 1) · dt_s.
    pub fn time_s(&self, index: usize) -> f64 {
        (index + 1) as f64 * self.dt_s
    }

    /// The Euler–Maruyama recording plan, if the scheme is Euler–Maruyama.
    pub fn euler_maruyama(&self) -> Option<Recording> {
        match self.stepping {
            Stepping::Exact => None,
            Stepping::EulerMaruyama(recording) => Some(recording),
        }
    }
}

impl LinearFilter {
    /// Simulates `plan` from `start`: x_1 at each of [`RecordPlan::samples`] times
    /// [`RecordPlan::time_s`].
    ///
    /// # Errors
    /// As [`LinearFilter::exact_discretisation`] and [`crate::ExactDiscretisation::simulate`]
    /// or [`LinearFilter::simulate_euler_maruyama`] (covariance errors for a stationary start).
    pub fn simulate_record<R: Rng + ?Sized>(
        &self,
        plan: &RecordPlan,
        start: Start,
        rng: &mut R,
    ) -> Result<Vec<f64>, FilterError> {
        match plan.stepping {
            Stepping::Exact => {
                self.exact_discretisation(plan.dt_s)?
                    .simulate(self, plan.samples, start, rng)
            }
            Stepping::EulerMaruyama(recording) => {
                self.simulate_euler_maruyama(recording, start, rng)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use rand::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    fn em(em_step_s: f64) -> SimulationScheme {
        SimulationScheme::EulerMaruyama { em_step_s }
    }

    #[test]
    fn a_plan_counts_whole_intervals_and_times_them_from_the_first() {
        let plan = RecordPlan::new(100.05, 0.5, SimulationScheme::Exact).unwrap();
        assert_eq!(plan.samples(), 200);
        assert_eq!(plan.time_s(0), 0.5);
        assert_eq!(plan.time_s(199), 100.0);
        assert_eq!(plan.euler_maruyama(), None);
        let plan = RecordPlan::new(600.0, 0.1, em(0.001)).unwrap();
        assert_eq!(
            plan.euler_maruyama(),
            Some(Recording {
                dt_s: 0.001,
                steps: 600_000,
                record_every: 100,
            })
        );
        // An interval equal to the step keeps every step.
        let same = RecordPlan::new(1.0, 0.05, em(0.05)).unwrap();
        assert_eq!(same.euler_maruyama().unwrap().record_every, 1);
    }

    #[test]
    fn bad_plans_are_refused_naming_the_parameter() {
        let name = |r: Result<RecordPlan, FilterError>| match r {
            Err(FilterError::OutOfRange { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(
            name(RecordPlan::new(-1.0, 0.1, SimulationScheme::Exact)),
            "duration_s"
        );
        assert_eq!(
            name(RecordPlan::new(f64::NAN, 0.1, SimulationScheme::Exact)),
            "duration_s"
        );
        assert_eq!(
            name(RecordPlan::new(10.0, 0.0, SimulationScheme::Exact)),
            "dt_s"
        );
        assert_eq!(name(RecordPlan::new(10.0, f64::INFINITY, em(0.1))), "dt_s");
        assert_eq!(name(RecordPlan::new(10.0, 0.1, em(-1.0))), "em_step_s");
        // The exact scheme takes no Euler–Maruyama step, so none is checked.
        assert!(RecordPlan::new(10.0, 0.1, SimulationScheme::Exact).is_ok());
        assert!(matches!(
            RecordPlan::new(1e308, 0.1, SimulationScheme::Exact),
            Err(FilterError::TooManySamples { .. })
        ));
        let e = RecordPlan::new(1e9, 0.1, SimulationScheme::Exact).unwrap_err();
        assert!(
            e.to_string()
                .contains("1.000e10 samples: allowed at most 1e8"),
            "{e}"
        );
        // 1e8 samples exactly are allowed.
        assert!(RecordPlan::new(1e7, 0.1, SimulationScheme::Exact).is_ok());
        for step in [0.03, 0.2] {
            assert!(matches!(
                RecordPlan::new(10.0, 0.1, em(step)),
                Err(FilterError::NotWholeMultiple { .. })
            ));
        }
        let e = RecordPlan::new(1e6, 0.1, em(1e-9)).unwrap_err();
        assert!(matches!(e, FilterError::TooManySteps { .. }), "{e}");
        assert!(
            e.to_string().contains("1.000e15 Euler–Maruyama steps"),
            "{e}"
        );
    }

    #[test]
    fn a_plan_runs_what_its_scheme_names_draw_for_draw() {
        let f = LinearFilter::new(vec![0.3, 0.25], 0.2).unwrap();
        let run = |plan: &RecordPlan| {
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
            f.simulate_record(plan, Start::Stationary, &mut rng)
                .unwrap()
        };
        let exact = RecordPlan::new(50.0, 0.5, SimulationScheme::Exact).unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
        let direct = f
            .exact_discretisation(0.5)
            .unwrap()
            .simulate(&f, 100, Start::Stationary, &mut rng)
            .unwrap();
        assert_eq!(run(&exact), direct);
        let stepped = RecordPlan::new(50.0, 0.5, em(0.01)).unwrap();
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
        let direct = f
            .simulate_euler_maruyama(
                Recording {
                    dt_s: 0.01,
                    steps: 5000,
                    record_every: 50,
                },
                Start::Stationary,
                &mut rng,
            )
            .unwrap();
        let got = run(&stepped);
        assert_eq!(got.len(), stepped.samples());
        assert_eq!(got, direct);
    }

    proptest! {
        /// An interval of k whole steps is accepted with k steps a sample, and the last
        /// sample falls within one interval of the end.
        #[test]
        fn whole_multiples_are_accepted(
            em_step_s in 1e-4f64..0.1,
            k in 1usize..200,
            intervals in 1.5f64..1e4,
        ) {
            let dt_s = k as f64 * em_step_s;
            let duration_s = intervals * dt_s;
            let plan = RecordPlan::new(duration_s, dt_s, em(em_step_s)).unwrap();
            let recording = plan.euler_maruyama().unwrap();
            prop_assert_eq!(recording.record_every, k);
            prop_assert_eq!(recording.steps, plan.samples() * k);
            prop_assert_eq!(plan.samples() as f64, (duration_s / dt_s).floor());
            let last = plan.time_s(plan.samples() - 1);
            prop_assert!(last <= duration_s * (1.0 + 1e-12) && last + dt_s > duration_s * (1.0 - 1e-12));
        }
    }
}
