//! [`Kinematics`]: a robot's body chain, base and tool, over `f64`, with the
//! forward kinematics, Jacobian and Jacobian derivative of
//! [`robodyn_core::kinematics`] (the same functions the code generator
//! traces into `tool_pose` and `tool_jacobian`).

use nalgebra::{Isometry3, Matrix3, SMatrix, SVector, Vector3, Vector6};
use robodyn_core::body::BodyModel;
use robodyn_core::kinematics::{self as chain, ToolKinematics};
use robodyn_core::Transform;

/// The default for [`Kinematics::with_singularity_tolerance`].
pub const DEFAULT_SINGULARITY_TOLERANCE: f64 = 1e-6;

/// The kinematics of an `N`-joint serial robot: its body chain, where frame 0
/// sits in the world (`base`) and where the tool point sits on the last body
/// (`tool`).
///
/// Joint values are those of the robot file (`theta = q + offset` for a
/// revolute joint, `d = q + offset` for a prismatic one), in rad or m.
/// Everything Cartesian is in the world frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Kinematics<const N: usize> {
    pub(crate) bodies: [BodyModel; N],
    pub(crate) base: Transform<f64>,
    pub(crate) tool: Transform<f64>,
    pub(crate) singularity_tolerance: f64,
}

/// The world frames of one configuration: every body's and the tool's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct WorldFrames<const N: usize> {
    /// body frame `i` in the world
    pub(crate) bodies: [Transform<f64>; N],
    /// the tool in the world
    pub(crate) tool: Transform<f64>,
}

impl<const N: usize> WorldFrames<N> {
    /// Every frame the world's: space for a solve to write frames into.
    pub(crate) const IDENTITY: Self = {
        let identity = Transform {
            rotation: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
            translation: Vector3::new(0.0, 0.0, 0.0),
        };
        WorldFrames { bodies: [identity; N], tool: identity }
    };
}

impl<const N: usize> Kinematics<N> {
    /// From a body chain (as [`robodyn_core::body::build_bodies`] fills it),
    /// the pose of frame 0 in the world and the tool transform relative to the
    /// last body frame (what `build_bodies` returns).
    pub fn new(bodies: [BodyModel; N], base: &Transform<f64>, tool: &Transform<f64>) -> Self {
        Kinematics {
            bodies,
            base: *base,
            tool: *tool,
            singularity_tolerance: DEFAULT_SINGULARITY_TOLERANCE,
        }
    }

    /// As [`Kinematics::new`], with the base and tool given as isometries.
    pub fn from_isometries(
        bodies: [BodyModel; N],
        base: &Isometry3<f64>,
        tool: &Isometry3<f64>,
    ) -> Self {
        Self::new(bodies, &Transform::from_isometry(base), &Transform::from_isometry(tool))
    }

    /// From a robot file (through [`robodyn_core::body::BodyChain::from_robot`]);
    /// an error if it does not have `N` joints.
    #[cfg(feature = "std")]
    pub fn from_robot(robot: &robodyn_core::Robot) -> Result<Self, robodyn_core::DofMismatch> {
        let chain = robodyn_core::body::BodyChain::from_robot(robot);
        let bodies: [BodyModel; N] = chain
            .bodies
            .as_slice()
            .try_into()
            .map_err(|_| robodyn_core::DofMismatch { expected: N, found: robot.joints.len() })?;
        Ok(Self::new(bodies, &chain.base, &chain.tool))
    }

    /// The tolerance below which the joint-rate solves report a singular
    /// Jacobian: the ratio of its smallest to its largest singular value.
    /// Default [`DEFAULT_SINGULARITY_TOLERANCE`].
    pub fn with_singularity_tolerance(mut self, tolerance: f64) -> Self {
        self.singularity_tolerance = tolerance;
        self
    }

    /// The bodies, base to tip.
    pub fn bodies(&self) -> &[BodyModel; N] {
        &self.bodies
    }

    /// Frame 0 in the world.
    pub fn base(&self) -> Isometry3<f64> {
        self.base.to_isometry()
    }

    /// The tool point relative to the last body frame.
    pub fn tool(&self) -> Isometry3<f64> {
        self.tool.to_isometry()
    }

    /// The pose of the tool in the world at `q`.
    pub fn forward(&self, q: &SVector<f64, N>) -> Isometry3<f64> {
        self.world_frames(q).tool.to_isometry()
    }

    /// The world pose of every body frame at `q`: entry `i` is the frame in
    /// which joint `i` (0-based) acts about z through its origin, after the
    /// joint's motion (see [`robodyn_core::body`]).
    pub fn frames(&self, q: &SVector<f64, N>) -> [Isometry3<f64>; N] {
        self.world_frames(q).bodies.map(|f| f.to_isometry())
    }

    /// The world frames of the bodies and of the tool at `q`.
    pub(crate) fn world_frames(&self, q: &SVector<f64, N>) -> WorldFrames<N> {
        let mut bodies = [Transform::identity(); N];
        chain::body_frames(&self.bodies, &self.base, q.as_slice(), &mut bodies);
        let tool = chain::tool_frame(&bodies, &self.base, &self.tool);
        WorldFrames { bodies, tool }
    }

    /// The geometric Jacobian at `q` (6 x N, linear rows first, world frame,
    /// at the tool point; see [`robodyn_core::kinematics`]).
    pub fn jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        self.world_frames(q).jacobian(&self.bodies)
    }

    /// `dJ/dt` at `q` moving with `qd` (analytic, not by differences).
    pub fn jacobian_dot(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        self.jacobian_and_dot(q, qd).1
    }

    /// `(J, dJ/dt)` in one pass.
    pub fn jacobian_and_dot(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
    ) -> (SMatrix<f64, 6, N>, SMatrix<f64, 6, N>) {
        let frames = self.world_frames(q);
        let mut columns = [Vector6::zeros(); N];
        chain::jacobian_dot(
            &self.bodies,
            &frames.bodies,
            &frames.tool.translation,
            qd.as_slice(),
            &mut columns,
        );
        (frames.jacobian(&self.bodies), SMatrix::from_columns(&columns))
    }

    /// The tool twist `J qd` (`[v; w]`, world frame).
    pub fn tool_velocity(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> Vector6<f64> {
        self.jacobian(q) * qd
    }

    /// The tool acceleration `J qdd + Jd qd` (`[a; wd]`, world frame; `a` is
    /// the second time derivative of the tool point's position).
    pub fn tool_acceleration(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> Vector6<f64> {
        let frames = self.world_frames(q);
        frames.jacobian(&self.bodies) * qdd + frames.bias_acceleration(&self.bodies, qd)
    }
}

impl<const N: usize> WorldFrames<N> {
    /// The geometric Jacobian at the tool point.
    pub(crate) fn jacobian(&self, bodies: &[BodyModel; N]) -> SMatrix<f64, 6, N> {
        let mut columns = [Vector6::zeros(); N];
        chain::jacobian(bodies, &self.bodies, &self.tool.translation, &mut columns);
        SMatrix::from_columns(&columns)
    }

    /// `Jd qd`, the tool's acceleration at `qdd = 0`.
    pub(crate) fn bias_acceleration(
        &self,
        bodies: &[BodyModel; N],
        qd: &SVector<f64, N>,
    ) -> Vector6<f64> {
        chain::bias_acceleration(bodies, &self.bodies, &self.tool.translation, qd.as_slice())
    }
}

impl<const N: usize> ToolKinematics<N> for Kinematics<N> {
    fn tool_pose(&self, q: &SVector<f64, N>) -> Isometry3<f64> {
        self.forward(q)
    }

    fn tool_jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        self.jacobian(q)
    }

    fn tool_bias_acceleration(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> Vector6<f64> {
        self.world_frames(q).bias_acceleration(&self.bodies, qd)
    }

    /// One forward kinematics for the three.
    fn tool_motion(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
    ) -> (Transform<f64>, SMatrix<f64, 6, N>, Vector6<f64>) {
        let frames = self.world_frames(q);
        (frames.tool, frames.jacobian(&self.bodies), frames.bias_acceleration(&self.bodies, qd))
    }
}
