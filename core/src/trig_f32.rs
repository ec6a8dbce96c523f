//! `sin_cos` in single precision, for `f32` firmware and the `F32x8` lanes:
//! `f32` arithmetic only (a Cortex-M4F has an `f32` FPU and emulates `f64`),
//! branch-free on the argument's quadrant, the same shape as the `f64`
//! kernel of [`crate::trig`].
//!
//! - Reduction, `x = k pi/2 + r` with `k = round(x 2/pi)`: Cody–Waite in
//!   three parts of pi/2 (Cephes `sinf`'s, doubled: the first has 8
//!   significant bits, so `k * PIO2_1` is exact for `|k| < 2^16`), for
//!   `|x| <= 8192`, Cephes' bound for this reduction.
//! - Kernels: Cephes' minimax polynomials for `sin` and `cos` on
//!   `[-pi/4, pi/4]` (degree 7 and 8).
//! - Quadrant: `k mod 4` swaps and negates the two results with integer
//!   masks on their bits, as in the `f64` kernel.
//! - Written once over [`TrigOps`]: one `f32`, or the `f32x8` of the
//!   `F32x8` lanes, each lane through the same operations.
//! - Beyond 8192, infinities and NaN: `libm::sincosf` (which computes in
//!   `f64`, slow on an `f32`-only FPU but never reached by joint angles).
//! - Where the target has FMA ([`crate::trig_ops::FUSED_F32`]) each product
//!   that feeds a sum is rounded once with it (`TrigOps::mul_add`): the
//!   reduction keeps more of `k pi/2`, and the bound below holds for both
//!   forms (CI runs the tests in both builds).
//!
//! The tests measure the error against the correctly rounded value over
//! millions of arguments (README, Embedding, states the bound).

use crate::trig_ops::TrigOps;

/// `|x|` at or below this takes the three-part reduction.
const FAST_BOUND: f32 = 8192.0;

/// `1.5 * 2^23`: adding it rounds a `|v| < 2^22` to an integer, kept in the
/// low bits of the sum.
const ROUND: f32 = 12_582_912.0;

const FRAC_2_PI: f32 = core::f32::consts::FRAC_2_PI;

// pi/2 = PIO2_1 + PIO2_2 + PIO2_3 (Cephes sinf's DP1..DP3, doubled).
const PIO2_1: f32 = 1.570_312_5;
const PIO2_2: f32 = 4.837_513e-4;
const PIO2_3: f32 = 7.549_79e-8;

// Cephes sinf: sin(x) ~ x + x^3 (S1 + x^2 (S2 + x^2 S3)) on [-pi/4, pi/4].
const S1: f32 = -1.666_665_5e-1;
const S2: f32 = 8.332_161e-3;
const S3: f32 = -1.951_529_6e-4;

// Cephes cosf: cos(x) ~ 1 - x^2/2 + x^4 (C1 + x^2 (C2 + x^2 C3)).
const C1: f32 = 4.166_664_6e-2;
const C2: f32 = -1.388_731_6e-3;
const C3: f32 = 2.443_315_7e-5;

/// `(sin x, cos x)` in single precision.
#[inline(always)]
pub fn sin_cos(x: f32) -> (f32, f32) {
    let ([s], [c]) = sin_cos_n([x]);
    (s, c)
}

/// `sin_cos` of `N` angles at once, lane by lane, bit-identical to `N` calls
/// of [`sin_cos`]: the short path of every lane without a branch (so that
/// the compiler keeps the lanes in SIMD registers), then, only if some lane
/// is out of its range, `libm::sincosf` for that lane.
#[inline(always)]
pub fn sin_cos_n<const N: usize>(x: [f32; N]) -> ([f32; N], [f32; N]) {
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    if short_path_n(&x, &mut sin, &mut cos) != 0 {
        slow_lanes_n(&x, &mut sin, &mut cos);
    }
    (sin, cos)
}

/// After [`short_path_n`] reported a slow lane: `libm::sincosf` for the
/// lanes out of the short reduction's range, the others kept.
#[inline(always)]
pub fn slow_lanes_n<const N: usize>(x: &[f32; N], sin: &mut [f32; N], cos: &mut [f32; N]) {
    for ((&x, s), c) in x.iter().zip(sin.iter_mut()).zip(cos.iter_mut()) {
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(x.abs() <= FAST_BOUND) {
            (*s, *c) = far_sin_cos(x);
        }
    }
}

/// The short path of [`sin_cos_n`] alone, every lane without a branch:
/// writes `sin` and `cos` and returns `slow`; they are [`sin_cos`]'s
/// results in every lane when `slow` is 0 (when it is not, some lane is out of
/// the short reduction's range and its results are not to be used).
#[inline(always)]
pub fn short_path_n<const N: usize>(x: &[f32; N], sin: &mut [f32; N], cos: &mut [f32; N]) -> u32 {
    let mut slow = 0u32;
    for ((&x, s), c) in x.iter().zip(sin.iter_mut()).zip(cos.iter_mut()) {
        let far;
        (*s, *c, far) = short_path(x);
        slow |= u32::from(far);
    }
    slow
}

/// [`short_path_n`] of one number or of a SIMD vector of them: `(sin, cos,
/// slow)`, `slow` (a mask for lanes) set where the angle needs the slow
/// path (its `sin` and `cos` are not to be used: [`slow_lanes_n`] mends
/// them).
#[inline(always)]
pub fn short_path<T: TrigOps<Scalar = f32>>(x: T) -> (T, T, T::Mask) {
    let c = T::splat;
    // (`a.mul_add(b, c)` is `a * b + c` and `a.neg_mul_add(b, c)` is
    // `c - a * b`: rounded once where `f32` fuses, `TrigOps::mul_add`.)
    let shifted = x.mul_add(c(FRAC_2_PI), c(ROUND));
    let k = shifted - c(ROUND);
    let quadrant = shifted.to_bits();
    let r = k.neg_mul_add(c(PIO2_3), k.neg_mul_add(c(PIO2_2), k.neg_mul_add(c(PIO2_1), x)));
    let far = x.abs().not_le(c(FAST_BOUND));
    let (sin, cos) = finish(r, quadrant);
    (sin, cos, far)
}

/// Out of the short reduction's range, infinities and NaN.
#[cold]
#[inline(never)]
fn far_sin_cos(x: f32) -> (f32, f32) {
    libm::sincosf(x)
}

/// `(sin x, cos x)` from `x = k pi/2 + r`, `quadrant = k mod 4` in the low
/// bits.
#[inline(always)]
fn finish<T: TrigOps<Scalar = f32>>(r: T, quadrant: T::Bits) -> (T, T) {
    let c = T::splat;
    let z = r * r;
    let s = (r * z).mul_add(z.mul_add(z.mul_add(c(S3), c(S2)), c(S1)), r);
    // sin r has the sign of r on [-pi/4, pi/4]; the sum above loses it only
    // for r = -0 (-0 + 0 = +0), where this puts it back.
    let s = T::from_bits(s.to_bits() | (r.to_bits() & T::splat_bits(0x8000_0000)));
    let cos =
        (z * z).mul_add(z.mul_add(z.mul_add(c(C3), c(C2)), c(C1)), c(0.5).neg_mul_add(z, c(1.0)));
    // Quadrant k mod 4: (s, c), (c, -s), (-s, -c), (-c, s).
    let (one, two) = (T::splat_bits(1), T::splat_bits(2));
    let swap = T::wrapping_sub(T::splat_bits(0), quadrant & one);
    let (s_bits, c_bits) = (s.to_bits(), cos.to_bits());
    let first = (s_bits & !swap) | (c_bits & swap);
    let second = (c_bits & !swap) | (s_bits & swap);
    let sin_sign = T::shl(quadrant & two, 30);
    let cos_sign = T::shl(T::wrapping_add(quadrant, one) & two, 30);
    (T::from_bits(first ^ sin_sign), T::from_bits(second ^ cos_sign))
}
