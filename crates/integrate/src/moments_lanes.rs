//! [`RunningMoments`] of the paths in the lanes of one SIMD vector, pushed together: the
//! lane-parallel form of the Welford/Pébay update, with the operations of
//! [`RunningMoments::push`] in its order, so that each lane ends bit-identical to pushing its
//! own samples one by one.

use pulp::Simd;

use crate::RunningMoments;

/// Count, mean and central moments M2…M4 of every lane of `S`'s f64 vectors; all lanes have
/// the same count.
#[derive(Debug, Clone, Copy)]
pub struct RunningMomentsLanes<S: Simd> {
    count: u64,
    mean: S::f64s,
    m2: S::f64s,
    m3: S::f64s,
    m4: S::f64s,
}

impl<S: Simd> RunningMomentsLanes<S> {
    /// No samples yet.
    pub fn new(simd: S) -> Self {
        let zero = simd.splat_f64s(0.0);
        Self {
            count: 0,
            mean: zero,
            m2: zero,
            m3: zero,
            m4: zero,
        }
    }

    /// Adds one sample per lane.
    #[inline(always)]
    pub fn push(&mut self, simd: S, x: S::f64s) {
        let (add, sub, mul, k) = (
            |a, b| simd.add_f64s(a, b),
            |a, b| simd.sub_f64s(a, b),
            |a, b| simd.mul_f64s(a, b),
            |v: f64| simd.splat_f64s(v),
        );
        let n1 = self.count as f64;
        self.count += 1;
        let n = self.count as f64;
        let delta = sub(x, self.mean);
        let dn = simd.div_f64s(delta, k(n));
        let dn2 = mul(dn, dn);
        let term = mul(mul(delta, dn), k(n1));
        self.mean = add(self.mean, dn);
        let m4_new = sub(
            add(
                mul(mul(term, dn2), k(n * n - 3.0 * n + 3.0)),
                mul(mul(k(6.0), dn2), self.m2),
            ),
            mul(mul(k(4.0), dn), self.m3),
        );
        self.m4 = add(self.m4, m4_new);
        let m3_new = sub(
            mul(mul(term, dn), k(n - 2.0)),
            mul(mul(k(3.0), dn), self.m2),
        );
        self.m3 = add(self.m3, m3_new);
        self.m2 = add(self.m2, term);
    }

    /// Lane `l` as one path's running moments.
    ///
    /// # Panics
    /// If `l` is not below `S::F64_LANES`.
    pub fn lane(&self, l: usize) -> RunningMoments {
        let at =
            |v: &S::f64s| pulp::bytemuck::cast_slice::<S::f64s, f64>(std::slice::from_ref(v))[l];
        RunningMoments::from_parts(
            self.count,
            at(&self.mean),
            at(&self.m2),
            at(&self.m3),
            at(&self.m4),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SimdLevel;
    use proptest::prelude::*;

    /// Pushes lane l of `rows` (row = one push, `rows[i][l % len]`) and returns each lane.
    struct Push<'a>(&'a [Vec<f64>]);

    impl pulp::WithSimd for Push<'_> {
        type Output = Vec<RunningMoments>;
        #[inline(always)]
        fn with_simd<S: Simd>(self, simd: S) -> Vec<RunningMoments> {
            let mut m = RunningMomentsLanes::new(simd);
            for row in self.0 {
                let mut v = simd.splat_f64s(0.0);
                for (l, x) in
                    pulp::bytemuck::cast_slice_mut::<S::f64s, f64>(std::slice::from_mut(&mut v))
                        .iter_mut()
                        .enumerate()
                {
                    *x = row[l % row.len()];
                }
                m.push(simd, v);
            }
            (0..S::F64_LANES).map(|l| m.lane(l)).collect()
        }
    }

    proptest! {
        /// Every lane equals the one-path accumulator bit for bit, at every dispatch level.
        #[test]
        fn lanes_equal_one_path_pushes(
            rows in proptest::collection::vec(proptest::collection::vec(-1e3f64..1e3, 8), 1..60),
        ) {
            for level in SimdLevel::ALL.into_iter().filter(|l| l.arch().is_ok()) {
                let lanes = level.arch().unwrap().dispatch(Push(&rows));
                for (l, got) in lanes.iter().enumerate() {
                    let mut one = RunningMoments::new();
                    for row in &rows {
                        one.push(row[l % row.len()]);
                    }
                    prop_assert_eq!(got.count(), one.count());
                    for (a, b) in [(got.mean(), one.mean()), (got.variance(), one.variance()),
                                   (got.skewness(), one.skewness()), (got.kurtosis(), one.kurtosis())] {
                        prop_assert_eq!(a.to_bits(), b.to_bits(), "lane {} level {}", l, level.name());
                    }
                    prop_assert_eq!(*got, one);
                }
            }
        }
    }
}
