//! Many states at once: the dynamics of a slice of states, several states
//! per pass through SIMD lanes ([`robodyn_core::lanes`]).
//!
//! ```text
//! batch::inverse_dynamics(&robot, &q, &qd, &qdd, &mut tau)?   F64x4: four f64 states per pass
//! batch::mass_matrix(&robot, &q, &mut m)?
//! batch::gravity(&robot, &q, &mut g)?, batch::coriolis(...)
//! Batch::<F32x8>::inverse_dynamics(...)                       any lane type, e.g. eight f32 states
//! ```
//!
//! `robot` is anything that implements [`Dynamics<N, S>`] for the lane
//! type: the code `#[robot_dynamics]` generates and the generic
//! [`NewtonEuler`](robodyn_core::NewtonEuler) both do, for every lane
//! type. The states are packed `S::LANES` at a time (the last pass padded
//! with zero states, whose results are dropped), so any number of states
//! works, zero included.
//!
//! **Bit-identical.** Every lane computes exactly the operations the
//! single-state call makes, in the same order (the lanes' arithmetic is
//! IEEE lane by lane, a multiply-add fused in `F32x8` exactly where `f32`
//! fuses it and never in `F64x4`, and their `sin_cos` is the scalar kernel
//! over the lanes): each result equals what
//! `robot.inverse_dynamics(&q[i], &qd[i], &qdd[i])` on `S::Lane` gives, bit
//! for bit. The tests check this for every lane type.
//!
//! Allocation-free, `no_std`, panic-free: slices of different lengths are a
//! [`LengthMismatch`].

use core::fmt;
use core::marker::PhantomData;
use nalgebra::{SMatrix, SVector};
use robodyn_core::lanes::F64x4;
use robodyn_core::{Dynamics, Real};

/// Two slices of one batch that should hold the same number of states.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LengthMismatch {
    /// the argument whose length differs (`"qd"`, `"tau"`, ...)
    pub argument: &'static str,
    /// its length
    pub length: usize,
    /// the length of `q`
    pub expected: usize,
}

impl fmt::Display for LengthMismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "batch: `{}` has {} states but `q` has {}",
            self.argument, self.length, self.expected
        )
    }
}

#[cfg(feature = "std")]
impl std::error::Error for LengthMismatch {}

/// `Ok` when every `(name, length)` is `expected` long.
fn same_length(expected: usize, others: &[(&'static str, usize)]) -> Result<(), LengthMismatch> {
    match others.iter().find(|(_, length)| *length != expected) {
        Some(&(argument, length)) => Err(LengthMismatch { argument, length, expected }),
        None => Ok(()),
    }
}

/// Up to `S::LANES` states in the lanes of one ([`Real::pack`]).
#[inline(always)]
fn pack<S: Real, const R: usize, const C: usize>(
    states: &[SMatrix<S::Lane, R, C>],
) -> SMatrix<S, R, C> {
    S::pack(states)
}

/// The lanes of `packed` into `out` ([`Real::unpack`]).
#[inline(always)]
fn unpack<S: Real, const R: usize, const C: usize>(
    packed: &SMatrix<S, R, C>,
    out: &mut [SMatrix<S::Lane, R, C>],
) {
    S::unpack(packed, out);
}

/// `out[i] = f(q_i)` for a quantity of the joint positions alone,
/// `S::LANES` states a pass; `out` is named for a [`LengthMismatch`].
#[inline(always)]
fn of_positions<S: Real, const N: usize, const R: usize, const C: usize>(
    q: &[SVector<S::Lane, N>],
    (name, out): (&'static str, &mut [SMatrix<S::Lane, R, C>]),
    f: impl Fn(&SVector<S, N>) -> SMatrix<S, R, C>,
) -> Result<(), LengthMismatch> {
    same_length(q.len(), &[(name, out.len())])?;
    for (q, out) in q.chunks(S::LANES).zip(out.chunks_mut(S::LANES)) {
        unpack(&f(&pack(q)), out);
    }
    Ok(())
}

/// The batch functions for lanes of type `S` (`Batch::<F32x8>::gravity(...)`);
/// the free functions of this module are those of [`F64x4`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Batch<S>(PhantomData<S>);

impl<S: Real> Batch<S> {
    /// `tau[i] = M(q_i) qdd_i + V(q_i, qd_i) + G(q_i) + friction(qd_i)`.
    pub fn inverse_dynamics<const N: usize, R: Dynamics<N, S> + ?Sized>(
        robot: &R,
        q: &[SVector<S::Lane, N>],
        qd: &[SVector<S::Lane, N>],
        qdd: &[SVector<S::Lane, N>],
        tau: &mut [SVector<S::Lane, N>],
    ) -> Result<(), LengthMismatch> {
        same_length(q.len(), &[("qd", qd.len()), ("qdd", qdd.len()), ("tau", tau.len())])?;
        Self::inverse_dynamics_of_equal_lengths(robot, q, qd, qdd, tau);
        Ok(())
    }

    /// [`Batch::inverse_dynamics`] for slices the caller made equally long
    /// (longer ones are cut to the shortest): the path analysis' blocks.
    pub(crate) fn inverse_dynamics_of_equal_lengths<const N: usize, R>(
        robot: &R,
        q: &[SVector<S::Lane, N>],
        qd: &[SVector<S::Lane, N>],
        qdd: &[SVector<S::Lane, N>],
        tau: &mut [SVector<S::Lane, N>],
    ) where
        R: Dynamics<N, S> + ?Sized,
    {
        let lanes = S::LANES;
        let states = q.chunks(lanes).zip(qd.chunks(lanes)).zip(qdd.chunks(lanes));
        for (((q, qd), qdd), tau) in states.zip(tau.chunks_mut(lanes)) {
            let packed = robot.inverse_dynamics(&pack(q), &pack(qd), &pack(qdd));
            unpack(&packed, tau);
        }
    }

    /// `m[i] = M(q_i)`, reflected motor inertia included.
    pub fn mass_matrix<const N: usize, R: Dynamics<N, S> + ?Sized>(
        robot: &R,
        q: &[SVector<S::Lane, N>],
        m: &mut [SMatrix<S::Lane, N, N>],
    ) -> Result<(), LengthMismatch> {
        of_positions(q, ("m", m), |q| robot.mass_matrix(q))
    }

    /// `v[i] = V(q_i, qd_i)`, no friction.
    pub fn coriolis<const N: usize, R: Dynamics<N, S> + ?Sized>(
        robot: &R,
        q: &[SVector<S::Lane, N>],
        qd: &[SVector<S::Lane, N>],
        v: &mut [SVector<S::Lane, N>],
    ) -> Result<(), LengthMismatch> {
        same_length(q.len(), &[("qd", qd.len()), ("v", v.len())])?;
        let lanes = S::LANES;
        for ((q, qd), v) in q.chunks(lanes).zip(qd.chunks(lanes)).zip(v.chunks_mut(lanes)) {
            unpack(&robot.coriolis(&pack(q), &pack(qd)), v);
        }
        Ok(())
    }

    /// `g[i] = G(q_i)`.
    pub fn gravity<const N: usize, R: Dynamics<N, S> + ?Sized>(
        robot: &R,
        q: &[SVector<S::Lane, N>],
        g: &mut [SVector<S::Lane, N>],
    ) -> Result<(), LengthMismatch> {
        of_positions(q, ("g", g), |q| robot.gravity(q))
    }
}

/// [`Batch::inverse_dynamics`] on [`F64x4`]: four `f64` states per pass.
pub fn inverse_dynamics<const N: usize, R: Dynamics<N, F64x4> + ?Sized>(
    robot: &R,
    q: &[SVector<f64, N>],
    qd: &[SVector<f64, N>],
    qdd: &[SVector<f64, N>],
    tau: &mut [SVector<f64, N>],
) -> Result<(), LengthMismatch> {
    Batch::<F64x4>::inverse_dynamics(robot, q, qd, qdd, tau)
}

/// [`Batch::mass_matrix`] on [`F64x4`].
pub fn mass_matrix<const N: usize, R: Dynamics<N, F64x4> + ?Sized>(
    robot: &R,
    q: &[SVector<f64, N>],
    m: &mut [SMatrix<f64, N, N>],
) -> Result<(), LengthMismatch> {
    Batch::<F64x4>::mass_matrix(robot, q, m)
}

/// [`Batch::coriolis`] on [`F64x4`].
pub fn coriolis<const N: usize, R: Dynamics<N, F64x4> + ?Sized>(
    robot: &R,
    q: &[SVector<f64, N>],
    qd: &[SVector<f64, N>],
    v: &mut [SVector<f64, N>],
) -> Result<(), LengthMismatch> {
    Batch::<F64x4>::coriolis(robot, q, qd, v)
}

/// [`Batch::gravity`] on [`F64x4`].
pub fn gravity<const N: usize, R: Dynamics<N, F64x4> + ?Sized>(
    robot: &R,
    q: &[SVector<f64, N>],
    g: &mut [SVector<f64, N>],
) -> Result<(), LengthMismatch> {
    Batch::<F64x4>::gravity(robot, q, g)
}
