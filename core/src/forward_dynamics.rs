//! Forward dynamics and the inverse mass matrix, over any [`Scalar`]:
//!
//! ```text
//! qdd  = M(q)^-1 (tau - b(q, qd)),   b = V(q, qd) + G(q) + friction(qd)
//! M^-1 = L^-T D^-1 L^-1,             M = L D L^T
//! ```
//!
//! `M` is the composite-rigid-body mass matrix ([`crate::crba`], reflected
//! motor inertia included), `b` one Newton–Euler pass at `qdd = 0`
//! ([`crate::rnea`]), the factorisation [`crate::ldlt`]: the algorithms the
//! inverse dynamics already have, plus an unrolled `L D L^T`, so that
//! nothing is written twice. Traced, the constant folding of the mass
//! matrix carries into the factorisation.
//!
//! `M` must be positive definite, as it is for any robot whose every joint
//! moves some mass or a motor: a joint that moves nothing at all (a
//! massless last link without motor inertia) has a zero pivot, and the
//! results are then infinite or NaN.

use crate::body::BodyModel;
use crate::crba::{self, CrbaWork};
use crate::dynamics::friction_torque;
use crate::ldlt;
use crate::rnea::{self, RneaWork, Terms};
use crate::Scalar;

/// Scratch space of [`forward_dynamics`] and [`mass_matrix_inverse`], one
/// entry per joint (`mass`: `n * n`).
pub struct ForwardWork<'a, S> {
    /// Newton–Euler's
    pub rnea: &'a mut [RneaWork<S>],
    /// the composite-rigid-body algorithm's
    pub crba: &'a mut [CrbaWork<S>],
    /// `M`, then its factors
    pub mass: &'a mut [S],
    /// the reciprocal pivots
    pub reciprocals: &'a mut [S],
}

/// `M(q)` factored into `work.mass` and `work.reciprocals`.
fn factored_mass_matrix<S: Scalar>(bodies: &[BodyModel], q: &[S], work: &mut ForwardWork<'_, S>) {
    crba::mass_matrix(bodies, q, work.crba, work.mass);
    ldlt::factor(work.mass, bodies.len(), work.reciprocals);
}

/// `qdd = M^-1 (tau - V - G - friction)` into `qdd`, base-frame `gravity`.
pub fn forward_dynamics<S: Scalar>(
    bodies: &[BodyModel],
    gravity: [f64; 3],
    q: &[S],
    qd: &[S],
    tau: &[S],
    work: &mut ForwardWork<'_, S>,
    qdd: &mut [S],
) {
    // b = V + G at qdd = 0, into qdd, then tau - b - friction.
    let terms = Terms { qd: Some(qd), qdd: None, gravity: Some(gravity) };
    rnea::rnea(bodies, q, terms, work.rnea, qdd);
    for (((out, &tau), &qd), body) in qdd.iter_mut().zip(tau).zip(qd).zip(bodies) {
        *out = tau - *out - friction_torque(body.viscous, body.coulomb, qd);
    }
    factored_mass_matrix(bodies, q, work);
    ldlt::solve(work.mass, work.reciprocals, bodies.len(), qdd);
}

/// `M(q)^-1` into `inverse` (`n * n`, row-major, symmetric).
pub fn mass_matrix_inverse<S: Scalar>(
    bodies: &[BodyModel],
    q: &[S],
    work: &mut ForwardWork<'_, S>,
    inverse: &mut [S],
) {
    factored_mass_matrix(bodies, q, work);
    ldlt::inverse(work.mass, work.reciprocals, bodies.len(), inverse);
}
