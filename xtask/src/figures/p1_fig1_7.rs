//! p1 Figure 1.7: (a) Pierson–Moskowitz spectra for several wind speeds, (b) JONSWAP spectra
//! for several fetches.

use pararoll_spectra::{Jonswap, PiersonMoskowitz, SpectralMoments, Spectrum};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::report::Report;
use pararoll_plot::{LineChart, Series};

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

/// One spectrum of a panel: its legend, its key in summary.json and the CSV column.
struct Member<S> {
    legend: String,
    key: String,
    meaning: String,
    spectrum: S,
}

/// Plots the members, writes their data and quotes Hs and Tp of each under `prefix`.
fn family<S: Spectrum>(
    ctx: &Context,
    report: &mut Report,
    id: &str,
    title: &str,
    members: &[Member<S>],
) -> anyhow::Result<()> {
    let omega = grid(2.0);
    let mut table = CsvTable::new().column("omega_rad_s", omega.clone());
    let mut series = Vec::new();
    for m in members {
        let values: Vec<f64> = omega.iter().map(|&w| m.spectrum.density(w)).collect();
        series.push(Series::line(
            m.legend.clone(),
            omega.iter().copied().zip(values.iter().copied()).collect(),
        ));
        table = table.column(format!("s_{}_m2s_rad", m.key), values);
    }
    table.write(&ctx.data_path(id))?;
    LineChart {
        title: title.to_owned(),
        x_label: "ω [rad/s]".to_owned(),
        y_label: "S(ω) [m²·s/rad]".to_owned(),
        series,
    }
    .render(&ctx.figure_stem(id))?;
    report.section(id, title).figure(id);
    let prefix = id.replace('-', ".");
    for m in members {
        let moments = SpectralMoments::of(&m.spectrum, None)?;
        let key = format!("{prefix}.{}", m.key);
        let what = &m.meaning;
        report.quote(
            &format!("{key}.hs_m"),
            &format!("Hs of {what}"),
            "m",
            None,
            moments.hs_m(),
        )?;
        report.quote(
            &format!("{key}.tp_s"),
            &format!("Tp of {what}"),
            "s",
            None,
            moments.tp_s(),
        )?;
    }
    Ok(())
}

/// Panel (a): p1 eq 1.21 in its standard form.
pub fn pierson_moskowitz(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let members = PM_WIND_SPEEDS_M_S
        .iter()
        .map(|&u| {
            Ok(Member {
                legend: format!("U10 = {u} m/s"),
                key: format!("u10_{u}"),
                meaning: format!("PM at U10 = {u} m/s"),
                spectrum: PiersonMoskowitz::from_wind(u)?,
            })
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    family(
        ctx,
        report,
        "p1-fig1.7a",
        "p1 Figure 1.7a — Pierson–Moskowitz spectra",
        &members,
    )?;
    report.text_on_last(
        "p1 eq 1.21 with α = 8.1·10⁻³ and ω0 = g/U19.5, U19.5 = 1.026·U10. **The printed \
         equation lacks the fourth power on ω0/ω**; we use the standard form \
         exp(−0.74 (ω0/ω)⁴). With the printed exponent the variance would be about 60 times \
         larger. The paper names no wind speeds for this panel; we plot U10 = 10, 15, 20 \
         and 25 m/s.",
    )
}

/// Panel (b): p1 eq 1.22, fetch form.
pub fn jonswap(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let members = JONSWAP_FETCHES_KM
        .iter()
        .map(|&f| {
            Ok(Member {
                legend: format!("F = {f} km"),
                key: format!("fetch_{f}km"),
                meaning: format!("JONSWAP at U10 = {JONSWAP_WIND_M_S} m/s, F = {f} km"),
                spectrum: Jonswap::from_fetch(JONSWAP_WIND_M_S, f * 1e3)?,
            })
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    family(
        ctx,
        report,
        "p1-fig1.7b",
        "p1 Figure 1.7b — JONSWAP spectra, U10 = 20 m/s, several fetches",
        &members,
    )?;
    report.text_on_last(
        "p1 eq 1.22: α = 0.076 (U10²/(F g))^0.22, ωp = 22 (g²/(U10 F))^⅓, γ = 3.3, \
         σ = 0.07 below and 0.09 above the peak. The paper gives no values for this panel; \
         we plot U10 = 20 m/s with fetches of 50, 100, 200 and 400 km. The longer the fetch, \
         the lower the peak frequency and the larger the energy, approaching the fully \
         developed sea of panel (a) (Hs 8.98 m at U10 = 20 m/s).",
    )
}
