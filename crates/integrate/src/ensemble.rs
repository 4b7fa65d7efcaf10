//! Parallel ensembles of independent realisations, bit-identical for any thread count (and
//! with or without the `parallel` feature).

use std::sync::atomic::{AtomicUsize, Ordering};

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
#[cfg(feature = "parallel")]
use rayon::prelude::*;

/// The random generator of realisation `index` of an ensemble seeded with `seed`: a
/// Xoshiro256++ stream whose seed is SplitMix64-mixed from (seed, index), so streams are
/// independent and depend on nothing else (not on the thread that runs them).
pub fn realisation_rng(seed: u64, index: u64) -> Xoshiro256PlusPlus {
    let mut z = seed
        ^ index
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .wrapping_add(0xD1B5_4A32_D192_ED03);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    Xoshiro256PlusPlus::seed_from_u64(z)
}

/// An ensemble of `realisations` independent runs seeded by `seed`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ensemble {
    /// Number of realisations.
    pub realisations: usize,
    /// Master seed.
    pub seed: u64,
}

impl Ensemble {
    /// Runs `run(index, rng)` for every realisation on rayon's current pool (with the
    /// default `parallel` feature; on the calling thread without it) and returns the
    /// results in index order. Each realisation owns its generator
    /// ([`realisation_rng`]), and results are combined by the caller in index order, so the
    /// output is the same bit for bit with 1 thread or many. `progress(done, total)` is called
    /// after each realisation (from worker threads).
    pub fn run<T, F>(&self, run: F, progress: Option<&(dyn Fn(usize, usize) + Sync)>) -> Vec<T>
    where
        T: Send,
        F: Fn(usize, &mut Xoshiro256PlusPlus) -> T + Sync,
    {
        self.run_indices((0..self.realisations).collect(), run, progress)
    }

    /// As [`Ensemble::run`] for the realisations `shard`, `shard + shards`, … only: the
    /// partial ensemble a batch job with index `shard` of `shards` computes. The results for
    /// a realisation are the same as in the full run.
    pub fn run_shard<T, F>(
        &self,
        shard: usize,
        shards: usize,
        run: F,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Vec<(usize, T)>
    where
        T: Send,
        F: Fn(usize, &mut Xoshiro256PlusPlus) -> T + Sync,
    {
        let indices: Vec<usize> = (shard..self.realisations).step_by(shards.max(1)).collect();
        let results = self.run_indices(indices.clone(), run, progress);
        indices.into_iter().zip(results).collect()
    }

    /// As [`Ensemble::run`], in streaming memory: realisations run in parallel blocks of
    /// `block` (at least 1), and each result is handed to `fold(accumulator, index, result)`
    /// in index order as soon as its block is done, so at most `block` results are held at a
    /// time. The accumulator is the same bit for bit for any thread count and any `block`.
    /// `progress(done, total)` is called after each realisation.
    pub fn run_folded<T, A, F, G>(
        &self,
        block: usize,
        mut accumulator: A,
        run: F,
        mut fold: G,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> A
    where
        T: Send,
        F: Fn(usize, &mut Xoshiro256PlusPlus) -> T + Sync,
        G: FnMut(&mut A, usize, T),
    {
        let block = block.max(1);
        let done = AtomicUsize::new(0);
        let total = self.realisations;
        let mut start = 0;
        while start < total {
            let end = start.saturating_add(block).min(total);
            let results = self.run_counted((start..end).collect(), &run, &done, total, progress);
            for (k, r) in results.into_iter().enumerate() {
                fold(&mut accumulator, start + k, r);
            }
            start = end;
        }
        accumulator
    }

    fn run_indices<T, F>(
        &self,
        indices: Vec<usize>,
        run: F,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Vec<T>
    where
        T: Send,
        F: Fn(usize, &mut Xoshiro256PlusPlus) -> T + Sync,
    {
        let total = indices.len();
        self.run_counted(indices, &run, &AtomicUsize::new(0), total, progress)
    }

    /// Runs `indices` in parallel, each with its own generator, counting them in `done` and
    /// telling `progress(done, total)`; results in the order of `indices`.
    fn run_counted<T, F>(
        &self,
        indices: Vec<usize>,
        run: &F,
        done: &AtomicUsize,
        total: usize,
        progress: Option<&(dyn Fn(usize, usize) + Sync)>,
    ) -> Vec<T>
    where
        T: Send,
        F: Fn(usize, &mut Xoshiro256PlusPlus) -> T + Sync,
    {
        #[cfg(feature = "parallel")]
        let indices = indices.into_par_iter();
        #[cfg(not(feature = "parallel"))]
        let indices = indices.into_iter();
        indices
            .map(|i| {
                let mut rng = realisation_rng(self.seed, i as u64);
                let out = run(i, &mut rng);
                let d = done.fetch_add(1, Ordering::Relaxed) + 1;
                if let Some(p) = progress {
                    p(d, total);
                }
                out
            })
            .collect()
    }
}
