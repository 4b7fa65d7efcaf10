//! The random stream of one path, alone ([`PathRng`]) or W paths side by side in SIMD lanes
//! ([`LaneRng`]). Both are xoshiro256++ (Blackman & Vigna 2018), the generator of
//! [`realisation_rng`]: the same state gives the same 64-bit words, so a path's numbers do
//! not depend on whether it runs alone or in which lane.

use std::convert::Infallible;

use rand::TryRng;

use crate::realisation_rng;

/// One xoshiro256++ stream with its state in the open, so that it can move into and out of a
/// SIMD lane. Word for word the stream of `rand_xoshiro::Xoshiro256PlusPlus` from the same
/// state.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PathRng {
    s: [u64; 4],
}

impl PathRng {
    /// The stream of realisation `index` of an ensemble seeded with `seed`: the state of
    /// [`realisation_rng`]`(seed, index)`.
    pub fn new(seed: u64, index: u64) -> Self {
        let bytes = realisation_rng(seed, index).state();
        Self {
            s: std::array::from_fn(|i| {
                u64::from_le_bytes(std::array::from_fn(|b| bytes[8 * i + b]))
            }),
        }
    }

    /// The next 64 random bits.
    #[inline(always)]
    pub fn next_word(&mut self) -> u64 {
        let s = &mut self.s;
        let out = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        out
    }
}

impl TryRng for PathRng {
    type Error = Infallible;

    #[inline]
    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        // The high half, as rand_xoshiro does: the low bits are the weaker ones.
        Ok((self.next_word() >> 32) as u32)
    }

    #[inline]
    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        Ok(self.next_word())
    }

    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        for chunk in dst.chunks_mut(8) {
            let word = self.next_word().to_le_bytes();
            chunk.copy_from_slice(&word[..chunk.len()]);
        }
        Ok(())
    }
}

/// W xoshiro256++ streams stepped together, structure of arrays (`s[k][l]` is word k of lane
/// l), so that one call compiles to a few SIMD instructions per word. Lane l gives exactly the
/// words of the [`PathRng`] it was built from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LaneRng<const W: usize> {
    pub(crate) s: [[u64; W]; 4],
}

impl<const W: usize> LaneRng<W> {
    /// The lanes from W one-path streams, lane l from `paths[l]`.
    pub fn from_paths(paths: &[PathRng; W]) -> Self {
        Self {
            s: std::array::from_fn(|k| std::array::from_fn(|l| paths[l].s[k])),
        }
    }

    /// The next 64 random bits of every lane.
    #[inline(always)]
    pub fn next_words(&mut self) -> [u64; W] {
        // On local copies, in plain loops over the lanes, so that they vectorise.
        let [mut s0, mut s1, mut s2, mut s3] = self.s;
        let mut out = [0u64; W];
        for l in 0..W {
            let sum = s0[l].wrapping_add(s3[l]);
            out[l] = sum.rotate_left(23).wrapping_add(s0[l]);
        }
        let mut t = [0u64; W];
        for l in 0..W {
            t[l] = s1[l] << 17;
            s2[l] ^= s0[l];
            s3[l] ^= s1[l];
            s1[l] ^= s2[l];
            s0[l] ^= s3[l];
            s2[l] ^= t[l];
            s3[l] = s3[l].rotate_left(45);
        }
        self.s = [s0, s1, s2, s3];
        out
    }

    /// Lane `l` as a one-path stream (from where the lane stands).
    ///
    /// # Panics
    /// If `l >= W`.
    #[inline]
    pub fn lane(&self, l: usize) -> PathRng {
        PathRng {
            s: std::array::from_fn(|k| self.s[k][l]),
        }
    }

    /// Puts `path` back into lane `l` (after it drew from it alone).
    ///
    /// # Panics
    /// If `l >= W`.
    #[inline]
    pub fn set_lane(&mut self, l: usize, path: &PathRng) {
        for k in 0..4 {
            self.s[k][l] = path.s[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use rand::Rng;

    proptest! {
        /// The stream is rand_xoshiro's (an implementation nobody here wrote), word for word,
        /// for 64- and 32-bit draws and bytes.
        #[test]
        fn path_stream_is_rand_xoshiro(seed in any::<u64>(), index in 0u64..1_000_000) {
            let mut ours = PathRng::new(seed, index);
            let mut theirs = realisation_rng(seed, index);
            for _ in 0..200 {
                prop_assert_eq!(ours.next_u64(), theirs.next_u64());
                prop_assert_eq!(ours.next_u32(), theirs.next_u32());
            }
            let (mut a, mut b) = ([0u8; 21], [0u8; 21]);
            ours.fill_bytes(&mut a);
            theirs.fill_bytes(&mut b);
            prop_assert_eq!(a, b);
            prop_assert_eq!(ours.next_u64(), theirs.next_u64());
        }

        /// Lane l of a lane generator gives the words of path l, and a lane taken out,
        /// drawn from and put back continues that path's stream.
        #[test]
        fn lanes_are_their_paths(seed in any::<u64>(), steps in 1usize..50, out_lane in 0usize..4) {
            let paths: [PathRng; 4] = std::array::from_fn(|l| PathRng::new(seed, l as u64));
            let mut alone = paths.clone();
            let mut lanes = LaneRng::from_paths(&paths);
            for step in 0..steps {
                let words = lanes.next_words();
                for l in 0..4 {
                    prop_assert_eq!(words[l], alone[l].next_word());
                }
                if step % 7 == 3 {
                    let mut p = lanes.lane(out_lane);
                    for _ in 0..step {
                        prop_assert_eq!(p.next_word(), alone[out_lane].next_word());
                    }
                    lanes.set_lane(out_lane, &p);
                }
            }
        }
    }
}
