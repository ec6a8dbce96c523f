//! The geometric Jacobian and its time derivative against finite differences
//! of forward kinematics, and the joint rates they give.

mod support;

use core::f64::consts::PI;
use robodyn::kinematics::{IkError, Kinematics, SphericalWristIk};
use robodyn::model::{Convention, Pose};
use robodyn::nalgebra::{SVector, Vector6};
use robodyn_testkit::{check_tool_kinematics_by_differences, numeric_jacobian, Rng};
use support::kinematics::*;
use support::*;

/// The robots the Jacobian is checked on: the seed arm, the PUMA, and a
/// random arm with two prismatic joints, in both conventions, with a base
/// and a tool.
fn robots() -> Vec<Kinematics<6>> {
    let mut rng = Rng::new(5);
    let mut random = [revolute(0.0, 0.0, 0.0, 0.0); 6];
    for (i, j) in random.iter_mut().enumerate() {
        let (a, alpha, x, offset) = (
            rng.uniform(-0.4, 0.4),
            rng.uniform(-PI, PI),
            rng.uniform(-0.4, 0.4),
            rng.uniform(-1.0, 1.0),
        );
        *j = if i == 1 || i == 4 {
            prismatic(a, alpha, x, offset)
        } else {
            revolute(a, alpha, x, offset)
        };
    }
    let base = Pose { xyz: [0.3, -0.1, 0.5], rpy: [0.3, 0.2, -0.7] };
    let tool = Pose { xyz: [0.02, -0.03, 0.15], rpy: [0.4, 0.0, 0.0] };
    let mut out = Vec::new();
    for joints in [seed_joints(), puma_joints(), random] {
        out.push(build(Convention::Standard, &joints, &base, &tool));
        let (m, t) = to_modified(&joints, tool.xyz, tool.rpy[0]);
        out.push(build(Convention::Modified, &m, &base, &t));
    }
    out
}

#[test]
fn jacobian_matches_finite_differences_of_forward_kinematics() {
    let mut rng = Rng::new(21);
    for (n, kin) in robots().iter().enumerate() {
        for _ in 0..25 {
            let q = rng.angles::<6>();
            let analytic = kin.jacobian(&q);
            let numeric = numeric_jacobian(kin, &q);
            let error = (analytic - numeric).amax();
            assert!(error < 1e-8, "robot {n}, q = {q}: error {error}\n{analytic}{numeric}");
        }
    }
}

#[test]
fn tool_kinematics_trait_matches_finite_differences() {
    let mut rng = Rng::new(23);
    for (n, kin) in robots().iter().enumerate() {
        check_tool_kinematics_by_differences(kin, &mut rng, 25, &format!("robot {n}"));
    }
}

#[test]
fn jacobian_rows_are_linear_then_angular() {
    // A single revolute joint about z with a 1 m link: the tool moves along
    // +y at q = 0 and turns about +z.
    let kin = standard(&[revolute(1.0, 0.0, 0.0, 0.0)]);
    let j = kin.jacobian(&SVector::<f64, 1>::zeros());
    assert_eq!(j.column(0).into_owned(), Vector6::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0));
    // A prismatic joint: linear only.
    let kin = standard(&[prismatic(0.0, 0.0, 0.0, 0.0)]);
    let j = kin.jacobian(&SVector::<f64, 1>::zeros());
    assert_eq!(j.column(0).into_owned(), Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0));
}

#[test]
fn jacobian_dot_matches_finite_differences_along_the_motion() {
    let mut rng = Rng::new(22);
    let h = 1e-6;
    for (n, kin) in robots().iter().enumerate() {
        for _ in 0..25 {
            let q = rng.angles::<6>();
            let qd = rng.vector::<6>(2.0);
            let (j, jd) = kin.jacobian_and_dot(&q, &qd);
            assert_eq!(j, kin.jacobian(&q));
            assert_eq!(jd, kin.jacobian_dot(&q, &qd));
            let numeric = (kin.jacobian(&(q + qd * h)) - kin.jacobian(&(q - qd * h))) / (2.0 * h);
            let error = (jd - numeric).amax();
            assert!(error < 1e-7, "robot {n}: error {error}\n{jd}{numeric}");
        }
    }
}

#[test]
fn tool_acceleration_is_the_derivative_of_the_tool_velocity() {
    // q(t) = q0 + qd t + qdd t²/2: d/dt (J(q) q') at 0 = J qdd + Jd qd, and
    // its linear part is the second derivative of the tool position.
    let mut rng = Rng::new(23);
    let h = 1e-5;
    for (n, kin) in robots().iter().enumerate() {
        let q0 = rng.angles::<6>();
        let qd = rng.vector::<6>(1.5);
        let qdd = rng.vector::<6>(3.0);
        let q_at = |t: f64| q0 + qd * t + qdd * (t * t / 2.0);
        let v_at = |t: f64| kin.tool_velocity(&q_at(t), &(qd + qdd * t));
        let numeric = (v_at(h) - v_at(-h)) / (2.0 * h);
        let analytic = kin.tool_acceleration(&q0, &qd, &qdd);
        assert!((analytic - numeric).amax() < 1e-6, "robot {n}: {analytic} vs {numeric}");
        let p = |t: f64| position(&kin.forward(&q_at(t)));
        let hp = 1e-4;
        let second = (p(hp) - 2.0 * p(0.0) + p(-hp)) / (hp * hp);
        let linear = analytic.fixed_rows::<3>(0).into_owned();
        assert!((linear - second).amax() < 1e-5, "robot {n}: {linear} vs {second}");
    }
}

#[test]
fn joint_rates_invert_the_jacobian() {
    let mut rng = Rng::new(24);
    for kin in [standard(&seed_joints()), standard(&puma_joints())] {
        let mut checked = 0;
        while checked < 30 {
            let q = rng.angles::<6>();
            let qd = rng.vector::<6>(1.0);
            let qdd = rng.vector::<6>(2.0);
            let (j, jd) = kin.jacobian_and_dot(&q, &qd);
            let xd = j * qd;
            let xdd = j * qdd + jd * qd;
            let Ok((qd2, qdd2)) = kin.joint_rates(&q, &xd, &xdd) else {
                continue; // a random near-singular configuration
            };
            assert!((qd2 - qd).amax() < 1e-8, "{qd2} vs {qd}");
            assert!((qdd2 - qdd).amax() < 1e-7, "{qdd2} vs {qdd}");
            assert!((kin.joint_velocity(&q, &xd).unwrap() - qd).amax() < 1e-8);
            checked += 1;
        }
    }
}

fn assert_finite(v: &SVector<f64, 6>) {
    assert!(v.iter().all(|x| x.is_finite()), "{v}");
}

#[test]
fn wrist_singularity_is_an_error_not_nan() {
    let kin = standard(&seed_joints());
    let ik = SphericalWristIk::new(&kin).unwrap();
    let q = SVector::<f64, 6>::new(0.3, 0.4, -0.2, 0.7, 0.0, -0.5);
    let xd = Vector6::new(0.1, 0.0, 0.0, 0.0, 0.0, 0.0);
    match kin.joint_velocity(&q, &xd) {
        Err(IkError::SingularJacobian { smallest_singular_value, condition }) => {
            assert!(smallest_singular_value < 1e-12, "{smallest_singular_value}");
            assert!(!condition.is_nan() && condition > 1e10, "{condition}");
        }
        other => panic!("expected a singular Jacobian, got {other:?}"),
    }
    match ik.joint_velocity(&q, &xd) {
        Err(e @ IkError::WristSingularity { sin_q5 }) => {
            assert!(sin_q5.abs() < 1e-12);
            assert!(e.is_singularity() && !e.is_unreachable());
            assert!(e.to_string().contains("wrist singularity"), "{e}");
        }
        other => panic!("expected the wrist singularity, got {other:?}"),
    }
    assert!(matches!(ik.joint_rates(&q, &xd, &xd), Err(IkError::WristSingularity { .. })));
    // Close to, but not at, the singularity: finite rates.
    let near = SVector::<f64, 6>::new(0.3, 0.4, -0.2, 0.7, 1e-3, -0.5);
    assert_finite(&ik.joint_velocity(&near, &xd).unwrap());
}

#[test]
fn elbow_singularity_is_an_error_not_nan() {
    let kin = standard(&seed_joints());
    let ik = SphericalWristIk::new(&kin).unwrap();
    // Fully stretched: the forearm (axis 3 to the wrist centre, a3 = 115 mm
    // along x3 and d4 = 271 mm along z3) in line with the upper arm.
    let q3 = (0.271f64).atan2(0.115);
    let q = SVector::<f64, 6>::new(0.2, -0.6, q3, 0.4, 0.9, 0.1);
    let frames = kin.frames(&q);
    let (o2, z2) = (position(&frames[1]), rotation(&frames[1]).column(2).into_owned());
    let r = position(&frames[4]) - o2; // the wrist centre from the shoulder (axis 2)
    let in_plane = (r - z2 * z2.dot(&r)).norm();
    assert!((in_plane - 0.385 - 0.115f64.hypot(0.271)).abs() < 1e-12, "{in_plane}");
    assert!((ik.reach() - in_plane).abs() < 1e-12);
    let xd = Vector6::new(0.0, 0.0, 0.1, 0.0, 0.0, 0.0);
    match ik.joint_velocity(&q, &xd) {
        Err(IkError::ElbowSingularity { sin_elbow, stretched: true }) => {
            assert!(sin_elbow.abs() < 1e-12)
        }
        other => panic!("expected the elbow singularity, got {other:?}"),
    }
    assert!(matches!(kin.joint_velocity(&q, &xd), Err(IkError::SingularJacobian { .. })));
}

#[test]
fn shoulder_singularity_is_an_error_not_nan() {
    let kin = standard(&seed_joints());
    let ik = SphericalWristIk::new(&kin).unwrap();
    // Put the wrist centre on axis 1 (the seed arm has no shoulder offset
    // along axis 2): bisect q2 for a wrist centre at x = 0.
    let wrist_x = |q2: f64| {
        let q = SVector::<f64, 6>::new(0.0, q2, 1.0, 0.3, 0.8, 0.2);
        position(&kin.frames(&q)[4]).x
    };
    let (mut lo, mut hi) = (0.5, 2.5);
    assert!(wrist_x(lo) * wrist_x(hi) < 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if wrist_x(lo) * wrist_x(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let q = SVector::<f64, 6>::new(0.0, lo, 1.0, 0.3, 0.8, 0.2);
    let xd = Vector6::new(0.0, 0.1, 0.0, 0.0, 0.0, 0.0);
    assert!(
        matches!(ik.joint_velocity(&q, &xd), Err(IkError::ShoulderSingularity { .. })),
        "{:?}",
        ik.joint_velocity(&q, &xd)
    );
    assert!(matches!(kin.joint_velocity(&q, &xd), Err(IkError::SingularJacobian { .. })));
    // IK there is still finite and exact.
    let target = kin.forward(&q);
    for (_, s) in ik.solve_all(&target).unwrap().iter() {
        assert_finite(s);
        assert!(pose_error(&kin.forward(s), &target) < 1e-9);
    }
    let near = ik.solve_near(&target, &q).unwrap();
    assert!((near - q).amax() < 1e-9, "{near} vs {q}");
}

#[test]
fn non_finite_input_is_an_error() {
    let kin = standard(&seed_joints());
    let q = SVector::<f64, 6>::new(0.3, 0.4, -0.2, 0.7, 0.5, -0.5);
    let mut bad = Vector6::zeros();
    bad[2] = f64::NAN;
    assert_eq!(kin.joint_velocity(&q, &bad), Err(IkError::NonFinite));
    assert_eq!(kin.joint_rates(&q, &Vector6::zeros(), &bad), Err(IkError::NonFinite));
}

#[test]
fn singularity_tolerance_is_configurable() {
    let kin = standard(&seed_joints()).with_singularity_tolerance(0.5);
    let q = SVector::<f64, 6>::new(0.3, 0.4, -0.2, 0.7, 0.2, -0.5);
    let xd = Vector6::new(0.1, 0.0, 0.0, 0.0, 0.0, 0.0);
    assert!(matches!(kin.joint_velocity(&q, &xd), Err(IkError::SingularJacobian { .. })));
    let ik =
        SphericalWristIk::new(&standard(&seed_joints())).unwrap().with_singularity_tolerance(0.25);
    assert!(matches!(ik.joint_velocity(&q, &xd), Err(IkError::WristSingularity { .. })));
}
