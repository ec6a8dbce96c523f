//! Path statistics: energy, RMS and peak power against closed forms, the
//! trapezoidal rule, time series, limit violations and rejected samples.

use robodyn::analysis::{LimitKind, PathStatistics, SampleError};
use robodyn::model::JointLimits;
use robodyn::nalgebra::SVector;

type V1 = SVector<f64, 1>;

fn v1(x: f64) -> V1 {
    V1::new(x)
}

/// Feeds a one-joint motion `q(t)` with constant torque at `times`.
fn feed(
    times: &[f64],
    q: impl Fn(f64) -> (f64, f64, f64),
    tau: impl Fn(f64) -> f64,
) -> PathStatistics<1> {
    let mut stats = PathStatistics::<1>::new();
    for &t in times {
        let (p, v, a) = q(t);
        stats.push(t, &v1(p), &v1(v), &v1(a), &v1(tau(t))).unwrap();
    }
    stats
}

fn uniform_times(duration: f64, samples: usize) -> Vec<f64> {
    (0..samples).map(|k| duration * k as f64 / (samples - 1) as f64).collect()
}

#[test]
fn constant_torque_energy_is_torque_times_angle_and_rms_is_the_torque() {
    // Constant acceleration from rest: qd linear in t, so P = tau qd is linear
    // and the trapezoid is exact.
    let (alpha, tau, duration) = (0.3, 2.5, 2.0);
    let motion = |t: f64| (0.1 + 0.5 * alpha * t * t, alpha * t, alpha);
    let stats = feed(&uniform_times(duration, 101), motion, |_| tau);
    let s = stats.joint(0).unwrap();
    let travelled = 0.5 * alpha * duration * duration;
    assert!((s.energy - tau * travelled).abs() < 1e-12, "{} vs {}", s.energy, tau * travelled);
    assert!((s.net_work - tau * travelled).abs() < 1e-12);
    assert!((s.rms_torque - tau).abs() < 1e-12);
    assert!((s.peak_power - tau * alpha * duration).abs() < 1e-12);
    assert!((s.max_velocity - alpha * duration).abs() < 1e-15);
    assert_eq!(s.max_acceleration, alpha);
    assert_eq!(s.max_torque, tau);
    assert_eq!(s.min_position, 0.1);
    assert!((s.max_position - (0.1 + travelled)).abs() < 1e-15);
    assert_eq!(stats.duration(), duration);
    assert_eq!(stats.samples(), 101);
}

#[test]
fn braking_costs_energy_too_and_net_work_keeps_the_sign() {
    // Decelerating joint: the torque opposes the motion, P < 0.
    let (tau, duration) = (-1.5, 3.0);
    let motion = |t: f64| (0.4 * t - 0.05 * t * t, 0.4 - 0.1 * t, -0.1);
    let stats = feed(&uniform_times(duration, 31), motion, |_| tau);
    let s = stats.joint(0).unwrap();
    let travelled = 0.4 * duration - 0.05 * duration * duration;
    assert!(travelled > 0.0);
    assert!((s.energy - tau.abs() * travelled).abs() < 1e-12);
    assert!((s.net_work - tau * travelled).abs() < 1e-12);
    assert!((s.peak_power - 0.6).abs() < 1e-12, "|tau qd| largest at t = 0: {}", s.peak_power);
}

#[test]
fn energy_of_a_smooth_monotone_motion_converges_to_torque_times_angle() {
    // Rest-to-rest quintic: qd is not linear, the trapezoid converges as dt².
    let (span, duration, tau) = (1.2, 2.0, 3.0);
    let motion = |t: f64| {
        let u = t / duration;
        let s = 10.0 * u.powi(3) - 15.0 * u.powi(4) + 6.0 * u.powi(5);
        let sd = (30.0 * u.powi(2) - 60.0 * u.powi(3) + 30.0 * u.powi(4)) / duration;
        let sdd = (60.0 * u - 180.0 * u.powi(2) + 120.0 * u.powi(3)) / (duration * duration);
        (span * s, span * sd, span * sdd)
    };
    let coarse = feed(&uniform_times(duration, 21), motion, |_| tau).joint(0).unwrap();
    let fine = feed(&uniform_times(duration, 2001), motion, |_| tau).joint(0).unwrap();
    let exact = tau * span;
    assert!((fine.energy - exact).abs() < 1e-5, "{} vs {exact}", fine.energy);
    assert!((coarse.energy - exact).abs() > (fine.energy - exact).abs());
    assert!((fine.max_velocity - 1.875 * span / duration).abs() < 1e-12, "peak at the midpoint");
    assert!((fine.rms_torque - tau).abs() < 1e-12);
}

#[test]
fn the_trapezoid_is_exact_for_a_linear_power_profile_at_uneven_times() {
    // tau = 1, qd = a + b t > 0: P linear, E = a T + b T² / 2.
    let (a, b) = (0.2, 0.7);
    let times = [0.0, 0.05, 0.3, 0.31, 0.9, 1.4, 1.45, 2.2, 3.0];
    let stats = feed(&times, |t| (0.0, a + b * t, b), |_| 1.0);
    let t = 3.0;
    let s = stats.joint(0).unwrap();
    assert!((s.energy - (a * t + 0.5 * b * t * t)).abs() < 1e-13);
    assert_eq!(s.peak_power, a + b * t);
}

#[test]
fn energy_is_the_trapezoid_of_the_absolute_power_at_the_samples() {
    // P changes sign: energy = sum (|P_k| + |P_k+1|) dt / 2 as documented,
    // >= |net work|, and the RMS is the trapezoid of tau².
    let times = [0.0, 1.0, 2.0, 4.0];
    let taus = [1.0, -2.0, 3.0, 0.5];
    let qds = [1.0, 1.0, -1.0, 2.0];
    let mut stats = PathStatistics::<1>::new();
    for k in 0..4 {
        stats.push(times[k], &v1(0.0), &v1(qds[k]), &v1(0.0), &v1(taus[k])).unwrap();
    }
    let p: Vec<f64> = (0..4).map(|k| taus[k] * qds[k]).collect(); // 1, -2, -3, 1
    let mut energy = 0.0;
    let mut work = 0.0;
    let mut tau2 = 0.0;
    for k in 0..3 {
        let dt = times[k + 1] - times[k];
        energy += 0.5 * dt * (p[k].abs() + p[k + 1].abs());
        work += 0.5 * dt * (p[k] + p[k + 1]);
        tau2 += 0.5 * dt * (taus[k].powi(2) + taus[k + 1].powi(2));
    }
    let s = stats.joint(0).unwrap();
    assert_eq!(s.energy, energy);
    assert_eq!(s.net_work, work);
    assert!(s.energy > s.net_work.abs());
    assert!((s.rms_torque - (tau2 / 4.0).sqrt()).abs() < 1e-15);
    assert_eq!(s.peak_power, 3.0);
    assert_eq!(s.max_torque, 3.0);
}

#[test]
fn the_cumulative_energy_is_a_running_time_series() {
    let mut stats = PathStatistics::<2>::new();
    let mut series = Vec::new();
    for k in 0..=100 {
        let t = k as f64 * 0.01;
        let q = SVector::<f64, 2>::new(t, -t);
        let qd = SVector::<f64, 2>::new(1.0, -1.0);
        let tau = SVector::<f64, 2>::new((3.0 * t).sin(), 2.0);
        stats.push(t, &q, &qd, &SVector::zeros(), &tau).unwrap();
        series.push(stats.cumulative_energy());
    }
    assert_eq!(series[0], SVector::<f64, 2>::zeros());
    for w in series.windows(2) {
        assert!(w[1][0] >= w[0][0] && w[1][1] >= w[0][1]);
    }
    let last = series.last().unwrap();
    assert_eq!(last[0], stats.joint(0).unwrap().energy);
    assert!((last[1] - 2.0).abs() < 1e-12, "joint 2: |2 * -1| over 1 s");
    assert!((stats.total_energy() - (last[0] + last[1])).abs() < 1e-15);
    // ∫ |sin 3t| dt over [0, 1] = (1 - cos 3) / 3 (sin 3t > 0 there)
    assert!((last[0] - (1.0 - 3f64.cos()) / 3.0).abs() < 1e-4);
}

#[test]
fn limit_violations_name_the_joint_the_worst_value_and_its_time() {
    let limits = [
        JointLimits { position: Some([-1.0, 1.0]), ..JointLimits::default() },
        JointLimits { velocity: Some(0.5), effort: Some(10.0), ..JointLimits::default() },
        JointLimits { acceleration: Some(2.0), ..JointLimits::default() },
    ];
    let mut stats = PathStatistics::with_limits(limits);
    // joint 1: q = 1.2 sin(t) beyond +1 around t = pi/2 and -1 around 3pi/2;
    // joint 2: qd = 0.8 t/T peaks at the end, tau = -12 at t = 2.0 only;
    // joint 3: qdd = 1.0, except 2.5 at t = 1.5 and 3.0 at t = 1.6.
    let samples = 401;
    let duration = 5.0;
    for k in 0..samples {
        let t = duration * k as f64 / (samples - 1) as f64;
        let q = SVector::<f64, 3>::new(1.2 * t.sin(), 0.0, 0.0);
        let qd = SVector::<f64, 3>::new(0.0, 0.8 * t / duration, 0.0);
        let qdd_3 = if k == 120 {
            2.5
        } else if k == 128 {
            3.0
        } else {
            1.0
        };
        let qdd = SVector::<f64, 3>::new(0.0, 0.0, qdd_3);
        let tau = SVector::<f64, 3>::new(0.0, if k == 160 { -12.0 } else { 1.0 }, 0.0);
        stats.push(t, &q, &qd, &qdd, &tau).unwrap();
    }
    let step = duration / (samples - 1) as f64;

    let p = stats.violation(0, LimitKind::Position).expect("joint 1 position");
    assert_eq!(p.joint, 0);
    // q(t) = 1.2 sin t: worst at the sample nearest 3 pi / 2 or pi / 2 (both
    // reach 1.2 up to sampling); the value and the bound it crossed agree.
    assert!((p.value.abs() - 1.2).abs() < 1e-4, "{p:?}");
    assert_eq!(p.limit, p.value.signum());
    assert!((p.excess() - 0.2).abs() < 1e-4);
    let first = (1.0f64 / 1.2).asin();
    assert!(p.first_time >= first && p.first_time < first + step, "{}", p.first_time);
    assert!((1.2 * p.time.sin() - p.value).abs() < 1e-12);

    let v = stats.violation(1, LimitKind::Velocity).expect("joint 2 velocity");
    assert_eq!((v.joint, v.value, v.limit, v.time), (1, 0.8, 0.5, duration));
    let beyond =
        (0..samples).filter(|k| 0.8 * (duration * *k as f64 / 400.0) / duration > 0.5).count();
    assert_eq!(v.samples, beyond);
    let e = stats.violation(1, LimitKind::Effort).expect("joint 2 effort");
    assert_eq!((e.value, e.limit, e.samples), (-12.0, 10.0, 1));
    assert!((e.time - 2.0).abs() < 1e-12 && e.first_time == e.time);
    assert_eq!(e.excess(), 2.0);

    let a = stats.violation(2, LimitKind::Acceleration).expect("joint 3 acceleration");
    assert_eq!((a.joint, a.value, a.samples), (2, 3.0, 2));
    assert!((a.time - 1.6).abs() < 1e-12 && (a.first_time - 1.5).abs() < 1e-12);

    // Nothing else: no bound given, or within it.
    assert!(stats.violation(0, LimitKind::Velocity).is_none());
    assert!(stats.violation(2, LimitKind::Position).is_none());
    assert_eq!(stats.violations().count(), 4);
    let message = e.to_string();
    assert!(message.contains("joint 2 effort") && message.contains("-12.0000"), "{message}");
    assert!(message.contains("t = 2.000 s"), "{message}");
}

#[test]
fn within_limits_there_are_no_violations() {
    let limits = [JointLimits {
        position: Some([-1.0, 1.0]),
        velocity: Some(1.0),
        acceleration: Some(1.0),
        effort: Some(1.0),
    }];
    let mut stats = PathStatistics::with_limits(limits);
    for k in 0..10 {
        let x = v1(0.1 * k as f64 - 0.45);
        stats.push(k as f64, &x, &x, &x, &x).unwrap();
    }
    assert!(!stats.has_violations());
    let x = v1(-1.0 - 1e-9);
    stats.push(10.0, &x, &v1(0.0), &v1(0.0), &v1(0.0)).unwrap();
    let p = stats.violation(0, LimitKind::Position).unwrap();
    assert_eq!((p.limit, p.time), (-1.0, 10.0));
}

#[test]
fn bad_samples_are_rejected_and_change_nothing() {
    let mut stats = PathStatistics::<1>::new();
    stats.push(1.0, &v1(0.0), &v1(1.0), &v1(0.0), &v1(2.0)).unwrap();
    let before = stats;
    assert_eq!(
        stats.push(0.5, &v1(0.0), &v1(1.0), &v1(0.0), &v1(2.0)),
        Err(SampleError::TimeOrder { previous: 1.0, t: 0.5 })
    );
    assert!(matches!(
        stats.push(2.0, &v1(0.0), &v1(f64::NAN), &v1(0.0), &v1(2.0)),
        Err(SampleError::NonFinite { .. })
    ));
    assert!(stats.push(f64::INFINITY, &v1(0.0), &v1(0.0), &v1(0.0), &v1(0.0)).is_err());
    assert!(stats.push(2.0, &v1(0.0), &v1(0.0), &v1(0.0), &v1(f64::NEG_INFINITY)).is_err());
    assert_eq!(stats, before);
    // The same time again is fine and adds nothing to the integrals.
    stats.push(1.0, &v1(0.0), &v1(1.0), &v1(0.0), &v1(2.0)).unwrap();
    assert_eq!(stats.joint(0).unwrap().energy, 0.0);
    assert!(SampleError::TimeOrder { previous: 1.0, t: 0.5 }.to_string().contains("before"));
}

#[test]
fn empty_and_single_sample_statistics_are_finite() {
    let empty = PathStatistics::<3>::new();
    assert_eq!(empty.samples(), 0);
    assert_eq!(empty.duration(), 0.0);
    for s in empty.joints() {
        assert_eq!(s.rms_torque, 0.0);
        assert_eq!(s.energy, 0.0);
    }
    assert!(empty.joint(3).is_none());
    let mut one = PathStatistics::<1>::new();
    one.push(0.7, &v1(0.3), &v1(-2.0), &v1(4.0), &v1(-3.0)).unwrap();
    let s = one.joint(0).unwrap();
    assert_eq!((s.rms_torque, s.energy, s.peak_power, s.max_velocity), (3.0, 0.0, 6.0, 2.0));
    assert_eq!((one.start_time(), one.duration()), (0.7, 0.0));
}

#[test]
fn each_joint_keeps_its_own_statistics_and_any_joint_can_reject_a_sample() {
    // Three joints with different motions, fed together, against each
    // joint's motion fed alone: the per-joint accumulators must not mix.
    let motion = |t: f64, j: usize| {
        let j = j as f64;
        let q = (1.0 + j) * t * t - 0.5 * j;
        let qd = 2.0 * (1.0 + j) * t;
        let qdd = 2.0 * (1.0 + j) - 3.0 * j * t;
        let tau = (j - 1.0) * 4.0 + libm::sin(3.0 * t + j);
        [q, qd, qdd, tau]
    };
    let times = uniform_times(1.3, 41);
    let mut together = PathStatistics::<3>::new();
    let mut alone = [PathStatistics::<1>::new(); 3];
    for &t in &times {
        let values: [[f64; 4]; 3] = core::array::from_fn(|j| motion(t, j));
        let of = |k: usize| SVector::<f64, 3>::from_fn(|j, _| values[j][k]);
        together.push(t, &of(0), &of(1), &of(2), &of(3)).unwrap();
        for (stats, [q, qd, qdd, tau]) in alone.iter_mut().zip(values) {
            stats.push(t, &v1(q), &v1(qd), &v1(qdd), &v1(tau)).unwrap();
        }
    }
    for (j, stats) in alone.iter().enumerate() {
        assert_eq!(together.joint(j), stats.joint(0), "joint {j}");
        assert_eq!(together.cumulative_energy()[j], stats.cumulative_energy()[0], "joint {j}");
    }
    assert!(together.joint(3).is_none());
    // A NaN or an infinity in any entry of any joint rejects the sample.
    let before = together;
    for joint in 0..3 {
        for entry in 0..4 {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut values: [[f64; 4]; 3] = core::array::from_fn(|j| motion(2.0, j));
                values[joint][entry] = bad;
                let of = |k: usize| SVector::<f64, 3>::from_fn(|j, _| values[j][k]);
                let pushed = together.push(2.0, &of(0), &of(1), &of(2), &of(3));
                assert!(
                    matches!(pushed, Err(SampleError::NonFinite { t }) if t == 2.0),
                    "joint {joint}, entry {entry}, {bad}"
                );
            }
        }
    }
    assert_eq!(together, before);
    // The largest finite values are accepted (the finite check must not
    // overflow).
    let big = SVector::<f64, 3>::repeat(f64::MAX);
    assert!(together.push(2.0, &big, &big, &big, &big).is_ok());
}
