//! p2 Figure 2: effective-wave time series by superposition and by the SDE.

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_shared::{COMPONENTS, EM_DT_S, effective_wave_records};
use crate::report::Report;
use pararoll_plot::{LineChart, Series};

const SHOWN_S: f64 = 400.0;

/// The first record of each kind, first 400 s.
pub fn effective_wave_records_figure(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p2-fig2";
    let records = effective_wave_records(ctx)?;
    let shown = (SHOWN_S / records.dt_s) as usize;
    let t: Vec<f64> = (0..shown).map(|j| j as f64 * records.dt_s).collect();
    let sup = records.superposition[0][..shown].to_vec();
    let sde = records.sde[0][..shown].to_vec();
    CsvTable::new()
        .column("t_s", t.clone())
        .column("eta_eff_superposition_m", sup.clone())
        .column("eta_eff_sde_m", sde.clone())
        .write(&ctx.data_path(id))?;
    let zip = |v: &[f64]| t.iter().copied().zip(v.iter().copied()).collect();
    LineChart {
        title: "p2 Fig 2: effective wave amidships, superposition and SDE".to_owned(),
        x_label: "t [s]".to_owned(),
        y_label: "effective wave [m]".to_owned(),
        series: vec![
            Series::line("superposition", zip(&sup)),
            Series::line("SDE", zip(&sde)),
        ],
    }
    .render(&ctx.figure_stem(id))?;
    report
        .section(id, "p2 Figure 2 — effective wave time series")
        .text(&format!(
            "Superposition: p2 eq 12 on S_eff with {COMPONENTS} equal-energy components (p2 ref. \
             38; the paper does not give N), uniform phases, frequencies moved onto the FFT grid \
             of the one-hour record (by at most 4.8·10⁻⁴ rad/s) and evaluated by FFT. SDE: our \
             6th-order filter (Table 1) by Euler–Maruyama at dt = {EM_DT_S} s from a stationary \
             start, kept every {} s. The first {SHOWN_S} s of realisation 0 of each are drawn; the \
             two are independent realisations, so only their character can be compared.",
            records.dt_s
        ))
        .figure(id);
    Ok(())
}
