//! Hull offsets: stations along the length, each a list of (z, half-breadth) from keel to deck.

use crate::HullError;
use crate::polygon::Polygon;

/// One transverse station: its position and its half-breadths.
#[derive(Debug, Clone, PartialEq)]
pub struct Station {
    /// Longitudinal position, m (any origin; x grows forward).
    pub x_m: f64,
    /// (z, half-breadth) points, m, z measured up from the baseline, strictly increasing.
    pub points: Vec<(f64, f64)>,
}

/// A hull given by offsets. Stations may be given in any order; they are sorted by x.
///
/// Each station's section is the closed polygon keel → starboard side up to the deck edge →
/// across the deck → port side down, symmetric about the centreline. Sections are
/// integrated along x by the trapezoidal rule.
#[derive(Debug, Clone, PartialEq)]
pub struct HullOffsets {
    stations: Vec<Station>,
    sections: Vec<Polygon>,
}

impl HullOffsets {
    /// Validates and sorts the stations.
    ///
    /// # Errors
    /// [`HullError::TooFewStations`] for fewer than 3 stations; [`HullError::InvalidStation`]
    /// naming the station for fewer than 2 points, non-finite values, negative half-breadths,
    /// z not strictly increasing, or two stations at the same x.
    pub fn new(mut stations: Vec<Station>) -> Result<Self, HullError> {
        if stations.len() < 3 {
            return Err(HullError::TooFewStations(stations.len()));
        }
        for (i, s) in stations.iter().enumerate() {
            let bad = |reason| HullError::InvalidStation {
                station: i,
                x_m: s.x_m,
                reason,
            };
            if !s.x_m.is_finite() {
                return Err(bad("x is not finite"));
            }
            if s.points.len() < 2 {
                return Err(bad("needs at least 2 points"));
            }
            for (j, &(z, y)) in s.points.iter().enumerate() {
                if !z.is_finite() || !y.is_finite() {
                    return Err(bad("a point is not finite"));
                }
                if y < 0.0 {
                    return Err(bad("half-breadths must be >= 0"));
                }
                if j > 0 && z <= s.points[j - 1].0 {
                    return Err(bad("z must increase strictly from keel to deck"));
                }
            }
        }
        stations.sort_by(|a, b| a.x_m.total_cmp(&b.x_m));
        for i in 1..stations.len() {
            if stations[i].x_m == stations[i - 1].x_m {
                return Err(HullError::InvalidStation {
                    station: i,
                    x_m: stations[i].x_m,
                    reason: "two stations at the same x",
                });
            }
        }
        let sections = stations.iter().map(section_polygon).collect();
        Ok(Self { stations, sections })
    }

    /// The stations, sorted by x.
    pub fn stations(&self) -> &[Station] {
        &self.stations
    }

    /// The offsets as CSV, with `# ` comment lines (e.g. provenance) before the header.
    pub fn to_csv_with_comments(&self, comments: &[&str]) -> String {
        let mut s: String = comments.iter().map(|c| format!("# {c}\n")).collect();
        s.push_str(&self.to_csv());
        s
    }

    pub(crate) fn sections(&self) -> &[Polygon] {
        &self.sections
    }

    /// The span from the first to the last station, m. This is not the length between
    /// perpendiculars: [`crate::LoadedHull`] takes Lpp explicitly.
    pub fn station_span_m(&self) -> f64 {
        self.stations[self.stations.len() - 1].x_m - self.stations[0].x_m
    }

    /// Half-breadth of a station at height z (linear between points; 0 outside; NaN for a
    /// NaN z), m.
    pub fn half_breadth_m(&self, station: usize, z_m: f64) -> f64 {
        if z_m.is_nan() {
            return f64::NAN;
        }
        pararoll_numeric::interpolate_points_within(&self.stations[station].points, z_m)
            .unwrap_or(0.0)
    }

    /// Reads offsets from CSV text: optional `#` comment lines and blank lines, then the header
    /// `x_m,z_m,half_breadth_m`, then rows; rows of one station share x and follow each other
    /// (see docs/hull.md and examples/c11_standin_offsets.csv). `#` lines are ignored anywhere.
    ///
    /// # Errors
    /// [`HullError::Parse`] naming the line (a missing or different header, a row without 3
    /// columns, a field that is not a number), then the validation of [`HullOffsets::new`].
    pub fn from_csv(text: &str) -> Result<Self, HullError> {
        let mut stations: Vec<Station> = Vec::new();
        let mut header_seen = false;
        for (i, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if !header_seen {
                if fields != ["x_m", "z_m", "half_breadth_m"] {
                    return Err(HullError::Parse {
                        line: i + 1,
                        reason: format!(
                            "expected the header `x_m,z_m,half_breadth_m`, got `{line}`"
                        ),
                    });
                }
                header_seen = true;
                continue;
            }
            if fields.len() != 3 {
                return Err(HullError::Parse {
                    line: i + 1,
                    reason: format!(
                        "expected 3 columns x_m,z_m,half_breadth_m, got {}",
                        fields.len()
                    ),
                });
            }
            let mut v = [0.0; 3];
            for (k, f) in fields.iter().enumerate() {
                v[k] = f.parse().map_err(|_| HullError::Parse {
                    line: i + 1,
                    reason: format!("`{f}` is not a number"),
                })?;
            }
            match stations.last_mut() {
                Some(s) if s.x_m == v[0] => s.points.push((v[1], v[2])),
                _ => stations.push(Station {
                    x_m: v[0],
                    points: vec![(v[1], v[2])],
                }),
            }
        }
        if !header_seen {
            return Err(HullError::Parse {
                line: text.lines().count().max(1),
                reason: "no header `x_m,z_m,half_breadth_m` and no rows".to_owned(),
            });
        }
        Self::new(stations)
    }

    /// The offsets as CSV text (the format [`HullOffsets::from_csv`] reads).
    pub fn to_csv(&self) -> String {
        let mut s = String::from("x_m,z_m,half_breadth_m\n");
        for st in &self.stations {
            for (z, y) in &st.points {
                s.push_str(&format!("{},{},{}\n", st.x_m, z, y));
            }
        }
        s
    }
}

fn section_polygon(s: &Station) -> Polygon {
    let mut poly = Vec::with_capacity(2 * s.points.len() + 2);
    let z0 = s.points[0].0;
    poly.push((0.0, z0));
    for &(z, y) in &s.points {
        poly.push((y, z));
    }
    for &(z, y) in s.points.iter().rev() {
        poly.push((-y, z));
    }
    poly
}
