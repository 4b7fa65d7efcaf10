//! p2 Figure 1: the ITTC spectrum S_w and Grim's effective wave spectrum S_eff (the fitted
//! ARMA spectra S_6 and S_SDE come with the filter crate).

use std::f64::consts::PI;

use pararoll_spectra::{GrimEffectiveWave, Ittc, SpectralMoments, Spectrum};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::plot::{LineChart, Series};
use crate::report::Report;

/// S_w and S_eff for p2's sea state, head seas, Fn = 0.
pub fn effective_wave(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p2-fig1";
    let r = &ctx.reference;
    let h13 = r.p2("/sea_state/H13_m")?;
    let t01 = r.p2("/sea_state/T01_s")?;
    let length = r.p2("/sea_state/effective_wave_length_m")?;
    let sea = Ittc::new(h13, t01)?;
    let effective = GrimEffectiveWave::new(sea, length, PI)?;

    let omega: Vec<f64> = (1..=600).map(|i| 0.0025 * f64::from(i)).collect();
    let sw: Vec<f64> = omega.iter().map(|&w| sea.density(w)).collect();
    let seff: Vec<f64> = omega.iter().map(|&w| effective.density(w)).collect();
    CsvTable::new()
        .column("omega_rad_s", omega.clone())
        .column("s_w_m2s_rad", sw.clone())
        .column("s_eff_m2s_rad", seff.clone())
        .write(&ctx.data_path(id))?;
    let zip = |v: &[f64]| omega.iter().copied().zip(v.iter().copied()).collect();
    LineChart {
        title: format!("p2 Fig 1: ITTC H1/3 = {h13} m, T01 = {t01} s, L = {length} m, head seas"),
        x_label: "ω [rad/s]".to_owned(),
        y_label: "S(ω) [m²·s/rad]".to_owned(),
        series: vec![
            Series::line("S_w (ITTC)", zip(&sw)),
            Series::line("S_eff (Grim)", zip(&seff)),
        ],
    }
    .render(&ctx.figure_stem(id))?;

    let m_w = SpectralMoments::of(&sea, None)?;
    let m_eff = SpectralMoments::of(&effective, None)?;
    let table2_variance = r.p2("/table2_effective_wave/superposition/variance")?;
    report
        .section(id, "p2 Figure 1 — ITTC and effective wave spectra")
        .text(
            "S_w is p2 eq 1; S_eff = |H_ζ|² S_w with Grim's transfer function of p2 eq 2 for \
             L = 262 m in head seas at Fn = 0 (p2 eq 3, no encounter shift). The fitted 6th-order \
             ARMA spectrum S_6 and the spectrum of the simulated SDE, S_SDE, are added by the \
             filter crate. p2 prints no variance for S_eff; the nearest printed number is the \
             sample variance of its superposition time series in Table 2, quoted beside our \
             exact ∫S_eff dω.",
        )
        .figure(id);
    report.quote(
        "p2.fig1.sw.variance",
        "variance m0 of S_w",
        "m²",
        None,
        m_w.m0(),
    )?;
    report.quote(
        "p2.fig1.sw.hs_m",
        "Hs = 4√m0 of S_w",
        "m",
        Some(h13),
        m_w.hs_m(),
    )?;
    report.quote(
        "p2.fig1.sw.t01_s",
        "T01 of S_w",
        "s",
        Some(t01),
        m_w.t01_s(),
    )?;
    report.quote("p2.fig1.sw.tp_s", "Tp of S_w", "s", None, m_w.tp_s())?;
    report.quote(
        "p2.fig1.seff.variance",
        "variance of S_eff (paper: Table 2 sample variance)",
        "m²",
        Some(table2_variance),
        m_eff.m0(),
    )?;
    report.quote(
        "p2.fig1.seff.hs_m",
        "4√m0 of S_eff",
        "m",
        None,
        m_eff.hs_m(),
    )?;
    report.quote(
        "p2.fig1.seff.peak_omega",
        "peak frequency of S_eff",
        "rad/s",
        None,
        m_eff.peak_rad_s(),
    )?;
    report.quote("p2.fig1.seff.tp_s", "Tp of S_eff", "s", None, m_eff.tp_s())?;
    Ok(())
}
