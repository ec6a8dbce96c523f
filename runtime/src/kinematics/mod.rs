//! Kinematics from the body chain: forward kinematics, the geometric Jacobian
//! and its time derivative, joint rates from Cartesian rates, closed-form
//! inverse kinematics of 6R arms with a spherical wrist, and Newton's method
//! for any 6-joint arm.
//!
//! Allocation-free and `no_std`: sizes are const generics, results are
//! nalgebra fixed-size types or small fixed arrays. Nothing here panics or
//! returns NaN: bad input and singular configurations are [`IkError`]s.
//!
//! ```text
//! Kinematics<N>        forward(q) -> Isometry3 (tool in world), frames(q)
//!                      jacobian(q) -> 6xN [v; w], jacobian_dot(q, qd)
//! Kinematics<6>        joint_velocity(q, xd), joint_rates(q, xd, xdd)
//! SphericalWristIk     new(&Kinematics<6>) checks the structure
//!                      solve_all(pose) -> up to 8 branches
//!                      solve_near(pose, previous_q) -> the continuing one
//! Kinematics<6>        solve_near_numerically(pose, near): Newton's method,
//!                      any 6-joint arm
//! ```
//!
//! Frames: the Jacobian's rows are the tool point's linear velocity, then
//! the tool's angular velocity, both in world axes (see
//! [`robodyn_core::kinematics`], where forward kinematics, the Jacobian and
//! its derivative are written once over any scalar).

mod error;
mod forward;
pub mod inverse;
mod numerical;
mod rates;

pub use error::{IkError, Singularity, Unsupported};
pub use forward::{Kinematics, DEFAULT_SINGULARITY_TOLERANCE};
pub use inverse::{Branch, IkSolutions, SingularityMeasures, SphericalWristIk, VERIFY_TOLERANCE};
pub use numerical::{NEWTON_STEPS, NEWTON_TOLERANCE};
pub(crate) use rates::ToolRates;
pub use robodyn_core::kinematics::ToolKinematics;
