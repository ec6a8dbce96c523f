//! The scalar the algorithms are written over.
//!
//! Kept deliberately small (ring operations, constants, one `sin_cos`) so that
//! a symbolic expression type can implement it: `robodyn-codegen` runs the very
//! same [`rnea`](crate::rnea), [`crba`](crate::crba) and
//! [`kinematics`](crate::kinematics) on its symbolic scalar to produce
//! specialised code. The robot's own numbers enter through
//! [`Scalar::constant`], joint variables are ordinary values of the scalar.
//!
//! The supertraits are what nalgebra asks of a matrix entry for products,
//! sums and cross products (`nalgebra::Scalar`, `Zero`, `One` and the
//! closed assigning operators), so that vectors and rotations over any
//! scalar are nalgebra's `Vector3<S>` and `Matrix3<S>`: no second matrix
//! library beside it.

use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};
use num_traits::{One, Zero};

/// A number the dynamics algorithms can compute with. Division is for the
/// forward dynamics (a factorisation of the mass matrix); the inverse
/// dynamics never divide.
pub trait Scalar:
    nalgebra::Scalar
    + Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Zero
    + One
{
    /// A model constant (a D-H length, a mass, an inertia entry, ...).
    fn constant(value: f64) -> Self;

    /// `(sin self, cos self)`. Called once per revolute joint angle.
    fn sin_cos(self) -> (Self, Self);

    /// 1, -1, or 0 for zero (and NaN): the sign in Coulomb friction. Its
    /// derivative is taken as 0 everywhere.
    fn sign(self) -> Self;

    /// `[(sin a, cos a), (sin b, cos b)]`: two joints' angles at once, for a
    /// scalar that can do them together (two SIMD lanes for `f64`).
    #[inline(always)]
    fn sin_cos_pair(a: Self, b: Self) -> [(Self, Self); 2] {
        [a.sin_cos(), b.sin_cos()]
    }

    /// Whether products with a constant zero and one cost nothing, as for a
    /// symbolic scalar that folds them. Where two groupings of the same
    /// arithmetic exist, the algorithms pick the one that is cheaper on
    /// sparse constants when this is true and the one that is cheaper on
    /// dense numbers (and vectorises better) when it is false; the results
    /// agree to rounding, and the tests compare the two.
    const FOLDS_CONSTANTS: bool = false;
}

impl Scalar for f64 {
    #[inline(always)]
    fn constant(value: f64) -> Self {
        value
    }

    /// [`crate::trig::sin_cos`]: the generated code's sine and cosine, so
    /// that the generic solver is measured with the same trigonometry.
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        crate::trig::sin_cos(self)
    }

    #[inline(always)]
    fn sign(self) -> Self {
        sign(self)
    }

    /// [`crate::trig::sin_cos_n`] of the two, bit-identical to two
    /// [`crate::trig::sin_cos`] calls.
    #[inline(always)]
    fn sin_cos_pair(a: Self, b: Self) -> [(Self, Self); 2] {
        let ([sin_a, sin_b], [cos_a, cos_b]) = crate::trig::sin_cos_n([a, b]);
        [(sin_a, cos_a), (sin_b, cos_b)]
    }
}

/// 1, -1, or 0 for zero and NaN, branch-free: the sign of a velocity is as
/// good as random to a branch predictor, and a mispredicted branch per
/// joint would cost more than the rest of the friction model.
#[inline(always)]
pub fn sign(x: f64) -> f64 {
    f64::from(u8::from(x > 0.0)) - f64::from(u8::from(x < 0.0))
}

/// `(sin x, cos x)` of a *model constant* (a D-H twist or a fixed joint angle),
/// with values within a few ulps of 0, 1 or -1 snapped to them exactly.
///
/// `cos(pi/2)` is `6.1e-17` in floating point; keeping it would leave terms
/// like `6.1e-17 * x` in generated code and lose the structural zeros that make
/// customised dynamics cheap. The snap tolerance (4 ulps of 1) is far below
/// any angle a robot file can mean: `sin(1e-15 rad)` is not a physical twist.
pub fn exact_sin_cos(angle: f64) -> (f64, f64) {
    let (s, c) = libm::sincos(angle);
    (snap_unit(s), snap_unit(c))
}

/// Snap a value within `4 * f64::EPSILON` of 0, 1 or -1 to that value.
pub fn snap_unit(x: f64) -> f64 {
    const TOL: f64 = 4.0 * f64::EPSILON;
    if x.abs() < TOL {
        0.0
    } else if (x - 1.0).abs() < TOL {
        1.0
    } else if (x + 1.0).abs() < TOL {
        -1.0
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn right_angles_are_exact() {
        assert_eq!(exact_sin_cos(core::f64::consts::FRAC_PI_2), (1.0, 0.0));
        assert_eq!(exact_sin_cos(-core::f64::consts::FRAC_PI_2), (-1.0, 0.0));
        assert_eq!(exact_sin_cos(core::f64::consts::PI), (0.0, -1.0));
        assert_eq!(exact_sin_cos(0.0), (0.0, 1.0));
        let (s, c) = exact_sin_cos(0.3);
        assert_eq!((s, c), libm::sincos(0.3));
    }
}
