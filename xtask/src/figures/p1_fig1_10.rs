//! p1 Figure 1.10: risk of roll beyond 20° against wind speed for PM seas, from simulations
//! that stop at 20° or after 10 h: p1's spring-pendulum and the 1-DOF roll with the hull's
//! own GM variation, both for the C11-class hull from the DTC's real lines.

use pararoll_assess::SpringPendulumVessel;
use pararoll_integrate::Ensemble;
use pararoll_integrate::{BlowUp, FirstPassage, PathEnd, PathStep, Rk4Path, TimeGrid, run_path};
use pararoll_risk::{
    RateEstimate, WaitingTime, paper_corrected_rate, paper_corrected_risk,
    probability_of_exceedance,
};
use pararoll_ship::{DrivenRoll, ForcedSpringPendulum};
use pararoll_spectra::{Discretisation, GrimEffectiveWave, PiersonMoskowitz};
use pararoll_synth::{AmplitudeRule, FftGrid, Superposition};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p1_vessel::{describe, roll_model_for_p1, stand_in};
use crate::figures::p2_shared::p2_restoring;
use crate::report::{Report, Status};
use pararoll_plot::{LineChart, Series};

/// p1's wind speeds (16–24 m/s) and, below them, 8–15 m/s, by 0.5 m/s from 12 m/s: the
/// onset lies near U10 = 13 m/s (H1/3 ≈ 2.4 m), so a trend can only show, or be ruled out,
/// across it.
const WIND_SPEEDS_M_S: [f64; 16] = [
    8.0, 9.0, 10.0, 11.0, 12.0, 12.5, 13.0, 13.5, 14.0, 14.5, 15.0, 16.0, 18.0, 20.0, 22.0, 24.0,
];
const MAX_DURATION_H: f64 = 10.0;
const THRESHOLD_DEG: f64 = 20.0;
/// Output grid of the wave force (the RK4 step is twice it, so half steps fall on the grid).
const FORCE_DT_S: f64 = 0.1;

/// Which model a row belongs to.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Model {
    /// p1's heave–roll spring-pendulum (eq 1.5), heave forced through the hull's FK force.
    SpringPendulum,
    /// 1-DOF roll (p2 eq 18) with the hull's own GM variation under Grim's effective wave.
    Roll1Dof,
}

/// Waiting time to the first |roll| ≥ threshold (or a blown-up state) of `model` from `x0`,
/// observed every step `h` by the library's runner, censored at [`MAX_DURATION_H`].
fn first_passage<const N: usize>(
    model: &mut impl PathStep<N>,
    x0: [f64; N],
    roll: usize,
    h: f64,
) -> anyhow::Result<WaitingTime> {
    let steps = (MAX_DURATION_H * 3600.0 / h) as usize - 1;
    let grid = TimeGrid::from_steps(steps, h, 1)?;
    let mut observed = (
        BlowUp::non_finite(),
        FirstPassage::stopping(roll, THRESHOLD_DEG.to_radians()),
    );
    Ok(match run_path(model, x0, &grid, &mut observed) {
        PathEnd::Stopped { t_s, .. } => WaitingTime {
            duration_h: t_s / 3600.0,
            event: true,
        },
        PathEnd::Completed => WaitingTime {
            duration_h: MAX_DURATION_H,
            event: false,
        },
    })
}

/// Fig 1.10.
pub fn risk_against_wind(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p1-fig1.10";
    let v = stand_in(ctx)?;
    let sims = ctx.realisations(100, 10);
    let rows = simulate_wind_speeds(ctx, &v, sims)?;
    let added_by_model = risk_figure(ctx, id, &rows, sims)?;
    let added_text: Vec<String> = added_by_model
        .iter()
        .map(|(label, a)| format!("{a} for the {label}"))
        .collect();
    report
        .section(id, "p1 Figure 1.10 — risk of roll beyond 20° against wind speed (two models of the C11-class hull)")
        .text(&format!(
            "{} Beside it, in the same seas (the same random components), the 1-DOF roll of p2 eq 18 with the same hull's own restoring: its calm GZ fit and its ΔGM curve over ±10 m of effective elevation (a table, held beyond), driven by Grim's effective wave for Lpp in head seas at zero speed, with p2's damping at Fn = 0, from 1° roll. For each wind speed, {sims} simulations (p1: 100; `--quick` fewer), each with its own random PM spectrum (500 frequencies from S/σ², fixed amplitudes; the forcing on the 0.1 s FFT grid) from 0.01 m heave and 1° roll, stopped when the roll exceeds {THRESHOLD_DEG}° or after {MAX_DURATION_H} h (RK4, 0.2 s). Risk over {MAX_DURATION_H} h exposure by p1 eq 1.31 from the censored-exponential MLE with its exact 95 % interval, and by p1's own correction (rate minus one event per {MAX_DURATION_H} h, plus the smallest observed event fraction: {}). Whatever comes out is reported; nothing is tuned.",
            describe(&v),
            added_text.join(", ")
        ))
        .figure(id);
    quote_rows(report, &rows)?;
    judge(report, id, &rows, sims)
}

/// One model at one wind speed: the model, U10 (m/s), the censored MLE of the rate, p1's
/// corrected rate (1/h) and the number of simulations that reached the threshold.
type WindRow = (Model, f64, RateEstimate, f64, usize);

/// `sims` simulations of both models at each wind speed, in the same random seas.
fn simulate_wind_speeds(
    ctx: &Context,
    v: &SpringPendulumVessel,
    sims: usize,
) -> anyhow::Result<Vec<WindRow>> {
    let roll = roll_model_for_p1(ctx)?;
    let lpp = p2_restoring(ctx)?.ship.perpendiculars().lpp_m();
    let n = (MAX_DURATION_H * 3600.0 / FORCE_DT_S) as usize;
    let grid = FftGrid::for_record(MAX_DURATION_H * 3600.0, FORCE_DT_S)?;
    let h = 2.0 * FORCE_DT_S;
    let mut rows = Vec::new();
    for (w, &u10) in WIND_SPEEDS_M_S.iter().enumerate() {
        let sea = PiersonMoskowitz::from_wind(u10)?;
        let grim = GrimEffectiveWave::new(sea, lpp, std::f64::consts::PI)?;
        let runs = Ensemble {
            realisations: sims,
            seed: 10_000 * w as u64,
        }
        .run(
            |_, rng| -> anyhow::Result<[WaitingTime; 2]> {
                // A different random spectrum per simulation (p1 §1.5.6): 500 random frequencies.
                let bins = Discretisation::random_frequencies(&sea, 500, rng)?;
                let wave = Superposition::new(&bins, AmplitudeRule::Fixed, rng).snapped_to(&grid);
                let force = wave
                    .filtered(|om| v.heave_transfer_n_per_m(om) / v.heave_mass_kg())?
                    .sample_fft(0.0, &grid, n)?;
                let floor = |t: f64| force[((t / FORCE_DT_S).round() as usize).min(n - 1)];
                let pendulum = ForcedSpringPendulum {
                    model: v.model(),
                    floor_acceleration: floor,
                };
                let a = first_passage(
                    &mut Rk4Path::new(&pendulum, h)?,
                    [0.01, 0.0, 1f64.to_radians(), 0.0],
                    2,
                    h,
                )?;
                let y = wave
                    .filtered(|om| grim.transfer(om))?
                    .sample_fft(0.0, &grid, n)?;
                let driven = DrivenRoll {
                    model: &roll,
                    excitation: |t: f64| y[((t / FORCE_DT_S).round() as usize).min(n - 1)],
                };
                let b = first_passage(
                    &mut Rk4Path::new(&driven, h)?,
                    [1f64.to_radians(), 0.0],
                    0,
                    h,
                )?;
                Ok([a, b])
            },
            None,
        )
        .into_iter()
        .collect::<anyhow::Result<Vec<_>>>()?;
        for (k, model) in [(0, Model::SpringPendulum), (1, Model::Roll1Dof)] {
            let obs: Vec<WaitingTime> = runs.iter().map(|r| r[k]).collect();
            let est = RateEstimate::censored_mle(&obs, 0.95)?;
            let events = obs.iter().filter(|o| o.event).count();
            rows.push((
                model,
                u10,
                est,
                paper_corrected_rate(&obs, MAX_DURATION_H)?,
                events,
            ));
        }
    }
    Ok(rows)
}

/// The risk curves of both models (censored MLE with its upper bound, and p1's correction)
/// against wind speed; returns the event fraction p1's correction adds, by model.
fn risk_figure(
    ctx: &Context,
    id: &str,
    rows: &[WindRow],
    sims: usize,
) -> anyhow::Result<Vec<(&'static str, f64)>> {
    let mut sections: Vec<(Model, &str, &str)> = vec![
        (
            Model::SpringPendulum,
            "spring_pendulum",
            "spring-pendulum (p1 eq 1.5)",
        ),
        (
            Model::Roll1Dof,
            "roll_1dof",
            "1-DOF roll with the hull's GM variation (p2 eq 18)",
        ),
    ];
    let mut table = CsvTable::new().column("u10_m_s", WIND_SPEEDS_M_S.to_vec());
    let mut series = Vec::new();
    let mut added_by_model = Vec::new();
    for (model, key, label) in sections.drain(..) {
        let these: Vec<_> = rows.iter().filter(|r| r.0 == model).collect();
        // p1 adds the smallest observed fraction of events (over the wind speeds with any).
        let min_fraction = these
            .iter()
            .filter(|r| r.4 > 0)
            .map(|r| r.4 as f64 / sims as f64)
            .fold(f64::INFINITY, f64::min);
        let added = if min_fraction.is_finite() {
            min_fraction
        } else {
            0.0
        };
        added_by_model.push((label, added));
        let [mle, lower, upper, corrected] = risk_curves(&these, added)?;
        let zip = |v: &[f64]| {
            WIND_SPEEDS_M_S
                .iter()
                .copied()
                .zip(v.iter().copied())
                .collect()
        };
        series.push(Series::line(format!("{label}: censored MLE"), zip(&mle)));
        series.push(Series::line(
            format!("{label}: upper 95 % bound"),
            zip(&upper),
        ));
        series.push(Series::line(
            format!("{label}: p1's correction"),
            zip(&corrected),
        ));
        table = table
            .column(format!("{key}_risk_mle"), mle)
            .column(format!("{key}_risk_mle_lower95"), lower)
            .column(format!("{key}_risk_mle_upper95"), upper)
            .column(format!("{key}_risk_p1_correction"), corrected);
    }
    table.write(&ctx.data_path(id))?;
    LineChart {
        title: format!("p1 Fig 1.10: risk of roll > 20° within {MAX_DURATION_H} h, C11-class hull"),
        x_label: "U10 [m/s]".to_owned(),
        y_label: "risk".to_owned(),
        series,
    }
    .render(&ctx.figure_stem(id))?;
    Ok(added_by_model)
}

/// Risk over [`MAX_DURATION_H`] by wind speed for one model's rows: the censored MLE, its
/// lower and upper 95 % bounds, and p1's correction adding the event fraction `added`.
fn risk_curves(these: &[&WindRow], added: f64) -> anyhow::Result<[Vec<f64>; 4]> {
    let risk = |rate: f64| probability_of_exceedance(rate, MAX_DURATION_H);
    let mle: Vec<f64> = these
        .iter()
        .map(|r| risk(r.2.rate_per_h))
        .collect::<Result<_, _>>()?;
    let lower: Vec<f64> = these
        .iter()
        .map(|r| risk(r.2.lower_per_h))
        .collect::<Result<_, _>>()?;
    let upper: Vec<f64> = these
        .iter()
        .map(|r| risk(r.2.upper_per_h))
        .collect::<Result<_, _>>()?;
    let corrected: Vec<f64> = these
        .iter()
        .map(|r| paper_corrected_risk(r.3, MAX_DURATION_H, added))
        .collect::<Result<_, _>>()?;
    Ok([mle, lower, upper, corrected])
}

/// Events, MLE rate and its upper bound for each model and wind speed.
fn quote_rows(report: &mut Report, rows: &[WindRow]) -> anyhow::Result<()> {
    for (model, u10, est, _, events) in rows {
        let key = match model {
            Model::SpringPendulum => format!("p1.fig1.10.u10_{u10}"),
            Model::Roll1Dof => format!("p1.fig1.10.roll_1dof.u10_{u10}"),
        };
        let what = match model {
            Model::SpringPendulum => "spring-pendulum",
            Model::Roll1Dof => "1-DOF roll",
        };
        report.quote(
            &format!("{key}.events"),
            &format!("{what} simulations reaching 20° at U10 = {u10} m/s"),
            "—",
            None,
            *events as f64,
        )?;
        report.quote(
            &format!("{key}.rate_per_h"),
            &format!("{what}: MLE rate at U10 = {u10} m/s"),
            "1/h",
            None,
            est.rate_per_h,
        )?;
        report.quote(
            &format!("{key}.rate_upper_per_h"),
            &format!("{what}: upper 95 % bound of the rate at U10 = {u10} m/s"),
            "1/h",
            None,
            est.upper_per_h,
        )?;
    }
    Ok(())
}

/// The status, judged from the events: none at all, or a jump from none to all between two
/// neighbouring wind speeds with nothing in between, is "not reproduced" (no trend to compare);
/// a rise through intermediate fractions is a partial reproduction of p1's trend.
fn judge(report: &mut Report, id: &str, rows: &[WindRow], sims: usize) -> anyhow::Result<()> {
    let any_events = rows.iter().any(|r| r.4 > 0);
    let events_of = |m: Model| rows.iter().filter(|r| r.0 == m).map(|r| r.4).sum::<usize>();
    let (spring, one_dof) = (events_of(Model::SpringPendulum), events_of(Model::Roll1Dof));
    let total = sims * WIND_SPEEDS_M_S.len();
    let trends: Vec<String> = [
        (Model::SpringPendulum, "p1's spring-pendulum"),
        (Model::Roll1Dof, "the 1-DOF roll"),
    ]
    .into_iter()
    .filter_map(|(m, label)| trend(rows, m, sims).map(|t| format!("{label}: {t}")))
    .collect();
    let counts = format!(
        "{one_dof} of {total} runs of the 1-DOF roll with the hull's GM variation and {spring} of {total} runs of p1's spring-pendulum reach {THRESHOLD_DEG}° within {MAX_DURATION_H} h over U10 = {}–{} m/s",
        WIND_SPEEDS_M_S[0],
        WIND_SPEEDS_M_S[WIND_SPEEDS_M_S.len() - 1]
    );
    let status = if !any_events {
        Status::NotReproduced(format!(
            "no simulation of either model of the C11-class hull reaches {THRESHOLD_DEG}° within {MAX_DURATION_H} h at any wind speed, so the risk is 0 with only an upper bound, where p1's rises with wind speed"
        ))
    } else if trends.is_empty() {
        Status::NotReproduced(format!(
            "no trend: {counts}, and in each model the fraction jumps from none to all (or stays at one of them) with at most one wind speed in between, where p1's risk rises gradually with wind speed"
        ))
    } else {
        Status::Partial(format!(
            "C11-class hull from real lines, two models in the same seas: {counts}; the risk rises with wind speed through intermediate values ({}); p1's vessel data are not public, so only the trend compares",
            trends.join("; ")
        ))
    };
    report.set_status(id, status)
}

/// A rising trend of one model's event fraction, if it shows one: at least two wind speeds
/// with some but not all runs reaching the threshold, and more events at the highest speed
/// than at the lowest. Returns the fractions as text.
fn trend(rows: &[WindRow], model: Model, sims: usize) -> Option<String> {
    let fractions: Vec<(f64, usize)> = rows
        .iter()
        .filter(|r| r.0 == model)
        .map(|r| (r.1, r.4))
        .collect();
    let intermediate = fractions.iter().filter(|f| f.1 > 0 && f.1 < sims).count();
    let rising = fractions.last()?.1 > fractions.first()?.1;
    (intermediate >= 2 && rising).then(|| {
        fractions
            .iter()
            .map(|(u, e)| format!("{u}: {e}/{sims}"))
            .collect::<Vec<_>>()
            .join(", ")
    })
}
