//! Joint-space quintics.

mod support;

use nalgebra::SVector;
use robodyn::model::MAX_JOINT_VALUE;
use robodyn::trajectory::{
    JointLine, JointQuintic, JointState, JointTrajectory, ProfileSpec, Quintic, TrajectoryError,
};
use robodyn_testkit::Rng;

#[test]
fn joint_quintic_meets_boundary_states() {
    let mut rng = Rng::new(51);
    for _ in 0..100 {
        let start = JointState {
            q: rng.vector::<6>(3.0),
            qd: rng.vector::<6>(1.0),
            qdd: rng.vector::<6>(1.0),
        };
        let end = JointState {
            q: rng.vector::<6>(3.0),
            qd: rng.vector::<6>(1.0),
            qdd: rng.vector::<6>(1.0),
        };
        let t = rng.uniform(0.2, 10.0);
        let j = JointQuintic::new(&start, &end, t).unwrap();
        let (a, b) = (j.sample(0.0), j.sample(t));
        assert!((a.q - start.q).amax() <= 1e-12 && (b.q - end.q).amax() <= 1e-12);
        assert!((a.qd - start.qd).amax() <= 1e-12 && (b.qd - end.qd).amax() <= 1e-12);
        assert!((a.qdd - start.qdd).amax() <= 1e-12 && (b.qdd - end.qdd).amax() <= 1e-12);
        // each joint is the scalar quintic
        let x = rng.uniform(0.0, t);
        let s = j.sample(x);
        for i in 0..6 {
            let q = Quintic::new(
                start.q[i],
                start.qd[i],
                start.qdd[i],
                end.q[i],
                end.qd[i],
                end.qdd[i],
                t,
            )
            .unwrap();
            assert_eq!(q.sample(x).position, s.q[i]);
            assert_eq!(j.joint(i), Some(&q));
        }
        assert!(j.joint(6).is_none());
    }
}

#[test]
fn joint_quintic_derivatives_match_finite_differences() {
    let mut rng = Rng::new(53);
    for _ in 0..50 {
        let t = rng.uniform(0.5, 5.0);
        let j =
            JointQuintic::rest_to_rest(&rng.vector::<6>(3.0), &rng.vector::<6>(3.0), t).unwrap();
        for _ in 0..20 {
            let h = 1e-5 * t;
            let x = rng.uniform(2.0 * h, t - 2.0 * h);
            let (m, p, q) = (j.sample(x), j.sample(x + h), j.sample(x - h));
            let scale = 6.0 / t;
            assert!(((p.q - q.q) / (2.0 * h) - m.qd).amax() <= 1e-7 * scale);
            assert!(((p.qd - q.qd) / (2.0 * h) - m.qdd).amax() <= 1e-7 * scale / t);
            assert!(((p.qdd - q.qdd) / (2.0 * h) - m.qddd).amax() <= 1e-7 * scale / (t * t));
            assert_eq!(j.q(x), m.q);
            assert_eq!(j.qd(x), m.qd);
            assert_eq!(j.qdd(x), m.qdd);
        }
        // rest to rest
        let (a, b) = (j.sample(0.0), j.sample(t));
        assert!(a.qd.amax() <= 1e-12 && b.qd.amax() <= 1e-12);
        assert!(a.qdd.amax() <= 1e-12 && b.qdd.amax() <= 1e-12);
    }
}

#[test]
fn joint_quintic_errors_name_the_joint() {
    let q0 = SVector::<f64, 3>::zeros();
    let mut q1 = SVector::<f64, 3>::new(1.0, 2.0, 3.0);
    assert!(matches!(
        JointQuintic::rest_to_rest(&q0, &q1, 0.0),
        Err(TrajectoryError::InvalidDuration { .. })
    ));
    q1[2] = f64::INFINITY;
    match JointQuintic::rest_to_rest(&q0, &q1, 1.0) {
        Err(TrajectoryError::JointNonFinite { joint: 2, what: "q1", .. }) => {}
        other => panic!("{other:?}"),
    }
    let mut start = JointState::at_rest(q0);
    start.qd[1] = f64::NAN;
    match JointQuintic::new(&start, &JointState::at_rest(q0), 1.0) {
        Err(e @ TrajectoryError::JointNonFinite { joint: 1, what: "qd0", .. }) => {
            assert!(e.to_string().contains("joint 1"))
        }
        other => panic!("{other:?}"),
    }
    // clamping
    let j = JointQuintic::rest_to_rest(&q0, &SVector::<f64, 3>::new(1.0, 2.0, 3.0), 2.0).unwrap();
    assert_eq!(j.sample(f64::NAN), j.sample(0.0));
    assert_eq!(j.sample(5.0).q, SVector::<f64, 3>::new(1.0, 2.0, 3.0));
}

#[test]
fn joint_positions_beyond_the_bound_are_refused() {
    // 1e308 rad is finite but f64 spaces its neighbours 1e292 rad apart: a
    // sine there is noise. Both constructors refuse it, naming the joint and
    // the end; the bound itself is accepted.
    let zero = SVector::<f64, 3>::zeros();
    let mut far = SVector::<f64, 3>::new(0.5, 0.0, 0.0);
    far[1] = 1e308;
    let spec = ProfileSpec::Quintic { duration: 1.0 };
    match JointLine::new(&zero, &far, spec) {
        Err(e @ TrajectoryError::JointValueTooLarge { joint: 1, what: "q1", value: 1e308 }) => {
            let text = e.to_string();
            assert!(text.contains("joint 1") && text.contains("q1"), "{text}");
            assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
        }
        other => panic!("{other:?}"),
    }
    match JointQuintic::rest_to_rest(&(-far), &zero, 1.0) {
        Err(TrajectoryError::JointValueTooLarge { joint: 1, what: "q0", value: -1e308 }) => {}
        other => panic!("{other:?}"),
    }
    // Just past the bound, and exactly at it.
    far[1] = MAX_JOINT_VALUE * (1.0 + f64::EPSILON);
    assert!(matches!(
        JointLine::new(&far, &zero, spec),
        Err(TrajectoryError::JointValueTooLarge { joint: 1, what: "q0", .. })
    ));
    far[1] = MAX_JOINT_VALUE;
    let line = JointLine::new(&zero, &far, spec).expect("at the bound");
    assert_eq!(line.state(1.0).q, far);
    assert!(JointQuintic::rest_to_rest(&far, &zero, 1.0).is_ok());
}
