//! The Cartesian line: end poses, orthonormality, velocities and
//! accelerations against finite differences, the degenerate cases.

mod support;

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use robodyn::trajectory::{
    rodrigues, skew, CartesianLine, Endpoint, Profile, ProfileSpec, TrajectoryError,
};
use robodyn_testkit::Rng;
use std::f64::consts::PI;
use support::{max_abs, orthonormality_error};

fn rot_diff(a: &Rotation3<f64>, b: &Rotation3<f64>) -> f64 {
    max_abs(&(a.matrix() - b.matrix()))
}

const SPECS: [ProfileSpec; 4] = [
    ProfileSpec::TwoSegmentQuintic { duration: 3.0, peak_speed: 0.0 }, // speed set per line
    ProfileSpec::Quintic { duration: 2.5 },
    ProfileSpec::Triangular { duration: 2.0 },
    ProfileSpec::TrapezoidalWithDuration { duration: 4.0, peak_speed: 0.0 },
];

/// A feasible spec of kind `i` for a path of length `l`.
fn spec(i: usize, l: f64) -> ProfileSpec {
    match SPECS[i] {
        ProfileSpec::TwoSegmentQuintic { duration, .. } => {
            ProfileSpec::TwoSegmentQuintic { duration, peak_speed: 2.0 * l / duration }
        }
        ProfileSpec::TrapezoidalWithDuration { duration, .. } => {
            ProfileSpec::TrapezoidalWithDuration { duration, peak_speed: 1.5 * l / duration }
        }
        s => s,
    }
}

/// Checks the line's ends, orthonormality, and its rates against central
/// differences at interior times.
fn check_line(
    line: &CartesianLine,
    pi: Vector3<f64>,
    ri: Rotation3<f64>,
    pf: Vector3<f64>,
    rf: Rotation3<f64>,
    rng: &mut Rng,
) {
    let t = line.duration();
    let a = line.sample(0.0);
    let b = line.sample(t);
    assert!((a.position - pi).amax() <= 1e-12);
    assert!((b.position - pf).amax() <= 1e-12, "end {} vs {}", b.position, pf);
    assert!(rot_diff(&a.rotation, &ri) <= 1e-12);
    assert!(
        rot_diff(&b.rotation, &rf) <= 1e-12,
        "end rotation off by {}",
        rot_diff(&b.rotation, &rf)
    );
    assert!(a.velocity.amax() <= 1e-12 && b.velocity.amax() <= 1e-12);
    assert!(a.angular_velocity.amax() <= 1e-12 && b.angular_velocity.amax() <= 1e-12);
    let ramp = line.profile().peak_speed() / line.profile().peak_acceleration();
    let switches = [ramp, t - ramp];
    let smooth = !matches!(
        line.profile().kind(),
        robodyn::trajectory::ProfileKind::Trapezoidal
            | robodyn::trajectory::ProfileKind::Triangular
    );
    let h = 1e-5 * t;
    let mut n = 0;
    while n < 30 {
        let x = rng.uniform(2.0 * h, t - 2.0 * h);
        if !smooth && switches.iter().any(|s| (x - s).abs() < 3.0 * h) {
            continue;
        }
        n += 1;
        let (m, p, q) = (line.sample(x), line.sample(x + h), line.sample(x - h));
        assert!(orthonormality_error(&m.rotation) <= 1e-14);
        let l = line.length().max(line.angle());
        let vs = l / t;
        let as_ = l / (t * t);
        let fd_v = (p.position - q.position) / (2.0 * h);
        assert!((fd_v - m.velocity).amax() <= 1e-7 * vs, "velocity at {x}");
        let fd_a = (p.velocity - q.velocity) / (2.0 * h);
        assert!((fd_a - m.acceleration).amax() <= 1e-6 * as_, "acceleration at {x}");
        let fd_a2 = (p.position - m.position * 2.0 + q.position) / (h * h);
        assert!((fd_a2 - m.acceleration).amax() <= 1e-3 * as_ + 1e-6, "second difference at {x}");
        // R' Rᵀ = [ω]×
        let rdot = (p.rotation.matrix() - q.rotation.matrix()) / (2.0 * h);
        let w = rdot * m.rotation.matrix().transpose();
        let ws = line.angle() / t + 1e-12;
        assert!(
            max_abs(&(w - skew(&m.angular_velocity))) <= 1e-7 * ws + 1e-10,
            "angular velocity at {x}"
        );
        let fd_wd = (p.angular_velocity - q.angular_velocity) / (2.0 * h);
        assert!(
            (fd_wd - m.angular_acceleration).amax() <= 1e-6 * ws / t,
            "angular acceleration at {x}"
        );
    }
}

#[test]
fn random_lines_hit_both_ends_and_their_rates_match_finite_differences() {
    let mut rng = Rng::new(31);
    for n in 0..200 {
        let (pi, pf) = (rng.vector::<3>(1.0), rng.vector::<3>(1.0));
        let (ri, rf) = (rng.rotation(), rng.rotation());
        let l = (pf - pi).norm();
        let line = CartesianLine::new(pi, ri, pf, rf, spec(n % 4, l)).unwrap();
        assert!((line.length() - l).abs() <= 1e-15);
        check_line(&line, pi, ri, pf, rf, &mut rng);
        // the axis is fixed in the world and in the tool
        let mid = line.sample(0.37 * line.duration());
        let k = line.axis_world().into_inner();
        assert!((mid.rotation * line.axis().into_inner() - k).norm() <= 1e-13);
        // and omega is along it, with the normalised profile
        let s = line.profile().sample(0.37 * line.duration());
        let expect = k * (line.angle() * s.s_dot / line.profile().length());
        assert!((mid.angular_velocity - expect).norm() <= 1e-14);
    }
}

#[test]
fn no_rotation_rotation_by_pi_and_near_pi() {
    let mut rng = Rng::new(37);
    let pi = Vector3::new(0.5, -0.5, 0.5);
    let pf = Vector3::new(0.5, 0.5, 0.5);
    let flip =
        Rotation3::from_matrix_unchecked(Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0)));
    let mut cases: Vec<(Rotation3<f64>, Rotation3<f64>, f64)> = vec![
        (Rotation3::identity(), Rotation3::identity(), 0.0),
        (Rotation3::identity(), flip, PI),
    ];
    for _ in 0..20 {
        let ri = rng.rotation();
        let k = rng.unit_vector();
        cases.push((ri, ri, 0.0));
        cases.push((ri, ri * Rotation3::from_axis_angle(&k, PI), PI));
        cases.push((ri, ri * Rotation3::from_axis_angle(&k, PI - 1e-9), PI - 1e-9));
        cases.push((ri, ri * Rotation3::from_axis_angle(&k, 1e-9), 1e-9));
    }
    for (i, (ri, rf, angle)) in cases.into_iter().enumerate() {
        let line = CartesianLine::new(pi, ri, pf, rf, spec(i % 4, 1.0)).unwrap();
        assert!((line.angle() - angle).abs() <= 1e-13, "angle {} vs {angle}", line.angle());
        check_line(&line, pi, ri, pf, rf, &mut rng);
        if angle == 0.0 {
            for j in 0..=10 {
                let s = line.sample(line.duration() * j as f64 / 10.0);
                assert!(rot_diff(&s.rotation, &ri) <= 1e-15);
                assert_eq!(s.angular_velocity, Vector3::zeros());
            }
        }
    }
}

/// The line takes `R_iᵀ R_f` with nalgebra's `tr_mul`, relying on it to give
/// an exactly symmetric `Rᵀ R`: then equal orientations turn by exactly 0
/// (no spurious axis from rounding) and equal poses are no motion.
#[test]
fn equal_orientations_turn_by_exactly_zero() {
    let mut rng = Rng::new(41);
    let spec = ProfileSpec::Quintic { duration: 1.0 };
    for _ in 0..2000 {
        let r = rng.rotation();
        let p = rng.vector::<3>(1.0);
        let line = CartesianLine::new(p, r, p + rng.vector::<3>(1.0), r, spec).unwrap();
        assert_eq!(line.angle(), 0.0, "{r}");
        assert_eq!(line.axis(), Vector3::z_axis());
        assert_eq!(CartesianLine::new(p, r, p, r, spec), Err(TrajectoryError::NoMotion));
    }
}

/// A line that does not turn keeps `R_i Rodrigues(k, 0)` from its
/// construction instead of computing it per sample: every sample's rotation
/// must be, bit for bit, what the formula `R(t) = R_i Rodrigues(k, alpha
/// s/L)` gives at any fraction of the line (including the zeros' signs,
/// which decide `atan2` in the inverse kinematics of a tool held at pi).
#[test]
fn a_line_that_does_not_turn_holds_the_formulas_rotation_bit_for_bit() {
    let bits = |r: &Rotation3<f64>| r.matrix().map(f64::to_bits);
    let mut rng = Rng::new(43);
    let spec = ProfileSpec::Quintic { duration: 2.0 };
    let down = Rotation3::from_euler_angles(PI, 0.0, 0.0);
    let quarter = Rotation3::from_euler_angles(0.0, -PI / 2.0, PI);
    let mut held = vec![down, quarter, Rotation3::identity()];
    held.extend((0..200).map(|_| rng.rotation()));
    for r in held {
        let p = rng.vector::<3>(1.0);
        let line = CartesianLine::new(p, r, p + rng.vector::<3>(1.0), r, spec).unwrap();
        assert_eq!(line.angle(), 0.0);
        let times = [0.0, 1e-9, 0.3, 1.0, 1.7, 2.0, -1.0, 5.0, f64::NAN, f64::INFINITY];
        for (k, t) in times.into_iter().enumerate() {
            let fraction = [0.0, -0.0, 0.25, 1.0][k % 4];
            let formula = r * rodrigues(&line.axis(), line.angle() * fraction);
            let sample = line.sample(t);
            assert_eq!(bits(&sample.rotation), bits(&formula), "{r} at t = {t}");
            assert_eq!(sample.angular_velocity, Vector3::zeros());
        }
    }
    // And one that turns still turns.
    let turning = CartesianLine::new(Vector3::zeros(), down, Vector3::x(), quarter, spec).unwrap();
    assert!(rot_diff(&turning.sample(1.0).rotation, &down) > 0.1);
    assert!(rot_diff(&turning.sample(2.0).rotation, &quarter) < 1e-12);
}

#[test]
fn the_scenario_line() {
    // [500, -500, 500] mm to [500, 500, 500] mm in 7.29 s, 0.27 m/s peak, tool down
    let down = Rotation3::from_euler_angles(PI, 0.0, 0.0);
    let (pi, pf) = (Vector3::new(0.5, -0.5, 0.5), Vector3::new(0.5, 0.5, 0.5));
    let line = CartesianLine::new(
        pi,
        down,
        pf,
        down,
        ProfileSpec::TwoSegmentQuintic { duration: 7.29, peak_speed: 0.27 },
    )
    .unwrap();
    assert_eq!(line.length(), 1.0);
    assert_eq!(line.angle(), 0.0);
    let mid = line.sample(7.29 / 2.0);
    assert!((mid.position - Vector3::new(0.5, 0.0, 0.5)).amax() <= 1e-15);
    assert!((mid.velocity - Vector3::new(0.0, 0.27, 0.0)).amax() <= 1e-15);
    let peak = (0..=10000)
        .map(|i| line.sample(7.29 * i as f64 / 1e4).acceleration.norm())
        .fold(0.0, f64::max);
    assert!((peak - 0.111).abs() < 0.0005, "{peak}");
    // eq. 20 and the isometry agree
    let h = mid.homogeneous();
    assert_eq!(h[(1, 3)], mid.position.y);
    assert_eq!(h[(3, 3)], 1.0);
    assert!((mid.pose().to_homogeneous() - h).amax() <= 1e-15);
    // from isometries too
    let iso = |p: Vector3<f64>| {
        Isometry3::from_parts(Translation3::from(p), UnitQuaternion::from_rotation_matrix(&down))
    };
    let line2 = CartesianLine::from_isometries(
        &iso(pi),
        &iso(pf),
        ProfileSpec::TwoSegmentQuintic { duration: 7.29, peak_speed: 0.27 },
    )
    .unwrap();
    assert!((line2.sample(2.0).position - line.sample(2.0).position).amax() <= 1e-15);
}

#[test]
fn pure_reorientation_runs_the_profile_over_the_angle() {
    let mut rng = Rng::new(41);
    let p = Vector3::new(0.1, 0.2, 0.3);
    let ri = rng.rotation();
    let k = rng.unit_vector();
    let rf = ri * Rotation3::from_axis_angle(&k, 1.2);
    // triangle over 1.2 rad in 2 s: peak 1.2 rad/s
    let line = CartesianLine::new(p, ri, p, rf, ProfileSpec::Triangular { duration: 2.0 }).unwrap();
    assert!(!line.translates());
    assert!((line.profile().length() - 1.2).abs() <= 1e-14);
    let mid = line.sample(1.0);
    assert!((mid.angular_velocity.norm() - 1.2).abs() <= 1e-13);
    assert_eq!(mid.position, p);
    assert_eq!(mid.velocity, Vector3::zeros());
    check_line(&line, p, ri, p, rf, &mut rng);
    // the two-segment speed limit is then in rad/s: 5/2 * 1.2 / 2 = 1.5
    assert!(matches!(
        CartesianLine::new(
            p,
            ri,
            p,
            rf,
            ProfileSpec::TwoSegmentQuintic { duration: 2.0, peak_speed: 1.6 }
        ),
        Err(TrajectoryError::PeakSpeedTooHigh { .. })
    ));
}

#[test]
fn degenerate_and_invalid_lines_are_errors() {
    let r = Rotation3::from_euler_angles(0.3, -0.2, 1.0);
    let p = Vector3::new(0.5, 0.0, 0.2);
    let spec = ProfileSpec::Quintic { duration: 1.0 };
    assert_eq!(CartesianLine::new(p, r, p, r, spec), Err(TrajectoryError::NoMotion));
    let squashed = Rotation3::from_matrix_unchecked(r.matrix() * 1.001);
    match CartesianLine::new(p, r, p + Vector3::x(), squashed, spec) {
        Err(TrajectoryError::NotARotation { pose: Endpoint::End, deviation }) => {
            assert!(deviation > 1e-3)
        }
        other => panic!("{other:?}"),
    }
    let mirror =
        Rotation3::from_matrix_unchecked(Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0)));
    assert!(matches!(
        CartesianLine::new(p, mirror, p + Vector3::x(), r, spec),
        Err(TrajectoryError::NotARotation { pose: Endpoint::Start, .. })
    ));
    let nan = Rotation3::from_matrix_unchecked(Matrix3::from_element(f64::NAN));
    match CartesianLine::new(p, nan, p + Vector3::x(), r, spec) {
        Err(TrajectoryError::NotARotation { deviation, .. }) => assert!(!deviation.is_nan()),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        CartesianLine::new(Vector3::new(f64::NAN, 0.0, 0.0), r, p, r, spec),
        Err(TrajectoryError::NonFinite { what: "start position", .. })
    ));
    // profile errors pass through: 1 m in 1 s needs at least 5/3 m/s
    assert!(matches!(
        CartesianLine::new(
            p,
            r,
            p + Vector3::x(),
            r,
            ProfileSpec::TwoSegmentQuintic { duration: 1.0, peak_speed: 1.0 }
        ),
        Err(TrajectoryError::PeakSpeedTooLow { .. })
    ));
    // a ready-made profile must fit the line
    let prof = Profile::quintic(2.0, 1.0).unwrap();
    assert!(matches!(
        CartesianLine::with_profile(p, r, p + Vector3::x(), r, prof),
        Err(TrajectoryError::ProfileLengthMismatch { .. })
    ));
    let prof = Profile::quintic(1.0, 1.0).unwrap();
    let line = CartesianLine::with_profile(p, r, p + Vector3::x(), r, prof).unwrap();
    assert_eq!(line.sample(1.0).position, p + Vector3::x());
}

#[test]
fn samples_are_clamped_and_finite() {
    let mut rng = Rng::new(43);
    let (pi, pf, ri, rf) =
        (rng.vector::<3>(1.0), rng.vector::<3>(1.0), rng.rotation(), rng.rotation());
    let line = CartesianLine::new(pi, ri, pf, rf, ProfileSpec::Quintic { duration: 2.0 }).unwrap();
    assert_eq!(line.sample(f64::NAN), line.sample(0.0));
    assert_eq!(line.sample(-3.0), line.sample(0.0));
    assert_eq!(line.sample(f64::INFINITY), line.sample(2.0));
}
