//! Cubic and quintic segments: boundary conditions, analytic derivatives
//! against finite differences, clamping, errors.

mod support;

use robodyn::trajectory::{Cubic, Quintic, TrajectoryError};
use robodyn_testkit::{close, Rng};

#[test]
fn cubic_meets_its_boundary_conditions() {
    let mut rng = Rng::new(0x1234_5678);
    for _ in 0..200 {
        let (p0, v0, p1, v1) = (
            rng.uniform(-3.0, 3.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(-3.0, 3.0),
            rng.uniform(-2.0, 2.0),
        );
        let t = rng.uniform(0.05, 20.0);
        let c = Cubic::new(p0, v0, p1, v1, t).unwrap();
        assert!(close(&c.position(0.0), &p0, 1e-12));
        assert!(close(&c.velocity(0.0), &v0, 1e-12));
        assert!(close(&c.position(t), &p1, 1e-12), "{} vs {}", c.position(t), p1);
        assert!(close(&c.velocity(t), &v1, 1e-12));
        // the two halves' expansions agree at the middle
        let a = c.sample(0.5 * t);
        let b = c.sample(0.5 * t * (1.0 + 1e-15));
        assert!(close(&a.position, &b.position, 1e-12));
        assert!(close(&a.velocity, &b.velocity, 1e-10));
    }
}

#[test]
fn quintic_meets_its_boundary_conditions() {
    let mut rng = Rng::new(0x9e37_79b9);
    for _ in 0..200 {
        let v: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let t = rng.uniform(0.05, 20.0);
        let q = Quintic::new(v[0], v[1], v[2], v[3], v[4], v[5], t).unwrap();
        let s0 = q.sample(0.0);
        let s1 = q.sample(t);
        assert!(close(&s0.position, &v[0], 1e-12));
        assert!(close(&s0.velocity, &v[1], 1e-12));
        assert!(close(&s0.acceleration, &v[2], 1e-12));
        assert!(close(&s1.position, &v[3], 1e-12));
        assert!(close(&s1.velocity, &v[4], 1e-12));
        assert!(close(&s1.acceleration, &v[5], 1e-12));
        let a = q.sample(0.5 * t);
        let b = q.sample(0.5 * t * (1.0 + 1e-15));
        assert!(close(&a.position, &b.position, 1e-11));
        assert!(close(&a.velocity, &b.velocity, 1e-9));
        assert!(close(&a.acceleration, &b.acceleration, 1e-8));
    }
}

#[test]
fn quintic_rest_to_rest_is_the_textbook_polynomial() {
    let (p0, p1, t) = (0.3, -1.2, 2.5);
    let q = Quintic::rest_to_rest(p0, p1, t).unwrap();
    for i in 0..=20 {
        let u = i as f64 / 20.0;
        let expect = p0 + (p1 - p0) * (10.0 * u.powi(3) - 15.0 * u.powi(4) + 6.0 * u.powi(5));
        assert!(close(&q.position(u * t), &expect, 1e-13));
    }
    // peak acceleration 10/sqrt(3) |h| / T² at u = (3 - sqrt 3)/6
    let expect = 10.0 / 3f64.sqrt() * (p1 - p0).abs() / (t * t);
    assert!(close(&q.max_abs_acceleration(), &expect, 1e-12));
}

/// Central differences: velocity from positions, acceleration from the
/// second difference of positions, jerk from accelerations.
fn check_derivatives(
    f: impl Fn(f64) -> [f64; 4],
    duration: f64,
    rng: &mut Rng,
    n: usize,
) -> Result<(), String> {
    for _ in 0..n {
        let h = 1e-4 * duration;
        let t = rng.uniform(2.0 * h, duration - 2.0 * h);
        let [p, v, a, j] = f(t);
        let [pp, _, ap, _] = f(t + h);
        let [pm, _, am, _] = f(t - h);
        let fd_v = (pp - pm) / (2.0 * h);
        let fd_a = (pp - 2.0 * p + pm) / (h * h);
        let fd_j = (ap - am) / (2.0 * h);
        let scale_v = 1.0 + v.abs() + p.abs() / duration;
        let scale_a = 1.0 + a.abs() + p.abs() / (duration * duration);
        let scale_j = 1.0 + j.abs() + a.abs() / duration;
        if (fd_v - v).abs() > 1e-6 * scale_v {
            return Err(format!("t {t}: velocity {v} vs finite difference {fd_v}"));
        }
        if (fd_a - a).abs() > 1e-5 * scale_a {
            return Err(format!("t {t}: acceleration {a} vs finite difference {fd_a}"));
        }
        if (fd_j - j).abs() > 1e-6 * scale_j {
            return Err(format!("t {t}: jerk {j} vs finite difference {fd_j}"));
        }
    }
    Ok(())
}

#[test]
fn cubic_derivatives_match_finite_differences() {
    let mut rng = Rng::new(42);
    for _ in 0..50 {
        let t = rng.uniform(0.5, 10.0);
        let c = Cubic::new(
            rng.uniform(-2.0, 2.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(-1.0, 1.0),
            t,
        )
        .unwrap();
        check_derivatives(
            |x| {
                let s = c.sample(x);
                [s.position, s.velocity, s.acceleration, s.jerk]
            },
            t,
            &mut rng,
            20,
        )
        .unwrap();
    }
}

#[test]
fn quintic_derivatives_match_finite_differences() {
    let mut rng = Rng::new(7);
    for _ in 0..50 {
        let v: [f64; 6] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let t = rng.uniform(0.5, 10.0);
        let q = Quintic::new(v[0], v[1], v[2], v[3], v[4], v[5], t).unwrap();
        check_derivatives(
            |x| {
                let s = q.sample(x);
                [s.position, s.velocity, s.acceleration, s.jerk]
            },
            t,
            &mut rng,
            20,
        )
        .unwrap();
    }
}

#[test]
fn quintic_max_abs_acceleration_is_the_sampled_maximum() {
    let mut rng = Rng::new(99);
    for _ in 0..50 {
        let v: [f64; 6] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let t = rng.uniform(0.5, 5.0);
        let q = Quintic::new(v[0], v[1], v[2], v[3], v[4], v[5], t).unwrap();
        let sampled =
            (0..=20000).map(|i| q.acceleration(t * i as f64 / 20000.0).abs()).fold(0.0, f64::max);
        let exact = q.max_abs_acceleration();
        assert!(exact >= sampled - 1e-12, "{exact} < sampled {sampled}");
        assert!(exact <= sampled * (1.0 + 1e-6) + 1e-12, "{exact} > sampled {sampled}");
    }
}

#[test]
fn time_outside_the_segment_is_clamped() {
    let q = Quintic::new(1.0, 0.5, -0.2, 2.0, -0.3, 0.1, 2.0).unwrap();
    assert_eq!(q.sample(-5.0), q.sample(0.0));
    assert_eq!(q.sample(7.0), q.sample(2.0));
    assert_eq!(q.sample(f64::NAN), q.sample(0.0));
    assert_eq!(q.sample(f64::INFINITY), q.sample(2.0));
    assert_eq!(q.sample(f64::NEG_INFINITY), q.sample(0.0));
    let c = Cubic::new(1.0, 0.5, 2.0, -0.3, 2.0).unwrap();
    assert_eq!(c.sample(f64::NAN), c.sample(0.0));
    assert_eq!(c.sample(3.0), c.sample(2.0));
}

#[test]
fn bad_durations_and_values_are_errors() {
    for t in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            Quintic::new(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, t),
            Err(TrajectoryError::InvalidDuration { .. })
        ));
        assert!(matches!(
            Cubic::new(0.0, 0.0, 1.0, 0.0, t),
            Err(TrajectoryError::InvalidDuration { .. })
        ));
    }
    match Quintic::new(0.0, 0.0, f64::NAN, 1.0, 0.0, 0.0, 1.0) {
        Err(TrajectoryError::NonFinite { what: "a0", value }) => assert!(value.is_nan()),
        other => panic!("{other:?}"),
    }
    match Quintic::new(0.0, 0.0, 0.0, f64::INFINITY, 0.0, 0.0, 1.0) {
        Err(TrajectoryError::NonFinite { what: "p1", value }) => assert_eq!(value, f64::INFINITY),
        other => panic!("{other:?}"),
    }
    match Cubic::new(0.0, f64::NAN, 1.0, 0.0, 1.0) {
        Err(TrajectoryError::NonFinite { what: "v0", value }) => assert!(value.is_nan()),
        other => panic!("{other:?}"),
    }
}

#[test]
fn unrepresentable_motions_overflow_instead_of_returning_infinity() {
    // 1 m in 1e-70 s: the fifth-order coefficient overflows
    assert_eq!(Quintic::rest_to_rest(0.0, 1.0, 1e-70), Err(TrajectoryError::Overflow));
    assert_eq!(Cubic::new(0.0, 0.0, 1e300, 0.0, 1e-10), Err(TrajectoryError::Overflow));
    // short but representable: every value finite
    let q = Quintic::rest_to_rest(0.0, 1.0, 1e-40).unwrap();
    for i in 0..=10 {
        let s = q.sample(1e-40 * i as f64 / 10.0);
        assert!(s.position.is_finite() && s.velocity.is_finite());
        assert!(s.acceleration.is_finite() && s.jerk.is_finite());
    }
}
