//! p2 Tables 5–7, Figs 10, 11, 14 and 18: the moment equations of p2 eq 20 closed by
//! cumulant neglect of order 2, 3 (p2) and 4 (ours), for the C11-class hull from the DTC's
//! real lines; p2's own start (every moment 0.01) beside a consistent start. The solutions
//! come from `closure_cases`.

use pararoll_risk::PdfFamily;

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::closure_cases::{TABLE_MOMENT_UNITS, TABLE_MOMENTS, case, closure_results};
use crate::figures::p2_roll_pdfs::fitted_pdf_figure;
use crate::report::{Report, Status};
use crate::shared_results::{Case, RollMoments};
use crate::study::P2Study;
use pararoll_plot::{LineChart, Series};

/// The roll model of the closure items, in the study's numbers, and what each start means.
fn note(study: &P2Study) -> String {
    format!(
        "The roll model is p2 eq 18 with the C11-class hull's γ (odd 9th-order GZ fit) and ρ \
         (12th-order ΔGM fit), ω0 = 2π/{} s, GM = {} m and p2's damping, coupled {NOTE_REST}",
        study.roll_period_s, study.c11.gm_m
    )
}

/// [`note`] after its numbers.
const NOTE_REST: &str = "with the 6th-order filter into p2 eq 20. Two starts. **p2's**: every moment 0.01, RK4 at \
    0.01 s for 3000 s, the average of the last 30 % (p2 §4.2). They are the moments of a \
    distribution (X1 = … = X8 = B with B ~ Bernoulli(0.01)), but an unphysical one: every \
    state equal, it breaks the symmetry φ → −φ of the true stationary law, and it starts the \
    filter far from its stationary covariance. **Ours (consistent)**: the moments of a Gaussian with zero means, roll variance \
    (5°)², the filter at its stationary covariance, roll independent of the filter; then the \
    closure crate's steady state: RK4 until every moment is stationary over a 300 s window \
    (relative peak-to-peak ≤ 1e-3), Newton from there and from the upright state, and the \
    Jacobian's eigenvalues at each root; an unstable root is never taken. **Why Gaussian \
    closure cannot see parametric roll from a consistent start**: with zero means, Isserlis' \
    theorem makes E[y φ²] and E[y φ φ̇] vanish, so ρ1, the term that pumps roll at twice its \
    frequency, drops out of every second-moment equation; the subspace where roll is \
    uncorrelated with the filter is invariant, and on it roll decays (proved in \
    crates/closure/tests/parametric.rs). The upright root is unstable off that subspace, which \
    p2's asymmetric start enters; its 2nd-order numbers are a time average of that \
    symmetry-broken, oscillating solution. From order 3 the third moments (E[φ² y]) are states \
    and the closure finds a stable rolling root.";

fn quote_case(
    report: &mut Report,
    prefix: &str,
    case: &Case,
    paper: &dyn Fn(&str) -> Option<f64>,
) -> anyhow::Result<()> {
    if case.moments[1].is_nan() {
        return report.text_on_last(&format!("`{prefix}`: {}", case.method));
    }
    for (i, (name, _)) in TABLE_MOMENTS.iter().enumerate() {
        report.quote(
            &format!("{prefix}.{name}"),
            &format!("{name} ({})", case.method),
            TABLE_MOMENT_UNITS[i],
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
        &format!("{prefix}.stable_root"),
        "1 if the state is a stable root",
        "—",
        None,
        f64::from(u8::from(case.stable_root)),
    )?;
    if let Some(g) = case.growth_root_per_s {
        report.quote(
            &format!("{prefix}.growth_rate_per_s"),
            "largest real eigenvalue of the Jacobian at the root",
            "1/s",
            None,
            g,
        )?;
    }
    if let Some(g) = case.growth_upright_per_s {
        report.quote(
            &format!("{prefix}.upright_growth_rate_per_s"),
            "largest real eigenvalue at the upright root",
            "1/s",
            None,
            g,
        )?;
    }
    Ok(())
}

/// What p2's start gave, in words for a status line.
fn p2_start_words(p2s: &Case) -> String {
    if p2s.moments[1].is_nan() {
        format!(
            "from p2's own start (every moment 0.01) {}",
            p2s.method.trim_start_matches("p2's start: ")
        )
    } else {
        format!(
            "from p2's own start the 2nd-order closure oscillates (relative peak-to-peak of E[X1²] {:.2} over the last 30 %) and its time average has E[X1²] = {:.3} rad² (p2: 0.035)",
            p2s.oscillation, p2s.moments[1]
        )
    }
}

/// Below this roll variance (rad²; 0.06° r.m.s.) a closure state is the upright one.
const UPRIGHT_RAD2: f64 = 1e-6;

/// Table 5 (Fn = 0) and Table 6 (Fn = 0.04), 2nd-order closure, both starts.
pub fn tables_5_6(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let r = &ctx.reference;
    for (id, system, table, title) in [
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
        let p2s = case(res, system, "p2", 2)?;
        let ours = case(res, system, "consistent", 2)?;
        // A start that fails has its reason said once, beside its key (quote_case).
        let p2_start = if p2s.moments[1].is_nan() {
            String::new()
        } else {
            format!(
                " p2's start: {}; the relative peak-to-peak of E[X1²] over the averaging window is {:.2} (p2 too averages an oscillating solution).",
                p2s.method, p2s.oscillation
            )
        };
        let consistent = if ours.moments[1].is_nan() {
            String::new()
        } else {
            format!(" Consistent start: {}.", ours.method)
        };
        report
            .section(id, title)
            .text(&note(&ctx.p2))
            .text(&format!(
                "{} equations, {} higher moments per evaluation.{p2_start}{consistent}",
                p2s.equations, p2s.higher
            ));
        let key = id.replace('-', ".");
        let paper = |name: &str| r.p2(&format!("/{table}/closure2/{name}")).ok();
        quote_case(report, &format!("{key}.closure2"), p2s, &paper)?;
        quote_case(report, &format!("{key}.closure2_consistent"), ours, &paper)?;
        if system == "fn0" {
            quote_case(
                report,
                &format!("{key}.closure2_paper_filter"),
                case(res, "fn0_paper", "p2", 2)?,
                &paper,
            )?;
            let status = if ours.moments[1] > UPRIGHT_RAD2 {
                Status::StandIn(
                    "2nd-order closure with the C11-class hull from real lines".to_owned(),
                )
            } else {
                Status::Partial(format!(
                    "{}; from a consistent start the 2nd-order closure ends at the upright state (E[X1²] = {:.1e}), which is unstable: Gaussian closure cannot see parametric roll (symmetry, see the section)",
                    p2_start_words(p2s),
                    ours.moments[1]
                ))
            };
            report.set_status(id, status)?;
        }
    }
    Ok(())
}

/// Table 7 (3rd order) and our 4th order, consistent start.
pub fn table_7(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let r = &ctx.reference;
    report
        .section(
            "p2-table7",
            "p2 Table 7 — 3rd-order closure, and our 4th order",
        )
        .text(&note(&ctx.p2));
    for (system, fn_key) in [("fn0", "Fn_0.00"), ("fn004", "Fn_0.04")] {
        let paper = |name: &str| r.p2(&format!("/table7_closure3/{fn_key}/{name}")).ok();
        quote_case(
            report,
            &format!("p2.table7.closure3.{system}"),
            case(res, system, "consistent", 3)?,
            &paper,
        )?;
        quote_case(
            report,
            &format!("p2.closure4.{system}"),
            case(res, system, "consistent", 4)?,
            &|_| None,
        )?;
    }
    let paper = |name: &str| r.p2(&format!("/table7_closure3/Fn_0.00/{name}")).ok();
    quote_case(
        report,
        "p2.table7.closure3_paper_filter.fn0",
        case(res, "fn0_paper", "consistent", 3)?,
        &paper,
    )?;
    quote_case(
        report,
        "p2.closure4_paper_filter.fn0",
        case(res, "fn0_paper", "consistent", 4)?,
        &|_| None,
    )?;
    let k3 = case(res, "fn0", "consistent", 3)?;
    if !(k3.stable_root && k3.moments[1] > UPRIGHT_RAD2) {
        report.set_status(
            "p2-table7",
            Status::NotReproduced(format!(
                "the 3rd-order closure finds no stable rolling root: {}",
                k3.method
            )),
        )?;
    }
    Ok(())
}

fn transient_figure(
    ctx: &Context,
    report: &mut Report,
    id: &str,
    title: &str,
    lines: &[(&str, &Case, usize)],
) -> anyhow::Result<()> {
    let mut table = CsvTable::new();
    let mut series = Vec::new();
    let mut missing: Vec<String> = Vec::new();
    for (label, case, i) in lines {
        let Some((t, states)) = case.transient.as_ref() else {
            let note = format!(
                "{id}, {label}: no transient to draw ({})",
                case.method.trim_start_matches("p2's start: ")
            );
            if !missing.contains(&note) {
                report.text_on_last(&note)?;
                missing.push(note);
            }
            continue;
        };
        let v: Vec<f64> = states.iter().map(|s| s[*i]).collect();
        series.push(Series::line(
            format!("{} ({label})", TABLE_MOMENTS[*i].0),
            t.iter().copied().zip(v.iter().copied()).collect(),
        ));
        let name = format!(
            "{}_{label}",
            TABLE_MOMENTS[*i].0.replace(['[', ']', '^'], "_")
        );
        table = table
            .column(format!("t_{name}_s"), t.clone())
            .column(name, v);
    }
    table.write(&ctx.data_path(id))?;
    let drawable = series
        .iter()
        .flat_map(|s| s.points.iter())
        .any(|(x, y)| x.is_finite() && y.is_finite());
    if !drawable {
        return report.text_on_last(&format!("{id}: not drawn, no finite moment to plot"));
    }
    LineChart {
        title: title.to_owned(),
        x_label: "t [s]".to_owned(),
        y_label: "moment".to_owned(),
        series,
    }
    .render(&ctx.figure_stem(id))?;
    report.figure_on_last(id)
}

/// Figs 10 and 11: the 2nd-order transients (both starts); Fig 18: the 3rd-order one; Fig 14:
/// PDFs fitted to the best order's moments.
pub fn figures(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let p2s = case(res, "fn0", "p2", 2)?;
    let k2 = case(res, "fn0", "consistent", 2)?;
    let k3 = case(res, "fn0", "consistent", 3)?;
    let k4 = case(res, "fn0", "consistent", 4)?;
    report
        .section(
            "p2-fig10",
            "p2 Figures 10, 11 and 18 — moment transients (C11-class hull, real lines, Fn = 0)",
        )
        .text(&note(&ctx.p2));
    transient_figure(
        ctx,
        report,
        "p2-fig10",
        "p2 Fig 10: E[X1²], 2nd-order closure",
        &[("p2's start", p2s, 1), ("consistent start", k2, 1)],
    )?;
    transient_figure(
        ctx,
        report,
        "p2-fig11",
        "p2 Fig 11: moments of X1, X2, X3, 2nd-order closure from p2's start",
        &[
            ("p2", p2s, 0),
            ("p2", p2s, 1),
            ("p2", p2s, 2),
            ("p2", p2s, 3),
            ("p2", p2s, 4),
            ("p2", p2s, 5),
        ],
    )?;
    transient_figure(
        ctx,
        report,
        "p2-fig18",
        "p2 Fig 18: E[X1²], E[X2²], 3rd-order closure, consistent start",
        &[("K = 3", k3, 1), ("K = 3", k3, 3)],
    )?;
    report.set_status(
        "p2-fig10",
        Status::Partial(format!(
            "{}; from a consistent start the 2nd-order transient decays to the upright state; Fig 18's 3rd-order transient {}",
            p2_start_words(p2s),
            if k3.transient.is_some() && k3.stable_root { "settles on a stable rolling root" } else { "does not settle" }
        )),
    )?;
    closure_pdf_figure(ctx, report, k4)
}

/// The title of Fig 14's section when it is not drawn.
const FIG14_TITLE: &str = "p2 Figure 14 — PDFs fitted to the closure moments";

/// Fig 14: type 1 and type 2 PDFs fitted to the 4th-order closure's roll moments, over the
/// SDE histogram of p2-table4.
fn closure_pdf_figure(ctx: &Context, report: &mut Report, k4: &Case) -> anyhow::Result<()> {
    let mc = ctx
        .p2_monte_carlo
        .lock()
        .map_err(|_| anyhow::anyhow!("Monte Carlo cache poisoned"))?
        .get("fn0")
        .cloned();
    match (mc, k4.stable_root) {
        (Some(RollMoments { histogram, .. }), true) => {
            let type2_better = fitted_pdf_figure(
                ctx,
                report,
                "p2-fig14",
                "0",
                &histogram,
                &k4.roll_raw,
                k4.roll_raw[1] - k4.roll_raw[0].powi(2),
                &[PdfFamily::Type1, PdfFamily::Type2],
                "4th-order closure moments",
            )?;
            let what = "type 1 and type 2 PDFs fitted to the 4th-order closure's roll moments of the C11-class hull (the best order: it carries the 4th cumulant), over the SDE histogram";
            report.set_status(
                "p2-fig14",
                if type2_better == Some(false) {
                    Status::Partial(format!("{what}; p2's finding that type 2 fits better does not hold on our numbers (L1 distances in the section)"))
                } else {
                    Status::StandIn(what.to_owned())
                },
            )?;
        }
        (None, _) => {
            report
                .section("p2-fig14", FIG14_TITLE)
                .text("Fig 14 needs the Monte Carlo histogram of p2-table4; run it too.");
        }
        (_, false) => {
            report.section("p2-fig14", FIG14_TITLE).text(&format!(
                "Fig 14: the 4th-order closure has no stable root ({}).",
                k4.method
            ));
        }
    }
    Ok(())
}
