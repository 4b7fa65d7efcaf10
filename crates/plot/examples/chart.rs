//! A line chart written to SVG and PNG with the embedded fonts of pararoll's figures.
//!
//! `cargo run -p pararoll-plot --example chart -- /tmp/sine`

use pararoll_plot::{LineChart, PlotError, Series};

fn main() -> Result<(), PlotError> {
    let stem = std::env::args().nth(1).unwrap_or_else(|| "sine".into());
    let points: Vec<(f64, f64)> = (0..=200)
        .map(|i| {
            let x = f64::from(i) / 20.0;
            (x, x.sin())
        })
        .collect();
    LineChart {
        title: "sin x".into(),
        x_label: "x (rad)".into(),
        y_label: "y".into(),
        series: vec![Series::line("sin", points)],
    }
    .render(std::path::Path::new(&stem))?;
    println!("wrote {stem}.svg and {stem}.png");
    Ok(())
}
