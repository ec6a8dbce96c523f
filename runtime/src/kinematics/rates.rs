//! Joint rates from Cartesian rates: `qd = J^-1 xd` and
//! `qdd = J^-1 (xdd - Jd qd)` for a 6-joint arm, by an LU solve with a
//! conditioning check ([`Kinematics::joint_rates`]), or by the block
//! structure of a spherical-wrist arm's Jacobian ([`WristSplit`]).

use super::error::IkError;
use super::forward::{Kinematics, WorldFrames};
use crate::all_finite;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};

impl Kinematics<6> {
    /// `qd = J^-1 xd` for a tool twist `xd = [v; w]` (world frame), by an LU
    /// solve; [`IkError::SingularJacobian`] when the smallest singular value
    /// of `J` is below the singularity tolerance times the largest.
    pub fn joint_velocity(
        &self,
        q: &SVector<f64, 6>,
        xd: &Vector6<f64>,
    ) -> Result<SVector<f64, 6>, IkError> {
        if !all_finite(q.iter().chain(xd.iter())) {
            return Err(IkError::NonFinite);
        }
        solve_checked(&self.jacobian(q), xd, self.singularity_tolerance)
    }

    /// `qd = J^-1 xd` and `qdd = J^-1 (xdd - Jd qd)`, one Jacobian for both;
    /// errors as [`Kinematics::joint_velocity`].
    pub fn joint_rates(
        &self,
        q: &SVector<f64, 6>,
        xd: &Vector6<f64>,
        xdd: &Vector6<f64>,
    ) -> Result<(SVector<f64, 6>, SVector<f64, 6>), IkError> {
        if !all_finite(q.iter().chain(xd.iter()).chain(xdd.iter())) {
            return Err(IkError::NonFinite);
        }
        let j = self.jacobian(q);
        check_conditioning(&j, self.singularity_tolerance)?;
        let qd = lu_solve(&j, xd)?;
        let jd = self.jacobian_dot(q, &qd);
        let qdd = lu_solve(&j, &(xdd - jd * qd))?;
        Ok((qd, qdd))
    }
}

/// The smallest and largest singular values of `j`, `None` if the SVD does not converge.
pub(crate) fn singular_value_range(j: &SMatrix<f64, 6, 6>) -> Option<(f64, f64)> {
    let svd =
        nalgebra::linalg::SVD::try_new_unordered(*j, false, false, 5.0 * f64::EPSILON, 10_000)?;
    let values = svd.singular_values;
    Some((values.min(), values.max()))
}

/// [`IkError::SingularJacobian`] when `sigma_min <= tolerance * sigma_max`.
pub(crate) fn check_conditioning(j: &SMatrix<f64, 6, 6>, tolerance: f64) -> Result<(), IkError> {
    let singular = |smallest: f64, largest: f64| {
        let condition = if smallest > 0.0 { largest / smallest } else { f64::INFINITY };
        IkError::SingularJacobian { smallest_singular_value: smallest, condition }
    };
    match singular_value_range(j) {
        None => Err(singular(0.0, 0.0)),
        Some((smallest, largest)) if smallest.is_nan() || smallest <= tolerance * largest => {
            Err(singular(smallest, largest))
        }
        Some(_) => Ok(()),
    }
}

pub(crate) fn lu_solve(
    j: &SMatrix<f64, 6, 6>,
    b: &Vector6<f64>,
) -> Result<SVector<f64, 6>, IkError> {
    match j.full_piv_lu().solve(b) {
        Some(x) if all_finite(x.iter()) => Ok(x),
        _ => Err(IkError::SingularJacobian {
            smallest_singular_value: 0.0,
            condition: f64::INFINITY,
        }),
    }
}

pub(crate) fn solve_checked(
    j: &SMatrix<f64, 6, 6>,
    b: &Vector6<f64>,
    tolerance: f64,
) -> Result<SVector<f64, 6>, IkError> {
    check_conditioning(j, tolerance)?;
    lu_solve(j, b)
}

/// `J x = b` for the Jacobian of a 6R arm with a spherical wrist, by its
/// block structure: with the linear rows taken at the wrist centre `c`
/// instead of the tool point, `J_c = [[A, 0], [Z_a, Z_w]]` (axes 4-6 pass
/// through `c`, so their columns have no linear part), and a right-hand side
/// `[b_v; b_w]` at the tool point is `[b_v - b_w x r; b_w]` at `c`, with
/// `r` from `c` to the tool point. So `x_a = A^-1 (b_v - b_w x r)` and
/// `x_w = Z_w^-1 (b_w - Z_a x_a)`: two 3 x 3 inverses for any number of
/// solves. `A` is singular at the shoulder and elbow singularities, `Z_w`
/// at the wrist singularity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct WristSplit {
    /// `A^-1`: `A`'s columns are `z_i x (c - p_i)` for joints 1-3
    arm_inverse: Matrix3<f64>,
    /// columns `z_1 .. z_3`
    arm_axes: Matrix3<f64>,
    /// `Z_w^-1`, `Z_w`'s columns `z_4 .. z_6`
    wrist_inverse: Matrix3<f64>,
    /// tool point minus wrist centre
    r: Vector3<f64>,
}

impl WristSplit {
    /// From the world frames of a configuration and its wrist centre;
    /// `None` when a block is singular (a zero determinant or a non-finite
    /// one).
    pub(crate) fn new(frames: &WorldFrames<6>, wrist_centre: &Vector3<f64>) -> Option<Self> {
        let [b1, b2, b3, b4, b5, b6] = &frames.bodies;
        let (z1, z2, z3) = (b1.z_axis(), b2.z_axis(), b3.z_axis());
        let (z4, z5, z6) = (b4.z_axis(), b5.z_axis(), b6.z_axis());
        let (p1, p2, p3) = (b1.translation, b2.translation, b3.translation);
        let lever = |z: &Vector3<f64>, p: Vector3<f64>| z.cross(&(wrist_centre - p));
        let arm = Matrix3::from_columns(&[lever(&z1, p1), lever(&z2, p2), lever(&z3, p3)]);
        let wrist = Matrix3::from_columns(&[z4, z5, z6]);
        let arm_inverse = arm.try_inverse()?;
        let wrist_inverse = wrist.try_inverse()?;
        if !all_finite(arm_inverse.as_slice().iter().chain(wrist_inverse.as_slice())) {
            return None;
        }
        Some(WristSplit {
            arm_inverse,
            arm_axes: Matrix3::from_columns(&[z1, z2, z3]),
            wrist_inverse,
            r: frames.tool.translation - wrist_centre,
        })
    }

    /// `J^-1 b`; `None` if not finite.
    pub(crate) fn solve(&self, b: &Vector6<f64>) -> Option<SVector<f64, 6>> {
        let linear = Vector3::new(b[0], b[1], b[2]);
        let angular = Vector3::new(b[3], b[4], b[5]);
        let arm = self.arm_inverse * (linear - angular.cross(&self.r));
        let wrist = self.wrist_inverse * (angular - self.arm_axes * arm);
        let x = SVector::<f64, 6>::new(arm.x, arm.y, arm.z, wrist.x, wrist.y, wrist.z);
        if all_finite(x.as_slice()) {
            Some(x)
        } else {
            None
        }
    }
}
