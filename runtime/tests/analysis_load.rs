//! Loads at the tool: a payload is an extra rigid body, an external wrench
//! maps through `J^T` with the documented sign (virtual work), and the
//! one-pass tool state matches the kinematics module.

mod support;

use core::f64::consts::FRAC_PI_2;
use robodyn::analysis::{joint_torques, joint_torques_at, load_torques, Load, ToolState};
use robodyn::kinematics::Kinematics;
use robodyn::model::{Convention, Joint, JointType, Payload, Pose};
use robodyn::nalgebra::{SVector, Vector3};
use robodyn::NewtonEuler;
use support::analysis::*;

/// A prismatic-joint arm (a SCARA with its vertical axis), for the branches
/// the 6R arms miss.
fn scara_joints() -> [Joint; 4] {
    let mut joints = [
        revolute(0.35, 0.0, 0.4, link(3.0, [-0.15, 0.0, 0.0], inertia(0.01, 0.03, 0.03))),
        revolute(0.25, 0.0, 0.0, link(2.0, [-0.1, 0.01, 0.0], inertia(0.005, 0.012, 0.012))),
        revolute(0.0, 0.0, 0.0, link(1.0, [0.0, 0.0, -0.1], inertia(0.004, 0.004, 0.001))),
        revolute(0.0, 0.0, 0.05, link(0.3, [0.0, 0.0, 0.02], inertia(0.0003, 0.0003, 0.0002))),
    ];
    joints[2].joint_type = JointType::Prismatic;
    joints[2].theta = 0.3;
    joints[2].alpha = 0.0;
    joints
}

fn base() -> Pose {
    Pose { xyz: [0.2, -0.3, 0.532], rpy: [0.1, -0.2, 0.7] }
}

fn tool() -> Pose {
    Pose { xyz: [0.01, 0.02, 0.12], rpy: [0.3, -0.4, 0.5] }
}

/// `joint_torques` with `load = payload` against `NewtonEuler` with the
/// payload merged into the last link by `build_bodies`.
fn check_payload<const N: usize>(
    name: &str,
    convention: Convention,
    joints: &[Joint; N],
    tool: &Pose,
    rng: &mut Rng,
) {
    let plain = build(convention, joints, &base(), tool);
    for _ in 0..20 {
        let payload = rng.payload();
        let merged = build_with_payload(convention, joints, &base(), tool, &payload);
        let q = rng.angles::<N>();
        let qd = rng.vector::<N>(2.0);
        let qdd = rng.vector::<N>(5.0);
        let tau = joint_torques(
            &plain.dynamics,
            &plain.kinematics,
            &Load::payload(payload),
            &plain.gravity_world,
            &q,
            &qd,
            &qdd,
        );
        let expected = merged.dynamics.inverse_dynamics(&q, &qd, &qdd);
        let error = (tau - expected).amax();
        assert!(error < 1e-9, "{name}: {tau} vs {expected} (error {error:e})");
        // And the payload matters here (the test can fail).
        let bare = plain.dynamics.inverse_dynamics(&q, &qd, &qdd);
        assert!((bare - expected).amax() > 1e-3, "{name}: the payload changed nothing");
    }
}

use robodyn::Dynamics;
use robodyn_testkit::Rng;

#[test]
fn a_payload_is_the_last_link_made_heavier() {
    let mut rng = Rng::new(11);
    check_payload("seed", Convention::Standard, &seed_joints(), &tool(), &mut rng);
    check_payload("seed, no tool", Convention::Standard, &seed_joints(), &Pose::IDENTITY, &mut rng);
    check_payload(
        "puma560 (motors, friction)",
        Convention::Standard,
        &puma_joints(),
        &tool(),
        &mut rng,
    );
    let (panda, panda_tool) = panda_joints();
    check_payload("panda (modified D-H)", Convention::Modified, &panda, &panda_tool, &mut rng);
    check_payload("scara (prismatic)", Convention::Standard, &scara_joints(), &tool(), &mut rng);
    check_payload("scara modified", Convention::Modified, &scara_joints(), &tool(), &mut rng);
}

fn check_tool_state<const N: usize>(name: &str, kin: &Kinematics<N>, rng: &mut Rng) {
    for _ in 0..20 {
        let q = rng.angles::<N>();
        let qd = rng.vector::<N>(2.0);
        let qdd = rng.vector::<N>(5.0);
        let state = ToolState::new(kin, &q, &qd, &qdd);
        assert!((state.jacobian - kin.jacobian(&q)).amax() < 1e-12, "{name}: J");
        assert!((state.motion.twist - kin.tool_velocity(&q, &qd)).amax() < 1e-12, "{name}: twist");
        let acceleration = kin.tool_acceleration(&q, &qd, &qdd);
        assert!((state.motion.acceleration - acceleration).amax() < 1e-11, "{name}: acceleration");
        let rotation = kin.forward(&q).rotation.to_rotation_matrix();
        assert!((state.motion.rotation.matrix() - rotation.matrix()).amax() < 1e-12, "{name}: R");
    }
}

#[test]
fn the_one_pass_tool_state_matches_the_kinematics() {
    let mut rng = Rng::new(12);
    check_tool_state(
        "seed",
        &build(Convention::Standard, &seed_joints(), &base(), &tool()).kinematics,
        &mut rng,
    );
    let (panda, panda_tool) = panda_joints();
    check_tool_state(
        "panda",
        &build(Convention::Modified, &panda, &base(), &panda_tool).kinematics,
        &mut rng,
    );
    check_tool_state(
        "scara",
        &build(Convention::Standard, &scara_joints(), &base(), &tool()).kinematics,
        &mut rng,
    );
}

/// Robot plus a load minus the robot alone.
fn load_only<const N: usize>(arm: &Arm<N>, load: &Load, q: &SVector<f64, N>) -> SVector<f64, N> {
    let zero = SVector::<f64, N>::zeros();
    let with =
        joint_torques(&arm.dynamics, &arm.kinematics, load, &arm.gravity_world, q, &zero, &zero);
    let without = joint_torques(
        &arm.dynamics,
        &arm.kinematics,
        &Load::NONE,
        &arm.gravity_world,
        q,
        &zero,
        &zero,
    );
    with - without
}

#[test]
fn a_moment_about_the_last_axis_is_held_by_the_last_joint_with_the_opposite_sign() {
    // The seed arm's tool z axis is joint 6's axis (standard D-H, no tool
    // transform): a moment +n about tool z exerted ON the robot needs
    // tau_6 = -n from joint 6, whatever the configuration.
    let arm = build(Convention::Standard, &seed_joints(), &base(), &Pose::IDENTITY);
    let mut rng = Rng::new(13);
    for _ in 0..20 {
        let q = rng.angles::<6>();
        let n = rng.uniform(-20.0, 20.0);
        let tau = load_only(&arm, &Load::NONE.with_tool_moment(Vector3::new(0.0, 0.0, n)), &q);
        assert!((tau[5] + n).abs() < 1e-12, "tau_6 = {} for a moment {n}", tau[5]);
        // The other joints see it through their own axes: -z_i . (R n)
        let axis = arm.kinematics.forward(&q).rotation * Vector3::z();
        let j = arm.kinematics.jacobian(&q);
        for i in 0..6 {
            let z_i = Vector3::new(j[(3, i)], j[(4, i)], j[(5, i)]);
            assert!((tau[i] + n * z_i.dot(&axis)).abs() < 1e-12);
        }
    }
}

#[test]
fn an_external_wrench_does_virtual_work_tau_dq_equals_minus_w_dx() {
    // tau_load = -J^T w: the joints supply less by the wrench's virtual work,
    // -tau_load . dq = w . dx, checked by central differences of the forward
    // kinematics (position and rotation vector of R(q + h) R(q - h)^T).
    let (panda, panda_tool) = panda_joints();
    let arms6 = [
        ("seed", build(Convention::Standard, &seed_joints(), &base(), &tool())),
        ("puma560", build(Convention::Standard, &puma_joints(), &base(), &tool())),
    ];
    let mut rng = Rng::new(14);
    for (name, arm) in &arms6 {
        check_virtual_work(name, arm, &mut rng);
    }
    check_virtual_work(
        "panda",
        &build(Convention::Modified, &panda, &base(), &panda_tool),
        &mut rng,
    );
    check_virtual_work(
        "scara",
        &build(Convention::Standard, &scara_joints(), &base(), &tool()),
        &mut rng,
    );
}

fn check_virtual_work<const N: usize>(name: &str, arm: &Arm<N>, rng: &mut Rng) {
    let h = 1e-6;
    for _ in 0..10 {
        let q = rng.angles::<N>();
        let force = rng.vector::<3>(50.0);
        let moment = rng.vector::<3>(10.0);
        let load = Load::NONE.with_tool_force(force).with_tool_moment(moment);
        let tau = load_only(arm, &load, &q);
        let rotation = arm.kinematics.forward(&q).rotation;
        let (f_world, n_world) = (rotation * force, rotation * moment);
        for i in 0..N {
            let mut plus = q;
            let mut minus = q;
            plus[i] += h;
            minus[i] -= h;
            let (a, b) = (arm.kinematics.forward(&plus), arm.kinematics.forward(&minus));
            let dp = (a.translation.vector - b.translation.vector) / (2.0 * h);
            let dtheta = (a.rotation * b.rotation.inverse()).scaled_axis() / (2.0 * h);
            let work = f_world.dot(&dp) + n_world.dot(&dtheta);
            assert!(
                (-tau[i] - work).abs() < 1e-6,
                "{name}, joint {}: -tau {} vs w.dx {work}",
                i + 1,
                -tau[i]
            );
        }
    }
}

#[test]
fn a_point_mass_at_rest_weighs_like_a_downward_tool_force() {
    // Payload convention and external-wrench convention agree: a 5 kg mass at
    // the tool point at rest pulls on the robot with m g (world), which in
    // tool axes is R^T m g.
    let arm = build(Convention::Standard, &seed_joints(), &base(), &tool());
    let mut rng = Rng::new(15);
    for _ in 0..10 {
        let q = rng.angles::<6>();
        let rotation = arm.kinematics.forward(&q).rotation;
        let weight_in_tool = rotation.inverse() * (arm.gravity_world * 5.0);
        let as_mass = load_only(&arm, &Load::point_mass(5.0), &q);
        let as_force = load_only(&arm, &Load::NONE.with_tool_force(weight_in_tool), &q);
        assert!((as_mass - as_force).amax() < 1e-12);
        assert!(as_mass.amax() > 1.0);
    }
}

#[test]
fn one_dynamics_evaluation_serves_every_load() {
    let arm = build(Convention::Standard, &puma_joints(), &base(), &tool());
    let mut rng = Rng::new(16);
    let loads = [
        Load::NONE,
        Load::point_mass(5.0).with_tool_moment(Vector3::new(0.0, 0.0, 5.0)),
        Load::payload(rng.payload()).with_tool_force(Vector3::new(1.0, -2.0, 3.0)),
    ];
    for _ in 0..10 {
        let q = rng.angles::<6>();
        let qd = rng.vector::<6>(2.0);
        let qdd = rng.vector::<6>(5.0);
        let g = &arm.gravity_world;
        let state = ToolState::new(&arm.kinematics, &q, &qd, &qdd);
        let robot = arm.dynamics.inverse_dynamics(&q, &qd, &qdd);
        for load in &loads {
            let tau = robot + load_torques(&state, load, g);
            let single = joint_torques(&arm.dynamics, &arm.kinematics, load, g, &q, &qd, &qdd);
            assert!((tau - single).amax() < 1e-12);
            let at = joint_torques_at(&arm.dynamics, &state, load, g, &q, &qd, &qdd);
            assert!((tau - at).amax() < 1e-12);
        }
        let none = robot + load_torques(&state, &Load::NONE, g);
        assert_eq!(none, robot, "no load, no change");
    }
}

#[test]
fn a_payload_moving_with_the_tool_feels_its_inertia() {
    // Gravity off, a payload with inertia only (no mass): at rest with a pure
    // joint-6 acceleration, joint 6 needs I_zz qdd_6 more (tool z = axis 6).
    let joints = seed_joints();
    let mut bodies = [robodyn::body::BodyModel::EMPTY; 6];
    let tool_in_body = robodyn::body::build_bodies(
        Convention::Standard,
        &joints,
        &Pose::IDENTITY,
        &Payload::default(),
        &mut bodies,
    );
    let kin = Kinematics::new(bodies, &robodyn::Transform::identity(), &tool_in_body);
    let dynamics = NewtonEuler::from_bodies(bodies, [0.0; 3]);
    let payload = link(0.0, [0.0; 3], inertia(0.0, 0.0, 0.3));
    let q = SVector::<f64, 6>::new(0.1, 0.4, -0.3, 0.7, FRAC_PI_2 * 0.5, 0.2);
    let zero = SVector::<f64, 6>::zeros();
    let mut qdd = zero;
    qdd[5] = 2.0;
    let g = Vector3::zeros();
    let with = joint_torques(&dynamics, &kin, &Load::payload(payload), &g, &q, &zero, &qdd);
    let without = joint_torques(&dynamics, &kin, &Load::NONE, &g, &q, &zero, &qdd);
    assert!(((with - without)[5] - 0.6).abs() < 1e-12, "{}", with - without);
}

#[test]
fn loads_report_their_finiteness_and_noneness() {
    assert!(Load::NONE.is_none() && Load::default().is_none() && Load::NONE.is_finite());
    assert!(!Load::point_mass(1.0).is_none());
    assert!(!Load::point_mass(f64::NAN).is_finite());
    assert!(!Load::NONE.with_tool_moment(Vector3::new(0.0, f64::INFINITY, 0.0)).is_finite());
}
