//! Chart axes whose ticks are exact decimals and whose labels are short.
//!
//! Plotters computes its ticks in floating point (a log axis steps `val *= 10`, so its
//! decades come out as 9.999999999999999e-5; a linear one adds steps, 0.30000000000000004),
//! and its log axis labels them with `Debug`. These axes compute every tick from integers,
//! as the correctly rounded value of a decimal `m·10^k` (parsed from `"{m}e{k}"`), and
//! label it by one rule: plain decimals from 0.001 to below 10 000 (`0.001`, `0.25`, `1`,
//! `250`), `1e-4` or `2.5e5` style beyond.

use std::ops::Range;

use plotters::coord::combinators::{IntoLogRange, LogCoord};
use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;

/// The number of labels a chart asks of each axis (plotters' default, set explicitly so that
/// the labels' precision, [`LinearAxis`]'s step, is the step of the labelled ticks).
pub(crate) const LABELS: usize = 11;

/// The f64 nearest the decimal `digits·10^exponent` (correctly rounded, so `1e-4` is the
/// same f64 as the literal `1e-4` and `1e-4` parsed from a label).
fn decimal(digits: i64, exponent: i32) -> f64 {
    format!("{digits}e{exponent}")
        .parse()
        .expect("an integer and an exponent make a float")
}

/// `value·10^shift`: exact for the powers of ten an f64 holds exactly (|shift| ≤ 22), in
/// steps of at most 10^300 beyond, so that a subnormal value does not overflow to infinity.
fn shift(value: f64, shift: i32) -> f64 {
    let (mut value, mut shift) = (value, shift);
    while shift != 0 {
        let part = shift.clamp(-300, 300);
        value = if part >= 0 {
            value * decimal(1, part)
        } else {
            value / decimal(1, -part)
        };
        shift -= part;
    }
    value
}

/// The label of the decimal `digits·10^exponent`: plain from 0.001 to below 10 000
/// (`0.001`, `0.0025`, `1`, `250`, `9500`), else `1e-4`, `2.5e-5`, `1.2e4`; `0` for zero.
/// Built from the digits' text, so no floating point rounding shows in it.
pub(crate) fn decimal_label(digits: i64, exponent: i32) -> String {
    if digits == 0 {
        return "0".to_owned();
    }
    let sign = if digits < 0 { "-" } else { "" };
    let mut text = digits.unsigned_abs().to_string();
    let mut exponent = exponent;
    while text.len() > 1 && text.ends_with('0') {
        text.pop();
        exponent += 1;
    }
    let len = i32::try_from(text.len()).expect("an i64 has at most 20 digits");
    // The power of ten of the leading digit.
    let magnitude = exponent + len - 1;
    if !(-3..=3).contains(&magnitude) {
        let (lead, rest) = text.split_at(1);
        let point = if rest.is_empty() { "" } else { "." };
        return format!("{sign}{lead}{point}{rest}e{magnitude}");
    }
    // Digits before the decimal point.
    let whole = len + exponent;
    let body = if exponent >= 0 {
        format!("{text}{}", "0".repeat(exponent.unsigned_abs() as usize))
    } else if whole > 0 {
        let (int, frac) = text.split_at(whole.unsigned_abs() as usize);
        format!("{int}.{frac}")
    } else {
        format!("0.{}{text}", "0".repeat(whole.unsigned_abs() as usize))
    };
    format!("{sign}{body}")
}

/// The label of `value` by [`decimal_label`] with the shortest digits that read back as it
/// (exact for a tick of [`linear_ticks`], which is the f64 nearest its decimal).
fn shortest_label(value: f64) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    let text = format!("{value:e}");
    let (mantissa, exponent) = text.split_once('e').expect("`{:e}` writes an exponent");
    let fraction = mantissa.split_once('.').map_or(0, |(_, f)| f.len());
    let digits = mantissa
        .replace('.', "")
        .parse()
        .expect("at most 17 digits");
    let exponent: i32 = exponent.parse().expect("an integer exponent");
    decimal_label(digits, exponent - fraction as i32)
}

/// A tick label for a logarithmic axis: the value to three significant digits, labelled by
/// [`decimal_label`], so that a tick computed as 9.999999999999999e-5 still reads `1e-4`.
pub(crate) fn log_tick_label(value: f64) -> String {
    if !(value.is_finite() && value > 0.0) {
        return format!("{value}");
    }
    let mut exponent = value.log10().floor() as i32;
    let mut digits = shift(value, 2 - exponent).round();
    if digits < 100.0 {
        exponent -= 1;
        digits = shift(value, 2 - exponent).round();
    }
    if digits >= 1000.0 {
        exponent += 1;
        digits = shift(value, 2 - exponent).round();
    }
    decimal_label(digits as i64, exponent - 2)
}

/// The smallest k with 10^k ≥ `value` (for a positive finite `value`).
fn decade_at_or_above(value: f64) -> i32 {
    let mut k = value.log10().ceil() as i32;
    while decimal(1, k) < value {
        k += 1;
    }
    while decimal(1, k - 1) >= value {
        k -= 1;
    }
    k
}

/// The ticks of a log axis over `lo..=hi` (0 < lo < hi), at most `max_points`: the densest
/// of m·10^k for m in 1..=9, in {1, 2, 5}, or m = 1 that fits, else every s-th decade (k a
/// multiple of s). Every tick is the f64 nearest its decimal.
pub(crate) fn log_ticks(lo: f64, hi: f64, max_points: usize) -> Vec<f64> {
    if max_points == 0 || !(lo > 0.0 && lo < hi && hi.is_finite()) {
        return Vec::new();
    }
    let (first, last) = (decade_at_or_above(lo) - 1, decade_at_or_above(hi));
    let tiers: [&[i64]; 3] = [&[1, 2, 3, 4, 5, 6, 7, 8, 9], &[1, 2, 5], &[1]];
    for mantissas in tiers {
        let ticks: Vec<f64> = (first..=last)
            .flat_map(|k| mantissas.iter().map(move |&m| decimal(m, k)))
            .filter(|t| (lo..=hi).contains(t))
            .collect();
        if ticks.len() <= max_points {
            return ticks;
        }
    }
    let decades: Vec<i32> = (first..=last)
        .filter(|&k| (lo..=hi).contains(&decimal(1, k)))
        .collect();
    let stride = decades.len().div_ceil(max_points);
    let stride = i32::try_from(stride).expect("fewer decades than an f64 spans");
    let mut ticks: Vec<f64> = decades
        .iter()
        .filter(|k| k.rem_euclid(stride) == 0)
        .map(|&k| decimal(1, k))
        .collect();
    ticks.truncate(max_points);
    ticks
}

/// The step of a linear axis over `lo..=hi` with at most `max_points` ticks: the smallest
/// m·10^e, m in {1, 2, 5}, that fits, as (m, e).
fn linear_step(lo: f64, hi: f64, max_points: usize) -> (i64, i32) {
    let span = hi - lo;
    let start = (span / max_points.max(1) as f64).log10().floor() as i32 - 1;
    let count = |m: i64, e: i32| {
        let step = decimal(m, e);
        (hi / step).floor() - (lo / step).ceil() + 1.0
    };
    for e in start..start + 4 {
        for m in [1, 2, 5] {
            if count(m, e) <= max_points as f64 {
                return (m, e);
            }
        }
    }
    (1, start + 4)
}

/// The ticks of a linear axis over `lo..=hi` (lo < hi), at most `max_points` of them, and the
/// exponent e of their step m·10^e: whole multiples of the step, each the f64 nearest its
/// decimal (so 0.3, not 0.30000000000000004).
pub(crate) fn linear_ticks(lo: f64, hi: f64, max_points: usize) -> (Vec<f64>, i32) {
    if max_points == 0 || !(lo < hi && (hi - lo).is_finite()) {
        return (Vec::new(), 0);
    }
    // The step for `max_points` may still give one or two ticks too many at the ends; a
    // coarser step then, never a cut that would drop the top ticks.
    let mut budget = max_points;
    loop {
        let (m, e) = linear_step(lo, hi, budget);
        let step = decimal(m, e);
        let (first, last) = ((lo / step).ceil() as i64, (hi / step).floor() as i64);
        let ticks: Vec<f64> = (first.saturating_sub(1)..=last.saturating_add(1))
            .map(|i| decimal(i.saturating_mul(m), e))
            .filter(|t| (lo..=hi).contains(t))
            .collect();
        if ticks.len() <= max_points || budget == 1 {
            let mut ticks = ticks;
            ticks.truncate(max_points);
            return (ticks, e);
        }
        budget -= 1;
    }
}

/// A linear axis with [`linear_ticks`] and labels rounded to its labelled step's precision.
pub(crate) struct LinearAxis {
    coord: RangedCoordf64,
    /// The exponent e of the step m·10^e of the [`LABELS`] labelled ticks.
    step_exponent: i32,
}

impl LinearAxis {
    /// The axis over `range`.
    pub(crate) fn new(range: Range<f64>) -> Self {
        let (_, step_exponent) = linear_ticks(range.start, range.end, LABELS);
        Self {
            coord: range.into(),
            step_exponent,
        }
    }

    /// The label of a tick: the value rounded to a whole multiple of 10^e (e the step's
    /// exponent), by [`decimal_label`].
    pub(crate) fn label(&self, value: f64) -> String {
        let e = self.step_exponent;
        decimal_label(shift(value, -e).round() as i64, e)
    }
}

impl Ranged for LinearAxis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.coord.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        let Range { start, end } = self.coord.range();
        linear_ticks(start, end, hint.max_num_points()).0
    }

    fn range(&self) -> Range<f64> {
        self.coord.range()
    }
}

impl ValueFormatter<f64> for LinearAxis {
    fn format(value: &f64) -> String {
        shortest_label(*value)
    }

    fn format_ext(&self, value: &f64) -> String {
        self.label(*value)
    }
}

/// A logarithmic axis with [`log_ticks`] and [`log_tick_label`] labels.
pub(crate) struct LogAxis {
    coord: LogCoord<f64>,
}

impl LogAxis {
    /// The axis over `range` (0 < start < end).
    pub(crate) fn new(range: Range<f64>) -> Self {
        Self {
            coord: range.log_scale().into(),
        }
    }
}

impl Ranged for LogAxis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.coord.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        let Range { start, end } = self.coord.range();
        log_ticks(start, end, hint.max_num_points())
    }

    fn range(&self) -> Range<f64> {
        self.coord.range()
    }
}

impl ValueFormatter<f64> for LogAxis {
    fn format(value: &f64) -> String {
        log_tick_label(*value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A label with floating point noise in it: a long run of nines or zeros.
    fn noisy(label: &str) -> bool {
        label.contains("99999") || label.contains("00000")
    }

    /// The f64s one ulp below and above a positive `value`.
    fn neighbours(value: f64) -> [f64; 2] {
        [
            f64::from_bits(value.to_bits() - 1),
            f64::from_bits(value.to_bits() + 1),
        ]
    }

    #[test]
    fn log_ticks_read_as_short_numbers() {
        for (value, label) in [
            (9.999999999999999e-5, "1e-4"),
            (1e-4, "1e-4"),
            (1.0000000000000002e-6, "1e-6"),
            (2.5e-5, "2.5e-5"),
            (0.001, "0.001"),
            (0.0009999999999999998, "0.001"),
            (0.0025, "0.0025"),
            (0.01, "0.01"),
            (0.049999999999999996, "0.05"),
            (1.0, "1"),
            (0.3, "0.3"),
            (250.0, "250"),
            (1000.0, "1000"),
            (9500.0, "9500"),
            (1e4, "1e4"),
            (3.0000000000000004e7, "3e7"),
            (1.25e-10, "1.25e-10"),
            (1e-310, "1e-310"),
        ] {
            assert_eq!(log_tick_label(value), label, "{value:e}");
        }
    }

    #[test]
    fn decimals_are_labelled_from_their_digits() {
        for (digits, exponent, label) in [
            (0, -7, "0"),
            (3, -1, "0.3"),
            (-3, -1, "-0.3"),
            (15, -1, "1.5"),
            (1200, 0, "1200"),
            (12, 3, "1.2e4"),
            (-5, -4, "-5e-4"),
            (125, -5, "0.00125"),
            (10, -4, "0.001"),
            (7, 0, "7"),
        ] {
            assert_eq!(
                decimal_label(digits, exponent),
                label,
                "{digits}e{exponent}"
            );
        }
        assert_eq!(shortest_label(0.3), "0.3");
        assert_eq!(shortest_label(-1.5e-6), "-1.5e-6");
        assert_eq!(shortest_label(0.0), "0");
    }

    #[test]
    fn every_decade_from_1e_minus_8_to_1e8_is_an_exact_tick_with_a_clean_label() {
        let exact: Vec<f64> = (-8..=8)
            .map(|k| format!("1e{k}").parse().unwrap())
            .collect();
        assert_eq!(log_ticks(1e-8, 1e8, 17), exact);
        // As plotters steps its decades: 10^-8 times ten, and again.
        let mut stepped = 10f64.powf(-8.0);
        for (k, &decade) in (-8..=8).zip(&exact) {
            let label = log_tick_label(decade);
            assert!(!noisy(&label), "10^{k} reads {label}");
            assert_eq!(
                label.parse::<f64>().unwrap(),
                decade,
                "10^{k} reads {label}"
            );
            for near in neighbours(decade).into_iter().chain([stepped]) {
                assert_eq!(log_tick_label(near), label, "{near:e}");
            }
            stepped *= 10.0;
        }
        let labels: Vec<String> = exact.iter().map(|&d| log_tick_label(d)).collect();
        let expected = [
            "1e-8", "1e-7", "1e-6", "1e-5", "1e-4", "0.001", "0.01", "0.1", "1", "10", "100",
            "1000", "1e4", "1e5", "1e6", "1e7", "1e8",
        ];
        assert_eq!(labels, expected);
    }

    #[test]
    fn a_log_axis_over_one_decade_or_many_ticks_round_values() {
        assert_eq!(
            log_ticks(3e-5, 8e-5, 11),
            [3e-5, 4e-5, 5e-5, 6e-5, 7e-5, 8e-5]
        );
        assert_eq!(log_ticks(2e-7, 5e-3, 11), [1e-6, 1e-5, 1e-4, 1e-3]);
        assert_eq!(
            log_ticks(1e-12, 1e10, 11),
            [1e-12, 1e-9, 1e-6, 1e-3, 1.0, 1e3, 1e6, 1e9]
        );
        assert_eq!(log_ticks(0.5, 20.0, 11), [0.5, 1.0, 2.0, 5.0, 10.0, 20.0]);
    }

    #[test]
    fn the_top_ticks_are_never_cut() {
        // -0.3..0.3 by 0.05 would be 13 ticks for 11 labels: a coarser step keeps both ends.
        let (ticks, _) = linear_ticks(-0.3, 0.3, 11);
        assert!(ticks.len() <= 11, "{ticks:?}");
        assert_eq!((ticks[0], ticks[ticks.len() - 1]), (-0.3, 0.3), "{ticks:?}");
    }

    #[test]
    fn linear_ticks_are_exact_multiples_of_the_step_with_distinct_labels() {
        let cases: [(f64, f64, &[&str]); 4] = [
            (
                -0.1,
                0.7,
                &["-0.1", "0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7"],
            ),
            (
                0.0,
                1.05,
                &[
                    "0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1",
                ],
            ),
            (
                0.0,
                2.1e-6,
                &[
                    "0", "2e-7", "4e-7", "6e-7", "8e-7", "1e-6", "1.2e-6", "1.4e-6", "1.6e-6",
                    "1.8e-6", "2e-6",
                ],
            ),
            (
                0.0,
                1.2e6,
                &["0", "2e5", "4e5", "6e5", "8e5", "1e6", "1.2e6"],
            ),
        ];
        for (lo, hi, expected) in cases {
            let axis = LinearAxis::new(lo..hi);
            let ticks = axis.key_points(LABELS);
            let labels: Vec<String> = ticks.iter().map(|&t| axis.label(t)).collect();
            assert_eq!(labels, expected, "{lo}..{hi}");
            for (tick, label) in ticks.iter().zip(&labels) {
                // The tick is the f64 of its label: 0.3, not 0.30000000000000004.
                assert_eq!(*tick, label.parse::<f64>().unwrap(), "{lo}..{hi}");
                assert_eq!(LinearAxis::format(tick), *label);
            }
        }
    }

    proptest! {
        #[test]
        fn log_axis_labels_are_short_distinct_and_exact(
            low in -12.0f64..6.0,
            decades in 0.302f64..16.0,
        ) {
            let (lo, hi) = (10f64.powf(low), 10f64.powf(low + decades));
            let ticks = log_ticks(lo, hi, LABELS);
            prop_assert!(!ticks.is_empty() && ticks.len() <= LABELS, "{ticks:?}");
            let labels: Vec<String> = ticks.iter().map(|&t| log_tick_label(t)).collect();
            for (tick, label) in ticks.iter().zip(&labels) {
                prop_assert!(lo <= *tick && *tick <= hi);
                prop_assert!(label.len() <= 8 && !noisy(label), "{label}");
                prop_assert_eq!(label.parse::<f64>().unwrap(), *tick, "{}", label);
            }
            for w in labels.windows(2) {
                prop_assert_ne!(&w[0], &w[1]);
            }
        }

        #[test]
        fn linear_axis_labels_are_short_distinct_and_exact(
            scale in -7i32..=7,
            a in -1.0f64..1.0,
            b in -1.0f64..1.0,
        ) {
            prop_assume!((a - b).abs() >= 0.1 * a.abs().max(b.abs()));
            let unit = decimal(1, scale);
            let (lo, hi) = (a.min(b) * unit, a.max(b) * unit);
            let axis = LinearAxis::new(lo..hi);
            let ticks = axis.key_points(LABELS);
            prop_assert!(ticks.len() >= 2 && ticks.len() <= LABELS, "{ticks:?}");
            let labels: Vec<String> = ticks.iter().map(|&t| axis.label(t)).collect();
            for (tick, label) in ticks.iter().zip(&labels) {
                prop_assert!(lo <= *tick && *tick <= hi);
                prop_assert!(label.len() <= 8 && !noisy(label), "{label}");
                prop_assert_eq!(label.parse::<f64>().unwrap(), *tick, "{}", label);
            }
            for w in labels.windows(2) {
                prop_assert_ne!(&w[0], &w[1]);
            }
        }
    }
}
