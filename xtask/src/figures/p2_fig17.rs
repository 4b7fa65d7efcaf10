//! p2 Figure 17 (Appendix 1): filters of order 2, 4 and 6 fitted to S_eff.

use pararoll_filter::{FitOptions, fit_filter};
use pararoll_spectra::Spectrum;

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_shared::p2_filter;
use crate::report::Report;
use pararoll_plot::{LineChart, Series};

/// S_eff beside S_2, S_4, S_6.
pub fn orders(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p2-fig17";
    let p2 = p2_filter(ctx)?;
    let omega: Vec<f64> = (1..=600).map(|i| 0.0025 * f64::from(i)).collect();
    let seff: Vec<f64> = omega.iter().map(|&w| p2.effective.density(w)).collect();
    let zip = |v: &[f64]| {
        omega
            .iter()
            .copied()
            .zip(v.iter().copied())
            .collect::<Vec<_>>()
    };
    let mut table = CsvTable::new()
        .column("omega_rad_s", omega.clone())
        .column("s_eff_m2s_rad", seff.clone());
    let mut series = vec![Series::line("S_eff", zip(&seff))];
    let mut fits = Vec::new();
    for order in [2usize, 4, 6] {
        let fit = fit_filter(&p2.effective, FitOptions::new(order))?;
        let s: Vec<f64> = omega.iter().map(|&w| fit.filter.density(w)).collect();
        series.push(Series::line(format!("S_{order}"), zip(&s)));
        table = table.column(format!("s_{order}_m2s_rad"), s);
        fits.push((order, fit));
    }
    table.write(&ctx.data_path(id))?;
    LineChart {
        title: "p2 Fig 17: filters of order 2, 4, 6 fitted to S_eff".to_owned(),
        x_label: "ω [rad/s]".to_owned(),
        y_label: "S(ω) [m²·s/rad]".to_owned(),
        series,
    }
    .render(&ctx.figure_stem(id))?;
    report
        .section(id, "p2 Figure 17 — filter orders 2, 4 and 6")
        .text("Each order fitted with the defaults of `fit_filter` (as Table 1). The error falls with the order, as p2's Appendix 1 argues for choosing 6.")
        .figure(id);
    for (order, fit) in fits {
        let key = format!("p2.fig17.order{order}");
        report.quote(
            &format!("{key}.relative_l2_error"),
            &format!("relative L2 error of the order-{order} fit"),
            "—",
            None,
            fit.relative_l2_error,
        )?;
        report.quote(
            &format!("{key}.variance_error"),
            &format!("relative variance error of the order-{order} fit"),
            "—",
            None,
            fit.variance_error,
        )?;
    }
    Ok(())
}
