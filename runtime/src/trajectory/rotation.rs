//! Single-axis rotation (paper eqs. 9-14): the axis and angle of a rotation
//! matrix, and Rodrigues' formula back.

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

/// The cross-product matrix `[v]×`, with `[v]× x = v × x`.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Rodrigues' formula: the rotation by `angle` (rad) about the unit `axis`,
/// `I + sin θ [k]× + (1 - cos θ) [k]×²` (with `1 - cos θ = 2 sin²(θ/2)`,
/// accurate for small angles). Orthonormal to rounding for any finite angle.
pub fn rodrigues(axis: &Unit<Vector3<f64>>, angle: f64) -> Rotation3<f64> {
    let k = skew(axis.as_ref());
    let (s, _) = libm::sincos(angle);
    let h = libm::sin(0.5 * angle);
    Rotation3::from_matrix_unchecked(Matrix3::identity() + k * s + k * k * (2.0 * h * h))
}

/// Axis `k` and angle `alpha` in `[0, pi]` of the rotation matrix `q`, so
/// that `rodrigues(k, alpha) = q` (paper eqs. 10-11).
///
/// - The angle is `atan2(|w|/2, (trace - 1)/2)` with `w = (q32 - q23,
///   q13 - q31, q21 - q12) = 2 sin(alpha) k`: the same angle as the paper's
///   `acos((trace - 1)/2)`, but accurate everywhere. `acos` cannot resolve
///   angles within about 1e-8 rad of 0 or pi (its argument rounds to ±1
///   there), so it would put the end of a motion 1e-8 off.
/// - Up to `pi/2` the axis is `w / |w|` (eq. 11, normalised instead of divided
///   by `2 sin(alpha)`, which is the same up to rounding and stays unit length
///   for tiny angles).
/// - Above `pi/2`, where `w` shrinks to nothing (at pi it vanishes), the axis
///   comes from the symmetric part, `(q + qᵀ)/2 - cos(alpha) I =
///   (1 - cos(alpha)) k kᵀ`: its column with the largest diagonal entry,
///   normalised, with the sign that makes `k · w >= 0`. At exactly pi both
///   signs give the same rotation.
/// - No rotation (`w = 0`, trace 3): angle 0, axis z (any axis would do).
pub fn axis_angle(q: &Matrix3<f64>) -> (Unit<Vector3<f64>>, f64) {
    let w = Vector3::new(q[(2, 1)] - q[(1, 2)], q[(0, 2)] - q[(2, 0)], q[(1, 0)] - q[(0, 1)]);
    let two_sin = w.norm();
    let two_cos = q.trace() - 1.0;
    let angle = libm::atan2(two_sin, two_cos);
    if two_cos >= 0.0 {
        if two_sin > 0.0 {
            return (Unit::new_unchecked(w / two_sin), angle);
        }
        return (Vector3::z_axis(), 0.0);
    }
    let cos = 0.5 * two_cos;
    let b = (q + q.transpose()) * 0.5 - Matrix3::identity() * cos;
    // The column of the largest diagonal entry, the first of equals.
    let mut largest = (b.m11, b.column(0));
    for (&diagonal, column) in b.diagonal().iter().zip(b.column_iter()).skip(1) {
        if diagonal > largest.0 {
            largest = (diagonal, column);
        }
    }
    let col: Vector3<f64> = largest.1.into_owned();
    let n = col.norm();
    if !(n > 0.0 && n.is_finite()) {
        // not reachable for a rotation matrix (the largest diagonal entry of
        // k kᵀ is at least 1/3); keep a defined answer for anything else
        return (Vector3::z_axis(), angle);
    }
    let mut k = col / n;
    if k.dot(&w) < 0.0 {
        k = -k;
    }
    (Unit::new_unchecked(k), angle)
}
