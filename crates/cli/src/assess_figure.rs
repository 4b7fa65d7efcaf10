//! The roll-angle figure of `pararoll assess`: the Monte Carlo histogram of roll beside the
//! fitted type-2 PDF (p2 eq 26) and the Gaussian of the same variance.

use std::path::Path;

use pararoll_assess::RollHistogram;
use pararoll_plot::{LineChart, Series};
use pararoll_risk::FittedPdf;

/// Writes `<stem>.svg` and `<stem>.png`: histogram, fitted PDF and Gaussian, all in 1/deg,
/// over ±4 standard deviations of the sampled roll (`variance_rad2`, rad²).
pub fn render_roll_pdf(
    stem: &Path,
    title: &str,
    histogram: &RollHistogram,
    variance_rad2: f64,
    fitted: Option<&FittedPdf>,
) -> anyhow::Result<()> {
    let sd_deg = variance_rad2.max(0.0).sqrt().to_degrees();
    let half = (4.0 * sd_deg).max(0.5);
    let per_rad_to_per_deg = std::f64::consts::PI / 180.0;
    let grid: Vec<f64> = (0..=200)
        .map(|i| -half + 2.0 * half * f64::from(i) / 200.0)
        .collect();
    let gaussian: Vec<(f64, f64)> = grid
        .iter()
        .map(|&x| (x, pararoll_numeric::normal_density(x, sd_deg.max(1e-12))))
        .collect();
    let mut series = vec![
        Series {
            name: "Monte Carlo histogram".into(),
            points: histogram.density_per_deg(half, 60),
            markers: true,
        },
        Series::line("Gaussian, same variance", gaussian),
    ];
    if let Some(pdf) = fitted {
        series.push(Series::line(
            "type-2 PDF fitted to the moments (p2 eq 26)",
            grid.iter()
                .map(|&x| (x, pdf.density(x.to_radians()) * per_rad_to_per_deg))
                .collect(),
        ));
    }
    LineChart {
        title: title.into(),
        x_label: "roll angle (deg)".into(),
        y_label: "probability density (1/deg)".into(),
        series,
    }
    .render(stem)?;
    Ok(())
}
