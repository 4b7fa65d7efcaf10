//! The method map's tables near the threshold (T01 = 10 s, Fn = 0; the mean-square threshold
//! of closure K = 3 there is about 1.3 m): p2's protocol, the stationary protocol, K = 3,
//! K = 4 and stochastic averaging side by side; the raw and declustered rates; and the GPD
//! tail fitted to the cluster peaks over 10°, its 20° rate against a long Monte Carlo.

use pararoll_assess::{AssessmentResult, SeaStateResult, Stationarity};
use pararoll_risk::RateEstimate;

use crate::context::Context;
use crate::figures::method_map::{assess, stationary_e2};
use crate::report::Report;

const T01_S: f64 = 10.0;

/// H1/3 of the near-threshold sea states, m.
fn heights(ctx: &Context) -> Vec<f64> {
    if ctx.quick {
        vec![1.6, 4.0]
    } else {
        vec![1.2, 1.6, 2.0, 2.5, 3.0, 4.0]
    }
}

fn states(hs: &[f64]) -> Vec<(f64, f64)> {
    hs.iter().map(|&h| (h, T01_S)).collect()
}

/// A number with its interval, or a dash.
fn with_interval(v: Option<f64>, i: Option<[f64; 2]>) -> String {
    match (v, i) {
        (Some(v), Some([lo, hi])) => format!("{v:.3e} ({lo:.2e}–{hi:.2e})"),
        (Some(v), None) => format!("{v:.3e}"),
        _ => "–".into(),
    }
}

fn verdict(s: &SeaStateResult) -> &'static str {
    match s.monte_carlo.stationarity {
        Some(Stationarity::Stationary) => "stationary",
        Some(Stationarity::Upright) => "upright",
        Some(Stationarity::NotStationary { .. }) => "not stationary",
        None => "–",
    }
}

/// The methods side by side at each near-threshold sea state.
pub fn near_threshold(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let hs = heights(ctx);
    let stationary = assess(
        ctx,
        &states(&hs),
        "closure = 3\nrealisations = 8\nduration_s = 1800.0\nthresholds_deg = [10.0, 20.0]\ntarget_half_width = 0.1\nseed = 600",
    )?;
    let p2 = assess(
        ctx,
        &states(&hs),
        &format!(
            "closure = 2\nprotocol = \"p2\"\nrealisations = {}\nduration_s = 3600.0\nthresholds_deg = [10.0, 20.0]\nseed = 601",
            ctx.realisations(20, 10)
        ),
    )?;
    // K = 4 costs about 8.5 s a sea state: the full reproduction only.
    let k4 = if ctx.quick {
        None
    } else {
        Some(assess(
            ctx,
            &states(&hs),
            "closure = 4\nprotocol = \"p2\"\nrealisations = 1\nduration_s = 1.0\nthresholds_deg = [10.0]",
        )?)
    };
    let mut md = String::from(
        "\n**Near the threshold** (T01 = 10 s, Fn = 0). E[X1²] in rad², 95 % intervals from the spread between independent paths. p2's protocol: paths of 1 h from 5°, no burn-in.\n\n| H1/3 (m) | p2's protocol | stationary protocol | paths, burn-in (s), verdict | K = 3 | K = 4 | averaging |\n|---|---|---|---|---|---|---|\n",
    );
    for (i, h) in hs.iter().enumerate() {
        let (s, q) = (&stationary.sea_states[i], &p2.sea_states[i]);
        let k4_e2 = k4
            .as_ref()
            .and_then(|r| r.sea_states[i].closure.e_x1_sq_rad2);
        md.push_str(&format!(
            "| {h} | {} | {} | {}, {:.0}, {} | {} | {} | {} |\n",
            with_interval(Some(q.monte_carlo.e_x1_sq_rad2), q.monte_carlo.e_x1_sq_95),
            with_interval(Some(s.monte_carlo.e_x1_sq_rad2), s.monte_carlo.e_x1_sq_95),
            s.monte_carlo.realisations,
            s.monte_carlo.burn_in_s,
            verdict(s),
            with_interval(s.closure.e_x1_sq_rad2, None),
            if ctx.quick {
                "(full run)".into()
            } else {
                with_interval(k4_e2, None)
            },
            with_interval(s.averaging.e_x1_sq_rad2, None),
        ));
        quote_state(report, *h, s, q, k4_e2)?;
    }
    md.push_str(&rates_table(&stationary, &hs)?);
    report.text_on_last(&md)
}

/// Summary keys of one near-threshold sea state.
fn quote_state(
    report: &mut Report,
    h: f64,
    s: &SeaStateResult,
    q: &SeaStateResult,
    k4: Option<f64>,
) -> anyhow::Result<()> {
    let key = |k: &str| format!("method_table.hs_{h}.{k}");
    report.quote(
        &key("p2_protocol.e_x1_sq"),
        &format!("E[X1²] under p2's protocol, H1/3 {h} m, T01 10 s"),
        "rad²",
        None,
        q.monte_carlo.e_x1_sq_rad2,
    )?;
    if let Some(e) = stationary_e2(s) {
        report.quote(
            &key("stationary.e_x1_sq"),
            &format!("E[X1²] under the stationary protocol (0: upright), H1/3 {h} m"),
            "rad²",
            None,
            e,
        )?;
    }
    report.quote(
        &key("stationary.paths"),
        "paths the stationary protocol ran",
        "—",
        None,
        s.monte_carlo.realisations as f64,
    )?;
    report.quote(
        &key("stationary.burn_in_s"),
        "its burn-in",
        "s",
        None,
        s.monte_carlo.burn_in_s,
    )?;
    for (k, v) in [
        ("k3.e_x1_sq", s.closure.e_x1_sq_rad2),
        ("k4.e_x1_sq", k4),
        ("averaging.e_x1_sq", s.averaging.e_x1_sq_rad2),
    ] {
        if let Some(v) = v {
            report.quote(
                &key(k),
                &format!("E[X1²] by {}, H1/3 {h} m", k.split('.').next().unwrap_or(k)),
                "rad²",
                None,
                v,
            )?;
        }
    }
    Ok(())
}

/// Raw entries with the Poisson interval that treats them as independent, against the
/// declustered clusters with the extremal index and the over-dispersed interval.
fn rates_table(r: &AssessmentResult, hs: &[f64]) -> anyhow::Result<String> {
    let mut md = String::from(
        "\n**Rates** under the stationary protocol. Raw entries into |φ| > c come in bursts; their Poisson interval treats them as independent, which they are not. Clusters: entries declustered by runs of two roll periods; θ = clusters/entries; the cluster rate's interval allows for over-dispersion between paths (dispersion s²/m̄ of the per-path counts).\n\n| H1/3 (m) | c | raw entries per h (Poisson 95 %) | clusters per h (over-dispersed 95 %) | θ | dispersion |\n|---|---|---|---|---|---|\n",
    );
    for (i, h) in hs.iter().enumerate() {
        let s = &r.sea_states[i];
        let hours = s.monte_carlo.realisations as f64 * s.monte_carlo.duration_s / 3600.0;
        for t in &s.thresholds {
            let naive = RateEstimate::from_counts(t.mc_entries, hours, 0.95)?;
            md.push_str(&format!(
                "| {h} | {}° | {:.3} ({:.3}–{:.3}) | {:.3} ({:.3}–{:.3}) | {} | {:.2} |\n",
                t.threshold_deg,
                t.entry_rate_per_h,
                naive.lower_per_h,
                naive.upper_per_h,
                t.rate_per_h,
                t.rate_95[0],
                t.rate_95[1],
                t.extremal_index.map_or("–".into(), |x| format!("{x:.2}")),
                t.dispersion
            ));
        }
    }
    Ok(md)
}

/// The GPD tail: fitted to the cluster peaks over 10° of a short stationary run, its rate of
/// clusters beyond 20° with a 95 % interval, against the 20° cluster rate of a long, separate
/// stationary run.
pub fn tail_check(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    // Sea states where 10° lies in the tail (r.m.s. roll a few degrees), so that the peaks
    // over it are a tail sample and its clusters at 20° are the 10° clusters that reach 20°.
    let hs: Vec<f64> = if ctx.quick {
        vec![2.5]
    } else {
        vec![2.2, 2.5, 3.0]
    };
    let short = assess(
        ctx,
        &states(&hs),
        "closure = 2\nrealisations = 8\nduration_s = 1800.0\nthresholds_deg = [10.0, 20.0]\ntarget_half_width = 0.5\nseed = 700",
    )?;
    let long = assess(
        ctx,
        &states(&hs),
        &format!(
            "closure = 2\nrealisations = {}\nduration_s = 3600.0\nthresholds_deg = [10.0, 20.0]\ntarget_half_width = 0.9\nseed = 800",
            ctx.realisations(64, 16)
        ),
    )?;
    let mut md = String::from(
        "\n**The tail beyond the data.** A generalized Pareto distribution fitted to the cluster peaks over 10° of a short run (8 paths × 30 min), its rate of clusters beyond 20° (profile-likelihood interval of the tail combined with the count's), against the 20° cluster rate of a long, separate run. At these sea states 10° lies in the tail of the roll (r.m.s. a few degrees), where a cluster over 10° that reaches 20° is one cluster over 20°; in sustained heavy roll (r.m.s. near 10°) the peaks over 10° are not a tail sample and the two rates differ:\n\n| H1/3 (m) | GPD rate beyond 20° (1/h, 95 %) | long run's cluster rate beyond 20° (1/h, 95 %) | inside |\n|---|---|---|---|\n",
    );
    for (i, h) in hs.iter().enumerate() {
        let (s, l) = (
            &short.sea_states[i].thresholds[1],
            &long.sea_states[i].thresholds[1],
        );
        let inside = match s.tail_rate_95 {
            Some([lo, hi]) => lo <= l.rate_per_h && l.rate_per_h <= hi,
            None => false,
        };
        md.push_str(&format!(
            "| {h} | {} | {:.3} ({:.3}–{:.3}) | {} |\n",
            with_interval(s.tail_rate_per_h, s.tail_rate_95),
            l.rate_per_h,
            l.rate_95[0],
            l.rate_95[1],
            if inside { "yes" } else { "**no**" }
        ));
        let key = |k: &str| format!("method_table.tail.hs_{h}.{k}");
        if let Some(v) = s.tail_rate_per_h {
            report.quote(
                &key("gpd_rate_per_h"),
                &format!("GPD rate of clusters beyond 20° from the peaks over 10°, H1/3 {h} m"),
                "1/h",
                None,
                v,
            )?;
        }
        report.quote(
            &key("long_run_rate_per_h"),
            &format!("long run's rate of clusters beyond 20°, H1/3 {h} m"),
            "1/h",
            None,
            l.rate_per_h,
        )?;
        report.quote(
            &key("inside"),
            "1 if the long run's rate lies inside the GPD's interval",
            "—",
            None,
            f64::from(u8::from(inside)),
        )?;
    }
    report.text_on_last(&md)
}
