//! SIMD lanes: one value holding several states, so that one pass of the
//! dynamics computes them all ([`F64x4`]: four `f64` states, [`F32x8`]:
//! eight `f32` states).
//!
//! The lanes are `wide`'s `f64x4` and `f32x8` (SSE2 pairs on the default
//! x86-64 target, one AVX register with `-C target-cpu=native` on a CPU
//! that has it, NEON on aarch64). Every operation is the scalar type's
//! IEEE operation lane by lane, with no fused multiply-add, and `sin_cos`
//! is the scalar kernel ([`crate::trig`], [`crate::trig_f32`]) over the
//! lanes: so each lane of a result is bit for bit what the scalar type
//! gives for that state (`robodyn::batch`'s guarantee rests on this).

use crate::{Real, Scalar};
use core::fmt;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};
use nalgebra::SMatrix;
use num_traits::{One, Zero};

macro_rules! lanes {
    (
        $(#[$doc:meta])*
        $name:ident($simd:ty), $scalar:ty, $lanes:literal, $trig:path
    ) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Default, PartialEq)]
        #[repr(transparent)]
        pub struct $name(pub $simd);

        impl $name {
            /// Every lane `value`.
            #[inline(always)]
            pub fn splat(value: $scalar) -> Self {
                $name(<$simd>::splat(value))
            }

            /// From the lanes' values.
            #[inline(always)]
            pub fn from_array(values: [$scalar; $lanes]) -> Self {
                $name(<$simd>::from(values))
            }

            /// The lanes' values.
            #[inline(always)]
            pub fn to_array(self) -> [$scalar; $lanes] {
                self.0.to_array()
            }
        }

        impl fmt::Debug for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "{}({:?})", stringify!($name), self.to_array())
            }
        }

        impl Add for $name {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                $name(self.0 + o.0)
            }
        }

        impl Sub for $name {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                $name(self.0 - o.0)
            }
        }

        impl Mul for $name {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: Self) -> Self {
                $name(self.0 * o.0)
            }
        }

        impl Div for $name {
            type Output = Self;
            #[inline(always)]
            fn div(self, o: Self) -> Self {
                $name(self.0 / o.0)
            }
        }

        impl DivAssign for $name {
            #[inline(always)]
            fn div_assign(&mut self, o: Self) {
                *self = *self / o;
            }
        }

        /// A flip of each lane's sign bit, as the scalar `-x` (so `-0.0`
        /// where the lane is `0.0`).
        impl Neg for $name {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                $name(-self.0)
            }
        }

        impl AddAssign for $name {
            #[inline(always)]
            fn add_assign(&mut self, o: Self) {
                *self = *self + o;
            }
        }

        impl SubAssign for $name {
            #[inline(always)]
            fn sub_assign(&mut self, o: Self) {
                *self = *self - o;
            }
        }

        impl MulAssign for $name {
            #[inline(always)]
            fn mul_assign(&mut self, o: Self) {
                *self = *self * o;
            }
        }

        impl Zero for $name {
            #[inline(always)]
            fn zero() -> Self {
                Self::splat(0.0)
            }

            fn is_zero(&self) -> bool {
                self.to_array().iter().all(|x| *x == 0.0)
            }
        }

        impl One for $name {
            #[inline(always)]
            fn one() -> Self {
                Self::splat(1.0)
            }
        }

        impl Scalar for $name {
            /// `value` (rounded to the lane type) in every lane.
            #[inline(always)]
            fn constant(value: f64) -> Self {
                Self::splat(<$scalar as Scalar>::constant(value))
            }

            /// The scalar kernel over the lanes.
            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                let (sin, cos) = $trig(self.to_array());
                (Self::from_array(sin), Self::from_array(cos))
            }

            /// Lane by lane `(x > 0) - (x < 0)`: 1, -1, or 0 for zero and NaN.
            #[inline(always)]
            fn sign(self) -> Self {
                let one = <$simd>::splat(1.0);
                let positive = self.0.simd_gt(<$simd>::splat(0.0)) & one;
                let negative = self.0.simd_lt(<$simd>::splat(0.0)) & one;
                $name(positive - negative)
            }
        }

        impl Real for $name {
            type Lane = $scalar;
            const LANES: usize = $lanes;

            #[inline(always)]
            fn from_lanes(lane: impl FnMut(usize) -> $scalar) -> Self {
                Self::from_array(core::array::from_fn(lane))
            }

            #[inline(always)]
            fn lane(self, i: usize) -> $scalar {
                self.to_array().get(i).copied().unwrap_or(0.0)
            }

            /// Entry by entry: the lanes of one entry of every state, then
            /// one vector (a whole pass through arrays of `LANES` states,
            /// so that the lane loop unrolls).
            #[inline(always)]
            fn pack<const R: usize, const C: usize>(
                states: &[SMatrix<$scalar, R, C>],
            ) -> SMatrix<Self, R, C> {
                let mut packed = SMatrix::<Self, R, C>::zeros();
                if let Ok(states) = <&[SMatrix<$scalar, R, C>; $lanes]>::try_from(states) {
                    for (entry, value) in packed.as_mut_slice().iter_mut().enumerate() {
                        let mut lanes = [0.0; $lanes];
                        for (lane, state) in lanes.iter_mut().zip(states.iter()) {
                            if let Some(x) = state.as_slice().get(entry) {
                                *lane = *x;
                            }
                        }
                        *value = Self::from_array(lanes);
                    }
                    return packed;
                }
                for (entry, value) in packed.as_mut_slice().iter_mut().enumerate() {
                    let mut lanes = [0.0; $lanes];
                    for (lane, state) in lanes.iter_mut().zip(states) {
                        if let Some(x) = state.as_slice().get(entry) {
                            *lane = *x;
                        }
                    }
                    *value = Self::from_array(lanes);
                }
                packed
            }

            /// Entry by entry: one vector's lanes into that entry of each
            /// state (a whole pass through an array of `LANES` states).
            #[inline(always)]
            fn unpack<const R: usize, const C: usize>(
                packed: &SMatrix<Self, R, C>,
                out: &mut [SMatrix<$scalar, R, C>],
            ) {
                if let Ok(out) = <&mut [SMatrix<$scalar, R, C>; $lanes]>::try_from(&mut *out) {
                    for (entry, value) in packed.as_slice().iter().enumerate() {
                        for (state, x) in out.iter_mut().zip(value.to_array()) {
                            if let Some(slot) = state.as_mut_slice().get_mut(entry) {
                                *slot = x;
                            }
                        }
                    }
                    return;
                }
                for (entry, value) in packed.as_slice().iter().enumerate() {
                    for (state, x) in out.iter_mut().zip(value.to_array()) {
                        if let Some(slot) = state.as_mut_slice().get_mut(entry) {
                            *slot = x;
                        }
                    }
                }
            }
        }
    };
}

lanes! {
    /// Four `f64` states in one value.
    F64x4(wide::f64x4), f64, 4, crate::trig::sin_cos_n
}

lanes! {
    /// Eight `f32` states in one value.
    F32x8(wide::f32x8), f32, 8, crate::trig_f32::sin_cos_n
}
