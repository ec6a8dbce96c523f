//! A robot as URDF ([`to_urdf`]): the file `robodyn convert ROBOT.yaml --to
//! urdf` writes, for RViz, Pinocchio, MuJoCo's URDF import and robodyn's own
//! URDF loader.
//!
//! The URDF is written from the body chain (`crate::body`), so it is the
//! same for either D-H convention and for placed joints: link `link_i` is
//! body frame `i` (joint `i`'s frame after its motion, its axis z); joint
//! `i`'s origin is body `i`'s placement with the joint offset folded in
//! (`Rz(offset)` or `Tz(offset)`: URDF has no offset, so `q` keeps its
//! meaning and the limits stay as they are). The world is link `world`,
//! and `base_link` sits at the robot's base pose (a fixed joint). The tool
//! is link `tool` on a fixed joint `tool_joint`, the payload (if it has
//! mass) link `payload` on `tool`, so that loading the file with
//! `tool = "tool"` gives the same tool frame.
//!
//! What URDF cannot say is written as comments at the top of the file:
//! gravity (URDF has none; robodyn's URDF loader assumes −9.81 along z
//! unless told, Pinocchio likewise), motor reflected inertia (`gear_ratio²
//! × inertia`, Pinocchio's armature, no URDF element), acceleration limits.
//! A revolute joint without position limits is `continuous`; a missing
//! velocity or effort limit is written `0` (which robodyn's loader reads as
//! no limit).

// Keeps the library's no-panic lints, unlike the YAML loader.
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic, clippy::indexing_slicing)
)]

use std::format;
use std::string::String;

use nalgebra::{Matrix3, Vector3};

use super::urdf::pose_of;
use crate::body::{BodyChain, BodyModel, JointMotion};
use crate::frames::Transform;
use crate::inertia::BodyInertia;
use crate::model::{JointType, Link, Pose, Robot};

/// The URDF text of `robot`; `source` names the file it came from, in a
/// comment.
pub fn to_urdf(robot: &Robot, source: &str) -> String {
    let mut free = robot.clone();
    free.payload = Link::default();
    let chain = BodyChain::from_robot(&free);
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\"?>\n");
    out.push_str(&format!(
        "<!-- Written by `robodyn convert` from {} (robot {}, {} joints). -->\n",
        comment(source),
        comment(&robot.name),
        robot.dof()
    ));
    out.push_str(&format!(
        "<!-- gravity: {} {} {} m/s^2 in the world frame (link world). URDF has no gravity: \
         robodyn's URDF loader and Pinocchio assume 0 0 -9.81 unless given another. -->\n",
        n(robot.gravity[0]),
        n(robot.gravity[1]),
        n(robot.gravity[2])
    ));
    for (joint, name) in robot.joints.iter().zip(&robot.joint_names) {
        if let Some(motor) = joint.motor {
            out.push_str(&format!(
                "<!-- joint {}: motor reflected inertia {} kg m^2 (gear_ratio^2 x rotor inertia) \
                 is not expressible in URDF and is left out (Pinocchio's armature). -->\n",
                comment(name),
                n(motor.reflected_inertia())
            ));
        }
        if let Some(a) = joint.limits.acceleration {
            out.push_str(&format!(
                "<!-- joint {}: acceleration limit {} (URDF has none). -->\n",
                comment(name),
                n(a)
            ));
        }
    }
    out.push_str(&format!("<robot name=\"{}\">\n", attr(&robot.name)));
    out.push_str("  <link name=\"world\"/>\n");
    out.push_str("  <link name=\"base_link\"/>\n");
    out.push_str("  <joint name=\"base_joint\" type=\"fixed\">\n");
    out.push_str("    <parent link=\"world\"/>\n    <child link=\"base_link\"/>\n");
    out.push_str(&origin(&pose_of(&chain.base)));
    out.push_str("  </joint>\n");
    let mut parent = String::from("base_link");
    for (i, ((joint, body), name)) in
        robot.joints.iter().zip(&chain.bodies).zip(&robot.joint_names).enumerate()
    {
        let link = format!("link_{}", i + 1);
        out.push_str(&format!("  <link name=\"{link}\">\n"));
        out.push_str(&inertial(body));
        out.push_str("  </link>\n");
        let continuous = joint.joint_type == JointType::Revolute && joint.limits.position.is_none();
        let kind = match (joint.joint_type, continuous) {
            (JointType::Prismatic, _) => "prismatic",
            (JointType::Revolute, true) => "continuous",
            (JointType::Revolute, false) => "revolute",
        };
        out.push_str(&format!("  <joint name=\"{}\" type=\"{kind}\">\n", attr(name)));
        out.push_str(&format!("    <parent link=\"{parent}\"/>\n    <child link=\"{link}\"/>\n"));
        out.push_str(&origin(&pose_of(&joint_origin(body))));
        out.push_str("    <axis xyz=\"0 0 1\"/>\n");
        let lower_upper = match (continuous, joint.limits.position) {
            (false, Some([lower, upper])) => {
                format!(" lower=\"{}\" upper=\"{}\"", n(lower), n(upper))
            }
            _ => String::new(),
        };
        out.push_str(&format!(
            "    <limit{lower_upper} effort=\"{}\" velocity=\"{}\"/>\n",
            n(joint.limits.effort.unwrap_or(0.0)),
            n(joint.limits.velocity.unwrap_or(0.0))
        ));
        if joint.friction.viscous != 0.0 || joint.friction.coulomb != 0.0 {
            out.push_str(&format!(
                "    <dynamics damping=\"{}\" friction=\"{}\"/>\n",
                n(joint.friction.viscous),
                n(joint.friction.coulomb)
            ));
        }
        out.push_str("  </joint>\n");
        parent = link;
    }
    out.push_str("  <link name=\"tool\"/>\n");
    out.push_str("  <joint name=\"tool_joint\" type=\"fixed\">\n");
    out.push_str(&format!("    <parent link=\"{parent}\"/>\n    <child link=\"tool\"/>\n"));
    out.push_str(&origin(&pose_of(&chain.tool)));
    out.push_str("  </joint>\n");
    if robot.payload.mass != 0.0 {
        let payload = BodyInertia::of_link(&robot.payload);
        out.push_str("  <link name=\"payload\">\n");
        out.push_str(&inertial_of(payload.mass, payload.first_moment, payload.rotational.matrix()));
        out.push_str("  </link>\n");
        out.push_str("  <joint name=\"payload_joint\" type=\"fixed\">\n");
        out.push_str("    <parent link=\"tool\"/>\n    <child link=\"payload\"/>\n");
        out.push_str("  </joint>\n");
    }
    out.push_str("</robot>\n");
    out
}

/// Body `i`'s placement with the joint offset folded in.
fn joint_origin(body: &BodyModel) -> Transform<f64> {
    let p = &body.placement;
    let placement = Transform { rotation: p.rotation(), translation: Vector3::from(p.origin) };
    let offset = match body.motion {
        JointMotion::Revolute { offset } => {
            let (s, c) = crate::scalar::exact_sin_cos(offset);
            Transform {
                rotation: Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
                translation: Vector3::zeros(),
            }
        }
        JointMotion::Prismatic { offset } => {
            Transform { rotation: Matrix3::identity(), translation: Vector3::new(0.0, 0.0, offset) }
        }
    };
    placement.then(&offset)
}

fn origin(pose: &Pose) -> String {
    let [x, y, z] = pose.xyz.map(n);
    let [r, p, w] = pose.rpy.map(n);
    format!("    <origin xyz=\"{x} {y} {z}\" rpy=\"{r} {p} {w}\"/>\n")
}

/// A number as URDF text: the shortest form that reads back exactly,
/// exponent notation for very small or large magnitudes, `-0` as `0`.
fn n(v: f64) -> String {
    format!("{}", crate::readable::Readable(v + 0.0))
}

fn inertial(body: &BodyModel) -> String {
    let [xx, yy, zz, xy, xz, yz] = body.inertia;
    let about_origin = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
    inertial_of(body.mass, Vector3::from(body.first_moment), about_origin)
}

/// An `<inertial>` from the mass, first moment and inertia about the frame
/// origin (URDF wants the centre of mass and the inertia about it).
fn inertial_of(mass: f64, first_moment: Vector3<f64>, about_origin: Matrix3<f64>) -> String {
    let c = if mass > 0.0 { first_moment / mass } else { Vector3::zeros() };
    let shift = (Matrix3::identity() * c.dot(&c) - c * c.transpose()) * mass;
    let i = about_origin - shift;
    format!(
        "    <inertial>\n      <origin xyz=\"{} {} {}\" rpy=\"0 0 0\"/>\n      <mass value=\"{}\"/>\n      \
         <inertia ixx=\"{}\" iyy=\"{}\" izz=\"{}\" ixy=\"{}\" ixz=\"{}\" iyz=\"{}\"/>\n    </inertial>\n",
        n(c.x),
        n(c.y),
        n(c.z),
        n(mass),
        n(i.m11),
        n(i.m22),
        n(i.m33),
        n(i.m12),
        n(i.m13),
        n(i.m23)
    )
}

/// Text for an attribute value: `& < > "` escaped.
fn attr(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// Text for a comment: no `--`.
fn comment(s: &str) -> String {
    s.replace("--", "- -")
}
