//! Beyond p2: the stochastic threshold map of the C11-class hull — the significant wave height
//! at which roll turns mean-square unstable, against mean period and speed.

use pararoll_assess::{ThresholdMapSpec, threshold_map};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_shared::c11_roll_ship;
use crate::report::Report;
use pararoll_plot::{LineChart, Series};

/// The map, through pararoll-assess (the code of `pararoll moments threshold`).
pub fn map(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "threshold-map";
    let ship = c11_roll_ship(ctx)?;
    let (t01, froude): (Vec<f64>, Vec<f64>) = if ctx.quick {
        (vec![8.0, 10.0, 12.0], vec![0.0, 0.1])
    } else {
        (
            vec![6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 14.0, 16.0],
            vec![0.0, 0.05, 0.1, 0.15],
        )
    };
    let spec = ThresholdMapSpec::new(ship, t01.clone(), froude.clone());
    let cells = threshold_map(&spec, None)?;
    report
        .section(id, "Beyond p2 — the stochastic threshold map of parametric roll")
        .text(&format!(
            "The question a master asks: in which seas is it dangerous? For each ITTC sea of mean period T01 and the ship's Froude number, Grim's effective wave for Lpp, its encounter spectrum in head seas, the 6th-order filter fitted to it, and the 3rd-order closed moment equations of p2 eq 20 with the C11-class hull's γ and ρ and p2's damping at Fn = 0 (kept for every speed). The spectrum goes as H1/3², so the filter gain as H1/3. Two thresholds are drawn. The mean-square threshold is the H1/3 at which the largest growth rate of the moments about the upright state crosses zero (bisection, 0.1 %): above it E[φ²] grows from a small disturbance. It is not yet the onset of sustained roll: for the stochastically averaged linear system the almost-sure (Lyapunov) threshold, above which roll grows on almost every path and a stationary rolling state exists, lies √2 higher in H1/3 (the parametric intensity must double; with cubic damping the stationary amplitude law A^(ν−1) e^(−κA²) needs ν > 0, which is the same condition). The second curve is that √2 × estimate; between the two, roll is intermittent: its mean square grows on rare large excursions while most paths decay. A Monte Carlo check at T01 = 9.99 s, Fn = 0 on the earlier, affinely stretched hull showed exactly that: mean-square threshold 1.67 m, roll decaying at 2.0 m, intermittent at 2.4 m and sustained at 3.0 m. A blank point is stable up to {} m. `pararoll moments threshold --config FILE` computes the same map for any ship. The closure's mean-square threshold is itself an estimate: on a linear oscillator with coloured parametric noise (crates/closure/tests/coloured_parametric.rs) orders 3 and 4 and stochastic averaging agree within 7 % of one another but lie 15–23 % above the Monte Carlo mean-square threshold (averaging +15 %, K = 4 +18 %, K = 3 +23 %). So the mean-square curve is 15–23 % too high as a mean-square threshold, while sustained roll starts near the almost-sure curve, higher still: read the first as where the danger begins to build, the second as where it is established.",
            spec.hs_max_m
        ));
    blank_cells(report, &cells, spec.hs_max_m)?;
    let (table, series) = curves(report, &cells, &t01, &froude)?;
    table.write(&ctx.data_path(id))?;
    LineChart {
        title: "Where parametric roll starts: H1/3 threshold (C11-class hull, head seas, K = 3)"
            .to_owned(),
        x_label: "ITTC mean period T01 [s]".to_owned(),
        y_label: "H1/3 threshold [m]".to_owned(),
        series,
    }
    .render(&ctx.figure_stem(id))?;
    report.figure_on_last(id)?;
    Ok(())
}

/// Both thresholds against T01 for each Froude number: the table's columns, the chart's
/// series, and the mean-square values quoted.
fn curves(
    report: &mut Report,
    cells: &[pararoll_assess::ThresholdCell],
    t01: &[f64],
    froude: &[f64],
) -> anyhow::Result<(CsvTable, Vec<Series>)> {
    let mut table = CsvTable::new().column("t01_s", t01.to_vec());
    let mut series = Vec::new();
    for &f in froude {
        let hs: Vec<f64> = t01
            .iter()
            .map(|&t| {
                cells
                    .iter()
                    .find(|c| c.t01_s == t && c.froude == f)
                    .and_then(|c| c.hs_threshold_m)
                    .unwrap_or(f64::NAN)
            })
            .collect();
        let almost_sure: Vec<f64> = hs
            .iter()
            .map(|h| h * pararoll_assess::ALMOST_SURE_OVER_MEAN_SQUARE_HS)
            .collect();
        series.push(Series::line(
            format!("Fn = {f}, mean-square"),
            t01.iter().copied().zip(hs.iter().copied()).collect(),
        ));
        series.push(Series::line(
            format!("Fn = {f}, almost-sure (√2 ×, estimate)"),
            t01.iter()
                .copied()
                .zip(almost_sure.iter().copied())
                .collect(),
        ));
        // A blank (stable up to hs_max_m, or a failed cell) has no number to quote.
        for (t, h) in t01.iter().zip(&hs).filter(|(_, h)| h.is_finite()) {
            report.quote(
                &format!("threshold.hs_m.t01_{t}.fn_{f}"),
                &format!("H1/3 at which roll turns mean-square unstable, T01 = {t} s, Fn = {f}"),
                "m",
                None,
                *h,
            )?;
        }
        table = table
            .column(format!("hs_threshold_fn{f}_m"), hs)
            .column(format!("hs_almost_sure_estimate_fn{f}_m"), almost_sure);
    }
    Ok((table, series))
}

/// States the map's blank cells in its section: those that failed, with their reasons, and
/// those stable up to `hs_max_m`.
fn blank_cells(
    report: &mut Report,
    cells: &[pararoll_assess::ThresholdCell],
    hs_max_m: f64,
) -> anyhow::Result<()> {
    let failed: Vec<String> = cells
        .iter()
        .filter_map(|c| {
            c.failure
                .as_ref()
                .map(|why| format!("T01 = {} s, Fn = {}: {why}", c.t01_s, c.froude))
        })
        .collect();
    if !failed.is_empty() {
        report.text_on_last(&format!(
            "{} of {} cells have no value because their fit or closure failed (blank here, NaN in the table): {}.",
            failed.len(),
            cells.len(),
            failed.join("; ")
        ))?;
    }
    let stable: Vec<String> = cells
        .iter()
        .filter(|c| c.failure.is_none() && c.hs_threshold_m.is_none())
        .map(|c| format!("T01 = {} s at Fn = {}", c.t01_s, c.froude))
        .collect();
    if !stable.is_empty() {
        report.text_on_last(&format!(
            "Stable up to {} m (no threshold found, blank): {}.",
            hs_max_m,
            stable.join("; ")
        ))?;
    }
    Ok(())
}
