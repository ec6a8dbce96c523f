//! Dynamics along a path (the seed paper's Table 2): joint states from a
//! path, joint torques with a load at the tool, and per-joint statistics
//! (peak velocity, acceleration, torque, RMS torque, power, energy) with
//! joint-limit checks.
//!
//! ```text
//! Load { payload, tool_force, tool_moment }   what the robot carries / is pushed by
//! joint_torques(dyn, kin, load, g, q, qd, qdd) = tau_robot - J^T w_load
//! ToolState::new(kin, q, qd, qdd)             J, tool pose, twist, acceleration
//! load_torques(tool, load, g)                 -J^T w_load, per load, no dynamics
//! load_torques_in_lanes(lanes, load, g)      the same for four samples at once (ToolLanes)
//! sample_cartesian(line, ik, t, previous_q)   IK + qd = J^-1 xd, qdd = J^-1 (xdd - Jd qd)
//! CartesianSampler::new(ik).sample(..)        the same, with the ToolState, for many samples
//! sample_joint(trajectory, t)
//! PathSampler: LineSampler (a line, IK),      the samples of a path, in time order
//!   JointPathSampler (a joint trajectory)
//! PathStatistics<N>::push(t, q, qd, qdd, tau) max |qd|, |qdd|, |tau|, RMS tau,
//!                                             peak |P|, ∫|P| dt, limit violations
//! PathAnalysis::new(dyn, g).run(path, cases)  the whole loop, any number of LoadCases
//!   .run_parallel(path, cases, threads)       the same on threads, bit for bit (std)
//! ```
//!
//! # Sign conventions
//!
//! A wrench `w = [f; n]` acts *on the robot* at the tool point (world axes,
//! force first, moment about the tool point); the joints must supply
//! `tau = tau_robot - J^T w`. A payload exerts `-[F; N + r x F]` (what it
//! takes to accelerate it and hold it against gravity, reversed); the
//! external `tool_force`, `tool_moment` of a [`Load`] are given in tool axes.
//! Details and the derivation in [`load`].
//!
//! Power `P_i = tau_i qd_i` (positive when the actuator drives the joint);
//! energy `∫ |P_i| dt`, trapezoidal on `|P|` at the samples ([`stats`]).
//!
//! # Cost
//!
//! The robot's dynamics do not depend on the load, so an analysis with `K`
//! loads runs inverse dynamics once per sample and adds `-J^T w` per load
//! (a 6 x N product). For a Cartesian path the tool's motion is the line's
//! own, and the Jacobian comes from the joint-rate solve ([`CartesianSampler`]:
//! the inverse kinematics' own forward-kinematics check gives the frames,
//! `J` and, after `qd = J^-1 xd`, `Jd qd`; `J` is solved by its block
//! structure at the wrist centre), so the loads need no further kinematics.
//!
//! Everything is allocation-free and `no_std` (but for
//! `PathAnalysis::run_parallel`, with `std`); nothing panics. Non-finite
//! inputs are errors where there is an error channel ([`PathError`],
//! [`SampleError`]); the pure functions give finite results for finite input.
#![warn(missing_docs)]

pub mod load;
mod newton_line;
#[cfg(feature = "std")]
mod parallel;
mod path;
mod run;
pub mod stats;

pub use load::{
    joint_torques, joint_torques_at, load_torques, load_torques_in_lanes, Load, ToolLanes,
    ToolMotion, ToolState,
};
pub use newton_line::NewtonLineSampler;
#[cfg(feature = "std")]
pub use parallel::MIN_PART_SAMPLES;
pub use path::{
    rpy, sample_cartesian, sample_cartesian_with_tool, sample_joint, CartesianSampler,
    JointPathSampler, JointSample, LineSampler, PathError, PathFailure, PathSampler,
    ResumableSampler, Sampled,
};
pub use run::{LoadCase, PathAnalysis, PathPoint};
pub use stats::{JointStatistics, LimitKind, LimitViolation, PathStatistics, SampleError};
