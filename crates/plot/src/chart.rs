//! Line charts rendered to SVG and PNG with embedded DejaVu fonts (no system fonts needed).

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::PlotError;
use crate::axis::{LABELS, LinearAxis, LogAxis};

/// A curve with at most this many finite points is sparse: its points get markers.
const SPARSE_POINTS: usize = 20;

/// The shape of the point markers of a sparse curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Marker {
    Disc,
    Triangle,
    Square,
    Diamond,
}

impl Marker {
    /// The marker's outline in pixels about its point (a filled polygon, so that every shape
    /// is one element type, in the plot and in the legend).
    fn outline(self) -> Vec<(i32, i32)> {
        match self {
            Marker::Disc => vec![
                (-2, -5),
                (2, -5),
                (5, -2),
                (5, 2),
                (2, 5),
                (-2, 5),
                (-5, 2),
                (-5, -2),
            ],
            Marker::Triangle => vec![(0, -6), (5, 4), (-5, 4)],
            Marker::Square => vec![(-4, -4), (4, -4), (4, 4), (-4, 4)],
            Marker::Diamond => vec![(0, -6), (5, 0), (0, 6), (-5, 0)],
        }
    }
}

/// A horizontal piece of a legend sample: x from, x to, px.
type Span = (i32, i32);

/// How one curve is drawn, so that curves that overlap stay distinct: the first of several
/// is wide and drawn first (it shows as a band around, and through the gaps of, a curve on
/// top of it), the later ones are thin and dashed, each with its own dash, and a sparse curve
/// carries markers of its own shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct CurveStyle {
    width: u32,
    /// Dash length and gap, px; `None` is a solid line.
    dash: Option<(u32, u32)>,
    marker: Option<Marker>,
}

impl CurveStyle {
    /// The legend's sample of the curve, as drawn: its two line pieces (x from, x to, px; one
    /// solid line split in two, or two dashes) and the marker's outline in the middle (for a
    /// curve without markers a degenerate outline on its own line: invisible).
    fn legend(&self) -> (Span, Span, Vec<(i32, i32)>) {
        let (first, second) = match self.dash {
            None => ((0, 10), (10, 22)),
            Some(_) => ((0, 8), (13, 22)),
        };
        let outline = self.marker.map_or_else(
            || vec![(11, 0); 3],
            |m| m.outline().into_iter().map(|(a, b)| (a + 11, b)).collect(),
        );
        (first, second, outline)
    }

    /// The style of curve `index` of `count` with `points` finite points.
    fn of(index: usize, count: usize, points: usize) -> Self {
        const DASHES: [(u32, u32); 3] = [(12, 6), (4, 4), (18, 5)];
        const MARKERS: [Marker; 4] = [
            Marker::Disc,
            Marker::Triangle,
            Marker::Square,
            Marker::Diamond,
        ];
        Self {
            width: if index == 0 && count > 1 { 5 } else { 2 },
            dash: (index >= 1).then(|| DASHES[(index - 1) % DASHES.len()]),
            marker: (points <= SPARSE_POINTS).then(|| MARKERS[index % MARKERS.len()]),
        }
    }
}

/// One curve of a chart.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// (x, y) points in plotting order.
    pub points: Vec<(f64, f64)>,
    /// Draw point markers only, no line (a curve that is not so marked gets a line, and
    /// point markers too when it has at most 20 points).
    pub markers: bool,
}

impl Series {
    /// A solid line.
    pub fn line(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self {
            name: name.into(),
            points,
            markers: false,
        }
    }
}

/// A chart of several series on linear axes.
#[derive(Debug, Clone)]
pub struct LineChart {
    /// Title above the plot.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
}

/// The chart frame every panel shares: caption, margin and label areas.
pub(crate) fn frame<'a, 'b, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    caption: &str,
    caption_px: u32,
) -> ChartBuilder<'a, 'b, DB> {
    let mut builder = ChartBuilder::on(root);
    builder
        .caption(caption, ("sans-serif", caption_px))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70);
    builder
}

/// How a chart is laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Layout {
    /// One panel.
    Single,
    /// A density twice: linear axes, then a log y axis.
    PdfPanels,
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// Registers the embedded DejaVu fonts as plotters' `sans-serif` (once per process).
pub(crate) fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // Errors here would mean the embedded font is corrupt; the charts then fail loudly.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
        let _ = plotters::style::register_font("sans-serif", FontStyle::Bold, dejavu::sans::bold());
    });
}

impl LineChart {
    /// Writes `<stem>.svg` and `<stem>.png` (900×600 px). Points with a non-finite
    /// coordinate are left out.
    ///
    /// # Errors
    /// [`PlotError::NothingToDraw`] when no series has a finite point; [`PlotError::Draw`]
    /// when a file cannot be drawn or written.
    pub fn render(&self, stem: &Path) -> Result<(), PlotError> {
        self.render_layout(stem, Layout::Single)
    }

    /// A probability density in p2's two panels (its Figs 3, 6, 13–16): the peak on a linear
    /// axis (left) and the tails on a logarithmic one (right), where the risk is decided.
    /// Writes `<stem>.svg` and `<stem>.png` (1400×600 px); non-positive densities are left out
    /// of the log panel.
    ///
    /// # Errors
    /// As [`LineChart::render`].
    pub fn render_pdf_panels(&self, stem: &Path) -> Result<(), PlotError> {
        self.render_layout(stem, Layout::PdfPanels)
    }

    fn render_layout(&self, stem: &Path, layout: Layout) -> Result<(), PlotError> {
        let any_finite = self
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .any(|(x, y)| x.is_finite() && y.is_finite());
        if !any_finite {
            return Err(PlotError::NothingToDraw {
                title: self.title.clone(),
            });
        }
        register_fonts();
        // Ids contain dots (p1-fig1.7a), so append the extension rather than replace one.
        let with_ext = |ext: &str| {
            let mut name = stem.as_os_str().to_owned();
            name.push(ext);
            std::path::PathBuf::from(name)
        };
        let (svg, png) = (with_ext(".svg"), with_ext(".png"));
        let size = match layout {
            Layout::Single => (900, 600),
            Layout::PdfPanels => (1400, 600),
        };
        let failed = |path: &Path| {
            let path = path.to_path_buf();
            move |message: String| PlotError::Draw { path, message }
        };
        {
            let root = SVGBackend::new(&svg, size).into_drawing_area();
            self.draw_layout(&root, layout).map_err(failed(&svg))?;
            root.present().map_err(|e| failed(&svg)(e.to_string()))?;
        }
        {
            let root = BitMapBackend::new(&png, size).into_drawing_area();
            self.draw_layout(&root, layout).map_err(failed(&png))?;
            root.present().map_err(|e| failed(&png)(e.to_string()))?;
        }
        Ok(())
    }

    fn draw_layout<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        layout: Layout,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        match layout {
            Layout::Single => self.draw(root, 22),
            Layout::PdfPanels => {
                let (left, right) = root.split_horizontally(700);
                self.draw(&left, 15)?;
                self.draw_log_y(&right, 15)
            }
        }
    }

    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let finite = self
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(x, y) in finite {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if x0 >= x1 {
            (x0, x1) = (x0 - 1.0, x0 + 1.0);
        }
        if y0 >= y1 {
            (y0, y1) = (y0 - 1.0, y0 + 1.0);
        }
        let pad = 0.05 * (y1 - y0);
        let y_low = if y0 >= 0.0 { 0.0 } else { y0 - pad };
        ((x0, x1), (y_low, y1 + pad))
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        caption_px: u32,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{e:?}");
        root.fill(&WHITE).map_err(err)?;
        let ((x0, x1), (y0, y1)) = self.ranges();
        let chart = frame(root, &self.title, caption_px)
            .build_cartesian_2d(LinearAxis::new(x0..x1), LinearAxis::new(y0..y1))
            .map_err(err)?;
        self.finish(chart, &|_| true)
    }

    /// The same chart with a logarithmic y axis over the positive values.
    fn draw_log_y<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        caption_px: u32,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{e:?}");
        root.fill(&WHITE).map_err(err)?;
        let ((x0, x1), _) = self.ranges();
        let positive = self
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|(x, y)| x.is_finite() && y.is_finite() && *y > 0.0)
            .map(|p| p.1);
        let (lo, hi) = positive.fold((f64::MAX, f64::MIN), |(a, b), y| (a.min(y), b.max(y)));
        let (lo, hi) = if lo < hi { (lo, 2.0 * hi) } else { (1e-6, 1.0) };
        let chart = frame(root, "the tails, log scale", caption_px)
            .build_cartesian_2d(LinearAxis::new(x0..x1), LogAxis::new(lo..hi))
            .map_err(err)?;
        self.finish(chart, &|y| y > 0.0)
    }

    fn finish<'a, DB: DrawingBackend + 'a, Y: Ranged<ValueType = f64> + ValueFormatter<f64>>(
        &self,
        mut chart: ChartContext<'a, DB, Cartesian2d<LinearAxis, Y>>,
        keep: &dyn Fn(f64) -> bool,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{e:?}");
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .x_labels(LABELS)
            .y_labels(LABELS);
        mesh.draw().map_err(err)?;
        let count = self.series.len();
        for (i, s) in self.series.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let points: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite() && keep(*y))
                .collect();
            if s.markers {
                chart
                    .draw_series(points.iter().map(|p| Circle::new(*p, 2, color.filled())))
                    .map_err(err)?
                    .label(s.name.clone())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 3, color.filled()));
                continue;
            }
            let style = CurveStyle::of(i, count, points.len());
            let line = color.stroke_width(style.width);
            let drawn = match style.dash {
                None => chart
                    .draw_series(LineSeries::new(points.iter().copied(), line))
                    .map_err(err)?,
                Some((dash, gap)) => chart
                    .draw_series(DashedLineSeries::new(
                        points.iter().copied(),
                        dash,
                        gap,
                        line,
                    ))
                    .map_err(err)?,
            };
            let (first, second, outline) = style.legend();
            drawn.label(s.name.clone()).legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(first.0, 0), (first.1, 0)], line)
                    + PathElement::new(vec![(second.0, 0), (second.1, 0)], line)
                    + Polygon::new(outline.clone(), color.filled())
            });
            if let Some(m) = style.marker {
                let outline = m.outline();
                chart
                    .draw_series(points.iter().map(|p| {
                        EmptyElement::at(*p) + Polygon::new(outline.clone(), color.filled())
                    }))
                    .map_err(err)?;
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(err)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output_path::tests::scratch;
    use proptest::prelude::*;

    fn chart(points: Vec<(f64, f64)>) -> LineChart {
        LineChart {
            title: "test".into(),
            x_label: "x (m)".into(),
            y_label: "y (m)".into(),
            series: vec![Series::line("a", points)],
        }
    }

    #[test]
    fn a_chart_is_written_as_svg_and_png() {
        let dir = scratch("render");
        let c = chart(
            (0..50)
                .map(|i| (f64::from(i), f64::from(i).sin()))
                .collect(),
        );
        c.render(&dir.join("p1-fig1.7a")).unwrap();
        let svg = std::fs::read_to_string(dir.join("p1-fig1.7a.svg")).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("test") && svg.contains("x (m)"));
        let png = std::fs::read(dir.join("p1-fig1.7a.png")).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        c.render_pdf_panels(&dir.join("pdf")).unwrap();
        let svg = std::fs::read_to_string(dir.join("pdf.svg")).unwrap();
        assert!(svg.contains("the tails, log scale"));
        let _ = std::fs::remove_dir_all(dir);
    }

    #[test]
    fn nothing_finite_to_draw_is_an_error_not_an_empty_file() {
        let dir = scratch("empty");
        for points in [vec![], vec![(f64::NAN, 1.0), (0.0, f64::INFINITY)]] {
            let e = chart(points).render(&dir.join("empty")).unwrap_err();
            assert!(matches!(e, PlotError::NothingToDraw { .. }), "{e}");
        }
        assert!(!dir.join("empty.svg").exists());
        let _ = std::fs::remove_dir_all(dir);
    }

    #[test]
    fn an_unwritable_file_is_a_draw_error_naming_it() {
        let missing = std::env::temp_dir()
            .join(format!("pararoll-plot-missing-{}", std::process::id()))
            .join("no")
            .join("chart");
        let e = chart(vec![(0.0, 1.0), (1.0, 2.0)])
            .render(&missing)
            .unwrap_err();
        match e {
            PlotError::Draw { path, .. } => assert!(path.ends_with("chart.svg")),
            other => panic!("expected a draw error, got {other}"),
        }
    }

    #[test]
    fn overlapping_curves_are_drawn_apart_and_sparse_ones_get_markers() {
        // One curve: a plain line, markers only when sparse.
        let single = CurveStyle::of(0, 1, 500);
        assert_eq!((single.width, single.dash, single.marker), (2, None, None));
        // The first of several is the wide, solid under-curve; the later ones are thin and
        // dashed, each differently from the one before.
        let styles: Vec<CurveStyle> = (0..5).map(|i| CurveStyle::of(i, 5, 500)).collect();
        assert!(styles[0].width > styles[1].width && styles[0].dash.is_none());
        for w in styles[1..].windows(2) {
            assert!(w[0].dash.is_some() && w[0].dash != w[1].dash);
        }
        // Sparse curves get markers, each series its own shape.
        let sparse: Vec<Option<Marker>> = (0..4).map(|i| CurveStyle::of(i, 4, 9).marker).collect();
        assert!(sparse.iter().all(Option::is_some));
        for i in 0..4 {
            for j in i + 1..4 {
                assert_ne!(sparse[i], sparse[j]);
            }
        }
        assert_eq!(CurveStyle::of(0, 2, SPARSE_POINTS + 1).marker, None);
    }

    #[test]
    fn a_chart_of_several_sparse_and_dense_curves_renders_with_log_labels() {
        let dir = scratch("styles");
        let c = LineChart {
            title: "styles".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: (0..4)
                .map(|k| {
                    let n = if k % 2 == 0 { 8 } else { 200 };
                    Series::line(
                        format!("s{k}"),
                        (0..n)
                            .map(|i| {
                                let x = f64::from(i) / f64::from(n);
                                (x, 1e-5 * (12.0 * x).exp() * (1.0 + 0.1 * f64::from(k)))
                            })
                            .collect(),
                    )
                })
                .collect(),
        };
        c.render_pdf_panels(&dir.join("styles")).unwrap();
        let svg = std::fs::read_to_string(dir.join("styles.svg")).unwrap();
        let labels: Vec<&str> = svg
            .split("</text>")
            .filter_map(|t| t.rsplit('>').next())
            .map(str::trim)
            .collect();
        assert!(labels.contains(&"1e-4"), "no 1e-4 tick: {labels:?}");
        assert!(!svg.contains("9.99999"), "an unreadable tick label");
        // Every tick label, of both panels and all four axes, is a short clean number.
        let ticks: Vec<&str> = labels
            .iter()
            .copied()
            .filter(|l| l.parse::<f64>().is_ok())
            .collect();
        assert!(ticks.len() > 10, "{labels:?}");
        for tick in ticks {
            assert!(tick.len() <= 8, "a long tick label {tick}");
            assert!(!tick.contains("99999") && !tick.contains("00000"), "{tick}");
        }
        for label in ["0", "0.5", "1e-5", "0.001", "0.01", "0.1", "1"] {
            assert!(labels.contains(&label), "no {label} tick: {labels:?}");
        }
        assert!(svg.contains("stroke-width=\"5\""), "no wide under-curve");
        let _ = std::fs::remove_dir_all(dir);
    }

    proptest! {
        #[test]
        fn the_axes_hold_every_finite_point(
            points in proptest::collection::vec((-1e6f64..1e6, -1e6f64..1e6), 1..40),
        ) {
            let ((x0, x1), (y0, y1)) = chart(points.clone()).ranges();
            prop_assert!(x0 < x1 && y0 < y1);
            for (x, y) in points {
                prop_assert!(x0 <= x && x <= x1 && y0 <= y && y <= y1);
            }
        }
    }
}
