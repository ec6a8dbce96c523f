//! Dual numbers: a value and its derivatives along `K` directions, carried
//! through any algorithm written over [`Scalar`] (forward-mode automatic
//! differentiation).
//!
//! Run Newton–Euler on `Dual<f64, N>` with `q_j` seeded by the unit tangent
//! `e_j` and every torque comes out with its row of `d tau / d q`: exact
//! derivatives from the one algorithm, no second hand-written copy. Run it
//! on `Dual<Sym, 1>`, one direction at a time, and the code generator traces
//! the derivatives into straight-line code.
//!
//! The derivative of `sign` (Coulomb friction) is taken as 0 everywhere.

use crate::Scalar;
use core::fmt;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};
use num_traits::{One, Zero};

/// `value + sum_k tangent[k] eps_k`, with `eps_j eps_k = 0`.
#[derive(Clone, Copy, PartialEq)]
pub struct Dual<S, const K: usize> {
    /// the value
    pub value: S,
    /// its derivatives along the `K` directions
    pub tangent: [S; K],
}

impl<S: Scalar, const K: usize> Dual<S, K> {
    /// A value that does not vary.
    #[inline(always)]
    pub fn constant_value(value: S) -> Self {
        Dual { value, tangent: [S::zero(); K] }
    }

    /// A value that varies along direction `k` with unit rate.
    #[inline(always)]
    pub fn variable(value: S, k: usize) -> Self {
        let mut tangent = [S::zero(); K];
        if let Some(t) = tangent.get_mut(k) {
            *t = S::one();
        }
        Dual { value, tangent }
    }

    /// `f(value)` with derivative `f'(value)` times the tangent.
    #[inline(always)]
    fn chain(self, value: S, derivative: S) -> Self {
        Dual { value, tangent: self.tangent.map(|t| derivative * t) }
    }
}

impl<S: fmt::Debug, const K: usize> fmt::Debug for Dual<S, K> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Dual({:?}, {:?})", self.value, self.tangent)
    }
}

impl<S: Scalar, const K: usize> Add for Dual<S, K> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        let mut tangent = self.tangent;
        for (t, o) in tangent.iter_mut().zip(o.tangent) {
            *t += o;
        }
        Dual { value: self.value + o.value, tangent }
    }
}

impl<S: Scalar, const K: usize> Sub for Dual<S, K> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        let mut tangent = self.tangent;
        for (t, o) in tangent.iter_mut().zip(o.tangent) {
            *t -= o;
        }
        Dual { value: self.value - o.value, tangent }
    }
}

impl<S: Scalar, const K: usize> Mul for Dual<S, K> {
    type Output = Self;
    /// `(a b)' = a' b + a b'`.
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        let mut tangent = self.tangent;
        for (t, o_t) in tangent.iter_mut().zip(o.tangent) {
            *t = *t * o.value + self.value * o_t;
        }
        Dual { value: self.value * o.value, tangent }
    }
}

impl<S: Scalar, const K: usize> Div for Dual<S, K> {
    type Output = Self;
    /// `(a / b)' = (a' - (a / b) b') / b`.
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let value = self.value / o.value;
        let mut tangent = self.tangent;
        for (t, o_t) in tangent.iter_mut().zip(o.tangent) {
            *t = (*t - value * o_t) / o.value;
        }
        Dual { value, tangent }
    }
}

impl<S: Scalar, const K: usize> Neg for Dual<S, K> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Dual { value: -self.value, tangent: self.tangent.map(|t| -t) }
    }
}

macro_rules! assign {
    ($($trait:ident $method:ident $op:tt;)*) => {$(
        impl<S: Scalar, const K: usize> $trait for Dual<S, K> {
            #[inline(always)]
            fn $method(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    )*};
}

assign! {
    AddAssign add_assign +;
    SubAssign sub_assign -;
    MulAssign mul_assign *;
    DivAssign div_assign /;
}

impl<S: Scalar, const K: usize> Zero for Dual<S, K> {
    #[inline(always)]
    fn zero() -> Self {
        Self::constant_value(S::zero())
    }

    fn is_zero(&self) -> bool {
        self.value.is_zero() && self.tangent.iter().all(Zero::is_zero)
    }
}

impl<S: Scalar, const K: usize> One for Dual<S, K> {
    #[inline(always)]
    fn one() -> Self {
        Self::constant_value(S::one())
    }
}

impl<S: Scalar, const K: usize> Scalar for Dual<S, K> {
    const FOLDS_CONSTANTS: bool = S::FOLDS_CONSTANTS;

    #[inline(always)]
    fn constant(value: f64) -> Self {
        Self::constant_value(S::constant(value))
    }

    /// `sin' = cos`, `cos' = -sin`.
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.value.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }

    /// The sign, with derivative 0.
    #[inline(always)]
    fn sign(self) -> Self {
        Self::constant_value(self.value.sign())
    }

    #[inline(always)]
    fn sin_cos_pair(a: Self, b: Self) -> [(Self, Self); 2] {
        let [(sa, ca), (sb, cb)] = S::sin_cos_pair(a.value, b.value);
        [(a.chain(sa, ca), a.chain(ca, -sa)), (b.chain(sb, cb), b.chain(cb, -sb))]
    }
}
