//! `pararoll hull transform`: Lackenby's transformation (hull crate, `lackenby_transform`)
//! of the hull read, then an affine stretch, written as offsets CSV or binary STL with the
//! coefficients before and after printed as JSON. The flags are in `hull_command`.

use std::io::Write;

use anyhow::{Context, bail};
use pararoll_hull::{
    FormTarget, FormTransform, HalfBodyShift, HullGeometry, HullOffsets, LoadedHull, Particulars,
    Perpendiculars, SectionShift, Station, lackenby_transform,
};
use serde_json::{Value, json};

use crate::hull_command::TransformArgs;

/// Runs `pararoll hull transform`, writing the report to `out`.
pub fn run(args: &TransformArgs, out: &mut dyn Write) -> anyhow::Result<()> {
    let src = &args.source;
    let (hull, perp) = src.read()?;
    let before = LoadedHull::new(hull.clone(), perp, src.draught, 0.0, args.rho)?.particulars();
    let ratios = [
        ratio("--to-lpp-m", args.to_lpp_m, before.lpp_m)?,
        ratio("--to-beam-m", args.to_beam_m, before.beam_m)?,
        ratio("--to-draught-m", args.to_draught_m, src.draught)?,
    ];
    let rx = ratios[0];
    let target = FormTarget {
        cb: args.cb,
        lcb_from_ap_m: args.lcb_from_ap_m.map(|l| l / rx),
        parallel_middle_body_added_m: args.parallel_middle_body_added_m / rx,
    };
    let transform = match lackenby_transform(&hull, perp, src.draught, &target) {
        Ok(t) => t,
        Err(e) if rx != 1.0 => {
            return Err(anyhow::Error::new(e).context(format!(
                "the transformation works in the source's frame: its lengths times {rx} are the output's"
            )));
        }
        Err(e) => return Err(e.into()),
    };
    let out_perp =
        Perpendiculars::new(perp.aft_x_m() * rx, perp.lpp_m() * rx).context("--to-lpp-m")?;
    let ship = LoadedHull::new(
        stretched(&transform.hull, ratios)?,
        out_perp,
        src.draught * ratios[2],
        0.0,
        args.rho,
    )
    .context("the transformed hull")?;
    let after = ship.particulars();
    let bytes = match ship.hull() {
        HullGeometry::Sections(o) => o
            .to_csv_with_comments(&[&provenance(args, &before, &transform, &after)])
            .into_bytes(),
        HullGeometry::Mesh(m) => m.to_stl_bytes(),
    };
    pararoll_plot::write_file_atomically(&args.write, &bytes, &[src.path()])?;
    serde_json::to_writer_pretty(
        &mut *out,
        &json!({
            "written": args.write.display().to_string(),
            "source": src.path().display().to_string(),
            "geometry": ship.hull().kind(),
            "method": "Lackenby (1950) at the source's draught, then an affine stretch (x, y, z)",
            "stretch": ratios,
            "before": coefficients(&before, perp),
            "after": coefficients(&after, out_perp),
            "after_lackenby_before_stretch": {
                "cb": transform.after.cb, "lcb_from_ap_m": transform.after.lcb_from_ap_m,
                "volume_m3": transform.after.volume_m3,
            },
            "shift": shift(&transform.shift),
            "target": {
                "cb": args.cb, "lcb_from_ap_m": args.lcb_from_ap_m,
                "parallel_middle_body_added_m": args.parallel_middle_body_added_m,
                "lpp_m": after.lpp_m, "beam_m": before.beam_m * ratios[1],
                "draught_m": after.draught_m,
            },
        }),
    )?;
    writeln!(out)?;
    Ok(())
}

/// The stretch of one axis: `target / source`, 1 when no target is given.
fn ratio(flag: &str, target: Option<f64>, source: f64) -> anyhow::Result<f64> {
    match target {
        None => Ok(1.0),
        Some(v) if v.is_finite() && v > 0.0 => Ok(v / source),
        Some(v) => bail!("{flag} {v}: allowed a finite length > 0 m"),
    }
}

/// `hull` stretched about the origin by `[rx, ry, rz]` along (x, y, z).
fn stretched(hull: &HullGeometry, [rx, ry, rz]: [f64; 3]) -> anyhow::Result<HullGeometry> {
    Ok(match hull {
        HullGeometry::Mesh(m) => HullGeometry::Mesh(m.scaled([rx, ry, rz])?),
        HullGeometry::Sections(o) => HullGeometry::Sections(HullOffsets::new(
            o.stations()
                .iter()
                .map(|s| Station {
                    x_m: s.x_m * rx,
                    points: s.points.iter().map(|&(z, y)| (z * rz, y * ry)).collect(),
                })
                .collect(),
        )?),
    })
}

/// The coefficients of a hull floating at its draught, for the report.
fn coefficients(p: &Particulars, perp: Perpendiculars) -> Value {
    json!({
        "lpp_m": p.lpp_m, "ap_x_m": perp.aft_x_m(), "beam_m": p.beam_m, "draught_m": p.draught_m,
        "cb": p.cb, "lcb_from_ap_m": p.lcb_from_ap_m, "volume_m3": p.volume_m3,
        "displacement_kg": p.displacement_kg,
    })
}

/// The shift applied, in the source's frame.
fn shift(s: &SectionShift) -> Value {
    let half = |h: &HalfBodyShift| json!({ "half_length_m": h.half_length_m, "a": h.a, "b": h.b });
    json!({
        "amidships_x_m": s.amidships_x_m, "aft": half(&s.aft), "fore": half(&s.fore),
        "of": "dx = L_h (1 - xi)(a + b xi) outward from amidships, xi = |x - amidships| / L_h, in the source's frame",
    })
}

/// The comment line of a written offsets file: source, targets and shift.
fn provenance(
    args: &TransformArgs,
    before: &Particulars,
    t: &FormTransform<HullGeometry>,
    after: &Particulars,
) -> String {
    let src = &args.source;
    let lcb = args
        .lcb_from_ap_m
        .map_or("the source's LCB/Lpp".to_owned(), |l| format!("{l} m"));
    let (aft, fore) = (&t.shift.aft, &t.shift.fore);
    format!(
        "transformed by `pararoll hull transform` (Lackenby 1950) from {} (Lpp {} m, AP x {} m, T {} m, Cb {:.5}); target Cb {}, LCB from AP {lcb}, parallel middle body added {} m, Lpp {} m, B {} m, T {} m; shift amidships x {} m, aft a {} b {}, fore a {} b {}; result Cb {:.5}, LCB from AP {:.4} m",
        src.path().display(),
        src.lpp_m,
        src.ap_x_m,
        src.draught,
        before.cb,
        args.cb,
        args.parallel_middle_body_added_m,
        after.lpp_m,
        after.beam_m,
        after.draught_m,
        t.shift.amidships_x_m,
        aft.a,
        aft.b,
        fore.a,
        fore.b,
        after.cb,
        after.lcb_from_ap_m,
    )
}
