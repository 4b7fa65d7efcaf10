//! The arithmetic in which p2 eqs 18–20 are written once: plain numbers (one path), SIMD
//! vectors (one path per lane) and, with the `closure` feature, polynomials in the state (the
//! Itô drift the moment closure takes). The roll model and its filter are defined once over
//! [`RollAlgebra`], so a change to the model reaches the path SDE, its SIMD lanes and the
//! closure's polynomial SDE by construction.

use pulp::Simd;
use pulp::bytemuck;

/// A number system the roll + filter equations (p2 eqs 18–20) can be evaluated in.
///
/// The model ([`RollModel::acceleration_in`](crate::RollModel::acceleration_in)) and the drift
/// of the roll + filter system are written once with these operations. Every implementation
/// does exactly the operation asked for, in the order asked for (no fused multiply-add), so
/// the one-path step and every SIMD lane give the same bits.
pub trait RollAlgebra {
    /// A value: a number, a vector of lanes, or a polynomial.
    type Value: Clone;

    /// The constant c.
    fn constant(&self, c: f64) -> Self::Value;

    /// a + b.
    fn add(&self, a: &Self::Value, b: &Self::Value) -> Self::Value;

    /// a − b.
    fn sub(&self, a: &Self::Value, b: &Self::Value) -> Self::Value;

    /// a · b.
    fn mul(&self, a: &Self::Value, b: &Self::Value) -> Self::Value;

    /// −a, exactly (the sign flipped).
    fn neg(&self, a: &Self::Value) -> Self::Value;

    /// `f` applied to each number in `v`: the route of tabulated curves (linear
    /// interpolation), which have no closed form in the algebra. An algebra in which a table
    /// cannot be expressed (polynomials) records the attempt, and its user reports it.
    fn map(&self, v: &Self::Value, f: impl Fn(f64) -> f64) -> Self::Value;
}

/// Plain f64 arithmetic: one path.
#[derive(Debug, Clone, Copy, Default)]
pub struct ScalarAlgebra;

impl RollAlgebra for ScalarAlgebra {
    type Value = f64;

    #[inline(always)]
    fn constant(&self, c: f64) -> f64 {
        c
    }

    #[inline(always)]
    fn add(&self, a: &f64, b: &f64) -> f64 {
        a + b
    }

    #[inline(always)]
    fn sub(&self, a: &f64, b: &f64) -> f64 {
        a - b
    }

    #[inline(always)]
    fn mul(&self, a: &f64, b: &f64) -> f64 {
        a * b
    }

    #[inline(always)]
    fn neg(&self, a: &f64) -> f64 {
        -a
    }

    #[inline(always)]
    fn map(&self, v: &f64, f: impl Fn(f64) -> f64) -> f64 {
        f(*v)
    }
}

/// `pulp`'s vectors of the dispatch level `S` (scalar, AVX2, AVX-512): one path per lane,
/// every operation one vector instruction.
#[derive(Debug, Clone, Copy)]
pub struct LaneAlgebra<S: Simd>(pub S);

impl<S: Simd> RollAlgebra for LaneAlgebra<S> {
    type Value = S::f64s;

    #[inline(always)]
    fn constant(&self, c: f64) -> S::f64s {
        self.0.splat_f64s(c)
    }

    #[inline(always)]
    fn add(&self, a: &S::f64s, b: &S::f64s) -> S::f64s {
        self.0.add_f64s(*a, *b)
    }

    #[inline(always)]
    fn sub(&self, a: &S::f64s, b: &S::f64s) -> S::f64s {
        self.0.sub_f64s(*a, *b)
    }

    #[inline(always)]
    fn mul(&self, a: &S::f64s, b: &S::f64s) -> S::f64s {
        self.0.mul_f64s(*a, *b)
    }

    /// The sign bit flipped, as unary minus does (0 − v would differ at ±0).
    #[inline(always)]
    fn neg(&self, a: &S::f64s) -> S::f64s {
        self.0.xor_f64s(*a, self.0.splat_f64s(-0.0))
    }

    #[inline(always)]
    fn map(&self, v: &S::f64s, f: impl Fn(f64) -> f64) -> S::f64s {
        let mut v = *v;
        for x in bytemuck::cast_slice_mut::<S::f64s, f64>(std::slice::from_mut(&mut v)) {
            *x = f(*x);
        }
        v
    }
}

/// Σ_{i<16} c_i yⁱ by Estrin's scheme in any algebra, fully unrolled: pairs c_{2i} + c_{2i+1} y,
/// then pairs of pairs with y², y⁴, y⁸. The same value as Horner's rule to rounding, with a
/// dependency chain of four multiply-adds instead of sixteen: on the hot path of an ensemble
/// the latency of Horner's chain, not the arithmetic, sets the speed. (No closures here: a
/// closure does not inherit the SIMD target features of its caller, and where it is not
/// inlined, as at opt-level 2, each vector operation becomes a call.)
#[inline(always)]
pub(crate) fn estrin16<A: RollAlgebra>(alg: &A, c: &[f64; 16], y: &A::Value) -> A::Value {
    let y2 = alg.mul(y, y);
    let y4 = alg.mul(&y2, &y2);
    let y8 = alg.mul(&y4, &y4);
    let q0 = estrin_quad(alg, &c[0..4], y, &y2);
    let q1 = estrin_quad(alg, &c[4..8], y, &y2);
    let q2 = estrin_quad(alg, &c[8..12], y, &y2);
    let q3 = estrin_quad(alg, &c[12..16], y, &y2);
    alg.add(
        &alg.add(&q0, &alg.mul(&q1, &y4)),
        &alg.mul(&alg.add(&q2, &alg.mul(&q3, &y4)), &y8),
    )
}

/// (c0 + c1 y) + (c2 + c3 y) y² of Estrin's scheme.
#[inline(always)]
fn estrin_quad<A: RollAlgebra>(alg: &A, c: &[f64], y: &A::Value, y2: &A::Value) -> A::Value {
    let low = alg.add(&alg.constant(c[0]), &alg.mul(&alg.constant(c[1]), y));
    let high = alg.add(&alg.constant(c[2]), &alg.mul(&alg.constant(c[3]), y));
    alg.add(&low, &alg.mul(&high, y2))
}

/// Σ_{i<N} c_i yⁱ by Horner's rule from the highest coefficient, starting from 0:
/// (…((0·y + c_{N−1}) y + c_{N−2}) …) y + c_0.
#[inline(always)]
pub(crate) fn horner<A: RollAlgebra>(alg: &A, c: &[f64], y: &A::Value) -> A::Value {
    let mut acc = alg.constant(0.0);
    for &ci in c.iter().rev() {
        acc = alg.add(&alg.mul(&acc, y), &alg.constant(ci));
    }
    acc
}
