//! Forward kinematics against hand computation, and the two D-H conventions.

mod support;

use core::f64::consts::{FRAC_PI_2, PI};
use robodyn::kinematics::Kinematics;
use robodyn::model::{Convention, Pose};
use robodyn::nalgebra::{Matrix3, SVector, Vector2, Vector3};
use robodyn_testkit::Rng;
use support::kinematics::*;
use support::*;

const TOL: f64 = 1e-12;

#[test]
fn planar_two_link_matches_hand_computation() {
    let joints = [revolute(1.0, 0.0, 0.0, 0.0), revolute(0.5, 0.0, 0.0, 0.0)];
    let kin = standard(&joints);
    for q in [[0.0, 0.0], [FRAC_PI_2, -FRAC_PI_2], [0.3, 0.9], [-2.0, 2.5]] {
        let t = kin.forward(&Vector2::new(q[0], q[1]));
        let (q1, q12) = (q[0], q[0] + q[1]);
        let expected = Vector3::new(q1.cos() + 0.5 * q12.cos(), q1.sin() + 0.5 * q12.sin(), 0.0);
        assert!((position(&t) - expected).amax() < TOL, "q = {q:?}: {}", position(&t));
        let rz = Matrix3::new(q12.cos(), -q12.sin(), 0.0, q12.sin(), q12.cos(), 0.0, 0.0, 0.0, 1.0);
        assert!((rotation(&t) - rz).amax() < TOL);
    }
}

#[test]
fn planar_two_link_frames_are_the_joint_frames() {
    let joints = [revolute(1.0, 0.0, 0.0, 0.0), revolute(0.5, 0.0, 0.0, 0.0)];
    let kin = standard(&joints);
    // Body frame i is where joint i acts: joint 2's axis passes through the
    // end of link 1.
    let frames = kin.frames(&Vector2::new(FRAC_PI_2, 0.3));
    assert!(position(&frames[0]).amax() < TOL);
    assert!((position(&frames[1]) - Vector3::new(0.0, 1.0, 0.0)).amax() < TOL);
}

#[test]
fn seed_arm_at_zero_by_hand() {
    // Frames by hand: x1..x3 along x0; frame 3 has z3 = -z0, so d4 = 271 mm
    // and d6 = 97 mm go down; the tool points down: R = diag(1, -1, -1).
    let kin = standard(&seed_joints());
    let t = kin.forward(&SVector::zeros());
    assert!((position(&t) - Vector3::new(0.63, 0.0, -0.368)).amax() < TOL, "{}", position(&t));
    assert!((rotation(&t) - Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0))).amax() < TOL);
    // Joint 1 turns everything about z0.
    let t = kin.forward(&SVector::<f64, 6>::new(FRAC_PI_2, 0.0, 0.0, 0.0, 0.0, 0.0));
    assert!((position(&t) - Vector3::new(0.0, 0.63, -0.368)).amax() < TOL);
}

#[test]
fn puma_at_zero_by_hand() {
    // x along the arm: a2 + a3 = 0.4521, shoulder offset d3 along -y, d1 + d4 up.
    let kin = standard(&puma_joints());
    let t = kin.forward(&SVector::zeros());
    let expected = Vector3::new(0.4318 + 0.0203, -0.15005, 0.67183 + 0.4318);
    assert!((position(&t) - expected).amax() < TOL, "{}", position(&t));
    assert!((rotation(&t) - Matrix3::identity()).amax() < TOL);
}

#[test]
fn offsets_base_and_tool_are_applied() {
    // One revolute joint with an offset, one prismatic joint sliding up.
    let joints = [revolute(0.2, 0.0, 0.1, FRAC_PI_2), prismatic(0.0, 0.0, 0.0, 0.05)];
    let base = Pose { xyz: [1.0, 2.0, 3.0], rpy: [0.0, 0.0, PI] };
    let tool = Pose { xyz: [0.0, 0.0, 0.01], rpy: [0.0, 0.0, 0.0] };
    let kin = build(Convention::Standard, &joints, &base, &tool);
    let t = kin.forward(&Vector2::new(0.0, 0.3));
    // In the base: theta1 = pi/2 puts a1 along y: (0, 0.2, 0.1); joint 2
    // slides 0.3 + 0.05 up, the tool 0.01 more. The base turns x, y around.
    let expected = Vector3::new(1.0, 2.0 - 0.2, 3.0 + 0.1 + 0.35 + 0.01);
    assert!((position(&t) - expected).amax() < TOL, "{}", position(&t));
}

#[test]
fn standard_and_modified_tables_give_the_same_tool_pose() {
    let mut rng = Rng::new(11);
    for case in 0..20 {
        // A random 6-joint arm, joint 3 prismatic, last a and alpha non-zero.
        let mut joints = [revolute(0.0, 0.0, 0.0, 0.0); 6];
        for (i, j) in joints.iter_mut().enumerate() {
            let (a, alpha, d, offset) = (
                rng.uniform(-0.5, 0.5),
                rng.angles::<1>()[0],
                rng.uniform(-0.5, 0.5),
                rng.uniform(-1.0, 1.0),
            );
            *j = if i == 2 {
                prismatic(a, alpha, rng.uniform(-PI, PI), offset)
            } else {
                revolute(a, alpha, d, offset)
            };
        }
        let tool_xyz = [rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)];
        let tool_roll = rng.uniform(-PI, PI);
        let base = Pose { xyz: [0.1, -0.2, 0.3], rpy: [0.2, -0.4, 1.1] };
        let std_tool = Pose { xyz: tool_xyz, rpy: [tool_roll, 0.0, 0.0] };
        let standard = build(Convention::Standard, &joints, &base, &std_tool);
        let (modified_joints, modified_tool) = to_modified(&joints, tool_xyz, tool_roll);
        let modified = build(Convention::Modified, &modified_joints, &base, &modified_tool);
        for _ in 0..10 {
            let q = rng.angles::<6>();
            let a = standard.forward(&q);
            let b = modified.forward(&q);
            assert!(pose_error(&a, &b) < 1e-12, "case {case}: {a} vs {b}");
        }
    }
}

#[test]
fn seed_arm_in_modified_convention_matches_by_hand() {
    let (joints, tool) = to_modified(&seed_joints(), [0.0; 3], 0.0);
    let kin = build(Convention::Modified, &joints, &Pose::IDENTITY, &tool);
    let t = kin.forward(&SVector::zeros());
    assert!((position(&t) - Vector3::new(0.63, 0.0, -0.368)).amax() < TOL);
}

#[test]
fn from_robot_matches_the_hand_built_chain() {
    let joints = puma_joints();
    let base = Pose { xyz: [0.0, 0.0, 0.5], rpy: [0.0, 0.0, 0.3] };
    let tool = Pose { xyz: [0.0, 0.0, 0.1], rpy: [0.0, 0.0, 0.0] };
    let robot = robodyn::Robot {
        name: "puma560".into(),
        description: None,
        convention: Convention::Standard,
        gravity: [0.0, 0.0, -9.81],
        base,
        joints: joints.to_vec(),
        joint_names: (1..=6).map(|i| format!("joint{i}")).collect(),
        tool,
        payload: Default::default(),
    };
    let from_robot = Kinematics::<6>::from_robot(&robot).unwrap();
    let by_hand = build(Convention::Standard, &joints, &base, &tool);
    let q = SVector::<f64, 6>::new(0.1, -0.5, 0.7, 1.2, -0.3, 2.0);
    assert!(pose_error(&from_robot.forward(&q), &by_hand.forward(&q)) < TOL);
    let wrong = Kinematics::<5>::from_robot(&robot).unwrap_err();
    assert_eq!((wrong.expected, wrong.found), (5, 6));
}
