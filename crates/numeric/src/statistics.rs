//! Streaming statistics of a path: moments, histograms, extremes and exceedances, mergeable in
//! a fixed order so that ensemble results do not depend on the thread count.

/// Running count, mean and central moments M2…M4 (Welford/Pébay updates), mergeable.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RunningMoments {
    count: u64,
    mean: f64,
    m2: f64,
    m3: f64,
    m4: f64,
}

impl RunningMoments {
    /// No samples yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// The accumulator with these parts: `count` samples of mean `mean` and central sums
    /// M2…M4 (Σ (x − mean)^k), as [`RunningMoments::push`] keeps them.
    pub fn from_parts(count: u64, mean: f64, m2: f64, m3: f64, m4: f64) -> Self {
        Self {
            count,
            mean,
            m2,
            m3,
            m4,
        }
    }

    /// Adds one sample.
    #[inline]
    pub fn push(&mut self, x: f64) {
        let n1 = self.count as f64;
        self.count += 1;
        let n = self.count as f64;
        let delta = x - self.mean;
        let dn = delta / n;
        let dn2 = dn * dn;
        let term = delta * dn * n1;
        self.mean += dn;
        self.m4 += term * dn2 * (n * n - 3.0 * n + 3.0) + 6.0 * dn2 * self.m2 - 4.0 * dn * self.m3;
        self.m3 += term * dn * (n - 2.0) - 3.0 * dn * self.m2;
        self.m2 += term;
    }

    /// Combines two sets of samples (Chan et al. / Pébay formulas).
    pub fn merge(&self, other: &Self) -> Self {
        if self.count == 0 {
            return *other;
        }
        if other.count == 0 {
            return *self;
        }
        let (na, nb) = (self.count as f64, other.count as f64);
        let n = na + nb;
        let d = other.mean - self.mean;
        let d2 = d * d;
        let mean = self.mean + d * nb / n;
        let m2 = self.m2 + other.m2 + d2 * na * nb / n;
        let m3 = self.m3
            + other.m3
            + d * d2 * na * nb * (na - nb) / (n * n)
            + 3.0 * d * (na * other.m2 - nb * self.m2) / n;
        let m4 = self.m4
            + other.m4
            + d2 * d2 * na * nb * (na * na - na * nb + nb * nb) / (n * n * n)
            + 6.0 * d2 * (na * na * other.m2 + nb * nb * self.m2) / (n * n)
            + 4.0 * d * (na * other.m3 - nb * self.m3) / n;
        Self {
            count: self.count + other.count,
            mean,
            m2,
            m3,
            m4,
        }
    }

    /// Number of samples.
    pub fn count(&self) -> u64 {
        self.count
    }
    /// Mean.
    pub fn mean(&self) -> f64 {
        self.mean
    }
    /// Variance with divisor n.
    pub fn variance(&self) -> f64 {
        self.m2 / self.count as f64
    }
    /// E\[x²\] = variance + mean².
    pub fn second_moment(&self) -> f64 {
        self.variance() + self.mean * self.mean
    }
    /// Skewness m3/m2^{3/2}.
    pub fn skewness(&self) -> f64 {
        let n = self.count as f64;
        (self.m3 / n) / self.variance().powf(1.5)
    }
    /// Kurtosis m4/m2² (3 for a Gaussian).
    pub fn kurtosis(&self) -> f64 {
        let n = self.count as f64;
        (self.m4 / n) / (self.variance() * self.variance())
    }
}

/// A histogram on fixed, equal bins over [lower, upper] that merges exactly; samples outside
/// are counted apart (below, and above; NaN counts as above). A sample at `upper` belongs to
/// the last bin. The one histogram of the workspace: the roll histogram of the ensembles and
/// the sample densities of the reproduction are built on it.
#[derive(Debug, Clone, PartialEq)]
pub struct StreamingHistogram {
    lower: f64,
    upper: f64,
    width: f64,
    counts: Vec<u64>,
    below: u64,
    above: u64,
}

impl StreamingHistogram {
    /// `bins` bins over [`lower`, `upper`]; `None` unless bins > 0 and lower < upper, finite.
    pub fn new(lower: f64, upper: f64, bins: usize) -> Option<Self> {
        (bins > 0 && lower.is_finite() && upper.is_finite() && upper > lower).then(|| Self {
            lower,
            upper,
            width: (upper - lower) / bins as f64,
            counts: vec![0; bins],
            below: 0,
            above: 0,
        })
    }

    /// Adds one sample.
    #[inline]
    pub fn push(&mut self, x: f64) {
        self.push_at(x, self.position(x));
    }

    /// The fractional bin (x − lower)/width of `x`, in that order of operations: a caller that
    /// computes it in SIMD lanes with the same two operations gets the same bin.
    #[inline]
    pub fn position(&self, x: f64) -> f64 {
        (x - self.lower) / self.width
    }

    /// Adds sample `x` whose [`StreamingHistogram::position`] is `position` (computed by the
    /// caller, e.g. in SIMD lanes): the same as [`StreamingHistogram::push`] of `x`.
    #[inline]
    pub fn push_at(&mut self, x: f64, position: f64) {
        if x < self.lower {
            self.below += 1;
        } else if x <= self.upper {
            let last = self.counts.len() - 1;
            self.counts[(position as usize).min(last)] += 1;
        } else {
            self.above += 1;
        }
    }

    /// The lower end of the range and the bin width, in the units of x.
    pub fn lower_and_width(&self) -> (f64, f64) {
        (self.lower, self.width)
    }

    /// Bin edges, bins + 1 values: lower + k · width.
    pub fn edges(&self) -> Vec<f64> {
        (0..=self.counts.len())
            .map(|k| self.lower + k as f64 * self.width)
            .collect()
    }

    /// Number of samples, inside and outside the range.
    pub fn total(&self) -> u64 {
        self.counts.iter().sum::<u64>() + self.below + self.above
    }

    /// Adds the counts of a histogram with the same bins.
    pub fn merge(&mut self, other: &Self) {
        for (a, b) in self.counts.iter_mut().zip(&other.counts) {
            *a += b;
        }
        self.below += other.below;
        self.above += other.above;
    }

    /// Bin counts.
    pub fn counts(&self) -> &[u64] {
        &self.counts
    }

    /// Density per unit of x in each bin, normalised over all samples (inside and outside).
    pub fn density(&self) -> Vec<f64> {
        let total = self.total().max(1) as f64;
        self.counts
            .iter()
            .map(|&c| c as f64 / (total * self.width))
            .collect()
    }

    /// Bin centres.
    pub fn centres(&self) -> Vec<f64> {
        (0..self.counts.len())
            .map(|k| self.lower + (k as f64 + 0.5) * self.width)
            .collect()
    }

    /// Samples below and above the range.
    pub fn outside(&self) -> (u64, u64) {
        (self.below, self.above)
    }
}

/// The largest |x| of a path and the first time |x| exceeded each of a set of thresholds.
#[derive(Debug, Clone, PartialEq)]
pub struct Extremes {
    thresholds: Vec<f64>,
    first_exceedance_s: Vec<Option<f64>>,
    max_abs: f64,
}

impl Extremes {
    /// Tracks the given thresholds of |x|.
    pub fn new(thresholds: Vec<f64>) -> Self {
        let n = thresholds.len();
        Self {
            thresholds,
            first_exceedance_s: vec![None; n],
            max_abs: 0.0,
        }
    }

    /// Adds the sample x at time t.
    #[inline]
    pub fn push(&mut self, t_s: f64, x: f64) {
        let a = x.abs();
        if a > self.max_abs {
            self.max_abs = a;
            for (th, first) in self
                .thresholds
                .iter()
                .zip(self.first_exceedance_s.iter_mut())
            {
                if first.is_none() && a > *th {
                    *first = Some(t_s);
                }
            }
        }
    }

    /// Largest |x| seen.
    pub fn max_abs(&self) -> f64 {
        self.max_abs
    }

    /// First exceedance time of each threshold, s (`None` if never exceeded).
    pub fn first_exceedance_s(&self) -> &[Option<f64>] {
        &self.first_exceedance_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merge_equals_pushing_everything() {
        let xs: Vec<f64> = (0..1000)
            .map(|i| ((i * 37 % 101) as f64).sin() * 3.0 + 1.0)
            .collect();
        let mut all = RunningMoments::new();
        xs.iter().for_each(|&x| all.push(x));
        let (mut a, mut b) = (RunningMoments::new(), RunningMoments::new());
        xs[..313].iter().for_each(|&x| a.push(x));
        xs[313..].iter().for_each(|&x| b.push(x));
        let m = a.merge(&b);
        assert!((m.mean() - all.mean()).abs() < 1e-12);
        assert!((m.variance() / all.variance() - 1.0).abs() < 1e-12);
        assert!((m.skewness() - all.skewness()).abs() < 1e-10);
        assert!((m.kurtosis() / all.kurtosis() - 1.0).abs() < 1e-10);
        // Two-pass reference.
        let n = xs.len() as f64;
        let mean = xs.iter().sum::<f64>() / n;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
        let k = xs.iter().map(|x| (x - mean).powi(4)).sum::<f64>() / n / (var * var);
        assert!((all.variance() / var - 1.0).abs() < 1e-12);
        assert!((all.kurtosis() / k - 1.0).abs() < 1e-10);
    }

    mod properties {
        use super::super::*;
        use proptest::prelude::*;

        proptest! {
            /// Any split, merged, gives the two-pass moments of the whole sample.
            #[test]
            fn a_merged_split_is_the_two_pass_moments(
                xs in proptest::collection::vec(-50.0f64..50.0, 4..300),
                cut in 0.0f64..1.0,
            ) {
                let k = ((xs.len() as f64) * cut) as usize;
                let (mut a, mut b) = (RunningMoments::new(), RunningMoments::new());
                xs[..k].iter().for_each(|&x| a.push(x));
                xs[k..].iter().for_each(|&x| b.push(x));
                let m = a.merge(&b);
                let n = xs.len() as f64;
                let mean = xs.iter().sum::<f64>() / n;
                let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
                prop_assert_eq!(m.count(), xs.len() as u64);
                prop_assert!((m.mean() - mean).abs() <= 1e-10 * (1.0 + mean.abs()));
                prop_assert!((m.variance() - var).abs() <= 1e-9 * (1.0 + var));
            }

            /// Every sample lands in one bin or outside, and merging adds the counts.
            #[test]
            fn histogram_counts_every_sample_once(
                xs in proptest::collection::vec(-3.0f64..3.0, 0..200),
                ys in proptest::collection::vec(-3.0f64..3.0, 0..200),
            ) {
                let mut h = StreamingHistogram::new(-2.0, 2.0, 16).unwrap();
                let mut g = StreamingHistogram::new(-2.0, 2.0, 16).unwrap();
                xs.iter().for_each(|&x| h.push(x));
                ys.iter().for_each(|&y| g.push(y));
                let total = |h: &StreamingHistogram| {
                    let (below, above) = h.outside();
                    h.counts().iter().sum::<u64>() + below + above
                };
                prop_assert_eq!(total(&h), xs.len() as u64);
                let inside = xs.iter().filter(|x| (-2.0..=2.0).contains(*x)).count() as u64;
                prop_assert_eq!(h.counts().iter().sum::<u64>(), inside);
                let below = xs.iter().filter(|x| **x < -2.0).count() as u64;
                prop_assert_eq!(h.outside(), (below, xs.len() as u64 - inside - below));
                // Each sample inside lands in the bin whose edges hold it (to rounding).
                let edges = h.edges();
                for &x in xs.iter().filter(|x| (-2.0..=2.0).contains(*x)) {
                    let mut one = StreamingHistogram::new(-2.0, 2.0, 16).unwrap();
                    one.push(x);
                    let k = one.counts().iter().position(|&c| c == 1).unwrap();
                    prop_assert!(edges[k] - 1e-12 <= x && x <= edges[k + 1] + 1e-12, "{x} in bin {k}");
                }
                h.merge(&g);
                prop_assert_eq!(total(&h), (xs.len() + ys.len()) as u64);
            }

            /// The largest |x| and the first time above each threshold, against a plain scan.
            #[test]
            fn extremes_are_the_plain_scan(
                xs in proptest::collection::vec(-5.0f64..5.0, 1..200),
                c in 0.5f64..4.0,
            ) {
                let mut e = Extremes::new(vec![c]);
                for (i, &x) in xs.iter().enumerate() {
                    e.push(i as f64, x);
                }
                let max = xs.iter().map(|x| x.abs()).fold(0.0, f64::max);
                prop_assert_eq!(e.max_abs(), max);
                let first = xs.iter().position(|x| x.abs() > c).map(|i| i as f64);
                let found = e.first_exceedance_s()[0];
                prop_assert!(found == first || xs.iter().any(|x| x.abs() == c), "{found:?} vs {first:?}");
            }
        }
    }
}
