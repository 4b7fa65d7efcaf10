//! p2 Figure 1: the ITTC spectrum S_w, Grim's effective wave S_eff, the fitted 6th-order
//! spectrum S_6 and the spectrum S_SDE of simulated filter records.

use pararoll_spectra::{SpectralMoments, Spectrum};
use pararoll_synth::{WelchOptions, WelchPsd};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_shared::{effective_wave_records, p2_filter};
use crate::report::Report;
use crate::shared_results::P2Filter;
use pararoll_plot::{LineChart, Series};

/// Welch segment for S_SDE, samples of 0.1 s.
const SEGMENT: usize = 4096;

/// S_w, S_eff, S_6 (ours and the paper's coefficients), S_SDE.
pub fn effective_wave(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p2-fig1";
    let p2 = p2_filter(ctx)?;
    let records = effective_wave_records(ctx)?;
    // S_SDE: Welch estimates of every SDE record, averaged.
    let s_sde = WelchPsd::mean_of(&records.sde, records.dt_s, WelchOptions::new(SEGMENT))?;

    let omega: Vec<f64> = (1..=600).map(|i| 0.0025 * f64::from(i)).collect();
    let column = |f: &dyn Fn(f64) -> f64| -> Vec<f64> { omega.iter().map(|&w| f(w)).collect() };
    let sw = column(&|w| p2.sea.density(w));
    let seff = column(&|w| p2.effective.density(w));
    let s6 = column(&|w| p2.fit.filter.density(w));
    let s6_paper = column(&|w| p2.paper.density(w));
    let sde: Vec<(f64, f64)> = s_sde
        .omega_rad_s
        .iter()
        .copied()
        .zip(s_sde.density.iter().copied())
        .filter(|(w, _)| *w > 0.0 && *w <= 1.5)
        .collect();
    CsvTable::new()
        .column("omega_rad_s", omega.clone())
        .column("s_w_m2s_rad", sw.clone())
        .column("s_eff_m2s_rad", seff.clone())
        .column("s_6_ours_m2s_rad", s6.clone())
        .column("s_6_paper_coefficients_m2s_rad", s6_paper.clone())
        .column(
            "s_sde_welch_interpolated_m2s_rad",
            omega
                .iter()
                .map(|&w| pararoll_numeric::interpolate_points_within(&sde, w).unwrap_or(0.0))
                .collect(),
        )
        .write(&ctx.data_path(id))?;
    let zip = |v: &[f64]| omega.iter().copied().zip(v.iter().copied()).collect();
    let mut sde_series = Series::line("S_SDE (Welch of our filter's records)", sde);
    sde_series.markers = true;
    LineChart {
        title: format!(
            "p2 Fig 1: ITTC H1/3 = {} m, T01 = {} s, L = {} m, head seas",
            ctx.p2.h13_m, ctx.p2.t01_s, ctx.p2.effective_wave_length_m
        ),
        x_label: "ω [rad/s]".to_owned(),
        y_label: "S(ω) [m²·s/rad]".to_owned(),
        series: vec![
            Series::line("S_w (ITTC)", zip(&sw)),
            Series::line("S_eff (Grim)", zip(&seff)),
            Series::line("S_6 (our fit)", zip(&s6)),
            Series::line("S_6 (p2 Table 1)", zip(&s6_paper)),
            sde_series,
        ],
    }
    .render(&ctx.figure_stem(id))?;

    describe(
        report,
        id,
        ctx.p2.effective_wave_length_m,
        records.sde.len(),
    );
    quote_moments(ctx, report, p2)?;
    let sde_integral: f64 = s_sde.density.iter().sum::<f64>() * s_sde.omega_rad_s[1];
    report.quote(
        "p2.fig1.ssde.variance",
        "∫S_SDE dω of the simulated records",
        "m²",
        None,
        sde_integral,
    )
}

/// The section and how each spectrum is made.
fn describe(report: &mut Report, id: &str, length_m: f64, sde_records: usize) {
    report
        .section(
            id,
            "p2 Figure 1 — ITTC, effective wave, 6th-order and SDE spectra",
        )
        .text(&format!(
            "S_w is p2 eq 1; S_eff = |H_ζ|² S_w with Grim's transfer function of p2 eq 2 for \
             L = {} m in head seas at Fn = 0 (p2 eq 3, no encounter shift). S_6 is p2 eq 10 \
             with our coefficients (Table 1 section) and with the paper's. S_SDE is the Welch \
             estimate (Hann, {SEGMENT} samples of 0.1 s) averaged over the {} SDE records of \
             Table 2. p2 prints no variance for S_eff; the nearest printed number is the sample \
             variance of its superposition series in Table 2, quoted beside our exact ∫S_eff dω.",
            length_m, sde_records
        ))
        .figure(id);
}

/// The moments of S_w (Hs and T01 beside p2's sea state) and of S_eff (its variance beside
/// Table 2's sample variance).
fn quote_moments(ctx: &Context, report: &mut Report, p2: &P2Filter) -> anyhow::Result<()> {
    let m_w = SpectralMoments::of(&p2.sea, None)?;
    let m_eff = SpectralMoments::of(&p2.effective, None)?;
    let r = &ctx.reference;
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
        Some(r.p2("/sea_state/H13_m")?),
        m_w.hs_m(),
    )?;
    report.quote(
        "p2.fig1.sw.t01_s",
        "T01 of S_w",
        "s",
        Some(r.p2("/sea_state/T01_s")?),
        m_w.t01_s(),
    )?;
    report.quote("p2.fig1.sw.tp_s", "Tp of S_w", "s", None, m_w.tp_s())?;
    report.quote(
        "p2.fig1.seff.variance",
        "variance of S_eff (paper: Table 2 sample variance)",
        "m²",
        Some(r.p2("/table2_effective_wave/superposition/variance")?),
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
    report.quote("p2.fig1.seff.tp_s", "Tp of S_eff", "s", None, m_eff.tp_s())
}
