//! The robot file's schema: from the node tree to a validated [`Robot`],
//! with every key, type, unit, default and physical constraint of
//! `docs/robot-description.md`. The generic reading (mappings, numbers,
//! lists) is [`Reader`]'s; this adds the robot format's pieces (poses,
//! links, inertias, joints) to it.

use std::borrow::ToOwned;
use std::collections::BTreeMap;
use std::format;
use std::string::String;
use std::vec::Vec;

use super::expr::Dim;
use super::inertia;
use super::message::{inertia_message, num, quote};
use super::node::{Kind, Node};
use super::reader::{found, Fields, Reader, R};
use crate::model::{
    Convention, Friction, Inertia, Joint, JointLimits, JointType, Link, Motor, Pose, Robot,
    MAX_JOINTS, STANDARD_GRAVITY,
};

const TOP_KEYS: &[&str] =
    &["name", "description", "convention", "gravity", "base", "joints", "tool", "payload"];
const JOINT_KEYS: &[&str] =
    &["name", "type", "a", "alpha", "d", "theta", "offset", "limits", "friction", "motor", "link"];
const POSE_KEYS: &[&str] = &["xyz", "rpy"];
const LIMIT_KEYS: &[&str] = &["position", "velocity", "acceleration", "effort"];
const FRICTION_KEYS: &[&str] = &["viscous", "coulomb"];
const MOTOR_KEYS: &[&str] = &["inertia", "gear_ratio"];
const LINK_KEYS: &[&str] = &["mass", "com", "inertia"];
const INERTIA_KEYS: &[&str] = &["xx", "yy", "zz", "xy", "xz", "yz"];

/// Builds the robot from the document's root node.
pub(crate) fn robot(file: &str, root: &Node) -> R<Robot> {
    Reader::new(file).robot(root)
}

/// What a joint value `q` (and so `offset` and `limits.position`) measures:
/// an angle for a revolute joint, a length for a prismatic one.
pub fn joint_dim(joint_type: JointType) -> Dim {
    match joint_type {
        JointType::Revolute => Dim::Angle,
        JointType::Prismatic => Dim::Length,
    }
}

pub use crate::model::MAX_JOINT_VALUE;

/// Why `value` (rad or m, as `joint_type` measures it, finite) is not a
/// joint value to start or move from: `None` within `±MAX_JOINT_VALUE`,
/// else the rest of a sentence that names the value first.
pub fn joint_value_error(joint_type: JointType, value: f64) -> Option<String> {
    match joint_type {
        JointType::Revolute => {
            beyond(value, "rad", "a joint's motion", ": give the angle less its whole turns")
        }
        JointType::Prismatic => beyond(value, "m", "a joint's motion", ""),
    }
}

/// The first of `values` (one per joint of `robot`, in its order) that is
/// no joint value to start or move from, with [`joint_value_error`]'s
/// reason; for joint values given outside a robot file (a states file,
/// a command line).
pub fn first_joint_value_error(robot: &Robot, values: &[f64]) -> Option<(usize, String)> {
    let types = robot.joints.iter().map(|joint| joint.joint_type);
    values.iter().zip(types).enumerate().find_map(|(i, (&value, joint_type))| {
        joint_value_error(joint_type, value).map(|why| (i, why))
    })
}

/// Why `value` (rad, finite) is not a fixed angle of a robot's geometry
/// (`alpha`, a prismatic joint's `theta`, an `rpy` angle): as
/// [`joint_value_error`], the same bound.
pub fn fixed_angle_error(value: f64) -> Option<String> {
    beyond(value, "rad", "its sine and cosine", ": give the angle less its whole turns")
}

/// `None` within `±MAX_JOINT_VALUE`, else why not, naming `value` first.
fn beyond(value: f64, unit: &str, what_fades: &str, hint: &str) -> Option<String> {
    if value.abs() <= MAX_JOINT_VALUE {
        return None;
    }
    Some(format!(
        "{} {unit} is beyond ±{} {unit}, where f64 no longer resolves {what_fades}{hint}",
        num(value),
        num(MAX_JOINT_VALUE)
    ))
}

fn valid_name(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some('a'..='z'))
        && chars.all(|c| matches!(c, 'a'..='z' | '0'..='9' | '_'))
}

impl Reader<'_> {
    /// A robot or joint name: text matching `[a-z][a-z0-9_]*`.
    fn name<'n>(&self, n: &'n Node, path: &str) -> R<&'n str> {
        let s = self.string(n, path, "a name matching [a-z][a-z0-9_]*")?;
        if !valid_name(s) {
            return Err(self.err(
                n,
                format!(
                    "{path} must match [a-z][a-z0-9_]* (a lowercase letter, then lowercase \
                     letters, digits or `_`), found {}",
                    quote(s)
                ),
            ));
        }
        Ok(s)
    }

    /// A pose `{xyz, rpy}`, each defaulting to `[0, 0, 0]`.
    pub fn pose(&self, n: &Node, path: &str) -> R<Pose> {
        let f = self.fields(n, path, POSE_KEYS)?;
        let mut pose = Pose::IDENTITY;
        if let Some(x) = f.get("xyz") {
            pose.xyz = self.vec3(x, &f.path("xyz"), Dim::Length, "[x, y, z]")?;
        }
        if let Some(x) = f.get("rpy") {
            let path = f.path("rpy");
            pose.rpy = self.vec3(x, &path, Dim::Angle, "[roll, pitch, yaw]")?;
            // (`vec3` read a list of three, so these are its items.)
            let items = match &x.kind {
                Kind::Seq(items) => items.as_slice(),
                _ => &[],
            };
            for (i, (item, angle)) in items.iter().zip(pose.rpy).enumerate() {
                if let Some(e) = fixed_angle_error(angle) {
                    return Err(self.err(item, format!("{path}[{i}] = {e}")));
                }
            }
        }
        Ok(pose)
    }

    /// A fixed angle of the geometry (`alpha`, `theta`), 0 when absent,
    /// within [`fixed_angle_error`]'s bound.
    fn fixed_angle(&self, f: &Fields, key: &str) -> R<f64> {
        let angle = self.opt_number(f, key, Dim::Angle, 0.0)?;
        match (f.get(key), fixed_angle_error(angle)) {
            (Some(n), Some(e)) => Err(self.err(n, format!("{} = {e}", f.path(key)))),
            _ => Ok(angle),
        }
    }

    fn robot(&self, root: &Node) -> R<Robot> {
        let f = self.document(root, TOP_KEYS, "at least `name` and `joints`")?;

        let name = self.name(self.required(&f, "name")?, "name")?;

        let description = match f.get("description") {
            Some(n) => Some(self.string(n, "description", "text")?.to_owned()),
            None => None,
        };

        let convention = match f.get("convention") {
            None => Convention::Standard,
            Some(n) => self.keyword(
                n,
                "convention",
                &[("standard", Convention::Standard), ("modified", Convention::Modified)],
            )?,
        };

        let gravity = match f.get("gravity") {
            Some(n) => self.vec3(n, "gravity", Dim::Plain, "[x, y, z] (m/s²)")?,
            None => STANDARD_GRAVITY,
        };

        let base = match f.get("base") {
            Some(n) => self.pose(n, "base")?,
            None => Pose::IDENTITY,
        };

        let joints_node = self.required(&f, "joints")?;
        let items = self.non_empty_list(joints_node, "joints", "joint", "- a: ...")?;
        let mut joints = Vec::with_capacity(items.len());
        let mut joint_names: Vec<String> = Vec::with_capacity(items.len());
        let mut name_index: BTreeMap<String, usize> = BTreeMap::new();
        for (i, item) in items.iter().enumerate() {
            let path = format!("joints[{i}]");
            let (joint, name, name_node) = self.joint(item, &path, i)?;
            if let Some(j) = name_index.get(&name) {
                return Err(self.err(
                    name_node.unwrap_or(item),
                    format!("{path}.name `{name}` is already the name of joints[{j}]"),
                ));
            }
            name_index.insert(name.clone(), i);
            joints.push(joint);
            joint_names.push(name);
        }
        // After the joints are read (in linear time), so that an error in one
        // of them is reported where it is.
        if items.len() > MAX_JOINTS {
            return Err(self.err(
                joints_node,
                format!(
                    "joints lists {} joints, more than the {MAX_JOINTS} robodyn takes",
                    items.len()
                ),
            ));
        }

        let tool = match f.get("tool") {
            Some(n) => self.pose(n, "tool")?,
            None => Pose::IDENTITY,
        };
        let payload = match f.get("payload") {
            Some(n) => self.link(n, "payload")?,
            None => Link::default(),
        };
        Ok(Robot {
            name: name.to_owned(),
            description,
            convention,
            gravity,
            base,
            joints,
            joint_names,
            tool,
            payload,
        })
    }

    /// One joint; also its name and the node of its `name` value, if given.
    fn joint<'n>(
        &self,
        n: &'n Node,
        path: &str,
        index: usize,
    ) -> R<(Joint, String, Option<&'n Node>)> {
        let f = self.fields(n, path, JOINT_KEYS)?;

        let name_node = f.get("name");
        let name = match name_node {
            Some(nn) => self.name(nn, &f.path("name"))?.to_owned(),
            None => format!("joint{}", index + 1),
        };

        let joint_type = match f.get("type") {
            None => JointType::Revolute,
            Some(t) => self.keyword(
                t,
                &f.path("type"),
                &[("revolute", JointType::Revolute), ("prismatic", JointType::Prismatic)],
            )?,
        };
        // What `q` (and so `offset` and `limits.position`) measures.
        let q_dim = joint_dim(joint_type);

        let a = self.opt_number(&f, "a", Dim::Length, 0.0)?;
        let alpha = self.fixed_angle(&f, "alpha")?;
        let mut d = 0.0;
        let mut theta = 0.0;
        match joint_type {
            JointType::Revolute => {
                d = self.opt_number(&f, "d", Dim::Length, 0.0)?;
                if let Some(k) = f.key_node("theta") {
                    return Err(self.err(
                        k,
                        format!(
                            "{} is only for a prismatic joint; a revolute joint has \
                             theta = q + offset, so give a fixed angle as `offset`",
                            f.path("theta")
                        ),
                    ));
                }
            }
            JointType::Prismatic => {
                theta = self.fixed_angle(&f, "theta")?;
                if let Some(dn) = f.get("d") {
                    let p = f.path("d");
                    let v = self.number(dn, &p, Dim::Length)?;
                    if v != 0.0 {
                        return Err(self.err(
                            dn,
                            format!(
                                "{p} must not be set on a prismatic joint, which has \
                                 d = q + offset; found {} m (give a fixed length as `offset`)",
                                num(v)
                            ),
                        ));
                    }
                }
            }
        }
        let offset = self.opt_number(&f, "offset", q_dim, 0.0)?;
        // Part of every joint value (`q + offset`): the same bound as a path's.
        if let (Some(n), Some(e)) = (f.get("offset"), joint_value_error(joint_type, offset)) {
            return Err(self.err(n, format!("{} = {e}", f.path("offset"))));
        }

        let limits = match f.get("limits") {
            Some(l) => self.limits(l, &f.path("limits"), q_dim)?,
            None => JointLimits::default(),
        };

        let friction = match f.get("friction") {
            Some(fr) => {
                let g = self.fields(fr, &f.path("friction"), FRICTION_KEYS)?;
                let mut friction = Friction::default();
                for (key, slot) in
                    [("viscous", &mut friction.viscous), ("coulomb", &mut friction.coulomb)]
                {
                    if let Some(v) = g.get(key) {
                        *slot = self.bounded(v, &g.path(key), Dim::Plain, false)?;
                    }
                }
                friction
            }
            None => Friction::default(),
        };

        let motor = match f.get("motor") {
            Some(m) => {
                let g = self.fields(m, &f.path("motor"), MOTOR_KEYS)?;
                let inertia = self.bounded(
                    self.required(&g, "inertia")?,
                    &g.path("inertia"),
                    Dim::Plain,
                    false,
                )?;
                let gear_ratio = match g.get("gear_ratio") {
                    Some(r) => {
                        let p = g.path("gear_ratio");
                        let v = self.number(r, &p, Dim::Plain)?;
                        if v == 0.0 {
                            return Err(self.err(r, format!("{p} must not be 0")));
                        }
                        v
                    }
                    None => 1.0,
                };
                Some(Motor { inertia, gear_ratio })
            }
            None => None,
        };

        let link = match f.get("link") {
            Some(l) => self.link(l, &f.path("link"))?,
            None => Link::default(),
        };

        let joint = Joint {
            joint_type,
            a,
            alpha,
            d,
            theta,
            offset,
            limits,
            friction,
            motor,
            link,
            ..Joint::default()
        };
        Ok((joint, name, name_node))
    }

    fn limits(&self, n: &Node, path: &str, q_dim: Dim) -> R<JointLimits> {
        let f = self.fields(n, path, LIMIT_KEYS)?;
        let mut limits = JointLimits::default();
        if let Some(p) = f.get("position") {
            let pp = f.path("position");
            let items = match &p.kind {
                Kind::Seq(items) => items.as_slice(),
                _ => &[],
            };
            let [lo_n, hi_n] = items else {
                return Err(
                    self.err(p, format!("{pp} must be a list [lower, upper], found {}", found(p)))
                );
            };
            let lo = self.number(lo_n, &format!("{pp}[0]"), q_dim)?;
            let hi = self.number(hi_n, &format!("{pp}[1]"), q_dim)?;
            if lo > hi {
                return Err(self.err(
                    p,
                    format!(
                        "{pp} must be [lower, upper] with lower <= upper, found lower {}{} > upper {}{}",
                        num(lo),
                        q_dim.si(),
                        num(hi),
                        q_dim.si()
                    ),
                ));
            }
            limits.position = Some([lo, hi]);
        }
        for (key, slot) in [
            ("velocity", &mut limits.velocity),
            ("acceleration", &mut limits.acceleration),
            ("effort", &mut limits.effort),
        ] {
            if let Some(v) = f.get(key) {
                *slot = Some(self.bounded(v, &f.path(key), Dim::Plain, true)?);
            }
        }
        Ok(limits)
    }

    /// A `link` or the `payload`: `mass` (required, `>= 0`), `com`,
    /// `inertia` (checked as physically possible).
    pub fn link(&self, n: &Node, path: &str) -> R<Link> {
        let f = self.fields(n, path, LINK_KEYS)?;
        let mass = self.bounded(self.required(&f, "mass")?, &f.path("mass"), Dim::Mass, false)?;
        let com = match f.get("com") {
            Some(c) => self.vec3(c, &f.path("com"), Dim::Length, "[x, y, z]")?,
            None => [0.0; 3],
        };
        let inertia = match f.get("inertia") {
            Some(i) => self.inertia(i, &f.path("inertia"))?,
            None => Inertia::default(),
        };
        Ok(Link { mass, com, inertia })
    }

    /// An inertia `{xx, yy, zz, xy, xz, yz}`, each defaulting to 0, checked
    /// as physically possible.
    pub fn inertia(&self, n: &Node, path: &str) -> R<Inertia> {
        let f = self.fields(n, path, INERTIA_KEYS)?;
        let mut v = [0.0; 6];
        for (key, slot) in INERTIA_KEYS.iter().zip(v.iter_mut()) {
            *slot = self.opt_number(&f, key, Dim::Plain, 0.0)?;
        }
        let [xx, yy, zz, xy, xz, yz] = v;
        let i = Inertia { xx, yy, zz, xy, xz, yz };
        match inertia::check(&i) {
            Ok(()) => Ok(i),
            Err(p) => Err(self.err(n, inertia_message(path, &i, p))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joint_values_up_to_a_million_are_accepted_and_beyond_refused_in_their_unit() {
        for joint_type in [JointType::Revolute, JointType::Prismatic] {
            for ok in [0.0, -0.0, 3.2, 1e6, -1e6, f64::MIN_POSITIVE] {
                assert_eq!(joint_value_error(joint_type, ok), None, "{ok}");
            }
        }
        let angle = joint_value_error(JointType::Revolute, 1.000_001e6).expect("beyond");
        assert!(angle.starts_with("1000001 rad is beyond ±1000000 rad"), "{angle}");
        assert!(angle.ends_with("give the angle less its whole turns"), "{angle}");
        let length = joint_value_error(JointType::Prismatic, -1e308).expect("beyond");
        assert!(length.starts_with("-1e308 m is beyond ±1000000 m"), "{length}");
        assert!(!length.contains("turns"), "{length}");
    }
}
