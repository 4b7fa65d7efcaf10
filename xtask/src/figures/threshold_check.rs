//! A Monte Carlo check of the threshold map (`pararoll moments threshold`): at a few cells
//! (Fn = 0), the stationary Monte Carlo on a ladder of H1/3 around the closure's mean-square
//! threshold, and the H1/3 where it stops decaying to upright; the closure's error stated.

use pararoll_assess::{Stationarity, ThresholdMapSpec, threshold_map};

use crate::context::Context;
use crate::figures::method_map::assess;
use crate::figures::p2_shared::c11_roll_ship;
use crate::report::Report;

/// Multiples of the closure's threshold tried by the Monte Carlo.
fn ladder(ctx: &Context) -> Vec<f64> {
    if ctx.quick {
        vec![1.0, std::f64::consts::SQRT_2, 2.0]
    } else {
        vec![0.8, 1.0, 1.2, std::f64::consts::SQRT_2, 1.7, 2.0, 2.5]
    }
}

/// The check, in the method map's section.
pub fn check(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let ship = c11_roll_ship(ctx)?;
    let t01: Vec<f64> = if ctx.quick {
        vec![10.0]
    } else {
        vec![8.0, 10.0, 12.0]
    };
    let cells = threshold_map(&ThresholdMapSpec::new(ship, t01.clone(), vec![0.0]), None)?;
    let mut md = String::from(
        "\n**A Monte Carlo check of the threshold map** (Fn = 0): the stationary protocol on a ladder of H1/3 around closure K = 3's mean-square threshold; \"upright\" means the roll decayed from its 0.5° start. The Monte Carlo's onset lies between the highest upright H1/3 and the lowest that is not.\n\n| T01 (s) | K = 3 mean-square threshold (m) | √2 × (almost-sure estimate) | Monte Carlo on the ladder | onset bracket (m) | K = 3's error |\n|---|---|---|---|---|---|\n",
    );
    for (c, t) in cells.iter().zip(&t01) {
        md.push_str(&match c.hs_threshold_m {
            Some(thr) => cell_row(ctx, report, *t, thr)?,
            None => format!(
                "| {t} | none ({}) | | | | |\n",
                c.failure.as_deref().unwrap_or("stable")
            ),
        });
    }
    report.text_on_last(&md)
}

/// The table row of one cell: the stationary Monte Carlo on the ladder around the closure's
/// threshold `thr` (m) at T01 = `t` s, and the onset bracket it gives; quoted too.
fn cell_row(ctx: &Context, report: &mut Report, t: f64, thr: f64) -> anyhow::Result<String> {
    let hs: Vec<f64> = ladder(ctx)
        .iter()
        .map(|m| (m * thr * 100.0).round() / 100.0)
        .collect();
    let states: Vec<(f64, f64)> = hs.iter().map(|&h| (h, t)).collect();
    let mc = assess(
        ctx,
        &states,
        "closure = 2\nrealisations = 8\nduration_s = 1800.0\nthresholds_deg = [10.0]\ntarget_half_width = 0.3\nseed = 900",
    )?;
    let up: Vec<bool> = mc
        .sea_states
        .iter()
        .map(|s| s.monte_carlo.stationarity == Some(Stationarity::Upright))
        .collect();
    let rung = |upright: bool| {
        hs.iter()
            .zip(&up)
            .filter(move |(_, u)| **u == upright)
            .map(|(h, _)| *h)
    };
    let below = rung(true).fold(f64::NAN, f64::max);
    let above = rung(false).fold(f64::NAN, f64::min);
    let ladder_text: Vec<String> = hs
        .iter()
        .zip(&up)
        .map(|(h, u)| format!("{h}: {}", if *u { "upright" } else { "rolls" }))
        .collect();
    let error = match (below.is_finite(), above.is_finite()) {
        (true, true) => format!(
            "{:+.0} % to {:+.0} %",
            100.0 * (thr / above - 1.0),
            100.0 * (thr / below - 1.0)
        ),
        (false, true) => format!(
            "≥ {:+.0} % (rolls at every rung)",
            100.0 * (thr / above - 1.0)
        ),
        _ => "the Monte Carlo is upright on the whole ladder".into(),
    };
    for (k, v) in [
        ("closure", thr),
        ("mc_upright_up_to", below),
        ("mc_rolls_from", above),
    ] {
        if v.is_finite() {
            report.quote(
                &format!("threshold_check.t01_{t}.{k}_m"),
                &format!("threshold check at T01 {t} s: {k}"),
                "m",
                None,
                v,
            )?;
        }
    }
    Ok(format!(
        "| {t} | {thr:.2} | {:.2} | {} | ({below}, {above}] | {error} |\n",
        thr * std::f64::consts::SQRT_2,
        ladder_text.join(", ")
    ))
}
