//! Gravity torques `G(q)` by composite first moments, written once over any
//! [`Scalar`].
//!
//! At rest, in a uniform field, every body feels the same acceleration
//! `a = -g`; the moment about the origin of frame `i` of all bodies outboard
//! of joint `i` is `H_i x a_i`, with `H_i` their composite first moment
//! (`mass * centre of mass`) in frame `i`. So
//!
//! ```text
//! outward  a_i = R_i^T a_{i-1},            a_0 = -g (base frame)
//! inward   M_i = m_i + M_{i+1},            H_i = h_i + R_{i+1} H_{i+1} + M_{i+1} o_{i+1}
//!          G_i = (H_i x a_i) . z = H_x a_y - H_y a_x     (revolute)
//!          G_i = M_i a_z                                  (prismatic)
//! ```
//!
//! This is the Newton–Euler recursion with `qd = qdd = 0` regrouped: the same
//! result (the tests compare it with [`rnea`](crate::rnea::rnea)) with no
//! angular terms at all, and the torque of a joint whose axis is parallel to
//! gravity comes out as an exact zero instead of a sum that cancels.

use crate::body::{common_prefix, BodyModel};
use crate::frames::{constant_vector, Step};
use crate::Scalar;
use core::convert::identity;
use nalgebra::Vector3;

/// Per-body scratch space for [`gravity_torques`].
#[derive(Clone, Copy, Debug)]
pub struct GravityWork<S> {
    step: Option<Step<S>>,
    accel: Vector3<S>,
}

impl<S: Scalar> GravityWork<S> {
    /// Zeroed scratch.
    pub fn new() -> Self {
        GravityWork { step: None, accel: Vector3::zeros() }
    }
}

impl<S: Scalar> Default for GravityWork<S> {
    fn default() -> Self {
        Self::new()
    }
}

/// `G(q)` for base-frame `gravity` into `tau` (one entry per body; the
/// shortest of `bodies`, `q`, `work`, `tau` wins).
pub fn gravity_torques<S: Scalar>(
    bodies: &[BodyModel],
    q: &[S],
    gravity: [f64; 3],
    work: &mut [GravityWork<S>],
    tau: &mut [S],
) {
    let mut accel = constant_vector::<S>([-gravity[0], -gravity[1], -gravity[2]]);
    let Some((bodies, q, work)) = common_prefix(bodies, q, work, identity) else {
        return;
    };
    Step::each(bodies, q, |i, step| {
        if let Some(state) = work.get_mut(i) {
            state.step = Some(step);
        }
    });
    for state in work.iter_mut() {
        if let Some(step) = state.step {
            accel = step.to_body(accel);
        }
        state.accel = accel;
    }
    let count = bodies.len().min(tau.len());
    // The composite of the bodies outboard of the current one, in the
    // current body's parent... carried as (mass, first moment in this frame).
    let mut outboard_mass = 0.0;
    let mut outboard_moment = Vector3::<S>::zeros();
    let mut child_step: Option<Step<S>> = None;
    for ((body, state), tau_i) in
        bodies.iter().zip(work.iter()).zip(tau.iter_mut()).take(count).rev()
    {
        let mut moment = constant_vector(body.first_moment);
        if let Some(step) = child_step {
            // H_i += R H_{i+1} + M_{i+1} o_{i+1}
            moment =
                moment + step.to_parent(outboard_moment) + step.origin * S::constant(outboard_mass);
        }
        let mass = body.mass + outboard_mass;
        let a = state.accel;
        *tau_i = if body.is_prismatic() {
            S::constant(mass) * a.z
        } else {
            moment.x * a.y - moment.y * a.x
        };
        outboard_mass = mass;
        outboard_moment = moment;
        child_step = state.step;
    }
}
