//! p2 Tables 5–7, Figs 10, 11, 14 and 18: the moment equations of p2 eq 20 closed by
//! cumulant neglect of order 2, 3 (p2) and 4 (ours), for the C11-class hull from the DTC's
//! real lines and for the shared roll system (examples/moments_roll_dtc_c11dims.toml); p2's
//! own start (every moment 0.01) beside a consistent start; every order against the Monte
//! Carlo of the same model.

use std::collections::HashMap;
use std::f64::consts::PI;
use std::time::Instant;

use anyhow::Context as _;
use nalgebra::DMatrix;
use pararoll_closure::{
    ClosedMomentSystem, RollFilterCoefficients, RollFilterStart, SteadySource, SteadyStateOptions,
    cumulants_from_moments, moments_from_cumulants,
};
use pararoll_filter::{FitOptions, LinearFilter, fit_filter};
use pararoll_risk::PdfFamily;
use pararoll_spectra::{EncounterSpectrum, GrimEffectiveWave, Ittc};
use serde::Deserialize;

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_monte_carlo::{RollMoments, fitted_pdf_figure};
use crate::figures::p2_shared::{p2_filter, p2_restoring};
use crate::report::{Report, Status};
use pararoll_cli::chart::{LineChart, Series};

/// The moments p2's tables list: (name, exponents of X1, X2, X3).
pub const TABLE_MOMENTS: [(&str, [u8; 3]); 6] = [
    ("E[X1]", [1, 0, 0]),
    ("E[X1^2]", [2, 0, 0]),
    ("E[X2]", [0, 1, 0]),
    ("E[X2^2]", [0, 2, 0]),
    ("E[X3]", [0, 0, 1]),
    ("E[X3^2]", [0, 0, 2]),
];

/// p2's start value for every moment, and its transient (p2 §4.2: RK4, dt = 0.01 s).
const P2_START: f64 = 0.01;
const P2_DT_S: f64 = 0.01;
const P2_TRANSIENT_S: f64 = 3000.0;
/// Our consistent start: roll variance (5°)², the filter stationary, independent.
const START_ROLL_DEG: f64 = 5.0;

/// One closure solution.
#[derive(Debug, Clone)]
pub struct Case {
    /// Equations and higher moments per evaluation.
    pub equations: usize,
    /// Higher moments computed per evaluation.
    pub higher: usize,
    /// The moments of [`TABLE_MOMENTS`].
    pub moments: [f64; 6],
    /// E[X1ᵏ], k = 1…6, from the closure's cumulants (those above K zero).
    pub roll_raw: [f64; 6],
    /// How the state was obtained, in words.
    pub method: String,
    /// A stable root (not a time average or a stationary transient).
    pub stable_root: bool,
    /// Largest growth rate at the returned root and at the upright root, 1/s.
    pub growth_root_per_s: Option<f64>,
    /// Largest growth rate at the upright root, 1/s.
    pub growth_upright_per_s: Option<f64>,
    /// Relative peak-to-peak of E[X1²] over the last window of the transient.
    pub oscillation: f64,
    /// Wall time, s.
    pub seconds: f64,
    /// E[X1²] over time for the figures: (t_s, the six table moments).
    pub transient: Option<(Vec<f64>, Vec<[f64; 6]>)>,
}

/// Every case: key (system, start, K) with system `fn0`, `fn0_paper`, `fn004`, `shared` and
/// start `consistent` or `p2`.
#[derive(Debug, Default)]
pub struct ClosureResults {
    /// The solutions.
    pub cases: HashMap<(String, String, usize), Case>,
}

fn select(sys: &ClosedMomentSystem, m: &[f64]) -> [f64; 6] {
    std::array::from_fn(|i| {
        let mut e = vec![0u8; 8];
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
            let mut e = vec![0u8; 8];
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
    let sys = ClosedMomentSystem::new(&c.sde()?, k)?;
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
fn consistent_case(
    c: &RollFilterCoefficients,
    filter_covariance: &DMatrix<f64>,
    k: usize,
    record: bool,
) -> anyhow::Result<Case> {
    let t0 = Instant::now();
    let sys = ClosedMomentSystem::new(&c.sde()?, k)?;
    let start = |v: f64| {
        c.start(
            &sys,
            &RollFilterStart::Consistent {
                roll_variance_rad2: v,
                filter_covariance: filter_covariance.clone(),
                even_perturbation: 0.0,
            },
        )
    };
    let options = SteadyStateOptions {
        extra_starts: vec![start(0.0)?],
        record_every: if record { 25 } else { 0 },
        ..SteadyStateOptions::default()
    };
    let case = match sys.steady_state(&start(START_ROLL_DEG.to_radians().powi(2))?, &options) {
        Ok(s) => {
            let upright = s
                .roots
                .iter()
                .find(|r| {
                    r.moments
                        .iter()
                        .zip(&options.extra_starts[0])
                        .all(|(a, b)| (a - b).abs() < 1e-6 * (1.0 + b.abs()))
                })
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
            equations: sys.len(),
            higher: sys.higher_moments(),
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

/// The `[roll_filter]` table of examples/moments_roll_dtc_c11dims.toml.
#[derive(Debug, Deserialize)]
struct SharedFile {
    roll_filter: RollFilterCoefficients,
}

/// The shared roll system's coefficients (copied into examples/, provenance in docs/moments.md).
pub fn shared_coefficients() -> anyhow::Result<RollFilterCoefficients> {
    let path = crate::project_root().join("examples/moments_roll_dtc_c11dims.toml");
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let f: SharedFile = toml::from_str(&text).with_context(|| path.display().to_string())?;
    Ok(f.roll_filter)
}

/// The systems: label, coefficients, filter.
fn systems(
    ctx: &Context,
) -> anyhow::Result<Vec<(&'static str, RollFilterCoefficients, LinearFilter)>> {
    let p2 = p2_filter(ctx)?;
    let restoring = p2_restoring(ctx)?;
    let r = &ctx.reference;
    let lpp = restoring.ship.perpendiculars().lpp_m();
    let t_roll = r.p2("/ship_C11_table3/T_roll_s")?;
    let coefficients = |beta1: f64, f: &LinearFilter| -> anyhow::Result<RollFilterCoefficients> {
        Ok(RollFilterCoefficients {
            beta1,
            beta3: r.p2("/damping/Fn_0.00/beta3")?,
            omega0: 2.0 * PI / t_roll,
            gm_m: restoring.ship.particulars().gm_m,
            gamma: std::array::from_fn(|i| restoring.gz_fit.coefficients[i]),
            rho: restoring.dgm_fit.coefficients.clone(),
            alpha: f.alpha().to_vec(),
            k: f.k(),
        })
    };
    let speed = 0.04 * (9.81f64 * lpp).sqrt();
    let sea = Ittc::new(r.p2("/sea_state/H13_m")?, r.p2("/sea_state/T01_s")?)?;
    let encounter = EncounterSpectrum::new(GrimEffectiveWave::new(sea, lpp, PI)?, speed, PI)?;
    let fit_004 = fit_filter(&encounter, FitOptions::new(6))?.filter;
    let shared = shared_coefficients()?;
    let shared_filter = LinearFilter::new(shared.alpha.clone(), shared.k)?;
    Ok(vec![
        (
            "fn0",
            coefficients(r.p2("/damping/Fn_0.00/beta1")?, &p2.fit.filter)?,
            p2.fit.filter.clone(),
        ),
        (
            "fn0_paper",
            coefficients(r.p2("/damping/Fn_0.00/beta1")?, &p2.paper)?,
            p2.paper.clone(),
        ),
        (
            "fn004",
            coefficients(r.p2("/damping/Fn_0.04/beta1")?, &fit_004)?,
            fit_004,
        ),
        ("shared", shared, shared_filter),
    ])
}

/// Every closure solution, computed once.
pub fn closure_results(ctx: &Context) -> anyhow::Result<&ClosureResults> {
    if let Some(r) = ctx.p2_closure.get() {
        return Ok(r);
    }
    let mut out = ClosureResults::default();
    for (label, c, filter) in systems(ctx)? {
        let p = filter.stationary_covariance()?;
        let record = label == "fn0";
        out.cases.insert(
            (label.to_owned(), "p2".to_owned(), 2),
            p2_start_case(&c, 2)?,
        );
        for k in [2, 3, 4] {
            out.cases.insert(
                (label.to_owned(), "consistent".to_owned(), k),
                consistent_case(&c, &p, k, record && k <= 3)?,
            );
        }
    }
    let _ = ctx.p2_closure.set(out);
    ctx.p2_closure.get().context("closure cache")
}

fn case<'a>(
    res: &'a ClosureResults,
    system: &str,
    start: &str,
    k: usize,
) -> anyhow::Result<&'a Case> {
    res.cases
        .get(&(system.to_owned(), start.to_owned(), k))
        .with_context(|| format!("no closure case {system}/{start}/K={k}"))
}

const NOTE: &str = "The roll model is p2 eq 18 with the C11-class hull's γ (odd 9th-order GZ \
    fit) and ρ (12th-order ΔGM fit), ω0 = 2π/25.1 s, GM = 1.965 m and p2's damping, coupled \
    with the 6th-order filter into p2 eq 20. Two starts. **p2's**: every moment 0.01, RK4 at \
    0.01 s for 3000 s, the average of the last 30 % (p2 §4.2). Those numbers are not the \
    moments of any distribution, and they break the symmetry φ → −φ of the true stationary \
    law. **Ours (consistent)**: the moments of a Gaussian with zero means, roll variance \
    (5°)², the filter at its stationary covariance, roll independent of the filter; then the \
    closure crate's steady state: RK4 until every moment is stationary over a 300 s window \
    (relative peak-to-peak ≤ 1e-3), Newton from there and from the upright state, and the \
    Jacobian's eigenvalues at each root; an unstable root is never taken. **Why Gaussian \
    closure cannot see parametric roll from a consistent start**: with zero means, Isserlis' \
    theorem makes E[y φ²] and E[y φ φ̇] vanish, so ρ1, the term that pumps roll at twice its \
    frequency, drops out of every second-moment equation; the subspace where roll is \
    uncorrelated with the filter is invariant, and on it roll decays (proved in \
    crates/closure/tests/parametric.rs). The upright root is unstable off that subspace, which \
    p2's asymmetric start enters; its 2nd-order numbers are a time average of that \
    symmetry-broken, oscillating solution. From order 3 the third moments (E[φ² y]) are states \
    and the closure finds a stable rolling root.";

fn quote_case(
    report: &mut Report,
    prefix: &str,
    case: &Case,
    paper: &dyn Fn(&str) -> Option<f64>,
) -> anyhow::Result<()> {
    if case.moments[1].is_nan() {
        return report.text_on_last(&format!("`{prefix}`: {}", case.method));
    }
    for (i, (name, _)) in TABLE_MOMENTS.iter().enumerate() {
        report.quote(
            &format!("{prefix}.{name}"),
            &format!("{name} ({})", case.method),
            "rad, rad/s, m",
            paper(name),
            case.moments[i],
        )?;
    }
    report.quote(
        &format!("{prefix}.equations"),
        "number of moment equations",
        "—",
        None,
        case.equations as f64,
    )?;
    report.quote(
        &format!("{prefix}.solve_ms"),
        "generation and solution time",
        "ms",
        None,
        1e3 * case.seconds,
    )?;
    report.quote(
        &format!("{prefix}.stable_root"),
        "1 if the state is a stable root",
        "—",
        None,
        f64::from(u8::from(case.stable_root)),
    )?;
    if let Some(g) = case.growth_root_per_s {
        report.quote(
            &format!("{prefix}.growth_rate_per_s"),
            "largest real eigenvalue of the Jacobian at the root",
            "1/s",
            None,
            g,
        )?;
    }
    if let Some(g) = case.growth_upright_per_s {
        report.quote(
            &format!("{prefix}.upright_growth_rate_per_s"),
            "largest real eigenvalue at the upright root",
            "1/s",
            None,
            g,
        )?;
    }
    Ok(())
}

/// What p2's start gave, in words for a status line.
fn p2_start_words(p2s: &Case) -> String {
    if p2s.moments[1].is_nan() {
        format!(
            "from p2's own start (every moment 0.01) {}",
            p2s.method.trim_start_matches("p2's start: ")
        )
    } else {
        format!(
            "from p2's own start the 2nd-order closure oscillates (relative peak-to-peak of E[X1²] {:.2} over the last 30 %) and its time average has E[X1²] = {:.3} rad² (p2: 0.035)",
            p2s.oscillation, p2s.moments[1]
        )
    }
}

/// Below this roll variance (rad²; 0.06° r.m.s.) a closure state is the upright one.
const UPRIGHT_RAD2: f64 = 1e-6;

/// Table 5 (Fn = 0) and Table 6 (Fn = 0.04), 2nd-order closure, both starts.
pub fn tables_5_6(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let r = &ctx.reference;
    for (id, system, table, title) in [
        (
            "p2-table5",
            "fn0",
            "table5_Fn0.00",
            "p2 Table 5 — 2nd-order closure, Fn = 0",
        ),
        (
            "p2-table6",
            "fn004",
            "table6_Fn0.04",
            "p2 Table 6 — 2nd-order closure, Fn = 0.04",
        ),
    ] {
        let p2s = case(res, system, "p2", 2)?;
        let ours = case(res, system, "consistent", 2)?;
        report.section(id, title).text(NOTE).text(&format!(
            "{} equations, {} higher moments per evaluation. p2's start: {}; the relative peak-to-peak of E[X1²] over the averaging window is {:.2} (p2 too averages an oscillating solution). Consistent start: {}.",
            p2s.equations, p2s.higher, p2s.method, p2s.oscillation, ours.method
        ));
        let key = id.replace('-', ".");
        let paper = |name: &str| r.p2(&format!("/{table}/closure2/{name}")).ok();
        quote_case(report, &format!("{key}.closure2"), p2s, &paper)?;
        quote_case(report, &format!("{key}.closure2_consistent"), ours, &paper)?;
        if system == "fn0" {
            quote_case(
                report,
                &format!("{key}.closure2_paper_filter"),
                case(res, "fn0_paper", "p2", 2)?,
                &paper,
            )?;
            let status = if ours.moments[1] > UPRIGHT_RAD2 {
                Status::StandIn(
                    "2nd-order closure with the C11-class hull from real lines".to_owned(),
                )
            } else {
                Status::Partial(format!(
                    "{}; from a consistent start the 2nd-order closure ends at the upright state (E[X1²] = {:.1e}), which is unstable: Gaussian closure cannot see parametric roll (symmetry, see the section)",
                    p2_start_words(p2s),
                    ours.moments[1]
                ))
            };
            report.set_status(id, status)?;
        }
    }
    Ok(())
}

/// Table 7 (3rd order) and our 4th order, consistent start.
pub fn table_7(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let r = &ctx.reference;
    report
        .section(
            "p2-table7",
            "p2 Table 7 — 3rd-order closure, and our 4th order",
        )
        .text(NOTE);
    for (system, fn_key) in [("fn0", "Fn_0.00"), ("fn004", "Fn_0.04")] {
        let paper = |name: &str| r.p2(&format!("/table7_closure3/{fn_key}/{name}")).ok();
        quote_case(
            report,
            &format!("p2.table7.closure3.{system}"),
            case(res, system, "consistent", 3)?,
            &paper,
        )?;
        quote_case(
            report,
            &format!("p2.closure4.{system}"),
            case(res, system, "consistent", 4)?,
            &|_| None,
        )?;
    }
    let paper = |name: &str| r.p2(&format!("/table7_closure3/Fn_0.00/{name}")).ok();
    quote_case(
        report,
        "p2.table7.closure3_paper_filter.fn0",
        case(res, "fn0_paper", "consistent", 3)?,
        &paper,
    )?;
    quote_case(
        report,
        "p2.closure4_paper_filter.fn0",
        case(res, "fn0_paper", "consistent", 4)?,
        &|_| None,
    )?;
    let k3 = case(res, "fn0", "consistent", 3)?;
    if !(k3.stable_root && k3.moments[1] > UPRIGHT_RAD2) {
        report.set_status(
            "p2-table7",
            Status::NotReproduced(format!(
                "the 3rd-order closure finds no stable rolling root: {}",
                k3.method
            )),
        )?;
    }
    Ok(())
}

/// Closure of every order against the Monte Carlo of the same model: E[X1²], E[X1⁴], kurtosis.
pub fn against_monte_carlo(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let mc = ctx
        .p2_monte_carlo
        .lock()
        .map_err(|_| anyhow::anyhow!("Monte Carlo cache poisoned"))?
        .clone();
    let mut mc = mc;
    if !mc.contains_key("shared") {
        let c = shared_coefficients()?;
        let model = pararoll_ship::RollModel::new(
            c.beta1,
            c.beta3,
            c.omega0,
            c.gm_m,
            pararoll_ship::Restoring::OddPolynomial(c.gamma),
            pararoll_ship::GmVariation::Polynomial(c.rho.clone()),
        )?;
        let filter = LinearFilter::new(c.alpha.clone(), c.k)?;
        let runs = crate::figures::p2_monte_carlo::sde_runs(
            &model,
            &filter,
            ctx.realisations(100, 10),
            44,
        )?;
        mc.insert(
            "shared".to_owned(),
            crate::figures::p2_monte_carlo::roll_moments(&runs),
        );
    }
    let id = "p2-closure-mc";
    report.section(id, "Closure against Monte Carlo — E[X1²], E[X1⁴] and kurtosis by closure order").text(
        "Each order's steady roll moments beside the Monte Carlo of the same model (8-state SDE, Euler–Maruyama at 0.001 s, 1 h per realisation from 5° roll with the filter stationary; 95 % intervals from the spread between realisations, the kurtosis's by the jackknife). `fn0` and `fn004` are the C11-class hull at Fn = 0 and 0.04 with our fitted filters; `shared` is examples/moments_roll_dtc_c11dims.toml (the DTC's lines at the C11's dimensions, 4 ρ terms, p2's Table 1 filter). K = 2 is given from p2's start (its time average) and from the consistent start; K = 3 and 4 from the consistent start. E[X1⁴] at K = 2 and 3 follows from cumulants up to K with the rest zero: Gaussian in roll, so their kurtosis is 3.",
    );
    let mut claims = Vec::new();
    for system in ["fn0", "fn004", "shared"] {
        let Some(m) = mc.get(system) else {
            report.text_on_last(&format!(
                "`{system}`: no Monte Carlo in this run (run p2-table4 too)."
            ))?;
            continue;
        };
        let rows: Vec<(String, &Case)> = vec![
            ("closure2_p2_start".to_owned(), case(res, system, "p2", 2)?),
            ("closure2".to_owned(), case(res, system, "consistent", 2)?),
            ("closure3".to_owned(), case(res, system, "consistent", 3)?),
            ("closure4".to_owned(), case(res, system, "consistent", 4)?),
        ];
        let base = format!("p2.closure_mc.{system}");
        report.quote(
            &format!("{base}.mc.E[X1^2]"),
            &format!("{system}: Monte Carlo E[X1²] ({} × 1 h)", m.realisations),
            "rad²",
            None,
            m.ex2.0,
        )?;
        report.quote(
            &format!("{base}.mc.E[X1^2].ci95"),
            &format!("{system}: its 95 % half-width"),
            "rad²",
            None,
            m.ex2.1,
        )?;
        report.quote(
            &format!("{base}.mc.E[X1^4]"),
            &format!("{system}: Monte Carlo E[X1⁴]"),
            "rad⁴",
            None,
            m.ex4.0,
        )?;
        report.quote(
            &format!("{base}.mc.E[X1^4].ci95"),
            &format!("{system}: its 95 % half-width"),
            "rad⁴",
            None,
            m.ex4.1,
        )?;
        report.quote(
            &format!("{base}.mc.kurtosis"),
            &format!("{system}: Monte Carlo kurtosis of roll"),
            "—",
            None,
            m.kurtosis.0,
        )?;
        report.quote(
            &format!("{base}.mc.kurtosis.ci95"),
            &format!("{system}: its 95 % half-width (jackknife)"),
            "—",
            None,
            m.kurtosis.1,
        )?;
        let mut rel = HashMap::new();
        for (name, c) in &rows {
            if c.roll_raw[1].is_nan() {
                report.text_on_last(&format!("`{system}` {name}: {}", c.method))?;
                continue;
            }
            let (e2, e4) = (c.roll_raw[1], c.roll_raw[3]);
            let d = e2 / m.ex2.0 - 1.0;
            rel.insert(name.clone(), d);
            report.quote(
                &format!("{base}.{name}.E[X1^2]"),
                &format!("{system}: E[X1²], {name}"),
                "rad²",
                None,
                e2,
            )?;
            report.quote(
                &format!("{base}.{name}.E[X1^2].relative_to_mc"),
                &format!("{system}: E[X1²] of {name} / Monte Carlo − 1"),
                "—",
                None,
                d,
            )?;
            report.quote(
                &format!("{base}.{name}.E[X1^4]"),
                &format!("{system}: E[X1⁴], {name}"),
                "rad⁴",
                None,
                e4,
            )?;
            report.quote(
                &format!("{base}.{name}.kurtosis"),
                &format!("{system}: kurtosis, {name}"),
                "—",
                None,
                e4 / (e2 * e2),
            )?;
        }
        // p2's claims, checked on our numbers.
        if let (Some(d2), Some(d3)) = (rel.get("closure2_p2_start"), rel.get("closure3")) {
            claims.push(format!(
                "`{system}`: K = 3 is {} K = 2 (p2's start): |ΔE[X1²]| {:.0} % against {:.0} %",
                if d3.abs() < d2.abs() {
                    "closer to the Monte Carlo than"
                } else {
                    "not closer than"
                },
                100.0 * d3.abs(),
                100.0 * d2.abs()
            ));
        }
        let k2 = case(res, system, "p2", 2)?;
        let k3 = case(res, system, "consistent", 3)?;
        claims.push(if k2.oscillation.is_nan() {
            format!(
                "`{system}`: at K = 2 from p2's start nothing oscillates to compare ({}); K = 3 is {} (relative peak-to-peak over the last window {:.1e})",
                k2.method,
                if k3.oscillation < 1e-2 { "stationary" } else { "not stationary" },
                k3.oscillation
            )
        } else {
            format!(
                "`{system}`: the oscillation of E[X1²] {} at K = 3 (relative peak-to-peak over the last window {:.1e} at K = 3, {:.2} at K = 2 from p2's start)",
                if k3.oscillation < 1e-2 && k2.oscillation > 1e-2 { "vanishes" } else { "does not vanish" },
                k3.oscillation,
                k2.oscillation
            )
        });
    }
    if !claims.is_empty() {
        report.text_on_last(&format!(
            "p2's claims on our numbers: {}.",
            claims.join("; ")
        ))?;
    }
    Ok(())
}

fn transient_figure(
    ctx: &Context,
    report: &mut Report,
    id: &str,
    title: &str,
    lines: &[(&str, &Case, usize)],
) -> anyhow::Result<()> {
    let mut table = CsvTable::new();
    let mut series = Vec::new();
    for (label, case, i) in lines {
        let Some((t, states)) = case.transient.as_ref() else {
            report.text_on_last(&format!(
                "{id}, {label}: no transient to draw ({})",
                case.method
            ))?;
            continue;
        };
        let v: Vec<f64> = states.iter().map(|s| s[*i]).collect();
        series.push(Series::line(
            format!("{} ({label})", TABLE_MOMENTS[*i].0),
            t.iter().copied().zip(v.iter().copied()).collect(),
        ));
        let name = format!(
            "{}_{label}",
            TABLE_MOMENTS[*i].0.replace(['[', ']', '^'], "_")
        );
        table = table
            .column(format!("t_{name}_s"), t.clone())
            .column(name, v);
    }
    table.write(&ctx.data_path(id))?;
    LineChart {
        title: title.to_owned(),
        x_label: "t [s]".to_owned(),
        y_label: "moment".to_owned(),
        series,
    }
    .render(&ctx.figure_stem(id))?;
    report.figure_on_last(id)
}

/// Figs 10 and 11: the 2nd-order transients (both starts); Fig 18: the 3rd-order one; Fig 14:
/// PDFs fitted to the best order's moments.
pub fn figures(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let p2s = case(res, "fn0", "p2", 2)?;
    let k2 = case(res, "fn0", "consistent", 2)?;
    let k3 = case(res, "fn0", "consistent", 3)?;
    let k4 = case(res, "fn0", "consistent", 4)?;
    report
        .section(
            "p2-fig10",
            "p2 Figures 10, 11 and 18 — moment transients (C11-class hull, real lines, Fn = 0)",
        )
        .text(NOTE);
    transient_figure(
        ctx,
        report,
        "p2-fig10",
        "p2 Fig 10: E[X1²], 2nd-order closure",
        &[("p2's start", p2s, 1), ("consistent start", k2, 1)],
    )?;
    transient_figure(
        ctx,
        report,
        "p2-fig11",
        "p2 Fig 11: moments of X1, X2, X3, 2nd-order closure from p2's start",
        &[
            ("p2", p2s, 0),
            ("p2", p2s, 1),
            ("p2", p2s, 2),
            ("p2", p2s, 3),
            ("p2", p2s, 4),
            ("p2", p2s, 5),
        ],
    )?;
    transient_figure(
        ctx,
        report,
        "p2-fig18",
        "p2 Fig 18: E[X1²], E[X2²], 3rd-order closure, consistent start",
        &[("K = 3", k3, 1), ("K = 3", k3, 3)],
    )?;
    report.set_status(
        "p2-fig10",
        Status::Partial(format!(
            "{}; from a consistent start the 2nd-order transient decays to the upright state; Fig 18's 3rd-order transient {}",
            p2_start_words(p2s),
            if k3.transient.is_some() && k3.stable_root { "settles on a stable rolling root" } else { "does not settle" }
        )),
    )?;
    // Fig 14: type 1 and type 2 fitted to the 4th-order closure's roll moments.
    let mc = ctx
        .p2_monte_carlo
        .lock()
        .map_err(|_| anyhow::anyhow!("Monte Carlo cache poisoned"))?
        .get("fn0")
        .cloned();
    match (mc, k4.stable_root) {
        (Some(RollMoments { histogram, .. }), true) => {
            fitted_pdf_figure(
                ctx,
                report,
                "p2-fig14",
                "0",
                &histogram,
                &k4.roll_raw,
                k4.roll_raw[1] - k4.roll_raw[0].powi(2),
                &[PdfFamily::Type1, PdfFamily::Type2],
                "4th-order closure moments",
            )?;
            report.set_status(
                "p2-fig14",
                Status::StandIn("type 1 and type 2 PDFs fitted to the 4th-order closure's roll moments of the C11-class hull (the best order: it carries the 4th cumulant), over the SDE histogram".to_owned()),
            )?;
        }
        (None, _) => report
            .text_on_last("Fig 14 needs the Monte Carlo histogram of p2-table4; run it too.")?,
        (_, false) => report.text_on_last(&format!(
            "Fig 14: the 4th-order closure has no stable root ({}).",
            k4.method
        ))?,
    }
    Ok(())
}
