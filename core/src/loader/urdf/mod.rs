//! The URDF loader: [`Robot::from_urdf_str`], [`Robot::from_urdf_file`],
//! and [`load`] with [`UrdfOptions`] (tip, tool, gravity, non-physical
//! inertias) for the whole answer ([`UrdfRobot`]: the chain, the locked
//! joints, warnings).
//!
//! A URDF describes a tree of links joined by joints; robodyn's dynamics
//! are those of one serial chain. The loader turns the tree into that chain
//! the way Pinocchio's `buildModelFromUrdf` followed by `buildReducedModel`
//! would:
//!
//! - `fixed` joints are merged: the child link's inertia is added exactly
//!   (mass, first moment, inertia about the frame origin) to the body that
//!   carries it, and the joint's origin is carried into the next joint's
//!   origin (or into the tool);
//! - the chain runs from the root link (the one link that is no joint's
//!   child) to the *tip*: the one leaf of the tree of movable joints, or the
//!   link [`UrdfOptions::tip`] names when the tree branches (a gripper's
//!   fingers, a second arm);
//! - every movable joint off that chain (or beyond the tip) is *locked* at
//!   zero and merged like a fixed joint, its subtree's inertia added to the
//!   chain body that carries it (the root link and what is attached to it
//!   rigidly carry no joint and do not enter the dynamics);
//! - joints `revolute`, `continuous` (no position limit) and `prismatic`,
//!   with `origin xyz rpy` and a unit `axis` (default `1 0 0`, as URDF);
//!   `inertial` (origin, mass, inertia, one of each; no `inertial` =
//!   massless, an `inertial` without `inertia` refused); `limit` (lower,
//!   upper, velocity, effort: a velocity or effort of 0, which URDF files use
//!   for "unknown", is no limit); `dynamics damping friction` (viscous and
//!   Coulomb friction);
//! - the tool is the tip link's frame, or the link [`UrdfOptions::tool`]
//!   names, which must be rigidly attached to the tip (through fixed joints);
//! - gravity is −9.81 m/s² along the root link's z (Pinocchio's default),
//!   unless [`UrdfOptions::gravity`] gives another world-frame vector; the
//!   root link is the world frame (`Robot::base` is the identity).
//!
//! **Right angles printed rounded.** URDF files print π/2 as `1.57079632679`
//! or `1.5708`-with-more-digits, a few 1e-12 off. Each `rpy` angle within
//! 1e-10 of a multiple of π/2 is snapped to that multiple, and each axis
//! component within 1e-10 of 0 or ±1 to it (the axis then renormalised), so
//! that the body chain finds exact zeros and ones and generated code keeps
//! the sparsity a D-H table has. The rotation changes by at most 1e-10 rad,
//! far below what any URDF's numbers mean.
//!
//! Refused, each with `file:line:col`: floating and planar joints, `mimic`
//! joints on the chain, a link that is the child of two joints, links that
//! no root reaches (a cycle), several roots or none, a joint naming a link
//! that does not exist, duplicate link or joint names, a tip or tool that
//! does not exist (or a tool not rigidly attached to the tip), a chain with
//! no movable joint or more than [`MAX_JOINTS`](crate::model::MAX_JOINTS),
//! a second `inertial`, `mass` or `inertia`, zero axes and axes whose
//! length is off 1 by more than 1e-6, negative masses, negative damping,
//! friction, velocity or effort, `lower > upper`, inertias that are not
//! physically possible (the YAML loader's checks and messages;
//! [`UrdfOptions::accept_nonphysical_inertia`] turns them into warnings),
//! numbers that are not finite or subnormal, `rpy` angles beyond ±1e6 rad
//! ([`MAX_JOINT_VALUE`](crate::model::MAX_JOINT_VALUE)), other numbers
//! beyond ±1e9 but a `<limit>`'s, which is only compared with
//! ([`MAX_MAGNITUDE`](crate::model::MAX_MAGNITUDE)), missing required
//! attributes, xacro macros (run `xacro` first), DTDs and malformed XML.
//! Ignored: `visual`, `collision` (and so every mesh), `material`,
//! `gazebo`, `transmission`, `calibration`, `safety_controller` and any
//! other element or attribute URDF's dynamics do not use.
//!
//! Names: joint names are kept as the file spells them (the generated code
//! does not use them); the robot's name is made `[a-z][a-z0-9_]*`
//! (lowercased, every other character `_`, `r` put first if it does not
//! start with a letter) since generated type names come from it.

// This module keeps the library's no-panic lints, unlike the YAML loader.
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic, clippy::indexing_slicing)
)]

use std::borrow::ToOwned;
use std::collections::BTreeMap;
use std::format;
use std::path::Path;
use std::string::{String, ToString};
use std::vec::Vec;

use nalgebra::{Matrix3, Vector3};
use roxmltree::{Document, Node, ParsingOptions};

pub use super::urdf_export::to_urdf;

mod chain;

use super::inertia;
use super::message::{inertia_message, num, quote};
use super::schema::fixed_angle_error;
use super::{read_text_file, too_large, LoadError, MAX_FILE_BYTES};
use crate::frames::Transform;
use crate::inertia::{BodyInertia, Sym3};
use crate::model::{
    Convention, Friction, Inertia, Joint, JointLimits, JointType, Link, Pose, Robot,
};

/// Gravity when [`UrdfOptions::gravity`] gives none: −9.81 m/s² along the
/// root link's z, as Pinocchio and most URDF tools assume.
pub const URDF_GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// How far (rad) an `rpy` angle may be from a multiple of π/2, or an axis
/// component from 0 or ±1, to be snapped to it.
pub const RIGHT_ANGLE_SNAP: f64 = 1e-10;

/// How far an axis's length may be from 1.
pub const AXIS_TOLERANCE: f64 = 1e-6;

/// Most XML nodes accepted (elements, attributes' text, comments).
const MAX_NODES: u32 = 1_000_000;

/// What the caller decides that the file does not say.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UrdfOptions {
    /// The link that ends the chain; needed when the movable joints branch.
    pub tip: Option<String>,
    /// The tool link, rigidly attached to the tip; the tip link by default.
    pub tool: Option<String>,
    /// World-frame gravity (the root link is the world); [`URDF_GRAVITY`] by default.
    pub gravity: Option<[f64; 3]>,
    /// Accept inertias that are not physically possible, with a warning.
    pub accept_nonphysical_inertia: bool,
}

/// A URDF loaded as a chain, with what was done to get it.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfRobot {
    /// The chain's dynamics (convention [`Convention::Placed`]).
    pub robot: Robot,
    /// Link names from the root to the tip, fixed-joint links included.
    pub chain: Vec<String>,
    /// The tool link (the tip unless another was named).
    pub tool: String,
    /// Movable joints locked at zero (off the chain or beyond the tip), in file order.
    pub locked: Vec<String>,
    /// Mass of the root link and of everything attached to it without a
    /// chain joint between (it does not move and is not in `robot`), kg.
    pub base_mass: f64,
    /// What was accepted despite being doubtful.
    pub warnings: Vec<String>,
}

impl Robot {
    /// Loads a URDF file with default options; errors name the file as `path` displays.
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Robot, LoadError> {
        load_file(path, &UrdfOptions::default()).map(|u| u.robot)
    }

    /// Loads a robot from URDF text with default options; errors name the
    /// file `name_for_errors`.
    pub fn from_urdf_str(text: &str, name_for_errors: &str) -> Result<Robot, LoadError> {
        load(text, name_for_errors, &UrdfOptions::default()).map(|u| u.robot)
    }
}

/// Loads a URDF file; errors name the file as `path` displays.
pub fn load_file(path: impl AsRef<Path>, options: &UrdfOptions) -> Result<UrdfRobot, LoadError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let text = read_text_file(path, &name)?;
    load(&text, &name, options)
}

/// Loads URDF text; errors name the file `file`.
pub fn load(text: &str, file: &str, options: &UrdfOptions) -> Result<UrdfRobot, LoadError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(LoadError::nowhere(file, too_large(text.len())));
    }
    let parsing =
        ParsingOptions { allow_dtd: false, nodes_limit: MAX_NODES, ..ParsingOptions::default() };
    let doc = Document::parse_with_options(text, parsing).map_err(|e| {
        let pos = e.pos();
        let message = e.to_string();
        let message = message.strip_suffix(&format!(" at {pos}")).unwrap_or(&message);
        LoadError::at(file, pos.row as usize, pos.col as usize, format!("XML: {message}"))
    })?;
    let reader = Reader { doc: &doc, file, options, warnings: Vec::new() };
    reader.robot()
}

/// A rigid body's inertial parameters in a link frame.
#[derive(Clone, Copy, Debug)]
struct LinkData<'a> {
    name: &'a str,
    node: Node<'a, 'a>,
    link: Link,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
}

#[derive(Clone, Copy, Debug)]
struct JointData<'a> {
    name: &'a str,
    kind: Kind,
    parent: usize,
    child: usize,
    origin: Pose,
    axis: [f64; 3],
    limits: JointLimits,
    friction: Friction,
    mimic: Option<Node<'a, 'a>>,
}

type R<T> = Result<T, LoadError>;

struct Reader<'a, 'o> {
    doc: &'a Document<'a>,
    file: &'o str,
    options: &'o UrdfOptions,
    warnings: Vec<String>,
}

impl<'a> Reader<'a, '_> {
    fn err_at(&self, pos: usize, message: String) -> LoadError {
        let p = self.doc.text_pos_at(pos);
        LoadError::at(self.file, p.row as usize, p.col as usize, message)
    }

    fn err(&self, node: Node, message: String) -> LoadError {
        self.err_at(node.range().start, message)
    }

    /// An error at an attribute's value (or its element when absent).
    fn err_attr(&self, node: Node, attr: &str, message: String) -> LoadError {
        match node.attribute_node(attr) {
            Some(a) => self.err_at(a.range_value().start, message),
            None => self.err(node, message),
        }
    }

    fn required(&self, node: Node<'a, 'a>, attr: &str) -> R<&'a str> {
        node.attribute(attr).ok_or_else(|| {
            self.err(node, format!("<{}> needs the attribute `{attr}`", node.tag_name().name()))
        })
    }

    /// The first child element called `tag`.
    fn child(node: Node<'a, 'a>, tag: &str) -> Option<Node<'a, 'a>> {
        node.children().find(|c| c.is_element() && c.tag_name().name() == tag)
    }

    /// The one `<tag>` child of `node`, if any; a second is an error at it
    /// (URDF allows one, and its readers take the first silently).
    fn only_child(&self, node: Node<'a, 'a>, tag: &str) -> R<Option<Node<'a, 'a>>> {
        let mut children = node.children().filter(|c| c.is_element() && c.tag_name().name() == tag);
        let first = children.next();
        match children.next() {
            Some(second) => Err(self.err(
                second,
                format!("<{}> has a second <{tag}>: it takes one", node.tag_name().name()),
            )),
            None => Ok(first),
        }
    }

    fn number_text(&self, node: Node, attr: &str, text: &str) -> R<f64> {
        let what = format!("<{} {attr}>", node.tag_name().name());
        let v: f64 = text.trim().parse().map_err(|_| {
            self.err_attr(node, attr, format!("{what} must be a number, found {}", quote(text)))
        })?;
        if !v.is_finite() {
            return Err(self.err_attr(
                node,
                attr,
                format!("{what} must be finite, found {}", num(v)),
            ));
        }
        // A `<limit>` is only compared with (URDFs write `1e16` for "none").
        let bounded = node.tag_name().name() != "limit";
        if let Some(why) = crate::loader::value_error(v, "", bounded) {
            return Err(self.err_attr(node, attr, format!("{what} = {why}")));
        }
        Ok(v)
    }

    fn number(&self, node: Node, attr: &str) -> R<Option<f64>> {
        node.attribute(attr).map(|text| self.number_text(node, attr, text)).transpose()
    }

    fn required_number(&self, node: Node<'a, 'a>, attr: &str) -> R<f64> {
        let text = self.required(node, attr)?;
        self.number_text(node, attr, text)
    }

    /// Three numbers separated by spaces; `default` when the attribute is absent.
    fn vector(&self, node: Node, attr: &str, default: [f64; 3]) -> R<[f64; 3]> {
        let Some(text) = node.attribute(attr) else { return Ok(default) };
        let what = format!("<{} {attr}>", node.tag_name().name());
        let mut out = [0.0; 3];
        let mut count = 0;
        for (i, word) in text.split_whitespace().enumerate() {
            count = i + 1;
            let v: f64 = word.parse().map_err(|_| {
                self.err_attr(
                    node,
                    attr,
                    format!("{what} must be 3 numbers, found {} in {}", quote(word), quote(text)),
                )
            })?;
            if !v.is_finite() {
                return Err(self.err_attr(
                    node,
                    attr,
                    format!("{what} must be finite, found {}", quote(word)),
                ));
            }
            // Angles are bounded tighter, by `origin`.
            if let Some(why) = crate::loader::value_error(v, "", attr != "rpy") {
                return Err(self.err_attr(node, attr, format!("{what} = {why}")));
            }
            if let Some(slot) = out.get_mut(i) {
                *slot = v;
            }
        }
        if count != 3 {
            return Err(self.err_attr(
                node,
                attr,
                format!("{what} must be 3 numbers, found {count} in {}", quote(text)),
            ));
        }
        Ok(out)
    }

    /// An `<origin xyz rpy>` child (identity when absent), right angles snapped.
    fn origin(&self, node: Node<'a, 'a>) -> R<Pose> {
        let Some(o) = self.only_child(node, "origin")? else { return Ok(Pose::IDENTITY) };
        let xyz = self.vector(o, "xyz", [0.0; 3])?;
        let rpy = self.vector(o, "rpy", [0.0; 3])?;
        if let Some(e) = rpy.iter().find_map(|angle| fixed_angle_error(*angle)) {
            return Err(self.err_attr(o, "rpy", format!("<origin rpy> angle {e}")));
        }
        Ok(Pose { xyz, rpy: rpy.map(snap_right_angle) })
    }

    /// xacro elements mean the file is a template, not a URDF yet.
    fn refuse_xacro(&self, root: Node) -> R<()> {
        let xacro = root.descendants().find(|n| {
            n.is_element() && n.tag_name().namespace().is_some_and(|ns| ns.contains("xacro"))
        });
        match xacro {
            Some(n) => Err(self.err(
                n,
                format!(
                    "<xacro:{}> is a xacro macro: expand the file with `xacro` first, then load \
                     the URDF it writes",
                    n.tag_name().name()
                ),
            )),
            None => Ok(()),
        }
    }

    fn link(&mut self, node: Node<'a, 'a>, name: &str) -> R<Link> {
        let Some(inertial) = self.only_child(node, "inertial")? else {
            return Ok(Link::default());
        };
        let pose = self.origin(inertial)?;
        let mass_node = self
            .only_child(inertial, "mass")?
            .ok_or_else(|| self.err(inertial, "<inertial> needs a <mass>".to_owned()))?;
        let mass = self.required_number(mass_node, "value")?;
        if mass < 0.0 {
            return Err(self.err_attr(
                mass_node,
                "value",
                format!("the mass of link {} must be >= 0 kg, found {}", quote(name), num(mass)),
            ));
        }
        // (urdfdom refuses an <inertial> without one too, rather than read
        // a zero inertia.)
        let inertia_node = self
            .only_child(inertial, "inertia")?
            .ok_or_else(|| self.err(inertial, "<inertial> needs an <inertia>".to_owned()))?;
        let i = Inertia {
            xx: self.required_number(inertia_node, "ixx")?,
            yy: self.required_number(inertia_node, "iyy")?,
            zz: self.required_number(inertia_node, "izz")?,
            xy: self.required_number(inertia_node, "ixy")?,
            xz: self.required_number(inertia_node, "ixz")?,
            yz: self.required_number(inertia_node, "iyz")?,
        };
        if let Err(problem) = inertia::check(&i) {
            let message =
                inertia_message(&format!("the inertia of link {}", quote(name)), &i, problem);
            if self.options.accept_nonphysical_inertia {
                self.warnings.push(message);
            } else {
                return Err(self.err(inertia_node, message));
            }
        }
        // The inertia is given in the inertial frame: turn it into the link frame.
        let rotation = pose.rotation();
        let inertia = if rotation == Matrix3::identity() {
            i
        } else {
            let m = rotation * i.matrix() * rotation.transpose();
            let s = Sym3::from_upper(&m);
            Inertia { xx: s.xx, yy: s.yy, zz: s.zz, xy: s.xy, xz: s.xz, yz: s.yz }
        };
        Ok(Link { mass, com: pose.xyz, inertia })
    }

    fn joint(&self, node: Node<'a, 'a>, link_index: &BTreeMap<&str, usize>) -> R<JointData<'a>> {
        let name = self.required(node, "name")?;
        let type_text = self.required(node, "type")?;
        let kind = match type_text {
            "revolute" => Kind::Revolute,
            "continuous" => Kind::Continuous,
            "prismatic" => Kind::Prismatic,
            "fixed" => Kind::Fixed,
            "floating" | "planar" => {
                return Err(self.err_attr(
                    node,
                    "type",
                    format!(
                        "joint {} is {type_text}: robodyn takes fixed-base chains only \
                         (revolute, continuous, prismatic and fixed joints)",
                        quote(name)
                    ),
                ))
            }
            other => {
                return Err(self.err_attr(
                    node,
                    "type",
                    format!(
                        "joint {} has the unknown type {}; expected revolute, continuous, \
                         prismatic or fixed",
                        quote(name),
                        quote(other)
                    ),
                ))
            }
        };
        let link_of = |tag: &str| -> R<usize> {
            let n = self.only_child(node, tag)?.ok_or_else(|| {
                self.err(node, format!("joint {} needs a <{tag} link=\"...\"/>", quote(name)))
            })?;
            let link = self.required(n, "link")?;
            link_index.get(link).copied().ok_or_else(|| {
                self.err_attr(
                    n,
                    "link",
                    format!("joint {}: there is no link named {}", quote(name), quote(link)),
                )
            })
        };
        let parent = link_of("parent")?;
        let child = link_of("child")?;
        if parent == child {
            let n = Self::child(node, "child").unwrap_or(node);
            return Err(self.err_attr(
                n,
                "link",
                format!("joint {} joins a link to itself", quote(name)),
            ));
        }
        let origin = self.origin(node)?;
        let axis = match (kind, self.only_child(node, "axis")?) {
            (Kind::Fixed, _) => [1.0, 0.0, 0.0],
            (_, None) => [1.0, 0.0, 0.0],
            (_, Some(a)) => {
                let raw = self.vector(a, "xyz", [1.0, 0.0, 0.0])?;
                let norm = Vector3::from(raw).norm();
                if norm == 0.0 {
                    return Err(self.err_attr(
                        a,
                        "xyz",
                        format!("joint {} has a zero axis", quote(name)),
                    ));
                }
                if (norm - 1.0).abs() > AXIS_TOLERANCE {
                    return Err(self.err_attr(
                        a,
                        "xyz",
                        format!(
                            "the axis of joint {} must be a unit vector (within {}), its length \
                             is {}",
                            quote(name),
                            num(AXIS_TOLERANCE),
                            num(norm)
                        ),
                    ));
                }
                let snapped = Vector3::from(raw.map(snap_unit_component));
                (snapped / snapped.norm()).into()
            }
        };
        let mut limits = JointLimits::default();
        if let (false, Some(l)) = (kind == Kind::Fixed, self.only_child(node, "limit")?) {
            let lower = self.number(l, "lower")?;
            let upper = self.number(l, "upper")?;
            if kind != Kind::Continuous && (lower.is_some() || upper.is_some()) {
                let (lo, hi) = (lower.unwrap_or(0.0), upper.unwrap_or(0.0));
                if lo > hi {
                    return Err(self.err(
                        l,
                        format!(
                            "joint {}: limit lower {} > upper {}",
                            quote(name),
                            num(lo),
                            num(hi)
                        ),
                    ));
                }
                limits.position = Some([lo, hi]);
            }
            for (attr, slot) in [("velocity", &mut limits.velocity), ("effort", &mut limits.effort)]
            {
                if let Some(v) = self.number(l, attr)? {
                    if v < 0.0 {
                        return Err(self.err_attr(
                            l,
                            attr,
                            format!(
                                "joint {}: limit {attr} must be >= 0, found {}",
                                quote(name),
                                num(v)
                            ),
                        ));
                    }
                    *slot = (v > 0.0).then_some(v);
                }
            }
        }
        let mut friction = Friction::default();
        if let (false, Some(d)) = (kind == Kind::Fixed, self.only_child(node, "dynamics")?) {
            for (attr, slot) in
                [("damping", &mut friction.viscous), ("friction", &mut friction.coulomb)]
            {
                if let Some(v) = self.number(d, attr)? {
                    if v < 0.0 {
                        return Err(self.err_attr(
                            d,
                            attr,
                            format!(
                                "joint {}: dynamics {attr} must be >= 0, found {}",
                                quote(name),
                                num(v)
                            ),
                        ));
                    }
                    *slot = v;
                }
            }
        }
        let mimic = Self::child(node, "mimic");
        Ok(JointData { name, kind, parent, child, origin, axis, limits, friction, mimic })
    }
}

/// `angle` snapped to the nearest multiple of π/2 when within [`RIGHT_ANGLE_SNAP`].
pub fn snap_right_angle(angle: f64) -> f64 {
    let quarter = core::f64::consts::FRAC_PI_2;
    let k = (angle / quarter).round();
    if (angle - k * quarter).abs() < RIGHT_ANGLE_SNAP && k.abs() <= 8.0 {
        match k as i64 {
            0 => 0.0,
            2 => core::f64::consts::PI,
            -2 => -core::f64::consts::PI,
            _ => k * quarter,
        }
    } else {
        angle
    }
}

/// An axis component within [`RIGHT_ANGLE_SNAP`] of 0 or ±1 snapped to it.
fn snap_unit_component(x: f64) -> f64 {
    for target in [0.0, 1.0, -1.0] {
        if (x - target).abs() < RIGHT_ANGLE_SNAP {
            return target;
        }
    }
    x
}

/// A transform as translation and roll-pitch-yaw (`R = Rz(yaw) Ry(pitch) Rx(roll)`).
pub(crate) fn pose_of(t: &Transform<f64>) -> Pose {
    let r = &t.rotation;
    let (r00, r01, r10, r11, r20, r21, r22) = (r.m11, r.m12, r.m21, r.m22, r.m31, r.m32, r.m33);
    let rpy = if r20 <= -1.0 + 4.0 * f64::EPSILON {
        // pitch = +pi/2: only roll - yaw is determined; yaw = 0.
        [libm::atan2(r01, r11), core::f64::consts::FRAC_PI_2, 0.0]
    } else if r20 >= 1.0 - 4.0 * f64::EPSILON {
        [libm::atan2(-r01, r11), -core::f64::consts::FRAC_PI_2, 0.0]
    } else {
        [
            libm::atan2(r21, r22),
            libm::atan2(-r20, libm::sqrt(r00 * r00 + r10 * r10)),
            libm::atan2(r10, r00),
        ]
    };
    Pose { xyz: t.translation.into(), rpy }
}

/// `name` as `[a-z][a-z0-9_]*`: lowercased, other characters `_`, and `r`
/// first when it does not start with a letter.
pub fn sanitized_name(name: &str) -> String {
    let mut out: String = name
        .chars()
        .map(|c| {
            let c = c.to_ascii_lowercase();
            if c.is_ascii_lowercase() || c.is_ascii_digit() {
                c
            } else {
                '_'
            }
        })
        .collect();
    if !out.starts_with(|c: char| c.is_ascii_lowercase()) {
        out.insert(0, 'r');
    }
    out
}
