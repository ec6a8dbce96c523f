//! The composite-rigid-body algorithm for the joint-space mass matrix,
//! written once over any [`Scalar`] (Featherstone, *Rigid Body Dynamics
//! Algorithms*, §6.2; Walker and Orin 1982, method 3).
//!
//! Why CRBA and not one Newton–Euler pass per column: both are `O(n²)`, but a
//! column pass repeats the whole outward recursion for every joint, while
//! CRBA folds each subtree into one composite body once and then only
//! carries one wrench per column inward. For a 6-joint arm that is roughly a
//! third of the arithmetic, at run time and in generated code alike, and the
//! result is symmetric by construction. The tests check it against the
//! column-by-column Newton–Euler, which is independent of it.
//!
//! With bodies `j..n` folded into body `j` as mass `m`, first moment `h` and
//! rotational inertia `I` about the origin of frame `j`, a unit acceleration
//! of joint `j` at rest needs the wrench
//!
//! ```text
//! revolute   f = z x h,   n = I z
//! prismatic  f = m z,     n = h x z
//! ```
//!
//! and `M[i][j]` is that wrench carried inward to body `i` and projected on
//! its axis. Reflected motor inertia is added to the diagonal.

use crate::body::{common_prefix, BodyModel};
use crate::frames::Step;
use crate::inertia::BodyInertia;
use crate::Scalar;
use core::convert::identity;
use nalgebra::Vector3;

/// Per-body scratch space for [`mass_matrix`].
#[derive(Clone, Copy, Debug)]
pub struct CrbaWork<S> {
    step: Step<S>,
    /// the body and, after the fold, all bodies outboard of it
    composite: BodyInertia<S>,
}

impl<S: Scalar> CrbaWork<S> {
    /// Zeroed scratch.
    pub fn new() -> Self {
        CrbaWork { step: Step::zeroed(), composite: BodyInertia::zero() }
    }
}

impl<S: Scalar> Default for CrbaWork<S> {
    fn default() -> Self {
        Self::new()
    }
}

/// The joint-space mass matrix `M(q)`, row-major into `mass` (`n * n`
/// entries for `n` bodies), reflected motor inertia included.
pub fn mass_matrix<S: Scalar>(
    bodies: &[BodyModel],
    q: &[S],
    work: &mut [CrbaWork<S>],
    mass: &mut [S],
) {
    let Some((bodies, q, work)) = common_prefix(bodies, q, work, identity) else {
        return;
    };
    let n = bodies.len();
    for (body, state) in bodies.iter().zip(work.iter_mut()) {
        *state = CrbaWork {
            step: Step::zeroed(),
            composite: BodyInertia::constant(body.mass, body.first_moment, body.inertia),
        };
    }
    Step::each(bodies, q, |i, step| {
        if let Some(state) = work.get_mut(i) {
            state.step = step;
        }
    });

    // Fold each body into its parent, tip first.
    let mut inward = work.iter_mut().rev();
    if let Some(mut child) = inward.next() {
        for parent in inward {
            parent.composite = parent.composite + child.composite.to_parent(&child.step);
            child = parent;
        }
    }

    // One column per joint: the composite's wrench for a unit acceleration,
    // carried inward.
    let zero = S::zero();
    let mut set = |i: usize, j: usize, entry: S| {
        if let Some(m) = mass.get_mut(i * n + j) {
            *m = entry;
        }
        if let Some(m) = mass.get_mut(j * n + i) {
            *m = entry;
        }
    };
    for (j, (state, body_j)) in work.iter().zip(bodies).enumerate() {
        let composite = &state.composite;
        let h = composite.first_moment;
        let i_o = composite.rotational;
        let (mut force, mut moment) = if body_j.is_prismatic() {
            (Vector3::new(zero, zero, composite.mass), Vector3::new(h.y, -h.x, zero))
        } else {
            (Vector3::new(-h.y, h.x, zero), Vector3::new(i_o.xz, i_o.yz, i_o.zz))
        };
        let diagonal = if body_j.is_prismatic() { force.z } else { moment.z };
        set(
            j,
            j,
            if body_j.motor_inertia != 0.0 {
                diagonal + S::constant(body_j.motor_inertia)
            } else {
                diagonal
            },
        );
        // Carry the wrench from body i+1 into body i, for i = j-1 down to 1,
        // and into body 0, where only the component on its axis is needed.
        let inner = bodies.get(..j).unwrap_or_default();
        let outer = work.get(1..j + 1).unwrap_or_default();
        let (Some((body_0, inner)), Some((outer_0, outer))) =
            (inner.split_first(), outer.split_first())
        else {
            continue;
        };
        for (i, (body_i, outer)) in inner.iter().zip(outer).enumerate().rev() {
            let step = outer.step;
            force = step.to_parent(force);
            moment = step.to_parent(moment) + step.origin.cross(&force);
            set(i + 1, j, if body_i.is_prismatic() { force.z } else { moment.z });
        }
        let step = outer_0.step;
        let entry = if body_0.is_prismatic() {
            step.z_to_parent(force)
        } else {
            let force = step.to_parent(force);
            let o = step.origin;
            step.z_to_parent(moment) + (o.x * force.y - o.y * force.x)
        };
        set(0, j, entry);
    }
}
