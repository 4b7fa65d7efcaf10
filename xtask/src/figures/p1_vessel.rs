//! p1 Figures 1.5, 1.8 and 1.9 with a spring-pendulum stand-in vessel built from the C11
//! particulars of p2 Table 3 (MARIN's vessels X, Y, Z and p1's effective parameters are not
//! public).

use std::ops::ControlFlow;

use pararoll_integrate::rk4_integrate;
use pararoll_ship::{
    ForcedSpringPendulum, SpringPendulum, equivalent_pendulum_length_m, threshold_wave_amplitude_m,
};
use pararoll_spectra::{Discretisation, PiersonMoskowitz, encounter_frequency};
use pararoll_synth::{AmplitudeRule, Superposition};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::report::Report;
use pararoll_cli::chart::{LineChart, Series};

const RHO: f64 = 1025.0;
/// Waterplane coefficient assumed for the stand-in (typical of a post-Panamax container ship).
const WATERPLANE_COEFFICIENT: f64 = 0.75;
/// Roll radius of gyration as a fraction of the beam (a common estimate).
const GYRATION_OVER_BEAM: f64 = 0.4;
/// Heave damping ratio assumed.
const HEAVE_DAMPING_RATIO: f64 = 0.2;

/// The stand-in and the facts it was built from.
pub(crate) struct StandIn {
    pub(crate) model: SpringPendulum,
    length_m: f64,
    draught_m: f64,
    waterplane_m2: f64,
    pub(crate) heave_mass_kg: f64,
    pub(crate) description: String,
}

pub(crate) fn stand_in(ctx: &Context) -> anyhow::Result<StandIn> {
    let r = &ctx.reference;
    let (l, b, d, cb) = (
        r.p2("/ship_C11_table3/Lpp_m")?,
        r.p2("/ship_C11_table3/B_m")?,
        r.p2("/ship_C11_table3/d_m")?,
        r.p2("/ship_C11_table3/Cb")?,
    );
    let t_roll = r.p2("/ship_C11_table3/T_roll_s")?;
    let beta1 = r.p2("/damping/Fn_0.00/beta1")?;
    let mass = RHO * cb * l * b * d;
    let pendulum_length = equivalent_pendulum_length_m(t_roll);
    let inertia = mass * (GYRATION_OVER_BEAM * b).powi(2);
    let pendulum_mass = inertia / (pendulum_length * pendulum_length);
    let waterplane = WATERPLANE_COEFFICIENT * l * b;
    let stiffness = RHO * 9.81 * waterplane;
    let total = mass + pendulum_mass;
    let heave_omega = (stiffness / total).sqrt();
    let model = SpringPendulum {
        mass_m_kg: mass,
        pendulum_mass_kg: pendulum_mass,
        length_m: pendulum_length,
        stiffness_n_m: stiffness,
        heave_damping: 2.0 * HEAVE_DAMPING_RATIO * heave_omega * total,
        roll_damping: beta1 * inertia,
        amplitude_m: 0.0,
        omega: 1.0,
    }
    .validated()?;
    let description = format!(
        "Stand-in vessel (not MARIN's X, Y, Z, whose data are not public), from the C11 \
         particulars of p2 Table 3: M = ρ Cb L B d = {mass:.3e} kg; pendulum length \
         l = gT²/4π² = {pendulum_length:.1} m from T_roll = {t_roll} s (p1 §1.3.1); pendulum mass \
         from the roll inertia M({GYRATION_OVER_BEAM}B)², m = {pendulum_mass:.3e} kg; heave \
         stiffness ρ g A_wp with A_wp = {WATERPLANE_COEFFICIENT} L B = {waterplane:.0} m² \
         (k = {stiffness:.3e} N/m, heave frequency {heave_omega:.3} rad/s, added mass neglected); \
         heave damping ratio {HEAVE_DAMPING_RATIO}; roll damping c = β1 I with p2's \
         β1 = {beta1}. Heave force per unit wave amplitude: Froude–Krylov on a box, \
         S(ω) = ρ g A_wp e^{{−kd}} |sinc(kL/2)|, k = ω²/g. None of these is tuned to p1's \
         results."
    );
    Ok(StandIn {
        model,
        length_m: l,
        draught_m: d,
        waterplane_m2: waterplane,
        heave_mass_kg: total,
        description,
    })
}

impl StandIn {
    /// Heave force per unit wave amplitude at wave frequency ω, N/m.
    pub(crate) fn transfer(&self, omega: f64) -> f64 {
        let k = omega * omega / 9.81;
        let x = 0.5 * k * self.length_m;
        let sinc = if x.abs() < 1e-8 { 1.0 } else { x.sin() / x };
        RHO * 9.81 * self.waterplane_m2 * (-k * self.draught_m).exp() * sinc.abs()
    }
}

/// Fig 1.5: threshold wave amplitudes (p1 eqs 1.7–1.8) against wave frequency for three speeds.
pub fn thresholds(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p1-fig1.5";
    let v = stand_in(ctx)?;
    let lin = v.model.linearised();
    let omega0 = v.model.pendulum_frequency();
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
                    v.model.length_m,
                    we,
                    v.heave_mass_kg,
                    v.transfer(w),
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
        minima.push((speed, omega[imin], amin));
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
    let r = &ctx.reference;
    report
        .section(id, "p1 Figure 1.5 — threshold amplitudes, stand-in vessel")
        .text(&format!(
            "{} The threshold a_lin of p1 eq 1.7 at η = ωe/ω0 (ωe the encounter frequency in \
             head seas, ω0 = √(g/l) = {omega0:.3} rad/s) becomes a wave amplitude by p1 eq 1.8. \
             p1 reports, for its vessels, resonance likely below {} rad/s with thresholds from \
             about {} m to {} m; only the shape can be compared: a deep minimum where the encounter \
             frequency is twice the roll frequency, rising steeply on both sides.",
            v.description,
            r.p1("/fig1.5/resonance_range_rad_s/1")?,
            r.p1("/fig1.5/threshold_wave_amplitude_m/0")?,
            r.p1("/fig1.5/threshold_wave_amplitude_m/1")?,
        ))
        .figure(id);
    for (speed, w, a) in minima {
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
    Ok(())
}

/// Figs 1.8–1.9: the stand-in under PM seas at U10 = 21 and 22 m/s.
pub fn random_seas(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let v = stand_in(ctx)?;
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
         (p1 §1.5.6). We call a run resonant when the roll exceeds 10°.",
            v.description
        ));
    for (u10, figure) in [(21.0, "p1-fig1.8-ship"), (22.0, "p1-fig1.9-ship")] {
        let sea = PiersonMoskowitz::from_wind(u10)?;
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(1_008);
        let bins = Discretisation::random_frequencies(&sea, 500, &mut rng)?;
        let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng);
        let force = Superposition::from_components(
            wave.omega_rad_s().to_vec(),
            wave.omega_rad_s()
                .iter()
                .zip(wave.amplitude_m())
                .map(|(&w, &a)| v.transfer(w) * a / v.heave_mass_kg)
                .collect(),
            wave.phase_rad().to_vec(),
        )?;
        let system = ForcedSpringPendulum {
            model: &v.model,
            floor_acceleration: |t: f64| force.elevation_m(t),
        };
        let (mut t, mut heave, mut roll) = (vec![0.0], vec![0.01], vec![1.0]);
        let mut max_roll: f64 = 1.0;
        rk4_integrate(
            &system,
            0.0,
            [0.01, 0.0, 1f64.to_radians(), 0.0],
            dt,
            (duration / dt) as usize,
            |time, x| {
                let r = x[2].to_degrees();
                max_roll = max_roll.max(r.abs());
                if ((time / dt).round() as usize).is_multiple_of(5) {
                    t.push(time);
                    heave.push(x[0]);
                    roll.push(r);
                }
                ControlFlow::Continue(())
            },
        )?;
        CsvTable::new()
            .column("t_s", t.clone())
            .column("heave_m", heave.clone())
            .column("roll_deg", roll.clone())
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
                    "roll [deg]",
                    t.iter().copied().zip(roll.iter().copied()).collect(),
                ),
            ],
        }
        .render(&ctx.figure_stem(figure))?;
        report.text_on_last(&format!(
            "U10 = {u10} m/s: largest roll {max_roll:.2}°, {}; p1 reports {}.",
            if max_roll > 10.0 {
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
            &format!("{key}.max_heave_m"),
            &format!("largest heave at U10 = {u10} m/s"),
            "m",
            None,
            heave.iter().fold(0.0f64, |m, h| m.max(h.abs())),
        )?;
    }
    Ok(())
}
