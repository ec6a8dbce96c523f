//! From a robot, the dynamics that ran ([`Solver`]) and a motion to code
//! generic over the joint count: the one place where a run meets the
//! bundled robots' generated dynamics, or the generic solver for `N` = 1 to
//! [`MAX_JOINTS`]. `analyze` and `simulate` hand their loop in as a job.
//!
//! - [`with_dynamics`]: a [`DynamicsJob`] on the robot's dynamics and tool
//!   kinematics (generated for a bundled robot, else generic);
//! - [`with_path`]: a [`PathJob`] on the dynamics, the kinematics and the
//!   scenario's motion as a [`PathSampler`] (a Cartesian line through the
//!   closed-form inverse kinematics or Newton's method, or a joint-space
//!   line).

use super::run::{JointPath, RunError};
use super::scenario::LineStart;
use super::{bundled, start_configuration, Motion, Solver, MAX_JOINTS};
use robodyn::analysis::{JointPathSampler, LineSampler, NewtonLineSampler, PathError, PathSampler};
use robodyn::kinematics::{Kinematics, SphericalWristIk, ToolKinematics};
use robodyn::lanes::F64x4;
use robodyn::nalgebra::{SVector, Vector3};
use robodyn::simulation::SimulationError;
use robodyn::trajectory::{JointLine, ProfileSpec};
use robodyn::{Dynamics, NewtonEuler, Robot};

/// A run failure before or during the loop.
#[derive(Debug)]
pub enum Failure {
    /// a complete message
    Message(String),
    /// a message about the scenario's path
    AtPath(String),
    /// a sample of the path failed (out of reach, singular, non-finite)
    Path(PathError),
    /// writing the output failed
    Output(String),
    /// a simulation stopped
    Simulation(SimulationError),
}

impl From<RunError> for Failure {
    fn from(e: RunError) -> Self {
        match e {
            RunError::Path(p) => Failure::Path(p),
            RunError::Output(m) => Failure::Output(m),
        }
    }
}

impl From<PathError> for Failure {
    fn from(e: PathError) -> Self {
        Failure::Path(e)
    }
}

impl From<SimulationError> for Failure {
    fn from(e: SimulationError) -> Self {
        match e {
            SimulationError::Path(p) => Failure::Path(p),
            other => Failure::Simulation(other),
        }
    }
}

/// The generic solver for an `N`-joint robot.
pub fn generic<const N: usize>(robot: &Robot) -> Result<NewtonEuler<N>, Failure> {
    NewtonEuler::<N>::new(robot).map_err(|e| Failure::Message(e.to_string()))
}

/// The generic kinematics of an `N`-joint robot.
pub fn kinematics<const N: usize>(robot: &Robot) -> Result<Kinematics<N>, Failure> {
    Kinematics::<N>::from_robot(robot).map_err(|e| Failure::Message(e.to_string()))
}

/// The dynamics a job gets: on numbers, and on four lanes of them (the
/// analysis evaluates its samples in blocks, `robodyn::batch`). The
/// generated code and the generic solver implement both.
pub trait RunDynamics<const N: usize>: Dynamics<N> + Dynamics<N, F64x4> {}

impl<const N: usize, D: Dynamics<N> + Dynamics<N, F64x4>> RunDynamics<N> for D {}

/// Work on a robot's dynamics and tool kinematics, for any joint count.
pub trait DynamicsJob {
    type Output;
    fn run<const N: usize, D: RunDynamics<N>, K: ToolKinematics<N>>(
        self,
        dynamics: &D,
        kinematics: &K,
    ) -> Result<Self::Output, Failure>;
}

/// Work along a path: the dynamics, the tool kinematics and the path's samples.
pub trait PathJob {
    type Output;
    fn run<const N: usize, D: RunDynamics<N>, K: ToolKinematics<N>, P: PathSampler<N>>(
        self,
        dynamics: &D,
        kinematics: &K,
        path: &mut P,
    ) -> Result<Self::Output, Failure>;
}

/// Runs `job` on the generated dynamics of the bundled robot `solver`
/// names (which implement the tool kinematics too), or on the generic
/// solver and kinematics: the joint count becomes the const generic `N`
/// here (1 to [`MAX_JOINTS`]).
pub fn with_dynamics<J: DynamicsJob>(
    robot: &Robot,
    solver: &Solver,
    job: J,
) -> Result<J::Output, Failure> {
    let generated = match solver {
        Solver::Generated(b) => Some(b.name),
        Solver::Generic(_) => None,
    };
    macro_rules! generated {
        ($($name:literal => $ty:ident, $n:literal;)*) => {
            match generated {
                $(Some($name) if robot.dof() == $n => {
                    let robot = &bundled::$ty;
                    return job.run::<$n, _, _>(robot, robot)
                })*
                _ => {}
            }
        };
    }
    generated! {
        "planar2" => Planar2, 2;
        "seed_arm3" => SeedArm3, 3;
        "seed_arm" => SeedArm, 6;
        "puma560" => Puma560, 6;
        "ur5" => Ur5, 6;
        "panda_mdh" => PandaMdh, 7;
        "chain12" => Chain12, 12;
    }
    macro_rules! by_dof {
        ($($n:literal)*) => {
            match robot.dof() {
                $($n => job.run::<$n, _, _>(&generic::<$n>(robot)?, &kinematics::<$n>(robot)?),)*
                n => Err(Failure::Message(format!(
                    "the robot `{}` has {n} joints; runs take 1 to {MAX_JOINTS}",
                    robot.name
                ))),
            }
        };
    }
    by_dof!(1 2 3 4 5 6 7 8 9 10 11 12)
}

/// A joint path as a [`DynamicsJob`]: its [`JointLine`] for `N` joints,
/// sampled by [`JointPathSampler`] with the job's own kinematics.
struct JointPathJob<'a, J> {
    path: &'a JointPath,
    spec: ProfileSpec,
    job: J,
}

impl<J: PathJob> DynamicsJob for JointPathJob<'_, J> {
    type Output = J::Output;

    fn run<const N: usize, D: RunDynamics<N>, K: ToolKinematics<N>>(
        self,
        dynamics: &D,
        kinematics: &K,
    ) -> Result<J::Output, Failure> {
        let line =
            JointLine::new(&joint_vector(&self.path.from), &joint_vector(&self.path.to), self.spec)
                .map_err(|e| Failure::AtPath(e.to_string()))?;
        self.job.run(dynamics, kinematics, &mut JointPathSampler::new(&line, kinematics))
    }
}

/// A scenario's joint values (as many as the robot's joints, the reader
/// checked) as a vector of `N`.
fn joint_vector<const N: usize>(values: &[f64]) -> SVector<f64, N> {
    SVector::from_fn(|i, _| values.get(i).copied().unwrap_or(0.0))
}

/// `job` along a line's `sampler` on the 6-joint `robot`, with the chosen
/// dynamics and the generic kinematics `kin` of the mounted robot.
fn run_line<J: PathJob, P: PathSampler<6>>(
    robot: &Robot,
    solver: &Solver,
    kin: &Kinematics<6>,
    sampler: &mut P,
    job: J,
) -> Result<J::Output, Failure> {
    let generated = match solver {
        Solver::Generated(b) => Some(b.name),
        Solver::Generic(_) => None,
    };
    match generated {
        Some("seed_arm") => job.run(&bundled::SeedArm, kin, sampler),
        Some("puma560") => job.run(&bundled::Puma560, kin, sampler),
        _ => job.run(&generic::<6>(robot)?, kin, sampler),
    }
}

/// Runs `job` along `motion` with the chosen dynamics. A line runs on a
/// 6-joint arm, with the generic kinematics of the mounted robot: through
/// the closed-form inverse kinematics from the start configuration of
/// [`start_configuration`] (`elbow`), or by Newton's method from the
/// scenario's `start` joints ([`NewtonLineSampler`]); a joint path as
/// [`with_dynamics`] does.
pub fn with_path<J: PathJob>(
    robot: &Robot,
    solver: &Solver,
    motion: &Motion,
    spec: ProfileSpec,
    job: J,
) -> Result<J::Output, Failure> {
    match motion {
        Motion::Line { line, start: LineStart::Elbow(elbow) } => {
            let kin = kinematics::<6>(robot)?;
            let ik = SphericalWristIk::new(&kin).map_err(|e| {
                Failure::AtPath(format!(
                    "path.line on `{}` needs `start: [...]`, joints near the first pose, to follow \
                     the line by Newton's method: {e}",
                    robot.name
                ))
            })?;
            let start = start_configuration(&ik, line, *elbow, &Vector3::from(robot.gravity))?;
            run_line(robot, solver, &kin, &mut LineSampler::new(line, &ik, &start), job)
        }
        Motion::Line { line, start: LineStart::Joints(joints) } => {
            let kin = kinematics::<6>(robot)?;
            let start = joint_vector(joints);
            run_line(robot, solver, &kin, &mut NewtonLineSampler::new(line, &kin, &start), job)
        }
        Motion::Joint(path) => with_dynamics(robot, solver, JointPathJob { path, spec, job }),
    }
}
