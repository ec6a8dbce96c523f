//! Support shared by the runtime's integration tests: one deterministic
//! random-number generator, pose and rotation helpers, and the test robots
//! (`kinematics`: bare D-H tables; `analysis`: with inertial data and the
//! dynamics).
//!
//! Each test file includes it with `mod support;` and so compiles its own
//! copy, using only part of it: hence `dead_code` is allowed here.
#![allow(dead_code)]

pub mod analysis;
pub mod kinematics;

use core::f64::consts::PI;
use robodyn::nalgebra::{
    Isometry3, Matrix3, Quaternion, Rotation3, SVector, Translation3, Unit, UnitQuaternion,
    Vector3, Vector6,
};

/// SplitMix64: deterministic, no dependency.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }

    /// Each component uniform in `[lo, hi)`.
    pub fn vector<const N: usize>(&mut self, lo: f64, hi: f64) -> SVector<f64, N> {
        SVector::<f64, N>::from_fn(|_, _| self.uniform(lo, hi))
    }

    /// Joint angles, each uniform in `[-pi, pi)`.
    pub fn angles<const N: usize>(&mut self) -> SVector<f64, N> {
        self.vector(-PI, PI)
    }

    /// A random direction (rejection-sampled from a shell of the unit ball).
    pub fn unit_vector(&mut self) -> Unit<Vector3<f64>> {
        loop {
            let v = self.vector::<3>(-1.0, 1.0);
            if v.norm() > 0.1 && v.norm() < 1.0 {
                return Unit::new_normalize(v);
            }
        }
    }

    /// A random rotation (a normalised random quaternion).
    pub fn rotation(&mut self) -> Rotation3<f64> {
        let q = Quaternion::new(
            self.uniform(-1.0, 1.0),
            self.uniform(-1.0, 1.0),
            self.uniform(-1.0, 1.0),
            self.uniform(-1.0, 1.0),
        );
        UnitQuaternion::from_quaternion(q).to_rotation_matrix()
    }
}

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
