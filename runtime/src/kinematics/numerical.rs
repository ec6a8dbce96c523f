//! Inverse kinematics by Newton's method from a nearby configuration, for
//! any 6-joint arm: those without a closed form (wrist axes that do not
//! meet in one point, as on a UR5) and, as a cross-check, those with one.
//!
//! Each step solves `J(q) dq = e` by LU, with `e = [p* - p; log(R* Rᵀ)]`
//! the tool's position error and rotation vector in world axes (the
//! Jacobian's own rows: linear velocity of the tool point, then angular
//! velocity), so near the solution the error falls quadratically. From a
//! start within the solution's basin (along a path: the sample before) it
//! converges to the solution on the start's branch.

use super::error::IkError;
use super::forward::Kinematics;
use super::rates::lu_solve;
use crate::all_finite;
use nalgebra::{Isometry3, SVector, Vector6};

/// Newton steps a solve takes at most.
pub const NEWTON_STEPS: usize = 50;

/// The tool position error (m) and rotation error (rad) a solve must reach.
/// Far below any robot's repeatability, and some 1e4 times `f64`'s rounding
/// of a metre-sized arm's forward kinematics, so it is reached in a step or
/// two once the error falls quadratically.
pub const NEWTON_TOLERANCE: f64 = 1e-12;

/// The longest joint step of one Newton iteration, rad (m for a prismatic
/// joint): a longer one is scaled down to it, so a start far from the
/// solution does not overshoot into another branch's basin.
const MAX_NEWTON_STEP: f64 = 0.2;

impl Kinematics<6> {
    /// The joints that put the tool at `target` (world frame), by Newton's
    /// method from `near`: the solution on `near`'s branch when `near` is
    /// close to it (the previous sample of a path).
    ///
    /// Errors: [`IkError::NonFinite`] for a NaN or infinity in the input,
    /// [`IkError::SingularJacobian`] when a step meets a singular Jacobian,
    /// [`IkError::NotConverged`] when [`NEWTON_STEPS`] steps do not bring
    /// both errors within [`NEWTON_TOLERANCE`] (a pose out of reach, or too
    /// far from `near`).
    pub fn solve_near_numerically(
        &self,
        target: &Isometry3<f64>,
        near: &SVector<f64, 6>,
    ) -> Result<SVector<f64, 6>, IkError> {
        let goal = target.translation.vector;
        let inputs = near.iter().chain(goal.iter()).chain(target.rotation.coords.iter());
        if !all_finite(inputs) {
            return Err(IkError::NonFinite);
        }
        let mut q = *near;
        let mut steps = 0;
        loop {
            let pose = self.forward(&q);
            let position = goal - pose.translation.vector;
            let rotation = (target.rotation * pose.rotation.inverse()).scaled_axis();
            let (position_error, rotation_error) = (position.norm(), rotation.norm());
            if position_error <= NEWTON_TOLERANCE && rotation_error <= NEWTON_TOLERANCE {
                return Ok(q);
            }
            if steps == NEWTON_STEPS || !(position_error.is_finite() && rotation_error.is_finite())
            {
                return Err(IkError::NotConverged { position_error, rotation_error });
            }
            let error = Vector6::new(
                position.x, position.y, position.z, rotation.x, rotation.y, rotation.z,
            );
            let dq = lu_solve(&self.jacobian(&q), &error)?;
            let longest = dq.amax();
            q += if longest > MAX_NEWTON_STEP { dq * (MAX_NEWTON_STEP / longest) } else { dq };
            steps += 1;
        }
    }
}
