//! The operations the `sin_cos` kernels ([`crate::trig`],
//! [`crate::trig_f32`]) and `libm`'s `atan2` and `hypot` on lanes
//! ([`crate::libm_lanes`]) are written in, on one number (`f64`, `f32`)
//! and on `wide`'s SIMD vectors of them (`f64x4`, `f32x8`): so each kernel
//! is written once, and a vector runs each lane through exactly the
//! operations one number goes through (IEEE arithmetic lane by lane), which
//! is what makes a batch bit-identical to one call per state. The one
//! fused operation, [`TrigOps::mul_add`] and its two kin, fuses for every
//! `f32` type alike or for none ([`FUSED_F32`]), and never for `f64`.
//!
//! (Before, the lanes ran the scalar kernel on arrays, each angle's vector
//! stored to the stack and its results loaded back: the same arithmetic,
//! slower; README, "Batches of states", has the measurement.)

use core::ops::{Add, BitAnd, BitOr, BitXor, Div, Mul, Not, Sub};

/// One number or a SIMD vector of them, with the bit-level operations of
/// the kernels' quadrant step.
pub trait TrigOps:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// The number type of one lane.
    type Scalar: Copy;
    /// The bits of the lanes (`u64`, `u32`, or a vector of them).
    type Bits: Copy
        + BitAnd<Output = Self::Bits>
        + BitOr<Output = Self::Bits>
        + BitXor<Output = Self::Bits>
        + Not<Output = Self::Bits>;
    /// A comparison's outcome per lane.
    type Mask: Copy
        + BitAnd<Output = Self::Mask>
        + BitOr<Output = Self::Mask>
        + Not<Output = Self::Mask>;

    /// `value` in every lane.
    fn splat(value: Self::Scalar) -> Self;
    /// `value` in the bits of every lane.
    fn splat_bits(value: u64) -> Self::Bits;
    /// `|x|`.
    fn abs(self) -> Self;
    /// The smaller of the two, `other` where `self` is NaN.
    fn min(self, other: Self) -> Self;
    /// `self < other` (false for NaN).
    fn lt(self, other: Self) -> Self::Mask;
    /// `!(self <= other)` (true for NaN).
    fn not_le(self, other: Self) -> Self::Mask;
    /// The bits of each lane.
    fn to_bits(self) -> Self::Bits;
    /// Each lane from its bits.
    fn from_bits(bits: Self::Bits) -> Self;
    /// `a - b`, wrapping.
    fn wrapping_sub(a: Self::Bits, b: Self::Bits) -> Self::Bits;
    /// `a + b`, wrapping.
    fn wrapping_add(a: Self::Bits, b: Self::Bits) -> Self::Bits;
    /// `a << shift`.
    fn shl(a: Self::Bits, shift: u32) -> Self::Bits;
    /// `if_true` in the lanes where `mask` is set, `if_false` elsewhere
    /// (fdlibm's branches on the size of an argument, as on lanes:
    /// [`crate::libm_lanes`]).
    fn select(mask: Self::Mask, if_true: Self, if_false: Self) -> Self;
    /// `sqrt(x)`, correctly rounded (IEEE), as `libm::sqrt`.
    fn sqrt(self) -> Self;
    /// The nearest integer, halves away from zero, as `libm::round`.
    fn round(self) -> Self;
    /// `self * a + b`: rounded once (fused) for the `f32` types where the
    /// target has FMA ([`FUSED_F32`]), rounded after the product and after
    /// the sum everywhere else, and always for `f64`.
    fn mul_add(self, a: Self, b: Self) -> Self;
    /// `self * a - b`, fused as [`TrigOps::mul_add`] is.
    fn mul_sub(self, a: Self, b: Self) -> Self;
    /// `b - self * a`, fused as [`TrigOps::mul_add`] is.
    fn neg_mul_add(self, a: Self, b: Self) -> Self;
}

/// Whether the `f32` types ([`f32`], `f32x8` and so the `F32x8` lanes) fuse
/// [`TrigOps::mul_add`]: where the target has x86's `fma` (`-C
/// target-cpu=native` on any x86-64 of the last decade). One value for
/// every `f32` type, so that a lane computes what one `f32` computes, bit
/// for bit. (`f64` never fuses: its results stay those of every build.)
pub const FUSED_F32: bool = cfg!(target_feature = "fma");

/// The methods both kinds of [`TrigOps`] take from the type's own of the
/// same name.
macro_rules! own_methods {
    ($t:ty, $bits:ty) => {
        #[inline(always)]
        fn abs(self) -> Self {
            <$t>::abs(self)
        }
        #[inline(always)]
        fn to_bits(self) -> $bits {
            <$t>::to_bits(self)
        }
        #[inline(always)]
        fn from_bits(bits: $bits) -> Self {
            <$t>::from_bits(bits)
        }
        #[inline(always)]
        fn shl(a: $bits, shift: u32) -> $bits {
            a << shift
        }
    };
}

macro_rules! scalar_ops {
    ($t:ty, $bits:ty, $sqrt:path, $round:path, $ops:ident) => {
        impl TrigOps for $t {
            type Scalar = $t;
            type Bits = $bits;
            type Mask = bool;

            own_methods!($t, $bits);

            #[inline(always)]
            fn splat(value: $t) -> Self {
                value
            }
            #[inline(always)]
            fn splat_bits(value: u64) -> $bits {
                value as $bits
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                <$t>::min(self, other)
            }
            #[inline(always)]
            fn lt(self, other: Self) -> bool {
                self < other
            }
            #[inline(always)]
            fn not_le(self, other: Self) -> bool {
                #[allow(clippy::neg_cmp_op_on_partial_ord)]
                let outside = !(self <= other);
                outside
            }
            #[inline(always)]
            fn wrapping_sub(a: $bits, b: $bits) -> $bits {
                a.wrapping_sub(b)
            }
            #[inline(always)]
            fn wrapping_add(a: $bits, b: $bits) -> $bits {
                a.wrapping_add(b)
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                $sqrt(self)
            }
            #[inline(always)]
            fn round(self) -> Self {
                $round(self)
            }
            #[inline(always)]
            fn select(mask: bool, if_true: Self, if_false: Self) -> Self {
                if mask {
                    if_true
                } else {
                    if_false
                }
            }
            #[inline(always)]
            fn mul_add(self, a: Self, b: Self) -> Self {
                $ops::mul_add(self, a, b)
            }
            #[inline(always)]
            fn mul_sub(self, a: Self, b: Self) -> Self {
                $ops::mul_sub(self, a, b)
            }
            #[inline(always)]
            fn neg_mul_add(self, a: Self, b: Self) -> Self {
                $ops::neg_mul_add(self, a, b)
            }
        }
    };
}

scalar_ops!(f64, u64, libm::sqrt, libm::round, f64_ops);
scalar_ops!(f32, u32, libm::sqrtf, libm::roundf, f32_ops);

/// `f64`'s multiply-adds: two roundings, always.
mod f64_ops {
    #[inline(always)]
    pub fn mul_add(x: f64, a: f64, b: f64) -> f64 {
        x * a + b
    }
    #[inline(always)]
    pub fn mul_sub(x: f64, a: f64, b: f64) -> f64 {
        x * a - b
    }
    #[inline(always)]
    pub fn neg_mul_add(x: f64, a: f64, b: f64) -> f64 {
        b - x * a
    }
}

/// `f32`'s multiply-adds: with [`FUSED_F32`](super::FUSED_F32), `wide`'s
/// fused `f32x4` operation on one lane (`core` has no `f32::mul_add`; LLVM
/// makes it one scalar `vfmadd`), two roundings otherwise.
mod f32_ops {
    use super::FUSED_F32;
    use wide::f32x4;

    #[inline(always)]
    fn in_one_lane(op: fn(f32x4, f32x4, f32x4) -> f32x4, x: f32, a: f32, b: f32) -> f32 {
        let [fused, ..] = op(f32x4::splat(x), f32x4::splat(a), f32x4::splat(b)).to_array();
        fused
    }
    #[inline(always)]
    pub fn mul_add(x: f32, a: f32, b: f32) -> f32 {
        if FUSED_F32 {
            in_one_lane(f32x4::mul_add, x, a, b)
        } else {
            x * a + b
        }
    }
    #[inline(always)]
    pub fn mul_sub(x: f32, a: f32, b: f32) -> f32 {
        if FUSED_F32 {
            in_one_lane(f32x4::mul_sub, x, a, b)
        } else {
            x * a - b
        }
    }
    #[inline(always)]
    pub fn neg_mul_add(x: f32, a: f32, b: f32) -> f32 {
        if FUSED_F32 {
            in_one_lane(f32x4::mul_neg_add, x, a, b)
        } else {
            b - x * a
        }
    }
}

macro_rules! vector_ops {
    ($t:ty, $scalar:ty, $bits:ty, $bits_scalar:ty, $fused:expr) => {
        impl TrigOps for $t {
            type Scalar = $scalar;
            type Bits = $bits;
            type Mask = $t;

            own_methods!($t, $bits);

            #[inline(always)]
            fn splat(value: $scalar) -> Self {
                <$t>::splat(value)
            }
            #[inline(always)]
            fn splat_bits(value: u64) -> $bits {
                <$bits>::splat(value as $bits_scalar)
            }
            /// `minpd`/`minps`: the second operand where either is NaN, as
            /// the scalar `min` gives `other` for a NaN `self`. (A NaN
            /// `other` does not occur: the kernels pass a constant.)
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                <$t>::fast_min(self, other)
            }
            #[inline(always)]
            fn lt(self, other: Self) -> Self {
                self.simd_lt(other)
            }
            #[inline(always)]
            fn not_le(self, other: Self) -> Self {
                // Ordered `<=` is false for NaN; its complement is true.
                let inside = self.simd_le(other);
                <$t>::from_bits(!inside.to_bits())
            }
            #[inline(always)]
            fn wrapping_sub(a: $bits, b: $bits) -> $bits {
                a - b
            }
            #[inline(always)]
            fn wrapping_add(a: $bits, b: $bits) -> $bits {
                a + b
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            /// `wide`'s, halves away from zero too (a test below holds it
            /// to `libm::round`).
            #[inline(always)]
            fn round(self) -> Self {
                <$t>::round(self)
            }
            #[inline(always)]
            fn select(mask: Self, if_true: Self, if_false: Self) -> Self {
                mask.select(if_true, if_false)
            }
            /// `wide`'s `mul_add` (fused where the target has FMA) when the
            /// type fuses, the product and the sum otherwise.
            #[inline(always)]
            fn mul_add(self, a: Self, b: Self) -> Self {
                if $fused {
                    <$t>::mul_add(self, a, b)
                } else {
                    self * a + b
                }
            }
            #[inline(always)]
            fn mul_sub(self, a: Self, b: Self) -> Self {
                if $fused {
                    <$t>::mul_sub(self, a, b)
                } else {
                    self * a - b
                }
            }
            #[inline(always)]
            fn neg_mul_add(self, a: Self, b: Self) -> Self {
                if $fused {
                    <$t>::mul_neg_add(self, a, b)
                } else {
                    b - self * a
                }
            }
        }
    };
}

vector_ops!(wide::f64x4, f64, wide::u64x4, u64, false);
vector_ops!(wide::f32x8, f32, wide::u32x8, u32, FUSED_F32);

#[cfg(test)]
mod tests {
    //! The kernels on a vector against the same kernels on one number, lane
    //! by lane: results bit for bit, and the slow-path mask where the scalar
    //! flag is set (NaN, infinities, far and cancelling arguments included).
    use crate::{trig, trig_f32};
    use robodyn_testkit::Rng;

    /// Arguments for every branch of the kernels: near multiples of pi/2
    /// (cancellation), the reduction's bounds, signed zeros, non-finite.
    fn specials() -> [f64; 16] {
        let half_pi = core::f64::consts::FRAC_PI_2;
        [
            0.0,
            -0.0,
            core::f64::consts::PI,
            -half_pi,
            3.0 * half_pi + 1e-13,
            1024.0 * half_pi,
            1024.0 * half_pi * (1.0 + f64::EPSILON),
            8192.0,
            8192.5,
            1e7,
            -1e300,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            5e-324,
            core::f64::consts::FRAC_PI_4,
        ]
    }

    /// One test: `$vector`'s `$short_path` against the scalar one, lane by
    /// lane, over 20,000 random vectors with a special value in one lane
    /// each; at least `$slow` lanes must take the slow path and `$fast` not.
    macro_rules! lanes_are_the_scalar_kernel {
        ($test:ident, $vector:ty, $scalar:ty, $lanes:literal, $short_path:path, $seed:literal,
         $slow:literal, $fast:literal) => {
            #[test]
            fn $test() {
                let mut rng = Rng::new($seed);
                let specials = specials().map(|x| x as $scalar);
                let (mut slow_lanes, mut fast_lanes) = (0, 0);
                for round in 0..20_000 {
                    let mut x: [$scalar; $lanes] =
                        core::array::from_fn(|_| rng.uniform(-7.0, 7.0) as $scalar);
                    x[round % $lanes] = specials[round % specials.len()];
                    let (sin, cos, slow) = $short_path(<$vector>::new(x));
                    let (sin, cos, slow) = (sin.to_array(), cos.to_array(), slow.to_array());
                    for lane in 0..$lanes {
                        let (s, c, scalar_slow) = $short_path(x[lane]);
                        let mask = slow[lane].to_bits() != 0;
                        assert_eq!(mask, scalar_slow, "slow mask of {:e}", x[lane]);
                        if scalar_slow {
                            slow_lanes += 1;
                            continue;
                        }
                        fast_lanes += 1;
                        assert_eq!(sin[lane].to_bits(), s.to_bits(), "sin {:e}", x[lane]);
                        assert_eq!(cos[lane].to_bits(), c.to_bits(), "cos {:e}", x[lane]);
                    }
                }
                assert!(
                    slow_lanes > $slow && fast_lanes > $fast,
                    "{slow_lanes} slow, {fast_lanes} fast"
                );
            }
        };
    }

    lanes_are_the_scalar_kernel!(
        f64x4_lanes_are_the_scalar_kernel,
        wide::f64x4,
        f64,
        4,
        trig::short_path,
        11,
        5_000,
        60_000
    );
    lanes_are_the_scalar_kernel!(
        f32x8_lanes_are_the_scalar_kernel,
        wide::f32x8,
        f32,
        8,
        trig_f32::short_path,
        12,
        3_000,
        150_000
    );

    /// `round` on a vector against `libm::round` (`roundf`) on each lane:
    /// halves and their neighbours (`0.5 - ulp`, where `x + 0.5` rounds up
    /// to 1), signed zeros, values where every `f64` is an integer (`2^52`
    /// and beyond), and random values of every size.
    macro_rules! round_is_libm {
        ($test:ident, $vector:ty, $scalar:ty, $lanes:literal, $libm:path, $seed:literal) => {
            #[test]
            fn $test() {
                use super::TrigOps;
                let mut rng = Rng::new($seed);
                let mut values: alloc::vec::Vec<$scalar> = alloc::vec::Vec::new();
                for n in -40..40 {
                    let half = n as $scalar + 0.5;
                    let below = <$scalar>::from_bits(half.abs().to_bits() - 1).copysign(half);
                    let above = <$scalar>::from_bits(half.abs().to_bits() + 1).copysign(half);
                    values.extend([half, below, above, n as $scalar]);
                }
                let exact = (<$scalar>::MANTISSA_DIGITS - 1) as i32;
                let huge = <$scalar>::powi(2.0, exact);
                values.extend([0.0, -0.0, huge, -huge, huge - 0.5, 1.5 * huge, <$scalar>::MAX]);
                values.extend([<$scalar>::NAN, <$scalar>::INFINITY, <$scalar>::MIN_POSITIVE]);
                for _ in 0..20_000 {
                    let size = rng.uniform(-30.0, f64::from(exact) + 8.0);
                    let sign = if rng.uniform(0.0, 1.0) < 0.5 { -1.0 } else { 1.0 };
                    values.push((sign * libm::exp2(size)) as $scalar);
                }
                let (mut integral, mut fractional) = (0, 0);
                for chunk in values.chunks($lanes) {
                    let lanes: [$scalar; $lanes] =
                        core::array::from_fn(|l| chunk.get(l).copied().unwrap_or(0.25));
                    let got = TrigOps::round(<$vector>::new(lanes)).to_array();
                    for (x, got) in lanes.iter().zip(got) {
                        let want = $libm(*x);
                        let same =
                            got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan());
                        assert!(same, "round({x:e}) = {got:e}, libm {want:e}");
                        if *x == want {
                            integral += 1;
                        } else {
                            fractional += 1;
                        }
                    }
                }
                assert!(integral > 1_000 && fractional > 10_000, "{integral}, {fractional}");
            }
        };
    }

    round_is_libm!(f64x4_round_is_libm, wide::f64x4, f64, 4, libm::round, 13);
    round_is_libm!(f32x8_round_is_libm, wide::f32x8, f32, 8, libm::roundf, 14);
}
