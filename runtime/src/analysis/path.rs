//! Joint states along a path: inverse kinematics and joint rates for a
//! Cartesian line, direct evaluation for a joint-space quintic, and the
//! whole analysis loop (dynamics for several loads, statistics).

use super::load::{joint_torques_for_loads, Load, ToolMotion, ToolState};
use super::stats::PathStatistics;
use crate::kinematics::{IkError, Kinematics, SphericalWristIk, WristSplit};
use crate::trajectory::{CartesianLine, JointQuintic};
use core::fmt;
use nalgebra::{Rotation3, SVector, Vector3, Vector6};
use robodyn_core::model::JointLimits;
use robodyn_core::{Dynamics, Transform};

/// The joint state at one time of a path. (Unlike
/// [`crate::trajectory::JointSample`] it carries its time and no jerk.)
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointSample<const N: usize> {
    /// s
    pub t: f64,
    /// rad (m)
    pub q: SVector<f64, N>,
    /// rad/s (m/s)
    pub qd: SVector<f64, N>,
    /// rad/s² (m/s²)
    pub qdd: SVector<f64, N>,
}

/// Why a path sample failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathFailure {
    /// inverse kinematics or the joint-rate solve: unreachable pose,
    /// singular configuration, non-finite input
    Kinematics(IkError),
    /// the dynamics gave a non-finite torque (a NaN or infinity in the model
    /// or in a load)
    NonFiniteTorque {
        /// index of the load in the analysis
        load: usize,
    },
}

impl fmt::Display for PathFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PathFailure::Kinematics(e) => write!(f, "{e}"),
            PathFailure::NonFiniteTorque { load } => write!(
                f,
                "non-finite joint torque with load {load} (NaN or infinity in the model or the \
                 load)"
            ),
        }
    }
}

/// A path sample that failed: when, where the tool was to be, and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathError {
    /// the sample time, s
    pub t: f64,
    /// the tool position asked for (world frame, m)
    pub position: Vector3<f64>,
    /// the tool orientation asked for (world frame) as roll, pitch, yaw,
    /// rad (`R = Rz(yaw) Ry(pitch) Rx(roll)`)
    pub rpy: [f64; 3],
    /// why
    pub reason: PathFailure,
}

impl PathError {
    /// The kinematic error, if that is the reason.
    pub fn ik_error(&self) -> Option<IkError> {
        match self.reason {
            PathFailure::Kinematics(e) => Some(e),
            PathFailure::NonFiniteTorque { .. } => None,
        }
    }

    /// How far (m) the pose is out of reach, if that is the reason
    /// ([`IkError::unreachable_by`]).
    pub fn unreachable_by(&self) -> Option<f64> {
        self.ik_error().and_then(|e| e.unreachable_by())
    }

    /// The tool orientation asked for, as a rotation matrix.
    pub fn rotation(&self) -> Rotation3<f64> {
        Rotation3::from_euler_angles(self.rpy[0], self.rpy[1], self.rpy[2])
    }
}

/// Roll, pitch, yaw of a rotation, rad.
fn rpy(rotation: &Rotation3<f64>) -> [f64; 3] {
    let (r, p, y) = rotation.euler_angles();
    [r, p, y]
}

impl fmt::Display for PathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // No "-0.0" for values that print as zero.
        let tidy = |x: f64| if libm::round(x * 10.0) == 0.0 { 0.0 } else { x };
        let p = (self.position * 1e3).map(tidy);
        let [r, pitch, y] = self.rpy.map(|a| tidy(a.to_degrees()));
        write!(
            f,
            "at t = {:.3} s, tool pose ({:.1}, {:.1}, {:.1}) mm, rpy ({:.1}, {:.1}, {:.1}) deg: {}",
            self.t, p.x, p.y, p.z, r, pitch, y, self.reason
        )
    }
}

#[cfg(feature = "std")]
impl std::error::Error for PathError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.reason {
            PathFailure::Kinematics(e) => Some(e),
            PathFailure::NonFiniteTorque { .. } => None,
        }
    }
}

/// The joint state at time `t` (clamped into the line's `[0, T]`; the
/// sample keeps `t` as given) of a Cartesian line: the pose by
/// [`SphericalWristIk::solve_near`] from `previous_q` (the previous sample,
/// or a start configuration that picks the branch), then
/// `qd = J^-1 xd` and `qdd = J^-1 (xdd - Jd qd)` from the line's own
/// velocity and acceleration (not by differencing samples).
///
/// Errors name the time, the pose and the reason: out of reach, a singular
/// configuration ([`SphericalWristIk::singularity`], checked before the
/// solve), a non-finite input.
pub fn sample_cartesian(
    line: &CartesianLine,
    ik: &SphericalWristIk,
    t: f64,
    previous_q: &SVector<f64, 6>,
) -> Result<JointSample<6>, PathError> {
    sample_cartesian_with_tool(line, ik, t, previous_q).map(|(sample, _)| sample)
}

/// As [`sample_cartesian`], also returning the sample's [`ToolState`] for
/// the load torques: the Jacobian at `q`, and the tool's rotation, twist and
/// acceleration *as the line commands them* (which `q, qd, qdd` reproduce to
/// rounding: `J qd = xd`, `J qdd + Jd qd = xdd`), so no further forward
/// kinematics is needed. For many samples, [`CartesianSampler`] saves
/// re-reading the arm's base and tool.
pub fn sample_cartesian_with_tool(
    line: &CartesianLine,
    ik: &SphericalWristIk,
    t: f64,
    previous_q: &SVector<f64, 6>,
) -> Result<(JointSample<6>, ToolState<6>), PathError> {
    CartesianSampler::new(ik).sample(line, t, previous_q)
}

/// [`sample_cartesian_with_tool`] for many samples of one arm.
///
/// Per sample: one inverse-kinematics solve ([`SphericalWristIk::solve_near`]:
/// the branch continuing the previous sample, verified by one forward
/// kinematics, whose world frames give `J`), the closed-form singularity
/// check, both solves by `J`'s block structure at the wrist centre (two
/// 3 x 3 inverses, see `chain::WristSplit`), and `Jd qd` by a recursion over
/// those frames (no second pass).
#[derive(Clone, Copy, Debug)]
pub struct CartesianSampler<'a> {
    ik: &'a SphericalWristIk,
}

impl<'a> CartesianSampler<'a> {
    /// For the arm `ik` solves.
    pub fn new(ik: &'a SphericalWristIk) -> Self {
        CartesianSampler { ik }
    }

    /// The joint state and tool state at `t`, continuing `previous_q` (see
    /// [`sample_cartesian`] and [`sample_cartesian_with_tool`]).
    pub fn sample(
        &self,
        line: &CartesianLine,
        t: f64,
        previous_q: &SVector<f64, 6>,
    ) -> Result<(JointSample<6>, ToolState<6>), PathError> {
        let c = line.sample(t);
        let fail = |e: IkError| PathError {
            t,
            position: c.position,
            rpy: rpy(&c.rotation),
            reason: PathFailure::Kinematics(e),
        };
        if !t.is_finite() {
            return Err(fail(IkError::NonFinite));
        }
        let target = Transform { rotation: *c.rotation.matrix(), translation: c.position };
        let solution = self.ik.solve_near_frame(&target, previous_q).map_err(fail)?;
        let q = solution.q;
        // Closed form: for this structure J is singular exactly at these.
        if let Some(e) = self.ik.singularity(&q) {
            return Err(fail(e));
        }
        let v = &c.velocity;
        let w = &c.angular_velocity;
        let a = &c.acceleration;
        let wd = &c.angular_acceleration;
        let xd = Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z);
        let xdd = Vector6::new(a.x, a.y, a.z, wd.x, wd.y, wd.z);

        let bodies = self.ik.kinematics().bodies();
        let frames = &solution.frames;
        let jacobian = frames.jacobian(bodies);
        let singular = || {
            fail(IkError::SingularJacobian {
                smallest_singular_value: 0.0,
                condition: f64::INFINITY,
            })
        };
        let split = WristSplit::new(frames, &solution.wrist_centre).ok_or_else(singular)?;
        let qd = split.solve(&xd).ok_or_else(singular)?;
        let qdd =
            split.solve(&(xdd - frames.bias_acceleration(bodies, &qd))).ok_or_else(singular)?;
        let tool = ToolState {
            jacobian,
            motion: ToolMotion { rotation: c.rotation, twist: xd, acceleration: xdd },
        };
        Ok((JointSample { t, q, qd, qdd }, tool))
    }
}

/// The joint state of a joint-space quintic at `t` (clamped into its
/// `[0, T]`; the sample keeps `t` as given).
pub fn sample_joint<const N: usize>(path: &JointQuintic<N>, t: f64) -> JointSample<N> {
    let s = path.sample(t);
    JointSample { t, q: s.q, qd: s.qd, qdd: s.qdd }
}

/// 2,001 samples, as the seed paper's scenario.
const DEFAULT_SAMPLES: usize = 2001;

/// One sample of an analysis run, as the observer of
/// [`PathAnalysis::run_cartesian`] and [`PathAnalysis::run_joint`] sees it,
/// after the statistics took it in.
#[derive(Clone, Copy, Debug)]
pub struct PathPoint<'s, const N: usize, const K: usize> {
    /// 0-based sample number
    pub index: usize,
    /// the joint state
    pub sample: &'s JointSample<N>,
    /// the sample's kinematics
    pub tool: &'s ToolState<N>,
    /// the joint torques for each load, in the analysis' order
    pub torques: &'s [SVector<f64, N>; K],
    /// the statistics per load so far (this sample included): read
    /// `cumulative_energy()` here for a time series
    pub statistics: &'s [PathStatistics<N>; K],
}

/// A whole path analysis: sample a path at evenly spaced times, solve the
/// joint states, the robot's dynamics once per sample, the torques of each
/// of `K` loads (`tau_robot - J^T w_load`, see [`super::load`]) and
/// [`PathStatistics`] per load.
pub struct PathAnalysis<'d, D, const N: usize, const K: usize> {
    /// the robot's dynamics
    pub dynamics: &'d D,
    /// the loads, each giving its own statistics
    pub loads: [Load; K],
    /// world-frame gravity the payloads feel, m/s² (the robot's, rotated to the world)
    pub gravity_world: Vector3<f64>,
    /// bounds checked per joint
    pub limits: [JointLimits; N],
    /// number of samples, first at `t = 0`, last at `t = T` (one sample: `t = 0` only)
    pub samples: usize,
}

impl<'d, D: Dynamics<N>, const N: usize, const K: usize> PathAnalysis<'d, D, N, K> {
    /// The default sample count, 2,001.
    pub const DEFAULT_SAMPLES: usize = DEFAULT_SAMPLES;

    /// [`PathAnalysis::DEFAULT_SAMPLES`] samples, no limits checked.
    pub fn new(dynamics: &'d D, loads: [Load; K], gravity_world: Vector3<f64>) -> Self {
        PathAnalysis {
            dynamics,
            loads,
            gravity_world,
            limits: [JointLimits::default(); N],
            samples: DEFAULT_SAMPLES,
        }
    }

    /// With another sample count.
    pub fn with_samples(mut self, samples: usize) -> Self {
        self.samples = samples;
        self
    }

    /// Checking `limits`.
    pub fn with_limits(mut self, limits: [JointLimits; N]) -> Self {
        self.limits = limits;
        self
    }

    /// The time of sample `k` over `duration`: `duration k / (samples - 1)`,
    /// the last exactly `duration`.
    pub fn sample_time(&self, duration: f64, k: usize) -> f64 {
        if self.samples <= 1 || k == 0 {
            0.0
        } else if k + 1 >= self.samples {
            duration
        } else {
            duration * k as f64 / (self.samples - 1) as f64
        }
    }

    fn empty_statistics(&self) -> [PathStatistics<N>; K] {
        [PathStatistics::with_limits(self.limits); K]
    }

    /// The torques for every load at one sample, pushed into `statistics`.
    fn evaluate(
        &self,
        sample: &JointSample<N>,
        tool: &ToolState<N>,
        statistics: &mut [PathStatistics<N>; K],
    ) -> Result<[SVector<f64, N>; K], PathFailure> {
        let s = sample;
        let torques = joint_torques_for_loads(
            self.dynamics,
            tool,
            &self.loads,
            &self.gravity_world,
            &s.q,
            &s.qd,
            &s.qdd,
        );
        for (load, (stats, tau)) in statistics.iter_mut().zip(torques.iter()).enumerate() {
            // The joint state is finite (the sampler checked it), so only the
            // torque can be rejected.
            stats
                .push(s.t, &s.q, &s.qd, &s.qdd, tau)
                .map_err(|_| PathFailure::NonFiniteTorque { load })?;
        }
        Ok(torques)
    }

    /// Runs a joint-space quintic; `kinematics` gives the Jacobian and tool
    /// motion for the loads. `observe` sees every sample after the
    /// statistics took it in. The only possible error is a non-finite torque
    /// (from a NaN in the model or a load).
    pub fn run_joint<F>(
        &self,
        path: &JointQuintic<N>,
        kinematics: &Kinematics<N>,
        mut observe: F,
    ) -> Result<[PathStatistics<N>; K], PathError>
    where
        F: FnMut(&PathPoint<'_, N, K>),
    {
        let mut statistics = self.empty_statistics();
        for index in 0..self.samples {
            let sample = sample_joint(path, self.sample_time(path.duration(), index));
            let tool = ToolState::new(kinematics, &sample.q, &sample.qd, &sample.qdd);
            let torques = self.evaluate(&sample, &tool, &mut statistics).map_err(|reason| {
                let pose = kinematics.forward(&sample.q);
                PathError {
                    t: sample.t,
                    position: pose.translation.vector,
                    rpy: rpy(&pose.rotation.to_rotation_matrix()),
                    reason,
                }
            })?;
            observe(&PathPoint {
                index,
                sample: &sample,
                tool: &tool,
                torques: &torques,
                statistics: &statistics,
            });
        }
        Ok(statistics)
    }
}

impl<'d, D: Dynamics<6>, const K: usize> PathAnalysis<'d, D, 6, K> {
    /// Runs a Cartesian line with closed-form inverse kinematics
    /// ([`CartesianSampler`]), starting from the branch nearest to
    /// `start` (a configuration near the first pose: it picks shoulder,
    /// elbow and wrist), each later sample continuing the previous one.
    /// `observe` sees every sample after the statistics took it in. Stops at
    /// the first failing sample, with its time, pose and reason.
    pub fn run_cartesian<F>(
        &self,
        line: &CartesianLine,
        ik: &SphericalWristIk,
        start: &SVector<f64, 6>,
        mut observe: F,
    ) -> Result<[PathStatistics<6>; K], PathError>
    where
        F: FnMut(&PathPoint<'_, 6, K>),
    {
        let sampler = CartesianSampler::new(ik);
        let mut statistics = self.empty_statistics();
        let mut previous = *start;
        for index in 0..self.samples {
            let t = self.sample_time(line.duration(), index);
            let (sample, tool) = sampler.sample(line, t, &previous)?;
            let torques =
                self.evaluate(&sample, &tool, &mut statistics).map_err(|reason| PathError {
                    t,
                    position: line.sample(t).position,
                    rpy: rpy(&tool.motion.rotation),
                    reason,
                })?;
            observe(&PathPoint {
                index,
                sample: &sample,
                tool: &tool,
                torques: &torques,
                statistics: &statistics,
            });
            previous = sample.q;
        }
        Ok(statistics)
    }
}
