//! p2 Tables 4–6, Monte Carlo columns: the roll + filter model simulated by superposition
//! (RK4, dt = 0.02 s) and as the 8-state SDE (Euler–Maruyama, dt = 0.001 s), 100 one-hour
//! realisations each (quick: 10), roll starting at 5°, with the C11-class hull from the DTC's
//! real lines; and p2 Figs 12,
//! 13, 15 and 16, drawn from the same ensembles.

use pararoll_assess::{RollEnsemble, RollHistogram};
use pararoll_filter::LinearFilter;
use pararoll_integrate::{
    Ensemble, RawPowers, Rk4Path, RunningMoments, SignalMoments, StateMoments, TimeGrid, run_path,
};
use pararoll_plot::{LineChart, Series};
use pararoll_risk::{FitObjective, FittedPdf, PdfFamily};
use pararoll_ship::{DrivenRoll, GmVariation, Restoring, RollModel};
use pararoll_spectra::Discretisation;
use pararoll_synth::{AmplitudeRule, FftGrid, Superposition};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::closure_cases::{TABLE_MOMENT_UNITS, TABLE_MOMENTS};
use crate::figures::p2_shared::{p2_filter, p2_filter_fn004, p2_restoring};
use crate::report::{Report, Status};
use crate::shared_results::RollMoments;
use crate::study::Damping;
use pararoll_assess::INTERVAL_CONFIDENCE;
use pararoll_numeric::{jackknife_interval, mean_interval};

const DURATION_S: f64 = 3600.0;
/// Spacing of the roll trace kept from realisation 0 of the SDE for Fig 12, s.
const TRACE_DT_S: f64 = 1.0;

/// One realisation: the six time averages and, for realisation 0 of the SDE, the roll trace
/// every [`TRACE_DT_S`] in rad.
pub(crate) struct Run {
    averages: [f64; 6],
    trace: Vec<f64>,
    /// Σ X1ᵏ over the samples, k = 0…6 (k = 0 counts them).
    powers: [f64; 7],
}

/// An ensemble's realisations in index order and the histogram of X1 over all of them.
pub(crate) struct Runs {
    per: Vec<Run>,
    histogram: RollHistogram,
}

/// E[X1²], E[X1⁴] and the kurtosis of an ensemble with their 95 % intervals from the
/// realisations as independent units (pararoll-numeric's Student-t interval of a mean, and
/// its jackknife for the kurtosis): the intervals `assess` gives, by the same code.
pub(crate) fn roll_moments(all: &Runs) -> anyhow::Result<RollMoments> {
    let runs = &all.per;
    let r = runs.len();
    let per = |k: usize| -> Vec<f64> { runs.iter().map(|x| x.powers[k] / x.powers[0]).collect() };
    let (e2, e4) = (per(2), per(4));
    let too_few = || {
        anyhow::anyhow!(
            "no 95 % interval from {r} realisation(s): it needs at least 2, each with finite moments"
        )
    };
    let interval = |v: &[f64]| {
        mean_interval(v, INTERVAL_CONFIDENCE)
            .map(|m| (m.estimate, m.half_width))
            .ok_or_else(too_few)
    };
    let (s2, s4) = (e2.iter().sum::<f64>(), e4.iter().sum::<f64>());
    let kurtosis = jackknife_interval(r, INTERVAL_CONFIDENCE, |left_out| {
        let (n, a, b) = match left_out {
            None => (r as f64, s2, s4),
            Some(i) => ((r - 1) as f64, s2 - e2[i], s4 - e4[i]),
        };
        (b / n) / (a / n).powi(2)
    })
    .ok_or_else(too_few)?;
    Ok(RollMoments {
        ex2: interval(&e2)?,
        ex4: interval(&e4)?,
        kurtosis: (kurtosis.estimate, kurtosis.half_width),
        realisations: r,
        histogram: all.histogram.clone(),
    })
}

/// E[X1ᵏ], k = 1…6, over all samples of all realisations.
fn raw_moments(all: &Runs) -> Vec<f64> {
    let runs = &all.per;
    let count: f64 = runs.iter().map(|r| r.powers[0]).sum();
    (1..7)
        .map(|k| runs.iter().map(|r| r.powers[k]).sum::<f64>() / count)
        .collect()
}

/// Per realisation: time averages of X1, X1², X2, X2², X3, X3² over the hour.
fn averages(m: [&RunningMoments; 3]) -> [f64; 6] {
    [
        m[0].mean(),
        m[0].second_moment(),
        m[1].mean(),
        m[1].second_moment(),
        m[2].mean(),
        m[2].second_moment(),
    ]
}

/// Mean over realisations of each time average and the half-width of its 95 % interval,
/// the realisations the independent units (pararoll-numeric's Student-t interval).
fn ensemble(per: &[Run]) -> anyhow::Result<[(f64, f64); 6]> {
    let mut out = [(0.0, 0.0); 6];
    for (i, o) in out.iter_mut().enumerate() {
        let units: Vec<f64> = per.iter().map(|p| p.averages[i]).collect();
        let m = mean_interval(&units, INTERVAL_CONFIDENCE).ok_or_else(|| {
            anyhow::anyhow!(
                "no 95 % interval from {} realisation(s): it needs at least 2, each with finite averages",
                per.len()
            )
        })?;
        *o = (m.estimate, m.half_width);
    }
    Ok(out)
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

fn superposition_runs<S: pararoll_spectra::Spectrum>(
    model: &RollModel,
    effective: &S,
    realisations: usize,
    seed: u64,
) -> anyhow::Result<Runs> {
    let dt = 0.02;
    let grid_dt = 0.5 * dt;
    let grid = FftGrid::for_record(DURATION_S, grid_dt)?;
    let n = (DURATION_S / grid_dt) as usize + 2;
    let bins = Discretisation::equal_energy(effective, 1000)?;
    let results = Ensemble { realisations, seed }.run(
        |_, rng| -> anyhow::Result<(Run, RollHistogram)> {
            let wave = Superposition::new(&bins, AmplitudeRule::Fixed, rng).snapped_to(&grid);
            let y = wave.sample_fft(0.0, &grid, n.min(grid.samples()))?;
            let sys = DrivenRoll {
                model,
                excitation: |t: f64| y[((t / grid_dt).round() as usize).min(y.len() - 1)],
            };
            let steps = (DURATION_S / dt) as usize;
            let grid = TimeGrid::from_steps(steps, dt, 1)?;
            let mut observed = (
                StateMoments::new(0),
                StateMoments::new(1),
                SignalMoments::new(&sys.excitation),
                RollHistogram::default(),
                RawPowers::<7>::new(0),
            );
            run_path(
                &mut Rk4Path::new(&sys, dt)?,
                [5f64.to_radians(), 0.0],
                &grid,
                &mut observed,
            );
            let (roll, rate, wave, histogram, powers) = observed;
            let m = [roll.moments(), rate.moments(), wave.moments()];
            Ok((
                Run {
                    averages: averages(m),
                    trace: Vec::new(),
                    powers: powers.sums(),
                },
                histogram,
            ))
        },
        None,
    );
    let mut runs = Runs {
        per: Vec::with_capacity(realisations),
        histogram: RollHistogram::default(),
    };
    for r in results {
        let (run, h) = r?;
        runs.histogram.merge(&h);
        runs.per.push(run);
    }
    Ok(runs)
}

/// The 8-state SDE through the product's ensemble (pararoll-assess): p2's set-up, observed
/// every 0.02 s, realisation 0's roll kept every [`TRACE_DT_S`].
pub(crate) fn sde_runs(
    model: &RollModel,
    filter: &LinearFilter,
    realisations: usize,
    seed: u64,
) -> anyhow::Result<Runs> {
    let ensemble = RollEnsemble {
        trace_every: Some((TRACE_DT_S / 0.001).round() as usize),
        ..RollEnsemble::p2(realisations, DURATION_S, seed)
    };
    let result = ensemble.run(model, filter, None)?;
    let per = result
        .paths
        .into_iter()
        .map(|p| Run {
            averages: averages(p.moments.each_ref()),
            trace: p.trace,
            powers: p.roll_powers,
        })
        .collect();
    Ok(Runs {
        per,
        histogram: result.histogram,
    })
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
        let moments = ensemble(&sde.per)?;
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
            levels.push((format!("{id} {kind}"), ensemble(&runs.per)?[1].0 / paper));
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
    let template = RollEnsemble::p2(realisations, DURATION_S, 43);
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
            "superposition and SDE Monte Carlo with the C11-class hull (the C11's Cb, the DTC's sections); E[X1²] against p2's: {listed}"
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
    kinds: [(&str, &Runs); 2],
) -> anyhow::Result<()> {
    for (kind, runs) in kinds {
        for (i, (mean, half)) in ensemble(&runs.per)?.iter().enumerate() {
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
    simulated: &[(Runs, Runs, f64)],
) -> anyhow::Result<()> {
    if let Some((sup, sde, variance)) = simulated.first() {
        roll_trace_figure(ctx, report, &sde.per[0].trace)?;
        roll_pdf_figure(ctx, report, sup, sde, *variance)?;
        let type2_better = fitted_pdf_figure(
            ctx,
            report,
            "p2-fig15",
            "0",
            &sde.histogram,
            &raw_moments(sde),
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
            &raw_moments(sde),
            *variance,
            &[PdfFamily::Type2],
            "SDE moments",
        )?;
    }
    Ok(())
}

/// p2 Figs 14–16: PDFs of type 1 (eq 25) and type 2 (eq 26) fitted to raw moments of X1
/// (orders 1–6), beside the SDE histogram. Returns whether type 2 lies closer to the histogram
/// than type 1 (p2's finding), when both are drawn.
#[allow(clippy::too_many_arguments)]
pub(crate) fn fitted_pdf_figure(
    ctx: &Context,
    report: &mut Report,
    id: &str,
    froude: &str,
    histogram: &RollHistogram,
    raw: &[f64],
    variance_rad2: f64,
    families: &[PdfFamily],
    moments_from: &str,
) -> anyhow::Result<Option<bool>> {
    let sd_deg = variance_rad2.max(0.0).sqrt().to_degrees();
    let half = (4.0 * sd_deg).max(0.5);
    let bars = histogram.density_per_deg(half, 80);
    let x: Vec<f64> = bars.iter().map(|p| p.0).collect();
    let mut table = CsvTable::new()
        .column("roll_deg", x.clone())
        .column("pdf_sde_per_deg", bars.iter().map(|p| p.1).collect());
    let mut series = vec![Series::line("SDE histogram", bars.clone())];
    let width = bars.get(1).map_or(2.0 * half, |b| b.0 - bars[0].0);
    let mut notes = Vec::new();
    let mut distances = Vec::new();
    for family in families {
        let curve = FamilyCurve::fit(*family, raw, &x, &bars, width)?;
        distances.push((curve.name, curve.l1));
        notes.push(format!(
            "{}: L1 distance to the histogram {:.3}, fit objective {:.2e}",
            curve.name, curve.l1, curve.objective
        ));
        table = table.column(format!("pdf_{}_per_deg", curve.name), curve.per_deg.clone());
        series.push(Series::line(
            format!("{} fitted to {moments_from}", curve.name),
            x.iter().copied().zip(curve.per_deg).collect(),
        ));
    }
    table.write(&ctx.data_path(id))?;
    LineChart {
        title: format!(
            "p2 Fig {}: PDFs fitted to {moments_from}, Fn = {froude} (C11-class hull)",
            &id[6..]
        ),
        x_label: "roll angle [deg]".to_owned(),
        y_label: "probability density [1/deg]".to_owned(),
        series,
    }
    .render_pdf_panels(&ctx.figure_stem(id))?;
    // The section opens before its quotes, so that their rows land in this figure's table.
    report
        .section(id, &format!("p2 Figure {} — PDFs fitted to the {moments_from}, Fn = {froude}", &id[6..]))
        .text(&format!(
            "The families of p2 eq 25 (type 1) and eq 26 (type 2) fitted (risk crate) with p2's objective Σ|J_n| of eqs 27–28 in raw moments (rad; the standardised variant, J_n of x/√E[X²], is `FitObjective::Standardised`) to E[X1ᵏ], k = 1…6, of the {moments_from}, drawn over the histogram of all samples of the Fn = {froude} SDE ensemble of the Table 4 section. {}.{}",
            notes.join("; "),
            which_type_fits_better(&distances)
        ))
        .figure(id);
    let l1 = |name: &str| distances.iter().find(|d| d.0 == name).map(|d| d.1);
    let type2_better = l1("type1").zip(l1("type2")).map(|(a, b)| b < a);
    for (name, l1) in distances {
        report.quote(
            &format!("{}.{name}.l1_vs_sde", id.replace('-', ".")),
            &format!("L1 distance between the {name} PDF and the SDE histogram"),
            "—",
            None,
            l1,
        )?;
    }
    Ok(type2_better)
}

/// One family's PDF fitted to the raw moments, on the histogram's bars.
struct FamilyCurve {
    name: &'static str,
    /// The density at the bars' centres, 1/deg.
    per_deg: Vec<f64>,
    /// Σ |f − histogram| × bar width.
    l1: f64,
    objective: f64,
}

impl FamilyCurve {
    /// `family` fitted to `raw` (E[X1ᵏ], k = 1…6) with p2's objective, evaluated at the bar
    /// centres `x` (deg), and its L1 distance to the histogram `bars` of width `width` (deg).
    fn fit(
        family: PdfFamily,
        raw: &[f64],
        x: &[f64],
        bars: &[(f64, f64)],
        width: f64,
    ) -> anyhow::Result<Self> {
        let name = match family {
            PdfFamily::Type1 => "type1",
            PdfFamily::Type2 => "type2",
        };
        let fit = FittedPdf::fit_with(family, raw, &[1.0; 6], FitObjective::P2Raw)?;
        let per_deg: Vec<f64> = x
            .iter()
            .map(|d| fit.density(d.to_radians()) * std::f64::consts::PI / 180.0)
            .collect();
        let l1: f64 = per_deg
            .iter()
            .zip(bars)
            .map(|(f, b)| (f - b.1).abs() * width)
            .sum();
        Ok(Self {
            name,
            per_deg,
            l1,
            objective: fit.objective,
        })
    }
}

/// Whether p2's finding, that type 2 fits the roll PDF better than type 1, holds on these
/// L1 distances to the histogram (empty when only one type is drawn).
fn which_type_fits_better(distances: &[(&str, f64)]) -> String {
    let l1 = |name: &str| distances.iter().find(|d| d.0 == name).map(|d| d.1);
    match (l1("type1"), l1("type2")) {
        (Some(a), Some(b)) if b < a => format!(
            " p2 finds that type 2 fits better than type 1; on our numbers it holds here (L1 {b:.3} against {a:.3})."
        ),
        (Some(a), Some(b)) => format!(
            " p2 finds that type 2 fits better than type 1; on our numbers it does not hold here (type 2's L1 {b:.3} against type 1's {a:.3})."
        ),
        _ => String::new(),
    }
}

/// p2 Fig 12: roll of realisation 0 of the SDE at Fn = 0 over the hour.
fn roll_trace_figure(ctx: &Context, report: &mut Report, trace: &[f64]) -> anyhow::Result<()> {
    let id = "p2-fig12";
    let t: Vec<f64> = (1..=trace.len()).map(|i| i as f64 * TRACE_DT_S).collect();
    let deg: Vec<f64> = trace.iter().map(|x| x.to_degrees()).collect();
    CsvTable::new()
        .column("t_s", t.clone())
        .column("roll_deg", deg.clone())
        .write(&ctx.data_path(id))?;
    LineChart {
        title: "p2 Fig 12: roll from the 8-state SDE, Fn = 0 (C11-class hull, real lines)"
            .to_owned(),
        x_label: "t [s]".to_owned(),
        y_label: "roll angle [deg]".to_owned(),
        series: vec![Series::line(
            "SDE, realisation 0",
            t.into_iter().zip(deg.iter().copied()).collect(),
        )],
    }
    .render(&ctx.figure_stem(id))?;
    let last_half = &deg[deg.len() / 2..];
    let max_late = last_half.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    report
        .section(id, "p2 Figure 12 — roll time series from the SDE")
        .text(&format!(
            "Realisation 0 of the Fn = 0 SDE ensemble of the Table 4 section (Euler–Maruyama at 0.001 s), kept every {TRACE_DT_S} s. As in p2, roll builds up in groups of large oscillations at half the encounter frequency of the GM variation, and dies away between them."
        ))
        .figure(id);
    report.quote(
        "p2.fig12.max_abs_roll_deg_second_half",
        "largest absolute roll over the second half hour of realisation 0",
        "deg",
        None,
        max_late,
    )?;
    Ok(())
}

/// What the kurtosis of each route says about the shape of its roll PDF, with its 95 %
/// interval (jackknife over realisations): above 3 heavy-tailed and sharply peaked as p2
/// describes, below 3 lighter-tailed than a Gaussian, within the interval of 3 Gaussian-like;
/// and whether every route is heavy-tailed.
fn tail_shape(routes: &[(&str, &Runs)]) -> anyhow::Result<(String, bool)> {
    let mut heavy = true;
    let mut parts = Vec::new();
    for (name, runs) in routes {
        let (k, half) = roll_moments(runs)?.kurtosis;
        heavy &= k - half > 3.0;
        let reading = if k - half > 3.0 {
            "heavier-tailed and more sharply peaked than a Gaussian, as p2 describes"
        } else if k + half < 3.0 {
            "lighter-tailed than a Gaussian (the bounded roll of a sustained parametric state), not p2's sharply peaked shape"
        } else {
            "not distinguishable from a Gaussian's 3"
        };
        parts.push(format!("{name} kurtosis {k:.2} ± {half:.2}: {reading}"));
    }
    Ok((format!("Here: {}.", parts.join("; ")), heavy))
}

/// p2 Fig 13: PDF of X1 from the SDE and from superposition, with the Gaussian of the SDE's
/// variance.
fn roll_pdf_figure(
    ctx: &Context,
    report: &mut Report,
    sup_runs: &Runs,
    sde_runs: &Runs,
    variance_rad2: f64,
) -> anyhow::Result<()> {
    let id = "p2-fig13";
    let (sup, sde) = (&sup_runs.histogram, &sde_runs.histogram);
    let (shape, heavy) = tail_shape(&[("SDE", sde_runs), ("superposition", sup_runs)])?;
    let sd_deg = variance_rad2.max(0.0).sqrt().to_degrees();
    let half = (4.0 * sd_deg).max(0.5);
    let a = sde.density_per_deg(half, 80);
    let b = sup.density_per_deg(half, 80);
    let width = if a.len() > 1 {
        a[1].0 - a[0].0
    } else {
        2.0 * half
    };
    let l1: f64 = a
        .iter()
        .zip(&b)
        .map(|(p, q)| (p.1 - q.1).abs() * width)
        .sum();
    let gaussian: Vec<f64> = a
        .iter()
        .map(|(x, _)| pararoll_numeric::normal_density(*x, sd_deg.max(1e-12)))
        .collect();
    let x: Vec<f64> = a.iter().map(|p| p.0).collect();
    CsvTable::new()
        .column("roll_deg", x.clone())
        .column("pdf_sde_per_deg", a.iter().map(|p| p.1).collect())
        .column("pdf_superposition_per_deg", b.iter().map(|p| p.1).collect())
        .column("pdf_gaussian_per_deg", gaussian.clone())
        .write(&ctx.data_path(id))?;
    LineChart {
        title: "p2 Fig 13: PDF of roll, SDE and superposition, Fn = 0 (C11-class hull, real lines)"
            .to_owned(),
        x_label: "roll angle [deg]".to_owned(),
        y_label: "probability density [1/deg]".to_owned(),
        series: vec![
            Series::line("SDE", a.clone()),
            Series::line("superposition", b.clone()),
            Series::line(
                "Gaussian, SDE variance",
                x.into_iter().zip(gaussian).collect(),
            ),
        ],
    }
    .render_pdf_panels(&ctx.figure_stem(id))?;
    report
        .section(id, "p2 Figure 13 — PDF of roll, SDE against superposition")
        .text(&format!(
            "Histograms of X1 sampled every 0.02 s over every hour of the Table 4 (Fn = 0) ensembles, in 80 bars over ±4 standard deviations, with the Gaussian of the SDE's variance. p2 compares the PDFs of a parametrically rolling ship and finds them non-Gaussian, sharply peaked with heavy tails. {shape} The L1 distance between the two histograms is {l1:.3} (0 = identical, 2 = disjoint)."
        ))
        .figure(id);
    if variance_rad2 > 1f64.to_radians().powi(2) && !heavy {
        report.set_status(
            id,
            Status::Partial(format!(
                "the SDE and superposition roll PDFs agree (L1 distance {l1:.3}), but not in p2's sharply peaked, heavy-tailed shape: {}", shape.trim_start_matches("Here: ")
            )),
        )?;
    }
    report.quote(
        "p2.fig13.l1_sde_vs_superposition",
        "L1 distance between the SDE and superposition roll histograms",
        "",
        None,
        l1,
    )?;
    Ok(())
}
