//! `libm`'s functions on SIMD lanes, bit for bit what `libm` gives in
//! every lane: the pieces of running the inverse kinematics on lanes,
//! several path samples per pass as the dynamics are (issue 10; the
//! inverse kinematics takes nine `atan2`, two `hypot` and three `sincos` a
//! sample, README "Batches of states").
//!
//! Each is `libm`'s (fdlibm's, musl's) own algorithm with its branches on
//! the size of the arguments as selects ([`TrigOps::select`]), so each lane
//! runs exactly the operations one call runs, with no fused multiply-add:
//! the same bits. What is not such a branch (a zero, an infinity or NaN, a
//! subnormal, arguments of very different sizes, where `libm` returns early
//! or rescales) is the slow path: the vector functions ([`atan2_f64x4`],
//! [`hypot_f64x4`], [`sincos_f64x4`]) give those lanes `libm` itself. The
//! exception is `atan2` of a zero argument, a constant that the general
//! path selects (an arm holds its joints at 0, pi/2 and pi).
//!
//! - `atan2`: fdlibm's `e_atan2.c` and `s_atan.c`. Reduce `t = |y/x|` to
//!   one of five intervals by its size, a rational step onto
//!   `[-7/16, 7/16]`, one odd polynomial of degree 22, `atan` of the
//!   interval's centre added back in two parts, then the quadrant.
//! - `hypot`: musl's, `sqrt(x^2 + y^2)` with each square split exactly in
//!   two parts (Dekker), `|x| >= |y|` arranged first.
//! - `sincos`: fdlibm's `rem_pio2` (its choice of reduction by the size of
//!   the argument, up to three rounds) and its `__kernel_sin` and
//!   `__kernel_cos`, which robodyn's own `sin_cos` shares
//!   ([`crate::trig`]).
//!
//! (`round`, the last `libm` function the inverse kinematics takes, is
//! [`TrigOps::round`]: `wide`'s rounds halves away from zero as `libm`'s.)

use crate::trig_ops::TrigOps;

// fdlibm's constants, by their bits (`s_atan.c`, `e_atan2.c`).

/// `atan` of the centres of fdlibm's intervals (0.5, 1, 1.5, infinity) in
/// two parts, `hi + lo`.
const ATAN_HI: [u64; 4] =
    [0x3FDD_AC67_0561_BB4F, 0x3FE9_21FB_5444_2D18, 0x3FEF_730B_D281_F69B, 0x3FF9_21FB_5444_2D18];
const ATAN_LO: [u64; 4] =
    [0x3C7A_2B7F_222F_65E2, 0x3C81_A626_3314_5C07, 0x3C70_0788_7AF0_CBBD, 0x3C91_A626_3314_5C07];

/// fdlibm's `aT`: `atan(x) = x - x (s1 + s2)` on `[-7/16, 7/16]`, the
/// odd and the even powers of `x^2` apart.
const AT: [u64; 11] = [
    0x3FD5_5555_5555_550D,
    0xBFC9_9999_9998_EBC4,
    0x3FC2_4924_9200_83FF,
    0xBFBC_71C6_FE23_1671,
    0x3FB7_45CD_C54C_206E,
    0xBFB3_B0F2_AF74_9A6D,
    0x3FB1_0D66_A0D0_3D51,
    0xBFAD_DE2D_52DE_FD9A,
    0x3FA9_7B4B_2476_0DEB,
    0xBFA2_B444_2C6A_6C2F,
    0x3F90_AD3A_E322_DA11,
];

/// `pi` (`0x400921FB54442D18`), and `pi / 2`.
const PI: f64 = core::f64::consts::PI;
const FRAC_PI_2: f64 = core::f64::consts::FRAC_PI_2;
/// `pi - PI` (fdlibm's `pi_lo`).
const PI_LO: u64 = 0x3CA1_A626_3314_5C07;

/// The slow path's bounds, `2^-900` and `2^900`: within them both `|x|`
/// and `|y|` are normal and scaling either by `2^63` stays normal, so the
/// ratio tests below decide fdlibm's tests on the high words.
const TINY: u64 = 123 << 52;
const HUGE: u64 = 1923 << 52;
/// `2^63`: fdlibm returns `±pi/2` where `|y| > 2^64 |x|` (by the high
/// words) and `±pi` where `|y| < 2^-64 |x|` and `x < 0`; within `2^63`
/// both ways it takes the general path.
const RATIO: f64 = 9_223_372_036_854_775_808.0;

/// fdlibm's interval bounds for `t = |y/x|`: its tests on the high word
/// (`ix < 0x3fdc0000` and so on) are `t <` these exactly, for `t >= 0`,
/// as their low words are zero.
const BOUND_TINY: f64 = 7.450_580_596_923_828e-9; // 2^-27
const BOUND_0: f64 = 0.4375;
const BOUND_1: f64 = 0.6875;
const BOUND_2: f64 = 1.1875;
const BOUND_3: f64 = 2.4375;

/// `atan2(y, x)` of each lane on the general path, and the mask of the
/// lanes that need the slow path instead (their result is not to be used).
/// Every other lane is `libm::atan2(y, x)` bit for bit.
#[inline(always)]
pub fn atan2_short_path<T: TrigOps<Scalar = f64>>(y: T, x: T) -> (T, T::Mask) {
    let (ax, ay) = (x.abs(), y.abs());
    // NaN fails every `<=`, so `not_le` catches it with infinities.
    let slow = ax.lt(T::splat(f64::from_bits(TINY)))
        | ay.lt(T::splat(f64::from_bits(TINY)))
        | ax.not_le(T::splat(f64::from_bits(HUGE)))
        | ay.not_le(T::splat(f64::from_bits(HUGE)))
        | ay.not_le(ax * T::splat(RATIO))
        | ax.not_le(ay * T::splat(RATIO));
    let t = (y / x).abs();
    let z = atan_of_positive(t);
    // atan2 = pi - atan|y/x| for x < 0 (in fdlibm's two parts), then the
    // sign of y: `(z - pi_lo) - pi` for both negative is this negated.
    let left = T::splat(PI) - (z - T::splat(f64::from_bits(PI_LO)));
    let general = T::select(x.lt(T::splat(0.0)), left, z);
    // fdlibm's first early returns, a zero argument, on the general path
    // too (an arm holds joints at 0, pi/2 and pi): `y = ±0` gives 0 where
    // `x`'s sign bit is clear and pi where it is set, `x = ±0` (`y` not
    // zero) pi/2; `y`'s sign either way. Not for a NaN, which fdlibm
    // returns as `x + y` before them.
    let smallest = T::splat(f64::from_bits(1));
    let (y_zero, x_zero) = (ay.lt(smallest), ax.lt(smallest));
    let nan = x.not_le(x) | y.not_le(y);
    let x_sign = T::from_bits((x.to_bits() & T::splat_bits(SIGN)) | T::splat_bits(ONE));
    let on_an_axis = T::select(
        y_zero,
        T::select(x_sign.lt(T::splat(0.0)), T::splat(PI), T::splat(0.0)),
        T::splat(FRAC_PI_2),
    );
    let zero = (y_zero | x_zero) & !nan;
    let r = T::select(zero, on_an_axis, general);
    let sign = y.to_bits() & T::splat_bits(SIGN);
    (T::from_bits(r.to_bits() ^ sign), slow & !zero)
}

/// The sign bit of an `f64`.
const SIGN: u64 = 1 << 63;
/// The bits of `1.0`.
const ONE: u64 = 0x3FF0_0000_0000_0000;

/// fdlibm's `atan(t)` for a normal `t` in `[2^-63, 2^63]`, its interval
/// branches as selects (`s_atan.c`; `t` positive, so its sign step drops).
#[inline(always)]
fn atan_of_positive<T: TrigOps<Scalar = f64>>(t: T) -> T {
    let one = T::splat(1.0);
    let below = |bound: f64| t.lt(T::splat(bound));
    let (in_0, in_1, in_2, in_3) = (below(BOUND_0), below(BOUND_1), below(BOUND_2), below(BOUND_3));
    // The reduced argument as numerator / denominator, one division for
    // all intervals: (2t - 1)/(2 + t), (t - 1)/(t + 1), (t - 1.5)/(1 + 1.5 t),
    // -1/t, and t itself (t / 1 is t) below 7/16.
    let pick = |values: [T; 5]| {
        let [v_0, v_1, v_2, v_3, v_inf] = values;
        T::select(
            in_0,
            v_0,
            T::select(in_1, v_1, T::select(in_2, v_2, T::select(in_3, v_3, v_inf))),
        )
    };
    let two_t = T::splat(2.0) * t;
    let numerator = pick([t, two_t - one, t - one, t - T::splat(1.5), T::splat(-1.0)]);
    let denominator = pick([one, T::splat(2.0) + t, t + one, one + T::splat(1.5) * t, t]);
    let x = numerator / denominator;
    let z = x * x;
    let w = z * z;
    // (Constants splat where they are used: an array of vectors built
    // first cost the default target about 7 % of the function.)
    let c = |bits: u64| T::splat(f64::from_bits(bits));
    let [a_0, a_1, a_2, a_3, a_4, a_5, a_6, a_7, a_8, a_9, a_10] = AT;
    let s1 = z * (c(a_0) + w * (c(a_2) + w * (c(a_4) + w * (c(a_6) + w * (c(a_8) + w * c(a_10))))));
    let s2 = w * (c(a_1) + w * (c(a_3) + w * (c(a_5) + w * (c(a_7) + w * c(a_9)))));
    let centre =
        |[p_0, p_1, p_2, p_3]: [u64; 4]| pick([T::splat(0.0), c(p_0), c(p_1), c(p_2), c(p_3)]);
    let (hi, lo) = (centre(ATAN_HI), centre(ATAN_LO));
    let centred = hi - ((x * (s1 + s2) - lo) - x);
    let near_zero = x - x * (s1 + s2);
    let polynomial = T::select(in_0, near_zero, centred);
    // Below 2^-27 fdlibm returns t itself.
    T::select(below(BOUND_TINY), t, polynomial)
}

/// `libm::atan2(y, x)` in each of four lanes: the general path on the
/// vector, then `libm::atan2` for the lanes that need the slow path.
#[inline(always)]
pub fn atan2_f64x4(y: wide::f64x4, x: wide::f64x4) -> wide::f64x4 {
    mend_slow_lanes(atan2_short_path(y, x), y, x, libm::atan2)
}

/// musl's `hypot` splits a square in two exact parts with this (`2^27 + 1`).
const SPLIT: f64 = 134_217_729.0;

/// `2^511` and `2^-450`: musl's `hypot` rescales `x` and `y` from `|x|`
/// beyond the first or `|y|` below the second (`|x| >= |y|`).
const HYPOT_LARGE: u64 = (0x3ff + 511) << 52;
const HYPOT_SMALL: u64 = (0x3ff - 450) << 52;
/// `2^64`: musl's `hypot` returns `|x| + |y|` where the exponents differ by
/// more than 64.
const HYPOT_RATIO: f64 = 18_446_744_073_709_551_616.0;

/// `x^2` as `hi + lo` exactly (musl's `sq`: Dekker's split of `x`).
#[inline(always)]
fn square_parts<T: TrigOps<Scalar = f64>>(x: T) -> (T, T) {
    let xc = x * T::splat(SPLIT);
    let xh = x - xc + xc;
    let xl = x - xh;
    let hi = x * x;
    let lo = xh * xh - hi + T::splat(2.0) * xh * xl + xl * xl;
    (hi, lo)
}

/// `hypot(x, y)` of each lane on the general path, and the mask of the
/// lanes that need the slow path instead (their result is not to be used).
/// Every other lane is `libm::hypot(x, y)` bit for bit.
#[inline(always)]
pub fn hypot_short_path<T: TrigOps<Scalar = f64>>(x: T, y: T) -> (T, T::Mask) {
    let (ax, ay) = (x.abs(), y.abs());
    // |x| >= |y| (musl compares the bits, which order as the values do).
    let swap = ax.lt(ay);
    let (large, small) = (T::select(swap, ay, ax), T::select(swap, ax, ay));
    // Where musl returns early (NaN, infinities, a zero, exponents more
    // than 64 apart) or rescales, and subnormals, which these bounds
    // exclude. NaN fails every `<=`, so `not_le` catches it.
    let slow = large.not_le(T::splat(f64::from_bits(HYPOT_LARGE)))
        | small.lt(T::splat(f64::from_bits(HYPOT_SMALL)))
        | large.not_le(small * T::splat(HYPOT_RATIO));
    let (hx, lx) = square_parts(large);
    let (hy, ly) = square_parts(small);
    // musl: `z * sqrt(...)` with `z = 1` unless it rescaled.
    (T::sqrt(ly + lx + hy + hx), slow)
}

/// `libm::hypot(x, y)` in each of four lanes: the general path on the
/// vector, then `libm::hypot` for the lanes that need the slow path.
#[inline(always)]
pub fn hypot_f64x4(x: wide::f64x4, y: wide::f64x4) -> wide::f64x4 {
    mend_slow_lanes(hypot_short_path(x, y), x, y, libm::hypot)
}

/// `r`, with `f(a, b)` in the lanes that `slow` marks.
#[inline(always)]
fn mend_slow_lanes(
    (r, slow): (wide::f64x4, wide::f64x4),
    a: wide::f64x4,
    b: wide::f64x4,
    f: fn(f64, f64) -> f64,
) -> wide::f64x4 {
    if !slow.any() {
        return r;
    }
    let mut r = r.to_array();
    let lanes = r.iter_mut().zip(a.to_array()).zip(b.to_array()).zip(slow.to_array());
    for (((r, a), b), slow) in lanes {
        if slow.to_bits() != 0 {
            *r = f(a, b);
        }
    }
    wide::f64x4::new(r)
}

/// fdlibm's `rem_pio2`: `pi/2 - PIO2_1 - PIO2_2` (the tail of its second
/// round; robodyn's own [`crate::trig::sin_cos`] takes no such round).
const PIO2_2T: f64 = f64::from_bits(0x3BA3_198A_2E03_7073);
/// The exponent bits of an `f64`.
const EXPONENT: u64 = 0x7ff << 52;

/// `libm::sincos(x)` of each lane, `(sin, cos)`, on the general path, and
/// the mask of the lanes that need the slow path instead (`|x|` from
/// `2^20 pi/2`, infinities and NaN, where `libm` reduces by Payne–Hanek or
/// returns NaN; their results are not to be used). Every other lane is
/// `libm::sincos(x)` bit for bit.
///
/// fdlibm's `rem_pio2` picks the reduction by the high word of `|x|`:
/// none below pi/4 (and the unreduced kernel), `x -/+ k pi/2` with `k`
/// from four fixed bounds up to 9 pi/4 (one round of two parts of pi/2),
/// and otherwise (and next to pi/2, pi, 3 pi/2 and 2 pi, where that
/// cancels) `k = rint(x 2/pi)` with up to three rounds, the next taken
/// where the previous one lost more than 16 (then 49) bits. All of it is
/// computed in every lane and selected; the high-word tests are tests of
/// `|x|` against the doubles those high words begin.
#[inline(always)]
pub fn sincos_short_path<T: TrigOps<Scalar = f64>>(x: T) -> (T, T, T::Mask) {
    use crate::trig::{in_quadrant, kernel_cos, kernel_sin, kernel_sin_unreduced};
    use crate::trig::{nearest_quadrant, PIO2_1, PIO2_1T, PIO2_2, PIO2_3, PIO2_3T, ROUND};
    let a = x.abs();
    // fdlibm's `ix <= word` and `ix == word` for the high word `ix` of |x|.
    let at_most = |word: u64| a.lt(T::splat(f64::from_bits((word + 1) << 32)));
    let is = |word: u64| at_most(word) & !at_most(word - 1);
    let unreduced = at_most(0x3fe9_21fb);
    let tiny = at_most(0x3e46_a09d);
    let slow = !at_most(0x4139_21fa);
    let cancels = is(0x3ff9_21fb) | is(0x4009_21fb) | is(0x4012_d97c) | is(0x4019_21fb);
    let by_bounds = at_most(0x401c_463b) & !cancels;
    let one_of = |mask, k: f64, other: T| T::select(mask, T::splat(k), other);
    let k = one_of(
        at_most(0x4002_d97c),
        1.0,
        one_of(at_most(0x400f_6a7a), 2.0, one_of(at_most(0x4015_fdbc), 3.0, T::splat(4.0))),
    );
    let signed_k = T::from_bits(k.to_bits() | (x.to_bits() & T::splat_bits(SIGN)));
    let k =
        T::select(unreduced, T::splat(0.0), T::select(by_bounds, signed_k, nearest_quadrant(x).0));
    let quadrant = (k + T::splat(ROUND)).to_bits();

    // A round: `x - k pi/2` as `r - w`, `pi/2` in a part of 33 bits and its
    // tail. Rounds two and three continue from the previous `r`.
    let first = (x - k * T::splat(PIO2_1), k * T::splat(PIO2_1T));
    let next = |(t, _): (T, T), part: f64, tail: f64| {
        let w = k * T::splat(part);
        let r = t - w;
        (r, k * T::splat(tail) - ((t - r) - w))
    };
    let second = next(first, PIO2_2, PIO2_2T);
    let third = next(second, PIO2_3, PIO2_3T);
    // `ex - ey > bits`: `|r - w|` below `2^(ex - bits)`, `ex` the exponent of x.
    let lost = |(r, w): (T, T), bits: u64| {
        let bound =
            T::wrapping_sub(a.to_bits() & T::splat_bits(EXPONENT), T::splat_bits(bits << 52));
        (r - w).abs().lt(T::from_bits(bound))
    };
    let take_second = !by_bounds & lost(first, 16);
    let take_third = take_second & lost(second, 49);
    let choose = |mask, (r, w): (T, T), (r_else, w_else): (T, T)| {
        (T::select(mask, r, r_else), T::select(mask, w, w_else))
    };
    let (r, w) = choose(take_third, third, choose(take_second, second, first));
    let y0 = r - w;
    let y1 = (r - y0) - w;

    let s = T::select(unreduced, kernel_sin_unreduced(x), kernel_sin(y0, y1));
    let (sin, cos) = in_quadrant(s, kernel_cos(y0, y1), quadrant);
    (T::select(tiny, x, sin), T::select(tiny, T::splat(1.0), cos), slow)
}

/// `libm::sincos(x)` in each of four lanes: the general path on the
/// vector, then `libm::sincos` for the lanes that need the slow path.
#[inline(always)]
pub fn sincos_f64x4(x: wide::f64x4) -> (wide::f64x4, wide::f64x4) {
    let (sin, cos, slow) = sincos_short_path(x);
    if !slow.any() {
        return (sin, cos);
    }
    let (mut sin, mut cos) = (sin.to_array(), cos.to_array());
    for (((s, c), x), slow) in sin.iter_mut().zip(&mut cos).zip(x.to_array()).zip(slow.to_array()) {
        if slow.to_bits() != 0 {
            (*s, *c) = libm::sincos(x);
        }
    }
    (wide::f64x4::new(sin), wide::f64x4::new(cos))
}

#[cfg(test)]
mod tests {
    //! Against `libm` bit for bit, lane by lane: `atan2` on every interval
    //! of fdlibm's reduction, their bounds and every sign, `hypot` on
    //! either order and every size, both with special values in one lane
    //! of a vector.
    use super::*;
    use crate::lanes::F64x4;
    use robodyn_testkit::Rng;

    /// Values of every kind the slow path or an interval bound holds.
    fn specials() -> [f64; 18] {
        [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            5e-324,
            -2.2e-308,
            1e300,
            -1e-300,
            BOUND_0,
            BOUND_1,
            -BOUND_2,
            BOUND_3,
            BOUND_TINY,
            RATIO,
            1.0 / RATIO,
        ]
    }

    /// A value of random sign and size `2^[-70, 70]`, or of the order of
    /// an arm's coordinates, or an interval bound times `1 ± ulps`.
    fn value(rng: &mut Rng) -> f64 {
        let sign = if rng.uniform(0.0, 1.0) < 0.5 { -1.0 } else { 1.0 };
        let kind = rng.uniform(0.0, 3.0);
        let magnitude = if kind < 1.0 {
            libm::exp2(rng.uniform(-70.0, 70.0))
        } else if kind < 2.0 {
            rng.uniform(0.0, 2.0)
        } else {
            let bounds = [BOUND_0, BOUND_1, BOUND_2, BOUND_3, BOUND_TINY, 1.0];
            let bound = bounds[(rng.uniform(0.0, 6.0) as usize).min(5)];
            bound * (1.0 + rng.uniform(-4.0, 4.0).round() * f64::EPSILON)
        };
        sign * magnitude
    }

    /// Lanes of a vector function against `libm`, over 100,000 random
    /// vectors (a special value in one lane of every other one, and a
    /// ratio of the second lane's pair near an interval bound in every
    /// third): each lane bit for bit `libm`, one `f64` through the short
    /// path agreeing with the vector's mask, and where it takes the general
    /// path, `libm` too. `fast_lane` sees the arguments of each such lane;
    /// returns the counts of fast and slow lanes.
    fn against_libm(
        seed: u64,
        lanes: fn(F64x4, F64x4) -> F64x4,
        short_path: fn(wide::f64x4, wide::f64x4) -> (wide::f64x4, wide::f64x4),
        one_short_path: fn(f64, f64) -> (f64, bool),
        libm: fn(f64, f64) -> f64,
        mut fast_lane: impl FnMut(f64, f64),
    ) -> (usize, usize) {
        let mut rng = Rng::new(seed);
        let specials = specials();
        let (mut fast, mut slow_lanes) = (0usize, 0usize);
        for round in 0..100_000 {
            let mut a: [f64; 4] = core::array::from_fn(|_| value(&mut rng));
            let mut b: [f64; 4] = core::array::from_fn(|_| value(&mut rng));
            if round % 3 == 0 {
                a[1] = b[1] * value(&mut rng).abs();
            }
            if round % 2 == 0 {
                let special = specials[(round / 2) % specials.len()];
                let lane = (round / 4) % 4;
                match round % 4 {
                    0 => a[lane] = special,
                    _ => b[lane] = special,
                }
            }
            let got = lanes(F64x4::from_array(a), F64x4::from_array(b)).to_array();
            let slow = short_path(wide::f64x4::new(a), wide::f64x4::new(b)).1.to_array();
            for lane in 0..4 {
                let (a, b) = (a[lane], b[lane]);
                let (want, got) = (libm(a, b), got[lane]);
                let same = got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan());
                assert!(same, "({a:e}, {b:e}) gives {got:e}, libm {want:e}");
                let (one, one_slow) = one_short_path(a, b);
                assert_eq!(one_slow, slow[lane].to_bits() != 0, "mask of ({a:e}, {b:e})");
                if one_slow {
                    slow_lanes += 1;
                    continue;
                }
                fast += 1;
                assert_eq!(one.to_bits(), want.to_bits(), "one f64 ({a:e}, {b:e})");
                fast_lane(a, b);
            }
        }
        (fast, slow_lanes)
    }

    #[test]
    fn every_fast_lane_is_libm_and_the_slow_lanes_are_mended() {
        let mut intervals = [0usize; 6];
        let (fast, slow) = against_libm(
            21,
            F64x4::atan2,
            atan2_short_path,
            atan2_short_path,
            libm::atan2,
            |y, x| {
                let t = (y / x).abs();
                let bounds = [BOUND_TINY, BOUND_0, BOUND_1, BOUND_2, BOUND_3, f64::INFINITY];
                intervals[bounds.iter().position(|b| t < *b).unwrap_or(5)] += 1;
            },
        );
        assert!(fast > 300_000 && slow > 20_000, "{fast} fast, {slow} slow");
        assert!(intervals.iter().all(|n| *n > 1_000), "lanes per interval {intervals:?}");
    }

    #[test]
    fn the_slow_path_holds_exactly_the_special_lanes() {
        // Ordinary arguments take the general path; each special value
        // takes the slow path, wherever it is.
        let ordinary = [0.3, -1.7, 2.5e-3, 40.0];
        let (_, slow) =
            atan2_short_path(wide::f64x4::new(ordinary), wide::f64x4::new([1.1, 0.2, -3.0, -0.5]));
        assert!(!slow.any());
        for special in [f64::NAN, f64::INFINITY, 5e-324, 1e300] {
            for lane in 0..4 {
                let mut y = ordinary;
                y[lane] = special;
                let (_, slow) = atan2_short_path(wide::f64x4::new(y), wide::f64x4::splat(1.5));
                assert_eq!(slow.to_bitmask(), 1 << lane, "{special:e} in lane {lane}");
            }
        }
    }

    #[test]
    fn a_zero_argument_takes_the_general_path_unless_the_other_is_nan() {
        // fdlibm's early returns of a zero `y` (any `x`, zeros and
        // infinities too) and of a zero `x`, as on the general path: libm's
        // bits, signs of zeros included, in every lane; with a NaN, the
        // slow path.
        let others = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            2.5,
            -3e-3,
            5e-324,
            -5e-324,
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        let mut general = 0;
        for zero in [0.0, -0.0] {
            for other in others.into_iter().chain([f64::NAN]) {
                for (y, x) in [(zero, other), (other, zero)] {
                    let (got, slow) = atan2_short_path(y, x);
                    let want = libm::atan2(y, x);
                    assert_eq!(slow, other.is_nan(), "mask of ({y:e}, {x:e})");
                    if !slow {
                        general += 1;
                        assert_eq!(got.to_bits(), want.to_bits(), "({y:e}, {x:e})");
                    }
                    for lane in 0..4 {
                        let (mut ys, mut xs) = ([0.7, -1.2, 3.0, 0.01], [1.3, 0.4, -2.0, -0.6]);
                        (ys[lane], xs[lane]) = (y, x);
                        let lanes = F64x4::atan2(F64x4::from_array(ys), F64x4::from_array(xs));
                        let got = lanes.to_array()[lane];
                        let same =
                            got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan());
                        assert!(same, "({y:e}, {x:e}) in lane {lane}: {got:e}, libm {want:e}");
                        let (_, slow) =
                            atan2_short_path(wide::f64x4::new(ys), wide::f64x4::new(xs));
                        let expected = if other.is_nan() { 1 << lane } else { 0 };
                        assert_eq!(slow.to_bitmask(), expected, "({y:e}, {x:e}) in lane {lane}");
                    }
                }
            }
        }
        assert_eq!(general, 2 * 2 * others.len());
    }

    #[test]
    fn hypot_lanes_are_libm() {
        let mut swapped = 0usize;
        let (fast, slow) = against_libm(
            22,
            F64x4::hypot,
            hypot_short_path,
            hypot_short_path,
            libm::hypot,
            |x, y| {
                swapped += usize::from(x.abs() < y.abs());
            },
        );
        assert!(fast > 200_000 && slow > 20_000, "{fast} fast, {slow} slow");
        assert!(swapped > fast / 3 && swapped < 2 * fast / 3, "{swapped} of {fast} swapped");
    }

    /// Arguments of `sincos` of every kind `rem_pio2` tells apart, each
    /// with its kind (the high word of `|x|` against fdlibm's own bounds,
    /// written here as `libm` writes them): below pi/4 (tiny or not),
    /// each of the four fixed reductions up to 9 pi/4, next to pi/2, pi,
    /// 3 pi/2, 2 pi (where `libm` takes the medium case), the medium case
    /// and beyond it.
    fn sincos_argument(rng: &mut Rng) -> f64 {
        let sign = if rng.uniform(0.0, 1.0) < 0.5 { -1.0 } else { 1.0 };
        let ulps = rng.uniform(-4.0, 4.0).round();
        let near = |x: f64| f64::from_bits((x.to_bits() as i64 + ulps as i64) as u64);
        let kind = rng.uniform(0.0, 5.0);
        let magnitude = if kind < 1.0 {
            rng.uniform(0.0, 10.0)
        } else if kind < 2.0 {
            libm::exp2(rng.uniform(-40.0, 23.0))
        } else if kind < 3.0 {
            // The double nearest a multiple of pi/2: the medium case's
            // second and third rounds.
            let k = libm::exp2(rng.uniform(0.0, 20.0)).round();
            near(k * core::f64::consts::FRAC_PI_2)
        } else if kind < 3.5 {
            near(rng.uniform(1.0, 8.0).round() * core::f64::consts::FRAC_PI_2)
        } else if kind < 4.0 {
            // Within 2^-10 to 2^-50 of a multiple of pi/2, relatively: the
            // second round alone or the third, at every bound between them.
            let k = libm::exp2(rng.uniform(0.0, 20.0)).round();
            let multiple = k * core::f64::consts::FRAC_PI_2;
            multiple * (1.0 + libm::exp2(-rng.uniform(10.0, 50.0)))
        } else {
            let words = [
                0x3e46_a09e,
                0x3fe9_21fb,
                0x3fe9_21fc,
                0x3ff9_21fb,
                0x3ff9_21fc,
                0x4002_d97c,
                0x4002_d97d,
                0x4009_21fb,
                0x4009_21fc,
                0x400f_6a7a,
                0x400f_6a7b,
                0x4012_d97c,
                0x4012_d97d,
                0x4015_fdbc,
                0x4015_fdbd,
                0x4019_21fb,
                0x4019_21fc,
                0x401c_463b,
                0x401c_463c,
                0x4139_21fb,
            ];
            let word: u64 = words[(rng.uniform(0.0, words.len() as f64) as usize).min(19)];
            near(f64::from_bits(word << 32))
        };
        sign * magnitude
    }

    /// `rem_pio2`'s case of `x` by the high word of `|x|`, as `libm`
    /// tests it: 0 tiny, 1 below pi/4, 2-5 the fixed reductions by 1-4
    /// times pi/2, 6 next to a multiple, 7 the medium case, 8 beyond.
    fn sincos_case(x: f64) -> usize {
        let ix = (x.abs().to_bits() >> 32) as u32;
        match ix {
            _ if ix < 0x3e46_a09e => 0,
            _ if ix <= 0x3fe9_21fb => 1,
            _ if ix <= 0x400f_6a7a && (ix & 0xfffff) == 0x921fb => 6,
            _ if ix <= 0x4002_d97c => 2,
            _ if ix <= 0x400f_6a7a => 3,
            0x4012_d97c | 0x4019_21fb => 6,
            _ if ix <= 0x4015_fdbc => 4,
            _ if ix <= 0x401c_463b => 5,
            _ if ix < 0x4139_21fb => 7,
            _ => 8,
        }
    }

    #[test]
    fn sincos_lanes_are_libm() {
        let mut rng = Rng::new(23);
        let specials = [0.0, -0.0, f64::NAN, f64::INFINITY, -f64::INFINITY, 5e-324, 1e300];
        let mut cases = [0usize; 9];
        for round in 0..100_000 {
            let mut x: [f64; 4] = core::array::from_fn(|_| sincos_argument(&mut rng));
            if round % 2 == 0 {
                x[(round / 2) % 4] = specials[(round / 8) % specials.len()];
            }
            let (sin, cos) = sincos_f64x4(wide::f64x4::new(x));
            let slow = sincos_short_path(wide::f64x4::new(x)).2.to_array();
            for (lane, x) in x.into_iter().enumerate() {
                let (want_sin, want_cos) = libm::sincos(x);
                let same = |got: f64, want: f64| {
                    got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan())
                };
                let (got_sin, got_cos) = (sin.to_array()[lane], cos.to_array()[lane]);
                assert!(same(got_sin, want_sin), "sin {x:e}: {got_sin:e}, libm {want_sin:e}");
                assert!(same(got_cos, want_cos), "cos {x:e}: {got_cos:e}, libm {want_cos:e}");
                let (one_sin, one_cos, one_slow) = sincos_short_path(x);
                let case = if x.is_finite() { sincos_case(x) } else { 8 };
                assert_eq!(one_slow, case == 8, "slow path of {x:e}");
                assert_eq!(one_slow, slow[lane].to_bits() != 0, "mask of {x:e}");
                cases[case] += 1;
                if !one_slow {
                    assert!(same(one_sin, want_sin) && same(one_cos, want_cos), "one f64 {x:e}");
                }
            }
        }
        assert!(cases.iter().all(|n| *n > 1_000), "lanes per case {cases:?}");
    }
}
