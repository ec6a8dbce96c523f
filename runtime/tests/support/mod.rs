//! Support shared by the runtime's integration tests: pose and rotation
//! helpers and the test robots (`kinematics`: bare D-H tables; `analysis`:
//! with inertial data and the dynamics). The random-number generator, the
//! closeness rule and random payloads are robodyn-testkit's.
//!
//! Each test file includes it with `mod support;` and so compiles its own
//! copy, using only part of it: hence `dead_code` is allowed here.
#![allow(dead_code)]

pub mod analysis;
pub mod kinematics;

use core::f64::consts::PI;
use robodyn::nalgebra::{
    Isometry3, Matrix3, Rotation3, SVector, Translation3, UnitQuaternion, Vector3, Vector6,
};

/// A pose from a position and roll-pitch-yaw.
pub fn pose(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(Vector3::from(xyz)),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

pub fn rotation(pose: &Isometry3<f64>) -> Matrix3<f64> {
    pose.rotation.to_rotation_matrix().into_inner()
}

pub fn position(pose: &Isometry3<f64>) -> Vector3<f64> {
    pose.translation.vector
}

/// Largest of the position error (m) and the rotation-matrix entry errors.
pub fn pose_error(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    let dp = (position(a) - position(b)).amax();
    let dr = (rotation(a) - rotation(b)).amax();
    dp.max(dr)
}

/// Largest `|a_i - b_i|` modulo 2 pi.
pub fn angle_distance<const N: usize>(a: &SVector<f64, N>, b: &SVector<f64, N>) -> f64 {
    a.iter()
        .zip(b.iter())
        .map(|(x, y)| {
            let d = x - y;
            (d - 2.0 * PI * (d / (2.0 * PI)).round()).abs()
        })
        .fold(0.0, f64::max)
}

/// The twist `(v, w)`: linear rows first, then angular.
pub fn twist(v: &Vector3<f64>, w: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

pub fn max_abs(m: &Matrix3<f64>) -> f64 {
    m.iter().fold(0.0, |a: f64, x| a.max(x.abs()))
}

/// How far `r` is from a rotation: `|RᵀR - I|` and `|det R - 1|`.
pub fn orthonormality_error(r: &Rotation3<f64>) -> f64 {
    let m = r.matrix();
    max_abs(&(m.transpose() * m - Matrix3::identity())).max((m.determinant() - 1.0).abs())
}
