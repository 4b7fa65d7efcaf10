//! Beyond p2: which method to trust where, for the C11-class ship in head seas at Fn = 0.
//! Every number comes from `pararoll assess` (the library's `Assessment`) run on sea states
//! written as its TOML: the stationary Monte Carlo, closure K = 3 (and K = 4 near the
//! threshold), stochastic averaging and p2's protocol, side by side; the declustered rates;
//! the GPD tail against a long Monte Carlo; and a Monte Carlo check of the threshold map.

use pararoll_assess::{Assessment, AssessmentResult, SeaStateResult, Stationarity};
use pararoll_plot::{ColourScale, HeatMap, HeatMapPanels};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_shared::c11_roll_ship;
use crate::report::Report;

/// The `[ship]` table of the C11-class ship's polynomials (Figs 4 and 9) with p2's damping at
/// Fn = 0 and roll period.
pub(crate) fn ship_toml(ctx: &Context) -> anyhow::Result<String> {
    let s = c11_roll_ship(ctx)?;
    let list = |v: &[f64]| {
        v.iter()
            .map(|c| format!("{c:?}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    Ok(format!(
        "[ship]\nlpp_m = {:?}\ngm_m = {:?}\ngamma = [{}]\nrho = [{}]\nroll_period_s = {:?}\nbeta1 = {:?}\nbeta3 = {:?}\n",
        s.lpp_m(),
        s.gm_m(),
        list(&s.gamma()),
        list(s.rho()),
        s.roll_period_s(),
        s.beta1_per_s(),
        s.beta3_s_per_rad2()
    ))
}

/// `pararoll assess` on ITTC sea states `(hs, t01)` with the analysis lines `analysis`.
pub(crate) fn assess(
    ctx: &Context,
    states: &[(f64, f64)],
    analysis: &str,
) -> anyhow::Result<AssessmentResult> {
    let mut toml = ship_toml(ctx)?;
    for (hs, t01) in states {
        toml.push_str(&format!(
            "\n[[sea_states]]\nkind = \"ittc\"\nhs = {hs:?}\nt01 = {t01:?}\n"
        ));
    }
    // Quick mode: a smaller work budget per sea state (the adaptive Monte Carlo stops sooner).
    let budget = if ctx.quick { 2e8 } else { 1e9 };
    toml.push_str(&format!(
        "\n[analysis]\n{analysis}\nmax_path_steps = {budget:e}\n"
    ));
    Ok(Assessment::from_toml_str(&toml)?.run(&pararoll_assess::ResolvedInputs::none(), None)?)
}

/// The Monte Carlo's E[X1²] when it is stationary (rolling), 0 when it decayed to upright,
/// none when it is not stationary.
pub(crate) fn stationary_e2(s: &SeaStateResult) -> Option<f64> {
    match s.monte_carlo.stationarity {
        Some(Stationarity::Stationary) => Some(s.monte_carlo.e_x1_sq_rad2),
        Some(Stationarity::Upright) => Some(0.0),
        _ => None,
    }
}

/// A fast method's error against the stationary Monte Carlo: relative where the ship rolls;
/// 0 where both are upright; none where the Monte Carlo is not stationary, or where it is
/// upright and the method rolls (counted separately).
fn relative_error(method: Option<f64>, s: &SeaStateResult) -> Option<f64> {
    match (method, stationary_e2(s)) {
        (Some(m), Some(mc)) if mc > 0.0 => Some(m / mc - 1.0),
        (Some(0.0), Some(_)) => Some(0.0),
        _ => None,
    }
}

/// The method map: heat maps over the scatter grid, the near-threshold tables, the GPD check
/// and the threshold map's Monte Carlo check.
pub fn map(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "method-map";
    report.section(id, "Beyond p2 — which method to trust where").text(
        "The C11-class ship (Figs 4 and 9 polynomials, p2's damping at Fn = 0) in head seas at zero speed, every number from `pararoll assess` (the library's `Assessment`) on ITTC sea states. The reference is the stationary Monte Carlo (docs/assess.md, \"Protocols\": a 0.5° random start, a burn-in of 5 times the slowest time scale, paths doubled until the 95 % half-width of E[X1²] meets the target, and a two-halves stationarity check). Closure K = 3 is from the consistent start (a stable root or its reason), stochastic averaging of the roll amplitude as docs/theory.md states it. A relative error is shown where the Monte Carlo rolls; where it decays to upright the fast method is right if it says upright too (error 0), and cells where it predicts roll that the Monte Carlo does not have, or where the Monte Carlo is not stationary, are blank and listed.",
    );
    grid_maps(ctx, report, id)?;
    crate::figures::method_table::near_threshold(ctx, report)?;
    crate::figures::method_table::tail_check(ctx, report)?;
    crate::figures::threshold_check::check(ctx, report)
}

/// The heat maps over the grid: Monte Carlo E[X1²] and the relative errors of K = 3 and of
/// averaging.
fn grid_maps(ctx: &Context, report: &mut Report, id: &str) -> anyhow::Result<()> {
    let (hs, t01): (Vec<f64>, Vec<f64>) = if ctx.quick {
        (vec![2.0, 4.0], vec![9.0, 11.0])
    } else {
        (
            (1..=10).map(|i| 0.5 * f64::from(i)).collect(),
            (6..=15).map(f64::from).collect(),
        )
    };
    let states: Vec<(f64, f64)> = hs
        .iter()
        .flat_map(|&h| t01.iter().map(move |&t| (h, t)))
        .collect();
    let r = assess(
        ctx,
        &states,
        "closure = 3\nrealisations = 8\nduration_s = 1800.0\nthresholds_deg = [10.0, 20.0]\ntarget_half_width = 0.2\nseed = 500",
    )?;
    let cell = |f: &dyn Fn(&SeaStateResult) -> Option<f64>| -> Vec<Vec<Option<f64>>> {
        hs.iter()
            .enumerate()
            .map(|(i, _)| {
                (0..t01.len())
                    .map(|j| {
                        r.sea_states
                            .iter()
                            .find(|s| s.sea_state == i * t01.len() + j)
                            .and_then(f)
                    })
                    .collect()
            })
            .collect()
    };
    let mc = cell(&|s| stationary_e2(s).map(|v| v.max(0.0).sqrt().to_degrees()));
    let k3 = cell(&|s| relative_error(s.closure.e_x1_sq_rad2, s));
    let avg = cell(&|s| relative_error(s.averaging.e_x1_sq_rad2, s));
    write_grid_csv(
        ctx,
        id,
        &hs,
        &t01,
        &[
            ("mc_rms_roll_deg", &mc),
            ("k3_relative_error", &k3),
            ("averaging_relative_error", &avg),
        ],
    )?;
    let mc_id = draw_grid(ctx, id, &hs, &t01, [mc, k3, avg])?;
    report.figure_on_last(&mc_id)?;
    report.figure_on_last(id)?;
    summarise_grid(report, &r)
}

/// Draws the grid's maps: the Monte Carlo's r.m.s. roll alone (figure `{id}-mc`, returned) and
/// the relative errors of K = 3 and of averaging side by side (figure `id`).
fn draw_grid(
    ctx: &Context,
    id: &str,
    hs: &[f64],
    t01: &[f64],
    [mc, k3, avg]: [Vec<Vec<Option<f64>>>; 3],
) -> anyhow::Result<String> {
    let heat = |title: &str, label: &str, values: Vec<Vec<Option<f64>>>, scale| HeatMap {
        title: title.to_owned(),
        x_label: "T01 [s]".to_owned(),
        y_label: "H1/3 [m]".to_owned(),
        x: t01.to_vec(),
        y: hs.to_vec(),
        values,
        colour_label: label.to_owned(),
        scale,
        annotate: true,
    };
    let error_scale = ColourScale::Diverging {
        centre: 0.0,
        half_range: 1.0,
    };
    let mc_id = format!("{id}-mc");
    heat(
        "stationary Monte Carlo: r.m.s. roll",
        "r.m.s. roll [deg] (0: upright)",
        mc,
        ColourScale::Linear {
            min: 0.0,
            max: 15.0,
        },
    )
    .render(&ctx.figure_stem(&mc_id))?;
    HeatMapPanels {
        maps: vec![
            heat(
                "closure K = 3",
                "relative error of E[X1²] against the Monte Carlo",
                k3,
                error_scale,
            ),
            heat(
                "stochastic averaging",
                "relative error of E[X1²] against the Monte Carlo",
                avg,
                error_scale,
            ),
        ],
        columns: 2,
    }
    .render(&ctx.figure_stem(id))?;
    Ok(mc_id)
}

/// Writes the grid's maps as a table: one row per (H1/3, T01), NaN for a blank.
fn write_grid_csv(
    ctx: &Context,
    id: &str,
    hs: &[f64],
    t01: &[f64],
    maps: &[(&str, &Vec<Vec<Option<f64>>>)],
) -> anyhow::Result<()> {
    let rows: Vec<(usize, usize)> = (0..hs.len())
        .flat_map(|i| (0..t01.len()).map(move |j| (i, j)))
        .collect();
    let mut table = CsvTable::new()
        .column("hs_m", rows.iter().map(|r| hs[r.0]).collect())
        .column("t01_s", rows.iter().map(|r| t01[r.1]).collect());
    for (name, m) in maps {
        table = table.column(
            *name,
            rows.iter()
                .map(|r| m[r.0][r.1].unwrap_or(f64::NAN))
                .collect(),
        );
    }
    table.write(&ctx.data_path(id))
}

/// Counts of agreement over the grid, quoted: cells where each fast method lies inside the
/// Monte Carlo's interval, and the verdicts.
fn summarise_grid(report: &mut Report, r: &AssessmentResult) -> anyhow::Result<()> {
    let n = r.sea_states.len() as f64;
    let count =
        |f: &dyn Fn(&SeaStateResult) -> bool| r.sea_states.iter().filter(|s| f(s)).count() as f64;
    let rolling = count(&|s| s.monte_carlo.stationarity == Some(Stationarity::Stationary));
    let upright = count(&|s| s.monte_carlo.stationarity == Some(Stationarity::Upright));
    let k3_in = count(&|s| s.monte_carlo.closure_within_interval == Some(true));
    let avg_in = count(&|s| s.averaging.within_interval == Some(true));
    for (key, what, v) in [
        ("method_map.cells", "sea states in the grid", n),
        (
            "method_map.mc_rolling",
            "… where the stationary Monte Carlo rolls",
            rolling,
        ),
        (
            "method_map.mc_upright",
            "… where it decays to upright",
            upright,
        ),
        (
            "method_map.mc_not_stationary",
            "… where it is not stationary within its budget",
            n - rolling - upright,
        ),
        (
            "method_map.k3_within_mc_interval",
            "… where closure K = 3 lies inside the Monte Carlo's 95 % interval",
            k3_in,
        ),
        (
            "method_map.averaging_within_mc_interval",
            "… where stochastic averaging does",
            avg_in,
        ),
    ] {
        report.quote(key, what, "—", None, v)?;
    }
    let not_stationary: Vec<String> = r
        .sea_states
        .iter()
        .filter_map(|s| match &s.monte_carlo.stationarity {
            Some(Stationarity::NotStationary { reason }) => Some(format!(
                "H1/3 {} m, T01 {} s: {reason}",
                s.hs.unwrap_or(f64::NAN),
                s.t01.unwrap_or(f64::NAN)
            )),
            _ => None,
        })
        .collect();
    if !not_stationary.is_empty() {
        report.text_on_last(&format!(
            "Not stationary (blank): {}.",
            not_stationary.join("; ")
        ))?;
    }
    Ok(())
}
