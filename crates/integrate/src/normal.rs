//! Standard normal draws by the ziggurat method (Marsaglia & Tsang 2000, 256 layers, with
//! Doornik's 2005 use of separate bits for the layer, the sign and the uniform), one path at
//! a time or W paths in SIMD lanes. The lane version takes the common case (about 99.3 % of
//! draws: inside a layer's rectangle) for all lanes at once and sends the rare wedge or tail
//! draw of a lane to the one-path code with that lane's own stream, so every lane gives
//! exactly the numbers of its path drawn alone, at any lane width.

use std::sync::LazyLock;

use crate::path_rng::{LaneRng, PathRng};

/// Layers of the ziggurat.
const LAYERS: usize = 256;
/// Start of the tail, the right edge of the base layer (for 256 layers).
const TAIL_START: f64 = 3.654_152_885_361_009;
/// Area of every layer (base layer with its tail included), for the unnormalised density
/// exp(−x²/2).
const LAYER_AREA: f64 = 4.928_673_233_99e-3;

/// The layer edges and the densities at them.
#[derive(Debug)]
struct Tables {
    /// Right edges x_i, decreasing; x_0 = area / f(r) (the base layer's rectangle width),
    /// x_1 = r, x_256 = 0.
    x: [f64; LAYERS + 1],
    /// f(x_i) = exp(−x_i²/2).
    f: [f64; LAYERS + 1],
    /// x_{i+1} / x_i: a uniform u below it lands inside layer i's inner rectangle.
    inner: [f64; LAYERS],
}

fn density(x: f64) -> f64 {
    (-0.5 * x * x).exp()
}

static TABLES: LazyLock<Tables> = LazyLock::new(|| {
    let mut x = [0.0; LAYERS + 1];
    x[0] = LAYER_AREA / density(TAIL_START);
    x[1] = TAIL_START;
    for i in 1..LAYERS - 1 {
        x[i + 1] = (-2.0 * (LAYER_AREA / x[i] + density(x[i])).ln()).sqrt();
    }
    x[LAYERS] = 0.0;
    let f = x.map(density);
    let inner = std::array::from_fn(|i| x[i + 1] / x[i]);
    Tables { x, f, inner }
});

/// A draw's 64 bits split: layer (bits 0–7), sign (bit 8) as an f64 sign mask, and a uniform
/// in [0, 1) from bits 12–63.
#[inline(always)]
fn split(bits: u64) -> (usize, u64, f64) {
    let layer = (bits & 0xff) as usize;
    let sign = (bits & 0x100) << 55;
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
            let layer = (bits[l] & 0xff) as usize;
            width[l] = self.t.x[layer];
            inner[l] = self.t.inner[layer];
        }
        let mut z = [0.0; W];
        let mut outside = [false; W];
        for l in 0..W {
            let u = unit(bits[l]);
            let sign = (bits[l] & 0x100) << 55;
            z[l] = signed(u * width[l], sign);
            outside[l] = !(u < inner[l]);
        }
        if outside.contains(&true) {
            self.fix_lanes(&bits, &mut z, rng);
        }
        z
    }

    /// The lanes whose draw fell outside its layer's rectangle, each redone alone.
    #[cold]
    #[inline(never)]
    fn fix_lanes<const W: usize>(&self, bits: &[u64; W], z: &mut [f64; W], rng: &mut LaneRng<W>) {
        for l in 0..W {
            let (layer, _, u) = split(bits[l]);
            if !(u < self.t.inner[layer]) {
                let mut path = rng.lane(l);
                z[l] = self.outside_rectangle(bits[l], &mut path);
                rng.set_lane(l, &path);
            }
        }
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
                return signed(TAIL_START + tail_excess(rng), sign);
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
        TAIL_START + tail_excess(rng)
    }

    /// Where the tail starts (r).
    pub fn tail_start(&self) -> f64 {
        TAIL_START
    }
}

/// x − r for x drawn from the normal density restricted to x > r.
fn tail_excess(rng: &mut PathRng) -> f64 {
    loop {
        let x = -open_unit(rng.next_word()).ln() / TAIL_START;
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
    fn layers_have_equal_area_and_close_at_the_top() {
        let t = &*TABLES;
        // The top layer (x_255 to 0, density f(x_255) to 1) has the common area.
        let top = t.x[LAYERS - 1] * (1.0 - t.f[LAYERS - 1]);
        assert!(
            (top / LAYER_AREA - 1.0).abs() < 1e-9,
            "top layer area {top}"
        );
        for i in 1..LAYERS {
            assert!(t.x[i] < t.x[i - 1] && t.x[i] > 0.0, "edge {i}");
            let area = t.x[i] * (t.f[i + 1] - t.f[i]);
            assert!(
                (area / LAYER_AREA - 1.0).abs() < 1e-9,
                "layer {i} area {area}"
            );
        }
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
