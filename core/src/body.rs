//! The robot as the algorithms see it: one chain of *body frames*, whatever
//! the D-H convention of the file.
//!
//! Body frame `i` is the frame in which joint `i` acts about its own z axis,
//! through its own origin, *after* the joint's motion. It is reached from
//! body frame `i-1` (frame 0, the base, for the first joint) by
//!
//! ```text
//! X(i-1 -> i) = Rx(alpha') Tx(a') Rz(theta_i) Tz(d_i)
//! ```
//!
//! which is Craig's modified D-H step. For a `modified` file `(alpha', a')` is
//! the joint's own `(alpha_i, a_i)` and body frame `i` *is* link frame `i`.
//! For a `standard` file, `Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)` is split
//! after the joint's motion: the trailing `Tx(a_i) Rx(alpha_i)` (which commute)
//! becomes the fixed part of the *next* step, so `(alpha', a')` is
//! `(alpha_{i-1}, a_{i-1})` (zero for the first joint), and the link's centre
//! of mass and inertia, given in link frame `i`, are moved into body frame `i`
//! once, here. The last link's trailing transform is folded into the tool.
//!
//! One formulation for both conventions means one Newton–Euler, one
//! composite-rigid-body algorithm, one code generator.

use crate::frames::Transform;
use crate::inertia::BodyInertia;
#[cfg(feature = "alloc")]
use crate::model::Robot;
use crate::model::{Convention, Joint, JointType, Payload, Pose};
use crate::scalar::exact_sin_cos;
#[cfg(feature = "alloc")]
use alloc::vec::Vec;
use nalgebra::Vector3;

/// How a body moves relative to the fixed part of its step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointMotion {
    /// `Rz(q + offset) Tz(d)`
    Revolute {
        /// fixed link offset, m
        d: f64,
        /// `theta = q + offset`, rad
        offset: f64,
    },
    /// `Rz(theta) Tz(q + offset)`
    Prismatic {
        /// `cos theta` of the fixed joint angle
        cos_theta: f64,
        /// `sin theta` of the fixed joint angle
        sin_theta: f64,
        /// `d = q + offset`, m
        offset: f64,
    },
}

/// One body of the chain: the fixed transform from its parent, its joint, its
/// inertia about its own origin (link and, for the last body, payload), and
/// the joint's drive-train terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyModel {
    /// `cos alpha'` of the fixed step from the parent body (snapped: exactly 0 or ±1 where meant)
    pub cos_alpha: f64,
    /// `sin alpha'`
    pub sin_alpha: f64,
    /// `a'`, m
    pub a: f64,
    /// the joint
    pub motion: JointMotion,
    /// kg
    pub mass: f64,
    /// `mass * com`, kg·m, body frame
    pub first_moment: [f64; 3],
    /// rotational inertia about the body-frame *origin*, `[xx, yy, zz, xy, xz, yz]`, kg·m²
    pub inertia: [f64; 6],
    /// `gear_ratio² * rotor inertia`, added to `M[i][i]`
    pub motor_inertia: f64,
    /// link-side viscous friction
    pub viscous: f64,
    /// link-side Coulomb friction
    pub coulomb: f64,
}

impl BodyModel {
    /// A massless revolute body with no offset, for filling arrays.
    pub const EMPTY: BodyModel = BodyModel {
        cos_alpha: 1.0,
        sin_alpha: 0.0,
        a: 0.0,
        motion: JointMotion::Revolute { d: 0.0, offset: 0.0 },
        mass: 0.0,
        first_moment: [0.0; 3],
        inertia: [0.0; 6],
        motor_inertia: 0.0,
        viscous: 0.0,
        coulomb: 0.0,
    };

    /// Whether the joint is prismatic.
    pub fn is_prismatic(&self) -> bool {
        matches!(self.motion, JointMotion::Prismatic { .. })
    }
}

/// Fills `bodies` (one per joint) from a joint table and returns the tool
/// transform relative to the last body frame. The `payload` (tool frame) is
/// added to the last body as one more rigid body.
///
/// `bodies` and `joints` should have the same length; extra entries of either
/// are ignored.
pub fn build_bodies(
    convention: Convention,
    joints: &[Joint],
    tool: &Pose,
    payload: &Payload,
    bodies: &mut [BodyModel],
) -> Transform<f64> {
    let mut previous = (1.0, 0.0, 0.0); // (cos alpha', sin alpha', a') of the first step
    let mut tool_in_body = Transform::from_pose(tool);
    let count = joints.len().min(bodies.len());
    for (index, (joint, body)) in joints.iter().zip(bodies.iter_mut()).enumerate() {
        // The transform from body frame i to link frame i, and the fixed step into body i.
        let (link_in_body, step) = match convention {
            Convention::Modified => {
                let (s, c) = exact_sin_cos(joint.alpha);
                (Transform::identity(), (c, s, joint.a))
            }
            Convention::Standard => {
                let (s, c) = exact_sin_cos(joint.alpha);
                let step = previous;
                previous = (c, s, joint.a);
                (Transform::x_step(joint.a, joint.alpha), step)
            }
        };
        let motion = match joint.joint_type {
            JointType::Revolute => JointMotion::Revolute { d: joint.d, offset: joint.offset },
            JointType::Prismatic => {
                let (sin_theta, cos_theta) = exact_sin_cos(joint.theta);
                JointMotion::Prismatic { cos_theta, sin_theta, offset: joint.offset }
            }
        };
        let mut inertia = BodyInertia::of_link(&joint.link).transformed(&link_in_body);
        if index + 1 == count {
            tool_in_body = link_in_body.then(&Transform::from_pose(tool));
            inertia = inertia + BodyInertia::of_link(payload).transformed(&tool_in_body);
        }
        *body = BodyModel {
            cos_alpha: step.0,
            sin_alpha: step.1,
            a: step.2,
            motion,
            mass: inertia.mass,
            first_moment: inertia.first_moment.into(),
            inertia: inertia.rotational.entries(),
            motor_inertia: joint.motor.map_or(0.0, |m| m.reflected_inertia()),
            viscous: joint.friction.viscous,
            coulomb: joint.friction.coulomb,
        };
    }
    tool_in_body
}

/// A whole robot as the algorithms see it, sized at run time.
#[cfg(feature = "alloc")]
#[derive(Clone, Debug, PartialEq)]
pub struct BodyChain {
    /// one body per joint, base to tip
    pub bodies: Vec<BodyModel>,
    /// gravity in base-frame (frame 0) axes, m/s²
    pub gravity: [f64; 3],
    /// frame 0 in the world
    pub base: Transform<f64>,
    /// the tool point relative to the last body frame
    pub tool: Transform<f64>,
}

#[cfg(feature = "alloc")]
impl BodyChain {
    /// Folds a robot file into its body chain (payload included).
    pub fn from_robot(robot: &Robot) -> Self {
        let mut bodies = alloc::vec![BodyModel::EMPTY; robot.joints.len()];
        let tool =
            build_bodies(robot.convention, &robot.joints, &robot.tool, &robot.payload, &mut bodies);
        let base = Transform::from_pose(&robot.base);
        BodyChain { bodies, gravity: gravity_in_base(&base, robot.gravity), base, tool }
    }
}

/// World-frame gravity expressed in base-frame axes: `R_base^T g`.
pub fn gravity_in_base(base: &Transform<f64>, gravity_world: [f64; 3]) -> [f64; 3] {
    (base.rotation.transpose() * Vector3::from(gravity_world)).into()
}
