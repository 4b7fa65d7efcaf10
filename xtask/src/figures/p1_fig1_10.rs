//! p1 Figure 1.10: risk of roll beyond 20° against wind speed for PM seas, from simulations
//! that stop at 20° or after 10 h, with the spring-pendulum stand-in vessel.

use pararoll_integrate::rk4_step;
use pararoll_risk::{
    RateEstimate, WaitingTime, paper_corrected_rate, paper_corrected_risk,
    probability_of_exceedance,
};
use pararoll_ship::ForcedSpringPendulum;
use pararoll_spectra::{Discretisation, PiersonMoskowitz};
use pararoll_synth::{AmplitudeRule, FftGrid, Superposition};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p1_vessel::stand_in;
use crate::report::Report;
use pararoll_cli::chart::{LineChart, Series};

const WIND_SPEEDS_M_S: [f64; 5] = [16.0, 18.0, 20.0, 22.0, 24.0];
const MAX_DURATION_H: f64 = 10.0;
const THRESHOLD_DEG: f64 = 20.0;
/// Output grid of the wave force (the RK4 step is twice it, so half steps fall on the grid).
const FORCE_DT_S: f64 = 0.1;

/// Fig 1.10.
pub fn risk_against_wind(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p1-fig1.10";
    let v = stand_in(ctx)?;
    let sims = ctx.realisations(100, 10);
    let n = (MAX_DURATION_H * 3600.0 / FORCE_DT_S) as usize;
    let grid = FftGrid::for_record(MAX_DURATION_H * 3600.0, FORCE_DT_S)?;
    let mut rows = Vec::new();
    for (w, &u10) in WIND_SPEEDS_M_S.iter().enumerate() {
        let sea = PiersonMoskowitz::from_wind(u10)?;
        let mut obs = Vec::with_capacity(sims);
        for s in 0..sims {
            // A different random spectrum per simulation (p1 §1.5.6): 500 random frequencies.
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(10_000 * w as u64 + s as u64);
            let bins = Discretisation::random_frequencies(&sea, 500, &mut rng)?;
            let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng).snapped_to(&grid);
            let force = Superposition::from_components(
                wave.omega_rad_s().to_vec(),
                wave.omega_rad_s()
                    .iter()
                    .zip(wave.amplitude_m())
                    .map(|(&om, &a)| v.transfer(om) * a / v.heave_mass_kg)
                    .collect(),
                wave.phase_rad().to_vec(),
            )?;
            let a = force.sample_fft(0.0, &grid, n)?;
            let floor = |t: f64| a[((t / FORCE_DT_S).round() as usize).min(n - 1)];
            let system = ForcedSpringPendulum {
                model: &v.model,
                floor_acceleration: floor,
            };
            let mut x = [0.01, 0.0, 1f64.to_radians(), 0.0];
            let h = 2.0 * FORCE_DT_S;
            let steps = (MAX_DURATION_H * 3600.0 / h) as usize - 1;
            let mut hit = None;
            for i in 0..steps {
                x = rk4_step(&system, i as f64 * h, &x, h);
                if !x[2].is_finite() || x[2].abs().to_degrees() > THRESHOLD_DEG {
                    hit = Some((i + 1) as f64 * h / 3600.0);
                    break;
                }
            }
            obs.push(match hit {
                Some(t) => WaitingTime {
                    duration_h: t,
                    event: true,
                },
                None => WaitingTime {
                    duration_h: MAX_DURATION_H,
                    event: false,
                },
            });
        }
        let est = RateEstimate::censored_mle(&obs, 0.95)?;
        let events = obs.iter().filter(|o| o.event).count();
        rows.push((
            u10,
            est,
            paper_corrected_rate(&obs, MAX_DURATION_H)?,
            events,
        ));
    }
    // p1 adds the smallest observed fraction of events (over the wind speeds with any).
    let min_fraction = rows
        .iter()
        .filter(|r| r.3 > 0)
        .map(|r| r.3 as f64 / sims as f64)
        .fold(f64::INFINITY, f64::min);
    let added = if min_fraction.is_finite() {
        min_fraction
    } else {
        0.0
    };
    let mut table = (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (u10, est, corrected, _) in &rows {
        table.0.push(*u10);
        table
            .1
            .push(probability_of_exceedance(est.rate_per_h, MAX_DURATION_H)?);
        table
            .2
            .push(probability_of_exceedance(est.lower_per_h, MAX_DURATION_H)?);
        table
            .3
            .push(probability_of_exceedance(est.upper_per_h, MAX_DURATION_H)?);
        table
            .4
            .push(paper_corrected_risk(*corrected, MAX_DURATION_H, added)?);
    }
    CsvTable::new()
        .column("u10_m_s", table.0.clone())
        .column("risk_mle", table.1.clone())
        .column("risk_mle_lower95", table.2.clone())
        .column("risk_mle_upper95", table.3.clone())
        .column("risk_p1_correction", table.4.clone())
        .write(&ctx.data_path(id))?;
    let zip = |v: &[f64]| table.0.iter().copied().zip(v.iter().copied()).collect();
    LineChart {
        title: format!("p1 Fig 1.10 (stand-in): risk of roll > 20° within {MAX_DURATION_H} h"),
        x_label: "U10 [m/s]".to_owned(),
        y_label: "risk".to_owned(),
        series: vec![
            Series::line("censored MLE", zip(&table.1)),
            Series::line("upper 95 % bound", zip(&table.3)),
            Series::line("p1's correction", zip(&table.4)),
        ],
    }
    .render(&ctx.figure_stem(id))?;
    report
        .section(id, "p1 Figure 1.10 — risk of roll beyond 20° against wind speed (stand-in vessel)")
        .text(&format!(
            "{} For each wind speed, {sims} simulations (p1: 100; `--quick` fewer), each with its own random PM spectrum (500 frequencies from S/σ², fixed amplitudes; the heave force on the 0.1 s FFT grid) from 0.01 m heave and 1° roll, stopped when the roll exceeds {THRESHOLD_DEG}° or after {MAX_DURATION_H} h (RK4, 0.2 s). Risk over {MAX_DURATION_H} h exposure by p1 eq 1.31 from the censored-exponential MLE with its exact 95 % interval, and by p1's own correction (rate minus one event per {MAX_DURATION_H} h, plus the smallest observed event fraction, here {added}).",
            v.description
        ))
        .figure(id);
    for (u10, est, _, events) in &rows {
        let key = format!("p1.fig1.10.u10_{u10}");
        report.quote(
            &format!("{key}.events"),
            &format!("simulations reaching 20° at U10 = {u10} m/s"),
            "—",
            None,
            *events as f64,
        )?;
        report.quote(
            &format!("{key}.rate_per_h"),
            &format!("MLE rate at U10 = {u10} m/s"),
            "1/h",
            None,
            est.rate_per_h,
        )?;
        report.quote(
            &format!("{key}.rate_upper_per_h"),
            &format!("upper 95 % bound of the rate at U10 = {u10} m/s"),
            "1/h",
            None,
            est.upper_per_h,
        )?;
    }
    Ok(())
}
