//! Newton's method for the inverse kinematics of any 6-joint arm
//! (`Kinematics::solve_near_numerically`) and the Cartesian line it runs
//! (`NewtonLineSampler`): against the closed form where there is one (the
//! seed arm, the PUMA 560), against forward kinematics and the line's own
//! rates on a UR5 (no closed form), and its errors.

mod support;

use robodyn::analysis::{LineSampler, NewtonLineSampler, PathFailure, PathSampler};
use robodyn::kinematics::{IkError, Kinematics, SphericalWristIk};
use robodyn::nalgebra::{Rotation3, SVector, Vector3, Vector6};
use robodyn::trajectory::{CartesianLine, ProfileSpec};
use robodyn_testkit::{assert_close, elbow_down_start, robot, Rng};
use std::f64::consts::PI;
use support::analysis::{scenario_line, seed_scenario_arm};

fn ur5() -> Kinematics<6> {
    Kinematics::<6>::from_robot(&robot("ur5")).expect("six joints")
}

/// UR5's tool, pointing down, 0.4 m along a line at 0.3 m height.
fn ur5_line(samples_duration: f64) -> CartesianLine {
    let down = Rotation3::from_euler_angles(PI, 0.0, 0.0);
    CartesianLine::new(
        Vector3::new(0.45, -0.2, 0.3),
        down,
        Vector3::new(0.35, 0.2, 0.4),
        down,
        ProfileSpec::TwoSegmentQuintic { duration: samples_duration, peak_speed: 0.25 },
    )
    .expect("a valid line")
}

/// A UR5 configuration with the elbow up and the wrist not singular, for
/// the line's start.
const UR5_GUESS: [f64; 6] = [0.0, -1.2, 1.6, -1.9, -1.57, 0.0];

#[test]
fn newton_finds_the_configuration_it_starts_near() {
    // Random configurations of the UR5, each posed by forward kinematics
    // and solved from a start 0.05 rad off in every joint: the solve must
    // give back the configuration (the nearby solution), to 1e-9 rad.
    let kin = ur5();
    let mut rng = Rng::new(0x4e77);
    let mut solved = 0;
    for _ in 0..200 {
        let q = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-PI, PI));
        // Skip configurations within reach of a singularity.
        let j = kin.jacobian(&q);
        if j.determinant().abs() < 1e-3 {
            continue;
        }
        let near = q + SVector::<f64, 6>::from_fn(|_, _| 0.05 * rng.uniform(-1.0, 1.0));
        let found = kin.solve_near_numerically(&kin.forward(&q), &near).expect("converges");
        assert_close(&found, &q, 1e-9, "the configuration posed");
        solved += 1;
    }
    assert!(solved > 150, "only {solved} configurations away from singularities");
}

#[test]
fn newton_agrees_with_the_closed_form_along_the_papers_line() {
    // The seed arm has a closed form: the Newton line from the same start
    // must give the closed form's joints and rates at every sample.
    let arm = seed_scenario_arm();
    let kin = &arm.kinematics;
    let ik = SphericalWristIk::new(kin).expect("a spherical wrist");
    let line = scenario_line();
    let start = elbow_down_start(&ik, &line.sample(0.0).pose());
    let mut closed = LineSampler::new(&line, &ik, &start);
    let mut newton = NewtonLineSampler::new(&line, kin, &start);
    for k in 0..=400 {
        let t = line.duration() * k as f64 / 400.0;
        let (a, _) = closed.sample(t).expect("closed form");
        let (b, tool) = newton.sample(t).expect("Newton");
        assert_close(&b.q, &a.q, 1e-9, &format!("q at t = {t}"));
        assert_close(&b.qd, &a.qd, 1e-9, &format!("qd at t = {t}"));
        assert_close(&b.qdd, &a.qdd, 1e-8, &format!("qdd at t = {t}"));
        assert_close(&tool.jacobian, &kin.jacobian(&b.q), 1e-12, "the Jacobian at q");
    }
}

#[test]
fn a_ur5_line_is_followed_with_the_lines_own_rates() {
    // No closed form here: each sample's joints must put the tool on the
    // commanded pose, and its rates reproduce the commanded twist and
    // acceleration (`J qd = xd`, `J qdd + Jd qd = xdd`); the velocities
    // also match central differences of the joints.
    let kin = ur5();
    assert!(SphericalWristIk::new(&kin).is_err(), "the UR5 has no closed form");
    let line = ur5_line(3.0);
    let mut sampler = NewtonLineSampler::new(&line, &kin, &SVector::from(UR5_GUESS));
    let n = 600;
    let dt = line.duration() / n as f64;
    let samples: Vec<_> =
        (0..=n).map(|k| sampler.sample(k as f64 * dt).expect("reachable and regular")).collect();
    for (sample, tool) in &samples {
        let c = line.sample(sample.t);
        let pose = kin.forward(&sample.q);
        assert!((pose.translation.vector - c.position).norm() < 1e-11, "position at {}", sample.t);
        // (The matrices' difference: a rotation's `angle()` is `acos` of
        // its trace, which resolves no angle below about 1e-8.)
        let rotation_error =
            (pose.rotation.to_rotation_matrix().matrix() - c.rotation.matrix()).amax();
        assert!(rotation_error < 1e-11, "rotation at {}: {rotation_error:e}", sample.t);
        let xd = Vector6::new(
            c.velocity.x,
            c.velocity.y,
            c.velocity.z,
            c.angular_velocity.x,
            c.angular_velocity.y,
            c.angular_velocity.z,
        );
        assert_close(&(kin.jacobian(&sample.q) * sample.qd), &xd, 1e-10, "J qd = xd");
        let xdd = kin.tool_acceleration(&sample.q, &sample.qd, &sample.qdd);
        let commanded = Vector6::new(
            c.acceleration.x,
            c.acceleration.y,
            c.acceleration.z,
            c.angular_acceleration.x,
            c.angular_acceleration.y,
            c.angular_acceleration.z,
        );
        assert_close(&xdd, &commanded, 1e-9, "J qdd + Jd qd = xdd");
        assert_close(&tool.jacobian, &kin.jacobian(&sample.q), 1e-12, "the tool's Jacobian");
    }
    for w in samples.windows(3) {
        let [(before, _), (sample, _), (after, _)] = w else { unreachable!() };
        let difference = (after.q - before.q) / (2.0 * dt);
        let scale = 1.0 + sample.qd.amax();
        assert!((difference - sample.qd).amax() < 1e-4 * scale, "qd at {}", sample.t);
    }
}

#[test]
fn the_ur5_line_ends_on_the_same_branch_however_few_the_samples() {
    // Two samples, the start and the end, 0.4 m apart: the sampler follows
    // the line between them, so the end's joints are those of 600 samples.
    let kin = ur5();
    let line = ur5_line(3.0);
    let start = SVector::from(UR5_GUESS);
    let mut dense = NewtonLineSampler::new(&line, &kin, &start);
    let mut last = None;
    for k in 0..=600 {
        last = Some(dense.sample(line.duration() * k as f64 / 600.0).expect("dense").0.q);
    }
    let mut sparse = NewtonLineSampler::new(&line, &kin, &start);
    let (first, _) = sparse.sample(0.0).expect("the start");
    let (end, _) = sparse.sample(line.duration()).expect("the end");
    assert_close(&end.q, &last.expect("sampled"), 1e-9, "the end's joints");
    // And the two samples are far enough apart for that to take halving:
    // their joints differ by more than the sampler's 0.1 rad step.
    assert!((end.q - first.q).amax() > 0.1, "{}", (end.q - first.q).amax());
}

#[test]
fn a_ur5_line_out_of_reach_stops_with_the_time_and_no_nan() {
    // 2 m away from the base: beyond the UR5's reach (about 0.85 m).
    let kin = ur5();
    let down = Rotation3::from_euler_angles(PI, 0.0, 0.0);
    let line = CartesianLine::new(
        Vector3::new(0.45, -0.2, 0.3),
        down,
        Vector3::new(2.0, -0.2, 0.3),
        down,
        ProfileSpec::TwoSegmentQuintic { duration: 4.0, peak_speed: 0.8 },
    )
    .expect("a valid line");
    let mut sampler = NewtonLineSampler::new(&line, &kin, &SVector::from(UR5_GUESS));
    let mut failure = None;
    for k in 0..=200 {
        let t = line.duration() * k as f64 / 200.0;
        match sampler.sample(t) {
            Ok((sample, _)) => {
                assert!(sample
                    .q
                    .iter()
                    .chain(&sample.qd)
                    .chain(&sample.qdd)
                    .all(|x| x.is_finite()));
            }
            Err(e) => {
                failure = Some(e);
                break;
            }
        }
    }
    let e = failure.expect("the line leaves the workspace");
    assert!(e.t > 0.0 && e.t < line.duration(), "stops inside the line, at {}", e.t);
    assert!(e.position.x > 0.6, "where the arm runs out of reach: {:?}", e.position);
    let PathFailure::Kinematics(reason) = e.reason else { panic!("{e}") };
    assert!(
        matches!(
            reason,
            IkError::NotConverged { .. }
                | IkError::SingularJacobian { .. }
                | IkError::JointJump { .. }
        ),
        "{reason}"
    );
    assert!(!e.to_string().contains("NaN"), "{e}");
}

#[test]
fn newton_refuses_non_finite_input() {
    let kin = ur5();
    let target = kin.forward(&SVector::from(UR5_GUESS));
    let bad = SVector::<f64, 6>::from([0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(kin.solve_near_numerically(&target, &bad), Err(IkError::NonFinite));
    let mut far = target;
    far.translation.vector.x = f64::INFINITY;
    assert_eq!(
        kin.solve_near_numerically(&far, &SVector::from(UR5_GUESS)),
        Err(IkError::NonFinite)
    );
}
