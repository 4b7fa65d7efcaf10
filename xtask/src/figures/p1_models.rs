//! p1 §1.2–1.4 model figures: Fig 1.2 (roll in the resonant state), a damped Ince–Strutt chart
//! with the 1-DOF threshold, and the spring–double pendulum's energy exchange.

use pararoll_numeric::GRAVITY_M_S2;

use pararoll_integrate::{
    BlowUp, Every, IntegrateError, LargestAbs, LargestAbsOf, Rk4Path, Rows, TimeGrid, UpCrossings,
    run_path,
};
use pararoll_ship::{
    ParametricPendulum, SpringDoublePendulumParams, chart_ratio_p, floquet_threshold,
    one_dof_threshold,
};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::report::{Report, Status};
use pararoll_plot::{LineChart, Series};

/// Damping ratio μ/ω0 of the stand-in.
const MU_OVER_OMEGA0: f64 = 0.02;
/// GM modulation p = GM_a/GM_m of Fig 1.2 (above the threshold 4μ/ω0 = 0.08).
const MODULATION: f64 = 0.3;

/// `Ok` unless the path's guard saw a state that is not finite (then the error names its
/// time, as the runner's stop left it).
pub(crate) fn finite_path(guard: &BlowUp) -> anyhow::Result<()> {
    match guard.at_s() {
        Some(t_s) => Err(IntegrateError::NonFiniteState { t_s }.into()),
        None => Ok(()),
    }
}

/// Fig 1.2: roll of the parametric pendulum at ω = 2ω0 with GM(t).
pub fn resonant_roll(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p1-fig1.2";
    // The stand-in's roll period is the C11's (p2 Table 3).
    let roll_period_s = ctx.p2.roll_period_s;
    let omega0 = std::f64::consts::TAU / roll_period_s;
    let p = ParametricPendulum::new(
        2.0 * MU_OVER_OMEGA0 * omega0,
        omega0,
        MODULATION,
        2.0 * omega0,
    )?;
    let dt = 0.05;
    let mut observed = (
        BlowUp::non_finite(),
        UpCrossings::new(0, 0.0),
        LargestAbs::with_start(0),
        Rows::new(),
    );
    let grid = TimeGrid::new(800.0, dt, 1)?;
    let x0 = [1f64.to_radians(), 0.0];
    run_path(&mut Rk4Path::new(&p, dt)?, x0, &grid, &mut observed);
    finite_path(&observed.0)?;
    let (_, crossings, largest, rows) = observed;
    let t: Vec<f64> = rows.rows().iter().map(|r| r.0).collect();
    let roll: Vec<f64> = rows.rows().iter().map(|r| r.1[0].to_degrees()).collect();
    let gm: Vec<f64> = t.iter().map(|&time| p.gm_ratio(time)).collect();
    let roll_period = crossings.mean_period_s(400.0).unwrap_or(f64::NAN);
    let max_roll = largest.value().to_degrees();
    resonant_roll_chart(ctx, id, &t, &roll, &gm, max_roll)?;
    report
        .section(id, "p1 Figure 1.2 — roll in the resonant state")
        .text(&format!(
            "The nonlinear parametric pendulum of p1 eqs 1.1–1.2 per unit inertia, with a \
             stand-in: ω0 from the C11's roll period {roll_period_s} s (p2 Table 3), damping \
             ratio μ/ω0 = {MU_OVER_OMEGA0}, GM modulation GM_a/GM_m = {MODULATION} (above the \
             1-DOF threshold 4μ/ω0 = {:.2}), encounter frequency ω = 2ω0, roll starting at 1°. \
             The roll grows and saturates through the sin φ nonlinearity. Its period is twice \
             the GM period, the period doubling the figure shows. p1 gives no parameters \
             for its figure. Convention: GM_a is the amplitude of the GM variation, half of \
             p1's δGM (crest to trough), so p1's p = δGM/GM_m is 2 GM_a/GM_m here.",
            one_dof_threshold(MU_OVER_OMEGA0)
        ))
        .figure(id);
    report.quote(
        "p1.fig1.2.gm_period_s",
        "period of the GM variation",
        "s",
        None,
        roll_period_s / 2.0,
    )?;
    report.quote(
        "p1.fig1.2.roll_period_s",
        "measured roll period after 400 s (zero up-crossings)",
        "s",
        None,
        roll_period,
    )?;
    report.quote(
        "p1.fig1.2.max_roll_deg",
        "largest roll",
        "deg",
        None,
        max_roll,
    )?;
    report.set_status(id, period_doubling_status(roll_period, roll_period_s / 2.0))
}

/// Fig 1.2's status from the physics its stand-in must show: parametric resonance is a roll at
/// twice the GM variation's period (within 2 %); without it the stand-in reproduces nothing.
fn period_doubling_status(roll_period_s: f64, gm_period_s: f64) -> Status {
    let ratio = roll_period_s / gm_period_s;
    let what = format!(
        "p1 gives no parameters; C11 roll period with a chosen damping and a GM modulation above \
         the Mathieu threshold 4μ/ω0; checked against the physics it stands in for: the measured \
         roll period is {ratio:.3} times the GM period (period doubling: 2)"
    );
    if (ratio / 2.0 - 1.0).abs() <= 0.02 {
        Status::StandIn(what)
    } else {
        Status::NotReproduced(what)
    }
}

/// Fig 1.2's data and chart: roll (deg) and the GM variation scaled to the roll's size.
fn resonant_roll_chart(
    ctx: &Context,
    id: &str,
    t: &[f64],
    roll: &[f64],
    gm: &[f64],
    max_roll: f64,
) -> anyhow::Result<()> {
    CsvTable::new()
        .column("t_s", t.to_vec())
        .column("roll_deg", roll.to_vec())
        .column("gm_over_gm_mean", gm.to_vec())
        .write(&ctx.data_path(id))?;
    let scale = max_roll / MODULATION;
    let mut gm_series = Series::line(
        format!("(GM/GM_m − 1) × {scale:.0}"),
        t.iter()
            .zip(gm)
            .map(|(a, g)| (*a, (g - 1.0) * scale))
            .collect(),
    );
    gm_series.markers = true;
    LineChart {
        title: "p1 Fig 1.2: roll in the resonant state (ω = 2ω0)".to_owned(),
        x_label: "t [s]".to_owned(),
        y_label: "roll [deg]".to_owned(),
        series: vec![
            Series::line(
                "roll φ",
                t.iter().copied().zip(roll.iter().copied()).collect(),
            ),
            gm_series,
        ],
    }
    .render(&ctx.figure_stem(id))?;
    Ok(())
}

/// A damped Ince–Strutt chart in (ω/ω0, p) with the Floquet boundary and the 1-DOF threshold.
pub fn stability_chart(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p1-ince-strutt";
    let (n_ratio, n_p) = if ctx.quick { (61, 31) } else { (161, 81) };
    let points = chart_ratio_p((0.5, 4.5), (0.0, 1.0), n_ratio, n_p, MU_OVER_OMEGA0, None)?;
    let unstable: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.spectral_radius > 1.0 + 1e-9)
        .map(|p| (p.x, p.y))
        .collect();
    let ratios: Vec<f64> = (0..=80).map(|i| 1.2 + 1.6 * f64::from(i) / 80.0).collect();
    let mut boundary = Vec::new();
    for &r in &ratios {
        if let Some(p) = floquet_threshold(r, MU_OVER_OMEGA0, 1.0)? {
            boundary.push((r, p));
        }
    }
    let threshold = one_dof_threshold(MU_OVER_OMEGA0);
    let at_two = floquet_threshold(2.0, MU_OVER_OMEGA0, 1.0)?.unwrap_or(f64::NAN);
    CsvTable::new()
        .column("omega_ratio", points.iter().map(|p| p.x).collect())
        .column("p", points.iter().map(|p| p.y).collect())
        .column(
            "spectral_radius",
            points.iter().map(|p| p.spectral_radius).collect(),
        )
        .write(&ctx.data_path(id))?;
    let mut unstable_series = Series::line("unstable (Floquet radius > 1)", unstable);
    unstable_series.markers = true;
    LineChart {
        title: format!("Damped Ince–Strutt chart, μ/ω0 = {MU_OVER_OMEGA0}"),
        x_label: "ω/ω0".to_owned(),
        y_label: "p = GM_a/GM_m".to_owned(),
        series: vec![
            unstable_series,
            Series::line("Floquet boundary (principal region)", boundary),
            Series::line(
                "1-DOF threshold p = 4μ/ω0",
                vec![(1.8, threshold), (2.2, threshold)],
            ),
        ],
    }
    .render(&ctx.figure_stem(id))?;
    report
        .section(id, "p1 §1.2.1 — damped Ince–Strutt chart with the 1-DOF threshold (p1 states it, draws none)")
        .text("Floquet multipliers of φ̈ + 2μφ̇ + ω0²(1 + p cos ωt)φ = 0 over one period (RK4 monodromy), on a grid of ω/ω0 and p; the principal boundary is found by bisection in p. p1 states that parametric roll starts when p > 4μ/ω0; the Floquet boundary at ω = 2ω0 is quoted beside it. Convention: p here is the amplitude of the modulation (GM_a/GM_m), for which 4μ/ω0 is the threshold (μ/ω0 the damping ratio). p1 defines p = δGM/GM_m with δGM the difference between the trough and crest GM, twice the amplitude; in that convention the same threshold is p > 8μ/ω0, so p1's 4μ/ω0 is right only for the amplitude.")
        .figure(id);
    report.quote(
        "p1.ince_strutt.one_dof_threshold",
        "1-DOF threshold 4μ/ω0",
        "—",
        None,
        threshold,
    )?;
    report.quote(
        "p1.ince_strutt.floquet_threshold_at_2",
        "Floquet boundary at ω = 2ω0",
        "—",
        None,
        at_two,
    )?;
    Ok(())
}

/// The spring–double pendulum's energies near the 2:1 internal resonance (p1 §1.4).
pub fn energy_exchange(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p1-sdpm-energy";
    let (mass, m1, m2, l1): (f64, f64, f64, f64) = (1000.0, 50.0, 100.0, 10.0);
    let omega_roll: f64 = (GRAVITY_M_S2 / l1).sqrt();
    let omega_heave = 2.0 * omega_roll;
    let sdp = SpringDoublePendulumParams {
        mass_kg: mass,
        stiffness_n_m: (mass + m1 + m2) * omega_heave * omega_heave,
        heave_damping: 0.0,
        pendulum_mass_kg: [m1, m2],
        length_m: [l1, GRAVITY_M_S2 / (omega_heave * omega_heave)],
        pendulum_damping: [0.0, 0.0],
    }
    .check()?;
    let x0 = [0.5, 0.0, 0.01, 0.0, 0.2, 0.0];
    let e0 = sdp.energies(&x0)[3];
    let dt = 0.005;
    let mut observed = (
        BlowUp::non_finite(),
        LargestAbsOf::new(|x: &[f64; 6]| sdp.energies(x)[3] / e0 - 1.0),
        Every::new(20, Rows::new())?,
    );
    let grid = TimeGrid::new(400.0, dt, 1)?;
    run_path(&mut Rk4Path::new(&sdp, dt)?, x0, &grid, &mut observed);
    finite_path(&observed.0)?;
    let worst_drift = observed.1.value();
    let rows = observed.2.into_inner().into_rows();
    let t: Vec<f64> = rows.iter().map(|r| r.0).collect();
    let e: Vec<[f64; 4]> = rows.iter().map(|r| sdp.energies(&r.1)).collect();
    energy_chart(ctx, id, &t, &e)?;
    let max_roll_share = e.iter().fold(0.0f64, |m, en| m.max(en[1])) / e0;
    report
        .section(
            id,
            "p1 §1.4 — spring–double pendulum: energy flowing into roll",
        )
        .text(&format!(
            "p1 eq 1.12 without damping, a stand-in: M = {mass} kg, m1 = {m1} kg (roll, \
             l1 = {l1} m), m2 = {m2} kg (pitch), heave and pitch tuned to twice the roll \
             frequency ({omega_roll:.3} rad/s). Start: 0.5 m heave, 0.2 rad pitch, 0.01 rad roll. \
             The energies follow eqs 1.9–1.10 (the cross terms of eq 1.9 are booked with each \
             pendulum). Near the 2:1 internal resonance, heave and pitch energy flows into roll \
             and back."
        ))
        .figure(id);
    report.quote(
        "p1.sdpm.max_roll_energy_share",
        "largest share of the total energy in roll",
        "—",
        None,
        max_roll_share,
    )?;
    report.quote(
        "p1.sdpm.energy_drift",
        "largest relative drift of the total energy (RK4, dt = 0.005 s)",
        "—",
        None,
        worst_drift,
    )?;
    report.set_status(id, energy_exchange_status(max_roll_share, worst_drift))
}

/// §1.4's status from the physics its stand-in must show: at the 2:1 internal resonance most of
/// the energy passes into roll (more than half at its peak), with the total conserved (drift
/// below 1e-6) so that the exchange is not the integrator's.
fn energy_exchange_status(max_roll_share: f64, drift: f64) -> Status {
    let what = format!(
        "p1 gives no parameters; a pendulum tuned to the 2:1 internal resonance; checked against \
         the physics it stands in for: up to {:.0} % of the energy passes into roll, the total conserved \
         to {drift:.1e}",
        100.0 * max_roll_share
    );
    if max_roll_share > 0.5 && drift < 1e-6 {
        Status::StandIn(what)
    } else {
        Status::NotReproduced(what)
    }
}

/// The energy exchange's data and chart: heave, roll and pitch energy (J) against time.
fn energy_chart(ctx: &Context, id: &str, t: &[f64], e: &[[f64; 4]]) -> anyhow::Result<()> {
    let column = |k: usize| e.iter().map(|v| v[k]).collect::<Vec<f64>>();
    let (heave, roll, pitch) = (column(0), column(1), column(2));
    CsvTable::new()
        .column("t_s", t.to_vec())
        .column("heave_energy_j", heave.clone())
        .column("roll_energy_j", roll.clone())
        .column("pitch_energy_j", pitch.clone())
        .write(&ctx.data_path(id))?;
    let zip = |v: &[f64]| t.iter().copied().zip(v.iter().copied()).collect();
    LineChart {
        title: "Spring–double pendulum: energy from heave and pitch into roll (ω_heave = 2ω_roll)"
            .to_owned(),
        x_label: "t [s]".to_owned(),
        y_label: "energy [J]".to_owned(),
        series: vec![
            Series::line("heave", zip(&heave)),
            Series::line("roll", zip(&roll)),
            Series::line("pitch", zip(&pitch)),
        ],
    }
    .render(&ctx.figure_stem(id))?;
    Ok(())
}
