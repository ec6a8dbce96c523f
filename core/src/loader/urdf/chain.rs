//! From the file's tree of links and joints to robodyn's one serial chain:
//! the root link, the tip, fixed and locked joints merged into the bodies
//! that carry them, the tool (the rules are in the module comment of
//! [`super`]).

use super::*;
use crate::model::MAX_JOINTS;

impl<'a> Reader<'a, '_> {
    /// The whole robot: every link and joint read, the tree checked and
    /// reduced to the chain from the root link to the tip.
    pub(super) fn robot(mut self) -> R<UrdfRobot> {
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
        let movable = on_chain.iter().filter(|&&c| c).count();
        if movable > MAX_JOINTS {
            return Err(self.err(
                links.get(tip).map_or(root, |l| l.node),
                format!(
                    "the chain from the root link {} to the tip {} has {movable} movable joints, \
                     more than the {MAX_JOINTS} robodyn takes",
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

fn is_identity(t: &Transform<f64>) -> bool {
    t.rotation == Matrix3::identity() && t.translation == Vector3::zeros()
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
