//! The closure solutions behind p2 Tables 5–7 and Figs 10, 11, 14 and 18: for each system
//! (the C11-class hull at Fn = 0 with our and p2's filter, at Fn = 0.04, and the shared roll
//! system) p2's own start at order 2 and the consistent start at orders 2, 3 and 4, computed
//! once per run through the closure crate's steady state.

use std::collections::HashMap;
use std::time::Instant;

use anyhow::Context as _;
use pararoll_closure::{
    ClosedMomentSystem, SteadySource, SteadyStateOptions, cumulants_from_moments,
    moments_from_cumulants, up_to_order,
};
use pararoll_filter::LinearFilter;
use pararoll_ship::{RollFilterCoefficients, RollFilterParams, RollFilterStart};
use serde::Deserialize;

use crate::context::Context;
use crate::figures::p2_shared::{p2_filter, p2_filter_fn004, p2_restoring};
use crate::shared_results::{Case, ClosureResults};

/// The moments p2's tables list: (name, exponents of X1, X2, X3).
pub const TABLE_MOMENTS: [(&str, [u8; 3]); 6] = [
    ("E[X1]", [1, 0, 0]),
    ("E[X1^2]", [2, 0, 0]),
    ("E[X2]", [0, 1, 0]),
    ("E[X2^2]", [0, 2, 0]),
    ("E[X3]", [0, 0, 1]),
    ("E[X3^2]", [0, 0, 2]),
];

/// The unit of each of [`TABLE_MOMENTS`]: X1 is roll (rad), X2 roll rate (rad/s), X3 the
/// effective wave (m).
pub const TABLE_MOMENT_UNITS: [&str; 6] = ["rad", "rad²", "rad/s", "rad²/s²", "m", "m²"];

/// p2's start value for every moment, and its transient (p2 §4.2: RK4, dt = 0.01 s).
const P2_START: f64 = 0.01;
const P2_DT_S: f64 = 0.01;
const P2_TRANSIENT_S: f64 = 3000.0;
/// Our consistent start: roll variance (5°)², the filter stationary, independent.
const START_ROLL_DEG: f64 = 5.0;

fn select(sys: &ClosedMomentSystem, m: &[f64]) -> [f64; 6] {
    std::array::from_fn(|i| {
        let mut e = vec![0u8; sys.state_dimension()];
        e[..3].copy_from_slice(&TABLE_MOMENTS[i].1);
        sys.position(&e).map_or(f64::NAN, |p| m[p])
    })
}

/// E[X1ᵏ], k = 1…6, implied by the state moments with cumulants above K set to zero.
fn roll_raw(sys: &ClosedMomentSystem, m: &[f64]) -> [f64; 6] {
    let low: HashMap<Vec<u8>, f64> = sys
        .indices()
        .iter()
        .cloned()
        .zip(m.iter().copied())
        .collect();
    let kappa = cumulants_from_moments(sys.indices(), &low);
    let want: Vec<Vec<u8>> = (1..=6u8)
        .map(|k| {
            let mut e = vec![0u8; sys.state_dimension()];
            e[0] = k;
            e
        })
        .collect();
    let raw = moments_from_cumulants(&want, &kappa);
    std::array::from_fn(|i| raw[&want[i]])
}

fn e_x1sq_spread(states: &[[f64; 6]]) -> f64 {
    let v: Vec<f64> = states.iter().map(|s| s[1]).collect();
    let mean = v.iter().sum::<f64>() / v.len().max(1) as f64;
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        });
    (hi - lo) / mean.abs().max(1e-300)
}

/// p2's way: RK4 from every moment = 0.01 for 3000 s, the average of the last 30 %.
fn p2_start_case(c: &RollFilterCoefficients, k: usize) -> anyhow::Result<Case> {
    let t0 = Instant::now();
    let sys = ClosedMomentSystem::new(c.sde(), k)?;
    let initial = c.start(&sys, &RollFilterStart::AllMoments(P2_START))?;
    let (moments, raw, oscillation, transient, method) =
        match sys.transient(&initial, P2_DT_S, P2_TRANSIENT_S, 100) {
            Ok(tr) => {
                let (avg, _) = tr.average_from(0.7 * P2_TRANSIENT_S);
                let states: Vec<[f64; 6]> = tr.states.iter().map(|s| select(&sys, s)).collect();
                let window: Vec<[f64; 6]> = tr
                    .times_s
                    .iter()
                    .zip(&states)
                    .filter(|(t, _)| **t >= 0.7 * P2_TRANSIENT_S)
                    .map(|(_, s)| *s)
                    .collect();
                (
                    select(&sys, &avg),
                    roll_raw(&sys, &avg),
                    e_x1sq_spread(&window),
                    Some((tr.times_s.clone(), states)),
                    "time average of the last 30 % of p2's transient".to_owned(),
                )
            }
            Err(e) => (
                [f64::NAN; 6],
                [f64::NAN; 6],
                f64::NAN,
                None,
                format!("p2's start: {e}"),
            ),
        };
    Ok(Case {
        equations: sys.len(),
        higher: sys.higher_moments(),
        moments,
        roll_raw: raw,
        method,
        stable_root: false,
        growth_root_per_s: None,
        growth_upright_per_s: None,
        oscillation,
        seconds: t0.elapsed().as_secs_f64(),
        transient,
    })
}

/// Ours: the consistent start, the library's steady state with stability (the upright state
/// as a further Newton start).
fn consistent_case(c: &RollFilterCoefficients, k: usize, record: bool) -> anyhow::Result<Case> {
    let t0 = Instant::now();
    let options = SteadyStateOptions {
        record_every: if record { 25 } else { 0 },
        ..SteadyStateOptions::default()
    };
    let case = match c.consistent_steady_state(k, START_ROLL_DEG.to_radians().powi(2), &options) {
        Ok((sys, s)) => {
            // The upright root: no roll (it may also be where the transient ended).
            let roll = sys.moment_position(&[(0, 2)]);
            let upright = s
                .roots
                .iter()
                .find(|r| roll.is_some_and(|i| r.moments[i].abs() < 1e-12))
                .map(|r| r.largest_growth_rate_per_s);
            let (method, stable_root, growth) = match s.source {
                SteadySource::Root(i) => (
                    "stable root of the closed equations (Newton from the stationary transient)"
                        .to_owned(),
                    true,
                    Some(s.roots[i].largest_growth_rate_per_s),
                ),
                SteadySource::StationaryTransient => (
                    format!(
                        "stationary transient at {:.0} s; no stable root ({})",
                        s.transient_end_s,
                        s.notes.join("; ")
                    ),
                    false,
                    None,
                ),
            };
            let transient = s.transient.as_ref().map(|(t, states)| {
                (
                    t.clone(),
                    states.iter().map(|m| select(&sys, m)).collect::<Vec<_>>(),
                )
            });
            Case {
                equations: sys.len(),
                higher: sys.higher_moments(),
                moments: select(&sys, &s.moments),
                roll_raw: roll_raw(&sys, &s.moments),
                method,
                stable_root,
                growth_root_per_s: growth,
                growth_upright_per_s: upright,
                oscillation: s.window_peak_to_peak,
                seconds: t0.elapsed().as_secs_f64(),
                transient,
            }
        }
        Err(e) => Case {
            // The state moments up to order K of the 8 states; higher ones unknown here.
            equations: up_to_order(8, k).len(),
            higher: 0,
            moments: [f64::NAN; 6],
            roll_raw: [f64::NAN; 6],
            method: e.to_string(),
            stable_root: false,
            growth_root_per_s: None,
            growth_upright_per_s: None,
            oscillation: f64::NAN,
            seconds: t0.elapsed().as_secs_f64(),
            transient: None,
        },
    };
    Ok(case)
}

/// The `[roll_filter]` table of examples/moments_roll_c11_class.toml.
#[derive(Debug, Deserialize)]
struct SharedFile {
    roll_filter: RollFilterCoefficients,
}

/// The shared roll system's coefficients (copied into examples/, provenance in docs/moments.md).
pub fn shared_coefficients() -> anyhow::Result<RollFilterCoefficients> {
    let path = crate::project_root().join("examples/moments_roll_c11_class.toml");
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let f: SharedFile = toml::from_str(&text).with_context(|| path.display().to_string())?;
    Ok(f.roll_filter)
}

/// The systems: label and coefficients (the filter is in them).
fn systems(ctx: &Context) -> anyhow::Result<Vec<(&'static str, RollFilterCoefficients)>> {
    let p2 = p2_filter(ctx)?;
    let restoring = p2_restoring(ctx)?;
    let coefficients = |beta1: f64, f: &LinearFilter| -> anyhow::Result<RollFilterCoefficients> {
        Ok(RollFilterParams {
            beta1,
            beta3: ctx.p2.damping_fn0.beta3_s_per_rad2,
            omega0: ctx.p2.omega0_rad_s(),
            gm_m: restoring.ship.particulars().gm_m,
            gamma: std::array::from_fn(|i| restoring.gz_fit.coefficients[i]),
            rho: restoring.dgm_fit.coefficients.clone(),
            alpha: f.alpha().to_vec(),
            k: f.k(),
        }
        .check()?)
    };
    let fit_004 = &p2_filter_fn004(ctx)?.fit.filter;
    Ok(vec![
        (
            "fn0",
            coefficients(ctx.p2.damping_fn0.beta1_per_s, &p2.fit.filter)?,
        ),
        (
            "fn0_paper",
            coefficients(ctx.p2.damping_fn0.beta1_per_s, &p2.paper)?,
        ),
        (
            "fn004",
            coefficients(ctx.p2.damping_fn004.beta1_per_s, fit_004)?,
        ),
        ("shared", shared_coefficients()?),
    ])
}

/// Every closure solution, computed once.
pub fn closure_results(ctx: &Context) -> anyhow::Result<&ClosureResults> {
    if let Some(r) = ctx.p2_closure.get() {
        return Ok(r);
    }
    let mut out = ClosureResults::default();
    for (label, c) in systems(ctx)? {
        let record = label == "fn0";
        out.cases.insert(
            (label.to_owned(), "p2".to_owned(), 2),
            p2_start_case(&c, 2)?,
        );
        for k in [2, 3, 4] {
            out.cases.insert(
                (label.to_owned(), "consistent".to_owned(), k),
                consistent_case(&c, k, record && k <= 3)?,
            );
        }
    }
    let _ = ctx.p2_closure.set(out);
    ctx.p2_closure.get().context("closure cache")
}

/// The case (system, start, order), or an error naming it.
pub fn case<'a>(
    res: &'a ClosureResults,
    system: &str,
    start: &str,
    k: usize,
) -> anyhow::Result<&'a Case> {
    res.cases
        .get(&(system.to_owned(), start.to_owned(), k))
        .with_context(|| format!("no closure case {system}/{start}/K={k}"))
}
