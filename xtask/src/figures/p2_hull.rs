//! p2 Table 3, Figs 4–7 and 9 with the C11-class hull from real lines: particulars, GM variation
//! against the effective wave and its time series, PDFs and spectra, and the GZ curve.

use pararoll_synth::{HistogramDensity, NonMemoryTransform, SampleMoments, WelchOptions, WelchPsd};

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_shared::{effective_wave_records, p2_restoring};
use crate::report::Report;
use crate::shared_results::P2Restoring;
use crate::study::P2Study;
use pararoll_plot::{LineChart, Series};

/// What the C11-class hull is, in the study's own numbers.
fn stand_in(study: &P2Study) -> String {
    let c = &study.c11;
    format!(
        "The C11's offsets are not public. The hull here is real container-ship lines: the DTC \
         post-Panamax container ship (el Moctar, Shigunov & Zorn 2012; public mesh, data/dtc), \
         its sections moved along the length by Lackenby's method (1950) from its Cb of {} to \
         the C11's {} with the DTC's LCB/Lpp kept (the C11's LCB is not published), then \
         stretched affinely to the C11's Lpp {} m, B {} m and T {} m and loaded to its GM {} m \
         (roll period {} s in the roll model). Matched: Cb, Lpp, B, T, GM, and so the \
         displacement. Not matched: the section shapes, the flare, the bow and stern (the \
         DTC's), and the LCB (the DTC's fraction). Its curves are computed from the mesh \
         (pressure integration over the wetted surface), never tuned to any roll result, and \
         differences from p2 below may come from the hull.",
        pararoll_hull::DtcParticulars::PUBLISHED.cb,
        c.cb,
        c.lpp_m,
        c.beam_m,
        c.draught_m,
        c.gm_m,
        study.roll_period_s,
    )
}

/// Table 3: the C11-class hull's particulars beside the C11's.
pub fn particulars(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let r = p2_restoring(ctx)?;
    let p = r.ship.particulars();
    let refp = |k: &str| ctx.reference.p2(&format!("/ship_C11_table3/{k}"));
    report
        .section(
            "p2-table3",
            "p2 Table 3 — principal particulars (C11-class hull from the DTC's lines)",
        )
        .text(&stand_in(&ctx.p2));
    report.quote(
        "p2.table3.lpp_m",
        "Lpp",
        "m",
        Some(refp("Lpp_m")?),
        r.ship.perpendiculars().lpp_m(),
    )?;
    report.quote("p2.table3.beam_m", "B", "m", Some(refp("B_m")?), p.beam_m)?;
    report.quote(
        "p2.table3.draught_m",
        "d",
        "m",
        Some(refp("d_m")?),
        p.draught_m,
    )?;
    report.quote("p2.table3.cb", "Cb", "—", Some(refp("Cb")?), p.cb)?;
    report.quote(
        "p2.table3.gm_m",
        "GM (hydrostatic)",
        "m",
        Some(refp("GM_m")?),
        p.gm_m,
    )?;
    report.quote(
        "p2.table3.displacement_t",
        "displacement",
        "t",
        None,
        p.displacement_kg / 1e3,
    )?;
    report.quote(
        "p2.table3.kg_m",
        "KG set for the GM",
        "m",
        None,
        r.ship.kg_m(),
    )?;
    report.quote("p2.table3.kb_m", "KB", "m", None, p.kb_m)?;
    report.quote("p2.table3.bm_m", "BM", "m", None, p.bm_m)?;
    quote_transformation(report, r)
}

/// How the C11-class hull was made: its LCB (the DTC's fraction, not the C11's, which is not
/// published) and the Lackenby shift coefficients of each half body.
fn quote_transformation(report: &mut Report, r: &P2Restoring) -> anyhow::Result<()> {
    let p = r.ship.particulars();
    let lpp = r.ship.perpendiculars().lpp_m();
    report.quote(
        "p2.table3.lcb_from_ap_m",
        "LCB forward of AP (the DTC's LCB/Lpp; the C11's is not published)",
        "m",
        None,
        p.lcb_from_ap_m,
    )?;
    report.quote(
        "p2.table3.lcb_fraction_error",
        "LCB/Lpp minus the DTC's",
        "—",
        None,
        p.lcb_from_ap_m / lpp - r.dtc_lcb_fraction,
    )?;
    report.quote(
        "p2.table3.lackenby_b_aft",
        "Lackenby shift coefficient b of the aft body (< 0: finer)",
        "—",
        None,
        r.shift.aft.b,
    )?;
    report.quote(
        "p2.table3.lackenby_b_fore",
        "Lackenby shift coefficient b of the fore body",
        "—",
        None,
        r.shift.fore.b,
    )?;
    Ok(())
}

/// Fig 4: ΔGM against the effective-wave elevation amidships with its 12th-order fit.
pub fn delta_gm(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p2-fig4";
    let r = p2_restoring(ctx)?;
    delta_gm_chart(ctx, r, id)?;
    report
        .section(id, "p2 Figure 4 — ΔGM against the effective-wave elevation (C11-class hull, real lines)")
        .text(&format!(
            "{} A regular wave of the ship's length with its trough (elevation > 0) or crest (< 0) amidships; equilibrium sinkage and trim at each; GM = GZ(2°)/sin 2° as p2 §2 describes; ΔGM = GM(wave) − GM(calm). Fitted by ρ1…ρ12 (no constant) in a scaled variable. A crest amidships lowers GM and a trough raises it, as on every container ship (p1 §1.2): the fine, flared ends emerge or immerse while the wall-sided midbody changes little; the rise in a trough is the larger.", stand_in(&ctx.p2)
        ))
        .figure(id);
    quote_delta_gm(report, r)
}

/// Fig 4's data and chart: the computed ΔGM points and the 12th-order fit through them.
fn delta_gm_chart(ctx: &Context, r: &P2Restoring, id: &str) -> anyhow::Result<()> {
    let g = NonMemoryTransform::polynomial(
        std::iter::once(0.0)
            .chain(r.dgm_fit.coefficients.iter().copied())
            .collect(),
    )?;
    let fitted: Vec<f64> = r.elevations_m.iter().map(|&a| g.apply(a)).collect();
    CsvTable::new()
        .column("elevation_m", r.elevations_m.clone())
        .column("delta_gm_m", r.delta_gm_m.clone())
        .column("delta_gm_fit_m", fitted.clone())
        .write(&ctx.data_path(id))?;
    let mut computed = Series::line(
        "computed (hydrostatic under the wave profile, GZ(2°)/sin 2°)",
        r.elevations_m
            .iter()
            .copied()
            .zip(r.delta_gm_m.iter().copied())
            .collect(),
    );
    computed.markers = true;
    LineChart {
        title: "p2 Fig 4 (C11-class hull, real lines): ΔGM against effective elevation amidships"
            .to_owned(),
        x_label: "effective wave elevation amidships [m] (trough +)".to_owned(),
        y_label: "ΔGM [m]".to_owned(),
        series: vec![
            computed,
            Series::line(
                "12th-order fit",
                r.elevations_m
                    .iter()
                    .copied()
                    .zip(fitted.iter().copied())
                    .collect(),
            ),
        ],
    }
    .render(&ctx.figure_stem(id))?;
    Ok(())
}

/// Fig 4's numbers: ρ1…ρ12, the fit's residual, ΔGM in crests and troughs of 3 and 6 m.
fn quote_delta_gm(report: &mut Report, r: &P2Restoring) -> anyhow::Result<()> {
    for (i, c) in r.dgm_fit.coefficients.iter().enumerate() {
        report.quote(
            &format!("p2.fig4.rho{}", i + 1),
            &format!("ρ{} of the ΔGM fit", i + 1),
            "m^(1-n)",
            None,
            *c,
        )?;
    }
    report.quote(
        "p2.fig4.fit_rms_residual_m",
        "rms residual of the 12th-order fit",
        "m",
        None,
        r.dgm_fit.rms_residual,
    )?;
    let at = |a: f64| {
        r.elevations_m
            .iter()
            .position(|e| (e - a).abs() < 1e-9)
            .map(|i| r.delta_gm_m[i])
    };
    for a in [-3.0, 3.0, -6.0, 6.0] {
        if let Some(d) = at(a) {
            let what = if a < 0.0 { "crest" } else { "trough" };
            report.quote(
                &format!("p2.fig4.delta_gm_{what}_{}m", a.abs()),
                &format!("ΔGM with a {what} of amplitude {} m amidships", a.abs()),
                "m",
                None,
                d,
            )?;
        }
    }
    report.quote(
        "p2.fig4.curve_ms",
        "wall time of the 41-point GZ and ΔGM curves with their fits (mesh)",
        "ms",
        None,
        1e3 * r.seconds.1,
    )?;
    Ok(())
}

/// Figs 5–7: GM variation series from the effective-wave records through the ΔGM fit.
pub fn gm_variation(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let r = p2_restoring(ctx)?;
    let records = effective_wave_records(ctx)?;
    let g = NonMemoryTransform::polynomial(
        std::iter::once(0.0)
            .chain(r.dgm_fit.coefficients.iter().copied())
            .collect(),
    )?;
    // Hold the fit at the edge of its data (|y| ≤ 6 m) rather than extrapolate a 12th-order polynomial.
    let transform =
        |x: &[f64]| -> Vec<f64> { x.iter().map(|v| g.apply(v.clamp(-6.0, 6.0))).collect() };
    let sup: Vec<Vec<f64>> = records.superposition.iter().map(|x| transform(x)).collect();
    let sde: Vec<Vec<f64>> = records.sde.iter().map(|x| transform(x)).collect();
    let dt = records.dt_s;
    gm_variation_series(ctx, report, &sup, &sde, dt)?;
    let pooled = gm_variation_pdfs(ctx, report, &sup, &sde)?;
    gm_variation_spectra(ctx, report, &sup, &sde, dt)?;
    quote_gm_variation_moments(report, &pooled)
}

/// Fig 5: the first 400 s of realisation 0 of each kind, and the section's account.
fn gm_variation_series(
    ctx: &Context,
    report: &mut Report,
    sup: &[Vec<f64>],
    sde: &[Vec<f64>],
    dt: f64,
) -> anyhow::Result<()> {
    let id5 = "p2-fig5";
    let shown = (400.0 / dt) as usize;
    let t: Vec<f64> = (0..shown).map(|j| j as f64 * dt).collect();
    CsvTable::new()
        .column("t_s", t.clone())
        .column("delta_gm_superposition_m", sup[0][..shown].to_vec())
        .column("delta_gm_sde_m", sde[0][..shown].to_vec())
        .write(&ctx.data_path(id5))?;
    let zip = |v: &[f64]| t.iter().copied().zip(v.iter().copied()).collect();
    LineChart {
        title: "p2 Fig 5 (C11-class, real lines): GM variation".to_owned(),
        x_label: "t [s]".to_owned(),
        y_label: "ΔGM [m]".to_owned(),
        series: vec![
            Series::line("superposition", zip(&sup[0][..shown])),
            Series::line("SDE", zip(&sde[0][..shown])),
        ],
    }
    .render(&ctx.figure_stem(id5))?;
    report
        .section(id5, "p2 Figures 5–7 — GM variation from the effective wave (C11-class hull, real lines)")
        .text(&format!("{} ΔGM(t) is the non-memory transform (p2 §2) of the effective-wave records of Table 2 by the Fig 4 fit, held at its value at |y| = 6 m beyond the fitted range. Fig 5: first 400 s of realisation 0 of each kind; Fig 6: pooled PDFs; Fig 7: averaged Welch spectra. The process is non-Gaussian: skewed by the asymmetric ΔGM curve.", stand_in(&ctx.p2)))
        .figure(id5);
    Ok(())
}

/// Fig 6: the pooled PDFs of both kinds on one set of bins; returns the pooled samples
/// (superposition, SDE).
fn gm_variation_pdfs(
    ctx: &Context,
    report: &mut Report,
    sup: &[Vec<f64>],
    sde: &[Vec<f64>],
) -> anyhow::Result<(Vec<f64>, Vec<f64>)> {
    let id6 = "p2-fig6";
    let pool = |r: &[Vec<f64>]| r.iter().flatten().copied().collect::<Vec<f64>>();
    let (ps, pd) = (pool(sup), pool(sde));
    let lo = ps.iter().chain(&pd).copied().fold(f64::INFINITY, f64::min);
    let hi = ps
        .iter()
        .chain(&pd)
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let hs = HistogramDensity::new(&ps, 80, Some((lo, hi)))?;
    let hd = HistogramDensity::new(&pd, 80, Some((lo, hi)))?;
    let x = hs.centres();
    CsvTable::new()
        .column("delta_gm_m", x.clone())
        .column("pdf_superposition_per_m", hs.density.clone())
        .column("pdf_sde_per_m", hd.density.clone())
        .write(&ctx.data_path(id6))?;
    let zipx = |v: &[f64]| x.iter().copied().zip(v.iter().copied()).collect();
    LineChart {
        title: "p2 Fig 6 (C11-class, real lines): PDF of the GM variation".to_owned(),
        x_label: "ΔGM [m]".to_owned(),
        y_label: "PDF [1/m]".to_owned(),
        series: vec![
            Series::line("superposition", zipx(&hs.density)),
            Series::line("SDE", zipx(&hd.density)),
        ],
    }
    .render_pdf_panels(&ctx.figure_stem(id6))?;
    report.figure_on_last(id6)?;
    Ok((ps, pd))
}

/// Fig 7: the Welch spectra averaged over the records of each kind, up to 2 rad/s.
fn gm_variation_spectra(
    ctx: &Context,
    report: &mut Report,
    sup: &[Vec<f64>],
    sde: &[Vec<f64>],
    dt: f64,
) -> anyhow::Result<()> {
    let id7 = "p2-fig7";
    let average = |rs: &[Vec<f64>]| WelchPsd::mean_of(rs, dt, WelchOptions::new(4096));
    let (ws, wd) = (average(sup)?, average(sde)?);
    let keep: Vec<usize> = (1..ws.omega_rad_s.len())
        .filter(|&k| ws.omega_rad_s[k] <= 2.0)
        .collect();
    let om: Vec<f64> = keep.iter().map(|&k| ws.omega_rad_s[k]).collect();
    let (ss, sd): (Vec<f64>, Vec<f64>) =
        keep.iter().map(|&k| (ws.density[k], wd.density[k])).unzip();
    CsvTable::new()
        .column("omega_rad_s", om.clone())
        .column("s_delta_gm_superposition_m2s_rad", ss.clone())
        .column("s_delta_gm_sde_m2s_rad", sd.clone())
        .write(&ctx.data_path(id7))?;
    let zipo = |v: &[f64]| om.iter().copied().zip(v.iter().copied()).collect();
    LineChart {
        title: "p2 Fig 7 (C11-class, real lines): spectrum of the GM variation".to_owned(),
        x_label: "ω [rad/s]".to_owned(),
        y_label: "S_ΔGM [m²·s/rad]".to_owned(),
        series: vec![
            Series::line("superposition", zipo(&ss)),
            Series::line("SDE", zipo(&sd)),
        ],
    }
    .render(&ctx.figure_stem(id7))?;
    report.figure_on_last(id7)
}

/// Fig 6's numbers: mean, variance, skewness and kurtosis of ΔGM of each kind.
fn quote_gm_variation_moments(
    report: &mut Report,
    (ps, pd): &(Vec<f64>, Vec<f64>),
) -> anyhow::Result<()> {
    for (kind, pooled) in [("superposition", ps), ("sde", pd)] {
        let m = SampleMoments::of(pooled)?;
        report.quote(
            &format!("p2.fig6.{kind}.mean_m"),
            &format!("mean ΔGM of the {kind} records"),
            "m",
            None,
            m.mean,
        )?;
        report.quote(
            &format!("p2.fig6.{kind}.variance_m2"),
            &format!("variance of ΔGM of the {kind} records"),
            "m²",
            None,
            m.variance,
        )?;
        report.quote(
            &format!("p2.fig6.{kind}.skewness"),
            &format!("skewness of ΔGM of the {kind} records"),
            "—",
            None,
            m.skewness,
        )?;
        report.quote(
            &format!("p2.fig6.{kind}.kurtosis"),
            &format!("kurtosis of ΔGM of the {kind} records"),
            "—",
            None,
            m.kurtosis,
        )?;
    }
    Ok(())
}

/// Fig 9: the C11-class hull's calm-water GZ curve with its odd 9th-order fit.
pub fn gz_curve(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p2-fig9";
    let r = p2_restoring(ctx)?;
    gz_chart(ctx, r, id)?;
    let gm = r.ship.particulars().gm_m;
    // Where GZ departs from GM·φ by 10 %.
    let departs = r
        .heels_rad
        .iter()
        .zip(&r.gz_m)
        .skip(1)
        .find(|(h, g)| ((*g / (gm * **h)) - 1.0).abs() > 0.1)
        .map_or(f64::NAN, |(h, _)| h.to_degrees());
    report
        .section(id, "p2 Figure 9 — GZ in still water (C11-class hull, real lines)")
        .text(&format!(
            "{} GZ from 0° to 80° in 2° steps, each heel with free sinkage and trim (Newton on volume and LCB), hydrostatic pressure integrated over the mesh's wetted surface clipped at the inclined waterline. p2 states that the C11's GZ is linear up to about 40°; this hull's departs from GM·φ by 10 % at {departs:.0}°.", stand_in(&ctx.p2)
        ))
        .figure(id);
    quote_gz(report, r, departs)
}

/// Fig 9's data and chart: computed GZ, its odd 9th-order fit and GM·φ.
fn gz_chart(ctx: &Context, r: &P2Restoring, id: &str) -> anyhow::Result<()> {
    let gm = r.ship.particulars().gm_m;
    let heels_deg: Vec<f64> = r.heels_rad.iter().map(|h| h.to_degrees()).collect();
    let fit: Vec<f64> = r
        .heels_rad
        .iter()
        .map(|&h| {
            gm * r
                .gz_fit
                .coefficients
                .iter()
                .enumerate()
                .map(|(n, c)| c * h.powi(2 * n as i32 + 1))
                .sum::<f64>()
        })
        .collect();
    let linear: Vec<f64> = r.heels_rad.iter().map(|h| gm * h).collect();
    CsvTable::new()
        .column("heel_deg", heels_deg.clone())
        .column("gz_m", r.gz_m.clone())
        .column("gz_fit_m", fit.clone())
        .column("gm_times_phi_m", linear.clone())
        .write(&ctx.data_path(id))?;
    let zip = |v: &[f64]| heels_deg.iter().copied().zip(v.iter().copied()).collect();
    let mut computed = Series::line("GZ (free sinkage and trim)", zip(&r.gz_m));
    computed.markers = true;
    LineChart {
        title: "p2 Fig 9 (C11-class hull, real lines): GZ in still water".to_owned(),
        x_label: "heel [deg]".to_owned(),
        y_label: "GZ [m]".to_owned(),
        series: vec![
            computed,
            Series::line("odd 9th-order fit", zip(&fit)),
            Series::line("GM·φ", zip(&linear)),
        ],
    }
    .render(&ctx.figure_stem(id))?;
    Ok(())
}

/// Fig 9's numbers: γ1…γ9 of GZ/GM, the fit's residual, where GZ stops being linear and the
/// largest GZ.
fn quote_gz(report: &mut Report, r: &P2Restoring, departs: f64) -> anyhow::Result<()> {
    for (i, c) in r.gz_fit.coefficients.iter().enumerate() {
        report.quote(
            &format!("p2.fig9.gamma{}", 2 * i + 1),
            &format!("γ{} of GZ/GM", 2 * i + 1),
            "rad^-n",
            None,
            *c,
        )?;
    }
    report.quote(
        "p2.fig9.fit_rms_residual",
        "rms residual of the GZ/GM fit",
        "—",
        None,
        r.gz_fit.rms_residual,
    )?;
    report.quote(
        "p2.fig9.linear_to_deg",
        "heel where GZ departs from GM·φ by 10 %",
        "deg",
        None,
        departs,
    )?;
    report.quote(
        "p2.fig9.max_gz_m",
        "largest GZ",
        "m",
        None,
        r.gz_m.iter().copied().fold(f64::MIN, f64::max),
    )?;
    Ok(())
}

/// Fig 8: the body plan, here of the C11-class hull (sections cut from its mesh): aft stations
/// drawn to port (left), forward stations to starboard (right), as a body plan is drawn.
pub fn body_plan(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p2-fig8";
    let r = p2_restoring(ctx)?;
    let perp = r.ship.perpendiculars();
    let sections = r.ship.hull().to_offsets(21, 40)?;
    let (mut aft, mut fwd) = (Vec::new(), Vec::new());
    let mut table = (Vec::new(), Vec::new(), Vec::new());
    for st in sections.stations() {
        let forward = st.x_m > perp.amidships_x_m();
        let side = if forward { 1.0 } else { -1.0 };
        let path = if forward { &mut fwd } else { &mut aft };
        // Up the station, back down, and along the centreline to the next one.
        path.push((0.0, st.points[0].0));
        path.extend(st.points.iter().map(|&(z, y)| (side * y, z)));
        path.extend(st.points.iter().rev().map(|&(z, y)| (side * y, z)));
        path.push((0.0, st.points[0].0));
        for &(z, y) in &st.points {
            table.0.push(st.x_m);
            table.1.push(z);
            table.2.push(y);
        }
    }
    CsvTable::new()
        .column("x_m", table.0)
        .column("z_m", table.1)
        .column("half_breadth_m", table.2)
        .write(&ctx.data_path(id))?;
    LineChart {
        title: "p2 Fig 8 (C11-class hull, real lines): body plan, 21 stations".to_owned(),
        x_label: "y [m] (aft stations left, forward stations right)".to_owned(),
        y_label: "z [m]".to_owned(),
        series: vec![
            Series::line("aft of amidships", aft),
            Series::line("forward of amidships", fwd),
        ],
    }
    .render(&ctx.figure_stem(id))?;
    report
        .section(id, "p2 Figure 8 — body plan (C11-class hull, real lines)")
        .text(&format!(
            "{} 21 stations cut from the mesh between its ends (transom overhang to bulb tip); the offsets format keeps the outer half-breadth at each height, so the hollow above the bulb is filled.", stand_in(&ctx.p2)
        ))
        .figure(id);
    Ok(())
}
