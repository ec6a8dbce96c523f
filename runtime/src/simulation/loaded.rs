//! A robot's dynamics with a [`Load`] at the tool, both ways round: the
//! torques a motion needs (as the path analysis computes them) and the
//! motion torques produce.
//!
//! The analysis' joint torques with a load are
//! `tau = tau_robot(q, qd, qdd) - J^T w(q, qd, qdd)` ([`crate::analysis::load`]),
//! and the wrench `w` of a payload is affine in the tool's acceleration
//! `J qdd + Jd qd`: with `r = R c` (tool point to the payload's centre of
//! mass, world axes), `I = R I_c R^T` and `[r]x` the cross-product matrix,
//! the payload's force and moment about the tool point are
//! `Lambda [a; wd]` plus terms in the velocity and gravity, with the
//! payload's spatial inertia at the tool point
//!
//! ```text
//!          [ m E        -m [r]x          ]
//! Lambda = [ m [r]x     I - m [r]x [r]x  ]
//! ```
//!
//! So the loaded robot is `tau = M_L(q) qdd + b_L(q, qd)` with
//!
//! ```text
//! M_L = M + J^T Lambda J         (positive definite when M is)
//! b_L = tau_L(q, qd, 0)          the loaded torques at qdd = 0
//! ```
//!
//! and its forward dynamics solve `M_L qdd = tau - b_L` (`L D L^T`,
//! [`robodyn_core::ldlt`]). The robot's own dynamics (`M`, inverse
//! dynamics) come from any [`Dynamics`], generated or generic, the tool's
//! kinematics from any [`ToolKinematics`]: a new load needs no new code.
//! With no load ([`Load::is_none`]) everything is the robot's own
//! functions, [`Dynamics::forward_dynamics`] included.

use crate::analysis::{load_torques, Load, ToolMotion, ToolState};
use crate::kinematics::ToolKinematics;
use crate::trajectory::skew;
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3, Vector6};
use robodyn_core::{ldlt, Dynamics};

/// The payload's spatial inertia at the tool point, world axes, for the
/// tool rotation `rotation` (the module documentation's `Lambda`).
pub fn payload_spatial_inertia(load: &Load, rotation: &Rotation3<f64>) -> SMatrix<f64, 6, 6> {
    let p = &load.payload;
    let r = rotation * Vector3::new(p.com[0], p.com[1], p.com[2]);
    let inertia: Matrix3<f64> =
        rotation.matrix() * p.inertia.matrix() * rotation.matrix().transpose();
    let cross = skew(&r) * p.mass;
    let mut lambda = SMatrix::<f64, 6, 6>::zeros();
    lambda.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * p.mass));
    lambda.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-cross));
    lambda.fixed_view_mut::<3, 3>(3, 0).copy_from(&cross);
    lambda.fixed_view_mut::<3, 3>(3, 3).copy_from(&(inertia - skew(&r) * cross));
    lambda
}

/// The torques a commanded acceleration needs and the acceleration they
/// produce, at one state ([`LoadedDynamics::drive`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Response<const N: usize> {
    /// `tau_L(q, qd, qdd_command)`, N·m (N)
    pub torque: SVector<f64, N>,
    /// `M_L^-1 (tau - b_L)`: the plant's acceleration under that torque
    pub acceleration: SVector<f64, N>,
}

/// A robot's dynamics and tool kinematics with a load at the tool (module
/// documentation). Allocation-free; never panics (a singular `M_L` gives
/// non-finite accelerations, which the simulation reports).
#[derive(Clone, Copy, Debug)]
pub struct LoadedDynamics<'a, D: ?Sized, K: ?Sized> {
    /// the robot's own dynamics (its file's payload included)
    pub dynamics: &'a D,
    /// its tool kinematics (for `J`, the tool's rotation and `Jd qd`)
    pub kinematics: &'a K,
    /// what it carries and what pushes on it
    pub load: Load,
    /// the gravity the payload feels, world axes, m/s² (the robot's)
    pub gravity_world: Vector3<f64>,
}

impl<'a, D: ?Sized, K: ?Sized> LoadedDynamics<'a, D, K> {
    /// `dynamics` and `kinematics` carrying `load` under `gravity_world`.
    pub fn new(
        dynamics: &'a D,
        kinematics: &'a K,
        load: Load,
        gravity_world: Vector3<f64>,
    ) -> Self {
        LoadedDynamics { dynamics, kinematics, load, gravity_world }
    }
}

/// The tool state for the acceleration `qdd`, from the kinematics of
/// `(q, qd)` (`tool_motion`): one forward kinematics serves every `qdd`.
struct ToolAt<const N: usize> {
    jacobian: SMatrix<f64, 6, N>,
    position: Vector3<f64>,
    rotation: Rotation3<f64>,
    twist: Vector6<f64>,
    bias: Vector6<f64>,
}

impl<const N: usize> ToolAt<N> {
    fn new<K: ToolKinematics<N> + ?Sized>(
        kinematics: &K,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
    ) -> Self {
        let (pose, jacobian, bias) = kinematics.tool_motion(q, qd);
        ToolAt {
            jacobian,
            position: pose.translation,
            rotation: Rotation3::from_matrix_unchecked(pose.rotation),
            twist: jacobian * qd,
            bias,
        }
    }

    fn state(&self, qdd: &SVector<f64, N>) -> ToolState<N> {
        ToolState {
            jacobian: self.jacobian,
            motion: ToolMotion {
                position: self.position,
                rotation: self.rotation,
                twist: self.twist,
                acceleration: self.jacobian * qdd + self.bias,
            },
        }
    }
}

impl<D: ?Sized, K: ?Sized> LoadedDynamics<'_, D, K> {
    /// `tau_L(q, qd, qdd)`: the robot's inverse dynamics plus the load's
    /// `-J^T w` ([`crate::analysis::joint_torques`]).
    pub fn inverse_dynamics<const N: usize>(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> SVector<f64, N>
    where
        D: Dynamics<N>,
        K: ToolKinematics<N>,
    {
        let robot = self.dynamics.inverse_dynamics(q, qd, qdd);
        if self.load.is_none() {
            return robot;
        }
        let tool = ToolAt::new(self.kinematics, q, qd);
        robot + load_torques(&tool.state(qdd), &self.load, &self.gravity_world)
    }

    /// `M_L(q) = M(q) + J^T Lambda J`.
    pub fn mass_matrix<const N: usize>(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N>
    where
        D: Dynamics<N>,
        K: ToolKinematics<N>,
    {
        let mass = self.dynamics.mass_matrix(q);
        if self.load.is_none() {
            return mass;
        }
        let tool = ToolAt::new(self.kinematics, q, &SVector::zeros());
        mass + self.load_mass_matrix(&tool)
    }

    fn load_mass_matrix<const N: usize>(&self, tool: &ToolAt<N>) -> SMatrix<f64, N, N>
    where
        D: Dynamics<N>,
        K: ToolKinematics<N>,
    {
        let lambda = payload_spatial_inertia(&self.load, &tool.rotation);
        tool.jacobian.tr_mul(&(lambda * tool.jacobian))
    }

    /// `qdd = M_L^-1 (tau - b_L)`: the acceleration `tau` produces.
    pub fn forward_dynamics<const N: usize>(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> SVector<f64, N>
    where
        D: Dynamics<N>,
        K: ToolKinematics<N>,
    {
        if self.load.is_none() {
            return self.dynamics.forward_dynamics(q, qd, tau);
        }
        let tool = ToolAt::new(self.kinematics, q, qd);
        self.loaded_forward(q, qd, tau, &tool)
    }

    fn loaded_forward<const N: usize>(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
        tool: &ToolAt<N>,
    ) -> SVector<f64, N>
    where
        D: Dynamics<N>,
        K: ToolKinematics<N>,
    {
        let zero = SVector::<f64, N>::zeros();
        let bias = self.dynamics.inverse_dynamics(q, qd, &zero)
            + load_torques(&tool.state(&zero), &self.load, &self.gravity_world);
        let mut mass = self.dynamics.mass_matrix(q) + self.load_mass_matrix(tool);
        let mut reciprocals = SVector::<f64, N>::zeros();
        let mut qdd = tau - bias;
        // Symmetric: the column-major storage reads as the row-major ldlt wants.
        ldlt::factor(mass.as_mut_slice(), N, reciprocals.as_mut_slice());
        ldlt::solve(mass.as_slice(), reciprocals.as_slice(), N, qdd.as_mut_slice());
        qdd
    }

    /// The torque `tau_L(q, qd, qdd_command)` and the acceleration it
    /// produces, sharing one forward kinematics between the two (what a
    /// controller and its plant need at every integration stage).
    pub fn drive<const N: usize>(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd_command: &SVector<f64, N>,
    ) -> Response<N>
    where
        D: Dynamics<N>,
        K: ToolKinematics<N>,
    {
        if self.load.is_none() {
            let torque = self.dynamics.inverse_dynamics(q, qd, qdd_command);
            let acceleration = self.dynamics.forward_dynamics(q, qd, &torque);
            return Response { torque, acceleration };
        }
        let tool = ToolAt::new(self.kinematics, q, qd);
        let torque = self.dynamics.inverse_dynamics(q, qd, qdd_command)
            + load_torques(&tool.state(qdd_command), &self.load, &self.gravity_world);
        let acceleration = self.loaded_forward(q, qd, &torque, &tool);
        Response { torque, acceleration }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::Kinematics;
    use robodyn_core::model::{Inertia, Link};
    use robodyn_core::{NewtonEuler, Robot};
    use robodyn_testkit::{assert_close, robot, Rng};

    fn load() -> Load {
        Load::payload(Link {
            mass: 3.5,
            com: [0.02, -0.01, 0.06],
            inertia: Inertia { xx: 0.01, yy: 0.012, zz: 0.008, xy: 0.001, xz: -0.0005, yz: 0.0007 },
        })
        .with_tool_force(Vector3::new(1.0, -2.0, 3.0))
        .with_tool_moment(Vector3::new(0.5, 0.2, -0.4))
    }

    /// `Lambda` against the payload's wrench at rest without gravity: the
    /// wrench of the acceleration `x` is `-Lambda x` exactly.
    #[test]
    fn spatial_inertia_is_the_wrench_of_an_acceleration() {
        let l = Load::payload(load().payload);
        let mut rng = Rng::new(5);
        for _ in 0..20 {
            let rotation = rng.rotation();
            let lambda = payload_spatial_inertia(&l, &rotation);
            assert_close(&lambda, &lambda.transpose(), 1e-14, "symmetric");
            let x = rng.vector::<6>(3.0);
            let mut tool = ToolMotion::at_rest(rng.vector::<3>(1.0), rotation);
            tool.acceleration = x;
            let wrench = l.wrench_on_robot(&tool, &Vector3::zeros());
            assert_close(&wrench, &-(lambda * x), 1e-12, "wrench = -Lambda x");
        }
    }

    /// `tau_L = M_L qdd + b_L` for any `qdd`, forward dynamics inverts the
    /// inverse dynamics, `drive` is the two in one; with no load, the
    /// robot's own functions.
    fn round_trips(robot: &Robot, with: Load, seed: u64) {
        let generic = NewtonEuler::<6>::new(robot).expect("6 joints");
        let kinematics = Kinematics::<6>::from_robot(robot).expect("6 joints");
        let model = LoadedDynamics::new(&generic, &kinematics, with, Vector3::from(robot.gravity));
        let mut rng = Rng::new(seed);
        for _ in 0..20 {
            let q = rng.vector::<6>(3.0);
            let qd = rng.vector::<6>(2.0);
            let qdd = rng.vector::<6>(4.0);
            let tau = model.inverse_dynamics(&q, &qd, &qdd);
            let affine =
                model.mass_matrix(&q) * qdd + model.inverse_dynamics(&q, &qd, &SVector::zeros());
            assert_close(&tau, &affine, 1e-12, "tau_L = M_L qdd + b_L");
            assert_close(&model.forward_dynamics(&q, &qd, &tau), &qdd, 1e-9, "FD(ID)");
            let r = model.drive(&q, &qd, &qdd);
            assert_close(&r.torque, &tau, 1e-13, "drive: torque");
            assert_close(&r.acceleration, &qdd, 1e-9, "drive: acceleration");
            if with.is_none() {
                assert_eq!(tau, generic.inverse_dynamics(&q, &qd, &qdd));
                assert_eq!(model.mass_matrix(&q), generic.mass_matrix(&q));
            }
        }
    }

    #[test]
    fn loaded_round_trips() {
        round_trips(&robot("puma560"), load(), 1);
        round_trips(&robot("seed_arm"), load(), 2);
        round_trips(&robot("puma560"), Load::NONE, 3);
    }

    /// A payload and the same body written into the robot file as its
    /// `payload` give the same mass matrix.
    #[test]
    fn payload_mass_matrix_is_the_merged_body() {
        let bare = robot("seed_arm");
        let l = Load::payload(load().payload);
        assert_eq!(bare.payload.mass, 0.0, "seed_arm carries no payload of its own");
        let mut merged = bare.clone();
        merged.payload = l.payload;
        let bare_ne = NewtonEuler::<6>::new(&bare).expect("6 joints");
        let merged_ne = NewtonEuler::<6>::new(&merged).expect("6 joints");
        let kinematics = Kinematics::<6>::from_robot(&bare).expect("6 joints");
        let model = LoadedDynamics::new(&bare_ne, &kinematics, l, Vector3::from(bare.gravity));
        let mut rng = Rng::new(9);
        for _ in 0..10 {
            let q = rng.vector::<6>(3.0);
            assert_close(&model.mass_matrix(&q), &merged_ne.mass_matrix(&q), 1e-12, "M_L");
        }
    }
}
