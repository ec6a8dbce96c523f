//! Trajectories (paper eqs. 1-20): polynomial segments, speed profiles, a
//! straight Cartesian line with single-axis reorientation, and joint-space
//! quintics.
//!
//! - [`Cubic`], [`Quintic`]: scalar polynomials in local time from boundary
//!   conditions (eqs. 15-18), with analytic velocity, acceleration and jerk.
//! - [`Profile`]: a rest-to-rest path coordinate `s(t)` from 0 to `L`:
//!   the paper's [two-segment quintic](Profile::two_segment_quintic), a
//!   [single quintic](Profile::quintic), a
//!   [trapezoid](Profile::trapezoidal) and a [triangle](Profile::triangular);
//!   infeasible requests are errors that say why (derivations in
//!   [`profile`]'s documentation).
//! - [`CartesianLine`]: `p(t)`, `R(t)` and their rates in the world frame
//!   (eqs. 1-14, 19-20); [`rotation`]: axis-angle and Rodrigues, robust at 0
//!   and pi.
//! - [`JointQuintic`]: one quintic per joint; [`JointLine`]: every joint
//!   in proportion along one [`Profile`].
//!
//! Everything is allocation-free and `no_std`; evaluation never panics and
//! never returns NaN (constructors reject what would). Times outside a
//! segment are clamped to it (NaN counts as 0).
#![warn(missing_docs)]

mod cartesian;
mod error;
mod joint;
mod poly;
pub mod profile;
pub mod rotation;

pub use cartesian::{CartesianLine, CartesianSample};
pub use error::{Endpoint, ProfileKind, TrajectoryError};
pub use joint::{JointLine, JointQuintic, JointSample, JointState, JointTrajectory};
pub use poly::{Cubic, Quintic, ScalarSample};
pub use profile::{Profile, ProfileSample, ProfileSpec};
pub use rotation::{axis_angle, rodrigues, skew};

/// `t` clamped into `[0, duration]`; NaN becomes 0. Never panics.
#[inline]
fn clamp_time(t: f64, duration: f64) -> f64 {
    // f64::max returns the other operand when one is NaN
    t.max(0.0).min(duration)
}

/// `value` if it is finite and positive, else the error `invalid` makes of
/// it: the one check behind every duration, length, speed and acceleration
/// of this module.
#[inline]
pub(crate) fn finite_positive(
    value: f64,
    invalid: impl FnOnce(f64) -> TrajectoryError,
) -> Result<f64, TrajectoryError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(value))
    }
}

/// A segment's or profile's duration, finite and positive, else
/// [`TrajectoryError::InvalidDuration`].
#[inline]
pub(crate) fn check_duration(duration: f64) -> Result<f64, TrajectoryError> {
    finite_positive(duration, |duration| TrajectoryError::InvalidDuration { duration })
}
