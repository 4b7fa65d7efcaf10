//! The chain for one ship and its sea states (docs/assess.md): per sea state the encountered
//! effective wave, the fitted filter, the closure moments from the consistent start, the
//! Monte Carlo of the 8-state SDE, the type-2 PDF and the Poisson rates of roll beyond each
//! threshold; then the operational rate over the sea states and the risk over the exposure.

use std::time::Instant;

use rayon::prelude::*;

use pararoll_closure::{SteadySource, SteadyStateOptions, up_to_order};
use pararoll_filter::{FilterFit, FitOptions, fit_filter};
use pararoll_risk::{
    FittedPdf, PathCountRate, PdfFamily, PeaksOverThreshold, probability_of_exceedance,
    scatter_rate_per_h,
};
use pararoll_ship::{AveragedRoll, RollModel, StochasticAveraging};

use crate::assessment_result::{
    AssessmentResult, AveragingSummary, ClosureSummary, FilterSummary, MonteCarloSummary,
    OperationalRisk, PdfSummary, SeaStateFailure, SeaStateResult, ShipSummary, ThresholdResult,
};
use crate::ensemble_intervals::{e_x1_sq_interval, kurtosis_interval};
use crate::roll_ensemble_params::{MAX_PATH_STEPS, P2_DT_S, RollEnsembleParams};
use crate::roll_ensemble_result::RollEnsembleResult;
use crate::sea_state_spec::SeaStateSpec;
use crate::spec::Assessment;
use crate::stationary_protocol::{
    MIN_PATHS, Protocol, Stationarity, StationaryOptions, TimeScales, halves_difference,
    run_stationary,
};
use crate::{AssessError, FILTER_ORDER, ResolvedInputs, RollShip};

/// Initial roll of the Monte Carlo and, squared, the roll variance of the closure's
/// consistent start: 5°.
const START_ROLL_DEG: f64 = 5.0;

/// Confidence of the rate intervals.
const CONFIDENCE: f64 = 0.95;

/// Progress of an assessment: `(realisations done, realisations in all)`.
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

impl Assessment {
    /// Runs the chain. `inputs` holds the contents of the hull file the spec names
    /// (`ship.offsets` or `ship.mesh`), read by the shell ([`ResolvedInputs::read_with`];
    /// [`ResolvedInputs::none`] for a ship given by tables or polynomials); `progress` is told
    /// of every realisation.
    ///
    /// # Errors
    /// [`AssessError::Config`] for the ship (its restoring sources, checked as it is built; the
    /// fields and the work limits were checked as the file was read); [`AssessError::SeaState`]
    /// with the first one's index when every sea state failed. A sea state that fails alone
    /// (a filter that cannot be fitted, a blown-up Monte Carlo) is listed in
    /// [`AssessmentResult::failed_sea_states`] with its stage and reason, and gives no rate or
    /// risk of its own: the operational rate and risk are then lower bounds (the failed sea
    /// state counted with a rate of zero), marked so, with the failed share of the weight.
    pub fn run(
        &self,
        inputs: &ResolvedInputs,
        progress: Option<Progress<'_>>,
    ) -> Result<AssessmentResult, AssessError> {
        let started = Instant::now();
        let a = self.analysis();
        let states = self.sea_states();
        let (ship, provenance) = self.ship().roll_ship(inputs)?;
        let model = ship.roll_model()?;
        let total = states.len() * a.realisations();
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
            let done = index * a.realisations();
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
            operational_risk(a.thresholds_deg(), a.exposure_h(), &sea_states, &failures)?;
        let monte_carlo_path_steps = path_steps_taken(&sea_states);
        Ok(AssessmentResult {
            ship: ShipSummary {
                restoring_from: provenance.source,
                kg_m: provenance.kg_m,
                ..ShipSummary::of(&ship)
            },
            exposure_h: a.exposure_h(),
            sea_states,
            failed_sea_states: failures,
            operational,
            elapsed_s: started.elapsed().as_secs_f64(),
            monte_carlo_s,
            monte_carlo_path_steps,
        })
    }

    /// The work limits, checked as the file is read: the most path-steps the Monte Carlo may
    /// take over all sea states (under p2's protocol realisations × duration / p2's dt each,
    /// under the stationary one its budget `max_path_steps` each) at most [`MAX_PATH_STEPS`],
    /// and under the stationary protocol its first batch within [`MAX_PATH_STEPS`] and its first
    /// [`MIN_PATHS`] paths within one sea state's budget.
    pub(crate) fn check_work(&self) -> Result<(), AssessError> {
        let a = self.analysis();
        let sea_states = self.sea_states().len();
        let (path_steps, what) = match a.protocol() {
            Protocol::P2 => (
                (sea_states * a.realisations()) as f64 * (a.duration_s() / P2_DT_S),
                "path-steps (sea states × analysis.realisations × analysis.duration_s / 0.001 s)",
            ),
            Protocol::Stationary => (
                sea_states as f64 * a.max_path_steps(),
                "path-steps budget (sea states × analysis.max_path_steps)",
            ),
        };
        if !(path_steps <= MAX_PATH_STEPS) {
            return Err(AssessError::TooMuchWork {
                what,
                requested: path_steps,
                limit: MAX_PATH_STEPS,
                hint: "fewer sea states, a smaller analysis.max_path_steps, fewer realisations or a shorter analysis.duration_s",
            });
        }
        // The stationary protocol's paths start as p2's template of `realisations` paths, which
        // must fit the ensemble's own limit.
        let template = a.realisations() as f64 * (a.duration_s() / P2_DT_S);
        if a.protocol() == Protocol::Stationary && !(template <= MAX_PATH_STEPS) {
            return Err(AssessError::TooMuchWork {
                what: "path-steps of the stationary protocol's first batch (analysis.realisations × analysis.duration_s / 0.001 s)",
                requested: template,
                limit: MAX_PATH_STEPS,
                hint: "fewer realisations or a shorter analysis.duration_s",
            });
        }
        // The stationary protocol's first paths must fit one sea state's budget; with the
        // burn-in left to the time scales, its least (none) is what is known before the fits.
        let first = MIN_PATHS as f64 * (a.burn_in_s().unwrap_or(0.0) + a.duration_s()) / P2_DT_S;
        if a.protocol() == Protocol::Stationary && !(first <= a.max_path_steps()) {
            return Err(AssessError::TooMuchWork {
                what: "path-steps of the stationary protocol's first paths ((analysis.burn_in_s + analysis.duration_s) / 0.001 s × 8 paths), against analysis.max_path_steps",
                requested: first,
                limit: a.max_path_steps(),
                hint: "a shorter analysis.duration_s or burn_in_s, or a larger analysis.max_path_steps",
            });
        }
        Ok(())
    }

    /// The serial part of one sea state before its Monte Carlo: the encountered effective
    /// wave, the fitted filter and the closure.
    fn prepare(&self, state: &SeaStateSpec, ship: &RollShip) -> Result<Prepared, AssessError> {
        let a = self.analysis();
        let (speed_m_s, heading_deg) = (self.ship().speed_m_s(), self.ship().heading_deg());
        let spectrum = state.encountered_spectrum(ship.lpp_m(), speed_m_s, heading_deg)?;
        let fit = fit_filter(&spectrum, FitOptions::new(FILTER_ORDER)).map_err(|e| {
            let following = heading_deg.to_radians().cos() > 0.0;
            if following && speed_m_s > 0.0 {
                AssessError::Config(format!(
                    "following seas at ship.speed_m_s = {speed_m_s} m/s: the encounter spectrum folds onto \
                     low frequencies (ωe → 0 where the ship keeps pace with the waves), which a \
                     stable 6th-order filter cannot fit ({e}); assess head or bow seas, or \
                     following seas at zero speed"
                ))
            } else {
                e.into()
            }
        })?;
        let closure = closure_summary(ship, &fit.filter, a.closure());
        Ok(Prepared { fit, closure })
    }

    /// The Monte Carlo of sea state `index` (its seed is the analysis seed + index), under
    /// the analysis's protocol.
    fn monte_carlo(
        &self,
        index: usize,
        prepared: &Prepared,
        model: &RollModel,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<MonteCarloRun, AssessError> {
        let a = self.analysis();
        let template = RollEnsembleParams {
            thresholds_rad: a.thresholds_deg().iter().map(|d| d.to_radians()).collect(),
            ..RollEnsembleParams::p2(
                a.realisations(),
                a.duration_s(),
                a.seed().wrapping_add(index as u64),
            )
        }
        .check()?;
        let filter = &prepared.fit.filter;
        match a.protocol() {
            Protocol::P2 => Ok(MonteCarloRun {
                model: model.clone(),
                ensemble: template.run(model, filter, Some(progress))?,
                burn_in_s: 0.0,
                stationarity: None,
            }),
            Protocol::Stationary => {
                let options = StationaryOptions {
                    target_half_width: a.target_half_width(),
                    max_path_steps: a.max_path_steps(),
                    start_spread_rad: a.start_spread_deg().to_radians(),
                    burn_in_s: a.burn_in_s(),
                };
                let c = &prepared.closure;
                let run = run_stationary(
                    &template,
                    model,
                    filter,
                    &TimeScales {
                        beta1_per_s: self.ship().beta1_per_s(),
                        upright_growth_rate_per_s: c.upright_growth_rate_per_s,
                        steady_growth_rate_per_s: c.growth_rate_per_s,
                        steady_e_x1_sq_rad2: c.e_x1_sq_rad2,
                    },
                    &options,
                    Some(progress),
                )?;
                Ok(MonteCarloRun {
                    model: model.clone(),
                    ensemble: run.ensemble,
                    burn_in_s: run.burn_in_s,
                    stationarity: Some(run.verdict),
                })
            }
        }
    }

    /// The PDF, the rates and the summary of one sea state from its Monte Carlo.
    fn summarise(
        &self,
        index: usize,
        state: &SeaStateSpec,
        prepared: Prepared,
        run: MonteCarloRun,
    ) -> Result<SeaStateResult, AssessError> {
        let a = self.analysis();
        let Prepared { fit, closure } = prepared;
        let mc = &run.ensemble;
        let raw = mc.raw_roll_moments();
        let pdf = FittedPdf::fit(PdfFamily::Type2, &raw, &[1.0; 6]).ok();
        let thresholds = threshold_results(
            mc,
            a.thresholds_deg(),
            a.duration_s(),
            a.exposure_h(),
            pdf.as_ref(),
        )?;
        let e_x1_sq = e_x1_sq_interval(mc);
        Ok(SeaStateResult {
            sea_state: index,
            kind: state.kind().name().into(),
            hs: state.hs_m(),
            tp: state.tp_s(),
            t01: state.t01_s(),
            probability: state.probability(),
            filter: FilterSummary {
                alpha: fit.filter.alpha().to_vec(),
                k: fit.filter.k(),
                relative_l2_error: fit.relative_l2_error,
                at_stability_margin: fit.margin.at_bound,
            },
            monte_carlo: MonteCarloSummary {
                protocol: a.protocol(),
                realisations: mc.paths.len(),
                duration_s: a.duration_s(),
                burn_in_s: run.burn_in_s,
                e_x1_sq_rad2: raw[1],
                e_x1_sq_95: e_x1_sq.map(|m| m.bounds_at_least(0.0)),
                kurtosis: mc.roll_kurtosis(),
                kurtosis_95: kurtosis_interval(mc).map(|m| m.bounds_at_least(1.0)),
                stationarity: run.stationarity.clone(),
                halves_difference_rad2: halves_difference(mc)
                    .map(|d| [d.estimate, d.bounds()[0], d.bounds()[1]]),
                closure_within_interval: within_monte_carlo(
                    closure.e_x1_sq_rad2,
                    e_x1_sq,
                    run.stationarity.as_ref(),
                ),
            },
            averaging: averaging_summary(
                &run.model,
                &fit.filter,
                e_x1_sq,
                run.stationarity.as_ref(),
            ),
            closure,
            pdf_type2: pdf.as_ref().map(|f| PdfSummary {
                d: f.d,
                objective: f.objective,
            }),
            thresholds,
            histogram: run.ensemble.histogram,
            pdf,
        })
    }
}

/// Per threshold: raw entries and their rate, the declustered clusters with the extremal
/// index and the over-dispersed cluster rate, the risk over `exposure_h` from the cluster rate,
/// the tail rate of a GPD fitted to the cluster peaks over the lowest threshold, and the PDF's
/// exceedance probability.
fn threshold_results(
    mc: &RollEnsembleResult,
    thresholds_deg: &[f64],
    duration_s: f64,
    exposure_h: f64,
    pdf: Option<&FittedPdf>,
) -> Result<Vec<ThresholdResult>, AssessError> {
    let hours_per_path = duration_s / 3600.0;
    let hours = mc.paths.len() as f64 * hours_per_path;
    let tail = tail_fit(mc, thresholds_deg, hours);
    let lowest = thresholds_deg.iter().copied().fold(f64::INFINITY, f64::min);
    let risk = |rate| probability_of_exceedance(rate, exposure_h);
    thresholds_deg
        .iter()
        .enumerate()
        .map(|(j, deg)| {
            let entries = mc.entries(j);
            let per_path: Vec<usize> = mc.paths.iter().map(|p| p.clusters[j]).collect();
            let rate = PathCountRate::from_path_counts(&per_path, hours_per_path, CONFIDENCE)?;
            let tail_rate = tail
                .as_ref()
                .filter(|_| *deg > lowest)
                .and_then(|t| t.rate_interval(deg.to_radians(), CONFIDENCE).ok());
            Ok(ThresholdResult {
                threshold_deg: *deg,
                mc_entries: entries,
                entry_rate_per_h: entries as f64 / hours,
                clusters: rate.events,
                extremal_index: (entries > 0).then(|| rate.events as f64 / entries as f64),
                rate_per_h: rate.rate_per_h,
                rate_95: [rate.lower_per_h, rate.upper_per_h],
                dispersion: rate.dispersion,
                risk_over_exposure: risk(rate.rate_per_h)?,
                risk_95: [risk(rate.lower_per_h)?, risk(rate.upper_per_h)?],
                tail_rate_per_h: tail_rate.as_ref().map(|t| t.rate_per_h),
                tail_rate_95: tail_rate.as_ref().map(|t| [t.lower_per_h, t.upper_per_h]),
                pdf_exceedance: pdf.and_then(|f| f.exceedance(deg.to_radians()).ok()),
            })
        })
        .collect()
}

/// The GPD fitted to the cluster peaks over the lowest threshold, when there are enough.
fn tail_fit(
    mc: &RollEnsembleResult,
    thresholds_deg: &[f64],
    hours: f64,
) -> Option<PeaksOverThreshold> {
    let (j, u_deg) = thresholds_deg
        .iter()
        .copied()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    let peaks: Vec<f64> = mc
        .paths
        .iter()
        .flat_map(|p| p.cluster_peaks_rad.iter().copied())
        .collect();
    let per_path: Vec<usize> = mc.paths.iter().map(|p| p.clusters[j]).collect();
    PeaksOverThreshold::fit(&peaks, u_deg.to_radians(), hours, Some(&per_path)).ok()
}

/// The path-steps the sea states' Monte Carlos took (realisations × (burn-in + duration) /
/// dt each).
fn path_steps_taken(sea_states: &[SeaStateResult]) -> f64 {
    sea_states
        .iter()
        .map(|s| {
            let m = &s.monte_carlo;
            m.realisations as f64 * (m.burn_in_s + m.duration_s) / P2_DT_S
        })
        .sum()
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
    // + 0.0: the sum of no terms is −0.0, which would print as "-0".
    let failed: f64 = failures.iter().map(|f| f.probability).sum::<f64>() + 0.0;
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

/// Whether a fast method's E[X1²] `value` agrees with the stationary Monte Carlo: inside its
/// interval where it rolls, at most its upper bound where it decayed to upright (what is left
/// of the start); absent without a stationary verdict (p2's protocol carries its start, and a
/// Monte Carlo that is not stationary is no reference).
fn within_monte_carlo(
    value: Option<f64>,
    mc: Option<pararoll_numeric::MeanInterval>,
    verdict: Option<&Stationarity>,
) -> Option<bool> {
    let (v, m) = (value?, mc?);
    match verdict? {
        Stationarity::Stationary => Some((v - m.estimate).abs() <= m.half_width),
        Stationarity::Upright => Some(v <= m.estimate + m.half_width),
        Stationarity::NotStationary { .. } => None,
    }
}

/// The stationary roll by stochastic averaging, against the Monte Carlo's interval `mc` and
/// its `verdict` (see [`within_monte_carlo`]).
fn averaging_summary(
    model: &RollModel,
    filter: &pararoll_filter::LinearFilter,
    mc: Option<pararoll_numeric::MeanInterval>,
    verdict: Option<&Stationarity>,
) -> AveragingSummary {
    let within = |e: f64| within_monte_carlo(Some(e), mc, verdict);
    match StochasticAveraging::new(model, filter).and_then(|a| a.stationary()) {
        Ok(AveragedRoll::Upright {
            lyapunov_exponent_per_s,
        }) => AveragingSummary {
            state: "upright".into(),
            e_x1_sq_rad2: Some(0.0),
            lyapunov_exponent_per_s: Some(lyapunov_exponent_per_s),
            within_interval: within(0.0),
        },
        Ok(AveragedRoll::Rolling {
            mean_square_rad2,
            lyapunov_exponent_per_s,
            ..
        }) => AveragingSummary {
            state: "rolling".into(),
            e_x1_sq_rad2: Some(mean_square_rad2),
            lyapunov_exponent_per_s: Some(lyapunov_exponent_per_s),
            within_interval: within(mean_square_rad2),
        },
        Err(e) => AveragingSummary {
            state: e.to_string(),
            e_x1_sq_rad2: None,
            lyapunov_exponent_per_s: None,
            within_interval: None,
        },
    }
}

/// A sea state's Monte Carlo under either protocol, with the model it ran.
struct MonteCarloRun {
    model: RollModel,
    ensemble: RollEnsembleResult,
    burn_in_s: f64,
    stationarity: Option<Stationarity>,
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
    let found = ship.roll_filter_coefficients(filter).and_then(|c| {
        c.consistent_steady_state(
            order,
            START_ROLL_DEG.to_radians().powi(2),
            &SteadyStateOptions::default(),
        )
    });
    match found {
        Ok((sys, st)) => ClosureSummary {
            order,
            equations: sys.len(),
            upright_growth_rate_per_s: sys.moment_position(&[(0, 2)]).and_then(|i| {
                st.roots
                    .iter()
                    .find(|r| r.moments[i].abs() < 1e-12)
                    .map(|r| r.largest_growth_rate_per_s)
            }),
            growth_rate_per_s: match st.source {
                SteadySource::Root(i) => Some(st.roots[i].largest_growth_rate_per_s),
                _ => None,
            },
            stable_root: matches!(st.source, SteadySource::Root(_)),
            state: match st.source {
                SteadySource::Root(_) => "stable root".to_owned(),
                SteadySource::StationaryTransient => format!(
                    "stationary transient, no stable root ({})",
                    st.notes.join("; ")
                ),
            },
            e_x1_sq_rad2: sys.moment_position(&[(0, 2)]).map(|i| st.moments[i]),
        },
        Err(e) => ClosureSummary {
            order,
            equations: up_to_order(8, order).len(),
            stable_root: false,
            state: e.to_string(),
            e_x1_sq_rad2: None,
            upright_growth_rate_per_s: None,
            growth_rate_per_s: None,
        },
    }
}
