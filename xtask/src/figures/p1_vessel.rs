//! p1 Figures 1.5, 1.8 and 1.9 with a spring-pendulum stand-in vessel built by the library
//! ([`SpringPendulumVessel`]) from the C11-class hull of p2 Table 3 (MARIN's vessels X, Y, Z
//! and p1's effective parameters are not public); this module describes the experiments and
//! words the description.

use pararoll_assess::SpringPendulumVessel;
use pararoll_integrate::{BlowUp, Every, LargestAbs, Rk4Path, Rows, TimeGrid, run_path};
use pararoll_ship::{DrivenRoll, ForcedSpringPendulum, RollModel, threshold_wave_amplitude_m};
use pararoll_spectra::{Discretisation, GrimEffectiveWave, PiersonMoskowitz, encounter_frequency};
use pararoll_synth::{AmplitudeRule, Superposition};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p1_models::finite_path;
use crate::figures::p2_shared::{c11_roll_ship, p2_restoring};
use crate::report::Report;
use crate::report::Status;
use pararoll_plot::{LineChart, Series};

/// The rows of Figs 1.8–1.9 every 5 steps of 0.1 s.
const ROW_EVERY: usize = 5;
/// The 1-DOF roll stops past 60°: past capsize the model has no meaning.
const ONE_DOF_STOP_DEG: f64 = 60.0;

/// The stand-in: the library's spring-pendulum vessel of the C11-class hull, with p2's roll
/// period and damping at Fn = 0.
pub(crate) fn stand_in(ctx: &Context) -> anyhow::Result<SpringPendulumVessel> {
    Ok(SpringPendulumVessel::from_hull(
        &p2_restoring(ctx)?.ship,
        ctx.p2.roll_period_s,
        ctx.p2.damping_fn0.beta1_per_s,
    )?)
}

/// What the stand-in is and what it was built from, for the report.
pub(crate) fn describe(v: &SpringPendulumVessel) -> String {
    let m = v.model();
    let stiffness = m.stiffness_n_m;
    let at_lpp = v.transfer_at_lpp_n_per_m();
    format!(
        "Stand-in vessel (not MARIN's X, Y, Z, whose data are not public), from the C11-class \
         hull of real lines (the DTC's mesh transformed to the C11's Cb and scaled to its Lpp, B and T; \
         p2 Figure 4): \
         M = ρ∇ = {mass:.3e} kg; pendulum length l = gT²/4π² = {length:.1} m from \
         T_roll = {t_roll} s (p1 §1.3.1); pendulum mass from the roll inertia \
         M({gyration}B)², m = {pendulum_mass:.3e} kg; heave stiffness ρ g A_wp with the \
         hull's waterplane A_wp = {waterplane:.0} m² (k = {stiffness:.3e} N/m, heave frequency \
         {heave_omega:.3} rad/s, added mass neglected); heave damping ratio \
         {zeta}; roll damping c = β1 I with p2's β1 = {beta1}. Heave force per \
         unit wave amplitude S(ω): Froude–Krylov on the hull's wetted surface (the incident \
         pressure integrated over the mesh), which, unlike a box's, does not vanish at λ = L \
         (S at λ = Lpp: {at_lpp:.3e} N/m, {:.0} % of ρ g A_wp). None of these is tuned to \
         p1's results.",
        100.0 * at_lpp / stiffness,
        mass = m.mass_m_kg,
        length = m.length_m,
        t_roll = v.roll_period_s(),
        gyration = SpringPendulumVessel::GYRATION_OVER_BEAM,
        pendulum_mass = m.pendulum_mass_kg,
        waterplane = v.waterplane_area_m2(),
        heave_omega = v.heave_omega_rad_s(),
        zeta = SpringPendulumVessel::HEAVE_DAMPING_RATIO,
        beta1 = v.beta1_per_s(),
    )
}

/// The C11-class hull's roll model for p1's seas: p2's damping at Fn = 0 and the hull's ΔGM
/// curve over ±10 m of effective elevation (every 0.5 m) as a table, held beyond it (p1's
/// steepest seas reach past the ±6 m of p2's polynomial fit).
pub(crate) fn roll_model_for_p1(ctx: &Context) -> anyhow::Result<RollModel> {
    let elevations_m: Vec<f64> = (-20..=20).map(|i| 0.5 * f64::from(i)).collect();
    Ok(c11_roll_ship(ctx)?.roll_model_with_hull_gm(&p2_restoring(ctx)?.ship, &elevations_m)?)
}

/// Fig 1.5: threshold wave amplitudes (p1 eqs 1.7–1.8) against wave frequency for three speeds.
pub fn thresholds(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p1-fig1.5";
    let v = stand_in(ctx)?;
    let omega0 = v.model().pendulum_frequency();
    let minima = threshold_figure(ctx, id, &v)?;
    let r = &ctx.reference;
    report
        .section(id, "p1 Figure 1.5 — threshold amplitudes, stand-in vessel")
        .text(&format!(
            "{} The threshold a_lin of p1 eq 1.7 at η = ωe/ω0 (ωe the encounter frequency in \
             head seas, ω0 = √(g/l) = {omega0:.3} rad/s) becomes a wave amplitude by p1 eq 1.8. \
             p1 reports, for its vessels, resonance likely below {} rad/s with thresholds from \
             about {} m to {} m; only the shape can be compared: a deep minimum where the encounter \
             frequency is twice the roll frequency, rising steeply on both sides.",
            describe(&v),
            r.p1("/fig1.5/resonance_range_rad_s/1")?,
            r.p1("/fig1.5/threshold_wave_amplitude_m/0")?,
            r.p1("/fig1.5/threshold_wave_amplitude_m/1")?,
        ))
        .figure(id);
    let status = tongue_tip_status(&minima, omega0);
    for &(speed, w, a, _) in &minima {
        report.quote(
            &format!("p1.fig1.5.u{speed}.min_threshold_m"),
            &format!("smallest threshold amplitude at U = {speed} m/s"),
            "m",
            None,
            a,
        )?;
        report.quote(
            &format!("p1.fig1.5.u{speed}.omega_at_min"),
            &format!("wave frequency of that minimum at U = {speed} m/s"),
            "rad/s",
            None,
            w,
        )?;
    }
    report.set_status(id, status)
}

/// Fig 1.5's status from the physics its stand-in must show (p1 §1.3.1): at every speed the
/// threshold's deepest point at an encounter frequency of twice the roll frequency (within
/// 2 %: the tip of Mathieu's first tongue, not moved by the hull's heave force or the encounter
/// map), rising on both sides (at least 2 × the minimum 20 % away in ωe).
fn tongue_tip_status(minima: &[(f64, f64, f64, f64)], omega0: f64) -> Status {
    let tip = |&(speed, w, _, _): &(f64, f64, f64, f64)| {
        encounter_frequency(w, speed, std::f64::consts::PI) / (2.0 * omega0)
    };
    let tips: Vec<String> = minima.iter().map(|m| format!("{:.3}", tip(m))).collect();
    let rises: Vec<String> = minima.iter().map(|m| format!("{:.1}", m.3)).collect();
    let what = format!(
        "MARIN's vessels X, Y, Z are not public: a spring-pendulum built from the C11-class hull \
         of real lines (mass, waterplane and Froude–Krylov heave force from the mesh), so the \
         levels are not comparable; checked against the physics it stands in for: the deepest \
         threshold lies at ωe/(2ω0) = {} at 0, 4 and 8 m/s (Mathieu's tongue tip: 1), and 20 % \
         away in ωe the threshold is {} times the minimum (rising on both sides)",
        tips.join(", "),
        rises.join(", ")
    );
    let holds = minima
        .iter()
        .all(|m| (tip(m) - 1.0).abs() <= 0.02 && m.3 >= 2.0);
    if holds {
        Status::StandIn(what)
    } else {
        Status::NotReproduced(what)
    }
}

/// The threshold curves at 0, 4 and 8 m/s in head seas; returns each speed's smallest
/// threshold as (speed m/s, ω rad/s, amplitude m, rise), the rise the smaller of the
/// thresholds at 0.8 and 1.2 times the minimum's encounter frequency over the minimum.
fn threshold_figure(
    ctx: &Context,
    id: &str,
    v: &SpringPendulumVessel,
) -> anyhow::Result<Vec<(f64, f64, f64, f64)>> {
    let lin = v.model().linearised();
    let omega0 = v.model().pendulum_frequency();
    let omega: Vec<f64> = (0..=210).map(|i| 0.15 + 0.005 * f64::from(i)).collect();
    let mut table = CsvTable::new().column("omega_rad_s", omega.clone());
    let mut series = Vec::new();
    let mut minima = Vec::new();
    for speed in [0.0, 4.0, 8.0] {
        let values: Vec<f64> = omega
            .iter()
            .map(|&w| {
                let we = encounter_frequency(w, speed, std::f64::consts::PI);
                let a_lin = lin.threshold_a_lin(we / omega0);
                threshold_wave_amplitude_m(
                    a_lin,
                    v.model().length_m,
                    we,
                    v.heave_mass_kg(),
                    v.heave_transfer_n_per_m(w),
                )
            })
            .collect();
        let log: Vec<f64> = values.iter().map(|a| a.log10()).collect();
        let (imin, amin) =
            values
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |(i0, a0), (i, &a)| if a < a0 { (i, a) } else { (i0, a0) },
                );
        let we = |w: f64| encounter_frequency(w, speed, std::f64::consts::PI);
        let at_we = |target: f64| {
            let nearest = (0..omega.len())
                .min_by(|&i, &j| {
                    (we(omega[i]) - target)
                        .abs()
                        .total_cmp(&(we(omega[j]) - target).abs())
                })
                .unwrap_or(imin);
            values[nearest]
        };
        let tip_we = we(omega[imin]);
        let rise = at_we(0.8 * tip_we).min(at_we(1.2 * tip_we)) / amin;
        minima.push((speed, omega[imin], amin, rise));
        series.push(Series::line(
            format!("U = {speed} m/s"),
            omega
                .iter()
                .copied()
                .zip(log.iter().copied())
                .filter(|(_, y)| y.is_finite() && *y < 4.0)
                .collect(),
        ));
        table = table.column(format!("a_thr_u{speed}_m"), values);
    }
    table.write(&ctx.data_path(id))?;
    LineChart {
        title: "p1 Fig 1.5 (stand-in vessel): threshold wave amplitude".to_owned(),
        x_label: "wave frequency ω [rad/s]".to_owned(),
        y_label: "log10 a_thr [m]".to_owned(),
        series,
    }
    .render(&ctx.figure_stem(id))?;
    Ok(minima)
}

/// Figs 1.8–1.9: the stand-in under PM seas at U10 = 21 and 22 m/s.
pub fn random_seas(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let v = stand_in(ctx)?;
    let one_dof = roll_model_for_p1(ctx)?;
    let lpp = p2_restoring(ctx)?.ship.perpendiculars().lpp_m();
    let mut resonant = Vec::new();
    let duration = if ctx.quick { 1800.0 } else { 3600.0 };
    let dt = 0.1;
    report
        .section(
            "p1-fig1.8-1.9-ship",
            "p1 Figures 1.8–1.9 — heave and roll of the stand-in in PM seas",
        )
        .text(&format!(
            "{} Waves: the standard PM spectrum with 500 random frequencies (p1 eq 1.25), fixed \
         amplitudes, seed 1008 (the record of Fig 1.8's top panels at 21 m/s). The floor \
         acceleration of p1 eq 1.5 is the wave heave force Σ S(ω_k) A_k cos(ω_k t + ε_k) over the \
         heaving mass. RK4 at dt = {dt} s for {duration} s from 0.01 m heave and 1° roll \
         (p1 §1.5.6). Beside it, in the same sea, the 1-DOF roll of p2 eq 18 with the same \
         hull's own GZ and ΔGM (as in Fig 1.10), driven by Grim's effective wave, from 1°. We \
         call a run resonant when the roll exceeds 10°.",
            describe(&v)
        ));
    for (u10, figure) in [(21.0, "p1-fig1.8-ship"), (22.0, "p1-fig1.9-ship")] {
        let run = simulate_sea(&v, &one_dof, lpp, u10, duration, dt)?;
        sea_figure(ctx, figure, u10, &run)?;
        quote_sea(report, figure, u10, &run)?;
        resonant.push((u10, run.max_roll > 10.0, run.max_roll_1dof > 10.0));
    }
    judge_random_seas(report, &resonant)
}

/// One sea state's run of both models: the spring-pendulum's heave and roll and the 1-DOF
/// roll, every 0.5 s, with their largest roll.
struct SeaRun {
    /// Times, s.
    t: Vec<f64>,
    /// Heave, m.
    heave: Vec<f64>,
    /// Roll of the spring-pendulum, deg.
    roll: Vec<f64>,
    /// Roll of the 1-DOF model, deg (shorter when it stopped past 60°).
    roll_1dof: Vec<f64>,
    /// Largest |roll| of the spring-pendulum, deg.
    max_roll: f64,
    /// Largest |roll| of the 1-DOF model, deg.
    max_roll_1dof: f64,
}

/// Both models in the PM sea of `u10` (seed 1008), RK4 at `dt` for `duration` s, by the
/// library's runner: every step seen for the largest roll (and the 1-DOF model's stop past
/// [`ONE_DOF_STOP_DEG`], after that state is recorded), rows every [`ROW_EVERY`] steps.
fn simulate_sea(
    v: &SpringPendulumVessel,
    one_dof: &RollModel,
    lpp: f64,
    u10: f64,
    duration: f64,
    dt: f64,
) -> anyhow::Result<SeaRun> {
    let sea = PiersonMoskowitz::from_wind(u10)?;
    let grim = GrimEffectiveWave::new(sea, lpp, std::f64::consts::PI)?;
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1_008);
    let bins = Discretisation::random_frequencies(&sea, 500, &mut rng)?;
    let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng);
    let force = wave.filtered(|w| v.heave_transfer_n_per_m(w) / v.heave_mass_kg())?;
    let effective = wave.filtered(|w| grim.transfer(w))?;
    let grid = TimeGrid::new(duration, dt, 1)?;
    let driven = DrivenRoll {
        model: one_dof,
        excitation: |t: f64| effective.elevation_m(t),
    };
    let mut roll_1dof = (
        BlowUp::non_finite(),
        LargestAbs::with_start(0),
        Every::new(ROW_EVERY, Rows::new())?,
        BlowUp::beyond(0, ONE_DOF_STOP_DEG.to_radians()),
    );
    let x0 = [1f64.to_radians(), 0.0];
    run_path(&mut Rk4Path::new(&driven, dt)?, x0, &grid, &mut roll_1dof);
    finite_path(&roll_1dof.0)?;
    let system = ForcedSpringPendulum {
        model: v.model(),
        floor_acceleration: |t: f64| force.elevation_m(t),
    };
    let mut pendulum = (
        BlowUp::non_finite(),
        LargestAbs::with_start(2),
        Every::new(ROW_EVERY, Rows::new())?,
    );
    let x0 = [0.01, 0.0, 1f64.to_radians(), 0.0];
    run_path(&mut Rk4Path::new(&system, dt)?, x0, &grid, &mut pendulum);
    finite_path(&pendulum.0)?;
    let rows = pendulum.2.into_inner().into_rows();
    Ok(SeaRun {
        t: rows.iter().map(|r| r.0).collect(),
        heave: rows.iter().map(|r| r.1[0]).collect(),
        roll: rows.iter().map(|r| r.1[2].to_degrees()).collect(),
        roll_1dof: roll_1dof
            .2
            .inner()
            .rows()
            .iter()
            .map(|r| r.1[0].to_degrees())
            .collect(),
        max_roll: pendulum.1.value().to_degrees(),
        max_roll_1dof: roll_1dof.1.value().to_degrees(),
    })
}

/// Figs 1.8 and 1.9: heave and both rolls against time.
fn sea_figure(ctx: &Context, figure: &str, u10: f64, run: &SeaRun) -> anyhow::Result<()> {
    let SeaRun {
        t,
        heave,
        roll,
        roll_1dof,
        ..
    } = run;
    CsvTable::new()
        .column("t_s", t.clone())
        .column("heave_m", heave.clone())
        .column("roll_deg", roll.clone())
        .column("roll_1dof_deg", {
            let mut r = roll_1dof.clone();
            r.resize(t.len(), f64::NAN);
            r
        })
        .write(&ctx.data_path(figure))?;
    LineChart {
        title: format!(
            "p1 Fig {} (stand-in): heave [m] and roll [deg], U10 = {u10} m/s",
            if u10 < 21.5 { "1.8" } else { "1.9" }
        ),
        x_label: "t [s]".to_owned(),
        y_label: "heave [m], roll [deg]".to_owned(),
        series: vec![
            Series::line(
                "heave [m]",
                t.iter().copied().zip(heave.iter().copied()).collect(),
            ),
            Series::line(
                "roll, spring-pendulum [deg]",
                t.iter().copied().zip(roll.iter().copied()).collect(),
            ),
            Series::line(
                "roll, 1-DOF with the hull's ΔGM [deg]",
                t.iter().copied().zip(roll_1dof.iter().copied()).collect(),
            ),
        ],
    }
    .render(&ctx.figure_stem(figure))?;
    Ok(())
}

/// The largest rolls, whether each is resonant, beside p1's verdict, and the largest heave.
fn quote_sea(report: &mut Report, figure: &str, u10: f64, run: &SeaRun) -> anyhow::Result<()> {
    let SeaRun {
        heave,
        max_roll,
        max_roll_1dof,
        ..
    } = run;
    let (max_roll, max_roll_1dof) = (*max_roll, *max_roll_1dof);
    report.text_on_last(&format!(
            "U10 = {u10} m/s: largest roll of the spring-pendulum {max_roll:.2}° ({}), of the 1-DOF roll with the hull's ΔGM {max_roll_1dof:.1}°{} ({}); p1 reports {}.",
            if max_roll > 10.0 {
                "resonant"
            } else {
                "not resonant"
            },
            if max_roll_1dof > 60.0 { ", stopped past 60°" } else { "" },
            if max_roll_1dof > 10.0 {
                "resonant"
            } else {
                "not resonant"
            },
            if u10 < 21.5 {
                "no parametric roll"
            } else {
                "stochastic resonance"
            }
        ))?;
    report.figure_on_last(figure)?;
    let key = if u10 < 21.5 {
        "p1.fig1.8.ship"
    } else {
        "p1.fig1.9.ship"
    };
    report.quote(
        &format!("{key}.max_roll_deg"),
        &format!("largest roll of the stand-in at U10 = {u10} m/s"),
        "deg",
        None,
        max_roll,
    )?;
    report.quote(
            &format!("{key}.max_roll_1dof_deg"),
            &format!("largest roll of the 1-DOF model with the hull's ΔGM at U10 = {u10} m/s (stopped past 60°)"),
            "deg",
            None,
            max_roll_1dof,
        )?;
    report.quote(
        &format!("{key}.max_heave_m"),
        &format!("largest heave at U10 = {u10} m/s"),
        "m",
        None,
        heave.iter().fold(0.0f64, |m, h| m.max(h.abs())),
    )
}

/// The status from which model is resonant at which wind speed.
fn judge_random_seas(report: &mut Report, resonant: &[(f64, bool, bool)]) -> anyhow::Result<()> {
    // p1: no parametric roll at 21 m/s, stochastic resonance at 22 m/s.
    let word = |r: bool| if r { "resonant" } else { "not resonant" };
    let pattern = |pick: fn(&(f64, bool, bool)) -> bool| {
        resonant.iter().map(|r| (r.0, pick(r))).collect::<Vec<_>>()
    };
    let spring = pattern(|r| r.1);
    let one_dof = pattern(|r| r.2);
    let matches = |p: &[(f64, bool)]| p.iter().all(|&(u, r)| r == (u > 21.5));
    let describe = |p: &[(f64, bool)]| {
        p.iter()
            .map(|&(u, r)| format!("{} at {u} m/s", word(r)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let summary = format!(
        "C11-class hull from real lines; spring-pendulum {}; 1-DOF roll with the hull's ΔGM {}; p1: not resonant at 21, resonant at 22 m/s",
        describe(&spring),
        describe(&one_dof)
    );
    report.set_status(
        "p1-fig1.8-1.9-ship",
        if matches(&spring) || matches(&one_dof) {
            Status::StandIn(summary)
        } else {
            Status::NotReproduced(summary)
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The head-seas wave frequency whose encounter frequency at `speed` is `we` (the root
    /// of ω + ω²U/g = ωe).
    fn wave_for(we: f64, speed: f64) -> f64 {
        if speed == 0.0 {
            return we;
        }
        let g = pararoll_numeric::GRAVITY_M_S2;
        (-1.0 + (1.0 + 4.0 * speed / g * we).sqrt()) / (2.0 * speed / g)
    }

    #[test]
    fn the_status_follows_the_tongue_tip() {
        let omega0 = 0.25;
        let at = |ratio: f64, rise: f64| -> Vec<(f64, f64, f64, f64)> {
            [0.0, 4.0, 8.0]
                .iter()
                .map(|&u| (u, wave_for(ratio * 2.0 * omega0, u), 1.0, rise))
                .collect()
        };
        assert!(matches!(
            tongue_tip_status(&at(1.0, 6.0), omega0),
            Status::StandIn(_)
        ));
        assert!(matches!(
            tongue_tip_status(&at(1.015, 6.0), omega0),
            Status::StandIn(_)
        ));
        // A minimum off twice the roll frequency, or a curve without a dip, is not p1's shape.
        assert!(matches!(
            tongue_tip_status(&at(1.05, 6.0), omega0),
            Status::NotReproduced(_)
        ));
        assert!(matches!(
            tongue_tip_status(&at(1.0, 1.5), omega0),
            Status::NotReproduced(_)
        ));
    }
}
