//! # robodyn-core
//!
//! The part of robodyn that everything else is built on, and that the code
//! generator traces:
//!
//! - [`model`]: plain-data robot description ([`Joint`], [`Link`], [`Robot`]);
//! - [`scalar`]: the small [`Scalar`] trait the algorithms are written over;
//! - [`body`]: the robot as the algorithms see it, both D-H conventions folded
//!   into one chain of body frames ([`BodyModel`]);
//! - [`rnea`] and [`crba`]: the recursive Newton–Euler algorithm and the
//!   composite-rigid-body algorithm, each written *once*, generic over the
//!   scalar (as Pinocchio templates its algorithms), so the same code runs on
//!   `f64` here and on a symbolic scalar in `robodyn-codegen`;
//! - [`base_parameters`]: the inertial parameters regrouped so that the code
//!   generator traces fewer nonzeros for the same torques;
//! - [`dynamics`]: the [`Dynamics`] trait and [`NewtonEuler`], the generic
//!   run-time solver;
//! - `loader` (feature `yaml`): [`Robot::from_yaml_file`], [`Robot::from_urdf_file`],
//!   [`Robot::from_file`] (by extension), `loader::urdf` (options, and the URDF writer).
//!
//! Units are SI throughout: m, kg, s, rad, N, N·m, kg·m².
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// No panics in library code: an index, `unwrap`, `expect` or `panic!` is
// rewritten so that it cannot fail, or allowed locally with the reason it
// cannot. Tests and benchmarks may still use them.
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic, clippy::indexing_slicing)
)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

pub mod articulated_body;
pub mod base_parameters;
pub mod body;
pub mod crba;
pub mod dual;
pub mod dynamics;
pub mod forward_dynamics;
pub mod frames;
pub mod gravity;
pub mod inertia;
pub mod kinematics;
pub mod lanes;
pub mod ldlt;
pub mod libm_lanes;
pub mod model;
pub mod readable;
pub mod real;
pub mod rnea;
pub mod scalar;
pub mod trig;
pub mod trig_f32;
pub mod trig_ops;

#[cfg(feature = "yaml")]
pub mod loader;

pub use body::{BodyModel, JointMotion};
pub use dynamics::{DofMismatch, Dynamics, NewtonEuler};
#[cfg(feature = "alloc")]
pub use dynamics::{DynamicNewtonEuler, MassMatrixDefect};
pub use frames::Transform;
pub use kinematics::ToolKinematics;
#[cfg(feature = "yaml")]
pub use loader::LoadError;
#[cfg(feature = "alloc")]
pub use model::Robot;
pub use model::{
    Convention, Friction, Inertia, Joint, JointLimits, JointType, Link, Motor, Payload, Pose,
};
pub use real::Real;
pub use scalar::Scalar;

/// Re-exported so that users and generated code name one nalgebra.
pub use nalgebra;
/// Re-exported for [`Scalar`]'s `Zero` and `One` supertraits.
pub use num_traits;
