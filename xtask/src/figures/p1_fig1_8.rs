//! p1 Figure 1.8, top panels: a wave record at U10 = 21 m/s from 500 random-frequency
//! components (p1 eq 1.25) and its spectrum beside the analytic Pierson–Moskowitz spectrum.

use pararoll_spectra::{Discretisation, PiersonMoskowitz, Spectrum};
use pararoll_synth::{AmplitudeRule, Superposition, WelchOptions, WelchPsd};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::record_moments;
use crate::report::Report;
use pararoll_plot::{LineChart, Series};

const U10_M_S: f64 = 21.0;
const COMPONENTS: usize = 500;
const DURATION_S: f64 = 3600.0;
const DT_S: f64 = 0.25;
const SEGMENT_S: f64 = 256.0;
const SEED: u64 = 1_008;
/// Seconds of the record drawn in the time-series panel.
const SHOWN_S: f64 = 300.0;

/// The record and its spectrum.
pub fn wave_record(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let sea = PiersonMoskowitz::from_wind(U10_M_S)?;
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(SEED);
    let bins = Discretisation::random_frequencies(&sea, COMPONENTS, &mut rng)?;
    let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng);
    let n = (DURATION_S / DT_S) as usize;
    let eta = wave.sample_uniform(0.0, DT_S, n)?;
    let t: Vec<f64> = (0..n).map(|j| j as f64 * DT_S).collect();

    let id_a = "p1-fig1.8a";
    let shown = (SHOWN_S / DT_S) as usize;
    CsvTable::new()
        .column("t_s", t.clone())
        .column("eta_m", eta.clone())
        .write(&ctx.data_path(id_a))?;
    LineChart {
        title: format!("p1 Fig 1.8 (top left): PM wave record, U10 = {U10_M_S} m/s, {COMPONENTS} random frequencies"),
        x_label: "t [s]".to_owned(),
        y_label: "η [m]".to_owned(),
        series: vec![Series::line("η(t)", t.iter().copied().zip(eta.iter().copied()).take(shown).collect())],
    }
    .render(&ctx.figure_stem(id_a))?;

    let id_b = "p1-fig1.8b";
    let psd = WelchPsd::estimate(&eta, DT_S, WelchOptions::new((SEGMENT_S / DT_S) as usize))?;
    let keep: Vec<usize> = (0..psd.omega_rad_s.len())
        .filter(|&k| psd.omega_rad_s[k] <= 2.0)
        .collect();
    let omega: Vec<f64> = keep.iter().map(|&k| psd.omega_rad_s[k]).collect();
    let estimate: Vec<f64> = keep.iter().map(|&k| psd.density[k]).collect();
    let analytic: Vec<f64> = omega.iter().map(|&w| sea.density(w)).collect();
    CsvTable::new()
        .column("omega_rad_s", omega.clone())
        .column("s_record_welch_m2s_rad", estimate.clone())
        .column("s_pm_m2s_rad", analytic.clone())
        .write(&ctx.data_path(id_b))?;
    let zip = |v: &[f64]| omega.iter().copied().zip(v.iter().copied()).collect();
    LineChart {
        title: "p1 Fig 1.8 (top right): spectrum of the record and the analytic PM".to_owned(),
        x_label: "ω [rad/s]".to_owned(),
        y_label: "S(ω) [m²·s/rad]".to_owned(),
        series: vec![
            Series::line(
                format!("record (Welch, {} averages)", psd.averages),
                zip(&estimate),
            ),
            Series::line("analytic PM", zip(&analytic)),
        ],
    }
    .render(&ctx.figure_stem(id_b))?;

    report
        .section(
            "p1-fig1.8",
            "p1 Figure 1.8 (top panels) — a wave record and its spectrum",
        )
        .text(&format!(
            "Rice superposition (p1 eq 1.23 with the one-sided amplitude √(2SΔω); the printed \
             2(SΔω)^½ doubles the variance) of {COMPONENTS} frequencies drawn from \
             p(ω) = S/σ² (p1 eq 1.25), each carrying σ²/{COMPONENTS}, for the standard PM \
             spectrum at U10 = {U10_M_S} m/s; seed {SEED}, {DURATION_S} s at dt = {DT_S} s. The \
             right panel is a Welch estimate (Hann, {SEGMENT_S} s segments, 50 % overlap). \
             The heave and roll panels come with the ship models. p1 prints Hs = 5.9 m for \
             this sea state; the standard spectrum has 9.90 m (see the note below).",
        ))
        .figure(id_a)
        .figure(id_b);
    let m = record_moments::quote(report, "p1.fig1.8.record", "the U10 = 21 m/s record", &eta)?;
    report.quote(
        "p1.fig1.8.record.hs_m",
        "4√(sample variance) of the record",
        "m",
        Some(ctx.reference.p1("/fig1.8/Hs_m_printed")?),
        4.0 * m.variance.sqrt(),
    )?;
    Ok(())
}
