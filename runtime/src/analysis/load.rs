//! What the robot carries and what pushes on it: a rigid payload at the tool
//! and an external wrench, mapped to joint torques with the Jacobian
//! transpose.
//!
//! # Convention
//!
//! `w = [f; n]` is a wrench *acting on the robot* at the tool point: force
//! first, then moment about the tool point, world axes. By virtual work
//! (`tau · dq = w · dx` with `dx = J dq`, the moment doing work on the tool's
//! rotation) the robot needs `J^T w` less from its joints, so the torques the
//! joints must supply are
//!
//! ```text
//! tau = tau_robot(q, qd, qdd) - J(q)^T w
//! ```
//!
//! with `J` the geometric Jacobian of [`ToolKinematics::tool_jacobian`] (rows
//! `vx vy vz wx wy wz`, world axes, at the tool point). This is the reference
//! data's `tau_wrench = tau - J_tool^T w` (there with `w` in tool axes, which
//! [`Load`] also uses for its inputs).
//!
//! `w` is the sum of two parts:
//!
//! - the **payload** (mass `m`, centre of mass `c` and inertia `I_c` about it,
//!   tool axes). With `R` the tool's rotation in the world, `r = R c` (tool
//!   point to the payload's centre of mass), `(a, wd)` the tool point's
//!   linear and the tool's angular acceleration and `w` its angular velocity:
//!
//!   ```text
//!   a_c = a + wd x r + w x (w x r)                 centre-of-mass acceleration
//!   F   = m (a_c - g)                              force to accelerate and hold it
//!   N   = I wd + w x (I w),  I = R I_c R^T         moment about its centre of mass
//!   w_payload = -[F; N + r x F]                    what it exerts on the robot
//!   ```
//!
//!   which is exactly the payload merged into the last link as one more rigid
//!   body (the tests check it against [`robodyn_core::body::build_bodies`]
//!   with a payload);
//! - the **external wrench** [`Load::tool_force`], [`Load::tool_moment`]:
//!   what the load exerts *on the robot* at the tool point, tool axes,
//!   `w_ext = [R f; R n]`.
//!
//! So a moment `n_z` about the tool's z axis on an arm whose last joint axis
//! is the tool's z axis needs `tau_N = -n_z` from the last joint (the joint
//! holds against it), and a payload hanging from the tool pulls on the
//! joints exactly like a heavier last link.
//!
//! The robot's own dynamics need no change for a new load: only the tool's
//! motion enters, so one [`ToolState`] per sample serves any number of loads
//! ([`load_torques`]).

use crate::kinematics::ToolKinematics;
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3, Vector6};
use robodyn_core::lanes::F64x4;
use robodyn_core::model::{Inertia, Link};
use robodyn_core::{Dynamics, Scalar};

/// A load at the tool: a rigidly attached payload and an external wrench.
/// See the [module documentation](self) for the sign convention.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Load {
    /// mass, centre of mass (tool frame, m) and inertia about the centre of
    /// mass (tool-frame axes, kg·m²), rigidly attached at the tool
    pub payload: Link,
    /// force the load exerts on the robot at the tool point, tool-frame axes, N
    pub tool_force: Vector3<f64>,
    /// moment the load exerts on the robot about the tool point, tool-frame
    /// axes, N·m
    pub tool_moment: Vector3<f64>,
}

impl Default for Load {
    fn default() -> Self {
        Load::NONE
    }
}

impl Load {
    /// No payload, no wrench: the robot alone.
    pub const NONE: Load = Load {
        payload: Link {
            mass: 0.0,
            com: [0.0; 3],
            inertia: Inertia { xx: 0.0, yy: 0.0, zz: 0.0, xy: 0.0, xz: 0.0, yz: 0.0 },
        },
        tool_force: Vector3::new(0.0, 0.0, 0.0),
        tool_moment: Vector3::new(0.0, 0.0, 0.0),
    };

    /// A rigid payload and no external wrench.
    pub const fn payload(payload: Link) -> Self {
        Load {
            payload,
            tool_force: Vector3::new(0.0, 0.0, 0.0),
            tool_moment: Vector3::new(0.0, 0.0, 0.0),
        }
    }

    /// A point mass (kg) at the tool point.
    pub const fn point_mass(mass: f64) -> Self {
        let mut load = Load::NONE;
        load.payload.mass = mass;
        load
    }

    /// The same load with the external force (on the robot, tool axes, N).
    pub const fn with_tool_force(mut self, force: Vector3<f64>) -> Self {
        self.tool_force = force;
        self
    }

    /// The same load with the external moment (on the robot about the tool
    /// point, tool axes, N·m).
    pub const fn with_tool_moment(mut self, moment: Vector3<f64>) -> Self {
        self.tool_moment = moment;
        self
    }

    /// Whether this is [`Load::NONE`] (no mass, no inertia, no wrench): it
    /// adds nothing to the joint torques.
    pub fn is_none(&self) -> bool {
        *self == Load::NONE
    }

    /// Whether every number of the load is finite.
    pub fn is_finite(&self) -> bool {
        let p = &self.payload;
        let i = &p.inertia;
        [p.mass, i.xx, i.yy, i.zz, i.xy, i.xz, i.yz]
            .iter()
            .chain(p.com.iter())
            .chain(self.tool_force.iter())
            .chain(self.tool_moment.iter())
            .all(|x| x.is_finite())
    }

    /// The wrench `[f; n]` the load exerts on the robot at the tool point
    /// (world axes, moment about the tool point) when the tool moves as
    /// `tool` under `gravity_world` (m/s², e.g. `[0, 0, -9.81]`): the
    /// payload's `-[F; N + r x F]` plus the external wrench rotated to the
    /// world (module documentation).
    pub fn wrench_on_robot(&self, tool: &ToolMotion, gravity_world: &Vector3<f64>) -> Vector6<f64> {
        self.wrench_of(tool.rotation.matrix(), &tool.twist, &tool.acceleration, gravity_world)
    }

    /// [`Load::wrench_on_robot`] of a tool with rotation `rotation`, twist
    /// and acceleration as in [`ToolMotion`], on one `f64` or one sample a
    /// lane: written once, so each lane's wrench is the `f64` one bit for
    /// bit.
    #[inline(always)]
    fn wrench_of<S: Scalar>(
        &self,
        rotation: &Matrix3<S>,
        twist: &Vector6<S>,
        acceleration: &Vector6<S>,
        gravity_world: &Vector3<f64>,
    ) -> Vector6<S> {
        let k = S::constant;
        let mut force = rotation * self.tool_force.map(k);
        let mut moment = rotation * self.tool_moment.map(k);
        let p = &self.payload;
        let has_inertia = {
            let i = &p.inertia;
            [i.xx, i.yy, i.zz, i.xy, i.xz, i.yz].iter().any(|x| *x != 0.0)
        };
        if p.mass != 0.0 || has_inertia {
            let omega = twist.fixed_rows::<3>(3).into_owned();
            let omega_dot = acceleration.fixed_rows::<3>(3).into_owned();
            let r = rotation * Vector3::new(k(p.com[0]), k(p.com[1]), k(p.com[2]));
            let a_c = acceleration.fixed_rows::<3>(0).into_owned()
                + omega_dot.cross(&r)
                + omega.cross(&omega.cross(&r));
            let f = (a_c - gravity_world.map(k)) * k(p.mass);
            force -= f;
            if has_inertia {
                // In tool axes: I_c (R^T wd) + (R^T w) x (I_c R^T w), then back to the world.
                let inertia = p.inertia.matrix().map(k);
                let w_t = rotation.tr_mul(&omega);
                let wd_t = rotation.tr_mul(&omega_dot);
                let n_c = rotation * (inertia * wd_t + w_t.cross(&(inertia * w_t)));
                moment -= n_c + r.cross(&f);
            } else {
                // A point mass: `N = 0`.
                moment -= r.cross(&f);
            }
        }
        Vector6::new(force.x, force.y, force.z, moment.x, moment.y, moment.z)
    }
}

/// How the tool moves at one instant, world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolMotion {
    /// the tool point in the world, m
    pub position: Vector3<f64>,
    /// the tool frame's rotation in the world (its columns are the tool's
    /// x, y, z axes in world coordinates)
    pub rotation: Rotation3<f64>,
    /// `[v; w]`: the tool point's velocity and the tool's angular velocity (`J qd`)
    pub twist: Vector6<f64>,
    /// `[a; wd]`: the tool point's acceleration (second derivative of its
    /// position) and the tool's angular acceleration (`J qdd + Jd qd`)
    pub acceleration: Vector6<f64>,
}

impl ToolMotion {
    /// At rest at `position` with rotation `rotation`.
    pub fn at_rest(position: Vector3<f64>, rotation: Rotation3<f64>) -> Self {
        ToolMotion { position, rotation, twist: Vector6::zeros(), acceleration: Vector6::zeros() }
    }

    /// Tool point velocity, m/s.
    pub fn linear_velocity(&self) -> Vector3<f64> {
        self.twist.fixed_rows::<3>(0).into_owned()
    }

    /// Tool angular velocity, rad/s.
    pub fn angular_velocity(&self) -> Vector3<f64> {
        self.twist.fixed_rows::<3>(3).into_owned()
    }

    /// Tool point acceleration, m/s².
    pub fn linear_acceleration(&self) -> Vector3<f64> {
        self.acceleration.fixed_rows::<3>(0).into_owned()
    }

    /// Tool angular acceleration, rad/s².
    pub fn angular_acceleration(&self) -> Vector3<f64> {
        self.acceleration.fixed_rows::<3>(3).into_owned()
    }
}

/// The kinematics of one sample that the load torques need: the Jacobian at
/// `q` and the tool's motion. Compute it once per sample
/// ([`ToolState::new`], or take it from [`super::sample_cartesian_with_tool`])
/// and reuse it for every load.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolState<const N: usize> {
    /// the geometric Jacobian at `q` (rows `vx vy vz wx wy wz`, world axes, tool point)
    pub jacobian: SMatrix<f64, 6, N>,
    /// the tool's pose rotation, twist and acceleration
    pub motion: ToolMotion,
}

impl<const N: usize> ToolState<N> {
    /// From the tool kinematics at `(q, qd, qdd)` (generated, or the
    /// generic [`crate::kinematics::Kinematics`], which does it in one
    /// forward pass): `J`, the
    /// tool's pose, twist `J qd` and acceleration `J qdd + Jd qd`.
    pub fn new<K: ToolKinematics<N> + ?Sized>(
        kinematics: &K,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> Self {
        let (pose, jacobian, bias) = kinematics.tool_motion(q, qd);
        ToolState {
            jacobian,
            motion: ToolMotion {
                position: pose.translation,
                rotation: Rotation3::from_matrix_unchecked(pose.rotation),
                twist: jacobian * qd,
                acceleration: jacobian * qdd + bias,
            },
        }
    }
}

/// `-J^T w`: the joint torques a load adds to the robot's own (module
/// documentation), for the tool state of one sample.
pub fn load_torques<const N: usize>(
    tool: &ToolState<N>,
    load: &Load,
    gravity_world: &Vector3<f64>,
) -> SVector<f64, N> {
    -(tool.jacobian.tr_mul(&load.wrench_on_robot(&tool.motion, gravity_world)))
}

/// The tool states of up to four samples in [`F64x4`] lanes, one sample a
/// lane, as a sampler that solves in lanes has them
/// ([`super::PathSampler::tool_lanes`], a view into the sampler): what the
/// loads need, so that their torques are computed four samples at a time
/// ([`load_torques_in_lanes`]).
#[derive(Clone, Copy, Debug)]
pub struct ToolLanes<'a, const N: usize> {
    /// [`ToolState::jacobian`] of each lane's sample
    pub jacobian: &'a SMatrix<F64x4, 6, N>,
    /// the tool's rotation in the world ([`ToolMotion::rotation`])
    pub rotation: &'a Matrix3<F64x4>,
    /// [`ToolMotion::twist`]
    pub twist: &'a Vector6<F64x4>,
    /// [`ToolMotion::acceleration`]
    pub acceleration: &'a Vector6<F64x4>,
    /// how many lanes, from the first, hold a sample
    pub samples: usize,
}

/// [`load_torques`] of the samples in `tool`'s lanes, one sample's torques
/// a lane, each bit for bit what `load_torques` gives for that sample's
/// [`ToolState`] (the same operations, in lanes).
pub fn load_torques_in_lanes<const N: usize>(
    tool: &ToolLanes<'_, N>,
    load: &Load,
    gravity_world: &Vector3<f64>,
) -> SVector<F64x4, N> {
    let wrench = load.wrench_of(tool.rotation, tool.twist, tool.acceleration, gravity_world);
    -(tool.jacobian.tr_mul(&wrench))
}

/// The joint torques for the robot carrying `load`:
/// `dynamics.inverse_dynamics(q, qd, qdd) - J^T w` (module documentation),
/// with the tool's motion from the kinematics (`J qdd + Jd qd`), so a new
/// load needs no new dynamics code.
///
/// `gravity_world` is the gravity the payload feels, in world axes; it should
/// be the gravity `dynamics` was built with (rotated to the world). Finite
/// inputs give finite torques.
pub fn joint_torques<const N: usize, D: Dynamics<N>, K: ToolKinematics<N>>(
    dynamics: &D,
    kinematics: &K,
    load: &Load,
    gravity_world: &Vector3<f64>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    qdd: &SVector<f64, N>,
) -> SVector<f64, N> {
    let tool = ToolState::new(kinematics, q, qd, qdd);
    joint_torques_at(dynamics, &tool, load, gravity_world, q, qd, qdd)
}

/// As [`joint_torques`], with the sample's kinematics already computed
/// (`tool` must belong to `q, qd, qdd`).
pub fn joint_torques_at<const N: usize, D: Dynamics<N>>(
    dynamics: &D,
    tool: &ToolState<N>,
    load: &Load,
    gravity_world: &Vector3<f64>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    qdd: &SVector<f64, N>,
) -> SVector<f64, N> {
    dynamics.inverse_dynamics(q, qd, qdd) + load_torques(tool, load, gravity_world)
}
