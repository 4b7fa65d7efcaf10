//! p1 Figure 1.7: (a) Pierson–Moskowitz spectra for several wind speeds, (b) JONSWAP spectra
//! for several fetches.

use pararoll_spectra::{Jonswap, PiersonMoskowitz, SpectralMoments, Spectrum};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::plot::{LineChart, Series};
use crate::report::Report;

/// Wind speeds of panel (a), m/s (the paper gives none; a readable set).
const PM_WIND_SPEEDS_M_S: [f64; 4] = [10.0, 15.0, 20.0, 25.0];
/// Wind speed of panel (b), m/s.
const JONSWAP_WIND_M_S: f64 = 20.0;
/// Fetches of panel (b), km (the paper gives none; a readable set).
const JONSWAP_FETCHES_KM: [f64; 4] = [50.0, 100.0, 200.0, 400.0];

fn grid(stop: f64) -> Vec<f64> {
    (1..=(stop / 0.0025) as usize)
        .map(|i| 0.0025 * i as f64)
        .collect()
}

fn plot_family<S: Spectrum>(
    ctx: &Context,
    id: &str,
    title: &str,
    members: &[(String, String, S)],
) -> anyhow::Result<()> {
    let omega = grid(2.0);
    let mut table = CsvTable::new().column("omega_rad_s", omega.clone());
    let mut series = Vec::new();
    for (label, column, s) in members {
        let values: Vec<f64> = omega.iter().map(|&w| s.density(w)).collect();
        series.push(Series::line(
            label.clone(),
            omega.iter().copied().zip(values.iter().copied()).collect(),
        ));
        table = table.column(column.clone(), values);
    }
    table.write(&ctx.data_path(id))?;
    LineChart {
        title: title.to_owned(),
        x_label: "ω [rad/s]".to_owned(),
        y_label: "S(ω) [m²·s/rad]".to_owned(),
        series,
    }
    .render(&ctx.figure_stem(id))
}

/// Panel (a): p1 eq 1.21 in its standard form.
pub fn pierson_moskowitz(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p1-fig1.7a";
    let members = PM_WIND_SPEEDS_M_S
        .iter()
        .map(|&u| {
            Ok((
                format!("U10 = {u} m/s"),
                format!("s_u10_{u}_m2s_rad"),
                PiersonMoskowitz::from_wind(u)?,
            ))
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    plot_family(ctx, id, "p1 Fig 1.7a: Pierson–Moskowitz", &members)?;
    report
        .section(id, "p1 Figure 1.7a — Pierson–Moskowitz spectra")
        .text(
            "p1 eq 1.21 with α = 8.1·10⁻³ and ω0 = g/U19.5, U19.5 = 1.026·U10. **The printed \
             equation lacks the fourth power on ω0/ω**; we use the standard form \
             exp(−0.74 (ω0/ω)⁴). With the printed exponent the variance would be about 60 times \
             larger. The paper names no wind speeds for this panel; we plot U10 = 10, 15, 20 \
             and 25 m/s.",
        )
        .figure(id);
    for (_, column, s) in &members {
        let u = column
            .trim_start_matches("s_u10_")
            .trim_end_matches("_m2s_rad");
        let m = SpectralMoments::of(s, None)?;
        report.quote(
            &format!("p1.fig1.7a.u10_{u}.hs_m"),
            &format!("Hs of PM at U10 = {u} m/s"),
            "m",
            None,
            m.hs_m(),
        )?;
        report.quote(
            &format!("p1.fig1.7a.u10_{u}.tp_s"),
            &format!("Tp of PM at U10 = {u} m/s"),
            "s",
            None,
            m.tp_s(),
        )?;
    }
    Ok(())
}

/// Panel (b): p1 eq 1.22, fetch form.
pub fn jonswap(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p1-fig1.7b";
    let members = JONSWAP_FETCHES_KM
        .iter()
        .map(|&f| {
            Ok((
                format!("F = {f} km"),
                format!("s_fetch_{f}km_m2s_rad"),
                Jonswap::from_fetch(JONSWAP_WIND_M_S, f * 1e3)?,
            ))
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    plot_family(ctx, id, "p1 Fig 1.7b: JONSWAP, U10 = 20 m/s", &members)?;
    report
        .section(id, "p1 Figure 1.7b — JONSWAP spectra for several fetches")
        .text(
            "p1 eq 1.22: α = 0.076 (U10²/(F g))^0.22, ωp = 22 (g²/(U10 F))^⅓, γ = 3.3, \
             σ = 0.07 below and 0.09 above the peak. The paper gives no values for this panel; \
             we plot U10 = 20 m/s with fetches of 50, 100, 200 and 400 km. The longer the fetch, \
             the lower the peak frequency and the larger the energy, approaching the fully \
             developed sea of panel (a) (Hs 8.98 m at U10 = 20 m/s).",
        )
        .figure(id);
    for (_, column, s) in &members {
        let f = column
            .trim_start_matches("s_fetch_")
            .trim_end_matches("km_m2s_rad");
        let m = SpectralMoments::of(s, None)?;
        report.quote(
            &format!("p1.fig1.7b.fetch_{f}km.hs_m"),
            &format!("Hs of JONSWAP at U10 = 20 m/s, F = {f} km"),
            "m",
            None,
            m.hs_m(),
        )?;
        report.quote(
            &format!("p1.fig1.7b.fetch_{f}km.tp_s"),
            &format!("Tp of JONSWAP at U10 = 20 m/s, F = {f} km"),
            "s",
            None,
            m.tp_s(),
        )?;
    }
    Ok(())
}
