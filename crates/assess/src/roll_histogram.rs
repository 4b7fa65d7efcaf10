//! A fixed-bin histogram of roll angle (0.1° bins over ±60°) that merges exactly, for the roll
//! PDFs drawn by `pararoll assess` and by the reproduction (p2 Fig 13).

use pararoll_numeric::StreamingHistogram;

/// Width of one histogram bin, degrees.
const BIN_DEG: f64 = 0.1;
/// The histogram covers roll in [−SPAN_DEG, SPAN_DEG]; samples beyond are counted apart.
const SPAN_DEG: f64 = 60.0;

/// Counts of sampled roll angles in fixed 0.1° bins over ±60°, plus those outside: numeric's
/// [`StreamingHistogram`] over roll in degrees.
#[derive(Debug, Clone, PartialEq)]
pub struct RollHistogram {
    counts: StreamingHistogram,
}

impl Default for RollHistogram {
    fn default() -> Self {
        let bins = (2.0 * SPAN_DEG / BIN_DEG).round() as usize;
        Self {
            counts: StreamingHistogram::new(-SPAN_DEG, SPAN_DEG, bins)
                .expect("a fixed, valid span"),
        }
    }
}

impl RollHistogram {
    /// Counts one roll angle in radians.
    pub fn add(&mut self, roll_rad: f64) {
        self.counts.push(roll_rad.to_degrees());
    }

    /// (°/rad, lower end in degrees, bin width in degrees): a roll φ (rad) is d = φ · °/rad
    /// degrees (what [`f64::to_degrees`] multiplies by) at position (d − lower)/width, for
    /// callers that compute both in SIMD lanes and hand them to
    /// [`RollHistogram::add_degrees_at`].
    pub(crate) fn position_map(&self) -> (f64, f64, f64) {
        let (lower, width) = self.counts.lower_and_width();
        (180.0 / std::f64::consts::PI, lower, width)
    }

    /// Counts roll `degrees` at its `position` computed by the map of
    /// [`RollHistogram::position_map`]: the same as [`RollHistogram::add`].
    #[inline]
    pub(crate) fn add_degrees_at(&mut self, degrees: f64, position: f64) {
        self.counts.push_at(degrees, position);
    }

    /// Adds another histogram's counts (realisations are merged in index order).
    pub fn merge(&mut self, other: &Self) {
        self.counts.merge(&other.counts);
    }

    /// Number of samples beyond ±60°.
    pub fn outside(&self) -> u64 {
        let (below, above) = self.counts.outside();
        below + above
    }

    /// Total number of samples, inside and outside the span.
    pub fn total(&self) -> u64 {
        self.counts.total()
    }

    /// Density in 1/deg over ±`half_width_deg`, regrouped into about `bars` bars: (centre in
    /// degrees, density) pairs.
    pub fn density_per_deg(&self, half_width_deg: f64, bars: usize) -> Vec<(f64, f64)> {
        let total = self.total() as f64;
        if total == 0.0 {
            return Vec::new();
        }
        let half = half_width_deg.clamp(BIN_DEG, SPAN_DEG);
        let group = ((2.0 * half / BIN_DEG) / bars.max(1) as f64)
            .round()
            .max(1.0) as usize;
        let first = ((SPAN_DEG - half) / BIN_DEG).floor() as usize;
        let counts = self.counts.counts();
        let last = (((SPAN_DEG + half) / BIN_DEG).ceil() as usize).min(counts.len());
        (first..last)
            .step_by(group)
            .map(|start| {
                let end = (start + group).min(last);
                let count: u64 = counts[start..end].iter().sum();
                let width = (end - start) as f64 * BIN_DEG;
                let centre = -SPAN_DEG + (start + end) as f64 * 0.5 * BIN_DEG;
                (centre, count as f64 / (total * width))
            })
            .collect()
    }
}

/// The histogram as an observer of the experiment runner ([`pararoll_integrate::run_path`]):
/// the roll is state 0 of every roll model (φ, then φ̇, …).
impl<const N: usize> pararoll_integrate::Observer<N> for RollHistogram {
    #[inline(always)]
    fn observe(&mut self, _step: usize, _t_s: f64, x: &[f64; N]) -> bool {
        self.add(x[0]);
        true
    }
}

/// The pooled roll histogram as an observer of the lockstep ensemble
/// ([`crate::RollEnsemble::fold_with`]): each path's own [`RollHistogram`], its bin positions
/// computed in SIMD lanes.
#[derive(Debug, Clone, Copy, Default)]
pub struct RollHistogramObserver;

impl crate::LaneObserver for RollHistogramObserver {
    type Group<S: pulp::Simd> = Vec<RollHistogram>;
    type Path = RollHistogram;

    fn start<S: pulp::Simd>(&self, _: S, realisations: &[usize]) -> Vec<RollHistogram> {
        vec![RollHistogram::default(); realisations.len()]
    }

    #[inline(always)]
    fn observe<S: pulp::Simd, const W: usize>(
        &self,
        simd: S,
        histograms: &mut Vec<RollHistogram>,
        at: &crate::LaneObservation<'_, S, W>,
    ) {
        let Some(first) = histograms.first() else {
            return;
        };
        let (degrees_per_rad, lower_deg, width_deg) = first.position_map();
        let degrees = simd.mul_f64s(at.state[0], simd.splat_f64s(degrees_per_rad));
        let position = simd.div_f64s(
            simd.sub_f64s(degrees, simd.splat_f64s(lower_deg)),
            simd.splat_f64s(width_deg),
        );
        let (degrees, position) = (at.lanes_of(degrees), at.lanes_of(position));
        for (l, h) in histograms.iter_mut().enumerate() {
            h.add_degrees_at(degrees[l], position[l]);
        }
    }

    fn finish<S: pulp::Simd>(
        &self,
        histograms: Vec<RollHistogram>,
        _: usize,
    ) -> Vec<RollHistogram> {
        histograms
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn histogram_density_integrates_to_the_fraction_inside() {
        let mut h = RollHistogram::default();
        for i in 0..10_000 {
            h.add((f64::from(i) / 10_000.0 * 20.0 - 10.0).to_radians());
        }
        h.add(90f64.to_radians());
        assert_eq!(h.total(), 10_001);
        let bars = h.density_per_deg(12.0, 48);
        let width = bars[1].0 - bars[0].0;
        let mass: f64 = bars.iter().map(|b| b.1 * width).sum();
        assert!((mass - 10_000.0 / 10_001.0).abs() < 1e-9, "mass {mass}");
        // Uniform on [−10°, 10°]: 0.05 per degree inside.
        let mid = bars[bars.len() / 2].1;
        assert!((mid - 0.05).abs() < 1e-3, "density {mid}");
    }

    #[test]
    fn merge_adds_counts() {
        let mut a = RollHistogram::default();
        let mut b = RollHistogram::default();
        a.add(0.01);
        b.add(-0.01);
        b.add(3.0);
        a.merge(&b);
        assert_eq!(a.total(), 3);
        assert_eq!(a.outside(), 1);
    }
}
