//! Kinematics helpers: an inverse-kinematics start for the path tests and
//! the analysis benchmark, and finite-difference checks of any
//! [`ToolKinematics`].

use crate::Rng;
use robodyn::kinematics::{SphericalWristIk, ToolKinematics};
use robodyn::nalgebra::{Isometry3, SMatrix, SVector, Vector3};

/// Of the inverse-kinematics solutions of `pose`, the one with the shoulder
/// and the wrist not flipped and the elbow below the line from the shoulder
/// (axis 2) to the wrist centre. Panics when there is none.
pub fn elbow_down_start(ik: &SphericalWristIk, pose: &Isometry3<f64>) -> SVector<f64, 6> {
    let solutions = ik.solve_all(pose).expect("the first pose is reachable");
    let kin = ik.kinematics();
    for (branch, q) in solutions.iter() {
        if branch.shoulder_flipped || branch.wrist_flipped {
            continue;
        }
        let frames = kin.frames(q);
        let shoulder = frames[1].translation.vector;
        let elbow = frames[2].translation.vector;
        // Body frame 5 sits on the wrist centre, where axes 4, 5, 6 meet.
        let wrist = frames[4].translation.vector;
        let d = wrist - shoulder;
        let on_line = shoulder + d * ((elbow - shoulder).dot(&d) / d.norm_squared());
        if elbow.z < on_line.z {
            return *q;
        }
    }
    panic!("no elbow-down solution among {solutions:?}");
}

/// `ToolKinematics` against finite differences of itself, on `states`
/// random configurations: the Jacobian against central differences of
/// `tool_pose` (the angular rows from `dR/dq R^T`), and `Jd qd` against
/// central differences of `J(q + qd t) qd` at `t = 0`. For the generic
/// kinematics and generated code alike.
pub fn check_tool_kinematics_by_differences<const N: usize, K: ToolKinematics<N>>(
    kinematics: &K,
    rng: &mut Rng,
    states: usize,
    what: &str,
) {
    let h = 1e-6;
    for _ in 0..states {
        let q = rng.angles::<N>();
        let qd = rng.vector::<N>(2.0);
        let jacobian = kinematics.tool_jacobian(&q);
        let numeric = numeric_jacobian(kinematics, &q);
        let error = (jacobian - numeric).amax();
        assert!(error < 1e-8, "{what}, q = {q}: J against differences, error {error:e}");
        let bias = kinematics.tool_bias_acceleration(&q, &qd);
        let numeric = (kinematics.tool_jacobian(&(q + qd * h)) * qd
            - kinematics.tool_jacobian(&(q - qd * h)) * qd)
            / (2.0 * h);
        let error = (bias - numeric).amax();
        assert!(
            error < 1e-7 * (1.0 + bias.amax()),
            "{what}: Jd qd against differences, error {error:e}"
        );
    }
}

/// The Jacobian by central differences of `tool_pose`: the position's
/// derivative and the angular velocity `vee(dR/dq R^T)`.
pub fn numeric_jacobian<const N: usize, K: ToolKinematics<N>>(
    kinematics: &K,
    q: &SVector<f64, N>,
) -> SMatrix<f64, 6, N> {
    let h = 1e-6;
    let rotation = |pose: &Isometry3<f64>| pose.rotation.to_rotation_matrix().into_inner();
    let r = rotation(&kinematics.tool_pose(q));
    let mut j = SMatrix::<f64, 6, N>::zeros();
    for i in 0..N {
        let (mut plus, mut minus) = (*q, *q);
        plus[i] += h;
        minus[i] -= h;
        let (tp, tm) = (kinematics.tool_pose(&plus), kinematics.tool_pose(&minus));
        let dp = (tp.translation.vector - tm.translation.vector) / (2.0 * h);
        let m = (rotation(&tp) - rotation(&tm)) / (2.0 * h) * r.transpose();
        let w =
            Vector3::new(m[(2, 1)] - m[(1, 2)], m[(0, 2)] - m[(2, 0)], m[(1, 0)] - m[(0, 1)]) * 0.5;
        for k in 0..3 {
            j[(k, i)] = dp[k];
            j[(k + 3, i)] = w[k];
        }
    }
    j
}
