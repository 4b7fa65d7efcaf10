//! Validation of the hull hydrostatics on real lines: the DTC container ship at its own scale,
//! by the mesh route and by sections sliced from the mesh, against its published particulars.
//! Not a figure of either paper; it is what the C11-class hull of p2's items rests on.

use pararoll_hull::{DtcParticulars, HullMesh, HullOffsets, LoadedHull, RegularWave};
use pararoll_numeric::SEA_WATER_DENSITY_KG_M3;

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::figures::p2_shared::dtc_mesh;
use crate::report::Report;
use pararoll_plot::{LineChart, Series};

/// GM of the validation loading, m: a typical container-ship GM, our choice (the DTC's
/// published loading conditions are not in the shared data).
const GM_M: f64 = 2.0;
/// Stations and points per station of the sliced sections.
const STATIONS: usize = 121;
const POINTS: usize = 60;

/// The DTC by both routes: particulars, calm GZ, GM on a crest and in a trough, ΔGM curve.
pub fn dtc(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "hull-dtc";
    let dtc = DtcParticulars::PUBLISHED;
    let mesh = dtc_mesh(ctx)?;
    let by_mesh = dtc.loaded(mesh.clone(), GM_M)?;
    let by_sections = LoadedHull::with_gm(
        mesh.to_offsets(STATIONS, POINTS)?,
        dtc.perpendiculars(),
        dtc.draught_m,
        GM_M,
        SEA_WATER_DENSITY_KG_M3,
    )?;
    report.section(id, "Hull validation — the DTC container ship at its own scale").text(&format!(
        "The DTC post-Panamax container ship (el Moctar, Shigunov & Zorn 2012), from its public bare-hull mesh ({} facets, data/dtc, model scale 1:{}), at its design draught {} m with GM set to {GM_M} m (our choice; no roll result depends on it). Two routes through one hydrostatics interface: hydrostatic pressure integrated over the mesh's wetted surface clipped at the heeled, trimmed, sunk water surface, and {STATIONS} sections × {POINTS} points sliced from the same mesh. Both solve free sinkage and trim at every heel and wave position. Cb uses Lpp = {} m. In regular waves of length Lpp a crest amidships lowers GM and a trough raises it, as on every container ship.",
        mesh.facet_count(), dtc.mesh_scale, dtc.draught_m, dtc.lpp_m
    ));
    let routes = Routes {
        mesh: &by_mesh,
        sections: &by_sections,
    };
    quote_particulars(report, &routes)?;
    gz_figure(ctx, report, &routes)?;
    quote_gm_in_waves(report, &routes)?;
    delta_gm_figure(ctx, report, &routes)
}

/// The DTC loaded by both routes through one hydrostatics interface.
struct Routes<'a> {
    mesh: &'a LoadedHull<HullMesh>,
    sections: &'a LoadedHull<HullOffsets>,
}

/// ∇, Cb, beam (beside the published values), LCB, KB and BM by both routes.
fn quote_particulars(report: &mut Report, routes: &Routes) -> anyhow::Result<()> {
    let dtc = DtcParticulars::PUBLISHED;
    for (route, ship) in [
        ("mesh", routes.mesh.particulars()),
        ("sections", routes.sections.particulars()),
    ] {
        report.quote(
            &format!("dtc.{route}.volume_m3"),
            &format!("displaced volume ∇ ({route})"),
            "m³",
            Some(dtc.volume_m3),
            ship.volume_m3,
        )?;
        report.quote(
            &format!("dtc.{route}.cb"),
            &format!("block coefficient with Lpp ({route})"),
            "—",
            Some(dtc.cb),
            ship.cb,
        )?;
        report.quote(
            &format!("dtc.{route}.beam_m"),
            &format!("waterline beam ({route})"),
            "m",
            Some(dtc.beam_m),
            ship.beam_m,
        )?;
        report.quote(
            &format!("dtc.{route}.lcb_from_ap_m"),
            &format!("LCB forward of the AP ({route})"),
            "m",
            None,
            ship.lcb_from_ap_m,
        )?;
        report.quote(
            &format!("dtc.{route}.kb_m"),
            &format!("KB ({route})"),
            "m",
            None,
            ship.kb_m,
        )?;
        report.quote(
            &format!("dtc.{route}.bm_m"),
            &format!("BM ({route})"),
            "m",
            None,
            ship.bm_m,
        )?;
    }
    Ok(())
}

/// The calm-water GZ curves of both routes, 0–80° in 2° steps, and their largest GZ.
fn gz_figure(ctx: &Context, report: &mut Report, routes: &Routes) -> anyhow::Result<()> {
    let (by_mesh, by_sections) = (routes.mesh, routes.sections);
    let heels: Vec<f64> = (0..=40)
        .map(|i| (2.0 * f64::from(i)).to_radians())
        .collect();
    let gz_mesh = by_mesh.gz_curve(&heels, None)?;
    let gz_sections = by_sections.gz_curve(&heels, None)?;
    let deg: Vec<f64> = heels.iter().map(|h| h.to_degrees()).collect();
    let gz_id = "hull-dtc-gz";
    CsvTable::new()
        .column("heel_deg", deg.clone())
        .column("gz_mesh_m", gz_mesh.clone())
        .column("gz_sections_m", gz_sections.clone())
        .write(&ctx.data_path(gz_id))?;
    let zip = |y: &[f64]| deg.iter().copied().zip(y.iter().copied()).collect();
    LineChart {
        title: format!("DTC: GZ in still water, GM = {GM_M} m"),
        x_label: "heel [deg]".to_owned(),
        y_label: "GZ [m]".to_owned(),
        series: vec![
            Series::line("mesh", zip(&gz_mesh)),
            Series::line("sections", zip(&gz_sections)),
        ],
    }
    .render(&ctx.figure_stem(gz_id))?;
    report.figure_on_last(gz_id)?;
    let largest = |gz: &[f64]| gz.iter().copied().fold(f64::MIN, f64::max);
    report.quote(
        "dtc.mesh.max_gz_m",
        "largest GZ (mesh)",
        "m",
        None,
        largest(&gz_mesh),
    )?;
    report.quote(
        "dtc.sections.max_gz_m",
        "largest GZ (sections)",
        "m",
        None,
        largest(&gz_sections),
    )
}

/// ΔGM with a crest or a trough amidships in regular waves of length Lpp and height 4, 8 and
/// 12 m, by both routes.
fn quote_gm_in_waves(report: &mut Report, routes: &Routes) -> anyhow::Result<()> {
    let (by_mesh, by_sections) = (routes.mesh, routes.sections);
    let dtc = DtcParticulars::PUBLISHED;
    let mid = dtc.perpendiculars().amidships_x_m();
    let (calm_mesh, calm_sections) = (by_mesh.gm_m(None)?, by_sections.gm_m(None)?);
    for h in [4.0, 8.0, 12.0] {
        for (where_, crest) in [("crest", mid), ("trough", mid + 0.5 * dtc.lpp_m)] {
            let wave = RegularWave {
                length_m: dtc.lpp_m,
                height_m: h,
                crest_x_m: crest,
            };
            let m = by_mesh.gm_m(Some(&wave))? - calm_mesh;
            let s = by_sections.gm_m(Some(&wave))? - calm_sections;
            report.quote(
                &format!("dtc.mesh.dgm_{where_}_h{h}m"),
                &format!("ΔGM, {where_} amidships, λ = Lpp, H = {h} m (mesh)"),
                "m",
                None,
                m,
            )?;
            report.quote(
                &format!("dtc.sections.dgm_{where_}_h{h}m"),
                &format!("ΔGM, {where_} amidships, λ = Lpp, H = {h} m (sections)"),
                "m",
                None,
                s,
            )?;
        }
    }
    Ok(())
}

/// The ΔGM curves of both routes over effective elevations of ±6 m, and their largest
/// relative difference.
fn delta_gm_figure(ctx: &Context, report: &mut Report, routes: &Routes) -> anyhow::Result<()> {
    let (by_mesh, by_sections) = (routes.mesh, routes.sections);
    let dtc = DtcParticulars::PUBLISHED;
    let elevations: Vec<f64> = (0..=24).map(|i| -6.0 + 0.5 * f64::from(i)).collect();
    let dgm_mesh: Vec<f64> = by_mesh
        .delta_gm_curve(&elevations, dtc.lpp_m)?
        .into_iter()
        .map(|p| p.1)
        .collect();
    let dgm_sections: Vec<f64> = by_sections
        .delta_gm_curve(&elevations, dtc.lpp_m)?
        .into_iter()
        .map(|p| p.1)
        .collect();
    let worst = dgm_mesh
        .iter()
        .zip(&dgm_sections)
        .filter(|(m, _)| m.abs() > 1e-9)
        .map(|(m, s)| ((m - s) / m).abs())
        .fold(0.0, f64::max);
    report.quote(
        "dtc.dgm_max_relative_difference",
        "largest |mesh − sections|/|mesh| of ΔGM over ±6 m",
        "—",
        None,
        worst,
    )?;
    let dgm_id = "hull-dtc-dgm";
    CsvTable::new()
        .column("elevation_m", elevations.clone())
        .column("delta_gm_mesh_m", dgm_mesh.clone())
        .column("delta_gm_sections_m", dgm_sections.clone())
        .write(&ctx.data_path(dgm_id))?;
    let zipe = |y: &[f64]| elevations.iter().copied().zip(y.iter().copied()).collect();
    LineChart {
        title: "DTC: ΔGM against the effective elevation amidships (λ = Lpp)".to_owned(),
        x_label: "effective wave elevation amidships [m] (trough +)".to_owned(),
        y_label: "ΔGM [m]".to_owned(),
        series: vec![
            Series::line("mesh", zipe(&dgm_mesh)),
            Series::line("sections", zipe(&dgm_sections)),
        ],
    }
    .render(&ctx.figure_stem(dgm_id))?;
    report.figure_on_last(dgm_id)
}
