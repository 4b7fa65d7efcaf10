//! Wall time of the fastest of several runs, as the bench command reports it.

use std::time::Instant;

/// The shortest of `n` timed runs of `f`, s.
pub(crate) fn best_of<T>(n: usize, mut f: impl FnMut() -> T) -> f64 {
    (0..n)
        .map(|_| {
            let t = Instant::now();
            std::hint::black_box(f());
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}
