//! p2 Table 1: the 6th-order filter coefficients and poles, ours beside the paper's.

use pararoll_filter::fit_objective;

use crate::context::Context;
use crate::figures::p2_shared::p2_filter;
use crate::report::Report;
use crate::shared_results::P2Filter;

/// Table 1 and the poles of p2 eq 11.
pub fn coefficients(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let p2 = p2_filter(ctx)?;
    let paper_objective = fit_objective(&p2.effective, &p2.paper, p2.options)?;
    describe_fit(report, p2, paper_objective);
    quote_coefficients(report, p2)?;
    quote_poles(ctx, report, p2)?;
    quote_scores(report, p2, paper_objective)
}

/// The section and its account of the fit, with which coefficients score better.
fn describe_fit(report: &mut Report, p2: &P2Filter, paper_objective: f64) {
    let (lo, hi) = p2.fit.band_rad_s;
    let verdict = if p2.fit.objective <= paper_objective {
        "Ours scores no worse than the paper's coefficients on this objective"
    } else {
        "**The paper's coefficients score better than ours on this objective**"
    };
    report
        .section(
            "p2-table1",
            "p2 Table 1 — 6th-order filter coefficients and poles",
        )
        .text(&format!(
            "Fit of p2 eq 10 to S_eff (head seas, Fn = 0) by `pararoll_filter::fit_filter` with \
             its defaults: least squares with uniform weights on 400 points over \
             [{lo:.4}, {hi:.4}] rad/s (the energy quantiles 0.001 and 0.999 of S_eff), k by least \
             squares, the denominator as a product of three stable quadratics, six starts, \
             Nelder–Mead (argmin) then Levenberg–Marquardt; {:.0} ms. p2 does not state its \
             objective or band, so the coefficients need not agree; both sets are scored on our \
             objective J = Σ(S_6 − S_eff)²/ΣS_eff². {verdict}: J = {:.3e} (ours) against \
             {:.3e} (paper's Table 1). The paper's poles are recomputed from its printed, \
             rounded α; its own printed poles are quoted beside ours.",
            1e3 * p2.fit_seconds,
            p2.fit.objective,
            paper_objective,
        ));
}

/// α_1…α_6 and k, ours beside the paper's.
fn quote_coefficients(report: &mut Report, p2: &P2Filter) -> anyhow::Result<()> {
    let ours = &p2.fit.filter;
    for (i, (&a, &pa)) in ours.alpha().iter().zip(p2.paper.alpha()).enumerate() {
        report.quote(
            &format!("p2.table1.alpha{}", i + 1),
            &format!("α{}", i + 1),
            "s^-n",
            Some(pa),
            a,
        )?;
    }
    report.quote(
        "p2.table1.k",
        "k (gain of p2 eq 9)",
        "—",
        Some(p2.paper.k()),
        ours.k(),
    )
}

/// The upper-half-plane poles (p2 eq 11) by rising imaginary part: ours beside the paper's
/// printed ones, and those recomputed from the paper's rounded α.
fn quote_poles(ctx: &Context, report: &mut Report, p2: &P2Filter) -> anyhow::Result<()> {
    let ours = &p2.fit.filter;
    let upper = |f: &pararoll_filter::LinearFilter| -> Vec<(f64, f64)> {
        let mut p: Vec<(f64, f64)> = f
            .poles()
            .iter()
            .filter(|p| p.im > 0.0)
            .map(|p| (p.re, p.im))
            .collect();
        p.sort_by(|a, b| a.1.total_cmp(&b.1));
        p
    };
    let mut printed: Vec<(f64, f64)> = (0..3)
        .map(|i| {
            Ok((
                ctx.reference.p2(&format!("/table1_poles/{i}/0"))?,
                ctx.reference.p2(&format!("/table1_poles/{i}/1"))?,
            ))
        })
        .collect::<anyhow::Result<_>>()?;
    printed.sort_by(|a, b| a.1.total_cmp(&b.1));
    for (i, ((re, im), (pre, pim))) in upper(ours).into_iter().zip(printed).enumerate() {
        let j = i + 1;
        report.quote(
            &format!("p2.table1.pole{j}.re"),
            &format!("pole {j} real part (by rising imaginary part)"),
            "1/s",
            Some(pre),
            re,
        )?;
        report.quote(
            &format!("p2.table1.pole{j}.im"),
            &format!("pole {j} imaginary part"),
            "rad/s",
            Some(pim),
            im,
        )?;
    }
    for (i, (re, im)) in upper(&p2.paper).into_iter().enumerate() {
        let j = i + 1;
        report.quote(
            &format!("p2.table1.paper_coefficients.pole{j}.re"),
            &format!("pole {j} real part recomputed from the paper's α"),
            "1/s",
            None,
            re,
        )?;
        report.quote(
            &format!("p2.table1.paper_coefficients.pole{j}.im"),
            &format!("pole {j} imaginary part recomputed from the paper's α"),
            "rad/s",
            None,
            im,
        )?;
    }
    Ok(())
}

/// Both coefficient sets scored on our objective, their variances, and the fit's time.
fn quote_scores(report: &mut Report, p2: &P2Filter, paper_objective: f64) -> anyhow::Result<()> {
    let ours = &p2.fit.filter;
    report.quote(
        "p2.table1.objective",
        "our objective J of our fit",
        "—",
        None,
        p2.fit.objective,
    )?;
    report.quote(
        "p2.table1.objective.paper_coefficients",
        "our objective J of the paper's coefficients",
        "—",
        None,
        paper_objective,
    )?;
    report.quote(
        "p2.table1.relative_l2_error",
        "relative L2 error √J of our fit",
        "—",
        None,
        p2.fit.relative_l2_error,
    )?;
    report.quote(
        "p2.table1.variance",
        "variance of our filter (Lyapunov)",
        "m²",
        None,
        ours.output_variance_m2()?,
    )?;
    report.quote(
        "p2.table1.variance.paper_coefficients",
        "variance of the paper's filter (Lyapunov)",
        "m²",
        None,
        p2.paper.output_variance_m2()?,
    )?;
    report.quote(
        "p2.table1.variance_error",
        "(our filter variance − ∫S_eff)/∫S_eff",
        "—",
        None,
        p2.fit.variance_error,
    )?;
    report.quote(
        "p2.table1.fit_ms",
        "wall time of our fit",
        "ms",
        None,
        1e3 * p2.fit_seconds,
    )?;
    Ok(())
}
