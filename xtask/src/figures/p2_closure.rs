//! p2 Tables 5–7 and Figs 10, 11, 18: moment equations of the roll + filter system (p2 eq 20)
//! with cumulant-neglect closure of order 2, 3 (p2) and 4 (ours), for the C11-class hull from
//! the DTC's real lines.

use std::collections::HashMap;
use std::f64::consts::PI;
use std::time::Instant;

use anyhow::Context as _;
use pararoll_closure::{
    ClosedMomentSystem, RollFilterCoefficients, Transient, cumulants_from_moments,
    moments_from_cumulants,
};
use pararoll_filter::{FitOptions, LinearFilter, fit_filter};
use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, Ittc};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_shared::{p2_filter, p2_restoring};
use crate::report::{Report, Status};
use pararoll_cli::chart::{LineChart, Series};

/// The moments the tables print: E[X1], E[X1²], E[X2], E[X2²], E[X3], E[X3²].
pub const TABLE_MOMENTS: [(&str, [u8; 3]); 6] = [
    ("E[X1]", [1, 0, 0]),
    ("E[X1^2]", [2, 0, 0]),
    ("E[X2]", [0, 1, 0]),
    ("E[X2^2]", [0, 2, 0]),
    ("E[X3]", [0, 0, 1]),
    ("E[X3^2]", [0, 0, 2]),
];

/// One closure solve.
#[derive(Debug, Clone)]
pub struct Case {
    /// Equations.
    pub equations: usize,
    /// Higher moments computed per evaluation.
    pub higher: usize,
    /// The six table moments.
    pub moments: [f64; 6],
    /// Whether Newton converged (otherwise the moments are the time average).
    pub newton: bool,
    /// Remaining relative oscillation of the transient over its averaging window (0 without a transient).
    pub oscillation: f64,
    /// Wall time to generate and solve, s.
    pub seconds: f64,
    /// Negative variances or a non-PSD covariance found.
    pub suspect: bool,
    /// Sampled transient (times, selected moment series) when one was run.
    pub transient: Option<(Vec<f64>, Vec<[f64; 6]>)>,
    /// The full solution, for lifting to the next order.
    state: Vec<f64>,
    indices: Vec<Vec<u8>>,
}

/// All closure cases, keyed by (Froude label, filter label, K).
#[derive(Debug, Default)]
pub struct ClosureResults {
    /// The cases.
    pub cases: HashMap<(String, String, usize), Case>,
}

fn select(sys: &ClosedMomentSystem, m: &[f64]) -> [f64; 6] {
    std::array::from_fn(|i| {
        let mut e = vec![0u8; 8];
        e[..3].copy_from_slice(&TABLE_MOMENTS[i].1);
        sys.position(&e).map_or(f64::NAN, |p| m[p])
    })
}

fn lift(from: &Case, to: &ClosedMomentSystem) -> Vec<f64> {
    let low: HashMap<Vec<u8>, f64> = from
        .indices
        .iter()
        .cloned()
        .zip(from.state.iter().copied())
        .collect();
    let kappa = cumulants_from_moments(&from.indices, &low);
    let m = moments_from_cumulants(to.indices(), &kappa);
    to.indices().iter().map(|c| m[c]).collect()
}

/// Gaussian initial moments: zero means, roll variance (5°)², the filter block at its exact
/// stationary covariance, a 0.1 correlation between roll and the effective wave (a seed: with
/// none, the subspace E[X1 X_j] = 0 is invariant and the roll variance can only decay),
/// every cumulant above 2 zero.
fn initial_moments(sys: &ClosedMomentSystem, filter: &LinearFilter) -> anyhow::Result<Vec<f64>> {
    let roll_variance = 5f64.to_radians().powi(2);
    let p = filter.stationary_covariance()?;
    let mut cov = nalgebra::DMatrix::<f64>::zeros(8, 8);
    cov[(0, 0)] = roll_variance;
    cov.view_mut((2, 2), (6, 6)).copy_from(&p);
    let seed = 0.1 * (roll_variance * p[(0, 0)]).sqrt();
    cov[(0, 2)] = seed;
    cov[(2, 0)] = seed;
    Ok(sys.gaussian_moments(&[0.0; 8], &cov)?)
}

fn solve(
    coefficients: &RollFilterCoefficients,
    filter: &LinearFilter,
    k: usize,
    start: Option<&Case>,
    transient_s: Option<f64>,
) -> anyhow::Result<Case> {
    let t0 = Instant::now();
    let sys = ClosedMomentSystem::new(&coefficients.sde()?, k)?;
    let initial = initial_moments(&sys, filter)?;
    let mut guess = match start {
        Some(c) => lift(c, &sys),
        None => initial.clone(),
    };
    let mut oscillation = 0.0;
    let mut transient = None;
    if let Some(t_end) = transient_s {
        let tr: Transient = sys.transient(&initial, 0.01, t_end, 100)?;
        let (avg, osc) = tr.average_from(0.7 * t_end);
        oscillation = osc;
        guess = avg;
        transient = Some((
            tr.times_s.clone(),
            tr.states.iter().map(|s| select(&sys, s)).collect(),
        ));
    }
    let (state, newton) = match sys.steady_newton(&guess) {
        Ok((m, _)) if !sys.diagnose(&m).covariance_not_psd => (m, true),
        _ => (guess, false),
    };
    let d = sys.diagnose(&state);
    Ok(Case {
        equations: sys.len(),
        higher: sys.higher_moments(),
        moments: select(&sys, &state),
        newton,
        oscillation,
        seconds: t0.elapsed().as_secs_f64(),
        suspect: !d.negative_variances.is_empty() || d.covariance_not_psd,
        transient,
        state,
        indices: sys.indices().to_vec(),
    })
}

/// Computes every case once.
pub fn closure_results(ctx: &Context) -> anyhow::Result<&ClosureResults> {
    if let Some(r) = ctx.p2_closure.get() {
        return Ok(r);
    }
    let p2 = p2_filter(ctx)?;
    let restoring = p2_restoring(ctx)?;
    let r = &ctx.reference;
    let gamma: [f64; 5] = std::array::from_fn(|i| restoring.gz_fit.coefficients[i]);
    let coefficients = |beta1: f64, f: &LinearFilter| RollFilterCoefficients {
        beta1,
        beta3: 4.25,
        omega0: 2.0 * PI / 25.1,
        gm_m: restoring.ship.particulars().gm_m,
        gamma,
        rho: restoring.dgm_fit.coefficients.clone(),
        alpha: f.alpha().to_vec(),
        k: f.k(),
    };
    // Fn = 0.04 in head seas: U = Fn √(gL), the effective wave in encounter frequency.
    let speed = 0.04 * (9.81f64 * 262.0).sqrt();
    let sea = Ittc::new(r.p2("/sea_state/H13_m")?, r.p2("/sea_state/T01_s")?)?;
    let encounter = EncounterSpectrum::new(GrimEffectiveWave::new(sea, 262.0, PI)?, speed, PI)?;
    let fit_004 = fit_filter(&encounter, FitOptions::new(6))?;
    let transient_s = if ctx.quick { 600.0 } else { 3000.0 };
    let mut out = ClosureResults::default();
    let runs: [(&str, &str, f64, &LinearFilter); 3] = [
        (
            "fn0",
            "ours",
            r.p2("/damping/Fn_0.00/beta1")?,
            &p2.fit.filter,
        ),
        ("fn0", "paper", r.p2("/damping/Fn_0.00/beta1")?, &p2.paper),
        (
            "fn004",
            "ours",
            r.p2("/damping/Fn_0.04/beta1")?,
            &fit_004.filter,
        ),
    ];
    for (fn_label, filter_label, beta1, filter) in runs {
        let c = coefficients(beta1, filter);
        let k2 = solve(&c, filter, 2, None, Some(transient_s))?;
        let k3 = solve(
            &c,
            filter,
            3,
            Some(&k2),
            Some(if ctx.quick { 200.0 } else { transient_s }),
        )?;
        let k4 = solve(&c, filter, 4, Some(&k3), None)?;
        for (k, case) in [(2, k2), (3, k3), (4, k4)] {
            out.cases
                .insert((fn_label.to_owned(), filter_label.to_owned(), k), case);
        }
    }
    let _ = ctx.p2_closure.set(out);
    ctx.p2_closure.get().context("closure cache")
}

const NOTE: &str = "The roll model is p2 eq 18 with the C11-class hull's γ (odd 9th-order GZ fit) and ρ \
    (12th-order ΔGM fit), ω0 = 2π/25.1 s, GM = 1.965 m and p2's damping (β1 = 3.64e-3 at Fn = 0, \
    2.14e-3 at Fn = 0.04; β3 = 4.25), coupled with the 6th-order filter into p2 eq 20. Moments \
    up to order K evolve by RK4 (dt = 0.01 s as p2) from Gaussian initial moments: roll \
    variance (5°)², the filter at its stationary covariance, zero means, and a 0.1 correlation \
    between roll and the effective wave as a seed (without one, the roll moments can only \
    decay). p2 starts every moment at 0.01; for our system those numbers are not a \
    covariance, and they blow up within 7 s. The steady \
    state is Newton's solution started from the time average of the last 30 % of the \
    transient (K = 4: from the K = 3 solution with 4th cumulants zero). Differences from p2 \
    may come from the hull (the DTC's lines scaled to the C11, fuller than the C11); the rows \
    with p2's own Table 1 filter show the filter's share.";

/// Below this roll variance (rad²; 0.06° r.m.s.) a closure state is the upright one.
const UPRIGHT_RAD2: f64 = 1e-6;

/// Marks `id` not reproduced when `case` sits at the upright state (or is suspect) although
/// the Monte Carlo of the same model rolls.
fn judge(report: &mut Report, id: &str, what: &str, case: &Case) -> anyhow::Result<()> {
    let v = case.moments[1];
    if !(v > UPRIGHT_RAD2) || case.suspect {
        report.set_status(
            id,
            Status::NotReproduced(format!(
                "{what} ends at the upright state (E[X1²] = {v:.1e} rad²{}) while the Monte Carlo of the same model rolls parametrically (Table 4 section)",
                if case.suspect { ", with a negative variance or a covariance that is not PSD" } else { "" }
            )),
        )?;
    }
    Ok(())
}

fn quote_case(
    report: &mut Report,
    prefix: &str,
    case: &Case,
    paper: &dyn Fn(&str) -> Option<f64>,
) -> anyhow::Result<()> {
    for (i, (name, _)) in TABLE_MOMENTS.iter().enumerate() {
        report.quote(
            &format!("{prefix}.{name}"),
            &format!(
                "{name} ({})",
                if case.newton {
                    "Newton"
                } else {
                    "time average"
                }
            ),
            "rad, rad/s, m",
            paper(name),
            case.moments[i],
        )?;
    }
    report.quote(
        &format!("{prefix}.equations"),
        "number of moment equations",
        "—",
        None,
        case.equations as f64,
    )?;
    report.quote(
        &format!("{prefix}.solve_ms"),
        "generation and solution time",
        "ms",
        None,
        1e3 * case.seconds,
    )?;
    report.quote(
        &format!("{prefix}.newton_converged"),
        "1 if Newton converged",
        "—",
        None,
        f64::from(u8::from(case.newton)),
    )?;
    report.quote(
        &format!("{prefix}.suspect"),
        "1 if a variance is negative or the covariance is not PSD",
        "—",
        None,
        f64::from(u8::from(case.suspect)),
    )?;
    Ok(())
}

/// Table 5 (Fn = 0) and Table 6 (Fn = 0.04), 2nd-order closure column.
pub fn tables_5_6(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let r = &ctx.reference;
    // The hull's GM modulation against the 1-DOF threshold: the Monte Carlo rolls, the closure?
    let restoring = p2_restoring(ctx)?;
    let records = crate::figures::p2_shared::effective_wave_records(ctx)?;
    let g = pararoll_synth::NonMemoryTransform::polynomial(
        std::iter::once(0.0)
            .chain(restoring.dgm_fit.coefficients.iter().copied())
            .collect(),
    )?;
    let dgm: Vec<f64> = records
        .sde
        .iter()
        .flatten()
        .map(|y| g.apply(y.clamp(-6.0, 6.0)))
        .collect();
    let dgm_sd = pararoll_synth::SampleMoments::of(&dgm)?.variance.sqrt();
    let modulation = dgm_sd / restoring.ship.particulars().gm_m;
    let threshold = 4.0 * 0.5 * r.p2("/damping/Fn_0.00/beta1")? / (2.0 * PI / 25.1);
    let why = format!(
        "The C11-class hull's ΔGM curve (real lines, ρ1 = {:.3} m/m) gives an r.m.s. GM \
         modulation of {:.1} % of GM in the SDE records, {} the 1-DOF threshold \
         4μ/ω0 = {:.1} % for p2's damping, and the Monte Carlo ensembles roll parametrically \
         (Table 4). The cumulant-neglect closure rows below are what the closure finds from \
         the start described; where they sit at the upright state while the Monte Carlo rolls, \
         the closure has missed the phenomenon, and those items are marked not reproduced.",
        restoring.dgm_fit.coefficients[0],
        100.0 * modulation,
        if modulation > threshold {
            "above"
        } else {
            "below"
        },
        100.0 * threshold
    );
    report
        .section(
            "p2-closure-note",
            "p2 §4 — GM modulation of the C11-class hull against the parametric threshold",
        )
        .text(&why);
    report.quote(
        "p2.closure.dgm_rms_over_gm",
        "r.m.s. ΔGM/GM of the C11-class hull in the SDE records",
        "—",
        None,
        modulation,
    )?;
    report.quote(
        "p2.closure.one_dof_threshold",
        "1-DOF threshold 4μ/ω0 at Fn = 0",
        "—",
        None,
        threshold,
    )?;
    for (id, fn_label, table, title) in [
        (
            "p2-table5",
            "fn0",
            "table5_Fn0.00",
            "p2 Table 5 — 2nd-order closure, Fn = 0",
        ),
        (
            "p2-table6",
            "fn004",
            "table6_Fn0.04",
            "p2 Table 6 — 2nd-order closure, Fn = 0.04",
        ),
    ] {
        let case = &res.cases[&(fn_label.to_owned(), "ours".to_owned(), 2)];
        if fn_label == "fn0" {
            judge(report, "p2-table5", "the 2nd-order closure", case)?;
        }
        report.section(id, title).text(NOTE).text(&format!(
            "2nd-order closure (Gaussian): {} equations, {} higher moments per evaluation; remaining oscillation of the transient over its window {:.2e}. The SDE (Monte Carlo) columns come with the end-to-end issue.",
            case.equations, case.higher, case.oscillation
        ));
        let key = id.replace('-', ".");
        quote_case(report, &format!("{key}.closure2"), case, &|name| {
            r.p2(&format!("/{table}/closure2/{name}")).ok()
        })?;
        if fn_label == "fn0" {
            let paper_case = &res.cases[&(fn_label.to_owned(), "paper".to_owned(), 2)];
            quote_case(
                report,
                &format!("{key}.closure2_paper_filter"),
                paper_case,
                &|name| r.p2(&format!("/{table}/closure2/{name}")).ok(),
            )?;
        }
    }
    Ok(())
}

/// Table 7 (3rd order) and our 4th order.
pub fn table_7(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let r = &ctx.reference;
    report
        .section(
            "p2-table7",
            "p2 Table 7 — 3rd-order closure, and our 4th order",
        )
        .text(NOTE);
    for (fn_label, fn_key) in [("fn0", "Fn_0.00"), ("fn004", "Fn_0.04")] {
        let c3 = &res.cases[&(fn_label.to_owned(), "ours".to_owned(), 3)];
        if fn_label == "fn0" {
            judge(report, "p2-table7", "the 3rd-order closure", c3)?;
        }
        quote_case(
            report,
            &format!("p2.table7.closure3.{fn_label}"),
            c3,
            &|name| r.p2(&format!("/table7_closure3/{fn_key}/{name}")).ok(),
        )?;
        let c4 = &res.cases[&(fn_label.to_owned(), "ours".to_owned(), 4)];
        quote_case(report, &format!("p2.closure4.{fn_label}"), c4, &|_| None)?;
    }
    let c3p = &res.cases[&("fn0".to_owned(), "paper".to_owned(), 3)];
    quote_case(
        report,
        "p2.table7.closure3_paper_filter.fn0",
        c3p,
        &|name| r.p2(&format!("/table7_closure3/Fn_0.00/{name}")).ok(),
    )?;
    let c4p = &res.cases[&("fn0".to_owned(), "paper".to_owned(), 4)];
    quote_case(report, "p2.closure4_paper_filter.fn0", c4p, &|_| None)?;
    Ok(())
}

fn transient_figure(
    ctx: &Context,
    report: &mut Report,
    id: &str,
    title: &str,
    case: &Case,
    which: &[usize],
) -> anyhow::Result<()> {
    let (t, series) = case.transient.as_ref().context("no transient")?;
    let mut table = CsvTable::new().column("t_s", t.clone());
    let mut lines = Vec::new();
    for &i in which {
        let v: Vec<f64> = series.iter().map(|s| s[i]).collect();
        lines.push(Series::line(
            TABLE_MOMENTS[i].0,
            t.iter().copied().zip(v.iter().copied()).collect(),
        ));
        table = table.column(TABLE_MOMENTS[i].0.replace(['[', ']', '^'], "_"), v);
    }
    table.write(&ctx.data_path(id))?;
    LineChart {
        title: title.to_owned(),
        x_label: "t [s]".to_owned(),
        y_label: "moment".to_owned(),
        series: lines,
    }
    .render(&ctx.figure_stem(id))?;
    report.figure_on_last(id)
}

/// Figs 10 and 11: the 2nd-order transients; Fig 18: the 3rd-order ones.
pub fn figures(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let k2 = &res.cases[&("fn0".to_owned(), "ours".to_owned(), 2)];
    let k3 = &res.cases[&("fn0".to_owned(), "ours".to_owned(), 3)];
    judge(report, "p2-fig10", "the 2nd-order closure transient", k2)?;
    report
        .section(
            "p2-fig10",
            "p2 Figures 10, 11 and 18 — moment transients (C11-class hull, real lines, Fn = 0)",
        )
        .text(NOTE);
    transient_figure(
        ctx,
        report,
        "p2-fig10",
        "p2 Fig 10: E[X1²], 2nd-order closure",
        k2,
        &[1],
    )?;
    transient_figure(
        ctx,
        report,
        "p2-fig11",
        "p2 Fig 11: moments of X1, X2, X3, 2nd-order closure",
        k2,
        &[0, 1, 2, 3, 4, 5],
    )?;
    transient_figure(
        ctx,
        report,
        "p2-fig18",
        "p2 Fig 18: E[X1²], E[X2²], 3rd-order closure",
        k3,
        &[1, 3],
    )?;
    Ok(())
}
