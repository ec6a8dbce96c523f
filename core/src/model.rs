//! The robot as its file describes it (`docs/robot-description.md`).
//!
//! Plain data: the loader produces it, firmware can write it by hand. All
//! quantities are SI (m, rad, kg, kg·m², N·m·s/rad, N·m); frames are those of
//! the file's D-H convention: `com` and `inertia` are expressed in the link
//! frame of their joint, `tool` and `payload` in the last link frame and the
//! tool frame, `base` places frame 0 in the world and `gravity` is a
//! world-frame vector.

#[cfg(feature = "alloc")]
use alloc::{string::String, vec::Vec};

/// Which Denavit–Hartenberg convention the joint table uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Convention {
    /// `T(i-1 -> i) = Rz(theta) Tz(d) Tx(a) Rx(alpha)` (the seed paper, Corke's `DHRobot`).
    #[default]
    Standard,
    /// Craig's `T(i-1 -> i) = Rx(alpha) Tx(a) Rz(theta) Tz(d)`.
    Modified,
    /// No D-H table: each joint is placed by a rigid transform
    /// ([`Joint::origin`], from the previous link frame, as URDF's `origin`)
    /// and moves about or along its [`Joint::axis`]; its link frame is the
    /// joint frame after the motion.
    Placed,
}

/// The largest joint value (rad or m) a path, a start configuration or a
/// joint offset may give, and the largest fixed angle of a robot's
/// geometry (`alpha`, a prismatic joint's `theta`, `rpy`): `1e6` rad is
/// 159,155 turns, where `f64` still resolves `1.2e-10` rad; beyond it the
/// resolution fades (at `1e20` rad consecutive values are 16,384 rad apart
/// and the sine is noise), and no joint goes that far: give an angle less
/// its whole turns.
pub const MAX_JOINT_VALUE: f64 = 1e6;

/// The largest magnitude, in SI units (kg, m, kg·m², m/s², N·m·s/rad, s,
/// N, ...), of a number in a robot file or a scenario, except angles (within
/// [`MAX_JOINT_VALUE`]) and a URDF's `<limit>`, which is only compared with.
///
/// No machine's part comes near it (the heaviest cranes lift `2e7` kg), and
/// it keeps what the dynamics multiply out of a robot's values inside the
/// range of `f32` (`3.4e38`), which generated code runs on too: the
/// inertia of a `1e9` kg link `1e9` m from the axis is `1e27` kg·m², and
/// of 1,000 such links in a chain `1e36`. Without it a mass of `1e39` kg loads, and every
/// `f32` result of the generated code is infinite or NaN.
pub const MAX_MAGNITUDE: f64 = 1e9;

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum JointType {
    /// `theta = q + offset`.
    #[default]
    Revolute,
    /// `d = q + offset`, `theta` fixed.
    Prismatic,
}

/// A rigid transform given as translation and roll-pitch-yaw
/// (`R = Rz(yaw) Ry(pitch) Rx(roll)`, rotations about the fixed axes).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Pose {
    /// translation, m
    pub xyz: [f64; 3],
    /// roll, pitch, yaw, rad
    pub rpy: [f64; 3],
}

impl Pose {
    /// The identity transform.
    pub const IDENTITY: Pose = Pose { xyz: [0.0; 3], rpy: [0.0; 3] };

    /// The rotation matrix `Rz(yaw) Ry(pitch) Rx(roll)`, row-major, with
    /// entries within a few ulps of 0 or ±1 snapped (so `rpy: [pi, 0, 0]` is
    /// exactly `diag(1, -1, -1)`).
    pub fn rotation(&self) -> nalgebra::Matrix3<f64> {
        let (sr, cr) = crate::scalar::exact_sin_cos(self.rpy[0]);
        let (sp, cp) = crate::scalar::exact_sin_cos(self.rpy[1]);
        let (sy, cy) = crate::scalar::exact_sin_cos(self.rpy[2]);
        nalgebra::Matrix3::new(
            cy * cp,
            cy * sp * sr - sy * cr,
            cy * sp * cr + sy * sr,
            sy * cp,
            sy * sp * sr + cy * cr,
            sy * sp * cr - cy * sr,
            -sp,
            cp * sr,
            cp * cr,
        )
        .map(crate::scalar::snap_unit)
    }
}

/// Inertia matrix entries about the centre of mass (as URDF's `ixx..izz`:
/// `xy` is `I[0][1] = -∫x·y dm`), kg·m².
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Inertia {
    /// `I[0][0]`
    pub xx: f64,
    /// `I[1][1]`
    pub yy: f64,
    /// `I[2][2]`
    pub zz: f64,
    /// `I[0][1]`
    pub xy: f64,
    /// `I[0][2]`
    pub xz: f64,
    /// `I[1][2]`
    pub yz: f64,
}

impl Inertia {
    /// The full symmetric matrix.
    pub fn matrix(&self) -> nalgebra::Matrix3<f64> {
        nalgebra::Matrix3::new(
            self.xx, self.xy, self.xz, //
            self.xy, self.yy, self.yz, //
            self.xz, self.yz, self.zz,
        )
    }

    /// The upper triangle of `m` taken as a symmetric inertia matrix
    /// (its lower triangle is not read).
    pub fn from_upper(m: &nalgebra::Matrix3<f64>) -> Self {
        let [xx, yy, zz, xy, xz, yz] = crate::inertia::Sym3::from_upper(m).entries();
        Inertia { xx, yy, zz, xy, xz, yz }
    }
}

/// Inertial parameters of a rigid body.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Link {
    /// kg
    pub mass: f64,
    /// centre of mass, m, in the body's frame
    pub com: [f64; 3],
    /// about the centre of mass, the body frame's axes
    pub inertia: Inertia,
}

/// A payload rigidly attached at the tool; its `com` and `inertia` are in the
/// tool frame.
pub type Payload = Link;

/// Joint friction, link side: `tau_f = viscous * qd + coulomb * sign(qd)`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Friction {
    /// N·m·s/rad (N·s/m for a prismatic joint)
    pub viscous: f64,
    /// N·m (N)
    pub coulomb: f64,
}

/// A motor behind a gearbox: adds `gear_ratio² * inertia` to `M[i][i]`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Motor {
    /// rotor inertia, kg·m²
    pub inertia: f64,
    /// motor turns per joint turn (the sign does not matter to the dynamics)
    pub gear_ratio: f64,
}

impl Motor {
    /// `gear_ratio² * inertia`, the rotor inertia seen at the joint.
    pub fn reflected_inertia(&self) -> f64 {
        self.gear_ratio * self.gear_ratio * self.inertia
    }
}

/// Optional joint limits; `None` where the file gives none.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct JointLimits {
    /// `[lower, upper]`, rad or m
    pub position: Option<[f64; 2]>,
    /// `|qd|` bound
    pub velocity: Option<f64>,
    /// `|qdd|` bound
    pub acceleration: Option<f64>,
    /// `|tau|` bound
    pub effort: Option<f64>,
}

/// One joint (a row of the D-H table, or a placed joint) with everything
/// attached to it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint {
    /// revolute or prismatic
    pub joint_type: JointType,
    /// link length, m
    pub a: f64,
    /// link twist, rad
    pub alpha: f64,
    /// link offset, m (for a prismatic joint: `d = q + offset`, and this is unused)
    pub d: f64,
    /// fixed joint angle of a prismatic joint, rad (unused for a revolute joint)
    pub theta: f64,
    /// `theta = q + offset` (revolute) or `d = q + offset` (prismatic)
    pub offset: f64,
    /// optional bounds
    pub limits: JointLimits,
    /// link-side friction
    pub friction: Friction,
    /// optional motor and gearbox
    pub motor: Option<Motor>,
    /// the link this joint moves, in its link frame
    pub link: Link,
    /// [`Convention::Placed`]: the joint frame in the previous link frame
    /// (the base frame for the first joint); unused by D-H tables
    pub origin: Pose,
    /// [`Convention::Placed`]: the unit axis the joint turns about or slides
    /// along, in the joint frame; unused by D-H tables
    pub axis: [f64; 3],
}

impl Default for Joint {
    /// A massless revolute joint with every length and angle zero, its axis
    /// z.
    fn default() -> Self {
        Joint {
            joint_type: JointType::Revolute,
            a: 0.0,
            alpha: 0.0,
            d: 0.0,
            theta: 0.0,
            offset: 0.0,
            limits: JointLimits::default(),
            friction: Friction::default(),
            motor: None,
            link: Link::default(),
            origin: Pose::IDENTITY,
            axis: [0.0, 0.0, 1.0],
        }
    }
}

/// A whole robot file.
#[cfg(feature = "alloc")]
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// `[a-z][a-z0-9_]*`
    pub name: String,
    /// free text
    pub description: Option<String>,
    /// D-H convention of `joints`
    pub convention: Convention,
    /// world-frame gravity, m/s²
    pub gravity: [f64; 3],
    /// pose of frame 0 in the world
    pub base: Pose,
    /// base to tip
    pub joints: Vec<Joint>,
    /// `joint_names[i]` names `joints[i]`
    pub joint_names: Vec<String>,
    /// last link frame -> tool point
    pub tool: Pose,
    /// rigidly attached at the tool, in tool-frame axes
    pub payload: Payload,
}

/// Standard gravity, the file format's default: `[0, 0, -9.80665]` m/s².
pub const STANDARD_GRAVITY: [f64; 3] = [0.0, 0.0, -9.80665];

/// The most joints a robot may have (a YAML file's `joints`, a URDF's
/// movable joints on the chain). The mass matrix's factorisation, which
/// `robodyn check` runs on every robot, costs N³: under a second at 1,000
/// joints, minutes at 10,000.
pub const MAX_JOINTS: usize = 1000;

#[cfg(feature = "alloc")]
impl Robot {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Sum of the link masses plus the payload, kg.
    pub fn total_mass(&self) -> f64 {
        self.joints.iter().map(|j| j.link.mass).sum::<f64>() + self.payload.mass
    }
}
