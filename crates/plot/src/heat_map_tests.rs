//! Tests of the heat map: rendering, refusals by field, cell edges, labels, colours.

use super::*;
use crate::colour_scale::{BLUE_WHITE_RED, VIRIDIS};
use crate::output_path::tests::scratch;
use proptest::prelude::*;

/// A 3 (y) × 4 (x) map on an uneven x grid with one blank cell.
fn map() -> HeatMap {
    HeatMap {
        title: "averaging error, K = 3".into(),
        x_label: "T01 [s]".into(),
        y_label: "H1/3 [m]".into(),
        x: vec![6.0, 8.0, 9.0, 12.0],
        y: vec![2.0, 4.0, 6.0],
        values: vec![
            vec![Some(0.12345), Some(-0.0456), Some(0.0), Some(0.25)],
            vec![Some(-0.2), None, Some(0.071), Some(0.31)],
            vec![Some(0.011), Some(-0.1), Some(-0.4), Some(0.19)],
        ],
        colour_label: "relative error against the Monte Carlo".into(),
        scale: ColourScale::Diverging {
            centre: 0.0,
            half_range: 0.3,
        },
        annotate: true,
    }
}

/// The texts of an SVG's `<text>` elements.
fn texts(svg: &str) -> Vec<&str> {
    svg.split("</text>")
        .filter_map(|t| t.rsplit('>').next())
        .map(str::trim)
        .collect()
}

fn hex([r, g, b]: [u8; 3]) -> String {
    format!("#{r:02X}{g:02X}{b:02X}")
}

fn luma([r, g, b]: [u8; 3]) -> f64 {
    0.2126 * f64::from(r) + 0.7152 * f64::from(g) + 0.0722 * f64::from(b)
}

#[test]
fn a_3_by_4_map_with_a_blank_cell_renders_both_files() {
    let dir = scratch("heat-map");
    let m = map();
    m.render(&dir.join("p2-fig9.k3")).unwrap();
    let svg = std::fs::read_to_string(dir.join("p2-fig9.k3.svg")).unwrap();
    let png = std::fs::read(dir.join("p2-fig9.k3.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert!(svg.starts_with("<svg"));
    let labels = texts(&svg);
    for label in [
        "0.123",
        "-0.0456",
        "0",
        "0.25",
        "-0.2",
        "0.071",
        "0.31",
        "0.011",
        "-0.4",
        "0.19",
        "relative error against the Monte Carlo",
        "averaging error, K = 3",
        "T01 [s]",
        "H1/3 [m]",
        "no value",
        "≤ -0.3",
        "≥ 0.3",
    ] {
        assert!(labels.contains(&label), "no {label}: {labels:?}");
    }
    // Every cell's colour is in the picture, the blank one too.
    for row in &m.values {
        for v in row {
            assert!(svg.contains(&hex(m.fill(*v))), "{v:?}");
        }
    }
    // Nothing but the two files: no temporary left beside them.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_shapes_and_axes_are_refused_by_field_name() {
    let dir = scratch("heat-map-bad");
    type Spoil = fn(&mut HeatMap);
    let cases: [(Spoil, &str); 11] = [
        (|m| m.x.clear(), "x"),
        (|m| m.y = vec![], "y"),
        (|m| m.x[1] = f64::NAN, "x[1]"),
        (|m| m.x[3] = 9.0, "x[3]"),
        (|m| m.y[2] = 1.0, "y[2]"),
        (|m| m.x = vec![-1e308, 1e308], "x"),
        (|m| m.values.pop().map(drop).unwrap_or(()), "values"),
        (|m| m.values[1].push(Some(1.0)), "values[1]"),
        (|m| m.values[0][2] = Some(f64::INFINITY), "values[0][2]"),
        (
            |m| {
                m.scale = ColourScale::Linear { min: 1.0, max: 1.0 };
            },
            "scale",
        ),
        (
            |m| {
                m.scale = ColourScale::Diverging {
                    centre: 0.0,
                    half_range: -1.0,
                };
            },
            "scale",
        ),
    ];
    for (spoil, expected) in cases {
        let mut m = map();
        spoil(&mut m);
        match m.render(&dir.join("bad")).unwrap_err() {
            PlotError::InvalidHeatMap { field, title, .. } => {
                assert_eq!(field, expected);
                assert_eq!(title, m.title);
            }
            other => panic!("{expected}: expected InvalidHeatMap, got {other}"),
        }
    }
    let e = map();
    let mut e = e;
    e.y[1] = 2.0;
    let message = e.render(&dir.join("bad")).unwrap_err().to_string();
    assert!(
        message.contains("y[1]") && message.contains("strictly increase"),
        "{message}"
    );
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "a refused map wrote a file"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn panels_share_one_colour_bar_and_refuse_a_different_scale() {
    let dir = scratch("heat-map-panels");
    let mut k4 = map();
    k4.title = "averaging error, K = 4".into();
    k4.values[1][1] = Some(0.05);
    let mut k5 = k4.clone();
    k5.title = "averaging error, K = 5".into();
    let panels = HeatMapPanels {
        maps: vec![map(), k4.clone(), k5],
        columns: 2,
    };
    panels.render(&dir.join("panels")).unwrap();
    let svg = std::fs::read_to_string(dir.join("panels.svg")).unwrap();
    assert!(svg.contains("width=\"1400\"") && svg.contains("height=\"1000\""));
    let labels = texts(&svg);
    for title in [
        "averaging error, K = 3",
        "averaging error, K = 4",
        "averaging error, K = 5",
    ] {
        assert!(labels.contains(&title), "{labels:?}");
    }
    let bars = labels
        .iter()
        .filter(|l| **l == "relative error against the Monte Carlo")
        .count();
    assert_eq!(bars, 1, "one shared colour bar");
    assert!(dir.join("panels.png").is_file());

    let mut other = k4.clone();
    other.scale = ColourScale::Linear { min: 0.0, max: 1.0 };
    let field = |p: HeatMapPanels| match p.render(&dir.join("refused")).unwrap_err() {
        PlotError::InvalidHeatMap { field, .. } => field,
        e => panic!("{e}"),
    };
    assert_eq!(
        field(HeatMapPanels {
            maps: vec![map(), other],
            columns: 2
        }),
        "maps[1].scale"
    );
    let mut relabelled = k4.clone();
    relabelled.colour_label = "error".into();
    let p = HeatMapPanels {
        maps: vec![map(), relabelled],
        columns: 1,
    };
    assert_eq!(field(p), "maps[1].colour_label");
    assert_eq!(
        field(HeatMapPanels {
            maps: vec![],
            columns: 1
        }),
        "maps"
    );
    assert_eq!(
        field(HeatMapPanels {
            maps: vec![map()],
            columns: 0
        }),
        "columns"
    );
    assert!(!dir.join("refused.svg").exists());
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn an_unwritable_stem_is_an_error_and_writes_nothing() {
    let missing = std::env::temp_dir()
        .join(format!("pararoll-plot-heat-missing-{}", std::process::id()))
        .join("no")
        .join("map");
    let e = map().render(&missing).unwrap_err();
    assert!(matches!(e, PlotError::Io { .. }), "{e}");
    assert!(!missing.parent().unwrap().exists());
}

#[test]
fn the_colour_bar_labels_both_ends_and_marks_only_clamped_ones() {
    let m = map();
    let bar = ColourBar::of(&[&m]);
    assert!(bar.below && bar.above && bar.blanks);
    let ticks = bar.ticks(100, 500);
    assert!(ticks.contains(&(100, "≥ 0.3".to_owned())), "{ticks:?}");
    assert!(ticks.contains(&(500, "≤ -0.3".to_owned())), "{ticks:?}");
    assert!(ticks.contains(&(300, "0".to_owned())), "{ticks:?}");
    let mut inside = map();
    inside.values = vec![vec![Some(0.1); 4]; 3];
    let bar = ColourBar::of(&[&inside]);
    assert!(!(bar.below || bar.above || bar.blanks));
    let ticks = bar.ticks(100, 500);
    assert!(ticks.contains(&(100, "0.3".to_owned())), "{ticks:?}");
    assert!(ticks.contains(&(500, "-0.3".to_owned())), "{ticks:?}");
    assert!(
        ticks
            .iter()
            .all(|(_, t)| !t.contains('≥') && !t.contains('≤'))
    );
    for (py, _) in &ticks {
        assert!((100..=500).contains(py));
    }
}

#[test]
fn cell_edges_lie_midway_between_centres() {
    assert_eq!(edges(&[0.0, 1.0, 3.0]), [-0.5, 0.5, 2.0, 4.0]);
    assert_eq!(edges(&[10.0]), [9.0, 11.0]);
    assert_eq!(edges(&[0.0]), [-0.5, 0.5]);
    let cells = map().cells();
    assert_eq!(cells.len(), 12);
    assert_eq!(cells[0].x, (5.0, 7.0));
    assert_eq!(cells[3].x, (10.5, 13.5));
    assert_eq!(cells[5].y, (3.0, 5.0));
    assert_eq!(cells[5].value, None);
}

#[test]
fn cell_values_read_to_three_significant_digits() {
    for (value, label) in [
        (0.12345, "0.123"),
        (-0.04567, "-0.0457"),
        (0.0, "0"),
        (-0.0, "0"),
        (1234.5, "1230"),
        (2.5e-5, "2.5e-5"),
        (-1.0, "-1"),
        (0.30000000000000004, "0.3"),
    ] {
        assert_eq!(value_label(value), label, "{value}");
    }
}

#[test]
fn the_scales_ends_and_centre_have_their_colours() {
    let linear = ColourScale::Linear { min: 0.0, max: 1.0 };
    assert_eq!(linear.colour(0.0), VIRIDIS[0]);
    assert_eq!(linear.colour(1.0), VIRIDIS[8]);
    assert_eq!(linear.colour(-5.0), VIRIDIS[0]);
    assert_eq!(linear.colour(f64::INFINITY), VIRIDIS[8]);
    assert_eq!(linear.colour(f64::NAN), BLANK);
    let diverging = ColourScale::Diverging {
        centre: 0.1,
        half_range: 0.2,
    };
    assert_eq!(diverging.colour(0.1), [255, 255, 255]);
    assert_eq!(diverging.colour(-0.1), BLUE_WHITE_RED[0]);
    assert_eq!(diverging.colour(0.3), BLUE_WHITE_RED[4]);
    assert_eq!(diverging.range(), (0.1 - 0.2, 0.1 + 0.2));
}

/// A valid grid: `nx` × `ny` cells on uneven axes, some blank.
fn grid() -> impl Strategy<Value = HeatMap> {
    (1usize..6, 1usize..6)
        .prop_flat_map(|(nx, ny)| {
            (
                (-1e3f64..1e3, proptest::collection::vec(1e-3f64..10.0, nx)),
                (-1e3f64..1e3, proptest::collection::vec(1e-3f64..10.0, ny)),
                proptest::collection::vec(
                    proptest::collection::vec(proptest::option::weighted(0.8, -3.0f64..3.0), nx),
                    ny,
                ),
                (any::<bool>(), -1.0f64..1.0, 0.01f64..2.0, any::<bool>()),
            )
        })
        .prop_map(
            |((x0, dx), (y0, dy), values, (diverging, a, b, annotate))| {
                let axis = |start: f64, steps: Vec<f64>| {
                    steps
                        .iter()
                        .scan(start, |at, d| {
                            *at += d;
                            Some(*at)
                        })
                        .collect()
                };
                HeatMap {
                    title: "random".into(),
                    x_label: "x".into(),
                    y_label: "y".into(),
                    x: axis(x0, dx),
                    y: axis(y0, dy),
                    values,
                    colour_label: "colour".into(),
                    scale: if diverging {
                        ColourScale::Diverging {
                            centre: a,
                            half_range: b,
                        }
                    } else {
                        ColourScale::Linear { min: a, max: a + b }
                    },
                    annotate,
                }
            },
        )
}

proptest! {
    #[test]
    fn each_cell_takes_the_scales_colour_of_its_value(m in grid()) {
        m.validate().unwrap();
        let cells = m.cells();
        prop_assert_eq!(cells.len(), m.x.len() * m.y.len());
        for (i, cell) in cells.iter().enumerate() {
            let (r, c) = (i / m.x.len(), i % m.x.len());
            prop_assert_eq!(cell.value, m.values[r][c]);
            // The centre lies in its cell, and the cells tile the plane without gaps.
            prop_assert!(cell.x.0 < m.x[c] && m.x[c] < cell.x.1);
            prop_assert!(cell.y.0 < m.y[r] && m.y[r] < cell.y.1);
            if c > 0 {
                prop_assert_eq!(cells[i - 1].x.1, cell.x.0);
            }
            let expected = cell.value.map_or(BLANK, |v| m.scale.colour(v));
            prop_assert_eq!(m.fill(cell.value), expected);
        }
    }

    #[test]
    fn a_linear_scale_grows_lighter_and_clamps(
        min in -1e6f64..1e6,
        span in 1e-6f64..1e6,
        mut t in proptest::collection::vec(-0.5f64..1.5, 2..30),
    ) {
        let scale = ColourScale::Linear { min, max: min + span };
        t.sort_by(f64::total_cmp);
        let colours: Vec<[u8; 3]> = t.iter().map(|t| scale.colour(min + t * span)).collect();
        for w in colours.windows(2) {
            // Rounding to whole channel values may cost half a unit of lightness.
            prop_assert!(luma(w[1]) >= luma(w[0]) - 1.0, "{:?}", w);
        }
        prop_assert!(luma(scale.colour(min + span)) > luma(scale.colour(min)) + 150.0);
        prop_assert_eq!(scale.colour(min - span), scale.colour(min));
        prop_assert_eq!(scale.colour(min + 2.0 * span), scale.colour(min + span));
    }

    #[test]
    fn a_diverging_scale_is_white_at_its_centre_and_clamps(
        centre in -1e3f64..1e3,
        half_range in 1e-3f64..1e3,
        a in 0.0f64..1.0,
        b in 0.0f64..1.0,
        beyond in 1.0f64..100.0,
    ) {
        let scale = ColourScale::Diverging { centre, half_range };
        prop_assert_eq!(scale.colour(centre), [255, 255, 255]);
        let (near, far) = (a.min(b), a.max(b));
        let whiteness = |c: [u8; 3]| c.iter().map(|&v| u32::from(v)).sum::<u32>();
        for sign in [-1.0, 1.0] {
            let (cn, cf) = (
                scale.colour(centre + sign * near * half_range),
                scale.colour(centre + sign * far * half_range),
            );
            // Farther from the centre is farther from white (up to rounding).
            prop_assert!(whiteness(cf) <= whiteness(cn) + 2, "{:?} {:?}", cn, cf);
            if far > 0.05 {
                // Blue below the centre, red above.
                prop_assert_eq!(cf[2] > cf[0], sign < 0.0, "{:?}", cf);
            }
            let end = scale.colour(centre + sign * half_range);
            prop_assert_eq!(scale.colour(centre + sign * beyond * half_range), end);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]
    #[test]
    fn render_never_panics_and_draws_every_cells_colour(
        m in grid(),
        spoil in 0u8..4,
        at in any::<prop::sample::Index>(),
    ) {
        let dir = scratch("heat-map-prop");
        let mut m = m;
        match spoil {
            1 => {
                let i = at.index(m.x.len());
                m.x[i] = f64::NAN;
            }
            2 => {
                let r = at.index(m.values.len());
                m.values[r].push(Some(0.0));
            }
            3 => {
                m.y.reverse();
                m.values[0][0] = Some(f64::NEG_INFINITY);
            }
            _ => {}
        }
        let result = m.render(&dir.join("map"));
        if spoil == 0 {
            prop_assert!(result.is_ok(), "{:?}", result);
            let svg = std::fs::read_to_string(dir.join("map.svg")).unwrap();
            for cell in m.cells() {
                prop_assert!(svg.contains(&hex(m.fill(cell.value))));
            }
            prop_assert!(dir.join("map.png").is_file());
        } else {
            let refused = matches!(result, Err(PlotError::InvalidHeatMap { .. }));
            prop_assert!(refused, "{:?}", result);
            prop_assert!(!dir.join("map.svg").exists());
        }
        let _ = std::fs::remove_dir_all(dir);
    }
}
