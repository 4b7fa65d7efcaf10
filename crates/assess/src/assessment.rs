//! The chain for one ship and its sea states (docs/assess.md): per sea state the encountered
//! effective wave, the fitted filter, the closure moments from the consistent start, the
//! Monte Carlo of the 8-state SDE, the type-2 PDF and the Poisson rates of roll beyond each
//! threshold; then the operational rate over the sea states and the risk over the exposure.

use std::path::Path;
use std::time::Instant;

use rayon::prelude::*;

use pararoll_closure::{SteadySource, SteadyStateOptions, up_to_order};
use pararoll_filter::{FilterFit, FitOptions, fit_filter};
use pararoll_risk::{
    FittedPdf, PdfFamily, RateEstimate, probability_of_exceedance, scatter_rate_per_h,
};
use pararoll_ship::RollModel;

use crate::assessment_result::{
    AssessmentResult, ClosureSummary, FilterSummary, MonteCarloSummary, OperationalRisk,
    PdfSummary, SeaStateFailure, SeaStateResult, ShipSummary, ThresholdResult,
};
use crate::roll_ensemble::{MAX_PATH_STEPS, P2_DT_S, RollEnsemble, RollEnsembleResult};
use crate::spec::{Assessment, SeaStateSpec};
use crate::{AssessError, RollShip};

/// Initial roll of the Monte Carlo and, squared, the roll variance of the closure's
/// consistent start: 5°.
const START_ROLL_DEG: f64 = 5.0;

/// Confidence of the rate intervals.
const CONFIDENCE: f64 = 0.95;

/// Progress of an assessment: `(realisations done, realisations in all)`.
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

impl Assessment {
    /// Runs the chain. `base` is the folder against which `ship.offsets` and `ship.mesh`
    /// resolve (the assessment file's); `progress` is told of every realisation.
    ///
    /// # Errors
    /// [`AssessError::Config`] for the spec (as [`Assessment::validate`]) and the ship;
    /// [`AssessError::TooMuchWork`] above [`MAX_PATH_STEPS`] in all; [`AssessError::SeaState`]
    /// with the first one's index when every sea state failed. A sea state that fails alone
    /// (a filter that cannot be fitted, a blown-up Monte Carlo) is listed in
    /// [`AssessmentResult::failed_sea_states`] with its stage and reason, and gives no rate or
    /// risk of its own: the operational rate and risk are then lower bounds (the failed sea
    /// state counted with a rate of zero), marked so, with the failed share of the weight.
    pub fn run(
        &self,
        base: &Path,
        progress: Option<Progress<'_>>,
    ) -> Result<AssessmentResult, AssessError> {
        self.validate()?;
        let started = Instant::now();
        let a = &self.analysis;
        let states = self.all_sea_states()?;
        let path_steps = self.path_steps(states.len())?;
        let (ship, provenance) = self.ship.roll_ship(base)?;
        let model = ship.roll_model()?;
        let total = states.len() * a.realisations;
        // The fits and closures of all sea states at once (each is serial), then the Monte
        // Carlo of one sea state after another (each uses every thread), then the PDF fits
        // and rates of all at once. A sea state that fails in any phase is set aside as a
        // diagnosed blank with its stage and reason; the others go on.
        let prepared: Vec<Result<Prepared, AssessError>> = states
            .par_iter()
            .map(|state| self.prepare(state, &ship))
            .collect();
        let mut failures: Vec<SeaStateFailure> = Vec::new();
        let mut fail = |index: usize, stage: &'static str, e: AssessError| {
            failures.push(SeaStateFailure::new(index, &states[index], stage, &e));
        };
        let mut simulated = Vec::with_capacity(states.len());
        let monte_carlo_started = Instant::now();
        for (index, p) in prepared.into_iter().enumerate() {
            let done = index * a.realisations;
            let tell = |d: usize, _: usize| {
                if let Some(p) = progress {
                    p(done + d, total);
                }
            };
            match p {
                Err(e) => fail(index, "filter fit", e),
                Ok(p) => match self.monte_carlo(index, &p, &model, &tell) {
                    Ok(mc) => simulated.push((index, p, mc)),
                    Err(e) => fail(index, "Monte Carlo", e),
                },
            }
        }
        let monte_carlo_s = monte_carlo_started.elapsed().as_secs_f64();
        let summarised: Vec<(usize, Result<SeaStateResult, AssessError>)> = simulated
            .into_par_iter()
            .map(|(index, p, mc)| (index, self.summarise(index, &states[index], p, mc)))
            .collect();
        let mut sea_states = Vec::with_capacity(summarised.len());
        for (index, r) in summarised {
            match r {
                Ok(s) => sea_states.push(s),
                Err(e) => fail(index, "rates and PDF", e),
            }
        }
        failures.sort_by_key(|f| f.sea_state);
        if sea_states.is_empty() {
            return Err(every_sea_state_failed(&failures));
        }
        let operational =
            operational_risk(&a.thresholds_deg, a.exposure_h, &sea_states, &failures)?;
        Ok(AssessmentResult {
            ship: ShipSummary {
                restoring_from: provenance.source,
                kg_m: provenance.kg_m,
                ..ShipSummary::of(&ship)
            },
            exposure_h: a.exposure_h,
            sea_states,
            failed_sea_states: failures,
            operational,
            elapsed_s: started.elapsed().as_secs_f64(),
            monte_carlo_s,
            monte_carlo_path_steps: path_steps,
        })
    }

    /// The Monte Carlo's path-steps over `sea_states` sea states (realisations × duration /
    /// p2's dt each), refused above [`MAX_PATH_STEPS`] before any work.
    fn path_steps(&self, sea_states: usize) -> Result<f64, AssessError> {
        let a = &self.analysis;
        let path_steps = (sea_states * a.realisations) as f64 * (a.duration_s / P2_DT_S);
        if !(path_steps <= MAX_PATH_STEPS) {
            return Err(AssessError::TooMuchWork {
                what: "path-steps (sea states × analysis.realisations × analysis.duration_s / 0.001 s)",
                requested: path_steps,
                limit: MAX_PATH_STEPS,
                hint: "fewer sea states, realisations or a shorter analysis.duration_s",
            });
        }
        Ok(path_steps)
    }

    /// The serial part of one sea state before its Monte Carlo: the encountered effective
    /// wave, the fitted filter and the closure.
    fn prepare(&self, state: &SeaStateSpec, ship: &RollShip) -> Result<Prepared, AssessError> {
        let a = &self.analysis;
        let spectrum =
            state.encountered_spectrum(ship.lpp_m, self.ship.speed_m_s, self.ship.heading_deg)?;
        let fit = fit_filter(&spectrum, FitOptions::new(6)).map_err(|e| {
            let following = self.ship.heading_deg.to_radians().cos() > 0.0;
            if following && self.ship.speed_m_s > 0.0 {
                AssessError::Config(format!(
                    "following seas at ship.speed_m_s = {} m/s: the encounter spectrum folds onto \
                     low frequencies (ωe → 0 where the ship keeps pace with the waves), which a \
                     stable 6th-order filter cannot fit ({e}); assess head or bow seas, or \
                     following seas at zero speed",
                    self.ship.speed_m_s
                ))
            } else {
                e.into()
            }
        })?;
        let closure = closure_summary(ship, &fit.filter, a.closure);
        Ok(Prepared { fit, closure })
    }

    /// The Monte Carlo of sea state `index` (its seed is the analysis seed + index).
    fn monte_carlo(
        &self,
        index: usize,
        prepared: &Prepared,
        model: &RollModel,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<RollEnsembleResult, AssessError> {
        let a = &self.analysis;
        let ensemble = RollEnsemble {
            thresholds_rad: a.thresholds_deg.iter().map(|d| d.to_radians()).collect(),
            ..RollEnsemble::p2(
                a.realisations,
                a.duration_s,
                a.seed.wrapping_add(index as u64),
            )
        };
        ensemble.run(model, &prepared.fit.filter, Some(progress))
    }

    /// The PDF, the rates and the summary of one sea state from its Monte Carlo.
    fn summarise(
        &self,
        index: usize,
        state: &SeaStateSpec,
        prepared: Prepared,
        mc: RollEnsembleResult,
    ) -> Result<SeaStateResult, AssessError> {
        let a = &self.analysis;
        let Prepared { fit, closure } = prepared;
        let raw = mc.raw_roll_moments();
        let pdf = FittedPdf::fit(PdfFamily::Type2, &raw, &[1.0; 6]).ok();
        let hours = a.realisations as f64 * a.duration_s / 3600.0;
        let thresholds = a
            .thresholds_deg
            .iter()
            .enumerate()
            .map(|(j, deg)| {
                let events = mc.entries(j);
                let est = RateEstimate::from_counts(events, hours, CONFIDENCE)?;
                let risk = |rate| probability_of_exceedance(rate, a.exposure_h);
                Ok(ThresholdResult {
                    threshold_deg: *deg,
                    mc_entries: events,
                    rate_per_h: est.rate_per_h,
                    rate_95: [est.lower_per_h, est.upper_per_h],
                    risk_over_exposure: risk(est.rate_per_h)?,
                    risk_95: [risk(est.lower_per_h)?, risk(est.upper_per_h)?],
                    pdf_exceedance: pdf
                        .as_ref()
                        .and_then(|f| f.exceedance(deg.to_radians()).ok()),
                })
            })
            .collect::<Result<_, AssessError>>()?;
        Ok(SeaStateResult {
            sea_state: index,
            kind: state.kind.clone(),
            hs: state.hs,
            tp: state.tp,
            t01: state.t01,
            probability: state.probability,
            filter: FilterSummary {
                alpha: fit.filter.alpha().to_vec(),
                k: fit.filter.k(),
                relative_l2_error: fit.relative_l2_error,
                at_stability_margin: fit.margin.at_bound,
            },
            closure,
            monte_carlo: MonteCarloSummary {
                realisations: a.realisations,
                duration_s: a.duration_s,
                e_x1_sq_rad2: raw[1],
                kurtosis: raw[3] / (raw[1] * raw[1]),
            },
            pdf_type2: pdf.as_ref().map(|f| PdfSummary {
                d: f.d,
                objective: f.objective,
            }),
            thresholds,
            histogram: mc.histogram,
            pdf,
        })
    }
}

/// The error of a run whose every sea state failed: nothing to report, so the first sea
/// state's own stage and reason are the answer.
fn every_sea_state_failed(failures: &[SeaStateFailure]) -> AssessError {
    let first = &failures[0];
    AssessError::SeaState {
        index: first.sea_state,
        source: Box::new(AssessError::Config(format!(
            "{} failed: {} (and so did every other sea state)",
            first.stage, first.reason
        ))),
    }
}

/// The probability-weighted rate and the risk over the exposure per threshold. A failed sea
/// state keeps its weight with a rate of zero, so with failures the rate and the risk are
/// lower bounds over the whole scatter (a blown-up Monte Carlo is likely the worst state), and
/// the failed share of the weight is given beside them.
fn operational_risk(
    thresholds_deg: &[f64],
    exposure_h: f64,
    sea_states: &[SeaStateResult],
    failures: &[SeaStateFailure],
) -> Result<Vec<OperationalRisk>, AssessError> {
    let probabilities: Vec<f64> = sea_states
        .iter()
        .map(|s| s.probability)
        .chain(failures.iter().map(|f| f.probability))
        .collect();
    let total: f64 = probabilities.iter().sum();
    let failed: f64 = failures.iter().map(|f| f.probability).sum();
    let failed_fraction = if total > 0.0 { failed / total } else { 0.0 };
    thresholds_deg
        .iter()
        .enumerate()
        .map(|(j, deg)| {
            let rates: Vec<f64> = sea_states
                .iter()
                .map(|s| s.thresholds[j].rate_per_h)
                .chain(failures.iter().map(|_| 0.0))
                .collect();
            let rate = scatter_rate_per_h(&probabilities, &rates)?;
            Ok(OperationalRisk {
                threshold_deg: *deg,
                rate_per_h: rate,
                risk_over_exposure: probability_of_exceedance(rate, exposure_h)?,
                failed_fraction,
                lower_bound: !failures.is_empty(),
            })
        })
        .collect()
}

/// A sea state's filter and closure, made before its Monte Carlo.
struct Prepared {
    fit: FilterFit,
    closure: ClosureSummary,
}

/// The closure's steady state from the consistent start, as a diagnosed outcome: a closure
/// that finds no steady state is reported with its reason, not as an error.
fn closure_summary(
    ship: &RollShip,
    filter: &pararoll_filter::LinearFilter,
    order: usize,
) -> ClosureSummary {
    let roll_index = [2, 0, 0, 0, 0, 0, 0, 0];
    let found = ship
        .roll_filter_coefficients(filter)
        .consistent_steady_state(
            order,
            START_ROLL_DEG.to_radians().powi(2),
            &SteadyStateOptions::default(),
        );
    match found {
        Ok((sys, st)) => ClosureSummary {
            order,
            equations: sys.len(),
            stable_root: matches!(st.source, SteadySource::Root(_)),
            state: match st.source {
                SteadySource::Root(_) => "stable root".to_owned(),
                SteadySource::StationaryTransient => format!(
                    "stationary transient, no stable root ({})",
                    st.notes.join("; ")
                ),
            },
            e_x1_sq_rad2: sys.position(&roll_index).map(|i| st.moments[i]),
        },
        Err(e) => ClosureSummary {
            order,
            equations: up_to_order(8, order).len(),
            stable_root: false,
            state: e.to_string(),
            e_x1_sq_rad2: None,
        },
    }
}
