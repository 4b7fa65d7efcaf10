//! `pararoll mathieu chart` and `pararoll mathieu characteristic`.

use std::io::Write;

use anyhow::bail;
use clap::{Args, Subcommand, ValueEnum};
use pararoll_ship::{MathieuFamily, chart_aq, chart_ratio_p, mathieu_characteristic};
use serde::Serialize;

use crate::linear_range::LinearRange;

/// Most points of one stability chart (about 20 s on one core).
const MAX_CHART_POINTS: usize = 250_000;

/// `pararoll mathieu <verb>`.
#[derive(Debug, Args)]
pub struct MathieuCommand {
    #[command(subcommand)]
    verb: MathieuVerb,
}

#[derive(Debug, Subcommand)]
enum MathieuVerb {
    /// Ince–Strutt stability chart on a grid: CSV `x,y,spectral_radius,stable`.
    Chart(ChartArgs),
    /// Characteristic values a_n(q) and b_n(q): JSON.
    Characteristic(CharacteristicArgs),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum ChartForm {
    /// y'' + 2ζy' + (a − 2q cos 2x) y = 0 over (a, q).
    Aq,
    /// φ̈ + 2μφ̇ + ω0²(1 + p cos ωt) φ = 0 over (ω/ω0, p).
    Ship,
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct ChartArgs {
    /// Which form of the equation.
    #[arg(long, value_enum, default_value = "aq")]
    form: ChartForm,
    /// First axis START:STOP:COUNT (a, or ω/ω0).
    #[arg(long, default_value = "-1:10:111", allow_hyphen_values = true)]
    x: LinearRange,
    /// Second axis START:STOP:COUNT (q, or p).
    #[arg(long, default_value = "0:5:51", allow_hyphen_values = true)]
    y: LinearRange,
    /// Damping: ζ for the (a, q) form, μ/ω0 for the ship form.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    damping: f64,
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct CharacteristicArgs {
    /// Order n.
    #[arg(long)]
    order: usize,
    /// Parameter q.
    #[arg(long)]
    q: f64,
}

#[derive(Debug, Serialize)]
struct Characteristic {
    order: usize,
    q: f64,
    a_n: f64,
    b_n: Option<f64>,
}

impl MathieuCommand {
    /// Runs the verb, writing to `out`.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        match self.verb {
            MathieuVerb::Chart(args) => {
                let (x, y) = (args.x, args.y);
                if !(args.damping.is_finite() && args.damping >= 0.0) {
                    bail!(
                        "--damping {}: allowed [0, inf) (ζ for --form aq, μ/ω0 for --form ship)",
                        args.damping
                    );
                }
                // Each point is one Floquet integration over a period (about 75 µs): refuse a
                // grid that would run for minutes rather than start it.
                let points = x.count.saturating_mul(y.count);
                if points > MAX_CHART_POINTS {
                    bail!(
                        "--x and --y give {} × {} = {points} points: allowed at most {MAX_CHART_POINTS} (each is one Floquet integration); use fewer points or a smaller range",
                        x.count,
                        y.count
                    );
                }
                let bar = crate::progress::bar(y.count, "rows");
                let tell = |row: usize, _: usize| bar.set_position(row as u64);
                let points = match args.form {
                    ChartForm::Aq => chart_aq(
                        (x.start, x.stop),
                        (y.start, y.stop),
                        x.count,
                        y.count,
                        args.damping,
                        Some(&tell),
                    )?,
                    ChartForm::Ship => chart_ratio_p(
                        (x.start, x.stop),
                        (y.start, y.stop),
                        x.count,
                        y.count,
                        args.damping,
                        Some(&tell),
                    )?,
                };
                bar.finish_and_clear();
                writeln!(out, "x,y,spectral_radius,stable")?;
                for p in points {
                    writeln!(
                        out,
                        "{},{},{},{}",
                        p.x,
                        p.y,
                        p.spectral_radius,
                        u8::from(p.spectral_radius <= 1.0 + 1e-9)
                    )?;
                }
            }
            MathieuVerb::Characteristic(args) => {
                let a_n = mathieu_characteristic(MathieuFamily::Even, args.order, args.q)?;
                let b_n = (args.order >= 1)
                    .then(|| mathieu_characteristic(MathieuFamily::Odd, args.order, args.q))
                    .transpose()?;
                serde_json::to_writer_pretty(
                    &mut *out,
                    &Characteristic {
                        order: args.order,
                        q: args.q,
                        a_n,
                        b_n,
                    },
                )?;
                writeln!(out)?;
            }
        }
        Ok(())
    }
}
