//! `sin_cos` for generated code: one shared argument reduction, the two
//! fdlibm kernels, no branch on the argument's quadrant, inlined at every
//! call.
//!
//! - Reduction, `x = k pi/2 + r` with `k = round(x 2/pi)` and `r` carried as
//!   a double-double `hi + lo`, in the Cody–Waite scheme of fdlibm's
//!   `__rem_pio2` (pi/2 split in 33-bit parts, so that every `k * part` is
//!   exact): inline, its first round only (`|x| <= 1024 pi/2`, error at most
//!   `2^-76`); out of line, when `r` is within `2^-12` of a non-zero
//!   multiple of pi/2 (where that error could show) or `|x| <= 2^19 pi/2`,
//!   all three rounds with their rounding errors kept (over 100 good bits of
//!   `r`), and beyond that, for infinities and NaN, `libm::sincos`.
//! - Kernels: fdlibm's `__kernel_sin` and `__kernel_cos` (the minimax
//!   polynomials of degree 13 and 14 on `[-pi/4, pi/4]` that `libm` and
//!   musl use), with the tail `lo`, each under 1 ulp.
//! - Quadrant: `k mod 4` swaps and negates the two results with integer
//!   masks on their bits, so a random angle costs no mispredicted branch
//!   (`libm::sincos` branches on the range and on the quadrant: fast when
//!   the angles repeat, as a branch predictor learns a short input pool,
//!   about twice as slow on angles it cannot predict).
//!
//! - Written once over [`TrigOps`]: one `f64`, or the `f64x4` of the
//!   `F64x4` lanes (one AVX register, or two SSE2 ones), each lane through
//!   the same operations, so a lane's result is bit for bit one call's.
//!
//! The result is within 1 ulp of `libm::sincos` (the tests check that on
//! millions of arguments, special values included) and bit-identical to it
//! for over 99.6 % of joint angles; where the two differ, each is closer to
//! the exact value about half the time (both under 0.72 ulp from it).

use crate::trig_ops::TrigOps;

/// `|x|` at or below this uses the exact Cody–Waite reduction (`|k| <= 2^19`).
const INLINE_BOUND: f64 = 524_288.0 * core::f64::consts::FRAC_PI_2;

/// `1.5 * 2^52`: adding it rounds a `|v| < 2^51` to an integer, kept in the
/// low bits of the sum.
pub(crate) const ROUND: f64 = 6_755_399_441_055_744.0;

const FRAC_2_PI: f64 = core::f64::consts::FRAC_2_PI;

// fdlibm's constants, by their bits (the decimal values in the comments).
// pi/2 = PIO2_1 + PIO2_2 + PIO2_3 + PIO2_3T, the first three with 33
// significant bits each; PIO2_1T = pi/2 - PIO2_1, rounded.
pub(crate) const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000); // 1.57079632673412561417e+00
pub(crate) const PIO2_1T: f64 = f64::from_bits(0x3DD0_B461_1A62_6331); // 6.07710050650619224932e-11
pub(crate) const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000); // 6.07710050630396597660e-11
pub(crate) const PIO2_3: f64 = f64::from_bits(0x3BA3_198A_2E00_0000); // 2.02226624871116645580e-21
pub(crate) const PIO2_3T: f64 = f64::from_bits(0x397B_839A_2520_49C1); // 8.47842766036889956997e-32

// __kernel_sin: sin(x) ~ x + S1 x^3 + ... + S6 x^13 on [-pi/4, pi/4].
const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549); // -1.66666666666666324348e-01
const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6); // 8.33333333332248946124e-03
const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5); // -1.98412698298579493134e-04
const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D); // 2.75573137070700676789e-06
const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB); // -2.50507602534068634195e-08
const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C); // 1.58969099521155010221e-10

// __kernel_cos: cos(x) ~ 1 - x^2/2 + C1 x^4 + ... + C6 x^14 on [-pi/4, pi/4].
const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C); // 4.16666666666666019037e-02
const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177); // -1.38888888888741095749e-03
const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590); // 2.48015872894767294178e-05
const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD); // -2.75573143513906633035e-07
const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4); // 2.08757232129817482790e-09
const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4); // -1.13596475577881948265e-11

/// `(sin x, cos x)`, within 1 ulp.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    // `!(a <= b)` is also true for NaN: one comparison for both.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(x.abs() <= FAST_BOUND) {
        return sin_cos_slow(x);
    }
    // (Within the bound, `short_reduction`'s own range test is false.)
    let (hi, lo, quadrant, needs_slow_path) = short_reduction(x);
    if needs_slow_path {
        return sin_cos_slow(x);
    }
    finish(hi, lo, quadrant)
}

/// `|x|` at or below this may take the short reduction (`|k| <= 2^10`, error
/// at most 2^-76).
const FAST_BOUND: f64 = 1024.0 * core::f64::consts::FRAC_PI_2;

/// Below this `|r|`, the short reduction's `2^-76` could reach the last bit.
const CANCELLATION: f64 = 1.0 / 4096.0;

/// `k = round(x 2/pi)` as a float, and its low bits.
#[inline(always)]
pub(crate) fn nearest_quadrant<T: TrigOps<Scalar = f64>>(x: T) -> (T, T::Bits) {
    let shifted = x * T::splat(FRAC_2_PI) + T::splat(ROUND);
    (shifted - T::splat(ROUND), shifted.to_bits())
}

/// `sin_cos` of `N` angles at once, lane by lane, bit-identical to `N` calls
/// of [`sin_cos`]: the short path of every lane without a branch, so that
/// the compiler keeps two lanes in each SIMD register (SSE2 is baseline on
/// x86-64), then, only if some lane needs it, the scalar function for all.
///
/// Generated code calls it once per function for all its joint angles
/// (`let ([s1, s2, ..], [c1, c2, ..]) = sin_cos_n([q1, q2, ..])`). With an
/// even `N` (the generator pads with `0.0`): with an odd one LLVM leaves the
/// lanes scalar, which made the PUMA 560's generated mass matrix and gravity
/// measurably slower.
#[inline(always)]
pub fn sin_cos_n<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    if short_path_n(&x, &mut sin, &mut cos) != 0 {
        for ((&x, s), c) in x.iter().zip(sin.iter_mut()).zip(cos.iter_mut()) {
            (*s, *c) = sin_cos(x);
        }
    }
    (sin, cos)
}

/// The short path of [`sin_cos_n`] alone, every lane without a branch:
/// writes `sin` and `cos` and returns `slow`; they are [`sin_cos`]'s
/// results in every lane when `slow` is 0. When it is not, some lane needs
/// the slow path: its results are not to be used, and every other lane's
/// are [`sin_cos`]'s ([`slow_lanes_4`] mends the first kind and keeps the
/// second). SIMD lanes ([`crate::lanes`]) run the same on each angle's
/// vector ([`short_path`]), then [`slow_lanes_4`] on the angles that
/// reported a slow lane.
#[inline(always)]
pub fn short_path_n<const N: usize>(x: &[f64; N], sin: &mut [f64; N], cos: &mut [f64; N]) -> u64 {
    let mut slow = 0u64;
    for ((&x, s), c) in x.iter().zip(sin.iter_mut()).zip(cos.iter_mut()) {
        let needs_slow_path;
        (*s, *c, needs_slow_path) = short_path(x);
        slow |= u64::from(needs_slow_path);
    }
    slow
}

/// [`short_path_n`] of one number or of a SIMD vector of them: `(sin, cos,
/// slow)`, `slow` (a mask for lanes) set where the angle needs the slow
/// path (its `sin` and `cos` are not to be used: [`slow_lanes_4`] mends
/// them).
#[inline(always)]
pub fn short_path<T: TrigOps<Scalar = f64>>(x: T) -> (T, T, T::Mask) {
    let (hi, lo, quadrant, slow) = short_reduction(x);
    let (sin, cos) = finish(hi, lo, quadrant);
    (sin, cos, slow)
}

/// After [`short_path_n`] reported a slow lane among four: the slow path
/// for the lanes that need it, the others kept. [`F64x4`](crate::lanes::F64x4)
/// calls it for the angles that have such a lane: a joint held at a
/// multiple of pi/2 (at pi, say) needs it on every pass. The exact
/// reduction of `sin_cos_slow` runs on the whole vector at once, then
/// each lane keeps its own path's result; a lane beyond that reduction's
/// range (or infinite, or NaN) takes `libm::sincos` alone, as
/// `sin_cos_slow` does. ([`sin_cos_n`], on one state's angles, calls
/// [`sin_cos`] for each instead: the same results, and the single-state
/// code stays as it was.)
#[inline(never)]
pub fn slow_lanes_4(x: &[f64; 4], sin: &mut [f64; 4], cos: &mut [f64; 4]) {
    type Lanes = wide::f64x4;
    let angles = Lanes::new(*x);
    let (hi, lo, quadrant) = exact_reduction(angles);
    let (slow_sin, slow_cos) = finish(hi, lo, quadrant);
    let slow = short_reduction(angles).3;
    *sin = TrigOps::select(slow, slow_sin, Lanes::new(*sin)).to_array();
    *cos = TrigOps::select(slow, slow_cos, Lanes::new(*cos)).to_array();
    for ((&x, s), c) in x.iter().zip(sin.iter_mut()).zip(cos.iter_mut()) {
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(x.abs() <= INLINE_BOUND) {
            (*s, *c) = libm::sincos(x);
        }
    }
}

/// fdlibm's first round of the reduction (as in [`sin_cos`]): `x = k pi/2
/// + hi + lo`, `k mod 4` in the low bits of `quadrant`, and whether `x`
/// needs [`sin_cos_slow`] instead (out of range, or cancellation).
#[inline(always)]
fn short_reduction<T: TrigOps<Scalar = f64>>(x: T) -> (T, T, T::Bits, T::Mask) {
    let (k, quadrant) = nearest_quadrant(x);
    // fdlibm's first round: x - k PIO2_1 is exact (Sterbenz: the two are
    // within a factor of 2 of each other, or k = 0), and k (pi/2 - PIO2_1)
    // is good to about 2^-86 |k|; hi + lo is r to within that.
    let t = x - k * T::splat(PIO2_1);
    let w = k * T::splat(PIO2_1T);
    let hi = t - w;
    let lo = (t - hi) - w;
    let far = x.abs().not_le(T::splat(FAST_BOUND));
    // Unless r is so small that the 2^-86 |k| error matters (x within 2^-12
    // of a non-zero multiple of pi/2, a few arguments in 10^4): then the
    // exact reduction, out of line. (`min(|k|, 1)` is 0 for k = 0, where
    // r = x is exact: one test.)
    let cancels = hi.abs().lt(T::splat(CANCELLATION) * k.abs().min(T::splat(1.0)));
    (hi, lo, quadrant, far | cancels)
}

/// Everything the short path leaves: cancellation near a multiple of pi/2,
/// `|x|` up to `2^19 pi/2` by the exact reduction, and beyond that libm's
/// Payne–Hanek reduction (NaN for infinities and NaN).
#[cold]
#[inline(never)]
fn sin_cos_slow(x: f64) -> (f64, f64) {
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(x.abs() <= INLINE_BOUND) {
        return libm::sincos(x);
    }
    let (hi, lo, quadrant) = exact_reduction(x);
    finish(hi, lo, quadrant)
}

/// `x = k pi/2 + hi + lo` for `|x| <= 2^19 pi/2`, `k mod 4` in the low bits
/// of `quadrant`: all three of fdlibm's rounds, their errors kept.
#[inline(always)]
fn exact_reduction<T: TrigOps<Scalar = f64>>(x: T) -> (T, T, T::Bits) {
    let (k, quadrant) = nearest_quadrant(x);
    let c = T::splat;
    // r = x - k pi/2 = x - k (PIO2_1 + PIO2_2 + PIO2_3 + PIO2_3T) as hi + lo.
    // Every `k * PIO2_i` is exact; `x - k PIO2_1` is exact too. The next two
    // subtractions keep their exact rounding errors (Fast2Sum), which join the
    // tail: fdlibm's rounds two and three, both always, errors kept.
    let t = x - k * c(PIO2_1);
    let w = k * c(PIO2_2);
    let r2 = t - w;
    let e2 = (t - r2) - w;
    let w = k * c(PIO2_3);
    let r3 = r2 - w;
    let e3 = (r2 - r3) - w;
    let tail = k * c(PIO2_3T) - (e3 + e2);
    let hi = r3 - tail;
    let lo = (r3 - hi) - tail;
    (hi, lo, quadrant)
}

/// `(sin x, cos x)` from `x = k pi/2 + hi + lo`, `quadrant = k mod 4` in
/// the low bits.
#[inline(always)]
fn finish<T: TrigOps<Scalar = f64>>(hi: T, lo: T, quadrant: T::Bits) -> (T, T) {
    in_quadrant(kernel_sin(hi, lo), kernel_cos(hi, lo), quadrant)
}

/// `(sin x, cos x)` from `s = sin r`, `c = cos r`, `x = k pi/2 + r`, `k mod
/// 4` in the low bits of `quadrant`.
#[inline(always)]
pub(crate) fn in_quadrant<T: TrigOps<Scalar = f64>>(s: T, c: T, quadrant: T::Bits) -> (T, T) {
    // Quadrant k mod 4: (s, c), (c, -s), (-s, -c), (-c, s).
    let (one, two) = (T::splat_bits(1), T::splat_bits(2));
    let swap = T::wrapping_sub(T::splat_bits(0), quadrant & one);
    let (s_bits, c_bits) = (s.to_bits(), c.to_bits());
    let first = (s_bits & !swap) | (c_bits & swap);
    let second = (c_bits & !swap) | (s_bits & swap);
    let sin_sign = T::shl(quadrant & two, 62);
    let cos_sign = T::shl(T::wrapping_add(quadrant, one) & two, 62);
    (T::from_bits(first ^ sin_sign), T::from_bits(second ^ cos_sign))
}

/// `sin(x + y)` for `|x| <= pi/4`, `|y|` below half an ulp of `x`.
#[inline(always)]
pub(crate) fn kernel_sin<T: TrigOps<Scalar = f64>>(x: T, y: T) -> T {
    let (z, v, r) = sin_polynomial(x);
    x - ((z * (T::splat(0.5) * y - v * r) - y) - v * T::splat(S1))
}

/// `sin(x)` for `|x| <= pi/4` that was not reduced: fdlibm's `__kernel_sin`
/// with `iy = 0`, the tail known to be zero (`libm::sincos` takes it below
/// pi/4; [`sin_cos`] takes [`kernel_sin`] there with `y = 0`, which rounds
/// differently now and then).
#[inline(always)]
pub(crate) fn kernel_sin_unreduced<T: TrigOps<Scalar = f64>>(x: T) -> T {
    let (z, v, r) = sin_polynomial(x);
    x + v * (T::splat(S1) + z * r)
}

/// What both forms of fdlibm's `__kernel_sin` start with: `z = x^2`, `v =
/// x^3` and the polynomial in `z` past its first coefficient.
#[inline(always)]
fn sin_polynomial<T: TrigOps<Scalar = f64>>(x: T) -> (T, T, T) {
    let c = T::splat;
    let z = x * x;
    let w = z * z;
    let r = c(S2) + z * (c(S3) + z * c(S4)) + z * w * (c(S5) + z * c(S6));
    (z, z * x, r)
}

/// `cos(x + y)` for `|x| <= pi/4`, `|y|` below half an ulp of `x`.
#[inline(always)]
pub(crate) fn kernel_cos<T: TrigOps<Scalar = f64>>(x: T, y: T) -> T {
    let c = T::splat;
    let z = x * x;
    let w = z * z;
    let r = z * (c(C1) + z * (c(C2) + z * c(C3))) + w * w * (c(C4) + z * (c(C5) + z * c(C6)));
    let hz = c(0.5) * z;
    let w = c(1.0) - hz;
    w + (((c(1.0) - w) - hz) + (z * r - x * y))
}

#[cfg(test)]
mod tests {
    use super::sin_cos;
    use robodyn_testkit::Rng;

    /// Distance in ulps between two finite doubles of the same sign (or zeros).
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        let key = |v: f64| {
            let bits = v.to_bits() as i64;
            if bits < 0 {
                i64::MIN - bits
            } else {
                bits
            }
        };
        key(a).abs_diff(key(b))
    }

    /// Worst ulp distance from libm over one argument, and whether it differs.
    fn check(x: f64, worst: &mut u64, differ: &mut u64) {
        let (s, c) = sin_cos(x);
        let (ls, lc) = libm::sincos(x);
        if x.is_nan() || x.is_infinite() {
            assert!(s.is_nan() && c.is_nan(), "sin_cos({x}) = ({s}, {c})");
            return;
        }
        let e = ulps(s, ls).max(ulps(c, lc));
        assert!(e <= 1, "sin_cos({x:e}) = ({s:e}, {c:e}), libm ({ls:e}, {lc:e}): {e} ulps");
        assert!(s.is_sign_negative() == ls.is_sign_negative() || s == 0.0 && ls == 0.0);
        if e > 0 {
            *differ += 1;
        }
        *worst = (*worst).max(e);
    }

    #[test]
    fn constants_add_up() {
        use super::*;
        // The parts of pi/2 add up to it (to double precision, at least), and
        // each 33-bit part times any |k| <= 2^19 is exact.
        assert_eq!(PIO2_1 + (PIO2_2 + (PIO2_3 + PIO2_3T)), core::f64::consts::FRAC_PI_2);
        assert_eq!(PIO2_1 + PIO2_1T, core::f64::consts::FRAC_PI_2);
        for part in [PIO2_1, PIO2_2, PIO2_3] {
            assert_eq!(part.to_bits() & ((1 << 20) - 1), 0, "{part:e} has more than 33 bits");
        }
        const { assert!(FAST_BOUND < INLINE_BOUND) };
    }

    #[test]
    fn many_at_once_are_one_at_a_time() {
        let mut rng = Rng::new(42);
        let specials = [0.0, -0.0, 1e-300, f64::NAN, f64::INFINITY, 1e7, core::f64::consts::PI];
        for round in 0..20_000 {
            let mut x: [f64; 6] = core::array::from_fn(|_| rng.uniform(-4.0, 4.0));
            if round % 10 == 0 {
                x[round % 6] = specials[round % specials.len()];
            }
            let (s, c) = super::sin_cos_n(x);
            for i in 0..6 {
                let (si, ci) = sin_cos(x[i]);
                assert_eq!(s[i].to_bits(), si.to_bits(), "sin {:e}", x[i]);
                assert_eq!(c[i].to_bits(), ci.to_bits(), "cos {:e}", x[i]);
            }
        }
    }

    #[test]
    fn special_values() {
        let (mut worst, mut differ) = (0, 0);
        for x in [
            0.0,
            -0.0,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            5e-324,
            -5e-324,
            1e-300,
            1e-20,
            -1e-9,
            core::f64::consts::FRAC_PI_4,
            core::f64::consts::FRAC_PI_2,
            -core::f64::consts::FRAC_PI_2,
            core::f64::consts::PI,
            -core::f64::consts::PI,
            3.0 * core::f64::consts::FRAC_PI_2,
            core::f64::consts::TAU,
            super::INLINE_BOUND,
            -super::INLINE_BOUND,
            super::INLINE_BOUND * 1.000_000_1,
            1e7,
            1e22,
            -1e300,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ] {
            check(x, &mut worst, &mut differ);
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert!(sin_cos(-0.0).0.is_sign_negative());
        assert!(sin_cos(-5e-324).0 == -5e-324);
        assert!(worst <= 1);
    }

    #[test]
    fn random_joint_angles_and_beyond() {
        let mut rng = Rng::new(0x0123_4567_89AB_CDEF);
        let (mut worst, mut differ, mut total) = (0, 0, 0);
        for (lo, hi, count) in [
            (-core::f64::consts::PI, core::f64::consts::PI, 1_000_000),
            (-20.0, 20.0, 500_000),
            (-1e3, 1e3, 200_000),
            (-1e6, 1e6, 200_000),
            (-1e-3, 1e-3, 100_000),
        ] {
            for _ in 0..count {
                check(rng.uniform(lo, hi), &mut worst, &mut differ);
                total += 1;
            }
        }
        // Mostly bit-identical with libm: at most a few percent differ, by 1 ulp.
        assert!(worst <= 1);
        assert!(differ * 20 < total, "{differ} of {total} differ from libm");
    }

    #[test]
    fn random_bit_patterns() {
        // Every exponent, so tiny, subnormal, huge and non-finite arguments too.
        let mut rng = Rng::new(0xDEAD_BEEF_CAFE_F00D);
        let (mut worst, mut differ) = (0, 0);
        for _ in 0..500_000 {
            check(f64::from_bits(rng.next_u64()), &mut worst, &mut differ);
        }
        assert!(worst <= 1);
    }

    #[test]
    fn near_multiples_of_half_pi() {
        // Where the reduction cancels: k pi/2 rounded, and its neighbours.
        let (mut worst, mut differ) = (0, 0);
        for k in -100_000i64..=100_000 {
            let x = k as f64 * core::f64::consts::FRAC_PI_2;
            let bits = x.to_bits();
            for x in [x, f64::from_bits(bits.wrapping_add(1)), f64::from_bits(bits.wrapping_sub(1))]
            {
                check(x, &mut worst, &mut differ);
            }
        }
        // Large k too, up to the inline bound.
        let mut k = 100_000i64;
        while (k as f64) * core::f64::consts::FRAC_PI_2 < super::INLINE_BOUND {
            check(k as f64 * core::f64::consts::FRAC_PI_2, &mut worst, &mut differ);
            k += 97;
        }
        assert!(worst <= 1);
    }
}
