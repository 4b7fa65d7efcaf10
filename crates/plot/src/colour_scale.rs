//! The colour scales of a heat map: viridis for magnitudes, blue–white–red for signed
//! values, and the grey of a cell without a value.

/// Viridis at nine equally spaced points: dark purple to yellow, its lightness rising
/// throughout (so the order of the values reads in grey too).
pub(crate) const VIRIDIS: [[u8; 3]; 9] = [
    [68, 1, 84],
    [72, 40, 120],
    [62, 73, 137],
    [49, 104, 142],
    [38, 130, 142],
    [31, 158, 137],
    [53, 183, 121],
    [110, 206, 88],
    [253, 231, 37],
];

/// Blue, white at the middle, red.
pub(crate) const BLUE_WHITE_RED: [[u8; 3]; 5] = [
    [33, 102, 172],
    [146, 197, 222],
    [255, 255, 255],
    [244, 165, 130],
    [178, 24, 43],
];

/// The fill of a cell without a value (hatched over in [`HATCH`]); no scale uses this grey.
pub(crate) const BLANK: [u8; 3] = [200, 200, 200];

/// How the values of a [`crate::HeatMap`] map to colours. A value outside the scale's range takes
/// the colour of the nearer end, and the colour bar marks that end `≥` or `≤`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ColourScale {
    /// Viridis from `min` (dark purple) to `max` (yellow), lighter as the value rises.
    Linear {
        /// The value at the dark end.
        min: f64,
        /// The value at the light end (greater than `min`).
        max: f64,
    },
    /// Blue below `centre`, white at it, red above: for signed quantities such as errors.
    Diverging {
        /// The value drawn white (0 for an error).
        centre: f64,
        /// The distance from `centre` at which the colour is full blue or red (positive).
        half_range: f64,
    },
}

/// The colour at `t` in `0..=1` (clamped; NaN is 0) along the piecewise linear `anchors`.
fn ramp(anchors: &[[u8; 3]], t: f64) -> [u8; 3] {
    let last = anchors.len() - 1;
    let s = t.clamp(0.0, 1.0) * last as f64;
    let s = if s.is_nan() { 0.0 } else { s };
    let i = (s.floor() as usize).min(last - 1);
    let f = s - i as f64;
    let (a, b) = (anchors[i], anchors[i + 1]);
    let mix = |k: usize| {
        let (a, b) = (f64::from(a[k]), f64::from(b[k]));
        (a + f * (b - a)).round().clamp(0.0, 255.0) as u8
    };
    [mix(0), mix(1), mix(2)]
}

impl ColourScale {
    /// The values at the two ends of the scale, low first.
    pub fn range(&self) -> (f64, f64) {
        match *self {
            ColourScale::Linear { min, max } => (min, max),
            ColourScale::Diverging { centre, half_range } => {
                (centre - half_range, centre + half_range)
            }
        }
    }

    /// The colour (red, green, blue) of `value`: clamped to the ends outside the range; NaN,
    /// which a map never draws (a cell without a value is `None`), gets the blank cells' grey.
    pub fn colour(&self, value: f64) -> [u8; 3] {
        if value.is_nan() {
            return BLANK;
        }
        match *self {
            ColourScale::Linear { min, max } => ramp(&VIRIDIS, (value - min) / (max - min)),
            ColourScale::Diverging { centre, half_range } => {
                // Centred, so that `centre` itself is exactly the middle: white.
                ramp(&BLUE_WHITE_RED, 0.5 + 0.5 * ((value - centre) / half_range))
            }
        }
    }

    /// Why the scale cannot be drawn, if it cannot.
    pub(crate) fn fault(&self) -> Option<&'static str> {
        let (lo, hi) = self.range();
        let spans = lo.is_finite() && hi.is_finite() && lo < hi && (hi - lo).is_finite();
        match *self {
            _ if spans => None,
            ColourScale::Linear { .. } => Some("needs finite min < max"),
            ColourScale::Diverging { .. } => {
                Some("needs a finite centre and a finite half_range > 0")
            }
        }
    }
}
