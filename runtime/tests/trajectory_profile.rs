//! Speed profiles: boundary conditions, continuity, finite differences, peak
//! values, feasibility limits and their errors.

mod support;

use robodyn::trajectory::{Profile, ProfileKind, ProfileSpec, Quintic, TrajectoryError};
use robodyn_testkit::Rng;

/// The scenario: |Pf - Pi| = 1 m in 7.29 s at 0.27 m/s peak.
fn scenario() -> Profile {
    Profile::two_segment_quintic(1.0, 7.29, 0.27).unwrap()
}

fn all_profiles() -> Vec<Profile> {
    vec![
        scenario(),
        Profile::two_segment_quintic(2.0, 3.0, 1.5).unwrap(),
        Profile::two_segment_quintic_midpoint_speed(2.0, 3.0, 0.5).unwrap(),
        Profile::quintic(1.7, 4.0).unwrap(),
        Profile::trapezoidal(1.0, 0.3, 0.2).unwrap(),
        Profile::trapezoidal_with_duration(1.0, 5.0, 0.3).unwrap(),
        Profile::triangular(0.8, 2.0).unwrap(),
    ]
}

#[test]
fn every_profile_starts_and_ends_at_rest() {
    for p in all_profiles() {
        let (l, t) = (p.length(), p.duration());
        let a = p.sample(0.0);
        let b = p.sample(t);
        assert!(a.s.abs() <= 1e-12 && a.s_dot.abs() <= 1e-12, "{:?} start {a:?}", p.kind());
        assert!((b.s - l).abs() <= 1e-12 && b.s_dot.abs() <= 1e-12, "{:?} end {b:?}", p.kind());
        match p.kind() {
            // smooth profiles also start and end with zero acceleration
            ProfileKind::Quintic | ProfileKind::TwoSegmentQuintic => {
                assert!(a.s_ddot.abs() <= 1e-12 && b.s_ddot.abs() <= 1e-12, "{:?}", p.kind());
            }
            // ramps: ±a at the ends
            ProfileKind::Trapezoidal | ProfileKind::Triangular => {
                assert!((a.s_ddot - p.peak_acceleration()).abs() <= 1e-12);
                assert!((b.s_ddot + p.peak_acceleration()).abs() <= 1e-12);
            }
        }
        // s stays in [0, L] and never runs backwards
        let mut prev = 0.0;
        for i in 0..=2000 {
            let x = p.sample(t * i as f64 / 2000.0);
            assert!(x.s >= prev - 1e-15 && x.s <= l + 1e-15, "{:?} at {i}: {}", p.kind(), x.s);
            assert!(x.s_dot >= -1e-15);
            assert!(x.s_dot <= p.peak_speed() * (1.0 + 1e-12));
            assert!(x.s_ddot.abs() <= p.peak_acceleration() * (1.0 + 1e-12));
            prev = x.s;
        }
    }
}

#[test]
fn two_segment_quintic_hits_the_split_conditions_continuously() {
    let mut rng = Rng::new(3);
    for _ in 0..100 {
        let l = rng.uniform(0.1, 3.0);
        let t = rng.uniform(0.5, 10.0);
        let v = rng.uniform(5.0 / 3.0, 2.5) * l / t;
        let p = Profile::two_segment_quintic(l, t, v).unwrap();
        let tc = 0.5 * t;
        let mid = p.sample(tc);
        assert!((mid.s - 0.5 * l).abs() <= 1e-12);
        assert!((mid.s_dot - v).abs() <= 1e-12);
        assert!(mid.s_ddot.abs() <= 1e-12);
        // just either side: the second half is the first's mirror, continuous
        let eps = 1e-13 * t;
        let (a, b) = (p.sample(tc - eps), p.sample(tc + eps));
        assert!((a.s - b.s).abs() <= 2.0 * v * eps + 1e-13);
        assert!((a.s_dot - b.s_dot).abs() <= 1e-11 * l / t);
        assert!((a.s_ddot - b.s_ddot).abs() <= 1e-9 * l / (t * t), "{a:?} {b:?}");
        // mirror symmetry: s(t) + s(T - t) = L, s'(t) = s'(T - t), s''(t) = -s''(T - t)
        let x = rng.uniform(0.0, tc);
        let (e, f) = (p.sample(x), p.sample(t - x));
        assert!((e.s + f.s - l).abs() <= 1e-12);
        assert!((e.s_dot - f.s_dot).abs() <= 1e-12);
        assert!((e.s_ddot + f.s_ddot).abs() <= 1e-12);
    }
}

#[test]
fn two_segment_first_half_is_the_method_polynomial() {
    // method.md: u = t/tc, P = L/2, W = v tc, c3 = 10P - 4W, c4 = -15P + 7W, c5 = 6P - 3W
    let (l, t, v) = (1.0, 7.29, 0.27);
    let p = scenario();
    let tc = t / 2.0;
    let (pp, w) = (l / 2.0, v * tc);
    let (c3, c4, c5) = (10.0 * pp - 4.0 * w, -15.0 * pp + 7.0 * w, 6.0 * pp - 3.0 * w);
    for i in 0..=50 {
        let u = i as f64 / 50.0;
        let expect = c3 * u.powi(3) + c4 * u.powi(4) + c5 * u.powi(5);
        assert!((p.s(u * tc) - expect).abs() <= 1e-13, "u {u}");
    }
}

#[test]
fn scenario_peak_speed_and_acceleration() {
    let p = scenario();
    assert!((p.peak_speed() - 0.27).abs() <= 1e-15);
    assert!((p.s_dot(7.29 / 2.0) - 0.27).abs() <= 1e-15);
    let a = p.peak_acceleration();
    assert!((a - 0.111).abs() < 0.0005, "peak acceleration {a}");
    // and it is the true maximum of |s''|
    let sampled = (0..=100_000).map(|i| p.s_ddot(7.29 * i as f64 / 1e5).abs()).fold(0.0, f64::max);
    assert!(a >= sampled && a <= sampled + 1e-9, "{a} vs sampled {sampled}");
    // the single quintic and the triangle differ (method.md)
    assert!((Profile::quintic(1.0, 7.29).unwrap().peak_speed() - 15.0 / 8.0 / 7.29).abs() < 1e-15);
    assert!((Profile::triangular(1.0, 7.29).unwrap().peak_speed() - 2.0 / 7.29).abs() < 1e-15);
}

#[test]
fn triangular_and_trapezoid_peaks() {
    let (l, t) = (0.8, 2.0);
    let tri = Profile::triangular(l, t).unwrap();
    assert_eq!(tri.kind(), ProfileKind::Triangular);
    assert!((tri.peak_speed() - 2.0 * l / t).abs() <= 1e-15);
    assert!((tri.s_dot(t / 2.0) - 2.0 * l / t).abs() <= 1e-15);
    assert!((tri.s(t / 2.0) - l / 2.0).abs() <= 1e-15);
    assert!((tri.peak_acceleration() - 4.0 * l / (t * t)).abs() <= 1e-15);

    // from v and a: T = L/v + v/a, cruise at v between the ramps
    let (l, v, a) = (1.0, 0.3, 0.2);
    let tr = Profile::trapezoidal(l, v, a).unwrap();
    let t = l / v + v / a;
    assert!((tr.duration() - t).abs() <= 1e-14);
    let ta = v / a;
    for i in 0..=10 {
        let x = ta + (t - 2.0 * ta) * i as f64 / 10.0;
        assert!((tr.s_dot(x) - v).abs() <= 1e-14, "cruise speed at {x}: {}", tr.s_dot(x));
    }
    assert!((tr.s_ddot(0.5 * ta) - a).abs() <= 1e-15);
    assert!((tr.s_ddot(t - 0.5 * ta) + a).abs() <= 1e-15);
    assert!((tr.s(ta) - v * v / (2.0 * a)).abs() <= 1e-14);

    // from T and v: a = v / (T - L/v)
    let (l, t, v) = (1.0, 5.0, 0.3);
    let tr = Profile::trapezoidal_with_duration(l, t, v).unwrap();
    let ta = t - l / v;
    assert!((tr.peak_acceleration() - v / ta).abs() <= 1e-14);
    assert!((tr.s_dot(t / 2.0) - v).abs() <= 1e-15);
    assert!((tr.s(t) - l).abs() <= 1e-15);
    // at v = 2L/T it is the triangle
    let lim = Profile::trapezoidal_with_duration(l, t, 2.0 * l / t).unwrap();
    let tri = Profile::triangular(l, t).unwrap();
    for i in 0..=20 {
        let x = t * i as f64 / 20.0;
        assert!((lim.s(x) - tri.s(x)).abs() <= 1e-14);
    }
    // v²/a = L exactly: also a triangle, no cruise
    let tr = Profile::trapezoidal(1.0, 0.5, 0.25).unwrap();
    assert!((tr.duration() - 4.0).abs() <= 1e-15);
    assert!((tr.s(2.0) - 0.5).abs() <= 1e-15);
}

#[test]
fn profile_derivatives_match_finite_differences() {
    let mut rng = Rng::new(11);
    for p in all_profiles() {
        let t = p.duration();
        let h = 1e-4 * t;
        // ramp switch times, where s'' jumps
        let switches: Vec<f64> = match p.kind() {
            ProfileKind::Trapezoidal | ProfileKind::Triangular => {
                let ta = p.peak_speed() / p.peak_acceleration();
                vec![ta, t - ta]
            }
            _ => vec![],
        };
        let mut n = 0;
        while n < 200 {
            let x = rng.uniform(2.0 * h, t - 2.0 * h);
            if switches.iter().any(|s| (x - s).abs() < 3.0 * h) {
                continue;
            }
            n += 1;
            let (m, a, b) = (p.sample(x), p.sample(x - h), p.sample(x + h));
            let fd_v = (b.s - a.s) / (2.0 * h);
            let fd_a = (b.s - 2.0 * m.s + a.s) / (h * h);
            let scale = p.length() / t;
            assert!(
                (fd_v - m.s_dot).abs() <= 1e-6 * scale,
                "{:?} t {x} {} {fd_v}",
                p.kind(),
                m.s_dot
            );
            assert!(
                (fd_a - m.s_ddot).abs() <= 1e-4 * scale / t,
                "{:?} t {x}: {} vs {fd_a}",
                p.kind(),
                m.s_ddot
            );
            // first differences with a finer step
            let k = 0.1 * h;
            let (c, d) = (p.sample(x - k), p.sample(x + k));
            let fd_v = (d.s - c.s) / (2.0 * k);
            assert!((fd_v - m.s_dot).abs() <= 1e-8 * scale, "{:?} t {x}", p.kind());
            let fd_acc = (d.s_dot - c.s_dot) / (2.0 * k);
            assert!((fd_acc - m.s_ddot).abs() <= 1e-6 * scale / t, "{:?} t {x}", p.kind());
        }
    }
}

#[test]
fn two_segment_speed_limits_are_errors() {
    let (l, t) = (1.0, 7.29);
    let mean = l / t;
    // just below 5/3 of the mean speed: the speed would peak before the midpoint
    match Profile::two_segment_quintic(l, t, 1.66 * mean) {
        Err(TrajectoryError::PeakSpeedTooLow { profile, min_speed, peak_speed, .. }) => {
            assert_eq!(profile, ProfileKind::TwoSegmentQuintic);
            assert!((min_speed - 5.0 / 3.0 * mean).abs() < 1e-15);
            assert!((peak_speed - 1.66 * mean).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    // below the mean speed: cannot cover L in T at all
    assert!(matches!(
        Profile::two_segment_quintic(l, t, 0.1),
        Err(TrajectoryError::PeakSpeedTooLow { .. })
    ));
    // just above 5/2 of it: backwards after the start
    match Profile::two_segment_quintic(l, t, 2.51 * mean) {
        Err(TrajectoryError::PeakSpeedTooHigh { max_speed, .. }) => {
            assert!((max_speed - 2.5 * mean).abs() < 1e-15)
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Profile::two_segment_quintic_midpoint_speed(l, t, 2.51 * mean),
        Err(TrajectoryError::PeakSpeedTooHigh { .. })
    ));
    assert!(matches!(
        Profile::two_segment_quintic_midpoint_speed(l, t, -0.01),
        Err(TrajectoryError::InvalidSpeed { .. })
    ));
    // both limits themselves are admissible
    assert!(Profile::two_segment_quintic(l, t, 5.0 / 3.0 * mean).is_ok());
    assert!(Profile::two_segment_quintic(l, t, 2.5 * mean).is_ok());
    assert!(Profile::two_segment_quintic_midpoint_speed(l, t, 0.0).is_ok());
    // the message gives the numbers
    let msg = Profile::two_segment_quintic(l, t, 0.5).unwrap_err().to_string();
    assert!(msg.contains("0.5") && msg.contains("7.29") && msg.contains("backwards"), "{msg}");
}

#[test]
fn two_segment_limits_are_exact() {
    let (l, t) = (1.0, 2.0);
    let mean = l / t;
    let tc = t / 2.0;
    let max_speed_on_first_half = |v: f64| {
        let q = Quintic::new(0.0, 0.0, 0.0, l / 2.0, v, 0.0, tc).unwrap();
        (0..=10000).map(|i| q.velocity(tc * i as f64 / 1e4)).fold(f64::MIN, f64::max)
    };
    let min_speed_on_first_half = |v: f64| {
        let q = Quintic::new(0.0, 0.0, 0.0, l / 2.0, v, 0.0, tc).unwrap();
        (1..10000).map(|i| q.velocity(tc * i as f64 / 1e4)).fold(f64::MAX, f64::min)
    };
    // inside [5/3, 5/2]: the midpoint speed is the peak, s' >= 0
    for r in [5.0 / 3.0, 1.8, 2.0, 2.3, 2.5] {
        let v = r * mean;
        assert!(max_speed_on_first_half(v) <= v * (1.0 + 1e-12), "r {r}");
        assert!(min_speed_on_first_half(v) >= -1e-15, "r {r}");
    }
    // just below 5/3 the speed overshoots v before the midpoint, and the
    // midpoint-speed profile reports the true peak
    let v = 1.6 * mean;
    let over = max_speed_on_first_half(v);
    assert!(over > v * (1.0 + 1e-6), "r 1.6: {over}");
    let p = Profile::two_segment_quintic_midpoint_speed(l, t, v).unwrap();
    assert!(p.peak_speed() >= over && p.peak_speed() <= over * (1.0 + 1e-8));
    // just above 5/2 the speed goes negative after the start
    assert!(min_speed_on_first_half(2.55 * mean) < 0.0);
    // monotone all the way down to a zero midpoint speed
    assert!(min_speed_on_first_half(0.0) >= -1e-15);
    assert!(min_speed_on_first_half(-0.01) < 0.0);
}

#[test]
fn trapezoid_limits_are_errors() {
    // v²/a = 0.09/0.05 = 1.8 > L = 1
    match Profile::trapezoidal(1.0, 0.3, 0.05) {
        Err(TrajectoryError::PeakSpeedUnreachable { max_speed, .. }) => {
            assert!((max_speed - 0.05f64.sqrt()).abs() < 1e-15)
        }
        other => panic!("{other:?}"),
    }
    // not faster than the mean speed 0.2
    match Profile::trapezoidal_with_duration(1.0, 5.0, 0.2) {
        Err(TrajectoryError::PeakSpeedTooLow { profile, min_speed, .. }) => {
            assert_eq!(profile, ProfileKind::Trapezoidal);
            assert!((min_speed - 0.2).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    // faster than the triangle's 0.4
    match Profile::trapezoidal_with_duration(1.0, 5.0, 0.41) {
        Err(TrajectoryError::PeakSpeedTooHigh { max_speed, .. }) => {
            assert!((max_speed - 0.4).abs() < 1e-15)
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Profile::trapezoidal(1.0, 0.3, 0.0),
        Err(TrajectoryError::InvalidAcceleration { .. })
    ));
    assert!(matches!(
        Profile::trapezoidal(1.0, -0.3, 1.0),
        Err(TrajectoryError::InvalidSpeed { .. })
    ));
    let msg = Profile::trapezoidal(1.0, 0.3, 0.05).unwrap_err().to_string();
    assert!(msg.contains("0.3") && msg.contains("0.05"), "{msg}");
}

#[test]
fn bad_lengths_and_durations_are_errors() {
    for l in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(Profile::quintic(l, 1.0), Err(TrajectoryError::InvalidLength { .. })));
        assert!(matches!(Profile::triangular(l, 1.0), Err(TrajectoryError::InvalidLength { .. })));
        assert!(matches!(
            Profile::two_segment_quintic(l, 1.0, 1.0),
            Err(TrajectoryError::InvalidLength { .. })
        ));
    }
    for t in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(Profile::quintic(1.0, t), Err(TrajectoryError::InvalidDuration { .. })));
        assert!(matches!(
            Profile::trapezoidal_with_duration(1.0, t, 1.0),
            Err(TrajectoryError::InvalidDuration { .. })
        ));
    }
    assert!(matches!(
        Profile::two_segment_quintic(1.0, 1.0, f64::NAN),
        Err(TrajectoryError::InvalidSpeed { .. })
    ));
}

#[test]
fn spec_builds_the_same_profile() {
    let p = ProfileSpec::TwoSegmentQuintic { duration: 7.29, peak_speed: 0.27 }.build(1.0).unwrap();
    assert_eq!(p, scenario());
    assert_eq!(
        Profile::new(1.0, ProfileSpec::Trapezoidal { peak_speed: 0.3, peak_acceleration: 0.2 }),
        Profile::trapezoidal(1.0, 0.3, 0.2)
    );
}

#[test]
fn profiles_clamp_time_and_never_return_nan() {
    for p in all_profiles() {
        for t in [f64::NAN, -1.0, f64::NEG_INFINITY] {
            assert_eq!(p.sample(t), p.sample(0.0));
        }
        for t in [p.duration() + 1.0, f64::INFINITY] {
            assert_eq!(p.sample(t), p.sample(p.duration()));
        }
    }
}

#[test]
fn ratios_that_overflow_are_said_so_not_written_inf() {
    // Finite inputs whose ratio is not: a length of 1e9 in 1e-300 s, a
    // peak speed of 1e9 at an acceleration of 1e-300.
    let too_short = Profile::two_segment_quintic(1e9, 1e-300, 1.0).unwrap_err();
    assert!(matches!(too_short, TrajectoryError::PeakSpeedTooLow { .. }), "{too_short:?}");
    let msg = too_short.to_string();
    assert!(msg.contains("the mean speed (length / duration) overflows f64"), "{msg}");
    assert!(msg.contains("1000000000") && msg.contains("1e-300 s"), "{msg}");
    let unreachable = Profile::trapezoidal(1.0, 1e9, 1e-300).unwrap_err();
    assert!(matches!(unreachable, TrajectoryError::PeakSpeedUnreachable { .. }), "{unreachable:?}");
    let msg = unreachable.to_string();
    assert!(msg.contains("take a length v²/a beyond f64's range)"), "{msg}");
    for msg in [too_short.to_string(), msg] {
        assert!(!msg.contains("inf") && !msg.contains("NaN"), "{msg}");
    }
    // A ratio that fits is still written out.
    let msg = Profile::trapezoidal(1.0, 0.3, 0.05).unwrap_err().to_string();
    assert!(msg.contains("v²/a = 1.79999"), "{msg}");
}
