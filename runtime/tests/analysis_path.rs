//! Joint states and dynamics along paths: the seed paper's scenario
//! (method.md, Table 2), its unreachable variant, singular samples and
//! joint-space quintics.

mod support;

use robodyn::analysis::*;
use robodyn::kinematics::{IkError, Singularity, SingularityMeasures, SphericalWristIk};
use robodyn::lanes::F64x4;
use robodyn::model::{Convention, Inertia, JointLimits, Link, Pose};
use robodyn::nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};
use robodyn::trajectory::{CartesianLine, JointQuintic, ProfileSpec};
use robodyn::Dynamics;
use robodyn::Real;
use robodyn_testkit::{assert_close, elbow_down_start, Rng};
use support::analysis::*;
use support::*;

/// Table 2's loads: none, 5 kg with 5 N·m, 10 kg with 10 N·m, the moment
/// about the tool's z axis (joint 6's axis).
fn table_2_loads() -> [Load; 3] {
    [
        Load::NONE,
        Load::point_mass(5.0).with_tool_moment(Vector3::new(0.0, 0.0, 5.0)),
        Load::point_mass(10.0).with_tool_moment(Vector3::new(0.0, 0.0, 10.0)),
    ]
}

const NO_LIMITS: [JointLimits; 6] =
    [JointLimits { position: None, velocity: None, acceleration: None, effort: None }; 6];

struct Scenario {
    arm: Arm<6>,
    ik: SphericalWristIk,
    line: CartesianLine,
    start: SVector<f64, 6>,
}

fn scenario() -> Scenario {
    let arm = seed_scenario_arm();
    let ik = SphericalWristIk::new(&arm.kinematics).unwrap();
    let line = scenario_line();
    let start = elbow_down_start(&ik, &line.sample(0.0).pose());
    Scenario { arm, ik, line, start }
}

#[test]
fn the_joint_rates_reproduce_the_lines_own_velocity_and_acceleration() {
    let s = scenario();
    let kin = &s.arm.kinematics;
    let analysis = PathAnalysis::new(&s.arm.dynamics, s.arm.gravity_world);
    let mut count = 0;
    let mut previous_t = -1.0;
    let mut line = LineSampler::new(&s.line, &s.ik, &s.start);
    analysis
        .statistics(&mut line, table_2_loads(), NO_LIMITS, |point| {
            let (sample, c) = (point.sample, s.line.sample(point.sample.t));
            assert!(sample.t > previous_t);
            previous_t = sample.t;
            let (q, qd, qdd) = (&sample.q, &sample.qd, &sample.qdd);
            let pose = kin.forward(q);
            assert!((pose.translation.vector - c.position).amax() < 1e-9);
            assert!(
                (pose.rotation.to_rotation_matrix().matrix() - c.rotation.matrix()).amax() < 1e-9
            );
            let xd = twist(&c.velocity, &c.angular_velocity);
            let xdd = twist(&c.acceleration, &c.angular_acceleration);
            // With the kinematics module's own J and Jd, not the sampler's.
            let (j, jd) = kin.jacobian_and_dot(q, qd);
            assert!((j * qd - xd).amax() < 1e-9, "t = {}: J qd = {} vs {xd}", sample.t, j * qd);
            assert!((j * qdd + jd * qd - xdd).amax() < 1e-9, "t = {}: xdd", sample.t);
            assert!((point.tool.jacobian - j).amax() < 1e-12);
            // The tool state the loads used is the exact one.
            let exact = ToolState::new(kin, q, qd, qdd);
            assert!((point.tool.motion.twist - exact.motion.twist).amax() < 1e-9);
            assert!((point.tool.motion.acceleration - exact.motion.acceleration).amax() < 1e-9);
            for (load, case) in table_2_loads().iter().zip(point.cases) {
                assert_eq!(&case.load, load);
                let tau = case.torque;
                let expected =
                    joint_torques(&s.arm.dynamics, kin, load, &s.arm.gravity_world, q, qd, qdd);
                assert!((tau - expected).amax() < 1e-9, "t = {}", sample.t);
            }
            count += 1;
        })
        .unwrap();
    assert_eq!(count, 2001);
    assert_eq!(previous_t, 7.29);
}

#[test]
fn the_scenario_reproduces_the_kinematic_columns_of_table_2() {
    // method.md, "The scenario as the project runs it": elbow below the
    // shoulder-wrist line. Joints 1, 4, 6 match Table 2 exactly; 2, 3, 5 as
    // Table 1's geometry gives them.
    let s = scenario();
    let analysis = PathAnalysis::new(&s.arm.dynamics, s.arm.gravity_world);
    let mut line = LineSampler::new(&s.line, &s.ik, &s.start);
    let [stats] = analysis.statistics(&mut line, [Load::NONE], NO_LIMITS, |_| {}).unwrap();
    assert_eq!(stats.samples(), 2001);
    let joints = stats.joints();
    let velocity = joints.map(|j| j.max_velocity);
    let acceleration = joints.map(|j| j.max_acceleration);
    let round3 = |x: f64| (x * 1e3).round() / 1e3;
    for (i, (v, a)) in [(0, (0.540, 0.265)), (3, (0.000, 0.000)), (5, (0.540, 0.265))] {
        assert_eq!(round3(velocity[i]), v, "joint {} velocity {}", i + 1, velocity[i]);
        assert_eq!(round3(acceleration[i]), a, "joint {} acceleration {}", i + 1, acceleration[i]);
    }
    for (i, (v, a)) in [(1, (0.134, 0.109)), (2, (0.429, 0.523)), (4, (0.304, 0.443))] {
        assert!((velocity[i] - v).abs() < 0.005, "joint {} velocity {}", i + 1, velocity[i]);
        assert!(
            (acceleration[i] - a).abs() < 0.005,
            "joint {} acceleration {}",
            i + 1,
            acceleration[i]
        );
    }
    // Table 2 at its own rounding (2 decimals) for joints 1 and 6.
    assert_eq!(format!("{:.2} {:.2}", velocity[0], acceleration[0]), "0.54 0.26");
    assert_eq!(format!("{:.2} {:.2}", velocity[5], acceleration[5]), "0.54 0.26");
    // Joint 4 does not move at all.
    assert!(velocity[3] < 1e-12 && acceleration[3] < 1e-12);
}

#[test]
fn the_elbow_up_branch_does_not_reproduce_table_2() {
    // The branch matters: elbow above the line gives other joint 2, 3, 5 rates.
    let s = scenario();
    let first = s.line.sample(0.0).pose();
    let solutions = s.ik.solve_all(&first).unwrap();
    let (_, up) = solutions
        .iter()
        .find(|(_, q)| (*q - s.start).amax() > 0.1 && !s.ik.branch_of(q).wrist_flipped)
        .expect("the other elbow");
    let analysis = PathAnalysis::new(&s.arm.dynamics, s.arm.gravity_world);
    let mut line = LineSampler::new(&s.line, &s.ik, up);
    let [stats] = analysis.statistics(&mut line, [Load::NONE], NO_LIMITS, |_| {}).unwrap();
    let v = stats.joints().map(|j| j.max_velocity);
    assert!((v[0] - 0.540).abs() < 5e-4, "joint 1 is the same either way");
    assert!((v[2] - 0.429).abs() > 0.005 || (v[1] - 0.134).abs() > 0.005, "{v:?}");
}

#[test]
fn the_paper_observations_hold_with_the_loads() {
    // method.md: joint 6 torque equals the external torque, joint 4 holds
    // static torque with zero velocity and zero energy, torque and energy
    // grow with load, the base joints carry the most torque. (The torque and
    // energy values themselves depend on the paper's unpublished inertias.)
    let s = scenario();
    let loads = table_2_loads();
    let analysis = PathAnalysis::new(&s.arm.dynamics, s.arm.gravity_world);
    let mut line = LineSampler::new(&s.line, &s.ik, &s.start);
    let stats = analysis.statistics(&mut line, loads, NO_LIMITS, |_| {}).unwrap();
    let table = stats.map(|st| st.joints());
    for (k, moment) in [(1, 5.0), (2, 10.0)] {
        let tau6 = table[k][5].max_torque;
        assert!((tau6 - moment).abs() < 1e-3, "joint 6 holds {tau6} N·m against {moment} N·m");
        assert!(table[k][3].max_torque > 0.0, "joint 4 holds static torque");
        assert!(table[k][3].energy < 1e-9, "joint 4 does no work: {}", table[k][3].energy);
    }
    // Joints 1-3 (4 and 6 checked above; joint 5 sees the hanging mass
    // through its axis only dynamically).
    let torque = |k: usize, i: usize| table[k][i].max_torque;
    for i in [0, 1, 2, 3, 5] {
        assert!(torque(0, i) < torque(1, i) && torque(1, i) < torque(2, i), "joint {}", i + 1);
    }
    let total = stats.map(|st| st.total_energy());
    assert!(total[0] < total[1] && total[1] < total[2], "{total:?}");
    for row in &table {
        let largest =
            (0..6).max_by(|a, b| row[*a].max_torque.total_cmp(&row[*b].max_torque)).unwrap();
        assert!(largest < 3, "joint {} carries the most torque", largest + 1);
    }
}

#[test]
fn the_printed_path_is_out_of_reach_with_the_base_at_the_origin() {
    // method.md: tool down, the ends at y = ±500 mm lie 151 mm beyond the
    // wrist's reach for the arm mounted at the world origin.
    let arm = build(Convention::Standard, &seed_joints(), &Pose::IDENTITY, &Pose::IDENTITY);
    let ik = SphericalWristIk::new(&arm.kinematics).unwrap();
    let line = scenario_line();
    let error = sample_cartesian(&line, &ik, 0.0, &SVector::zeros()).unwrap_err();
    assert_eq!(error.t, 0.0);
    assert!((error.position - Vector3::new(0.5, -0.5, 0.5)).amax() < 1e-15);
    assert!(matches!(error.ik_error(), Some(IkError::OutOfReach { .. })), "{error:?}");
    let by = error.unreachable_by().unwrap();
    assert!((by * 1e3 - 150.9).abs() < 0.05, "out of reach by {} mm", by * 1e3);
    let message = error.to_string();
    assert!(
        message.starts_with("at t = 0.000 s, tool pose (500.0, -500.0, 500.0) mm"),
        "{message}"
    );
    assert!(message.contains("out of reach by 150.9 mm"), "{message}");
    assert!(
        message.contains("rpy (180.0, 0.0, 0.0) deg")
            || message.contains("rpy (-180.0, 0.0, 0.0) deg"),
        "{message}"
    );
    // The whole analysis stops at the same sample with the same error.
    let analysis = PathAnalysis::new(&arm.dynamics, arm.gravity_world);
    let mut seen = 0;
    let mut sampler = LineSampler::new(&line, &ik, &SVector::zeros());
    let run = analysis.statistics(&mut sampler, [Load::NONE], NO_LIMITS, |_| seen += 1);
    assert_eq!(run.unwrap_err(), error);
    assert_eq!(seen, 0);
}

#[test]
fn a_singular_sample_is_an_error_with_its_time() {
    // Axes 4 and 6 aligned (q5 = 0) at the start of a short line.
    let arm = seed_scenario_arm();
    let ik = SphericalWristIk::new(&arm.kinematics).unwrap();
    let q = SVector::<f64, 6>::new(0.3, 0.5, 0.4, 0.2, 0.0, 0.1);
    let start = arm.kinematics.forward(&q);
    let mut end = start;
    end.translation.vector += Vector3::new(0.0, 0.05, 0.0);
    let line = CartesianLine::from_isometries(&start, &end, ProfileSpec::Quintic { duration: 1.0 })
        .unwrap();
    let error = sample_cartesian(&line, &ik, 0.0, &q).unwrap_err();
    assert!(matches!(error.ik_error(), Some(IkError::WristSingularity { .. })), "{error}");
    assert!(error.to_string().contains("wrist singularity"), "{error}");
    // Later samples are regular (q5 moves away from 0).
    let later = sample_cartesian(&line, &ik, 0.5, &q).unwrap();
    assert!(later.q[4].abs() > 1e-6);
    // A NaN time is an error, not a NaN sample.
    let nan = sample_cartesian(&line, &ik, f64::NAN, &q).unwrap_err();
    assert_eq!(nan.ik_error(), Some(IkError::NonFinite));
}

/// The seed arm with its tool point at the wrist centre (`d6 = 0`), and a
/// "line" that holds that point and turns the tool about joint 5's axis:
/// `q5` goes from 0.3 to -0.3 rad, the other joints still, and passes the
/// wrist singularity exactly at the midpoint (the quintic's half-way point).
fn line_through_the_wrist_singularity() -> (Arm<6>, CartesianLine, SVector<f64, 6>) {
    let mut joints = seed_joints();
    joints[5].d = 0.0;
    let base = Pose { xyz: [0.0, 0.0, 0.532], rpy: [0.0; 3] };
    let arm = build(Convention::Standard, &joints, &base, &Pose::IDENTITY);
    let q_start = SVector::<f64, 6>::new(0.3, 0.5, 0.4, 0.2, 0.3, 0.1);
    let mut q_end = q_start;
    q_end[4] = -0.3;
    let from = arm.kinematics.forward(&q_start);
    let to = arm.kinematics.forward(&q_end);
    let line = CartesianLine::from_isometries(&from, &to, ProfileSpec::Quintic { duration: 2.0 })
        .expect("a line holding the wrist centre");
    (arm, line, q_start)
}

#[test]
fn a_path_through_a_singularity_stops_whatever_the_sample_count() {
    let (arm, line, start) = line_through_the_wrist_singularity();
    let ik = SphericalWristIk::new(&arm.kinematics).expect("a spherical wrist");
    // With an odd count a sample falls on the midpoint, where sin q5 is
    // within the tolerance; with an even one none does, and the branch
    // change between two samples is the error (before, those ran through).
    for samples in [200, 201, 2000, 2001] {
        let mut sampler = LineSampler::new(&line, &ik, &start);
        let mut last_t = f64::NAN;
        let analysis = PathAnalysis::new(&arm.dynamics, arm.gravity_world).with_samples(samples);
        let run =
            analysis.statistics(&mut sampler, [Load::NONE], NO_LIMITS, |p| last_t = p.sample.t);
        let error = run.expect_err("the path crosses the wrist singularity");
        let ik_error = error.ik_error().expect("a kinematic error");
        assert!(ik_error.is_singularity(), "{samples} samples: {error}");
        let message = error.to_string();
        assert!(message.contains("wrist singularity"), "{samples} samples: {message}");
        // Where it stops: the first sample at or past the midpoint, after
        // every sample before it.
        let step = line.duration() / (samples - 1) as f64;
        assert!(
            error.t >= 1.0 - 1e-12 && error.t < 1.0 + step,
            "{samples} samples: stopped at t = {}",
            error.t
        );
        assert!((error.t - step - last_t).abs() < 1e-9, "{samples} samples: last {last_t}");
        match ik_error {
            IkError::BranchChange { singularity, before, after } => {
                assert_eq!(singularity, Singularity::Wrist);
                assert!(before > 0.0 && after < 0.0, "sin q5 from {before} to {after}");
                assert!(message.contains("changed branch at the wrist singularity"), "{message}");
            }
            IkError::WristSingularity { sin_q5 } => {
                assert!(samples % 2 == 1, "{samples} samples: no sample at the singularity");
                assert!(sin_q5.abs() < 1e-6);
            }
            other => panic!("{samples} samples: {other}"),
        }
    }
    // The first half alone runs (so the check is not the start against the
    // end); and it compares consecutive samples, not the start
    // configuration, which only picks the branch: one sample past the
    // singularity, continuing the start, is the flipped wrist.
    let mut sampler = LineSampler::new(&line, &ik, &start);
    for k in 0..100 {
        sampler.sample(0.99 * k as f64 / 99.0).expect("the first half runs");
    }
    let late = sample_cartesian(&line, &ik, 1.01, &start).expect("one sample past it");
    assert!(late.q[4] < 0.0, "q5 = {}", late.q[4]);
}

#[test]
fn a_branch_change_names_the_first_measure_that_flipped() {
    let (arm, _, _) = line_through_the_wrist_singularity();
    let ik = SphericalWristIk::new(&arm.kinematics).expect("a spherical wrist");
    let measures = |sin_q5, sin_elbow, shoulder_distance| SingularityMeasures {
        sin_q5,
        sin_elbow,
        cos_elbow: 0.5,
        shoulder_distance,
    };
    let before = measures(0.2, 0.3, 0.1);
    assert_eq!(ik.branch_change(&before, &measures(0.5, 0.9, 0.4)), None);
    let change = |after| match ik.branch_change(&before, &after) {
        Some(IkError::BranchChange { singularity, before, after }) => (singularity, before, after),
        other => panic!("{other:?}"),
    };
    assert_eq!(change(measures(-0.1, 0.3, 0.1)), (Singularity::Wrist, 0.2, -0.1));
    assert_eq!(change(measures(0.2, -0.3, 0.1)), (Singularity::Elbow, 0.3, -0.3));
    assert_eq!(change(measures(0.2, 0.3, -0.05)), (Singularity::Shoulder, 0.1, -0.05));
    // Wrist first when several flip (a jump to another branch altogether).
    assert_eq!(change(measures(-0.1, -0.3, -0.05)).0, Singularity::Wrist);
    let message =
        IkError::BranchChange { singularity: Singularity::Shoulder, before: 0.1, after: -0.05 }
            .to_string();
    assert!(message.contains("shoulder singularity"), "{message}");
    assert!(message.contains("from 1.00e2 mm to -5.00e1 mm"), "{message}");
}

#[test]
fn sampling_one_time_gives_what_the_analysis_sees() {
    let s = scenario();
    let analysis = PathAnalysis::new(&s.arm.dynamics, s.arm.gravity_world).with_samples(11);
    let mut previous = s.start;
    let mut seen = 0;
    let mut line = LineSampler::new(&s.line, &s.ik, &s.start);
    analysis
        .statistics(&mut line, [Load::NONE], NO_LIMITS, |point| {
            let t = analysis.sample_time(7.29, point.index);
            let alone = sample_cartesian(&s.line, &s.ik, t, &previous).unwrap();
            assert_eq!(&alone, point.sample);
            let (with_tool, tool) =
                sample_cartesian_with_tool(&s.line, &s.ik, t, &previous).unwrap();
            assert_eq!((&with_tool, &tool), (point.sample, point.tool));
            previous = alone.q;
            seen += 1;
        })
        .unwrap();
    assert_eq!(seen, 11);
    assert_eq!(analysis.sample_time(7.29, 10), 7.29);
    assert!((analysis.sample_time(7.29, 5) - 3.645).abs() < 1e-15);
}

#[test]
fn a_joint_quintic_runs_through_the_same_analysis() {
    let arm = build(Convention::Standard, &puma_joints(), &Pose::IDENTITY, &Pose::IDENTITY);
    let q0 = SVector::<f64, 6>::new(0.0, 0.5, -0.5, 0.0, 0.3, 0.0);
    let q1 = SVector::<f64, 6>::new(1.0, -0.2, 0.4, 0.8, -0.3, 2.0);
    let duration = 2.0;
    let path = JointQuintic::rest_to_rest(&q0, &q1, duration).unwrap();
    let s = sample_joint(&path, 0.7);
    let direct = path.sample(0.7);
    assert_eq!((s.t, s.q, s.qd, s.qdd), (0.7, direct.q, direct.qd, direct.qdd));

    let loads = [Load::NONE, Load::point_mass(2.0).with_tool_force(Vector3::new(0.0, 0.0, -5.0))];
    let limits = [JointLimits { velocity: Some(1.0), ..Default::default() }; 6];
    let analysis = PathAnalysis::new(&arm.dynamics, arm.gravity_world);
    let mut last_energy = [SVector::<f64, 6>::zeros(); 2];
    let mut sampler = JointPathSampler::new(&path, &arm.kinematics);
    let stats = analysis
        .statistics(&mut sampler, loads, limits, |point| {
            let sample = point.sample;
            let robot = arm.dynamics.inverse_dynamics(&sample.q, &sample.qd, &sample.qdd);
            assert_eq!(point.cases[0].torque, robot);
            let loaded = joint_torques(
                &arm.dynamics,
                &arm.kinematics,
                &loads[1],
                &arm.gravity_world,
                &sample.q,
                &sample.qd,
                &sample.qdd,
            );
            assert!((point.cases[1].torque - loaded).amax() < 1e-9);
            for (k, case) in point.cases.iter().enumerate() {
                let e = case.statistics.cumulative_energy();
                assert!((e - last_energy[k]).min() >= 0.0);
                last_energy[k] = e;
            }
        })
        .unwrap();
    for (i, j) in stats[0].joints().iter().enumerate() {
        let span = (q1[i] - q0[i]).abs();
        // 2,001 samples put one on the midpoint, where the speed peaks.
        assert!((j.max_velocity - 1.875 * span / duration).abs() < 1e-12, "joint {}", i + 1);
        let peak_acceleration = 10.0 / 3f64.sqrt() * span / (duration * duration);
        let what = format!("joint {} peak acceleration", i + 1);
        assert_close(&j.max_acceleration, &peak_acceleration, 1e-5, &what);
    }
    // Joint 6 moves 2 rad in 2 s: peak 1.875 rad/s over the 1 rad/s limit.
    let v = stats[0].violation(5, LimitKind::Velocity).expect("joint 6 too fast");
    assert!((v.value - 1.875).abs() < 1e-12 && (v.time - 1.0).abs() < 1e-12);
    assert_eq!(stats[0].violations().count(), 1);
    assert_eq!(last_energy[0], stats[0].cumulative_energy());
}

#[test]
fn a_nan_in_a_load_stops_the_analysis_with_the_time() {
    let arm = seed_scenario_arm();
    let path = JointQuintic::rest_to_rest(&SVector::zeros(), &SVector::repeat(0.5), 1.0).unwrap();
    let analysis = PathAnalysis::new(&arm.dynamics, arm.gravity_world);
    let loads = [Load::NONE, Load::point_mass(f64::NAN)];
    let mut sampler = JointPathSampler::new(&path, &arm.kinematics);
    let error = analysis.statistics(&mut sampler, loads, NO_LIMITS, |_| {}).unwrap_err();
    assert_eq!(error.t, 0.0);
    assert_eq!(error.reason, PathFailure::NonFiniteTorque { load: 1 });
    assert!(error.to_string().contains("non-finite joint torque with load 1"), "{error}");
}

/// A joint path whose sample number `fail_at` fails (a stand-in for an
/// unreachable pose), to check the analysis' blocks of four samples.
struct FailingAt<'a, P> {
    inner: P,
    calls: usize,
    fail_at: usize,
    error: &'a PathError,
}

impl<P: PathSampler<6>> PathSampler<6> for FailingAt<'_, P> {
    fn duration(&self) -> f64 {
        self.inner.duration()
    }

    fn sample(&mut self, t: f64) -> Result<(JointSample<6>, ToolState<6>), PathError> {
        let call = self.calls;
        self.calls += 1;
        if call == self.fail_at {
            Err(*self.error)
        } else {
            self.inner.sample(t)
        }
    }
}

#[test]
fn the_batched_analysis_sees_every_sample_in_order_up_to_a_failure() {
    // Sample counts and failures on every position of a block of four
    // lanes, and past the end: the observer sees the samples before the
    // failing one, in order, each with its own single-call torques bit for
    // bit, and the run returns the sampler's error.
    let arm = seed_scenario_arm();
    let path = JointQuintic::rest_to_rest(&SVector::zeros(), &SVector::repeat(0.5), 1.0).unwrap();
    let loads = [Load::NONE, Load::point_mass(3.0)];
    let error = PathError {
        t: -1.0,
        position: Vector3::zeros(),
        rpy: [0.0; 3],
        reason: PathFailure::Kinematics(IkError::NonFinite),
    };
    for samples in [1, 2, 3, 4, 5, 8, 9, 11] {
        for fail_at in 0..=samples {
            let analysis =
                PathAnalysis::new(&arm.dynamics, arm.gravity_world).with_samples(samples);
            let inner = JointPathSampler::new(&path, &arm.kinematics);
            let mut sampler = FailingAt { inner, calls: 0, fail_at, error: &error };
            let mut seen = 0;
            let run = analysis.statistics(&mut sampler, loads, NO_LIMITS, |point| {
                assert_eq!(point.index, seen);
                let t = analysis.sample_time(1.0, seen);
                let s = sample_joint(&path, t);
                assert_eq!(*point.sample, s);
                let robot = arm.dynamics.inverse_dynamics(&s.q, &s.qd, &s.qdd);
                assert_eq!(point.cases[0].torque, robot);
                let tool = ToolState::new(&arm.kinematics, &s.q, &s.qd, &s.qdd);
                let loaded = joint_torques_at(
                    &arm.dynamics,
                    &tool,
                    &loads[1],
                    &arm.gravity_world,
                    &s.q,
                    &s.qd,
                    &s.qdd,
                );
                assert_eq!(point.cases[1].torque, loaded);
                seen += 1;
            });
            let what = format!("{samples} samples, sample {fail_at} failing");
            if fail_at < samples {
                assert_eq!(run.unwrap_err(), error, "{what}");
                assert_eq!(seen, fail_at, "{what}");
            } else {
                assert!(run.is_ok(), "{what}");
                assert_eq!(seen, samples, "{what}");
            }
            assert_eq!(sampler.calls, (fail_at + 1).min(samples), "{what}: samples asked for");
        }
    }
}

#[test]
fn a_line_sampled_in_blocks_is_the_line_sampled_one_at_a_time() {
    // `LineSampler::sample_block` solves up to four samples' inverse
    // kinematics in SIMD lanes: every sample, and every error, must be
    // what one `sample` call each gives, bit for bit. Blocks of every
    // length (one and five go one at a time), along the paper's path
    // (the first block before any sample: no branch to continue yet) and
    // along a path through the wrist singularity, which fails partway.
    let s = scenario();
    let (arm, singular_line, singular_start) = line_through_the_wrist_singularity();
    let singular_ik = SphericalWristIk::new(&arm.kinematics).expect("a spherical wrist");
    let paths =
        [(&s.line, &s.ik, s.start, 2001), (&singular_line, &singular_ik, singular_start, 201)];
    let mut blocks_of_lanes = 0;
    let mut lane_samples = 0;
    for (line, ik, start, samples) in paths {
        let times: Vec<f64> =
            (0..samples).map(|k| line.duration() * k as f64 / (samples - 1) as f64).collect();
        let mut alone = LineSampler::new(line, ik, &start);
        let expected: Vec<Sampled<6>> = times.iter().map(|t| alone.sample(*t)).collect();
        let failed_at = expected.iter().position(Result::is_err);
        let mut blocks = LineSampler::new(line, ik, &start);
        let mut got: Vec<Sampled<6>> = Vec::new();
        let mut first = 0;
        for length in [1, 2, 3, 4, 5].iter().cycle() {
            if first >= times.len() {
                break;
            }
            let block = &times[first..(first + length).min(times.len())];
            blocks_of_lanes += usize::from((2..=4).contains(&block.len()));
            let mut out: [Option<Sampled<6>>; 5] = [None; 5];
            blocks.sample_block(block, &mut out);
            let written: Vec<Sampled<6>> = out.iter().map_while(|slot| *slot).collect();
            // The tool states in lanes are each lane's sample's, bit for bit.
            if let Some(lanes) = blocks.tool_lanes() {
                lane_samples += lanes.samples;
                assert!(lanes.samples <= block.len(), "block at {first}");
                let mut jacobians = [SMatrix::<f64, 6, 6>::zeros(); 4];
                let mut rotations = [Matrix3::<f64>::zeros(); 4];
                let mut twists = [Vector6::<f64>::zeros(); 4];
                let mut accelerations = twists;
                F64x4::unpack(lanes.jacobian, &mut jacobians);
                F64x4::unpack(lanes.rotation, &mut rotations);
                F64x4::unpack(lanes.twist, &mut twists);
                F64x4::unpack(lanes.acceleration, &mut accelerations);
                for lane in 0..lanes.samples {
                    let Ok((_, tool)) = &written[lane] else {
                        panic!("block at {first}, lane {lane}: a sample in lanes failed")
                    };
                    let bits = |m: &[f64]| m.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    let m = &tool.motion;
                    let case = format!("block at {first}, lane {lane}");
                    assert_eq!(
                        bits(jacobians[lane].as_slice()),
                        bits(tool.jacobian.as_slice()),
                        "{case}"
                    );
                    assert_eq!(
                        bits(rotations[lane].as_slice()),
                        bits(m.rotation.matrix().as_slice()),
                        "{case}"
                    );
                    assert_eq!(bits(twists[lane].as_slice()), bits(m.twist.as_slice()), "{case}");
                    assert_eq!(
                        bits(accelerations[lane].as_slice()),
                        bits(m.acceleration.as_slice()),
                        "{case}"
                    );
                }
            }
            let stop = written.iter().position(Result::is_err);
            let expected_count = stop.map_or(block.len(), |k| k + 1);
            assert_eq!(written.len(), expected_count, "block at {first}");
            got.extend(written);
            if stop.is_some() {
                break;
            }
            first += length;
        }
        let compared = failed_at.map_or(samples, |k| k + 1);
        assert_eq!(got.len(), compared, "samples up to the first error");
        for (k, (got, expected)) in got.iter().zip(&expected).enumerate() {
            assert_eq!(got, expected, "sample {k}");
        }
        assert_eq!(failed_at.is_some(), samples == 201, "only the singular path fails");
    }
    assert!(blocks_of_lanes > 400, "{blocks_of_lanes} blocks in lanes");
    assert!(lane_samples > 1_000, "{lane_samples} samples' tool states in lanes");
}

#[test]
fn every_kind_of_load_along_a_line_gets_each_samples_single_call_torques() {
    // Along the paper's path the sampler hands the analysis its samples'
    // tool states in lanes, and the first eight loads get their torques in
    // lanes (`load_torques_in_lanes`): every sample's torque under every
    // load must be `joint_torques_at` of that sample alone, bit for bit.
    // Loads of every kind: none, point masses, a payload off the tool point
    // with a full inertia, external forces and moments in every axis, ten
    // in all (the last two past the lanes' eight).
    let s = scenario();
    let mut rng = Rng::new(0x10ad);
    let mut loads: Vec<Load> = vec![Load::NONE, Load::point_mass(5.0)];
    loads.push(Load::point_mass(10.0).with_tool_moment(Vector3::new(0.0, 0.0, 10.0)));
    for k in 0..7 {
        let payload = Link {
            mass: rng.uniform(0.5, 8.0),
            com: [rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(0.0, 0.2)],
            inertia: Inertia {
                xx: rng.uniform(0.01, 0.05),
                yy: rng.uniform(0.01, 0.05),
                zz: rng.uniform(0.01, 0.05),
                xy: rng.uniform(-0.002, 0.002),
                xz: rng.uniform(-0.002, 0.002),
                yz: rng.uniform(-0.002, 0.002),
            },
        };
        let load = if k == 3 { Load::NONE } else { Load::payload(payload) };
        loads.push(
            load.with_tool_force(rng.vector::<3>(20.0)).with_tool_moment(rng.vector::<3>(5.0)),
        );
    }
    assert_eq!(loads.len(), 10);
    let mut cases: Vec<LoadCase<6>> = loads.iter().map(|load| LoadCase::new(*load)).collect();
    let analysis = PathAnalysis::new(&s.arm.dynamics, s.arm.gravity_world);
    let mut line = LineSampler::new(&s.line, &s.ik, &s.start);
    let mut seen = 0;
    analysis
        .run(&mut line, &mut cases, |point| {
            let sample = point.sample;
            for (i, case) in point.cases.iter().enumerate() {
                let alone = joint_torques_at(
                    &s.arm.dynamics,
                    point.tool,
                    &case.load,
                    &s.arm.gravity_world,
                    &sample.q,
                    &sample.qd,
                    &sample.qdd,
                );
                let bits = |v: &SVector<f64, 6>| v.map(f64::to_bits);
                assert_eq!(bits(&case.torque), bits(&alone), "sample {}, load {i}", point.index);
            }
            seen += 1;
        })
        .unwrap();
    assert_eq!(seen, 2001);
}

#[test]
fn a_block_that_meets_the_singularity_stops_where_one_sample_at_a_time_does() {
    // In a block the lanes' samples are checked for singularities in order,
    // before any rates are solved: a sample within the tolerance of the
    // wrist singularity, or past it from the sample before (a branch
    // change), must stop the block there, in whichever lane it falls, with
    // the samples before it and the error that one `sample` call each gives.
    let (arm, line, start) = line_through_the_wrist_singularity();
    let ik = SphericalWristIk::new(&arm.kinematics).expect("a spherical wrist");
    // The line is symmetric: `q5` passes 0 at its middle.
    let middle = line.duration() / 2.0;
    let step = 0.004;
    let mut stops = [0; 4];
    for lane in 0..4 {
        // Before the singularity (no error), within its tolerance (at
        // `1e-12` the lanes see the wrist as singular and that sample is
        // solved alone; at `1e-9` and `3e-7` they do not, and the lanes'
        // singularity check stops the block), and past it.
        for offset in [-0.002, -1e-12, -1e-9, -3e-7, 0.003] {
            let times: [f64; 4] =
                core::array::from_fn(|k| middle + offset + (k as f64 - lane as f64) * step);
            let before = times[0] - step;
            let mut alone = LineSampler::new(&line, &ik, &start);
            let mut blocks = LineSampler::new(&line, &ik, &start);
            for sampler in [&mut alone, &mut blocks] {
                sampler.sample(0.0).expect("the start is regular");
                sampler.sample(before).expect("the sample before the block is regular");
            }
            let mut expected: Vec<Sampled<6>> = Vec::new();
            for t in times {
                let sampled = alone.sample(t);
                expected.push(sampled);
                if sampled.is_err() {
                    break;
                }
            }
            let mut out: [Option<Sampled<6>>; 4] = [None; 4];
            blocks.sample_block(&times, &mut out);
            let got: Vec<Sampled<6>> = out.iter().map_while(|slot| *slot).collect();
            assert_eq!(got, expected, "lane {lane}, offset {offset}");
            if let Some(k) = expected.iter().position(Result::is_err) {
                stops[k] += 1;
            }
        }
    }
    // Where blocks stopped: in each lane three times within the tolerance
    // and once with the offset past the singularity (a branch change from
    // the sample before); in lanes 1 to 3 also once where the lane before
    // was 0.002 before the singularity and this one is past it.
    assert_eq!(stops, [4, 5, 5, 5], "blocks stopped per lane");
}
