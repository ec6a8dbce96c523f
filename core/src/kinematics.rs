//! Forward kinematics, the geometric Jacobian and its time derivative,
//! written once over any [`Scalar`] (so that `robodyn-codegen` traces them
//! into straight-line `tool_pose` and `tool_jacobian`, as it traces the
//! dynamics).
//!
//! Frames: `base` places body frame 0 (the robot's base) in the world,
//! [`body_frames`] gives each body frame in the world (body frame `i` is the
//! frame joint `i` acts in, about its z axis, after its motion:
//! [`crate::body`]), `tool` places the tool point on the last body.
//!
//! Jacobian columns are twists `[v; w]`: the linear velocity of the tool
//! point, then the angular velocity, both in world axes, per unit joint
//! rate, so that
//!
//! ```text
//! xd  = J(q) qd
//! xdd = J(q) qdd + Jd(q, qd) qd
//! ```
//!
//! Column `i` is `[z_i x (p_tool - p_i); z_i]` for a revolute joint and
//! `[z_i; 0]` for a prismatic one, with `z_i`, `p_i` the axis and origin of
//! body frame `i` in the world. `Jd` is its exact time derivative along
//! `q(t)` with `q'(t) = qd`: with `w_i` the angular velocity of body `i` and
//! `v_i` the velocity of its origin, `d z_i/dt = w_i x z_i` and
//! `d/dt (p_tool - p_i) = v_tool - v_i`.

use crate::body::{common_prefix, BodyModel};
use crate::frames::{Step, Transform};
use crate::Scalar;
use core::convert::identity;
use nalgebra::{Isometry3, SMatrix, SVector, Vector3, Vector6};

/// The kinematics of an `N`-joint robot's tool: implemented by the generic
/// kinematics (the runtime's `Kinematics<N>`) and by the code
/// `#[robot_dynamics]` generates. Joint values as in [`crate::Dynamics`];
/// poses in the world frame of the robot file (its `base` and `tool`
/// included), m.
pub trait ToolKinematics<const N: usize> {
    /// The tool frame in the world at `q`.
    fn tool_pose(&self, q: &SVector<f64, N>) -> Isometry3<f64>;
    /// The geometric Jacobian at `q` (rows `vx vy vz wx wy wz`, world axes,
    /// at the tool point).
    fn tool_jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N>;
    /// `Jd(q, qd) qd`: the tool's acceleration at `qdd = 0` (`[a; wd]`,
    /// world axes, `a` of the tool point), so that the tool's acceleration
    /// is `J qdd + Jd qd`.
    fn tool_bias_acceleration(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> Vector6<f64>;
    /// The three at once (the pose as a rotation matrix and translation),
    /// for callers that need them all (a path analysis, per sample); an
    /// implementation may share their work.
    fn tool_motion(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
    ) -> (Transform<f64>, SMatrix<f64, 6, N>, Vector6<f64>) {
        let pose = Transform::from_isometry(&self.tool_pose(q));
        (pose, self.tool_jacobian(q), self.tool_bias_acceleration(q, qd))
    }
}

/// `[linear; angular]`.
#[inline(always)]
pub fn twist<S: Scalar>(linear: Vector3<S>, angular: Vector3<S>) -> Vector6<S> {
    Vector6::new(linear.x, linear.y, linear.z, angular.x, angular.y, angular.z)
}

/// The world frame of every body at `q` into `frames`: `frames[i] = base *
/// step_0 * ... * step_i`. The shortest of `bodies`, `q`, `frames` wins.
pub fn body_frames<S: Scalar>(
    bodies: &[BodyModel],
    base: &Transform<S>,
    q: &[S],
    frames: &mut [Transform<S>],
) {
    let Some((bodies, q, frames)) = common_prefix(bodies, q, frames, identity) else {
        return;
    };
    // Each body's own step first (`Step::each` hands them out of order
    // where it pairs two angles), then the products, base first.
    Step::each(bodies, q, |i, step| {
        if let Some(frame) = frames.get_mut(i) {
            *frame = step.transform();
        }
    });
    let mut current = *base;
    for frame in frames.iter_mut() {
        current = current.then(frame);
        *frame = current;
    }
}

/// The tool frame in the world, from the body frames of [`body_frames`]
/// (base itself for a robot without joints).
pub fn tool_frame<S: Scalar>(
    frames: &[Transform<S>],
    base: &Transform<S>,
    tool: &Transform<S>,
) -> Transform<S> {
    frames.last().unwrap_or(base).then(tool)
}

/// The geometric Jacobian at the tool point `tool_origin` (world frame),
/// one column per body, from the body frames of [`body_frames`].
pub fn jacobian<S: Scalar>(
    bodies: &[BodyModel],
    frames: &[Transform<S>],
    tool_origin: &Vector3<S>,
    columns: &mut [Vector6<S>],
) {
    for ((column, body), frame) in columns.iter_mut().zip(bodies).zip(frames) {
        let z = frame.z_axis();
        *column = if body.is_prismatic() {
            twist(z, Vector3::zeros())
        } else {
            twist(z.cross(&(tool_origin - frame.translation)), z)
        };
    }
}

/// The angular velocity of each body and the linear velocity of its
/// origin at joint rates `qd`, in world axes, each handed to
/// `visit(index, w_i, v_i)`; returns those of the last body.
fn body_velocities<S: Scalar>(
    bodies: &[BodyModel],
    frames: &[Transform<S>],
    qd: &[S],
    mut visit: impl FnMut(usize, &Vector3<S>, &Vector3<S>),
) -> (Vector3<S>, Vector3<S>) {
    let mut w = Vector3::zeros();
    let mut v = Vector3::zeros();
    let mut previous: Option<&Vector3<S>> = None;
    for (i, ((body, frame), &rate)) in bodies.iter().zip(frames).zip(qd).enumerate() {
        let z = frame.z_axis();
        if let Some(p) = previous {
            v += w.cross(&(frame.translation - p));
        }
        if body.is_prismatic() {
            v += z * rate;
        } else {
            w += z * rate;
        }
        visit(i, &w, &v);
        previous = Some(&frame.translation);
    }
    (w, v)
}

/// `dJ/dt` at joint rates `qd` into `columns` (as [`jacobian`]'s).
pub fn jacobian_dot<S: Scalar>(
    bodies: &[BodyModel],
    frames: &[Transform<S>],
    tool_origin: &Vector3<S>,
    qd: &[S],
    columns: &mut [Vector6<S>],
) {
    // First the body velocities, kept in the columns, then the columns.
    let (w, v) = body_velocities(bodies, frames, qd, |i, w, v| {
        if let Some(column) = columns.get_mut(i) {
            *column = twist(*v, *w);
        }
    });
    let last_origin = frames.last().map_or(*tool_origin, |f| f.translation);
    let tool_velocity = v + w.cross(&(tool_origin - last_origin));
    for ((column, body), frame) in columns.iter_mut().zip(bodies).zip(frames) {
        let velocity: Vector3<S> = column.fixed_rows::<3>(0).into_owned();
        let omega: Vector3<S> = column.fixed_rows::<3>(3).into_owned();
        let z = frame.z_axis();
        let z_dot = omega.cross(&z);
        *column = if body.is_prismatic() {
            twist(z_dot, Vector3::zeros())
        } else {
            let r = tool_origin - frame.translation;
            twist(z_dot.cross(&r) + z.cross(&(tool_velocity - velocity)), z_dot)
        };
    }
}

/// `Jd(q, qd) qd`, the tool's acceleration at `qdd = 0` (linear: of the
/// tool point), in one pass: with `w_n` the tool's angular velocity,
/// `sum_i qd_i z_i x (v_tool - v_i)` over the revolute joints is
/// `w_n x v_tool - sum_i qd_i z_i x v_i`.
pub fn bias_acceleration<S: Scalar>(
    bodies: &[BodyModel],
    frames: &[Transform<S>],
    tool_origin: &Vector3<S>,
    qd: &[S],
) -> Vector6<S> {
    let mut linear = Vector3::zeros();
    let mut angular = Vector3::zeros();
    let (w, v) = body_velocities(bodies, frames, qd, |i, w, v| {
        let (Some(body), Some(frame), Some(&rate)) = (bodies.get(i), frames.get(i), qd.get(i))
        else {
            return;
        };
        let z = frame.z_axis();
        let z_dot = w.cross(&z);
        if body.is_prismatic() {
            linear += z_dot * rate;
        } else {
            let r = tool_origin - frame.translation;
            linear += (z_dot.cross(&r) - z.cross(v)) * rate;
            angular += z_dot * rate;
        }
    });
    let last_origin = frames.last().map_or(*tool_origin, |f| f.translation);
    let tool_velocity = v + w.cross(&(tool_origin - last_origin));
    twist(linear + w.cross(&tool_velocity), angular)
}
