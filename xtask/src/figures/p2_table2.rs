//! p2 Table 2 and Figure 3: statistics and PDFs of the effective-wave records.

use pararoll_synth::{HistogramDensity, SampleMoments};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_shared::{effective_wave_records, p2_filter};
use crate::report::Report;
use pararoll_plot::{LineChart, Series};

/// Mean over records of each statistic, with the standard error of that mean.
fn ensemble(records: &[Vec<f64>]) -> anyhow::Result<[(f64, f64); 4]> {
    let per: Vec<SampleMoments> = records
        .iter()
        .map(|x| SampleMoments::of(x))
        .collect::<Result<_, _>>()?;
    let r = per.len() as f64;
    let stat = |f: &dyn Fn(&SampleMoments) -> f64| {
        let mean = per.iter().map(f).sum::<f64>() / r;
        let var = per.iter().map(|m| (f(m) - mean).powi(2)).sum::<f64>() / (r - 1.0).max(1.0);
        (mean, (var / r).sqrt())
    };
    Ok([
        stat(&|m| m.mean),
        stat(&|m| m.variance),
        stat(&|m| m.skewness),
        stat(&|m| m.kurtosis),
    ])
}

/// Table 2: mean, variance, skewness, kurtosis by superposition and by the SDE.
pub fn statistics(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let records = effective_wave_records(ctx)?;
    let n = records.sde.len();
    report
        .section(
            "p2-table2",
            "p2 Table 2 — statistics of the effective-wave records",
        )
        .text(&format!(
            "{n} independent one-hour records of each kind (p2: 100; `--quick` runs 10), sampled \
         every {} s. Each statistic is computed per record and averaged over the records; the \
         ± is the standard error of that average (spread over records / √{n}), which accounts \
         for the correlation within a record. Kurtosis is 3 for a Gaussian, as in p2.",
            records.dt_s
        ));
    for (kind, data) in [
        ("superposition", &records.superposition),
        ("sde", &records.sde),
    ] {
        let stats = ensemble(data)?;
        for ((name, unit), (value, se)) in [
            ("mean", "m"),
            ("variance", "m²"),
            ("skewness", "—"),
            ("kurtosis", "—"),
        ]
        .into_iter()
        .zip(stats)
        {
            let key = format!("p2.table2.{kind}.{name}");
            let paper = ctx
                .reference
                .p2(&format!("/table2_effective_wave/{kind}/{name}"))?;
            report.quote(
                &key,
                &format!("{name} of the {kind} records"),
                unit,
                Some(paper),
                value,
            )?;
            report.quote(
                &format!("{key}_se"),
                &format!("standard error of the {name} of the {kind} records"),
                unit,
                None,
                se,
            )?;
        }
    }
    let exact = p2_filter(ctx)?.fit.filter.output_variance_m2()?;
    report.quote(
        "p2.table2.sde.exact_variance",
        "exact stationary variance of our filter (Lyapunov)",
        "m²",
        None,
        exact,
    )?;
    Ok(())
}

/// Figure 3: pooled PDFs beside the Gaussian with the filter's exact variance.
pub fn densities(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p2-fig3";
    let records = effective_wave_records(ctx)?;
    let variance = p2_filter(ctx)?.fit.filter.output_variance_m2()?;
    let sd = variance.sqrt();
    let range = Some((-4.5 * sd, 4.5 * sd));
    let pool = |r: &[Vec<f64>]| r.iter().flatten().copied().collect::<Vec<f64>>();
    let sup = HistogramDensity::new(&pool(&records.superposition), 60, range)?;
    let sde = HistogramDensity::new(&pool(&records.sde), 60, range)?;
    let x = sup.centres();
    let gauss: Vec<f64> = x
        .iter()
        .map(|v| pararoll_numeric::normal_density(*v, variance.sqrt()))
        .collect();
    CsvTable::new()
        .column("eta_m", x.clone())
        .column("pdf_superposition_per_m", sup.density.clone())
        .column("pdf_sde_per_m", sde.density.clone())
        .column("pdf_gaussian_exact_variance_per_m", gauss.clone())
        .write(&ctx.data_path(id))?;
    let zip = |v: &[f64]| x.iter().copied().zip(v.iter().copied()).collect();
    let mut sup_series = Series::line("superposition", zip(&sup.density));
    sup_series.markers = true;
    LineChart {
        title: "p2 Fig 3: PDF of the effective wave".to_owned(),
        x_label: "effective wave [m]".to_owned(),
        y_label: "PDF [1/m]".to_owned(),
        series: vec![
            sup_series,
            Series::line("SDE", zip(&sde.density)),
            Series::line("Gaussian, filter's exact variance", zip(&gauss)),
        ],
    }
    .render_pdf_panels(&ctx.figure_stem(id))?;
    report
        .section(id, "p2 Figure 3 — PDFs of the effective wave")
        .text("Histograms (60 bins over ±4.5σ) of all records of Table 2 pooled, beside the Gaussian whose variance is the exact Lyapunov variance of our filter (p2 uses the moment-equation variance, which for this linear system is the same number).")
        .figure(id);
    report.quote(
        "p2.fig3.outside_fraction",
        "share of pooled samples beyond ±4.5σ",
        "—",
        None,
        (sup.outside + sde.outside) as f64
            / (2 * records.sde.iter().map(Vec::len).sum::<usize>()) as f64,
    )?;
    Ok(())
}
