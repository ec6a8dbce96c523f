//! Joint rates from Cartesian rates: `qd = J^-1 xd` and
//! `qdd = J^-1 (xdd - Jd qd)` for a 6-joint arm, by an LU solve with a
//! conditioning check ([`Kinematics::joint_rates`]), or by the block
//! structure of a spherical-wrist arm's Jacobian ([`ToolRates`], on one `f64` or on lanes).

use super::error::IkError;
use super::forward::Kinematics;
use super::inverse::IkNumber;
use crate::all_finite;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};
use robodyn_core::body::BodyModel;
use robodyn_core::kinematics as chain;
use robodyn_core::lanes::F64x4;
use robodyn_core::Real;
use robodyn_core::Transform;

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
struct WristSplit<S> {
    /// `A^-1`: `A`'s columns are `z_i x (c - p_i)` for joints 1-3
    arm_inverse: Matrix3<S>,
    /// columns `z_1 .. z_3`
    arm_axes: Matrix3<S>,
    /// `Z_w^-1`, `Z_w`'s columns `z_4 .. z_6`
    wrist_inverse: Matrix3<S>,
    /// tool point minus wrist centre
    r: Vector3<S>,
}

impl<S: IkNumber> WristSplit<S> {
    /// From the world frames of one configuration per lane (`bodies`, the
    /// tool) and its wrist centre, with the lanes where both blocks have
    /// finite inverses (a zero determinant gives none).
    fn of(
        bodies: &[Transform<S>; 6],
        tool: &Transform<S>,
        wrist_centre: &Vector3<S>,
    ) -> (Self, S::Mask) {
        let [b1, b2, b3, b4, b5, b6] = bodies;
        let (z1, z2, z3) = (b1.z_axis(), b2.z_axis(), b3.z_axis());
        let (z4, z5, z6) = (b4.z_axis(), b5.z_axis(), b6.z_axis());
        let (p1, p2, p3) = (b1.translation, b2.translation, b3.translation);
        let lever = |z: &Vector3<S>, p: Vector3<S>| z.cross(&(wrist_centre - p));
        let arm = Matrix3::from_columns(&[lever(&z1, p1), lever(&z2, p2), lever(&z3, p3)]);
        let wrist = Matrix3::from_columns(&[z4, z5, z6]);
        let arm_inverse = inverse_3x3(&arm);
        let wrist_inverse = inverse_3x3(&wrist);
        let invertible = all_finite(arm_inverse.iter().chain(wrist_inverse.iter()));
        let split = WristSplit {
            arm_inverse,
            arm_axes: Matrix3::from_columns(&[z1, z2, z3]),
            wrist_inverse,
            r: tool.translation - wrist_centre,
        };
        (split, invertible)
    }

    /// `J^-1 b`, with the lanes where it is finite.
    fn solve_lanes(&self, b: &Vector6<S>) -> (SVector<S, 6>, S::Mask) {
        let linear = Vector3::new(b[0], b[1], b[2]);
        let angular = Vector3::new(b[3], b[4], b[5]);
        let arm = self.arm_inverse * (linear - angular.cross(&self.r));
        let wrist = self.wrist_inverse * (angular - self.arm_axes * arm);
        let x = SVector::<S, 6>::new(arm.x, arm.y, arm.z, wrist.x, wrist.y, wrist.z);
        let finite = all_finite(x.iter());
        (x, finite)
    }
}

/// A configuration's joint rates for a commanded tool twist and
/// acceleration, and its tool Jacobian, on one `f64` or in lanes (one
/// configuration per lane, bit for bit what one `f64` call gives).
#[derive(Clone, Copy, Debug)]
pub(crate) struct ToolRates<S: IkNumber> {
    /// `J^-1 xd`
    pub(crate) qd: SVector<S, 6>,
    /// `J^-1 (xdd - Jd qd)`
    pub(crate) qdd: SVector<S, 6>,
    /// the geometric Jacobian at the tool point
    pub(crate) jacobian: SMatrix<S, 6, 6>,
    /// where both blocks of `J` are invertible and both rates finite
    pub(crate) solved: S::Mask,
}

impl<S: IkNumber> ToolRates<S> {
    /// For the world frames of a spherical-wrist arm (`bodies`, the tool),
    /// its wrist centre, and the tool's twist `xd` and acceleration `xdd`
    /// (world frame, at the tool point): both solves by [`WristSplit`] and
    /// `Jd qd` by one recursion over the frames
    /// ([`robodyn_core::kinematics::bias_acceleration`]).
    pub(crate) fn of(
        model: &[BodyModel; 6],
        bodies: &[Transform<S>; 6],
        tool: &Transform<S>,
        wrist_centre: &Vector3<S>,
        xd: &Vector6<S>,
        xdd: &Vector6<S>,
    ) -> Self {
        let (split, invertible) = WristSplit::of(bodies, tool, wrist_centre);
        let (qd, qd_finite) = split.solve_lanes(xd);
        let bias = chain::bias_acceleration(model, bodies, &tool.translation, qd.as_slice());
        let (qdd, qdd_finite) = split.solve_lanes(&(xdd - bias));
        let mut columns = [Vector6::zeros(); 6];
        chain::jacobian(model, bodies, &tool.translation, &mut columns);
        ToolRates {
            qd,
            qdd,
            jacobian: SMatrix::from_columns(&columns),
            solved: invertible & qd_finite & qdd_finite,
        }
    }
}

impl ToolRates<F64x4> {
    /// Before any solve: zeros, no lane solved.
    pub(crate) const UNSOLVED: Self = {
        let zero = F64x4(wide::f64x4::new([0.0; 4]));
        let rates = SVector::<F64x4, 6>::from_array_storage(nalgebra::ArrayStorage([[zero; 6]]));
        ToolRates {
            qd: rates,
            qdd: rates,
            jacobian: SMatrix::from_array_storage(nalgebra::ArrayStorage([[zero; 6]; 6])),
            solved: wide::f64x4::new([0.0; 4]),
        }
    };

    /// Each lane's.
    pub(crate) fn lanes(&self) -> [ToolRates<f64>; 4] {
        let mut qd = [SVector::zeros(); 4];
        let mut qdd = [SVector::zeros(); 4];
        let mut jacobian = [SMatrix::zeros(); 4];
        F64x4::unpack(&self.qd, &mut qd);
        F64x4::unpack(&self.qdd, &mut qdd);
        F64x4::unpack(&self.jacobian, &mut jacobian);
        let solved = self.solved.to_array();
        let mut lanes = [ToolRates {
            qd: SVector::zeros(),
            qdd: SVector::zeros(),
            jacobian: SMatrix::zeros(),
            solved: false,
        }; 4];
        let each = qd.into_iter().zip(qdd).zip(jacobian.into_iter().zip(solved));
        for (lane, ((qd, qdd), (jacobian, solved))) in lanes.iter_mut().zip(each) {
            *lane = ToolRates { qd, qdd, jacobian, solved: solved.to_bits() != 0 };
        }
        lanes
    }
}

/// `m^-1` by cofactors over the determinant, nalgebra's `try_inverse` for
/// 3 x 3 term by term (so `f64` results are the bits it gives), but without
/// its early return: a zero determinant gives infinities or NaN, which the
/// caller's finiteness check rejects, as `try_inverse` rejects the matrix.
fn inverse_3x3<S: IkNumber>(m: &Matrix3<S>) -> Matrix3<S> {
    let (m11, m12, m13) = (m[(0, 0)], m[(0, 1)], m[(0, 2)]);
    let (m21, m22, m23) = (m[(1, 0)], m[(1, 1)], m[(1, 2)]);
    let (m31, m32, m33) = (m[(2, 0)], m[(2, 1)], m[(2, 2)]);
    let minor_m12_m23 = m22 * m33 - m32 * m23;
    let minor_m11_m23 = m21 * m33 - m31 * m23;
    let minor_m11_m22 = m21 * m32 - m31 * m22;
    let det = m11 * minor_m12_m23 - m12 * minor_m11_m23 + m13 * minor_m11_m22;
    Matrix3::new(
        minor_m12_m23 / det,
        (m13 * m32 - m33 * m12) / det,
        (m12 * m23 - m22 * m13) / det,
        -minor_m11_m23 / det,
        (m11 * m33 - m31 * m13) / det,
        (m13 * m21 - m23 * m11) / det,
        minor_m11_m22 / det,
        (m12 * m31 - m32 * m11) / det,
        (m11 * m22 - m21 * m12) / det,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::forward::WorldFrames;
    use crate::kinematics::inverse::tests::puma;
    use crate::kinematics::SphericalWristIk;

    #[test]
    fn tool_rates_on_lanes_are_each_lanes_and_solve_the_jacobian() {
        // The PUMA 560 at random regular configurations, four per vector,
        // random tool twists and accelerations: on `f64` the rates solve
        // `J qd = xd` and `J qdd + Jd qd = xdd` (against the LU solve of
        // `Kinematics::joint_rates`, an independent path) and the Jacobian
        // is `Kinematics::jacobian`'s; on lanes every lane is the `f64`
        // call's, bit for bit, and a NaN in one lane's twist leaves that
        // lane unsolved and no other.
        let kin = puma();
        let ik = SphericalWristIk::new(&kin).unwrap();
        let model = kin.bodies();
        let mut rng = robodyn_testkit::Rng::new(0x5eed_0010);
        let bits = |m: &[f64]| m.iter().map(|x| x.to_bits()).collect::<std::vec::Vec<_>>();
        let mut regular = 0;
        for round in 0..2_000 {
            let q: [SVector<f64, 6>; 4] =
                core::array::from_fn(|_| SVector::from_fn(|_, _| rng.uniform(-3.0, 3.0)));
            let mut xd: [Vector6<f64>; 4] =
                core::array::from_fn(|_| Vector6::from_fn(|_, _| rng.uniform(-2.0, 2.0)));
            let xdd: [Vector6<f64>; 4] =
                core::array::from_fn(|_| Vector6::from_fn(|_, _| rng.uniform(-5.0, 5.0)));
            let nan_lane = round % 5;
            if let Some(x) = xd.get_mut(nan_lane) {
                x[round % 6] = f64::NAN;
            }
            let frames = q.map(|q| kin.world_frames(&q));
            let one: [ToolRates<f64>; 4] = core::array::from_fn(|k| {
                let f = &frames[k];
                let centre = ik.wrist_centre_in(&f.bodies);
                ToolRates::of(model, &f.bodies, &f.tool, &centre, &xd[k], &xdd[k])
            });
            let pack = |of: &dyn Fn(&WorldFrames<6>) -> Transform<f64>| Transform {
                rotation: F64x4::pack(&frames.each_ref().map(|f| of(f).rotation)),
                translation: F64x4::pack(&frames.each_ref().map(|f| of(f).translation)),
            };
            let bodies: [Transform<F64x4>; 6] = core::array::from_fn(|i| pack(&|f| f.bodies[i]));
            let tool = pack(&|f| f.tool);
            let centre = ik.wrist_centre_in(&bodies);
            let lanes = ToolRates::of(
                model,
                &bodies,
                &tool,
                &centre,
                &F64x4::pack(&xd),
                &F64x4::pack(&xdd),
            )
            .lanes();
            for k in 0..4 {
                let (got, want) = (&lanes[k], &one[k]);
                assert_eq!(got.solved, want.solved, "round {round}, lane {k}");
                assert_eq!(got.solved, k != nan_lane, "round {round}, lane {k}");
                assert_eq!(bits(got.qd.as_slice()), bits(want.qd.as_slice()), "round {round}");
                assert_eq!(bits(got.qdd.as_slice()), bits(want.qdd.as_slice()), "round {round}");
                let (j_got, j_want) = (got.jacobian.as_slice(), want.jacobian.as_slice());
                assert_eq!(bits(j_got), bits(j_want), "round {round}, lane {k}");
                let jacobian = kin.jacobian(&q[k]);
                assert!((want.jacobian - jacobian).amax() < 1e-12, "round {round}, lane {k}");
                let measures = ik.measures(&q[k]);
                let far_from_singular =
                    [measures.sin_q5, measures.sin_elbow, measures.shoulder_distance]
                        .iter()
                        .all(|m| m.abs() > 0.1);
                if k == nan_lane || !far_from_singular {
                    continue;
                }
                regular += 1;
                let (qd, qdd) = kin.joint_rates(&q[k], &xd[k], &xdd[k]).unwrap();
                let scale = 1.0 + qd.amax().max(qdd.amax());
                assert!((want.qd - qd).amax() < 1e-9 * scale, "round {round}, lane {k}: qd");
                assert!((want.qdd - qdd).amax() < 1e-9 * scale, "round {round}, lane {k}: qdd");
            }
        }
        assert!(regular > 3_000, "{regular} regular lanes checked against the LU solve");
    }
}
