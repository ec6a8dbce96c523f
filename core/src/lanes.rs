//! SIMD lanes: one value holding several states, so that one pass of the
//! dynamics computes them all ([`F64x4`]: four `f64` states, [`F32x8`]:
//! eight `f32` states).
//!
//! The lanes are `wide`'s `f64x4` and `f32x8` (SSE2 pairs on the default
//! x86-64 target, one AVX register with `-C target-cpu=native` on a CPU
//! that has it, NEON on aarch64). Every operation is the scalar type's
//! IEEE operation lane by lane (a multiply-add is fused in `F32x8` exactly
//! where it is in `f32`, [`crate::trig_ops::FUSED_F32`], and never in
//! `F64x4`), and `sin_cos`
//! is the scalar kernel ([`crate::trig`], [`crate::trig_f32`]), written once
//! over [`crate::trig_ops::TrigOps`], on the whole vector: so each lane of a
//! result is bit for bit what the scalar type gives for that state
//! (`robodyn::batch`'s guarantee rests on this).

use crate::trig_ops::TrigOps;
use crate::{Real, Scalar};
use core::fmt;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};
use nalgebra::SMatrix;
use num_traits::{One, Zero};

macro_rules! lanes {
    (
        $(#[$doc:meta])*
        $name:ident($simd:ty), $scalar:ty, $lanes:literal, $short_path:path, $slow_lanes:path,
        fuses: $fuses:expr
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

            #[inline(always)]
            fn is_zero(&self) -> bool {
                // nalgebra's matrix products ask this of their constant
                // factors in their inner loops: it has to inline.
                self.0.simd_eq(<$simd>::splat(0.0)).all()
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

            /// The scalar kernel on the lanes ([`Real::sin_cos_n`] of one angle).
            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                let ([sin], [cos]) = <Self as Real>::sin_cos_n([self]);
                (sin, cos)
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

            /// Where `$fuses` (`F32x8`: where `f32` fuses, with the
            /// same [`TrigOps`] operation as `f32`), fused; otherwise (always
            /// for `F64x4`) the two operations as [`Real`] writes them. The
            /// same for the three below.
            #[inline(always)]
            fn plus_product(self, x: Self, y: Self) -> Self {
                if $fuses {
                    $name(TrigOps::mul_add(x.0, y.0, self.0))
                } else {
                    self + x * y
                }
            }

            #[inline(always)]
            fn minus_product(self, x: Self, y: Self) -> Self {
                if $fuses {
                    $name(TrigOps::neg_mul_add(x.0, y.0, self.0))
                } else {
                    self - x * y
                }
            }

            #[inline(always)]
            fn product_plus(self, y: Self, c: Self) -> Self {
                if $fuses {
                    $name(TrigOps::mul_add(self.0, y.0, c.0))
                } else {
                    self * y + c
                }
            }

            #[inline(always)]
            fn product_minus(self, y: Self, c: Self) -> Self {
                if $fuses {
                    $name(TrigOps::mul_sub(self.0, y.0, c.0))
                } else {
                    self * y - c
                }
            }

            #[inline(always)]
            fn from_lanes(lane: impl FnMut(usize) -> $scalar) -> Self {
                Self::from_array(core::array::from_fn(lane))
            }

            #[inline(always)]
            fn lane(self, i: usize) -> $scalar {
                self.to_array().get(i).copied().unwrap_or(0.0)
            }

            /// The short path of every angle first, then, only if some lane
            /// of some angle needs it, the slow path for those lanes alone
            /// (so that one branch, not one per angle, separates the angles'
            /// kernels, and they overlap; and a joint held at pi costs its
            /// own lane's slow path, not every angle's again).
            #[inline(always)]
            fn sin_cos_n<const N: usize>(x: [Self; N]) -> ([Self; N], [Self; N]) {
                let mut sin = [Self::default(); N];
                let mut cos = [Self::default(); N];
                // Which angles have a lane that needs the slow path.
                let mut slow = [false; N];
                let angles = x.iter().zip(sin.iter_mut()).zip(cos.iter_mut()).zip(slow.iter_mut());
                for (((x, s), c), slow) in angles {
                    let (sin_lanes, cos_lanes, slow_lanes) = $short_path(x.0);
                    *slow = slow_lanes.any();
                    (*s, *c) = ($name(sin_lanes), $name(cos_lanes));
                }
                if slow.contains(&true) {
                    let angles = x.iter().zip(sin.iter_mut()).zip(cos.iter_mut()).zip(slow);
                    for (((x, s), c), _) in angles.filter(|(_, slow)| *slow) {
                        let (mut sin_lanes, mut cos_lanes) = (s.to_array(), c.to_array());
                        $slow_lanes(&x.to_array(), &mut sin_lanes, &mut cos_lanes);
                        (*s, *c) = (Self::from_array(sin_lanes), Self::from_array(cos_lanes));
                    }
                }
                (sin, cos)
            }

            /// With AVX, `LANES` entries at a time: one row of `LANES`
            /// consecutive entries from each state, then a `LANES` x `LANES`
            /// transpose in registers (full-width loads, `wide`'s
            /// `transpose`); without it (SSE2, where `wide` transposes through
            /// memory), entry by entry. Missing states are zero.
            #[inline(always)]
            fn pack<const R: usize, const C: usize>(
                states: &[SMatrix<$scalar, R, C>],
            ) -> SMatrix<Self, R, C> {
                let mut packed = SMatrix::<Self, R, C>::zeros();
                let by_blocks = cfg!(target_feature = "avx");
                // A whole array of `LANES` states lets the lane loops unroll.
                match <&[SMatrix<$scalar, R, C>; $lanes]>::try_from(states) {
                    Ok(states) => Self::pack_into(packed.as_mut_slice(), states, by_blocks),
                    Err(_) => Self::pack_into(packed.as_mut_slice(), states, by_blocks),
                }
                packed
            }

            /// As [`Real::pack`] does it, the other way round: with AVX a
            /// transpose in registers, then one row of consecutive entries
            /// into each state; without it entry by entry.
            #[inline(always)]
            fn unpack<const R: usize, const C: usize>(
                packed: &SMatrix<Self, R, C>,
                out: &mut [SMatrix<$scalar, R, C>],
            ) {
                let by_blocks = cfg!(target_feature = "avx");
                match <&mut [SMatrix<$scalar, R, C>; $lanes]>::try_from(&mut *out) {
                    Ok(out) => Self::unpack_from(packed.as_slice(), out, by_blocks),
                    Err(_) => Self::unpack_from(packed.as_slice(), out, by_blocks),
                }
            }
        }

        impl $name {
            /// [`Real::pack`] into `packed` from `states` (lane `l` from
            /// `states[l]`, zero where there is none), by blocks and
            /// transposes or entry by entry. Entry by entry goes through
            /// whole arrays of lanes (`from_array`, `to_array`), not through
            /// the trait's default, which takes one `lane(i)` at a time and
            /// compiles to more instructions.
            #[inline(always)]
            fn pack_into<const R: usize, const C: usize>(
                packed: &mut [$name],
                states: &[SMatrix<$scalar, R, C>],
                by_blocks: bool,
            ) {
                if by_blocks {
                    Self::pack_blocks(packed, states);
                    return;
                }
                for (entry, value) in packed.iter_mut().enumerate() {
                    let mut lanes = [0.0; $lanes];
                    for (lane, state) in lanes.iter_mut().zip(states) {
                        if let Some(x) = state.as_slice().get(entry) {
                            *lane = *x;
                        }
                    }
                    *value = Self::from_array(lanes);
                }
            }

            /// [`Real::unpack`] of `packed` into `out`, by blocks and
            /// transposes or entry by entry.
            #[inline(always)]
            fn unpack_from<const R: usize, const C: usize>(
                packed: &[$name],
                out: &mut [SMatrix<$scalar, R, C>],
                by_blocks: bool,
            ) {
                if by_blocks {
                    Self::unpack_blocks(packed, out);
                    return;
                }
                for (entry, value) in packed.iter().enumerate() {
                    for (state, x) in out.iter_mut().zip(value.to_array()) {
                        if let Some(slot) = state.as_mut_slice().get_mut(entry) {
                            *slot = x;
                        }
                    }
                }
            }

            /// The entries of `packed` (column-major), `LANES` at a time, from
            /// `states` (lane `l` from `states[l]`, zero where there is none).
            /// The states are one run of memory, so a row of `LANES`
            /// entries of a state is one load even where it runs on into the
            /// next state (PUMA 560: 6 entries, 8 `f32` lanes): the entries
            /// past the state's own land in columns that are dropped. Only a
            /// row that would run past the last state is copied entry by
            /// entry, padded with zeros (a row built in memory entry by entry
            /// and loaded whole cannot be forwarded from the stores, and
            /// costs more than the load it replaces).
            #[inline(always)]
            fn pack_blocks<const R: usize, const C: usize>(
                packed: &mut [$name],
                states: &[SMatrix<$scalar, R, C>],
            ) {
                let size = R * C;
                if size == 0 {
                    return;
                }
                // (Not empty: `cast_slice` is defined for these sizes.)
                let flat: &[$scalar] = bytemuck::cast_slice(states);
                let row = |lane: usize, start: usize| -> $simd {
                    let at = lane * size + start;
                    if lane >= states.len() {
                        return <$simd>::splat(0.0);
                    }
                    if let Some(row) = flat.get(at..).and_then(|rest| rest.first_chunk::<$lanes>()) {
                        return <$simd>::from(*row);
                    }
                    let mut row = [0.0; $lanes];
                    let own = flat.get(at..lane * size + size).unwrap_or(&[]);
                    for (x, y) in row.iter_mut().zip(own) {
                        *x = *y;
                    }
                    <$simd>::from(row)
                };
                for (block, values) in packed.chunks_mut($lanes).enumerate() {
                    // (A loop, not `array::from_fn`, which LLVM left as a call per row.)
                    let mut rows = [<$simd>::splat(0.0); $lanes];
                    for (lane, r) in rows.iter_mut().enumerate() {
                        *r = row(lane, block * $lanes);
                    }
                    for (value, column) in values.iter_mut().zip(<$simd>::transpose(rows)) {
                        *value = $name(column);
                    }
                }
            }

            /// The lanes of `packed`'s entries, `LANES` entries at a time,
            /// into the states of `out` (lane `l` into `out[l]`, as many as
            /// `out` holds).
            #[inline(always)]
            fn unpack_blocks<const R: usize, const C: usize>(
                packed: &[$name],
                out: &mut [SMatrix<$scalar, R, C>],
            ) {
                let (blocks, rest) = packed.as_chunks::<$lanes>();
                for (block, values) in blocks.iter().enumerate() {
                    let rows = <$simd>::transpose(values.map(|value| value.0));
                    for (state, row) in out.iter_mut().zip(rows) {
                        if let Some(slot) = state.as_mut_slice().as_chunks_mut::<$lanes>().0.get_mut(block) {
                            *slot = row.to_array();
                        }
                    }
                }
                if rest.is_empty() {
                    return;
                }
                let mut columns = [<$simd>::splat(0.0); $lanes];
                for (column, value) in columns.iter_mut().zip(rest) {
                    *column = value.0;
                }
                for (state, row) in out.iter_mut().zip(<$simd>::transpose(columns)) {
                    let tail = state.as_mut_slice().as_chunks_mut::<$lanes>().1;
                    // One copy of the row's first entries, not an entry at a
                    // time: two stores for the 6 `f32` of a PUMA 560 state.
                    if let Some(row) = row.to_array().get(..tail.len()) {
                        tail.copy_from_slice(row);
                    }
                }
            }
        }
    };
}

lanes! {
    /// Four `f64` states in one value.
    F64x4(wide::f64x4), f64, 4, crate::trig::short_path,
    crate::trig::slow_lanes_4, fuses: false
}

impl F64x4 {
    /// `atan2(self, x)` in each lane, `libm::atan2` bit for bit
    /// ([`crate::libm_lanes`]), as [`f64::atan2`] is `atan2(self, other)`.
    #[inline(always)]
    pub fn atan2(self, x: Self) -> Self {
        F64x4(crate::libm_lanes::atan2_f64x4(self.0, x.0))
    }

    /// `hypot(self, y)` in each lane, `libm::hypot` bit for bit
    /// ([`crate::libm_lanes`]).
    #[inline(always)]
    pub fn hypot(self, y: Self) -> Self {
        F64x4(crate::libm_lanes::hypot_f64x4(self.0, y.0))
    }

    /// `(sin, cos)` of each lane, `libm::sincos` bit for bit
    /// ([`crate::libm_lanes`]). ([`crate::Scalar::sin_cos`] is robodyn's own
    /// kernel, which the dynamics take: within 1 ulp of this.)
    #[inline(always)]
    pub fn libm_sincos(self) -> (Self, Self) {
        let (sin, cos) = crate::libm_lanes::sincos_f64x4(self.0);
        (F64x4(sin), F64x4(cos))
    }

    /// Each lane to the nearest integer, halves away from zero:
    /// `libm::round` bit for bit.
    #[inline(always)]
    pub fn round(self) -> Self {
        F64x4(self.0.round())
    }
}

lanes! {
    /// Eight `f32` states in one value.
    F32x8(wide::f32x8), f32, 8, crate::trig_f32::short_path,
    crate::trig_f32::slow_lanes_n, fuses: crate::trig_ops::FUSED_F32
}

#[cfg(test)]
mod tests {
    //! Both ways of packing and unpacking (by blocks and transposes, which
    //! builds with AVX take, and entry by entry), on every target: lane `l`
    //! of entry `e` is entry `e` of state `l`, zero past the last state.

    use super::{F32x8, F64x4};
    use crate::Real;
    use nalgebra::SMatrix;

    /// Distinct values, signed zeros and a NaN payload among them, so that
    /// a misplaced or rounded entry shows in the bits.
    fn value(lane: usize, entry: usize) -> f64 {
        match (lane + entry) % 11 {
            3 => -0.0,
            7 => f64::from_bits(0x7ff8_0000_0000_0abc),
            _ => (lane * 1000 + entry) as f64 + 0.25,
        }
    }

    macro_rules! round_trip {
        ($name:ident, $lanes:ty, $scalar:ty, $r:literal, $c:literal) => {{
            for count in 0..=<$lanes as Real>::LANES {
                let all: [SMatrix<$scalar, $r, $c>; 8] = core::array::from_fn(|l| {
                    SMatrix::from_fn(|i, j| value(l, i + $r * j) as $scalar)
                });
                let states = &all[..count];
                for by_blocks in [false, true] {
                    let mut packed = SMatrix::<$lanes, $r, $c>::zeros();
                    <$lanes>::pack_into(packed.as_mut_slice(), states, by_blocks);
                    for (entry, packed) in packed.as_slice().iter().enumerate() {
                        for (lane, got) in packed.to_array().into_iter().enumerate() {
                            let want = if lane < count { value(lane, entry) as $scalar } else { 0.0 };
                            assert_eq!(
                                got.to_bits(),
                                want.to_bits(),
                                "{} {}x{} pack, {count} states, by blocks {by_blocks}, entry {entry}, lane {lane}",
                                stringify!($name),
                                $r,
                                $c
                            );
                        }
                    }
                    let mut out = [SMatrix::<$scalar, $r, $c>::repeat(9.0); 8];
                    <$lanes>::unpack_from(packed.as_slice(), &mut out[..count], by_blocks);
                    let untouched = out[count..].iter().all(|m| m.iter().all(|x| *x == 9.0));
                    assert!(untouched, "{} unpack wrote past {count} states", stringify!($name));
                    for (state, (got, want)) in out.iter().zip(states).enumerate() {
                        let same = got.iter().zip(want.iter()).all(|(a, b)| a.to_bits() == b.to_bits());
                        assert!(same, "{} unpack, state {state}, by blocks {by_blocks}", stringify!($name));
                    }
                }
            }
        }};
    }

    #[test]
    fn both_ways_of_packing_put_each_state_in_its_lane() {
        round_trip!(F64x4, F64x4, f64, 6, 1);
        round_trip!(F64x4, F64x4, f64, 6, 6);
        round_trip!(F64x4, F64x4, f64, 7, 7);
        round_trip!(F64x4, F64x4, f64, 3, 1);
        round_trip!(F32x8, F32x8, f32, 6, 1);
        round_trip!(F32x8, F32x8, f32, 6, 6);
        round_trip!(F32x8, F32x8, f32, 7, 7);
        round_trip!(F32x8, F32x8, f32, 12, 1);
    }
}
