//! p1 §1.5.6 (Figures 1.8–1.9): the printed significant wave heights at U10 = 21 and 22 m/s
//! beside those of the standard Pierson–Moskowitz spectrum.

use pararoll_spectra::{PiersonMoskowitz, SpectralMoments};

use crate::context::Context;
use crate::report::Report;

/// The note on p1's printed Hs.
pub fn printed_hs(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let printed_21 = ctx.reference.p1("/fig1.8/Hs_m_printed")?;
    let printed_22 = ctx.reference.p1("/fig1.9/Hs_m_printed")?;
    let hs = |u: f64| -> anyhow::Result<f64> {
        Ok(SpectralMoments::of(&PiersonMoskowitz::from_wind(u)?, None)?.hs_m())
    };
    let (hs21, hs22) = (hs(21.0)?, hs(22.0)?);
    report
        .section(
            "p1-fig1.8-hs",
            "p1 Figures 1.8–1.9 — the printed significant wave heights",
        )
        .text(&format!(
            "p1 states Hs = {printed_21} m at U10 = 21 m/s and Hs = {printed_22} m at 22 m/s. \
             The standard Pierson–Moskowitz spectrum (the one p1 eq 1.21 means) has \
             Hs = 4√m0 ≈ 0.21·U19.5²/g: {hs21:.2} m and {hs22:.2} m. Two facts show the printed \
             numbers do not come from that spectrum: they are about 40 % and 28 % lower, and \
             their ratio {:.3} is not the ratio (22/21)² = {:.4} that any spectrum whose level \
             scales with U10 gives. p1 draws a *random* spectrum per simulation (weights of 500 \
             random frequencies), so the printed heights are most likely sample values of one \
             record; the paper does not say. Our wave records use the standard spectrum; the \
             figures themselves come with the synthesis and ship models.",
            printed_22 / printed_21,
            (22.0f64 / 21.0).powi(2),
        ));
    report.quote(
        "p1.fig1.8.hs_m",
        "Hs of the standard PM spectrum at U10 = 21 m/s",
        "m",
        Some(printed_21),
        hs21,
    )?;
    report.quote(
        "p1.fig1.9.hs_m",
        "Hs of the standard PM spectrum at U10 = 22 m/s",
        "m",
        Some(printed_22),
        hs22,
    )?;
    report.quote(
        "p1.fig1.8.u10_for_printed_hs_m_s",
        "U10 at which the standard PM spectrum has the printed Hs of Fig 1.8",
        "m/s",
        None,
        21.0 * (printed_21 / hs21).sqrt(),
    )?;
    Ok(())
}
