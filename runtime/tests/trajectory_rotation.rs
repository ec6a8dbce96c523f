//! Axis-angle extraction and Rodrigues' formula, including the angles where
//! the paper's formula divides by zero (0 and pi) and their neighbourhoods.

mod support;

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use robodyn::trajectory::{axis_angle, rodrigues, skew};
use robodyn_testkit::Rng;
use std::f64::consts::PI;
use support::{max_abs, orthonormality_error};

#[test]
fn rodrigues_matches_nalgebra_and_is_orthonormal() {
    let mut rng = Rng::new(5);
    for _ in 0..500 {
        let k = rng.unit_vector();
        let a = rng.uniform(-7.0, 7.0);
        let r = rodrigues(&k, a);
        let n = Rotation3::from_axis_angle(&k, a);
        assert!(max_abs(&(r.matrix() - n.matrix())) <= 1e-14);
        assert!(orthonormality_error(&r) <= 1e-14);
        // k is the fixed axis
        assert!((r * k.into_inner() - k.into_inner()).norm() <= 1e-14);
    }
    assert_eq!(
        skew(&Vector3::new(1.0, 2.0, 3.0)) * Vector3::new(4.0, 5.0, 6.0),
        Vector3::new(-3.0, 6.0, -3.0)
    );
}

fn check_round_trip(q: &Rotation3<f64>, tol: f64) {
    let (k, a) = axis_angle(q.matrix());
    assert!((k.norm() - 1.0).abs() <= 1e-15);
    assert!((0.0..=PI).contains(&a), "angle {a}");
    let back = rodrigues(&k, a);
    let err = max_abs(&(back.matrix() - q.matrix()));
    assert!(err <= tol, "round trip error {err} at angle {a}");
}

#[test]
fn axis_angle_round_trips_random_rotations() {
    let mut rng = Rng::new(17);
    for _ in 0..2000 {
        check_round_trip(&rng.rotation(), 1e-14);
    }
    // recovers axis and angle (angles in (0, pi))
    for _ in 0..500 {
        let k = rng.unit_vector();
        let a = rng.uniform(1e-6, PI - 1e-6);
        let (k2, a2) = axis_angle(Rotation3::from_axis_angle(&k, a).matrix());
        assert!((a2 - a).abs() <= 1e-14, "{a} -> {a2}");
        assert!((k2.into_inner() - k.into_inner()).norm() <= 1e-8, "{k:?} -> {k2:?} at {a}");
    }
}

#[test]
fn axis_angle_at_and_near_zero_and_pi() {
    let mut rng = Rng::new(23);
    // no rotation: angle 0 exactly, some unit axis
    let (k, a) = axis_angle(&Matrix3::identity());
    assert_eq!(a, 0.0);
    assert!((k.norm() - 1.0).abs() < 1e-15);
    // exactly pi about the axes and diagonals (skew part exactly zero)
    for axis in [
        Vector3::x(),
        Vector3::y(),
        Vector3::z(),
        Vector3::new(1.0, 1.0, 0.0),
        Vector3::new(1.0, -2.0, 3.0),
    ] {
        let k = Unit::new_normalize(axis);
        let q = Rotation3::from_matrix_unchecked(
            Matrix3::identity() * -1.0 + k.into_inner() * k.into_inner().transpose() * 2.0,
        );
        let (k2, a2) = axis_angle(q.matrix());
        assert!((a2 - PI).abs() <= 1e-15);
        assert!(k2.into_inner().cross(&k).norm() <= 1e-15, "axis {k:?} -> {k2:?}");
        check_round_trip(&q, 1e-15);
    }
    let diag =
        Rotation3::from_matrix_unchecked(Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0)));
    let (k, a) = axis_angle(diag.matrix());
    assert_eq!(a, PI);
    assert_eq!(k.into_inner().x.abs(), 1.0);
    // within 1e-9 .. 1e-5 of pi and of 0, random axes: the acos formula
    // would be 1e-8 off here
    for d in [1e-12, 1e-9, 1e-7, 1e-5] {
        for _ in 0..50 {
            let k = rng.unit_vector();
            for a in [PI - d, d] {
                let q = Rotation3::from_axis_angle(&k, a);
                let (k2, a2) = axis_angle(q.matrix());
                assert!((a2 - a).abs() <= 2e-15, "{a} -> {a2}");
                check_round_trip(&q, 1e-14);
                if a > 1.0 {
                    assert!((k2.into_inner() - k.into_inner()).norm() <= 1e-6, "sign of the axis");
                }
            }
        }
    }
}
