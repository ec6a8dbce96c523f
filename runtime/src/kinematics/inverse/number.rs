//! The numbers the branch solver runs on: one `f64`, with `libm`'s
//! functions, or four in [`F64x4`] lanes, with `libm`'s functions on lanes
//! ([`robodyn_core::libm_lanes`], bit for bit in every lane). So the
//! solver is written once, and four samples of a path solved in lanes give
//! the bits that four solves of one sample give (issue 10: the analysis
//! through batches).
//!
//! Where the scalar solver branched, the generic one [`IkNumber::choose`]s:
//! on `f64` that is the branch, so one sample costs what it did; on lanes
//! it evaluates one side when every lane takes it, and both, then a select,
//! when the lanes differ.

use core::ops::{BitAnd, BitOr, Not};
use robodyn_core::lanes::F64x4;
use robodyn_core::Scalar;

/// One `f64` or a vector of them, with what the closed-form inverse
/// kinematics computes with.
pub(crate) trait IkNumber: Scalar {
    /// A comparison's outcome per lane.
    type Mask: Copy
        + BitAnd<Output = Self::Mask>
        + BitOr<Output = Self::Mask>
        + Not<Output = Self::Mask>;

    /// `self < other` (false for NaN).
    fn lt(self, other: Self) -> Self::Mask;
    /// `self <= other` (false for NaN).
    fn le(self, other: Self) -> Self::Mask;
    /// `if_true()` where `mask` is set, `if_false()` elsewhere; each
    /// closure is called only if some lane takes it.
    fn choose(
        mask: Self::Mask,
        if_true: impl FnOnce() -> Self,
        if_false: impl FnOnce() -> Self,
    ) -> Self;
    /// `|x|`.
    fn abs(self) -> Self;
    /// `sqrt(x)`, correctly rounded (IEEE), as `libm::sqrt`.
    fn sqrt(self) -> Self;
    /// `libm::atan2(self, x)`.
    fn atan2(self, x: Self) -> Self;
    /// `libm::hypot(self, y)`.
    fn hypot(self, y: Self) -> Self;
    /// `libm::sincos(self)`: `(sin, cos)`.
    fn sincos(self) -> (Self, Self);
    /// `libm::round(self)`: halves away from zero.
    fn round(self) -> Self;
    /// `libm::copysign(self, sign)`.
    fn copysign(self, sign: Self) -> Self;

    /// `f64::clamp(self, lower, upper)`, NaN kept.
    #[inline(always)]
    fn clamp_to(self, lower: f64, upper: f64) -> Self {
        let (lower, upper) = (Self::constant(lower), Self::constant(upper));
        Self::choose(self.lt(lower), || lower, || Self::choose(upper.lt(self), || upper, || self))
    }
}

impl IkNumber for f64 {
    type Mask = bool;

    #[inline(always)]
    fn lt(self, other: Self) -> bool {
        self < other
    }
    #[inline(always)]
    fn le(self, other: Self) -> bool {
        self <= other
    }
    #[inline(always)]
    fn choose(mask: bool, if_true: impl FnOnce() -> Self, if_false: impl FnOnce() -> Self) -> Self {
        if mask {
            if_true()
        } else {
            if_false()
        }
    }
    #[inline(always)]
    fn abs(self) -> Self {
        libm::fabs(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        libm::sqrt(self)
    }
    #[inline(always)]
    fn atan2(self, x: Self) -> Self {
        libm::atan2(self, x)
    }
    #[inline(always)]
    fn hypot(self, y: Self) -> Self {
        libm::hypot(self, y)
    }
    #[inline(always)]
    fn sincos(self) -> (Self, Self) {
        libm::sincos(self)
    }
    #[inline(always)]
    fn round(self) -> Self {
        libm::round(self)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        libm::copysign(self, sign)
    }
}

impl IkNumber for F64x4 {
    type Mask = wide::f64x4;

    #[inline(always)]
    fn lt(self, other: Self) -> wide::f64x4 {
        self.0.simd_lt(other.0)
    }
    #[inline(always)]
    fn le(self, other: Self) -> wide::f64x4 {
        self.0.simd_le(other.0)
    }
    #[inline(always)]
    fn choose(
        mask: wide::f64x4,
        if_true: impl FnOnce() -> Self,
        if_false: impl FnOnce() -> Self,
    ) -> Self {
        if mask.all() {
            if_true()
        } else if !mask.any() {
            if_false()
        } else {
            F64x4(mask.select(if_true().0, if_false().0))
        }
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F64x4(self.0.abs())
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F64x4(self.0.sqrt())
    }
    #[inline(always)]
    fn atan2(self, x: Self) -> Self {
        F64x4::atan2(self, x)
    }
    #[inline(always)]
    fn hypot(self, y: Self) -> Self {
        F64x4::hypot(self, y)
    }
    #[inline(always)]
    fn sincos(self) -> (Self, Self) {
        self.libm_sincos()
    }
    #[inline(always)]
    fn round(self) -> Self {
        F64x4::round(self)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        // The bits of `|self|` with the sign bit of `sign`, as `libm`.
        let sign_bit = wide::f64x4::splat(-0.0);
        F64x4((self.0 & !sign_bit) | (sign.0 & sign_bit))
    }
}
