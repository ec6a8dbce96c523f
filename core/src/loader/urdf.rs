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
//!   `inertial` (origin, mass, inertia; missing = massless); `limit` (lower,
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
//! no movable joint, zero axes and axes whose length is off 1 by more than
//! 1e-6, negative masses, negative damping, friction, velocity or effort,
//! `lower > upper`, inertias that are not physically possible (the YAML
//! loader's checks and messages; [`UrdfOptions::accept_nonphysical_inertia`]
//! turns them into warnings), numbers that are not finite, missing required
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

use super::inertia;
use super::message::{inertia_message, num, quote};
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
        let Some(o) = Self::child(node, "origin") else { return Ok(Pose::IDENTITY) };
        let xyz = self.vector(o, "xyz", [0.0; 3])?;
        let rpy = self.vector(o, "rpy", [0.0; 3])?.map(snap_right_angle);
        Ok(Pose { xyz, rpy })
    }

    fn robot(mut self) -> R<UrdfRobot> {
        let root = self.doc.root_element();
        if root.tag_name().name() != "robot" {
            return Err(self.err(
                root,
                format!("a URDF's root element is <robot>, found <{}>", root.tag_name().name()),
            ));
        }
        self.refuse_xacro(root)?;
        let robot_name = self.required(root, "name")?;
        let mut links: Vec<LinkData> = Vec::new();
        let mut link_index: BTreeMap<&str, usize> = BTreeMap::new();
        for node in root.children().filter(|c| c.is_element() && c.tag_name().name() == "link") {
            let name = self.required(node, "name")?;
            if link_index.insert(name, links.len()).is_some() {
                return Err(self.err_attr(
                    node,
                    "name",
                    format!("a second link named {}", quote(name)),
                ));
            }
            let link = self.link(node, name)?;
            links.push(LinkData { name, node, link });
        }
        if links.is_empty() {
            return Err(self.err(root, "the robot has no <link>".to_owned()));
        }
        let mut joints: Vec<JointData> = Vec::new();
        let mut joint_names: BTreeMap<&str, ()> = BTreeMap::new();
        let mut parent_joint: Vec<Option<usize>> = std::vec![None; links.len()];
        for node in root.children().filter(|c| c.is_element() && c.tag_name().name() == "joint") {
            let joint = self.joint(node, &link_index)?;
            if joint_names.insert(joint.name, ()).is_some() {
                return Err(self.err_attr(
                    node,
                    "name",
                    format!("a second joint named {}", quote(joint.name)),
                ));
            }
            let index = joints.len();
            match parent_joint.get_mut(joint.child) {
                Some(Some(first)) => {
                    let first = joints.get(*first).map_or("", |j| j.name);
                    let child = Self::child(node, "child").unwrap_or(node);
                    return Err(self.err_attr(
                        child,
                        "link",
                        format!(
                            "link {} is the child of joint {} and of joint {}: a link has one \
                             parent (a kinematic loop is not a tree)",
                            quote(links.get(joint.child).map_or("", |l| l.name)),
                            quote(first),
                            quote(joint.name)
                        ),
                    ));
                }
                Some(slot) => *slot = Some(index),
                None => {}
            }
            joints.push(joint);
        }
        let tree = Tree::new(&links, &joints, &parent_joint);
        let root_link = self.root_link(root, &links, &parent_joint)?;
        if let Some(unreached) = tree.unreached(root_link) {
            let link = links.get(unreached);
            return Err(self.err(
                link.map_or(root, |l| l.node),
                format!(
                    "link {} is not reached from the root link {}: its joints form a cycle",
                    quote(link.map_or("", |l| l.name)),
                    quote(links.get(root_link).map_or("", |l| l.name))
                ),
            ));
        }
        let tip = self.tip(root, &links, &link_index, &joints, &tree, root_link)?;
        // The path root -> tip, as joint indices from the root.
        let mut path_joints = Vec::new();
        let mut at = tip;
        while let Some(Some(j)) = parent_joint.get(at) {
            path_joints.push(*j);
            at = joints.get(*j).map_or(root_link, |j| j.parent);
        }
        path_joints.reverse();
        let mut on_chain = std::vec![false; joints.len()];
        for &j in &path_joints {
            if let (Some(slot), Some(joint)) = (on_chain.get_mut(j), joints.get(j)) {
                *slot = joint.kind != Kind::Fixed;
            }
        }
        if !on_chain.iter().any(|&c| c) {
            return Err(self.err(
                links.get(tip).map_or(root, |l| l.node),
                format!(
                    "no movable joint between the root link {} and the tip {}",
                    quote(links.get(root_link).map_or("", |l| l.name)),
                    quote(links.get(tip).map_or("", |l| l.name))
                ),
            ));
        }
        for &j in &path_joints {
            if let Some(joint) = joints.get(j) {
                if let (Some(mimic), true) = (joint.mimic, on_chain.get(j) == Some(&true)) {
                    return Err(self.err(
                        mimic,
                        format!(
                            "joint {} mimics another joint and is on the chain to the tip {}: \
                             mimic joints are supported only off the chain (where they are locked)",
                            quote(joint.name),
                            quote(links.get(tip).map_or("", |l| l.name))
                        ),
                    ));
                }
            }
        }
        // Each link's carrier (None: the base; Some(k): chain body k) and its
        // frame in the carrier's frame, joints off the chain at zero.
        let mut carrier: Vec<Option<usize>> = std::vec![None; links.len()];
        let mut in_carrier: Vec<Transform<f64>> = std::vec![Transform::identity(); links.len()];
        // Whether only fixed joints are between the carrier and the link.
        let mut rigid: Vec<bool> = std::vec![true; links.len()];
        let mut body_joints: Vec<usize> = Vec::new();
        for link in tree.preorder(root_link) {
            let Some(Some(j)) = parent_joint.get(link) else { continue };
            let Some(joint) = joints.get(*j) else { continue };
            let parent_carrier = carrier.get(joint.parent).copied().flatten();
            let parent_frame =
                in_carrier.get(joint.parent).copied().unwrap_or(Transform::identity());
            let parent_rigid = rigid.get(joint.parent).copied().unwrap_or(false);
            let (c, t, r) = if on_chain.get(*j) == Some(&true) {
                body_joints.push(*j);
                (Some(body_joints.len() - 1), Transform::identity(), true)
            } else {
                let t = parent_frame.then(&Transform::from_pose(&joint.origin));
                (parent_carrier, t, parent_rigid && joint.kind == Kind::Fixed)
            };
            if let Some(slot) = rigid.get_mut(link) {
                *slot = r;
            }
            if let Some(slot) = carrier.get_mut(link) {
                *slot = c;
            }
            if let Some(slot) = in_carrier.get_mut(link) {
                *slot = t;
            }
        }
        let mut bodies: Vec<Vec<(Link, Transform<f64>)>> = std::vec![Vec::new(); body_joints.len()];
        let mut base_mass = 0.0;
        for (index, link) in links.iter().enumerate() {
            match carrier.get(index).copied().flatten().and_then(|k| bodies.get_mut(k)) {
                Some(body) => body.push((
                    link.link,
                    in_carrier.get(index).copied().unwrap_or(Transform::identity()),
                )),
                None => base_mass += link.link.mass,
            }
        }
        let mut robot_joints = Vec::new();
        let mut names = Vec::new();
        for (k, &j) in body_joints.iter().enumerate() {
            let Some(joint) = joints.get(j) else { continue };
            // The joint's origin from the previous body's link frame.
            let parent_frame =
                in_carrier.get(joint.parent).copied().unwrap_or(Transform::identity());
            let origin = if is_identity(&parent_frame) {
                joint.origin
            } else {
                pose_of(&parent_frame.then(&Transform::from_pose(&joint.origin)))
            };
            let link = combine(bodies.get(k).map_or(&[][..], |b| b.as_slice()));
            robot_joints.push(Joint {
                joint_type: if joint.kind == Kind::Prismatic {
                    JointType::Prismatic
                } else {
                    JointType::Revolute
                },
                limits: joint.limits,
                friction: joint.friction,
                link,
                origin,
                axis: joint.axis,
                ..Joint::default()
            });
            names.push(joint.name.to_owned());
        }
        let tool_link = match &self.options.tool {
            None => tip,
            Some(name) => {
                let Some(&t) = link_index.get(name.as_str()) else {
                    return Err(self.err(
                        root,
                        format!("the tool link {} is not a link of this robot", quote(name)),
                    ));
                };
                if carrier.get(t) != carrier.get(tip) || rigid.get(t) != Some(&true) {
                    return Err(self.err(
                        links.get(t).map_or(root, |l| l.node),
                        format!(
                            "the tool link {} is not rigidly attached to the tip {} (a movable \
                             joint is between them)",
                            quote(name),
                            quote(links.get(tip).map_or("", |l| l.name))
                        ),
                    ));
                }
                t
            }
        };
        let tool = in_carrier.get(tool_link).copied().unwrap_or(Transform::identity());
        let tool = if is_identity(&tool) { Pose::IDENTITY } else { pose_of(&tool) };
        let mut chain: Vec<String> = path_joints
            .iter()
            .filter_map(|&j| joints.get(j))
            .filter_map(|j| links.get(j.child))
            .map(|l| l.name.to_owned())
            .collect();
        chain.insert(0, links.get(root_link).map_or("", |l| l.name).to_owned());
        let locked = joints
            .iter()
            .zip(&on_chain)
            .filter(|(j, &c)| j.kind != Kind::Fixed && !c)
            .map(|(j, _)| j.name.to_owned())
            .collect();
        let robot = Robot {
            name: sanitized_name(robot_name),
            description: None,
            convention: Convention::Placed,
            gravity: self.options.gravity.unwrap_or(URDF_GRAVITY),
            base: Pose::IDENTITY,
            joints: robot_joints,
            joint_names: names,
            tool,
            payload: Link::default(),
        };
        Ok(UrdfRobot {
            robot,
            chain,
            tool: links.get(tool_link).map_or("", |l| l.name).to_owned(),
            locked,
            base_mass,
            warnings: self.warnings,
        })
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
        let Some(inertial) = Self::child(node, "inertial") else { return Ok(Link::default()) };
        let pose = self.origin(inertial)?;
        let mass_node = Self::child(inertial, "mass")
            .ok_or_else(|| self.err(inertial, "<inertial> needs a <mass>".to_owned()))?;
        let mass = self.required_number(mass_node, "value")?;
        if mass < 0.0 {
            return Err(self.err_attr(
                mass_node,
                "value",
                format!("the mass of link {} must be >= 0 kg, found {}", quote(name), num(mass)),
            ));
        }
        let i = match Self::child(inertial, "inertia") {
            Some(n) => Inertia {
                xx: self.required_number(n, "ixx")?,
                yy: self.required_number(n, "iyy")?,
                zz: self.required_number(n, "izz")?,
                xy: self.required_number(n, "ixy")?,
                xz: self.required_number(n, "ixz")?,
                yz: self.required_number(n, "iyz")?,
            },
            None => Inertia::default(),
        };
        if let Err(problem) = inertia::check(&i) {
            let message =
                inertia_message(&format!("the inertia of link {}", quote(name)), &i, problem);
            if self.options.accept_nonphysical_inertia {
                self.warnings.push(message);
            } else {
                let at = Self::child(inertial, "inertia").unwrap_or(inertial);
                return Err(self.err(at, message));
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
            let n = Self::child(node, tag).ok_or_else(|| {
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
        let axis = match (kind, Self::child(node, "axis")) {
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
        if let (false, Some(l)) = (kind == Kind::Fixed, Self::child(node, "limit")) {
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
        if let (false, Some(d)) = (kind == Kind::Fixed, Self::child(node, "dynamics")) {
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

    fn root_link(
        &self,
        root: Node,
        links: &[LinkData],
        parent_joint: &[Option<usize>],
    ) -> R<usize> {
        let roots: Vec<usize> =
            parent_joint.iter().enumerate().filter(|(_, p)| p.is_none()).map(|(i, _)| i).collect();
        match roots.as_slice() {
            [one] => Ok(*one),
            [] => Err(self.err(
                root,
                "every link is some joint's child: there is no root link (the joints form a cycle)"
                    .to_owned(),
            )),
            [_, second, ..] => {
                let names: Vec<String> = roots
                    .iter()
                    .filter_map(|&i| links.get(i))
                    .take(10)
                    .map(|l| quote(l.name))
                    .collect();
                Err(self.err(
                    links.get(*second).map_or(root, |l| l.node),
                    format!(
                        "the robot has {} root links (links that are no joint's child): {}; a \
                         URDF is one tree",
                        roots.len(),
                        names.join(", ")
                    ),
                ))
            }
        }
    }

    /// The tip: the named link, or the one leaf of the movable joints' tree.
    fn tip(
        &self,
        root: Node,
        links: &[LinkData],
        link_index: &BTreeMap<&str, usize>,
        joints: &[JointData],
        tree: &Tree,
        root_link: usize,
    ) -> R<usize> {
        if let Some(name) = &self.options.tip {
            return link_index.get(name.as_str()).copied().ok_or_else(|| {
                self.err(root, format!("the tip link {} is not a link of this robot", quote(name)))
            });
        }
        // A link that a movable joint moves and below which no movable joint
        // is: whether a movable joint is below each link, children first.
        let mut movable_below = std::vec![false; links.len()];
        for link in tree.preorder(root_link).into_iter().rev() {
            let below = movable_below.get(link).copied().unwrap_or(false);
            let Some(Some(j)) = tree.parent_joint.get(link) else { continue };
            let Some(joint) = joints.get(*j) else { continue };
            if let Some(slot) = movable_below.get_mut(joint.parent) {
                *slot |= below || joint.kind != Kind::Fixed;
            }
        }
        let leaves: Vec<usize> = joints
            .iter()
            .filter(|j| {
                j.kind != Kind::Fixed && !movable_below.get(j.child).copied().unwrap_or(true)
            })
            .map(|j| j.child)
            .collect();
        match leaves.as_slice() {
            [one] => Ok(*one),
            [] => Err(self.err(
                root,
                format!(
                    "the robot has no movable joint (revolute, continuous or prismatic) below \
                     the root link {}",
                    quote(links.get(root_link).map_or("", |l| l.name))
                ),
            )),
            _ => {
                let names: Vec<String> =
                    leaves.iter().filter_map(|&i| links.get(i)).map(|l| quote(l.name)).collect();
                Err(self.err(
                    root,
                    format!(
                        "the movable joints branch into {} chains: name the tip link (`tip`, \
                         `--tip`), e.g. one of {}",
                        leaves.len(),
                        names.join(", ")
                    ),
                ))
            }
        }
    }
}

/// The links' tree: children of each link (through their joints).
struct Tree {
    children: Vec<Vec<usize>>,
    parent_joint: Vec<Option<usize>>,
}

impl Tree {
    fn new(links: &[LinkData], joints: &[JointData], parent_joint: &[Option<usize>]) -> Self {
        let mut children = std::vec![Vec::new(); links.len()];
        for j in joints {
            if let Some(c) = children.get_mut(j.parent) {
                c.push(j.child);
            }
        }
        Tree { children, parent_joint: parent_joint.to_vec() }
    }

    /// `from` and its descendants, parents before children (iterative: no
    /// recursion depth to exhaust). A link has at most one parent, so each
    /// is visited once.
    fn preorder(&self, from: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut stack = std::vec![from];
        while let Some(l) = stack.pop() {
            out.push(l);
            if let Some(c) = self.children.get(l) {
                stack.extend(c.iter().rev());
            }
        }
        out
    }

    /// A link the root does not reach, if any.
    fn unreached(&self, root: usize) -> Option<usize> {
        let mut reached = std::vec![false; self.children.len()];
        for l in self.preorder(root) {
            if let Some(r) = reached.get_mut(l) {
                *r = true;
            }
        }
        reached.iter().position(|&r| !r)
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

fn is_identity(t: &Transform<f64>) -> bool {
    t.rotation == Matrix3::identity() && t.translation == Vector3::zeros()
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

/// The links carried by one body (each at its frame in the body's link
/// frame) as one link: exact when it is a single link at the identity.
fn combine(parts: &[(Link, Transform<f64>)]) -> Link {
    if let [(link, t)] = parts {
        if is_identity(t) {
            return *link;
        }
    }
    let total = parts
        .iter()
        .map(|(link, t)| BodyInertia::of_link(link).transformed(t))
        .fold(BodyInertia::zero(), |a, b| a + b);
    if total.mass == 0.0 {
        let i = total.rotational;
        return Link {
            mass: 0.0,
            com: [0.0; 3],
            inertia: Inertia { xx: i.xx, yy: i.yy, zz: i.zz, xy: i.xy, xz: i.xz, yz: i.yz },
        };
    }
    let c = total.first_moment / total.mass;
    let m = total.mass;
    let i = total.rotational;
    // Back to the centre of mass: I_c = I_o - m (|c|^2 1 - c c^T).
    let cc = c.dot(&c);
    Link {
        mass: m,
        com: c.into(),
        inertia: Inertia {
            xx: i.xx - m * (cc - c.x * c.x),
            yy: i.yy - m * (cc - c.y * c.y),
            zz: i.zz - m * (cc - c.z * c.z),
            xy: i.xy + m * c.x * c.y,
            xz: i.xz + m * c.x * c.z,
            yz: i.yz + m * c.y * c.z,
        },
    }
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
