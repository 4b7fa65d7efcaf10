//! Running a [`SimulationSpec`]: the experiment each model describes (its observers on the
//! spec's time grid) handed to the library's runners, [`pararoll_integrate::run_path`] for one
//! path and [`RollEnsemble`] for the roll + filter ensemble; what `pararoll simulate` prints.

use pararoll_filter::LinearFilter;
use pararoll_integrate::{
    BlowUp, Ensemble, FirstPassage, LargestAbs, OdeSystem, PathStep, Rk4Path, Rows, SdePath,
    SdeScheme, SdeStepper, StateMoments, run_path,
};
use pararoll_ship::{DrivenRoll, RollFilterSde, RollModel};
use serde::{Deserialize, Serialize};

use crate::simulation_spec::{ExcitationSpec, ModelSpec, SimulationOutput, SimulationSpec};
use crate::{
    AssessError, FILTER_ORDER, FilterStart, ROLL_FILTER_STATES, Realisations, RollEnsembleParams,
    RollSummaryObserver, SimdLevel, ThresholdObserver,
};

/// One realisation of a simulation: its recorded rows, roll statistics and outcome.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulatedRealisation {
    /// Its index in the ensemble (its generator is that of (seed, index)).
    pub realisation: usize,
    /// (t in s, the state) at each observation, from the start (CSV output only).
    #[serde(skip)]
    pub rows: Vec<(f64, Vec<f64>)>,
    /// Mean of the observed roll, rad.
    pub roll_mean_rad: f64,
    /// Variance of the observed roll, rad².
    pub roll_variance_rad2: f64,
    /// Largest observed |roll|, degrees.
    pub max_roll_deg: f64,
    /// First observation with |roll| beyond the threshold, s (`None`: never).
    pub first_exceedance_s: Option<f64>,
    /// First observation after the state left the finite range, s (`None`: it did not).
    pub blew_up_at_s: Option<f64>,
}

/// What a simulation leaves: the names of the model's states, in row order, and one result per
/// realisation (of the shard, with one), in index order.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// The states' names with units (`phi_rad`, `phi_dot_rad_s`, …).
    pub state_names: Vec<String>,
    /// The realisations.
    pub realisations: Vec<SimulatedRealisation>,
}

impl SimulatedRealisation {
    /// Checks a realisation read back (a shard's, for a merge): its index below `total` and
    /// every statistic in its range.
    ///
    /// # Errors
    /// [`AssessError::Config`] naming the field.
    pub fn validate(&self, total: usize) -> Result<(), AssessError> {
        let bad = |m: String| Err(AssessError::Config(m));
        if self.realisation >= total {
            return bad(format!(
                "realisation = {}: allowed below realisations_total = {total}",
                self.realisation
            ));
        }
        let checks = [
            ("roll_mean_rad", self.roll_mean_rad, true),
            (
                "roll_variance_rad2",
                self.roll_variance_rad2,
                self.roll_variance_rad2 >= 0.0,
            ),
            ("max_roll_deg", self.max_roll_deg, self.max_roll_deg >= 0.0),
        ];
        for (name, value, ok) in checks {
            if !(ok && value.is_finite()) {
                return bad(format!("{name} = {value}: out of its range"));
            }
        }
        for (name, value) in [
            ("first_exceedance_s", self.first_exceedance_s),
            ("blew_up_at_s", self.blew_up_at_s),
        ] {
            if let Some(t) = value
                && !(t.is_finite() && t >= 0.0)
            {
                return bad(format!("{name} = {t}: allowed a time >= 0 s"));
            }
        }
        Ok(())
    }
}

impl Simulation {
    /// The realisations whose state left the finite range, as (index, time in s).
    pub fn blow_ups(&self) -> Vec<(usize, f64)> {
        self.realisations
            .iter()
            .filter_map(|r| r.blew_up_at_s.map(|t| (r.realisation, t)))
            .collect()
    }
}

/// What a realisation observes (the observation grid t = k · `record_every` · `dt_s`, k ≥ 1):
/// the blow-up guard first, the roll's moments, its largest value, its first passage beyond
/// `threshold_deg`, and the rows (with the start) for CSV output.
type Observed<const N: usize> = (
    BlowUp,
    StateMoments,
    LargestAbs,
    FirstPassage,
    Option<Rows<N>>,
);

impl SimulationSpec {
    /// Runs the simulation, or with `shard = Some((i, n))` its realisations i, i + n, …
    /// only (each as in the whole run); `progress(done, total)` as the ensemble goes.
    ///
    /// # Errors
    /// [`AssessError::Config`] for a shard of a simulation that is not
    /// [`SimulationSpec::shardable`]; [`AssessError::BlownUp`] when a path of the
    /// summary's ensemble leaves the finite range (the rows of CSV output stop there instead,
    /// [`Simulation::blow_ups`]); the errors of the models and runners.
    pub fn run(
        &self,
        shard: Option<(usize, usize)>,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<Simulation, AssessError> {
        if shard.is_some() && !self.shardable() {
            return Err(AssessError::Config(
                "a shard needs output = \"summary\" and a roll model with a filter excitation (an ensemble)".into(),
            ));
        }
        let one = |r| vec![r];
        let (state_names, realisations) = match &self.model {
            ModelSpec::Mathieu(t) => {
                let m = t.model;
                let sys = |t: f64, x: &[f64; 2]| m.rhs(t, x);
                (names(&ROLL), one(self.run_ode(&sys, t.keys.initial, 0)?))
            }
            ModelSpec::ParametricPendulum(t) => (
                names(&ROLL),
                one(self.run_ode(&t.model, t.keys.initial, 0)?),
            ),
            ModelSpec::SpringPendulum(t) => (
                names(&["z_m", "z_dot_m_s", "phi_rad", "phi_dot_rad_s"]),
                one(self.run_ode(&t.model, t.keys.initial, 2)?),
            ),
            ModelSpec::SpringDoublePendulum(t) => (
                names(&[
                    "z_m",
                    "z_dot_m_s",
                    "phi1_rad",
                    "phi1_dot_rad_s",
                    "phi2_rad",
                    "phi2_dot_rad_s",
                ]),
                one(self.run_ode(&t.model, t.keys.initial, 2)?),
            ),
            ModelSpec::Roll(t) => {
                let (model, initial) = (&t.model, t.keys.initial);
                match &t.keys.excitation {
                    ExcitationSpec::Regular { amplitude_m, omega } => {
                        let (a, w) = (*amplitude_m, *omega);
                        let sys = DrivenRoll {
                            model,
                            excitation: move |t: f64| a * (w * t).cos(),
                        };
                        (names(&ROLL), one(self.run_ode(&sys, initial, 0)?))
                    }
                    ExcitationSpec::Filter(filter) => (
                        roll_filter_names(),
                        self.roll_filter(shard, model, filter, initial, progress)?,
                    ),
                }
            }
        };
        Ok(Simulation {
            state_names,
            realisations,
        })
    }

    /// One realisation of `model` from `x0`: the experiment described (its observers on the
    /// spec's grid, roll at state `roll`) and its result read; the library's runner steps it.
    fn realisation<const N: usize>(
        &self,
        index: usize,
        model: &mut impl PathStep<N>,
        x0: [f64; N],
        roll: usize,
        guard: BlowUp,
    ) -> Result<SimulatedRealisation, AssessError> {
        let grid = self.grid()?;
        let mut observed: Observed<N> = (
            guard,
            StateMoments::new(roll),
            LargestAbs::new(roll),
            FirstPassage::new(roll, self.threshold_deg.to_radians()),
            (self.output == SimulationOutput::Csv).then(Rows::new),
        );
        run_path(model, x0, &grid, &mut observed);
        let (guard, moments, largest, passage, rows) = observed;
        Ok(SimulatedRealisation {
            realisation: index,
            rows: rows.map_or_else(Vec::new, |r| {
                r.into_rows()
                    .into_iter()
                    .map(|(t, x)| (t, x.to_vec()))
                    .collect()
            }),
            roll_mean_rad: moments.moments().mean(),
            roll_variance_rad2: moments.moments().variance(),
            max_roll_deg: largest.value().to_degrees(),
            first_exceedance_s: passage.at_s(),
            blew_up_at_s: guard.at_s(),
        })
    }

    /// One deterministic realisation of the ODE `system` by RK4 (roll at state `roll`),
    /// stopped where its state turns non-finite.
    fn run_ode<S: OdeSystem<N>, const N: usize>(
        &self,
        system: &S,
        x0: [f64; N],
        roll: usize,
    ) -> Result<SimulatedRealisation, AssessError> {
        let mut model = Rk4Path::new(system, self.dt_s)?;
        self.realisation(0, &mut model, x0, roll, BlowUp::non_finite())
    }

    /// The roll model driven by p2's 6th-order filter: the 8-state Itô system of p2 eq 20 as
    /// an ensemble by Euler–Maruyama, the filter starting at rest. Summary output runs the
    /// lockstep ensemble ([`RollEnsemble`], SIMD lanes); CSV output steps each path alone with
    /// the same generator and normals, so its rows are those paths' states. Either way a
    /// realisation is a function of (seed, index) only: the same for any thread count or
    /// shard.
    fn roll_filter(
        &self,
        shard: Option<(usize, usize)>,
        model: &RollModel,
        filter: &LinearFilter,
        initial: [f64; 2],
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<Vec<SimulatedRealisation>, AssessError> {
        match self.output {
            SimulationOutput::Summary => {
                self.roll_filter_summary(shard, model, filter, initial, progress)
            }
            SimulationOutput::Csv => self.roll_filter_rows(model, filter, initial, progress),
        }
    }

    /// The summary of each realisation from the lockstep ensemble, observed every
    /// `record_every` steps.
    fn roll_filter_summary(
        &self,
        shard: Option<(usize, usize)>,
        model: &RollModel,
        filter: &LinearFilter,
        initial: [f64; 2],
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<Vec<SimulatedRealisation>, AssessError> {
        let spec = RollEnsembleParams {
            realisations: self.realisations,
            seed: self.seed,
            duration_s: self.duration_s,
            dt_s: self.dt_s,
            record_every: self.record_every,
            initial_roll_rad: initial[0],
            initial_roll_rate_rad_s: initial[1],
            start_spread_rad: 0.0,
            burn_in_s: 0.0,
            decluster_gap_s: None,
            filter_start: FilterStart::AtRest,
            thresholds_rad: vec![self.threshold_deg.to_radians()],
            trace_every: None,
            simd: SimdLevel::Best,
        }
        .check()?;
        // The summary reports the roll's moments, largest value and first exceedance only.
        let observers = (RollSummaryObserver, ThresholdObserver::new(&spec, model));
        let which = match shard {
            Some((shard, shards)) => Realisations::Shard { shard, shards },
            None => Realisations::All,
        };
        let result = spec.run_with(&which, &observers, model, filter, progress)?;
        let (first, step) = shard.unwrap_or((0, 1));
        Ok(result
            .iter()
            .enumerate()
            .map(|(k, (roll, thresholds))| SimulatedRealisation {
                realisation: first + k * step,
                rows: Vec::new(),
                roll_mean_rad: roll.moments.mean(),
                roll_variance_rad2: roll.moments.variance(),
                max_roll_deg: roll.max_abs_roll_rad.to_degrees(),
                first_exceedance_s: thresholds.first_entry_s[0],
                blew_up_at_s: None,
            })
            .collect())
    }

    /// Every `record_every`-th state of each realisation, each path stepped alone by the
    /// library's runner from its own stream with the ensemble's normals ([`SdePath`]), stopped
    /// as the ensemble stops a path (|roll| > 180° or a non-finite state).
    fn roll_filter_rows(
        &self,
        model: &RollModel,
        filter: &LinearFilter,
        initial: [f64; 2],
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Result<Vec<SimulatedRealisation>, AssessError> {
        let sde: RollFilterSde<'_, ROLL_FILTER_STATES> = RollFilterSde::new(model, filter)?;
        let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, self.dt_s)?;
        let x0 = RollFilterSde::<ROLL_FILTER_STATES>::state(initial[0], initial[1], &[]);
        let ensemble = Ensemble {
            realisations: self.realisations,
            seed: self.seed,
        };
        ensemble
            .run(
                |index, _| {
                    let mut path = SdePath::new(&sde, stepper, self.seed, index as u64);
                    let guard = BlowUp::beyond(0, std::f64::consts::PI);
                    self.realisation(index, &mut path, x0, 0, guard)
                },
                progress,
            )
            .into_iter()
            .collect()
    }
}

/// The state names of a one-degree-of-freedom roll model.
const ROLL: [&str; 2] = ["phi_rad", "phi_dot_rad_s"];

/// State names from literals.
fn names(literals: &[&str]) -> Vec<String> {
    literals.iter().map(|n| n.to_string()).collect()
}

/// The state names of the roll + filter system's rows: φ, φ̇ and the filter states
/// (y1 = the effective elevation, m).
fn roll_filter_names() -> Vec<String> {
    let mut names = names(&["phi_rad", "phi_dot_rad_s", "y1_m"]);
    names.extend((2..=FILTER_ORDER).map(|i| format!("y{i}")));
    names
}
