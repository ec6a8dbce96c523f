//! The robot as the algorithms see it: one chain of *body frames*, whatever
//! the robot file's convention.
//!
//! Body frame `i` is the frame in which joint `i` acts about its own z axis,
//! through its own origin, *after* the joint's motion. It is reached from
//! body frame `i-1` (frame 0, the base, for the first joint) by a fixed
//! rigid transform, the joint's *placement*, and then the joint's motion:
//!
//! ```text
//! X(i-1 -> i) = F_i Rz(q_i + offset_i)      revolute
//! X(i-1 -> i) = F_i Tz(q_i + offset_i)      prismatic
//! F_i         = Tr(p_i) Rz(gamma_i) Rx(alpha_i) Rz(beta_i)
//! ```
//!
//! Any rotation is `Rz(gamma) Rx(alpha) Rz(beta)` (z-x-z Euler angles); a
//! revolute joint's `beta` joins its offset, so every step turns through at
//! most three plane rotations ([`crate::frames::Step`]), two for a D-H table
//! (`gamma = 0`), with their sines and cosines snapped to 0 and ±1 where they
//! are meant to be (so that generated code keeps the zeros).
//!
//! - A `modified` D-H file is Craig's step `Rx(alpha) Tx(a) Rz(theta) Tz(d)`:
//!   `F = Tx(a) Rx(alpha)` with the joint's `Tz(d)` folded in (or `Rz(theta)`
//!   for a prismatic joint), and body frame `i` *is* link frame `i`.
//! - A `standard` D-H file, `Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`, is
//!   split after the joint's motion: the trailing `Tx(a_i) Rx(alpha_i)`
//!   (which commute) becomes the fixed part of the *next* step, so that its
//!   `(alpha', a')` is `(alpha_{i-1}, a_{i-1})` (zero for the first joint), and
//!   the link's centre of mass and inertia, given in link frame `i`, are
//!   moved into body frame `i` once, here. The last link's trailing transform
//!   is folded into the tool.
//! - A file of *placed* joints (a URDF: each joint's `origin` in the previous
//!   link frame and its `axis`): body frame `i` is link frame `i` turned so
//!   that the joint's axis is its z axis (`A_i`, a rotation taking z to the
//!   axis), so `F_i = A_{i-1}^T P_i A_i` and the link's inertia and the tool
//!   are turned by `A_i^T` once.
//!   Then each body frame slides along its own axis, tip first, to where
//!   the next origin is closest ([`build_bodies`]: the offsets along
//!   parallel axes meet in one frame, as a D-H table's `d` has them).
//!
//! One formulation for every convention means one Newton–Euler, one
//! composite-rigid-body algorithm, one code generator.

use crate::frames::Transform;
use crate::inertia::BodyInertia;
#[cfg(feature = "alloc")]
use crate::model::Robot;
use crate::model::{Convention, Joint, JointType, Payload, Pose};
use crate::scalar::{exact_sin_cos, snap_unit};
#[cfg(feature = "alloc")]
use alloc::vec::Vec;
use nalgebra::{Matrix3, Vector3};

/// How a body moves relative to its placement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointMotion {
    /// `Rz(q + offset)`
    Revolute {
        /// `theta = q + offset`, rad
        offset: f64,
    },
    /// `Tz(q + offset)`
    Prismatic {
        /// `d = q + offset`, m
        offset: f64,
    },
}

/// The fixed transform from a parent body frame to a joint's frame before
/// its motion: `Tr(origin) Rz(gamma) Rx(alpha) Rz(beta)` (`beta = 0` for a
/// revolute joint, whose offset has it), sines and cosines snapped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// `cos gamma`
    pub cos_gamma: f64,
    /// `sin gamma`
    pub sin_gamma: f64,
    /// `cos alpha`
    pub cos_alpha: f64,
    /// `sin alpha`
    pub sin_alpha: f64,
    /// `cos beta`
    pub cos_beta: f64,
    /// `sin beta`
    pub sin_beta: f64,
    /// the joint frame's origin in the parent body frame, m
    pub origin: [f64; 3],
}

impl Placement {
    /// No rotation, no translation.
    pub const IDENTITY: Placement = Placement {
        cos_gamma: 1.0,
        sin_gamma: 0.0,
        cos_alpha: 1.0,
        sin_alpha: 0.0,
        cos_beta: 1.0,
        sin_beta: 0.0,
        origin: [0.0; 3],
    };

    /// Craig's `Rx(alpha) Tx(a) Tz(d)` (`Tz(d)` is the joint's own offset
    /// along its axis, fixed for a revolute joint).
    pub fn dh(a: f64, alpha: f64, d: f64) -> Self {
        let (sin_alpha, cos_alpha) = exact_sin_cos(alpha);
        Placement {
            cos_alpha,
            sin_alpha,
            origin: [a, -sin_alpha * d, cos_alpha * d],
            ..Placement::IDENTITY
        }
    }

    /// A rigid transform as a placement: its rotation as `Rz(gamma)
    /// Rx(alpha) Rz(beta)` (with `gamma = 0` whenever the rotation allows,
    /// as for every D-H step), entries snapped.
    pub fn from_transform(t: &Transform<f64>) -> Self {
        let r = t.rotation.map(snap_unit);
        let origin = [t.translation.x, t.translation.y, t.translation.z];
        // R = Rz(g) Rx(a) Rz(b): R[2][2] = ca, (R[0][2], R[1][2]) = sa (sg, -cg),
        // (R[2][0], R[2][1]) = sa (sb, cb) (nalgebra's m13 is R[0][2]).
        let lean = libm::hypot(r.m13, r.m23);
        if lean <= 4.0 * f64::EPSILON {
            // The axis stays on z: R = Rx(a) Rz(b) with a = 0 or pi, whose
            // first row is (cb, -sb, 0).
            return Placement {
                cos_alpha: if r.m33 < 0.0 { -1.0 } else { 1.0 },
                sin_alpha: 0.0,
                cos_beta: r.m11,
                sin_beta: -r.m12,
                origin,
                ..Placement::IDENTITY
            };
        }
        // gamma = 0 when R[0][2] = 0 (sa then carries the sign of -R[1][2]).
        let (sin_alpha, cos_gamma, sin_gamma) =
            if r.m13 == 0.0 { (-r.m23, 1.0, 0.0) } else { (lean, -r.m23 / lean, r.m13 / lean) };
        Placement {
            cos_gamma: snap_unit(cos_gamma),
            sin_gamma: snap_unit(sin_gamma),
            cos_alpha: r.m33,
            sin_alpha,
            cos_beta: snap_unit(r.m32 / sin_alpha),
            sin_beta: snap_unit(r.m31 / sin_alpha),
            origin,
        }
    }

    /// Whether `gamma` is zero (every D-H step): the steps skip its rotation.
    pub fn turns_gamma(&self) -> bool {
        self.cos_gamma != 1.0 || self.sin_gamma != 0.0
    }

    /// The rotation `Rz(gamma) Rx(alpha) Rz(beta)`.
    pub fn rotation(&self) -> Matrix3<f64> {
        let rz = |c: f64, s: f64| Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
        let (ca, sa) = (self.cos_alpha, self.sin_alpha);
        let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, ca, -sa, 0.0, sa, ca);
        rz(self.cos_gamma, self.sin_gamma) * rx * rz(self.cos_beta, self.sin_beta)
    }
}

/// The D-H parameters of a body whose placement is a D-H step (`gamma =
/// beta = 0`, origin `(a, -sin(alpha) d, cos(alpha) d)`), for algorithms
/// that need the table's structure (the closed-form inverse kinematics).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhStep {
    /// `cos alpha'`
    pub cos_alpha: f64,
    /// `sin alpha'`
    pub sin_alpha: f64,
    /// `a'`, m
    pub a: f64,
    /// `d` of a revolute joint (0 for a prismatic one), m
    pub d: f64,
}

/// One body of the chain: its placement in its parent, its joint, its
/// inertia about its own origin (link and, for the last body, payload), and
/// the joint's drive-train terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyModel {
    /// the fixed transform from the parent body frame to the joint frame
    pub placement: Placement,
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
        placement: Placement::IDENTITY,
        motion: JointMotion::Revolute { offset: 0.0 },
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

    /// The joint's offset: `theta = q + offset` or `d = q + offset`.
    pub fn offset(&self) -> f64 {
        match self.motion {
            JointMotion::Revolute { offset } | JointMotion::Prismatic { offset } => offset,
        }
    }

    /// The body's step as a D-H step, if it is one (`gamma = 0`, and `beta =
    /// 0` and an origin `(a, -sin(alpha) d, cos(alpha) d)` for a revolute
    /// joint, `origin = (a, 0, 0)` for a prismatic one).
    pub fn dh(&self) -> Option<DhStep> {
        let p = &self.placement;
        if p.turns_gamma() {
            return None;
        }
        let [a, y, z] = p.origin;
        let (ca, sa) = (p.cos_alpha, p.sin_alpha);
        let d = z * ca - y * sa;
        let scale = 1.0 + a.abs() + y.abs() + z.abs();
        let across = y * ca + z * sa;
        let dh = DhStep { cos_alpha: ca, sin_alpha: sa, a, d };
        match self.motion {
            JointMotion::Revolute { .. } if across.abs() <= 1e-12 * scale => {
                (p.cos_beta == 1.0 && p.sin_beta == 0.0).then_some(dh)
            }
            JointMotion::Prismatic { .. } if y == 0.0 && z == 0.0 => Some(DhStep { d: 0.0, ..dh }),
            _ => None,
        }
    }
}

/// The rotation taking z to the unit vector `axis`, about `z x axis`
/// (identity for `+z`, a half turn about x for `-z`), snapped: a joint axis
/// along a coordinate axis gives a signed permutation.
pub fn axis_alignment(axis: [f64; 3]) -> Matrix3<f64> {
    let [x, y, z] = axis;
    if z < -1.0 + 4.0 * f64::EPSILON {
        return Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
    }
    // Rodrigues for the rotation by the angle between z and the axis about
    // k = z x axis = (-y, x, 0): R = I + [k]x + [k]x^2 / (1 + z).
    let c = 1.0 / (1.0 + z);
    Matrix3::new(1.0 - c * x * x, -c * x * y, x, -c * x * y, 1.0 - c * y * y, y, -x, -y, z)
        .map(snap_unit)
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
    let mut previous = (0.0, 0.0); // (a', alpha') of the first step's D-H part
                                   // The previous link's alignment (placed joints): its axis to z.
    let mut previous_alignment = Matrix3::identity();
    let mut tool_in_body = Transform::from_pose(tool);
    let count = joints.len().min(bodies.len());
    for (index, (joint, body)) in joints.iter().zip(bodies.iter_mut()).enumerate() {
        // The transform from body frame i to link frame i, and the joint's
        // placement in body frame i-1.
        let dh_placement = |a: f64, alpha: f64| match joint.joint_type {
            JointType::Revolute => Placement::dh(a, alpha, joint.d),
            JointType::Prismatic => {
                // Rx(alpha) Tx(a) Rz(theta): beta is the fixed joint angle.
                let (sin_beta, cos_beta) = exact_sin_cos(joint.theta);
                Placement { cos_beta, sin_beta, ..Placement::dh(a, alpha, 0.0) }
            }
        };
        let (link_in_body, placement) = match convention {
            Convention::Modified => (Transform::identity(), dh_placement(joint.a, joint.alpha)),
            Convention::Standard => {
                let (a, alpha) = previous;
                previous = (joint.a, joint.alpha);
                (Transform::x_step(joint.a, joint.alpha), dh_placement(a, alpha))
            }
            Convention::Placed => {
                let alignment = axis_alignment(joint.axis);
                let placed = Transform::from_pose(&joint.origin);
                let fixed = Transform {
                    rotation: previous_alignment.transpose() * placed.rotation * alignment,
                    translation: previous_alignment.transpose() * placed.translation,
                };
                previous_alignment = alignment;
                let link_in_body =
                    Transform { rotation: alignment.transpose(), translation: Vector3::zeros() };
                (link_in_body, Placement::from_transform(&fixed))
            }
        };
        let (placement, motion) = match joint.joint_type {
            JointType::Revolute => {
                // A revolute joint's beta turns with it: into the offset.
                let beta = libm::atan2(placement.sin_beta, placement.cos_beta);
                let placement = Placement { cos_beta: 1.0, sin_beta: 0.0, ..placement };
                (placement, JointMotion::Revolute { offset: joint.offset + beta })
            }
            JointType::Prismatic => (placement, JointMotion::Prismatic { offset: joint.offset }),
        };
        let mut inertia = BodyInertia::of_link(&joint.link).transformed(&link_in_body);
        if index + 1 == count {
            tool_in_body = link_in_body.then(&Transform::from_pose(tool));
            inertia = inertia + BodyInertia::of_link(payload).transformed(&tool_in_body);
        }
        *body = BodyModel {
            placement,
            motion,
            mass: inertia.mass,
            first_moment: inertia.first_moment.into(),
            inertia: inertia.rotational.entries(),
            motor_inertia: joint.motor.map_or(0.0, |m| m.reflected_inertia()),
            viscous: joint.friction.viscous,
            coulomb: joint.friction.coulomb,
        };
    }
    if convention == Convention::Placed {
        if let Some(bodies) = bodies.get_mut(..count) {
            slide_along_axes(bodies, &mut tool_in_body);
        }
    }
    tool_in_body
}

/// Moves each body frame along its own joint axis to where the next frame's
/// origin (the tool's, for the last body) is closest, tip first, so that an
/// offset along a joint axis is carried up the chain to the first joint
/// whose axis it is not along.
///
/// A translation along a joint's axis commutes with the joint's motion,
/// `Rz(q) Tz(c) = Tz(c) Rz(q)` (and `Tz(q) Tz(c)`), so it may sit on either
/// side of it: body `i` at `c` further along its axis puts `F_i z c` into
/// its own placement's origin, takes `c` off the next origin's z, and
/// carries its inertia about the new origin. The dynamics and the tool do
/// not change. This is what a D-H table does by construction (`d_i` sums
/// the offsets along parallel axes), and what a URDF, whose link frames sit
/// wherever the file's author put them, does not: the UR5's sideways
/// offsets of 0.13585, -0.1197 and 0.093 m along its parallel shoulder,
/// elbow and wrist axes become one, as in its D-H `d4`, and the Jacobian no
/// longer needs the points in between.
fn slide_along_axes(bodies: &mut [BodyModel], tool: &mut Transform<f64>) {
    let mut next_origin_z = &mut tool.translation.z;
    for body in bodies.iter_mut().rev() {
        let c = core::mem::take(next_origin_z);
        if c != 0.0 {
            let shifted = BodyInertia::<f64>::constant(body.mass, body.first_moment, body.inertia)
                .transformed(&Transform {
                    rotation: Matrix3::identity(),
                    translation: Vector3::new(0.0, 0.0, -c),
                });
            body.first_moment = shifted.first_moment.into();
            body.inertia = shifted.rotational.entries();
            // F_i Tz(c) = Tr(origin + R_F z c) R_F; R_F's z column is exact
            // where its sines and cosines are snapped.
            let axis = body.placement.rotation().column(2).into_owned();
            for (o, a) in body.placement.origin.iter_mut().zip(axis.iter()) {
                *o += a * c;
            }
        }
        // (The first body's own origin is in the base frame, which has no
        // axis to slide along: the loop ends there.)
        next_origin_z = &mut body.placement.origin[2];
    }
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

/// `bodies`, their joint values `q` and one per-body `work` slice, each cut
/// to one length: the shortest of the three, lowered further by `limit`
/// (given it; [`core::convert::identity`] for no other slice). The common
/// start of every pass, after which the passes zip the slices and index
/// nothing. Never `None` when `limit` does not raise the length (each cut is
/// then within its slice), but a pass returns early on it rather than index.
#[inline(always)]
pub(crate) fn common_prefix<'b, 'q, 'w, S, W>(
    bodies: &'b [BodyModel],
    q: &'q [S],
    work: &'w mut [W],
    limit: impl FnOnce(usize) -> usize,
) -> Option<(&'b [BodyModel], &'q [S], &'w mut [W])> {
    let n = limit(bodies.len().min(q.len()).min(work.len()));
    Some((bodies.get(..n)?, q.get(..n)?, work.get_mut(..n)?))
}
