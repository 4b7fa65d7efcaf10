//! `pararoll hull …`: particulars, GZ, GM in waves, slicing a mesh, Lackenby's form
//! transformation, and the C11 stand-in.

use pararoll_numeric::SEA_WATER_DENSITY_KG_M3;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use clap::{Args, Subcommand};
use pararoll_hull::{
    C11Particulars, GmWaveSampling, HeelGrid, HullGeometry, LoadedHull, Perpendiculars, Stability,
    c11_standin,
};

use crate::{hull_input, hull_transform};
use serde_json::json;

/// `pararoll hull <verb>`.
#[derive(Debug, Args)]
pub struct HullCommand {
    #[command(subcommand)]
    verb: HullVerb,
}

/// The mesh options, flattened into the verbs that read a mesh.
#[derive(Debug, Args)]
struct MeshArgs {
    /// Which file axis is the hull's x (forward), y and z (up), e.g. `x,-y,z` or `-x,y,z`.
    #[arg(
        long,
        default_value = "x,y,z",
        value_name = "AXES",
        allow_hyphen_values = true
    )]
    mesh_axes: String,
    /// Scale from file units to metres: one factor for all axes (e.g. 59.407 for the DTC
    /// mesh) or `sx,sy,sz` to stretch the hull affinely; a negative factor mirrors its axis
    /// (e.g. `-59.407,59.407,59.407`).
    #[arg(
        long,
        default_value = "1",
        value_name = "S|SX,SY,SZ",
        allow_hyphen_values = true,
        value_parser = hull_input::parse_scale
    )]
    mesh_scale: [f64; 3],
    /// Point (m, after scaling) that becomes the origin, e.g. `0,0,5`.
    #[arg(
        long,
        default_value = "0,0,0",
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        value_parser = hull_input::parse_point
    )]
    mesh_origin_m: [f64; 3],
}

impl MeshArgs {
    fn options(&self) -> anyhow::Result<pararoll_hull::MeshOptions> {
        hull_input::mesh_options(
            &self.mesh_axes,
            self.mesh_scale,
            self.mesh_origin_m,
            "--mesh-axes",
        )
    }
}

/// The hull a verb reads and where it floats: the file, its perpendiculars and its draught.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub(crate) struct HullSource {
    /// Offsets CSV (`x_m,z_m,half_breadth_m`; see docs/hull.md).
    #[arg(
        long,
        value_name = "FILE",
        required_unless_present = "mesh",
        conflicts_with = "mesh"
    )]
    pub(crate) offsets: Option<PathBuf>,
    /// Closed hull surface as STL, ASCII or binary, optionally gzip-compressed (`.stl.gz`).
    #[arg(long, value_name = "FILE")]
    pub(crate) mesh: Option<PathBuf>,
    #[command(flatten)]
    mesh_args: MeshArgs,
    /// Length between perpendiculars Lpp, m (Cb, amidships and the default wave length use it).
    #[arg(long, value_name = "M")]
    pub(crate) lpp_m: f64,
    /// x of the aft perpendicular on the hull's axis, m.
    #[arg(long, default_value_t = 0.0, value_name = "M")]
    pub(crate) ap_x_m: f64,
    /// Level draught, m.
    #[arg(long, value_name = "M")]
    pub(crate) draught: f64,
}

impl HullSource {
    /// The hull read from its file, and its perpendiculars.
    pub(crate) fn read(&self) -> anyhow::Result<(HullGeometry, Perpendiculars)> {
        let hull = HullGeometry::read_with(
            self.offsets.as_deref(),
            self.mesh.as_deref(),
            &self.mesh_args.options()?,
            "--offsets, --mesh",
            |p| std::fs::read(p),
        )?;
        let perp = Perpendiculars::new(self.ap_x_m, self.lpp_m).context("--lpp-m, --ap-x-m")?;
        Ok((hull, perp))
    }

    /// The file given (--offsets or --mesh).
    pub(crate) fn path(&self) -> &Path {
        self.offsets
            .as_deref()
            .or(self.mesh.as_deref())
            .unwrap_or(Path::new(""))
    }
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct Loading {
    #[command(flatten)]
    source: HullSource,
    /// KG above the baseline, m (or give --gm).
    #[arg(
        long,
        value_name = "M",
        required_unless_present = "gm",
        conflicts_with = "gm"
    )]
    kg: Option<f64>,
    /// Calm-water GM, m (KG is set to KM − GM).
    #[arg(long, value_name = "M")]
    gm: Option<f64>,
    /// Water density, kg/m³.
    #[arg(long, default_value_t = SEA_WATER_DENSITY_KG_M3)]
    rho: f64,
}

impl Loading {
    fn load(&self) -> anyhow::Result<LoadedHull<HullGeometry>> {
        let (hull, perp) = self.source.read()?;
        let Some(stability) = Stability::from_kg_or_gm(self.kg, self.gm) else {
            bail!("--kg, --gm: give exactly one");
        };
        let loading = pararoll_hull::Loading {
            draught_m: self.source.draught,
            stability,
            rho_kg_m3: self.rho,
        };
        Ok(loading.load(hull, perp)?)
    }
}

#[derive(Debug, Subcommand)]
enum HullVerb {
    /// Upright particulars at a level draught: JSON.
    Particulars(Loading),
    /// GZ curve with free sinkage and trim: CSV `heel_deg,gz_m` (or JSON with the odd 9th-order fit).
    Gz(GzArgs),
    /// GM against crest position in a regular wave, and ΔGM against effective elevation
    /// amidships with its 12th-order fit: JSON.
    GmWave(GmWaveArgs),
    /// Cut transverse sections from a mesh and write them as an offsets CSV.
    Slice(SliceArgs),
    /// Vary a hull to a target Cb and LCB (Lackenby 1950), then stretch it: offsets CSV or
    /// binary STL, and JSON.
    ///
    /// Sections move along the length, each half body by its own smooth shift, at the
    /// source's draught; the result is then stretched affinely to --to-lpp-m, --to-beam-m and
    /// --to-draught-m. Writes offsets CSV for --offsets or binary STL for --mesh, and prints
    /// the coefficients before and after, and the shift, as JSON.
    Transform(TransformArgs),
    /// Write the offsets of the synthetic C11 stand-in (p2 Table 3 particulars) as CSV.
    /// Unrepresentative: its GM rises on a crest, so it cannot roll parametrically.
    C11Standin {
        /// Output file.
        #[arg(long, value_name = "FILE")]
        write: PathBuf,
    },
}

/// `pararoll hull gz`.
#[derive(Debug, Args)]
struct GzArgs {
    #[command(flatten)]
    loading: Loading,
    /// Largest heel, degrees.
    #[arg(long, default_value_t = 80.0)]
    to_deg: f64,
    /// Heel step, degrees.
    #[arg(long, default_value_t = 2.0)]
    step_deg: f64,
    /// JSON with the curve and the fit γ1…γ9 of GZ/GM.
    #[arg(long)]
    json: bool,
}

/// `pararoll hull gm-wave`.
#[derive(Debug, Args)]
struct GmWaveArgs {
    #[command(flatten)]
    loading: Loading,
    /// Wave height H, m.
    #[arg(long)]
    height: f64,
    /// Wave length λ, m [default: the hull length].
    #[arg(long)]
    lambda: Option<f64>,
    /// Order of the ΔGM polynomial.
    #[arg(long, default_value_t = 12)]
    order: usize,
}

/// `pararoll hull slice`.
#[derive(Debug, Args)]
struct SliceArgs {
    /// Closed hull surface as STL, ASCII or binary, optionally gzip-compressed.
    #[arg(long, value_name = "FILE")]
    mesh: PathBuf,
    #[command(flatten)]
    mesh_args: MeshArgs,
    /// Number of stations, evenly spaced over the mesh's length.
    #[arg(long, default_value_t = 121)]
    stations: usize,
    /// Points per station, evenly spaced from the section's keel to its top.
    #[arg(long, default_value_t = 60)]
    points: usize,
    /// Output offsets CSV.
    #[arg(long, value_name = "FILE")]
    write: PathBuf,
}

/// `pararoll hull transform`. Lengths of the target (--lcb-from-ap-m,
/// --parallel-middle-body-added-m) are in the output frame, after the stretch to --to-lpp-m.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub(crate) struct TransformArgs {
    #[command(flatten)]
    pub(crate) source: HullSource,
    /// Target block coefficient ∇/(Lpp B T) at the draught, in (0, 1]; an affine stretch
    /// keeps it.
    #[arg(long, value_name = "CB")]
    pub(crate) cb: f64,
    /// Target LCB forward of the aft perpendicular, m, in the output frame (after the stretch
    /// to --to-lpp-m) [default: the source's LCB/Lpp kept].
    #[arg(long, value_name = "M")]
    pub(crate) lcb_from_ap_m: Option<f64>,
    /// Parallel middle body to insert amidships, m in the output frame (≥ 0; the hull must be
    /// prismatic where it crosses amidships).
    #[arg(long, default_value_t = 0.0, value_name = "M")]
    pub(crate) parallel_middle_body_added_m: f64,
    /// Output Lpp, m: x is stretched by --to-lpp-m / --lpp-m [default: --lpp-m].
    #[arg(long, value_name = "M")]
    pub(crate) to_lpp_m: Option<f64>,
    /// Output waterline beam, m: y is stretched by its ratio to the source's waterline beam
    /// at --draught [default: the source's].
    #[arg(long, value_name = "M")]
    pub(crate) to_beam_m: Option<f64>,
    /// Output draught, m: z is stretched by --to-draught-m / --draught [default: --draught].
    #[arg(long, value_name = "M")]
    pub(crate) to_draught_m: Option<f64>,
    /// Water density for the displacements reported, kg/m³.
    #[arg(long, default_value_t = SEA_WATER_DENSITY_KG_M3, value_name = "KG_M3")]
    pub(crate) rho: f64,
    /// Output file: offsets CSV for --offsets, binary STL for --mesh (hull axes in metres:
    /// read it back with the default --mesh-axes, --mesh-scale and --mesh-origin-m).
    #[arg(long, value_name = "FILE")]
    pub(crate) write: PathBuf,
}

impl HullCommand {
    /// Runs the verb, writing to `out`.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        match self.verb {
            HullVerb::Particulars(l) => particulars(&l, out),
            HullVerb::Gz(args) => args.run(out),
            HullVerb::GmWave(args) => args.run(out),
            HullVerb::Slice(args) => args.run(out),
            HullVerb::Transform(args) => hull_transform::run(&args, out),
            HullVerb::C11Standin { write } => c11_standin_offsets(&write, out),
        }
    }
}

/// `pararoll hull particulars`: the calm-water particulars as JSON.
fn particulars(l: &Loading, out: &mut dyn Write) -> anyhow::Result<()> {
    let ship = l.load()?;
    let p = ship.particulars();
    serde_json::to_writer_pretty(
        &mut *out,
        &json!({
            "draught_m": p.draught_m, "volume_m3": p.volume_m3, "displacement_kg": p.displacement_kg,
            "lcb_m": p.lcb_m, "lcb_from_ap_m": p.lcb_from_ap_m, "lpp_m": p.lpp_m, "geometry": ship.hull().kind(), "kb_m": p.kb_m, "waterplane_area_m2": p.waterplane_area_m2,
            "waterplane_inertia_m4": p.waterplane_inertia_m4, "bm_m": p.bm_m, "km_m": p.km_m,
            "gm_m": p.gm_m, "cb": p.cb, "beam_m": p.beam_m,
        }),
    )?;
    writeln!(out)?;
    Ok(())
}

impl GzArgs {
    fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let grid = HeelGrid::new(self.to_deg, self.step_deg).context("--to-deg, --step-deg")?;
        let ship = self.loading.load()?;
        let scan = ship.gz_scan(&grid)?;
        if self.json {
            let fit = scan.gamma_fit()?;
            serde_json::to_writer_pretty(
                &mut *out,
                &json!({
                    "heel_deg": scan.heels_deg, "gz_m": scan.gz_m, "gm_m": scan.gm_m,
                    "fit": { "gamma": fit.coefficients, "of": "GZ/GM = sum gamma_(2n-1) phi^(2n-1), phi in rad, gamma_1 = 1 (GZ'(0) = GM)", "rms_residual": fit.rms_residual, "max_residual": fit.max_residual },
                }),
            )?;
            writeln!(out)?;
        } else {
            writeln!(out, "heel_deg,gz_m")?;
            for (h, g) in scan.heels_deg.iter().zip(&scan.gz_m) {
                writeln!(out, "{h},{g}")?;
            }
        }
        Ok(())
    }
}

impl GmWaveArgs {
    fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let sampling = GmWaveSampling::new(self.height, self.lambda, self.order)
            .context("--height, --lambda, --order")?;
        let ship = self.loading.load()?;
        let scan = ship.gm_wave_scan(&sampling)?;
        let fit = &scan.rho_fit;
        serde_json::to_writer_pretty(
            &mut *out,
            &json!({
                "wave_length_m": scan.wave_length_m, "wave_height_m": scan.wave_height_m, "gm_calm_m": scan.gm_calm_m,
                "crest_x_m": scan.crest_x_m, "gm_m": scan.gm_m,
                "elevation_m": scan.elevations_m, "delta_gm_m": scan.delta_gm_m,
                "fit": { "rho": fit.coefficients, "of": "delta GM = sum rho_n y^n, n = 1..order, y the effective elevation amidships (trough positive)", "rms_residual_m": fit.rms_residual, "max_residual_m": fit.max_residual },
            }),
        )?;
        writeln!(out)?;
        Ok(())
    }
}

impl SliceArgs {
    fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let SliceArgs {
            mesh,
            mesh_args,
            stations,
            points,
            write,
        } = self;
        let geometry = pararoll_hull::HullGeometry::read_with(
            None,
            Some(&mesh),
            &mesh_args.options()?,
            "--mesh",
            |p| std::fs::read(p),
        )?;
        let HullGeometry::Mesh(m) = geometry else {
            bail!("--mesh: expected a mesh");
        };
        let offsets = m.to_offsets(stations, points)?;
        let source = format!(
            "sliced by `pararoll hull slice` from {} ({} facets), {stations} stations x {points} points",
            mesh.display(),
            m.facet_count()
        );
        pararoll_plot::write_file_atomically(
            &write,
            offsets.to_csv_with_comments(&[&source]).as_bytes(),
            &[&mesh],
        )?;
        serde_json::to_writer_pretty(
            &mut *out,
            &json!({
                "written": write.display().to_string(), "stations": offsets.stations().len(),
                "points_per_station": points, "facets": m.facet_count(),
                "enclosed_volume_m3": m.enclosed_volume_m3(),
            }),
        )?;
        writeln!(out)?;
        Ok(())
    }
}

/// `pararoll hull c11-standin`: writes the stand-in's offsets and prints its particulars.
fn c11_standin_offsets(write: &std::path::Path, out: &mut dyn Write) -> anyhow::Result<()> {
    let ship = c11_standin(&C11Particulars::TABLE3)?;
    pararoll_plot::write_file_atomically(write, ship.hull().to_csv().as_bytes(), &[])?;
    let p = ship.particulars();
    serde_json::to_writer_pretty(
        &mut *out,
        &json!({
            "written": write.display().to_string(), "draught_m": p.draught_m, "kg_m": ship.kg_m(),
            "gm_m": p.gm_m, "cb": p.cb, "displacement_kg": p.displacement_kg,
            "note": "a synthetic stand-in built from the C11's published particulars (p2 Table 3), not the C11 hull; unrepresentative: GM rises on a crest",
        }),
    )?;
    writeln!(out)?;
    Ok(())
}
