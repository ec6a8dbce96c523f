//! # robodyn
//!
//! Robot dynamics from a Denavit–Hartenberg table. This is the crate users
//! depend on: it re-exports [`robodyn_core`] (the model, the loader, the
//! [`Dynamics`] trait and the generic [`NewtonEuler`] solver) and, with the
//! `macros` feature, `#[robot_dynamics("arm.yaml")]`, which generates
//! specialised, allocation-free dynamics for one robot at compile time.
#![no_std]
#![forbid(unsafe_code)]
// No panics in library code: an index, `unwrap`, `expect` or `panic!` is
// rewritten so that it cannot fail, or allowed locally with the reason it
// cannot. Tests and benchmarks may still use them.
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic, clippy::indexing_slicing)
)]

#[cfg(feature = "std")]
extern crate std;

pub use robodyn_core::*;
pub mod analysis;
pub mod batch;
pub mod kinematics;
pub mod simulation;
pub mod trajectory;

#[cfg(feature = "macros")]
pub use robodyn_macros::robot_dynamics;

/// No NaN and no infinity among `values`. `x * 0` is ±0 for a finite `x`
/// and NaN otherwise, so one sum decides, without a branch per value: a
/// `bool` on `f64`, a mask per lane on [`F64x4`](robodyn_core::lanes::F64x4)
/// (the joint rates of four samples at once). Pass slices
/// (`as_slice().iter()`), not nalgebra's matrix iterators, where it runs
/// per sample.
#[inline(always)]
pub(crate) fn all_finite<'a, S: kinematics::inverse::IkNumber + 'a>(
    values: impl IntoIterator<Item = &'a S>,
) -> S::Mask {
    let zero = S::zero();
    values.into_iter().fold(zero, |sum, &x| sum + x * zero).le(zero)
}

/// What generated code needs from the runtime. Not a public API: its contents
/// change with the code generator.
#[doc(hidden)]
pub mod __private {
    pub use nalgebra::{ArrayStorage, Isometry3, SMatrix, SVector};
    pub use robodyn_core::Dynamics;

    /// The tool pose from its rotation matrix and translation (the rotation
    /// becomes a unit quaternion, as [`robodyn_core::Transform::to_isometry`]).
    #[inline]
    pub fn isometry(rotation: SMatrix<f64, 3, 3>, translation: SVector<f64, 3>) -> Isometry3<f64> {
        robodyn_core::Transform { rotation, translation }.to_isometry()
    }

    /// A vector from its entries.
    #[inline(always)]
    pub const fn vector<T: Copy, const N: usize>(entries: [T; N]) -> SVector<T, N> {
        SVector::from_array_storage(ArrayStorage([entries]))
    }

    /// A matrix from its columns.
    #[inline(always)]
    pub const fn matrix<T: Copy, const R: usize, const C: usize>(
        columns: [[T; R]; C],
    ) -> SMatrix<T, R, C> {
        SMatrix::from_array_storage(ArrayStorage(columns))
    }

    /// The entries of a vector, copied out (no index, so no bounds check):
    /// generated code reads its inputs through this rather than through
    /// nalgebra's storage.
    #[inline(always)]
    pub const fn entries<T: Copy, const N: usize>(vector: &SVector<T, N>) -> [T; N] {
        let [column] = vector.data.0;
        column
    }

    /// 1, -1, or 0 for zero and NaN, branch-free: the sign in
    /// [`robodyn_core::dynamics::friction_torque`], which generated code
    /// writes out.
    pub use robodyn_core::scalar::sign;

    /// `(sin x, cos x)` within 1 ulp of `libm::sincos` and faster
    /// (branch-free quadrant), and the same for several angles at once
    /// (`robodyn_core::trig`).
    pub use robodyn_core::trig::sin_cos;

    /// The sines and cosines of several angles at once, as generated `f64`
    /// code calls it: [`robodyn_core::Real::sin_cos_n`] of `f64` (SIMD
    /// pairs, any count).
    #[inline(always)]
    pub fn sin_cos_n<const N: usize>(angles: [f64; N]) -> ([f64; N], [f64; N]) {
        <f64 as robodyn_core::Real>::sin_cos_n(angles)
    }
}
