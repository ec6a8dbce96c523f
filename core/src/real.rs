//! [`Real`]: the numbers the generic solver and generated code compute
//! with (`f64`, `f32`, and SIMD lanes of several states,
//! [`crate::lanes`]), as opposed to the symbolic scalar that codegen traces
//! the same algorithms on.

use crate::trig_ops::TrigOps;
use crate::Scalar;
use nalgebra::SMatrix;

/// A number type robot dynamics run on: [`Scalar`]'s ring operations, model
/// constants ([`Scalar::constant`], rounded for `f32`) and `sin_cos`, and
/// the batched `sin_cos` that generated code calls once per function.
///
/// `f64` (the default everywhere), `f32` (single-precision FPUs) and the
/// lanes [`crate::lanes::F64x4`], [`crate::lanes::F32x8`], which hold 4 or
/// 8 states and compute each lane exactly as the scalar type would.
pub trait Real: Scalar + Default + Send + Sync {
    /// The scalar type of one lane (`f64` for `f64` and `F64x4`).
    type Lane: Real;

    /// States in one value: 1 for `f64` and `f32`, 4 for `F64x4`, 8 for
    /// `F32x8`.
    const LANES: usize;

    /// A value from its lanes, `lane(i)` for `i` in `0..LANES`.
    fn from_lanes(lane: impl FnMut(usize) -> Self::Lane) -> Self;

    /// Lane `i` (zero for `i >= LANES`).
    fn lane(self, i: usize) -> Self::Lane;

    /// Up to `LANES` matrices of lane values packed into one matrix of
    /// `Self`, lane `l` from `states[l]` (zero where there is none).
    #[inline(always)]
    fn pack<const R: usize, const C: usize>(
        states: &[SMatrix<Self::Lane, R, C>],
    ) -> SMatrix<Self, R, C> {
        let mut packed = SMatrix::<Self, R, C>::zeros();
        for (entry, value) in packed.iter_mut().enumerate() {
            *value = Self::from_lanes(|lane| {
                states.get(lane).and_then(|s| s.as_slice().get(entry)).copied().unwrap_or_default()
            });
        }
        packed
    }

    /// The lanes of `packed` into `out[0]`, `out[1]`, ... (as many as
    /// `out` holds, at most `LANES`).
    #[inline(always)]
    fn unpack<const R: usize, const C: usize>(
        packed: &SMatrix<Self, R, C>,
        out: &mut [SMatrix<Self::Lane, R, C>],
    ) {
        for (lane, state) in out.iter_mut().enumerate().take(Self::LANES) {
            *state = packed.map(|value| value.lane(lane));
        }
    }

    /// `self + x * y`, which generated code writes for a product that feeds
    /// a sum (with [`Real::minus_product`], [`Real::product_plus`] and
    /// [`Real::product_minus`] for the other places of the product and
    /// sign): rounded once (fused) for `f32` and [`crate::lanes::F32x8`]
    /// where the target has FMA ([`crate::trig_ops::FUSED_F32`]); otherwise
    /// the product and the sum as written here, each rounded: always for
    /// `f64` and [`crate::lanes::F64x4`], whose results and machine code
    /// are those of the two operations in every build.
    #[inline(always)]
    fn plus_product(self, x: Self, y: Self) -> Self {
        self + x * y
    }

    /// `self - x * y`, fused as [`Real::plus_product`] is.
    #[inline(always)]
    fn minus_product(self, x: Self, y: Self) -> Self {
        self - x * y
    }

    /// `self * y + c`, fused as [`Real::plus_product`] is.
    #[inline(always)]
    fn product_plus(self, y: Self, c: Self) -> Self {
        self * y + c
    }

    /// `self * y - c`, fused as [`Real::plus_product`] is.
    #[inline(always)]
    fn product_minus(self, y: Self, c: Self) -> Self {
        self * y - c
    }

    /// `(sin, cos)` of `N` values at once (each lane as
    /// [`Scalar::sin_cos`] would give it, bit for bit).
    #[inline(always)]
    fn sin_cos_n<const N: usize>(x: [Self; N]) -> ([Self; N], [Self; N]) {
        let mut sin = [Self::default(); N];
        let mut cos = [Self::default(); N];
        for ((x, s), c) in x.iter().zip(sin.iter_mut()).zip(cos.iter_mut()) {
            (*s, *c) = x.sin_cos();
        }
        (sin, cos)
    }
}

/// The lane functions of a scalar type: one lane, itself.
macro_rules! single_lane {
    () => {
        #[inline(always)]
        fn from_lanes(mut lane: impl FnMut(usize) -> Self) -> Self {
            lane(0)
        }

        #[inline(always)]
        fn lane(self, i: usize) -> Self {
            if i == 0 {
                self
            } else {
                0.0
            }
        }
    };
}

impl Real for f64 {
    type Lane = f64;
    const LANES: usize = 1;

    single_lane!();

    /// [`crate::trig::sin_cos_n`] in register-wide chunks, so that callers
    /// need not pad: with AVX four angles at a time, the rest as a pair or a
    /// padded four; without it (SSE2) two at a time, an odd last one padded.
    /// (LLVM keeps the lanes of an odd-length array scalar, and splits a
    /// longer one into pairs.)
    #[inline(always)]
    fn sin_cos_n<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
        if cfg!(target_feature = "avx") {
            return sin_cos_in_chunks::<N, 4>(x);
        }
        if N.is_multiple_of(2) {
            return crate::trig::sin_cos_n(x);
        }
        sin_cos_in_chunks::<N, 2>(x)
    }
}

/// `(sin, cos)` of the up to `P` angles `x` into `sin` and `cos`, padded
/// with zeros to one [`crate::trig::sin_cos_n`] call of `P`.
#[inline(always)]
fn padded_sin_cos<const P: usize>(x: &[f64], sin: &mut [f64], cos: &mut [f64]) {
    let mut padded = [0.0; P];
    padded.iter_mut().zip(x).for_each(|(p, x)| *p = *x);
    let (s, c) = crate::trig::sin_cos_n(padded);
    sin.iter_mut().zip(s).for_each(|(out, s)| *out = s);
    cos.iter_mut().zip(c).for_each(|(out, c)| *out = c);
}

/// `sin_cos_n` of `x`, `W` angles per [`crate::trig::sin_cos_n`] call; the
/// last `N % W` padded with zeros to a pair when there are at most two,
/// to `W` otherwise.
#[inline(always)]
fn sin_cos_in_chunks<const N: usize, const W: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let (mut sin, mut cos) = ([0.0; N], [0.0; N]);
    let (chunks, rest) = x.as_chunks::<W>();
    let (sin_chunks, sin_rest) = sin.as_chunks_mut::<W>();
    let (cos_chunks, cos_rest) = cos.as_chunks_mut::<W>();
    for ((chunk, s), c) in chunks.iter().zip(sin_chunks).zip(cos_chunks) {
        (*s, *c) = crate::trig::sin_cos_n(*chunk);
    }
    match rest.len() {
        0 => {}
        1 | 2 => padded_sin_cos::<2>(rest, sin_rest, cos_rest),
        _ => padded_sin_cos::<W>(rest, sin_rest, cos_rest),
    }
    (sin, cos)
}

impl Scalar for f32 {
    /// `value` rounded to the nearest `f32`.
    #[inline(always)]
    fn constant(value: f64) -> Self {
        value as f32
    }

    /// [`crate::trig_f32::sin_cos`], in `f32` arithmetic only.
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        crate::trig_f32::sin_cos(self)
    }

    #[inline(always)]
    fn sign(self) -> Self {
        f32::from(u8::from(self > 0.0)) - f32::from(u8::from(self < 0.0))
    }

    #[inline(always)]
    fn sin_cos_pair(a: Self, b: Self) -> [(Self, Self); 2] {
        let ([sin_a, sin_b], [cos_a, cos_b]) = crate::trig_f32::sin_cos_n([a, b]);
        [(sin_a, cos_a), (sin_b, cos_b)]
    }
}

impl Real for f32 {
    type Lane = f32;
    const LANES: usize = 1;

    single_lane!();

    /// Fused where `f32` fuses ([`crate::trig_ops::FUSED_F32`]), with the
    /// same [`TrigOps`] operations as [`crate::lanes::F32x8`]; the same for
    /// the three below.
    #[inline(always)]
    fn plus_product(self, x: Self, y: Self) -> Self {
        TrigOps::mul_add(x, y, self)
    }

    #[inline(always)]
    fn minus_product(self, x: Self, y: Self) -> Self {
        TrigOps::neg_mul_add(x, y, self)
    }

    #[inline(always)]
    fn product_plus(self, y: Self, c: Self) -> Self {
        TrigOps::mul_add(self, y, c)
    }

    #[inline(always)]
    fn product_minus(self, y: Self, c: Self) -> Self {
        TrigOps::mul_sub(self, y, c)
    }

    #[inline(always)]
    fn sin_cos_n<const N: usize>(x: [f32; N]) -> ([f32; N], [f32; N]) {
        crate::trig_f32::sin_cos_n(x)
    }
}

#[cfg(test)]
mod tests {
    //! Both chunkings of the `f64` `sin_cos_n` (four angles at a time, which
    //! AVX builds take, and pairs), on every target: each angle's result is
    //! the scalar `sin_cos`, bit for bit, for every count and with an angle
    //! on the slow path.

    use super::sin_cos_in_chunks;
    use crate::trig::sin_cos;

    fn check<const N: usize>(x: [f64; N]) {
        for (name, (sin, cos)) in
            [("4", sin_cos_in_chunks::<N, 4>(x)), ("2", sin_cos_in_chunks::<N, 2>(x))]
        {
            for (i, &x) in x.iter().enumerate() {
                let (s, c) = sin_cos(x);
                assert_eq!(
                    (sin[i].to_bits(), cos[i].to_bits()),
                    (s.to_bits(), c.to_bits()),
                    "chunks of {name}, {N} angles, angle {i} = {x:e}"
                );
            }
        }
    }

    #[test]
    fn every_chunking_gives_the_scalar_sin_cos() {
        // 1e7 and 3 pi/2 take the slow path.
        let angles = [0.3, -2.9, 1e7, 1.1, 3.0 * core::f64::consts::FRAC_PI_2, -0.7, 2.2];
        for start in 0..angles.len() {
            let at = |i: usize| angles[(start + i) % angles.len()];
            check::<1>(core::array::from_fn(at));
            check::<2>(core::array::from_fn(at));
            check::<3>(core::array::from_fn(at));
            check::<4>(core::array::from_fn(at));
            check::<5>(core::array::from_fn(at));
            check::<6>(core::array::from_fn(at));
            check::<7>(core::array::from_fn(at));
        }
    }
}
