//! Standard normal draws by the ziggurat method (Marsaglia & Tsang 2000, with Doornik's 2005
//! use of separate bits for the layer, the sign and the uniform), one path at a time or W
//! paths in SIMD lanes. 1024 layers, whose tail start r is solved for when the tables are
//! built (for 256 layers the same solver gives Marsaglia & Tsang's r = 3.6541528853610088,
//! tested), so that 99.6 % of draws fall inside a layer's rectangle. The lane version takes
//! that common case for all lanes at once and sends the rare wedge or tail
//! draw of a lane to the one-path code with that lane's own stream, so every lane gives
//! exactly the numbers of its path drawn alone, at any lane width.

use std::sync::LazyLock;

use crate::path_rng::{LaneRng, PathRng};

/// Layers of the ziggurat (a power of two: the layer is the low bits of a draw).
const LAYERS: usize = 1024;

/// The layer edges and the densities at them.
#[derive(Debug)]
struct Tables {
    /// Where the tail starts, r (the right edge of the base layer's rectangle part).
    r: f64,
    /// Right edges x_i, decreasing; x_0 = area / f(r) (the base layer's rectangle width),
    /// x_1 = r, x_LAYERS = 0.
    x: [f64; LAYERS + 1],
    /// f(x_i) = exp(−x_i²/2).
    f: [f64; LAYERS + 1],
    /// x_{i+1} / x_i: a uniform u below it lands inside layer i's inner rectangle.
    inner: [f64; LAYERS],
}

fn density(x: f64) -> f64 {
    (-0.5 * x * x).exp()
}

/// ∫_r^∞ exp(−x²/2) dx for r ≥ 1, by the continued fraction of Mills' ratio
/// (exp(−r²/2) / (r + 1/(r + 2/(r + 3/(r + …))))), evaluated from 400 terms back.
fn tail_area(r: f64) -> f64 {
    let mut d = r;
    for k in (1..=400).rev() {
        d = r + k as f64 / d;
    }
    density(r) / d
}

/// The layer area v(r) of a ziggurat whose tail starts at r: the base layer's rectangle
/// r·f(r) plus the tail.
fn layer_area(r: f64) -> f64 {
    r * density(r) + tail_area(r)
}

/// The right edges of `layers` layers of area v(r) from x_1 = r upwards; `None` when they reach
/// the top (density 1) before the last layer (r too small).
fn edges(r: f64, layers: usize) -> Option<Vec<f64>> {
    let v = layer_area(r);
    let mut x = vec![0.0; layers + 1];
    x[0] = v / density(r);
    x[1] = r;
    for i in 1..layers - 1 {
        let f_next = v / x[i] + density(x[i]);
        if f_next >= 1.0 {
            return None;
        }
        x[i + 1] = (-2.0 * f_next.ln()).sqrt();
    }
    Some(x)
}

/// The tail start r of a ziggurat of `layers` equal layers: the r whose layers close exactly
/// at the top (the last layer, from x_{n−1} to 0, has the common area), by bisection.
fn solve_tail_start(layers: usize) -> f64 {
    // Too small an r makes the layers too fat: they reach the top early, or leave a top
    // layer smaller than the rest.
    let closes_early = |r: f64| match edges(r, layers) {
        None => true,
        Some(x) => {
            let top = x[layers - 1];
            top * (1.0 - density(top)) < layer_area(r)
        }
    };
    let (mut lo, mut hi) = (1.0, 8.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if closes_early(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

static TABLES: LazyLock<Tables> = LazyLock::new(|| {
    let r = solve_tail_start(LAYERS);
    let found = edges(r, LAYERS).unwrap_or_else(|| vec![0.0; LAYERS + 1]);
    let mut x = [0.0; LAYERS + 1];
    x.copy_from_slice(&found);
    x[LAYERS] = 0.0;
    let f = x.map(density);
    let inner = std::array::from_fn(|i| x[i + 1] / x[i]);
    Tables { r, x, f, inner }
});

/// A draw's 64 bits split: layer (bits 0–9), sign (bit 10) as an f64 sign mask, and a uniform
/// in [0, 1) from bits 12–63.
#[inline(always)]
fn split(bits: u64) -> (usize, u64, f64) {
    let layer = (bits as usize) & (LAYERS - 1);
    let sign = (bits & (LAYERS as u64)) << (63 - LAYERS.trailing_zeros());
    (layer, sign, unit(bits))
}

/// A uniform in [0, 1) from the top 52 bits.
#[inline(always)]
fn unit(bits: u64) -> f64 {
    f64::from_bits(0x3ff0_0000_0000_0000 | (bits >> 12)) - 1.0
}

/// A uniform in (0, 1) from the top 53 bits.
#[inline(always)]
fn open_unit(bits: u64) -> f64 {
    ((bits >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

#[inline(always)]
fn signed(x: f64, sign: u64) -> f64 {
    f64::from_bits(x.to_bits() ^ sign)
}

/// The standard normal sampler (mean 0, variance 1). A handle on tables built once per process.
#[derive(Debug, Clone, Copy)]
pub struct Ziggurat {
    t: &'static Tables,
}

impl Default for Ziggurat {
    fn default() -> Self {
        Self::new()
    }
}

impl Ziggurat {
    /// The sampler (its tables are computed on first use).
    pub fn new() -> Self {
        Self { t: &TABLES }
    }

    /// One standard normal draw from `rng`.
    #[inline]
    pub fn sample(&self, rng: &mut PathRng) -> f64 {
        let bits = rng.next_word();
        let (layer, sign, u) = split(bits);
        if u < self.t.inner[layer] {
            return signed(u * self.t.x[layer], sign);
        }
        self.outside_rectangle(bits, rng)
    }

    /// One standard normal draw in each lane, lane l from its own stream: lane l gives the
    /// number [`Ziggurat::sample`] gives from [`LaneRng::lane`]`(l)`, and leaves its stream
    /// where that call would.
    #[inline(always)]
    pub fn sample_lanes<const W: usize>(&self, rng: &mut LaneRng<W>) -> [f64; W] {
        let bits = rng.next_words();
        // The table lookups first (scalar loads), then the arithmetic on whole vectors.
        let mut width = [0.0; W];
        let mut inner = [0.0; W];
        for l in 0..W {
            let layer = (bits[l] as usize) & (LAYERS - 1);
            width[l] = self.t.x[layer];
            inner[l] = self.t.inner[layer];
        }
        let mut z = [0.0; W];
        let mut outside = [false; W];
        for l in 0..W {
            let u = unit(bits[l]);
            let (_, sign, _) = split(bits[l]);
            z[l] = signed(u * width[l], sign);
            outside[l] = !(u < inner[l]);
        }
        if outside.contains(&true) {
            // By value, not by reference: the lanes' state and draws stay in registers on
            // the hot path, and only this rare call spills them.
            let (fixed, state) = self.fix_lanes(bits, z, rng.s);
            rng.s = state;
            return fixed;
        }
        z
    }

    /// The lanes whose draw fell outside its layer's rectangle, each redone alone from its
    /// own stream; returns the draws and the streams' new state.
    #[cold]
    #[inline(never)]
    fn fix_lanes<const W: usize>(
        &self,
        bits: [u64; W],
        mut z: [f64; W],
        state: [[u64; W]; 4],
    ) -> ([f64; W], [[u64; W]; 4]) {
        let mut rng = LaneRng { s: state };
        for l in 0..W {
            let (layer, _, u) = split(bits[l]);
            if !(u < self.t.inner[layer]) {
                let mut path = rng.lane(l);
                z[l] = self.outside_rectangle(bits[l], &mut path);
                rng.set_lane(l, &path);
            }
        }
        (z, rng.s)
    }

    /// The rest of a draw whose bits fell outside the rectangle of their layer: the wedge
    /// test, or the tail beyond r for the base layer; a rejected wedge starts a new draw.
    #[cold]
    fn outside_rectangle(&self, mut bits: u64, rng: &mut PathRng) -> f64 {
        let t = self.t;
        loop {
            let (layer, sign, u) = split(bits);
            if u < t.inner[layer] {
                return signed(u * t.x[layer], sign);
            }
            if layer == 0 {
                return signed(t.r + tail_excess(t.r, rng), sign);
            }
            let x = u * t.x[layer];
            let height = t.f[layer] + unit(rng.next_word()) * (t.f[layer + 1] - t.f[layer]);
            if height < density(x) {
                return signed(x, sign);
            }
            bits = rng.next_word();
        }
    }

    /// A draw from the normal tail beyond r = 3.654 (the base layer's overflow), by
    /// Marsaglia's exponential rejection; exposed for testing the tail to 6σ.
    pub fn sample_tail(&self, rng: &mut PathRng) -> f64 {
        self.t.r + tail_excess(self.t.r, rng)
    }

    /// Where the tail starts (r).
    pub fn tail_start(&self) -> f64 {
        self.t.r
    }
}

/// x − r for x drawn from the normal density restricted to x > r.
fn tail_excess(r: f64, rng: &mut PathRng) -> f64 {
    loop {
        let x = -open_unit(rng.next_word()).ln() / r;
        let y = -open_unit(rng.next_word()).ln();
        if y + y >= x * x {
            return x;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn the_solver_gives_marsaglia_and_tsangs_256_layer_constants() {
        // Marsaglia & Tsang (2000), J. Stat. Software 5(8): r = 3.6541528853610088,
        // v = 4.92867323399e-3 for 256 layers.
        let r = solve_tail_start(256);
        assert!((r - 3.654_152_885_361_009).abs() < 1e-12, "r = {r}");
        let v = layer_area(r);
        assert!((v - 4.928_673_233_99e-3).abs() < 1e-13, "v = {v}");
    }

    #[test]
    fn layers_have_equal_area_and_close_at_the_top() {
        let t = &*TABLES;
        let v = layer_area(t.r);
        // The base layer: its rectangle x_0 f(r) holds the whole area v.
        assert!((t.x[0] * t.f[1] / v - 1.0).abs() < 1e-12);
        for i in 1..LAYERS {
            assert!(t.x[i] < t.x[i - 1] && t.x[i] > 0.0, "edge {i}");
            // Layer i spans heights f(x_i) to f(x_{i+1}); f(x_LAYERS) = 1 at the top.
            let area = t.x[i] * (t.f[i + 1] - t.f[i]);
            assert!((area / v - 1.0).abs() < 1e-9, "layer {i} area {area}");
        }
        let inside = t.inner.iter().sum::<f64>() / LAYERS as f64;
        assert!(
            inside > 0.995,
            "{inside} of the draws inside the rectangles"
        );
    }

    proptest! {
        /// Every lane equals its path drawn alone, at lane widths 1, 4, 8 and 16, over runs
        /// long enough to pass through wedges and the tail.
        #[test]
        fn lanes_equal_the_one_path_draws(seed in any::<u64>()) {
            fn check<const W: usize>(seed: u64) -> Result<(), TestCaseError> {
                let z = Ziggurat::new();
                let paths: [PathRng; W] = std::array::from_fn(|l| PathRng::new(seed, l as u64));
                let mut alone = paths.clone();
                let mut lanes = LaneRng::from_paths(&paths);
                for _ in 0..2000 {
                    let drawn = z.sample_lanes(&mut lanes);
                    for l in 0..W {
                        prop_assert_eq!(drawn[l].to_bits(), z.sample(&mut alone[l]).to_bits());
                    }
                }
                for l in 0..W {
                    prop_assert_eq!(lanes.lane(l), alone[l].clone());
                }
                Ok(())
            }
            check::<1>(seed)?;
            check::<4>(seed)?;
            check::<8>(seed)?;
            check::<16>(seed)?;
        }
    }
}
