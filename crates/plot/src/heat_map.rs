//! Heat maps: values on a rectangular grid of cells with a colour bar, rendered to SVG and PNG
//! with the embedded fonts, written atomically.

use std::ops::Range;
use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontTransform;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::PlotError;
use crate::axis::{LABELS, LinearAxis, linear_ticks, log_tick_label};
use crate::chart::{frame, register_fonts};
use crate::colour_scale::BLANK;
pub use crate::colour_scale::ColourScale;
use crate::output_path::unique_sibling;
use crate::write_file_atomically;

/// The hatching over a cell without a value.
const HATCH: RGBColor = RGBColor(110, 110, 110);

/// The size of a figure of one map, px.
const SINGLE: (u32, u32) = (900, 600);

/// The size of one panel of several, px.
const PANEL: (u32, u32) = (620, 500);

/// The width of the colour bar's column on the right, px.
const BAR_WIDTH: u32 = 160;

/// The largest figure drawn, px on a side.
const MAX_SIDE: u32 = 16_384;

/// A heat map of values on a rectangular grid of cells.
///
/// The cells' edges lie midway between their centres, the outer ones half a spacing beyond
/// the outer centres (a single centre c gets a cell c ± |c|/10, or ± 0.5 about 0). The colour
/// bar on the right has labelled ticks; cells without a value are grey and hatched, and the
/// bar's legend says so.
///
/// ```
/// use pararoll_plot::{ColourScale, HeatMap};
/// let map = HeatMap {
///     title: "averaging error, K = 3".into(),
///     x_label: "T01 [s]".into(),
///     y_label: "H1/3 [m]".into(),
///     x: vec![6.0, 8.0, 12.0],
///     y: vec![2.0, 4.0],
///     values: vec![vec![Some(0.02), Some(-0.1), None], vec![Some(0.15), Some(0.4), Some(0.0)]],
///     colour_label: "relative error against the Monte Carlo".into(),
///     scale: ColourScale::Diverging { centre: 0.0, half_range: 0.3 },
///     annotate: true,
/// };
/// let stem = std::env::temp_dir().join(format!("pararoll-heat-map-doc-{}", std::process::id()));
/// map.render(&stem)?;
/// for ext in ["svg", "png"] {
///     let file = stem.with_extension(ext);
///     assert!(file.is_file());
///     std::fs::remove_file(file).unwrap();
/// }
/// # Ok::<(), pararoll_plot::PlotError>(())
/// ```
#[derive(Debug, Clone)]
pub struct HeatMap {
    /// Title above the map.
    pub title: String,
    /// x-axis label with unit, e.g. `T01 [s]`.
    pub x_label: String,
    /// y-axis label with unit, e.g. `H1/3 [m]`.
    pub y_label: String,
    /// The cells' centres along x: finite and strictly increasing (spacing may be uneven).
    pub x: Vec<f64>,
    /// The cells' centres along y: finite and strictly increasing.
    pub y: Vec<f64>,
    /// `values[row][col]`, row the y index and col the x index: `y.len()` rows of `x.len()`
    /// values; `None` is a blank cell.
    pub values: Vec<Vec<Option<f64>>>,
    /// What the colours measure, written along the colour bar.
    pub colour_label: String,
    /// How values map to colours.
    pub scale: ColourScale,
    /// Write each cell's value in it, to three significant digits (left out of a cell too
    /// small to hold it).
    pub annotate: bool,
}

/// Several heat maps side by side, in rows of `columns`, with one colour bar for all: they
/// must share their [`ColourScale`] and colour label.
#[derive(Debug, Clone)]
pub struct HeatMapPanels {
    /// The maps, row by row.
    pub maps: Vec<HeatMap>,
    /// Maps per row (at least 1; more than there are maps is as many).
    pub columns: usize,
}

/// One cell of a map: its x and y extents and its value.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Cell {
    x: (f64, f64),
    y: (f64, f64),
    value: Option<f64>,
}

/// The edges of the cells about `centres` (non-empty): midway between neighbours, the outer
/// ones half a spacing beyond the outer centres.
fn edges(centres: &[f64]) -> Vec<f64> {
    let n = centres.len();
    if n == 1 {
        let c = centres[0];
        let half = 0.1 * c.abs();
        let half = if half.is_normal() { half } else { 0.5 };
        return vec![c - half, c + half];
    }
    let mut edges = Vec::with_capacity(n + 1);
    edges.push(centres[0] - 0.5 * (centres[1] - centres[0]));
    edges.extend(centres.windows(2).map(|w| w[0] + 0.5 * (w[1] - w[0])));
    edges.push(centres[n - 1] + 0.5 * (centres[n - 1] - centres[n - 2]));
    edges
}

/// A cell's value as written in it: three significant digits by the axes' label rule.
pub(crate) fn value_label(value: f64) -> String {
    if value == 0.0 {
        "0".to_owned()
    } else if value < 0.0 {
        format!("-{}", log_tick_label(-value))
    } else {
        log_tick_label(value)
    }
}

/// `stem` with `ext` appended (ids contain dots, so an extension is not replaced).
fn with_ext(stem: &Path, ext: &str) -> PathBuf {
    let mut name = stem.as_os_str().to_owned();
    name.push(ext);
    PathBuf::from(name)
}

/// The polygon colour of `rgb`.
fn colour(rgb: [u8; 3]) -> RGBColor {
    RGBColor(rgb[0], rgb[1], rgb[2])
}

/// Hatching lines across the box `x` × `y`, in its coordinates.
fn hatch_lines(x: (f64, f64), y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let at = |u: f64, v: f64| (x.0 + u * (x.1 - x.0), y.0 + v * (y.1 - y.0));
    // The lines v = u - c across the unit square.
    [-2.0 / 3.0, -1.0 / 3.0, 0.0, 1.0 / 3.0, 2.0 / 3.0]
        .iter()
        .map(|&c: &f64| {
            let (u0, u1) = (c.max(0.0), (1.0 + c).min(1.0));
            vec![at(u0, u0 - c), at(u1, u1 - c)]
        })
        .collect()
}

impl HeatMap {
    /// Writes `<stem>.svg` and `<stem>.png` (900×600 px), each whole or not at all: both are
    /// drawn in full before either is written, each through a fresh temporary file renamed
    /// into place ([`write_file_atomically`]).
    ///
    /// # Errors
    /// [`PlotError::InvalidHeatMap`] naming the field when the map cannot be drawn (see
    /// [`HeatMap`]'s fields, and a scale without a finite range); [`PlotError::Draw`] when
    /// drawing fails; [`PlotError::Io`] or [`PlotError::OutputRefused`] when a file cannot
    /// be written.
    pub fn render(&self, stem: &Path) -> Result<(), PlotError> {
        render_maps(&[self], 1, stem)
    }

    fn invalid(&self, field: impl Into<String>, reason: impl Into<String>) -> PlotError {
        PlotError::InvalidHeatMap {
            title: self.title.clone(),
            field: field.into(),
            reason: reason.into(),
        }
    }

    /// Refuses an axis that is empty, not finite, not strictly increasing, or whose cells'
    /// edges overflow.
    fn check_axis(&self, name: &str, centres: &[f64]) -> Result<(), PlotError> {
        if centres.is_empty() {
            return Err(self.invalid(name, "is empty; give at least one cell centre"));
        }
        for (i, c) in centres.iter().enumerate() {
            if !c.is_finite() {
                return Err(self.invalid(format!("{name}[{i}]"), format!("is {c}")));
            }
            if i > 0 && !(*c > centres[i - 1]) {
                let reason = format!(
                    "is {c}, not greater than {name}[{}] = {}; the centres must strictly increase",
                    i - 1,
                    centres[i - 1]
                );
                return Err(self.invalid(format!("{name}[{i}]"), reason));
            }
        }
        let e = edges(centres);
        let span = e[e.len() - 1] - e[0];
        if !(e.iter().all(|v| v.is_finite()) && span.is_finite() && span > 0.0) {
            return Err(self.invalid(name, "has cell edges beyond the floating point range"));
        }
        Ok(())
    }

    /// Refuses a map that cannot be drawn, naming the field.
    fn validate(&self) -> Result<(), PlotError> {
        self.check_axis("x", &self.x)?;
        self.check_axis("y", &self.y)?;
        if self.values.len() != self.y.len() {
            let reason = format!(
                "has {} rows; y has {} centres, one per row",
                self.values.len(),
                self.y.len()
            );
            return Err(self.invalid("values", reason));
        }
        for (r, row) in self.values.iter().enumerate() {
            if row.len() != self.x.len() {
                let reason = format!(
                    "has {} cells; x has {} centres, one per column",
                    row.len(),
                    self.x.len()
                );
                return Err(self.invalid(format!("values[{r}]"), reason));
            }
            for (c, value) in row.iter().enumerate() {
                if let Some(v) = value
                    && !v.is_finite()
                {
                    let reason = format!("is Some({v}); a cell without a value is None");
                    return Err(self.invalid(format!("values[{r}][{c}]"), reason));
                }
            }
        }
        match self.scale.fault() {
            Some(reason) => Err(self.invalid("scale", reason)),
            None => Ok(()),
        }
    }

    /// The cells, row by row (of a validated map).
    fn cells(&self) -> Vec<Cell> {
        let (xe, ye) = (edges(&self.x), edges(&self.y));
        let mut cells = Vec::with_capacity(self.x.len() * self.y.len());
        for (r, row) in self.values.iter().enumerate() {
            for (c, value) in row.iter().enumerate() {
                cells.push(Cell {
                    x: (xe[c], xe[c + 1]),
                    y: (ye[r], ye[r + 1]),
                    value: *value,
                });
            }
        }
        cells
    }

    /// The fill of a cell with `value`.
    fn fill(&self, value: Option<f64>) -> [u8; 3] {
        value.map_or(BLANK, |v| self.scale.colour(v))
    }
}

impl HeatMapPanels {
    /// Writes `<stem>.svg` and `<stem>.png`: the maps in rows of `columns` panels (620×500 px
    /// each) and one colour bar on the right; one map alone is drawn as
    /// [`HeatMap::render`] draws it. Both files are drawn in full before either is written.
    ///
    /// # Errors
    /// As [`HeatMap::render`] for each map, and [`PlotError::InvalidHeatMap`] for no maps
    /// (`maps`), `columns` 0 or a figure too large to draw, and a map whose scale or colour
    /// label differs from the first map's (`maps[i].scale`, `maps[i].colour_label`).
    pub fn render(&self, stem: &Path) -> Result<(), PlotError> {
        let maps: Vec<&HeatMap> = self.maps.iter().collect();
        render_maps(&maps, self.columns, stem)
    }
}

/// An error about the panels as a whole.
fn invalid_panels(field: &str, reason: String) -> PlotError {
    PlotError::InvalidHeatMap {
        title: "panels".to_owned(),
        field: field.to_owned(),
        reason,
    }
}

/// Validates the maps and their layout; the figure's size, px.
fn check_maps(maps: &[&HeatMap], columns: usize) -> Result<(u32, u32), PlotError> {
    let Some(first) = maps.first() else {
        return Err(invalid_panels(
            "maps",
            "is empty; give at least one map".into(),
        ));
    };
    if columns == 0 {
        return Err(invalid_panels("columns", "is 0; give at least 1".into()));
    }
    for (i, map) in maps.iter().enumerate() {
        map.validate()?;
        if map.scale != first.scale {
            let reason = "differs from maps[0].scale; the panels share one colour bar";
            return Err(map.invalid(format!("maps[{i}].scale"), reason));
        }
        if map.colour_label != first.colour_label {
            let reason = "differs from maps[0].colour_label; the panels share one colour bar";
            return Err(map.invalid(format!("maps[{i}].colour_label"), reason));
        }
    }
    if maps.len() == 1 {
        return Ok(SINGLE);
    }
    let columns = columns.min(maps.len());
    let rows = maps.len().div_ceil(columns);
    let side = |count: usize, each: u32, extra: u32| {
        u32::try_from(count)
            .ok()
            .and_then(|n| n.checked_mul(each))
            .and_then(|px| px.checked_add(extra))
            .filter(|px| *px <= MAX_SIDE)
    };
    match (side(columns, PANEL.0, BAR_WIDTH), side(rows, PANEL.1, 0)) {
        (Some(width), Some(height)) => Ok((width, height)),
        _ => Err(invalid_panels(
            "columns",
            format!("makes a figure of more than {MAX_SIDE} px on a side; use fewer panels"),
        )),
    }
}

/// Validates, draws both files in full, then writes each atomically.
fn render_maps(maps: &[&HeatMap], columns: usize, stem: &Path) -> Result<(), PlotError> {
    let size = check_maps(maps, columns)?;
    let columns = columns.min(maps.len());
    register_fonts();
    let (svg, png) = (with_ext(stem, ".svg"), with_ext(stem, ".png"));
    let failed = |path: &Path| {
        let path = path.to_path_buf();
        move |message: String| PlotError::Draw { path, message }
    };
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        draw_figure(maps, columns, &root).map_err(failed(&svg))?;
        root.present().map_err(|e| failed(&svg)(e.to_string()))?;
    }
    let bytes = png_bytes(maps, columns, size).map_err(failed(&png))?;
    write_file_atomically(&svg, text.as_bytes(), &[])?;
    write_file_atomically(&png, &bytes, &[])
}

/// The figure as PNG bytes: drawn into a fresh temporary directory (the encoder names the
/// format by the file's extension), read back, and the directory removed.
fn png_bytes(maps: &[&HeatMap], columns: usize, size: (u32, u32)) -> Result<Vec<u8>, String> {
    let dir = unique_sibling(&std::env::temp_dir(), "pararoll-heat-map", "png", |p| {
        std::fs::create_dir(p)
    })
    .map_err(|e| e.to_string())?;
    let file = dir.join("map.png");
    let drawn = {
        let root = BitMapBackend::new(&file, size).into_drawing_area();
        draw_figure(maps, columns, &root).and_then(|()| root.present().map_err(|e| e.to_string()))
    };
    let bytes = drawn.and_then(|()| std::fs::read(&file).map_err(|e| e.to_string()));
    let _ = std::fs::remove_dir_all(&dir);
    bytes
}

/// The maps in rows of `columns` and the colour bar on the right.
fn draw_figure<DB: DrawingBackend>(
    maps: &[&HeatMap],
    columns: usize,
    root: &DrawingArea<DB, Shift>,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{e:?}");
    root.fill(&WHITE).map_err(err)?;
    let (width, _) = root.dim_in_pixel();
    let (panels, bar_area) = root.split_horizontally(width - BAR_WIDTH);
    let rows = maps.len().div_ceil(columns);
    let caption_px = if maps.len() == 1 { 22 } else { 18 };
    let mut plot_y: Option<Range<i32>> = None;
    for (map, area) in maps.iter().zip(panels.split_evenly((rows, columns))) {
        let y = draw_map(map, &area, caption_px)?;
        plot_y = Some(match plot_y {
            None => y,
            Some(p) => p.start.min(y.start)..p.end.max(y.end),
        });
    }
    let plot_y = plot_y.ok_or("no map to draw")?;
    ColourBar::of(maps).draw(&bar_area, plot_y)
}

/// One map in `area`; the pixel rows its cells cover.
fn draw_map<DB: DrawingBackend>(
    map: &HeatMap,
    area: &DrawingArea<DB, Shift>,
    caption_px: u32,
) -> Result<Range<i32>, String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{e:?}");
    let (xe, ye) = (edges(&map.x), edges(&map.y));
    let x_range = xe[0]..xe[xe.len() - 1];
    let y_range = ye[0]..ye[ye.len() - 1];
    let outline = [(x_range.start, y_range.start), (x_range.end, y_range.end)];
    let mut chart = frame(area, &map.title, caption_px)
        .build_cartesian_2d(LinearAxis::new(x_range), LinearAxis::new(y_range))
        .map_err(err)?;
    let cells = map.cells();
    chart
        .draw_series(cells.iter().map(|c| {
            let fill = colour(map.fill(c.value)).filled();
            Rectangle::new([(c.x.0, c.y.0), (c.x.1, c.y.1)], fill)
        }))
        .map_err(err)?;
    chart
        .draw_series(
            cells
                .iter()
                .filter(|c| c.value.is_none())
                .flat_map(|c| hatch_lines(c.x, c.y))
                .map(|line| PathElement::new(line, HATCH.stroke_width(1))),
        )
        .map_err(err)?;
    chart
        .draw_series([Rectangle::new(outline, BLACK.stroke_width(1))])
        .map_err(err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(&map.x_label)
        .y_desc(&map.y_label)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .x_labels(LABELS)
        .y_labels(LABELS)
        .draw()
        .map_err(err)?;
    if map.annotate {
        let labels: Vec<_> = cells
            .iter()
            .filter_map(|c| annotation(&chart, map.scale, c))
            .collect();
        chart.draw_series(labels).map_err(err)?;
    }
    Ok(chart.plotting_area().get_pixel_range().1)
}

/// The label written in cell `c`: its value, in black or white against its fill, as large
/// as fits up to 14 px; `None` for a blank cell or one too small for a 7 px label.
fn annotation<DB: DrawingBackend>(
    chart: &ChartContext<'_, DB, Cartesian2d<LinearAxis, LinearAxis>>,
    scale: ColourScale,
    c: &Cell,
) -> Option<Text<'static, (f64, f64), String>> {
    let value = c.value?;
    let label = value_label(value);
    let (x0, y0) = chart.backend_coord(&(c.x.0, c.y.0));
    let (x1, y1) = chart.backend_coord(&(c.x.1, c.y.1));
    let (w, h) = (f64::from((x1 - x0).abs()), f64::from((y1 - y0).abs()));
    let px = (0.45 * h)
        .min(w / (0.62 * label.chars().count() as f64 + 0.5))
        .min(14.0);
    if !(px >= 7.0) {
        return None;
    }
    let [r, g, b] = scale.colour(value);
    let luma = 0.2126 * f64::from(r) + 0.7152 * f64::from(g) + 0.0722 * f64::from(b);
    let ink = if luma < 140.0 { WHITE } else { BLACK };
    let style = ("sans-serif", px)
        .into_font()
        .color(&ink)
        .pos(Pos::new(HPos::Center, VPos::Center));
    let centre = (0.5 * (c.x.0 + c.x.1), 0.5 * (c.y.0 + c.y.1));
    Some(Text::new(label, centre, style))
}

/// The colour bar of one or more maps sharing a scale.
#[derive(Debug, Clone, Copy)]
struct ColourBar<'a> {
    scale: ColourScale,
    label: &'a str,
    /// Some value lies below the scale's range (its low end is labelled `≤`).
    below: bool,
    /// Some value lies above the scale's range (its high end is labelled `≥`).
    above: bool,
    /// Some cell has no value (the legend shows the blank cell).
    blanks: bool,
}

/// The colour bar's left and right edges, px in its column.
const BAR_X: (i32, i32) = (12, 36);

impl<'a> ColourBar<'a> {
    fn of(maps: &[&'a HeatMap]) -> Self {
        let scale = maps[0].scale;
        let (lo, hi) = scale.range();
        let mut bar = Self {
            scale,
            label: &maps[0].colour_label,
            below: false,
            above: false,
            blanks: false,
        };
        for value in maps.iter().flat_map(|m| m.values.iter().flatten()) {
            match value {
                None => bar.blanks = true,
                Some(v) => {
                    bar.below |= *v < lo;
                    bar.above |= *v > hi;
                }
            }
        }
        bar
    }

    /// The bar beside the pixel rows `plot_y` (absolute), its ticks, its label and, when a
    /// cell has no value, the blank cell's legend below it.
    fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        plot_y: Range<i32>,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{e:?}");
        let base = area.get_base_pixel();
        let (top, bottom) = (
            plot_y.start - base.1,
            (plot_y.end - base.1).max(plot_y.start - base.1 + 1),
        );
        let (lo, hi) = self.scale.range();
        let height = f64::from(bottom - top);
        for py in top..bottom {
            let value = lo + (hi - lo) * (f64::from(bottom - py) - 0.5) / height;
            let fill = colour(self.scale.colour(value)).filled();
            area.draw(&Rectangle::new([(BAR_X.0, py), (BAR_X.1, py + 1)], fill))
                .map_err(err)?;
        }
        let outline = [(BAR_X.0, top), (BAR_X.1, bottom)];
        area.draw(&Rectangle::new(outline, BLACK.stroke_width(1)))
            .map_err(err)?;
        let style = ("sans-serif", 14)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Left, VPos::Center));
        for (py, text) in self.ticks(top, bottom) {
            area.draw(&PathElement::new(
                vec![(BAR_X.1, py), (BAR_X.1 + 5, py)],
                BLACK,
            ))
            .map_err(err)?;
            area.draw(&Text::new(text, (BAR_X.1 + 8, py), style.clone()))
                .map_err(err)?;
        }
        let (width, _) = area.dim_in_pixel();
        let along = ("sans-serif", 16)
            .into_font()
            .transform(FontTransform::Rotate270)
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Center));
        let at = (width as i32 - 22, (top + bottom) / 2);
        area.draw(&Text::new(self.label, at, along)).map_err(err)?;
        if self.blanks {
            let swatch = [(BAR_X.0, bottom + 14), (BAR_X.0 + 16, bottom + 30)];
            area.draw(&Rectangle::new(swatch, colour(BLANK).filled()))
                .map_err(err)?;
            for line in hatch_lines(
                (swatch[0].0.into(), swatch[1].0.into()),
                (swatch[1].1.into(), swatch[0].1.into()),
            ) {
                let line = line
                    .iter()
                    .map(|&(x, y)| (x.round() as i32, y.round() as i32));
                area.draw(&PathElement::new(line.collect::<Vec<_>>(), HATCH))
                    .map_err(err)?;
            }
            area.draw(&Rectangle::new(swatch, BLACK.stroke_width(1)))
                .map_err(err)?;
            area.draw(&Text::new("no value", (BAR_X.0 + 22, bottom + 22), style))
                .map_err(err)?;
        }
        Ok(())
    }

    /// The labelled ticks (pixel row, text) of a bar over the rows `top..bottom`: round
    /// values between, and both ends, marked `≥`/`≤` when values beyond them were clamped.
    fn ticks(&self, top: i32, bottom: i32) -> Vec<(i32, String)> {
        let (lo, hi) = self.scale.range();
        let axis = LinearAxis::new(lo..hi);
        let at = |v: f64| bottom - ((v - lo) / (hi - lo) * f64::from(bottom - top)).round() as i32;
        let mut ticks: Vec<(i32, String)> = linear_ticks(lo, hi, LABELS)
            .0
            .into_iter()
            .map(|t| (at(t), axis.label(t)))
            .collect();
        // Both ends labelled, as `≥`/`≤` when values beyond them were clamped to them.
        ticks.retain(|(py, _)| *py > top + 14 && *py < bottom - 14);
        let mark = |clamped: bool, sign: &'static str| if clamped { sign } else { "" };
        ticks.push((
            top,
            format!("{}{}", mark(self.above, "≥ "), value_label(hi)),
        ));
        ticks.push((
            bottom,
            format!("{}{}", mark(self.below, "≤ "), value_label(lo)),
        ));
        ticks
    }
}

#[cfg(test)]
#[path = "heat_map_tests.rs"]
mod tests;
