//! A non-stationary sea: a Markov chain switching between stationary sea states (p1 §1.5.3).

use crate::{Stay, Superposition, SynthError};
use pararoll_numeric::{count_within, positive};

/// η(t) that follows the sea state of a simulated [`crate::SeaStateChain`] path, each state
/// with its own [`Superposition`], t in s, η in m.
///
/// A switch never makes the elevation jump: over a blend window of length T_b after each
/// switch, η = (w η_new + (1 − w) η_old)/√(w² + (1 − w)²) with w rising from 0 to 1 as a raised
/// cosine. Both records run continuously in time, so η is continuous; the normalisation keeps
/// the variance of two independent equal-variance states constant through the blend, and
/// moves it smoothly between unequal ones.
#[derive(Debug, Clone)]
pub struct NonStationarySea {
    regimes: Vec<Superposition>,
    path: Vec<Stay>,
    blend_s: f64,
}

impl NonStationarySea {
    /// The sea of `regimes` (one per chain state) along `path`, blended over `blend_s`.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] for an empty path, a path naming a state without a regime,
    /// a path not starting at 0 or not increasing in time, or `blend_s` not finite and > 0.
    pub fn new(
        regimes: Vec<Superposition>,
        path: Vec<Stay>,
        blend_s: f64,
    ) -> Result<Self, SynthError> {
        let blend_s = positive("blend_s", blend_s)?;
        let bad = |value: f64, allowed| SynthError::OutOfRange {
            name: "path",
            value,
            allowed,
        };
        match path.first() {
            Some(first) if first.start_s == 0.0 => {}
            _ => return Err(bad(0.0, "a path whose first stay starts at t = 0")),
        }
        for (i, stay) in path.iter().enumerate() {
            count_within(
                "path",
                stay.state,
                ..regimes.len(),
                "states with a regime each",
            )?;
            if i > 0 && !(stay.start_s > path[i - 1].start_s) {
                return Err(bad(stay.start_s, "stays in increasing time order"));
            }
        }
        Ok(Self {
            regimes,
            path,
            blend_s,
        })
    }

    /// η(t), m, for t ≥ 0.
    pub fn elevation_m(&self, t_s: f64) -> f64 {
        let i = self.path.partition_point(|s| s.start_s <= t_s).max(1) - 1;
        let current = self.regimes[self.path[i].state].elevation_m(t_s);
        let since = t_s - self.path[i].start_s;
        if i == 0 || since >= self.blend_s {
            return current;
        }
        let previous = self.regimes[self.path[i - 1].state].elevation_m(t_s);
        let w = 0.5 - 0.5 * (std::f64::consts::PI * since / self.blend_s).cos();
        (w * current + (1.0 - w) * previous) / (w * w + (1.0 - w) * (1.0 - w)).sqrt()
    }

    /// η on t = j·dt, j = 0…n−1.
    ///
    /// # Errors
    /// [`SynthError::OutOfRange`] unless `dt_s` is finite and > 0.
    pub fn sample_uniform(&self, dt_s: f64, n: usize) -> Result<Vec<f64>, SynthError> {
        let dt = positive("dt_s", dt_s)?;
        Ok((0..n).map(|j| self.elevation_m(j as f64 * dt)).collect())
    }
}
