//! p2 Figures 12–16: the roll trace of one SDE realisation, the roll PDFs of the SDE and of
//! superposition beside a Gaussian, and the type 1 and type 2 PDFs (p2 eqs 25–28) fitted to
//! raw roll moments, over the Monte Carlo ensembles of p2_monte_carlo.rs.

use pararoll_assess::RollHistogram;
use pararoll_plot::{LineChart, Series};
use pararoll_risk::{FitObjective, FittedPdf, PdfFamily};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_monte_carlo::{TRACE_DT_S, roll_moments};
use crate::report::{Report, Status};
use pararoll_assess::RollEnsembleResult;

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
pub(crate) fn roll_trace_figure(
    ctx: &Context,
    report: &mut Report,
    trace: &[f64],
) -> anyhow::Result<()> {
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
fn tail_shape(routes: &[(&str, &RollEnsembleResult)]) -> anyhow::Result<(String, bool)> {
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
pub(crate) fn roll_pdf_figure(
    ctx: &Context,
    report: &mut Report,
    sup_runs: &RollEnsembleResult,
    sde_runs: &RollEnsembleResult,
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
