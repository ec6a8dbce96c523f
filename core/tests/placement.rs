//! Placements (any joint frame) and placed joints: a rotation read back as
//! `Rz(gamma) Rx(alpha) Rz(beta)` is the same rotation, right angles stay
//! exact, and a robot of placed joints has the dynamics of the D-H robot
//! whose frames they are.

use robodyn_core::body::{axis_alignment, Placement};
use robodyn_core::model::{Convention, Joint, Pose};
use robodyn_core::nalgebra::{Rotation3, SVector, Vector3};
use robodyn_core::{Dynamics, NewtonEuler, Transform};
use robodyn_testkit::{assert_close, Rng};
use std::f64::consts::FRAC_PI_2;

#[test]
fn a_placement_is_the_rotation_it_was_read_from() {
    let mut rng = Rng::new(31);
    for _ in 0..2000 {
        let r = rng.rotation();
        let t = Transform { rotation: *r.matrix(), translation: Vector3::new(0.1, -0.2, 0.3) };
        let p = Placement::from_transform(&t);
        assert_close(&p.rotation(), r.matrix(), 1e-14, "rotation");
        assert_eq!(p.origin, [0.1, -0.2, 0.3]);
    }
    // Rotations about z alone, and flipped ones, keep the axis on z.
    for angle in [0.0, 0.4, -2.0, FRAC_PI_2] {
        for flip in [0.0, std::f64::consts::PI] {
            let r = Rotation3::from_euler_angles(flip, 0.0, angle);
            let t = Transform { rotation: *r.matrix(), translation: Vector3::zeros() };
            assert_close(&Placement::from_transform(&t).rotation(), r.matrix(), 1e-15, "z");
        }
    }
}

#[test]
fn right_angles_are_exact_and_dh_steps_have_no_gamma() {
    for alpha in [FRAC_PI_2, -FRAC_PI_2, 0.0, std::f64::consts::PI, 0.3] {
        let dh = Placement::dh(0.2, alpha, 0.1);
        assert!(!dh.turns_gamma());
        let back = Placement::from_transform(&Transform {
            rotation: dh.rotation(),
            translation: Vector3::from(dh.origin),
        });
        assert!(!back.turns_gamma(), "alpha {alpha}: {back:?}");
        assert_eq!((back.cos_alpha, back.sin_alpha), (dh.cos_alpha, dh.sin_alpha));
        assert_eq!((back.cos_beta, back.sin_beta), (1.0, 0.0));
    }
    // An axis along y or -x aligns by a signed permutation.
    for axis in [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 0.0, 1.0]] {
        let a = axis_alignment(axis);
        assert!(a.iter().all(|x| [0.0, 1.0, -1.0].contains(x)), "{a}");
        assert_eq!(a * Vector3::z(), Vector3::from(axis));
        assert_close(
            &(a.transpose() * a),
            &robodyn_core::nalgebra::Matrix3::identity(),
            0.0,
            "orthogonal",
        );
    }
    let tilted = [0.6, 0.0, 0.8];
    assert_close(&(axis_alignment(tilted) * Vector3::z()), &Vector3::from(tilted), 1e-15, "tilted");
}

/// A modified D-H table's joints as placed joints: joint i's origin is
/// `Rx(alpha_i) Tx(a_i) Rz(theta_i) Tz(d_i)` at q = 0 without the motion, its
/// axis z.
fn placed(joints: &[Joint]) -> Vec<Joint> {
    joints
        .iter()
        .map(|j| {
            let fixed = match j.joint_type {
                robodyn_core::JointType::Revolute => Placement::dh(j.a, j.alpha, j.d),
                robodyn_core::JointType::Prismatic => Placement::dh(j.a, j.alpha, 0.0),
            };
            let r = Rotation3::from_matrix_unchecked(fixed.rotation());
            let (roll, pitch, yaw) = r.euler_angles();
            let mut p = *j;
            p.origin = Pose { xyz: fixed.origin, rpy: [roll, pitch, yaw] };
            if j.joint_type == robodyn_core::JointType::Prismatic {
                // The fixed joint angle turns the frame about the axis.
                let turn = Rotation3::from_euler_angles(0.0, 0.0, j.theta);
                let (roll, pitch, yaw) = (r * turn).euler_angles();
                p.origin.rpy = [roll, pitch, yaw];
            }
            p
        })
        .collect()
}

#[test]
fn placed_joints_have_the_dynamics_of_their_dh_table() {
    let mut rng = Rng::new(32);
    for prismatic in [false, true] {
        let joints = rng.joints::<6>(prismatic);
        let robot = |convention: Convention, joints: Vec<Joint>| robodyn_core::Robot {
            name: "arm".into(),
            description: None,
            convention,
            gravity: [0.1, -0.2, -9.81],
            base: Pose { xyz: [0.0, 0.1, 0.2], rpy: [0.1, 0.2, 0.3] },
            joints,
            joint_names: (0..6).map(|i| format!("j{i}")).collect(),
            tool: Pose { xyz: [0.01, 0.02, 0.1], rpy: [0.0, 0.3, 0.0] },
            payload: Default::default(),
        };
        let dh = NewtonEuler::<6>::new(&robot(Convention::Modified, joints.to_vec())).unwrap();
        let placed = NewtonEuler::<6>::new(&robot(Convention::Placed, placed(&joints))).unwrap();
        for _ in 0..50 {
            let q: SVector<f64, 6> = rng.vector(3.0);
            let qd: SVector<f64, 6> = rng.vector(2.0);
            let qdd: SVector<f64, 6> = rng.vector(5.0);
            assert_close(
                &placed.inverse_dynamics(&q, &qd, &qdd),
                &dh.inverse_dynamics(&q, &qd, &qdd),
                1e-12,
                "tau",
            );
            assert_close(&placed.mass_matrix(&q), &dh.mass_matrix(&q), 1e-12, "M");
            assert_close(&placed.gravity(&q), &dh.gravity(&q), 1e-12, "G");
        }
    }
}
