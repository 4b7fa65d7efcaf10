//! p2 Tables 4–6, Monte Carlo columns: the roll + filter model simulated by superposition
//! (RK4, dt = 0.02 s) and as the 8-state SDE (Euler–Maruyama, dt = 0.001 s), 100 one-hour
//! realisations each (quick: 10), roll starting at 5°, with the C11-class hull from the DTC's
//! real lines; and p2 Figs 12,
//! 13, 15 and 16, drawn from the same ensembles.

use pararoll_assess::{
    RollEnsembleParams, RollEnsembleResult, SuperpositionWave, e_x1_sq_interval, kurtosis_interval,
    roll_power_interval, time_average_intervals,
};
use pararoll_filter::LinearFilter;
use pararoll_risk::PdfFamily;
use pararoll_ship::{GmVariation, Restoring, RollModel};

use crate::context::Context;
use crate::figures::closure_cases::{TABLE_MOMENT_UNITS, TABLE_MOMENTS};
use crate::figures::p2_roll_pdfs::{fitted_pdf_figure, roll_pdf_figure, roll_trace_figure};
use crate::figures::p2_shared::{p2_filter, p2_filter_fn004, p2_restoring};
use crate::report::{Report, Status};
use crate::shared_results::RollMoments;
use crate::study::Damping;
use pararoll_numeric::MeanInterval;

const DURATION_S: f64 = 3600.0;
/// Spacing of the roll trace kept from realisation 0 of the SDE for Fig 12, s.
pub(crate) const TRACE_DT_S: f64 = 1.0;

/// E[X1²], E[X1⁴] and the kurtosis of an ensemble with their 95 % intervals from the
/// realisations as independent units: the intervals `assess` gives, by the same functions
/// (pararoll-assess's ensemble statistics).
pub(crate) fn roll_moments(all: &RollEnsembleResult) -> anyhow::Result<RollMoments> {
    let r = all.paths.len();
    let too_few = || {
        anyhow::anyhow!(
            "no 95 % interval from {r} realisation(s): it needs at least 2, each with finite moments"
        )
    };
    let pair = |m: MeanInterval| (m.estimate, m.half_width);
    Ok(RollMoments {
        ex2: pair(e_x1_sq_interval(all).ok_or_else(too_few)?),
        ex4: pair(roll_power_interval(all, 4).ok_or_else(too_few)?),
        kurtosis: pair(kurtosis_interval(all).ok_or_else(too_few)?),
        realisations: r,
        histogram: all.histogram.clone(),
    })
}

/// The six rows of p2 Tables 4–6 (E[X1], E[X1²], E[X2], E[X2²], E[X3], E[X3²]): the mean over
/// realisations of each time average and the half-width of its 95 % interval.
fn table_rows(e: &RollEnsembleResult) -> anyhow::Result<[(f64, f64); 6]> {
    let rows = time_average_intervals(e).ok_or_else(|| {
        anyhow::anyhow!(
            "no 95 % interval from {} realisation(s): it needs at least 2, each with finite averages",
            e.paths.len()
        )
    })?;
    Ok(rows.map(|m| (m.estimate, m.half_width)))
}

/// The roll model of p2 eq 18 for the C11-class hull with p2's `damping` and roll period.
pub(crate) fn model(ctx: &Context, damping: Damping) -> anyhow::Result<RollModel> {
    let restoring = p2_restoring(ctx)?;
    let gamma: [f64; 5] = std::array::from_fn(|i| restoring.gz_fit.coefficients[i]);
    Ok(RollModel::new(
        damping.beta1_per_s,
        damping.beta3_s_per_rad2,
        ctx.p2.omega0_rad_s(),
        restoring.ship.particulars().gm_m,
        Restoring::OddPolynomial(gamma),
        GmVariation::Polynomial(restoring.dgm_fit.coefficients.clone()),
    )?)
}

/// The superposition column through the product's ensemble (pararoll-assess): p2's set-up
/// with the filter replaced by a record of 1000 equal-energy components per realisation, RK4
/// at dt = 0.02 s, observed every step.
fn superposition_runs<S: pararoll_spectra::Spectrum>(
    model: &RollModel,
    effective: &S,
    realisations: usize,
    seed: u64,
) -> anyhow::Result<RollEnsembleResult> {
    let ensemble = RollEnsembleParams {
        dt_s: 0.02,
        record_every: 1,
        ..RollEnsembleParams::p2(realisations, DURATION_S, seed)
    }
    .check()?;
    let wave = SuperpositionWave::equal_energy(effective, 1000)?;
    Ok(ensemble.run_superposition(model, &wave, None)?)
}

/// The 8-state SDE through the product's ensemble (pararoll-assess): p2's set-up, observed
/// every 0.02 s, realisation 0's roll kept every [`TRACE_DT_S`].
pub(crate) fn sde_runs(
    model: &RollModel,
    filter: &LinearFilter,
    realisations: usize,
    seed: u64,
) -> anyhow::Result<RollEnsembleResult> {
    let ensemble = RollEnsembleParams {
        trace_every: Some((TRACE_DT_S / 0.001).round() as usize),
        ..RollEnsembleParams::p2(realisations, DURATION_S, seed)
    }
    .check()?;
    Ok(ensemble.run(model, filter, None)?)
}

/// Tables 4 (Fn = 0) and 6 (Fn = 0.04), superposition and SDE columns.
pub fn tables(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let p2 = p2_filter(ctx)?;
    let realisations = ctx.realisations(100, 10);
    let fn004 = p2_filter_fn004(ctx)?;
    report.section("p2-table4", "p2 Tables 4–6 — Monte Carlo moments (C11-class hull, real lines)").text(&format!(
        "p2's source text prints the E[X1] row of Table 4 twice, once garbled (−2.00e-1, 1.10e-1); the clean copy, −2.00e-5 and 1.10e-5 (the SDE value confirmed by Table 5), is quoted. The roll model of p2 eq 18 with the γ and ρ of the C11-class hull from the DTC's real lines (Figs 4 and 9) and p2's damping, roll starting at 5°. Superposition: the effective wave by 1000 equal-energy components on the record's FFT grid, RK4 at dt = 0.02 s. SDE: the 8-state system of p2 eq 20 by Euler–Maruyama at dt = 0.001 s, the filter started from its stationary distribution. Each moment is the time average over the hour, averaged over {realisations} realisations (p2: 100), ± the half-width of its 95 % interval. The roll is parametric: it builds up from the waves and is sustained by the GM variation, as in p2. Our hull has the C11's Cb ({}) but the DTC's sections, so its ΔGM curve is not the C11's (which is not public) and the level of E[X1²] need not match p2's; it is quoted as measured, never tuned. The status is judged from the level: E[X1²] within a factor {LEVEL_FACTOR} of p2's in every column (a factor {:.2} in r.m.s. roll) is a reproduction with a stand-in, beyond it only a partial one.",
        ctx.p2.c11.cb,
        LEVEL_FACTOR.sqrt()
    ));
    let mut levels = Vec::with_capacity(4);
    let mut rolling = true;
    let mut simulated = Vec::with_capacity(2);
    for (id, fn_key, table, damping, filter, spectrum_encounter) in [
        (
            "table4",
            "fn0",
            "table4_Fn0.00",
            ctx.p2.damping_fn0,
            &p2.fit.filter,
            false,
        ),
        (
            "table6",
            "fn004",
            "table6_Fn0.04",
            ctx.p2.damping_fn004,
            &fn004.fit.filter,
            true,
        ),
    ] {
        let m = model(ctx, damping)?;
        let sup = if spectrum_encounter {
            superposition_runs(&m, &fn004.encounter, realisations, 41)?
        } else {
            superposition_runs(&m, &p2.effective, realisations, 40)?
        };
        let sde = sde_runs(&m, filter, realisations, 42)?;
        let moments = table_rows(&sde)?;
        let variance = moments[1].0 - moments[0].0.powi(2);
        if id == "table4" {
            rolling = judge_parametric_roll(report, variance)?;
            stationary_column(ctx, report, &m, filter, realisations)?;
        }
        ctx.p2_monte_carlo
            .lock()
            .map_err(|_| anyhow::anyhow!("Monte Carlo cache poisoned"))?
            .insert(fn_key.to_owned(), roll_moments(&sde)?);
        quote_runs(
            ctx,
            report,
            [id, fn_key, table],
            [("superposition", &sup), ("sde", &sde)],
        )?;
        for (kind, runs) in [("superposition", &sup), ("sde", &sde)] {
            let paper = ctx.reference.p2(&format!("/{table}/{kind}/E[X1^2]"))?;
            levels.push((format!("{id} {kind}"), table_rows(runs)?[1].0 / paper));
        }
        simulated.push((sup, sde, variance));
    }
    if rolling {
        judge_level(report, &levels)?;
    }
    monte_carlo_figures(ctx, report, &simulated)
}

/// Table 4's SDE column again under the stationary protocol (docs/assess.md): a 0.5° random
/// start, a burn-in of 5 × 2/β1, paths doubled from `realisations` until the 95 % half-width
/// of E[X1²] is 10 %; beside p2's protocol, whose 5° start is in its statistics.
fn stationary_column(
    ctx: &Context,
    report: &mut Report,
    model: &RollModel,
    filter: &LinearFilter,
    realisations: usize,
) -> anyhow::Result<()> {
    let template = RollEnsembleParams::p2(realisations, DURATION_S, 43).check()?;
    let run = pararoll_assess::run_stationary(
        &template,
        model,
        filter,
        &pararoll_assess::TimeScales {
            beta1_per_s: ctx.p2.damping_fn0.beta1_per_s,
            ..Default::default()
        },
        &pararoll_assess::StationaryOptions::default(),
        None,
    )?;
    let paper = ctx.reference.p2("/table4_Fn0.00/sde/E[X1^2]").ok();
    if let Some(m) = run.e_x1_sq {
        report.quote(
            "p2.table4.stationary.E[X1^2]",
            "E[X1^2], SDE, stationary protocol (ours)",
            "rad²",
            paper,
            m.estimate,
        )?;
        report.quote(
            "p2.table4.stationary.E[X1^2].ci95",
            "half-width of its 95 % interval from the paths",
            "rad²",
            None,
            m.half_width,
        )?;
    }
    report.quote(
        "p2.table4.stationary.paths",
        "paths it ran",
        "—",
        None,
        run.ensemble.paths.len() as f64,
    )?;
    report.quote(
        "p2.table4.stationary.burn_in_s",
        "its burn-in",
        "s",
        None,
        run.burn_in_s,
    )?;
    report.text_on_last(&format!(
        "The SDE column again under the stationary protocol (docs/assess.md: a 0.5° random start, {:.0} s of burn-in, {} paths of 1 h, the 95 % half-width of E[X1²] targeted at 10 %): verdict {:?}. p2's protocol above starts at 5° (p2 §4.2) and samples from the first step.",
        run.burn_in_s,
        run.ensemble.paths.len(),
        run.verdict
    ))
}

/// The factor within which our E[X1²] must lie of p2's, in every Monte Carlo column, for
/// Tables 4–6 to count as reproduced with a stand-in (the hull's sections are the DTC's).
const LEVEL_FACTOR: f64 = 1.5;

/// The status of the Monte Carlo columns from their level: (column, ours / p2's E[X1²]).
fn judge_level(report: &mut Report, levels: &[(String, f64)]) -> anyhow::Result<()> {
    let listed = levels
        .iter()
        .map(|(what, r)| format!("{what} {:.0} %", 100.0 * r))
        .collect::<Vec<_>>()
        .join(", ");
    let within = levels
        .iter()
        .all(|(_, r)| *r <= LEVEL_FACTOR && *r >= 1.0 / LEVEL_FACTOR);
    let status = if within {
        Status::StandIn(format!(
            "superposition and SDE Monte Carlo with the C11-class hull (the C11's Cb, the DTC's sections; the hull checked against the physics it stands in for in Table 3's row); E[X1²] against p2's: {listed}"
        ))
    } else {
        Status::Partial(format!(
            "E[X1²] is off p2's by more than a factor {LEVEL_FACTOR} ({listed}): the level is not reproduced"
        ))
    };
    report.set_status("p2-table4", status)
}

/// Judged from the result: with r.m.s. roll under 1° the ship has not rolled parametrically
/// (what remains is the decay of the initial 5°), and the items that show the roll say so.
/// Returns whether it rolled.
fn judge_parametric_roll(report: &mut Report, variance_rad2: f64) -> anyhow::Result<bool> {
    let rolling = variance_rad2 > 1f64.to_radians().powi(2);
    if !rolling {
        let why = format!(
            "no parametric roll: the SDE's roll variance is {variance_rad2:.1e} rad² (r.m.s. under 1°)"
        );
        for item in ["p2-table4", "p2-fig12", "p2-fig13", "p2-fig15", "p2-fig16"] {
            report.set_status(item, Status::NotReproduced(why.clone()))?;
        }
    }
    Ok(rolling)
}

/// The six ensemble moments of each kind with their 95 % half-widths, beside the paper's
/// column of `table`; `[id, fn_key, table]` name the summary keys, the case and the reference.
fn quote_runs(
    ctx: &Context,
    report: &mut Report,
    [id, fn_key, table]: [&str; 3],
    kinds: [(&str, &RollEnsembleResult); 2],
) -> anyhow::Result<()> {
    for (kind, runs) in kinds {
        for (i, (mean, half)) in table_rows(runs)?.iter().enumerate() {
            let name = TABLE_MOMENTS[i].0;
            let unit = TABLE_MOMENT_UNITS[i];
            let key = format!("p2.{id}.{kind}.{name}");
            let paper = ctx.reference.p2(&format!("/{table}/{kind}/{name}")).ok();
            report.quote(
                &key,
                &format!("{name}, {kind}, {fn_key}"),
                unit,
                paper,
                *mean,
            )?;
            report.quote(
                &format!("{key}.ci95"),
                &format!("half-width of the 95 % interval of {name}"),
                unit,
                None,
                *half,
            )?;
        }
    }
    Ok(())
}

/// Figs 12, 13 and 15 from the Fn = 0 ensembles and Fig 16 from the Fn = 0.04 SDE ensemble;
/// `simulated` holds (superposition, SDE, SDE roll variance in rad²) for each.
fn monte_carlo_figures(
    ctx: &Context,
    report: &mut Report,
    simulated: &[(RollEnsembleResult, RollEnsembleResult, f64)],
) -> anyhow::Result<()> {
    if let Some((sup, sde, variance)) = simulated.first() {
        roll_trace_figure(ctx, report, &sde.paths[0].trace)?;
        roll_pdf_figure(ctx, report, sup, sde, *variance)?;
        let type2_better = fitted_pdf_figure(
            ctx,
            report,
            "p2-fig15",
            "0",
            &sde.histogram,
            &sde.raw_roll_moments(),
            *variance,
            &[PdfFamily::Type1, PdfFamily::Type2],
            "SDE moments",
        )?;
        if type2_better == Some(false) && *variance > 1f64.to_radians().powi(2) {
            report.set_status(
                "p2-fig15",
                Status::Partial("type 1 and type 2 PDFs fitted to the SDE moments; p2's finding that type 2 fits better does not hold on our numbers (L1 distances in the section)".to_owned()),
            )?;
        }
    }
    if let Some((_, sde, variance)) = simulated.get(1) {
        fitted_pdf_figure(
            ctx,
            report,
            "p2-fig16",
            "0.04",
            &sde.histogram,
            &sde.raw_roll_moments(),
            *variance,
            &[PdfFamily::Type2],
            "SDE moments",
        )?;
    }
    Ok(())
}
