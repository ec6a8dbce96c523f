//! Closed-form inverse kinematics: structure detection, IK∘FK round trips on
//! every branch, unreachable poses, singular configurations and continuity.

mod support;

use core::f64::consts::{FRAC_PI_2, PI};
use robodyn::kinematics::{Branch, IkError, Kinematics, SphericalWristIk, Unsupported};
use robodyn::model::{Convention, Joint, Pose};
use robodyn::nalgebra::{Isometry3, SVector, Vector3};
use robodyn_testkit::Rng;
use support::kinematics::*;
use support::*;

/// A relative of the two: alpha1 = -pi/2, axis 3 antiparallel to axis 2
/// (alpha2 = pi), joint-1 offset a1, shoulder offsets d2 and d3, a negative
/// elbow offset a3, a base height d1.
fn relative_joints() -> [Joint; 6] {
    [
        revolute(0.05, -FRAC_PI_2, 0.3, 0.0),
        revolute(0.4, PI, 0.1, 0.0),
        revolute(-0.03, FRAC_PI_2, -0.05, 0.0),
        revolute(0.0, -FRAC_PI_2, 0.35, 0.0),
        revolute(0.0, FRAC_PI_2, 0.0, 0.0),
        revolute(0.0, 0.0, 0.08, 0.0),
    ]
}

fn with_offsets(mut joints: [Joint; 6], offsets: [f64; 6]) -> [Joint; 6] {
    for (j, o) in joints.iter_mut().zip(offsets) {
        j.offset = o;
    }
    joints
}

/// Every arm the round trips run on, with a name.
fn arms() -> Vec<(&'static str, Kinematics<6>)> {
    let base = Pose { xyz: [0.2, -0.3, 0.532], rpy: [0.1, -0.2, 0.7] };
    let tool = Pose { xyz: [0.01, 0.02, 0.12], rpy: [0.3, -0.4, 0.5] };
    let offsets = [0.3, FRAC_PI_2, -0.3, 1.0, 0.4, -2.0];
    let mut out = vec![
        ("seed", standard(&seed_joints())),
        ("puma560", standard(&puma_joints())),
        ("relative", standard(&relative_joints())),
        (
            "seed with offsets, base, tool",
            build(Convention::Standard, &with_offsets(seed_joints(), offsets), &base, &tool),
        ),
        (
            "puma with offsets, base, tool",
            build(Convention::Standard, &with_offsets(puma_joints(), offsets), &base, &tool),
        ),
    ];
    for (name, joints) in [
        ("seed modified", seed_joints()),
        ("puma560 modified", puma_joints()),
        ("relative modified", relative_joints()),
    ] {
        let (m, t) = to_modified(&joints, [0.0, 0.0, 0.05], 0.0);
        out.push((name, build(Convention::Modified, &m, &Pose::IDENTITY, &t)));
    }
    let (m, t) = to_modified(&with_offsets(puma_joints(), offsets), [0.0, 0.01, 0.1], 0.7);
    out.push(("puma modified with offsets and base", build(Convention::Modified, &m, &base, &t)));
    out
}

fn near_singular(ik: &SphericalWristIk, q: &SVector<f64, 6>) -> bool {
    let m = ik.measures(q);
    m.sin_q5.abs() < 1e-3 || m.sin_elbow.abs() < 1e-3 || m.shoulder_distance.abs() < 1e-3
}

#[test]
fn the_structure_is_recognised_in_both_conventions() {
    for (name, kin) in arms() {
        assert!(SphericalWristIk::new(&kin).is_ok(), "{name}: {:?}", SphericalWristIk::new(&kin));
    }
    let ik = SphericalWristIk::new(&standard(&seed_joints())).unwrap();
    assert!((ik.reach() - (0.385 + 0.115f64.hypot(0.271))).abs() < 1e-15);
}

#[test]
fn other_structures_are_not_supported_with_the_reason() {
    let unsupported = |joints: [Joint; 6]| match SphericalWristIk::new(&standard(&joints)) {
        Err(IkError::Unsupported(reason)) => reason,
        other => panic!("expected unsupported, got {other:?}"),
    };
    // UR5: axes 2, 3, 4 parallel, wrist offsets d5, d6: not a spherical wrist.
    let ur5 = [
        revolute(0.0, FRAC_PI_2, 0.089159, 0.0),
        revolute(-0.425, 0.0, 0.0, 0.0),
        revolute(-0.39225, 0.0, 0.0, 0.0),
        revolute(0.0, FRAC_PI_2, 0.10915, 0.0),
        revolute(0.0, -FRAC_PI_2, 0.09465, 0.0),
        revolute(0.0, 0.0, 0.0823, 0.0),
    ];
    let reason = unsupported(ur5);
    assert!(matches!(reason, Unsupported::WristNotSpherical { gap } if gap > 0.01), "{reason:?}");
    assert!(IkError::Unsupported(reason).to_string().contains("do not meet in one point"));

    let mut prismatic_arm = seed_joints();
    prismatic_arm[2] = prismatic(0.115, FRAC_PI_2, 0.0, 0.0);
    assert_eq!(unsupported(prismatic_arm), Unsupported::PrismaticJoint { joint: 3 });

    let mut flat_shoulder = seed_joints();
    flat_shoulder[0].alpha = 0.0;
    assert!(matches!(unsupported(flat_shoulder), Unsupported::ShoulderNotPerpendicular { .. }));

    let mut twisted_elbow = seed_joints();
    twisted_elbow[1].alpha = 0.3;
    assert!(matches!(unsupported(twisted_elbow), Unsupported::ElbowNotParallel { .. }));

    let mut offset_wrist = seed_joints();
    offset_wrist[4].a = 0.02;
    assert!(matches!(unsupported(offset_wrist), Unsupported::WristNotSpherical { .. }));

    let mut oblique_wrist = seed_joints();
    oblique_wrist[3].alpha = -PI / 3.0;
    assert!(matches!(unsupported(oblique_wrist), Unsupported::WristNotOrthogonal { joint: 4, .. }));

    let mut no_forearm = seed_joints();
    no_forearm[2].a = 0.0;
    no_forearm[3].d = 0.0;
    assert!(matches!(unsupported(no_forearm), Unsupported::NoElbow { .. }));
}

#[test]
fn ik_of_fk_round_trips_on_every_branch() {
    let mut rng = Rng::new(31);
    for (name, kin) in arms() {
        let ik = SphericalWristIk::new(&kin).unwrap();
        let mut seen = [0usize; 8];
        let mut full = 0;
        let mut samples = 0;
        while samples < 150 {
            let q = rng.angles::<6>();
            if near_singular(&ik, &q) {
                continue;
            }
            samples += 1;
            let target = kin.forward(&q);
            let solutions = ik.solve_all(&target).unwrap_or_else(|e| panic!("{name}: {q}: {e}"));
            for (branch, s) in solutions.iter() {
                assert!(s.iter().all(|x| x.is_finite() && x.abs() <= PI), "{name}: {s}");
                let error = pose_error(&kin.forward(s), &target);
                assert!(error < 1e-9, "{name}, branch {branch:?}: error {error}");
                assert_eq!(ik.branch_of(s), branch, "{name}: {s} labelled {branch:?}");
                seen[branch.index()] += 1;
            }
            if solutions.len() == 8 {
                full += 1;
            }
            let own = solutions
                .get(ik.branch_of(&q))
                .unwrap_or_else(|| panic!("{name}: the branch of {q} is missing"));
            assert!(angle_distance(own, &q) < 1e-8, "{name}: {own} is not {q}");
        }
        assert!(seen.iter().all(|&n| n > 0), "{name}: branches seen {seen:?}");
        assert!(full > 0, "{name}: never all eight branches");
    }
}

#[test]
fn branches_are_indexed_consistently() {
    for (i, b) in Branch::ALL.iter().enumerate() {
        assert_eq!(b.index(), i);
    }
    assert!(Branch::ALL[7].shoulder_flipped && Branch::ALL[7].elbow_flipped);
    assert!(Branch::ALL[1].wrist_flipped && !Branch::ALL[1].elbow_flipped);
}

/// The seed arm at the world origin, tool vertical: the path ends of the
/// paper lie beyond the wrist's reach (`shared/seed/method.md`: 25 mm with
/// the tool up, 151 mm with the tool down).
#[test]
fn the_paper_path_ends_are_out_of_reach_by_the_right_distance() {
    let kin = standard(&seed_joints());
    let ik = SphericalWristIk::new(&kin).unwrap();
    let reach = 0.385 + 0.115f64.hypot(0.271);
    for (rpy, wrist_z, about_mm) in
        [([PI, 0.0, 0.0], 0.5 + 0.097, 151.0), ([0.0, 0.0, 0.0], 0.5 - 0.097, 25.0)]
    {
        for y in [-0.5, 0.5] {
            let target = pose([0.5, y, 0.5], rpy);
            // The wrist centre is 97 mm behind the tool point along the tool
            // axis; the shoulder (axis 2) is 130 mm out along the arm's plane.
            let from_shoulder = (0.5f64.hypot(y) - 0.130).hypot(wrist_z);
            let expected = from_shoulder - reach;
            let error = ik.solve_all(&target).unwrap_err();
            let by = error.unreachable_by().expect("unreachable");
            assert!((by - expected).abs() < 1e-12, "{by} vs {expected}");
            assert!((by * 1e3 - about_mm).abs() < 0.6, "{} mm", by * 1e3);
            assert!(error.is_unreachable() && !error.is_singularity());
            let message = error.to_string();
            let wanted = format!(
                "wrist centre {:.1} mm from the shoulder, reach {:.1} mm: out of reach by {:.1} mm",
                from_shoulder * 1e3,
                reach * 1e3,
                expected * 1e3
            );
            assert_eq!(message, wanted);
            assert!(matches!(error, IkError::OutOfReach { .. }));
            assert_eq!(ik.solve_near(&target, &SVector::zeros()), Err(error));
        }
    }
}

#[test]
fn too_close_and_inside_the_shoulder_offset_are_unreachable() {
    // An arm without a1: a wrist centre 36 mm from the shoulder is inside the
    // folded arm's 90.6 mm.
    let mut joints = seed_joints();
    joints[0].a = 0.0;
    let kin = standard(&joints);
    let ik = SphericalWristIk::new(&kin).unwrap();
    let wrist = [0.02, 0.0, 0.03];
    let target = pose([wrist[0], wrist[1], wrist[2] - 0.097], [PI, 0.0, 0.0]);
    let inner = 0.115f64.hypot(0.271) - 0.385;
    let error = ik.solve_all(&target).unwrap_err();
    assert!(matches!(error, IkError::TooClose { .. }), "{error:?}");
    let expected = inner.abs() - 0.02f64.hypot(0.03);
    assert!((error.unreachable_by().unwrap() - expected).abs() < 1e-12);

    // The seed arm (a1 = 130 mm) reaches a wrist centre 28 mm from its
    // shoulder from behind only.
    let kin = standard(&seed_joints());
    let ik = SphericalWristIk::new(&kin).unwrap();
    let target = pose([0.15, 0.0, 0.02 - 0.097], [PI, 0.0, 0.0]);
    let solutions = ik.solve_all(&target).unwrap();
    assert_eq!(solutions.len(), 4);
    assert!(solutions.iter().all(|(b, _)| b.shoulder_flipped));

    // PUMA: 150.05 mm of shoulder offset along axis 2.
    let kin = standard(&puma_joints());
    let ik = SphericalWristIk::new(&kin).unwrap();
    let target = pose([0.04122, 0.0, 0.9], [0.0, 0.0, 0.0]);
    let error = ik.solve_all(&target).unwrap_err();
    assert!(matches!(error, IkError::InsideShoulderOffset { .. }), "{error:?}");
    assert!((error.unreachable_by().unwrap() - (0.15005 - 0.04122)).abs() < 1e-12);
    assert!(
        error.to_string().contains(
            "41.2 mm from axis 1, inside the shoulder offset of 150.0 mm: out of reach by 108.8 mm"
        ),
        "{error}"
    );
}

#[test]
fn the_edge_of_the_workspace_is_reached() {
    // Stretched exactly: both elbow branches coincide, no error, no NaN.
    let kin = standard(&seed_joints());
    let ik = SphericalWristIk::new(&kin).unwrap();
    let q = SVector::<f64, 6>::new(0.2, -0.6, (0.271f64).atan2(0.115), 0.4, 0.9, 0.1);
    let target = kin.forward(&q);
    let solutions = ik.solve_all(&target).unwrap();
    assert!(solutions.len() >= 4);
    for (_, s) in solutions.iter() {
        assert!(pose_error(&kin.forward(s), &target) < 1e-9);
    }
    assert!(angle_distance(&ik.solve_near(&target, &q).unwrap(), &q) < 1e-7);
}

#[test]
fn at_the_wrist_singularity_q4_is_kept_and_q6_takes_the_rotation() {
    // theta5 = q5 + offset5 = 0.
    let offsets = [0.3, FRAC_PI_2, -0.3, 1.0, 0.4, -2.0];
    let offset_arm = standard(&with_offsets(seed_joints(), offsets));
    for (kin, q5) in
        [(standard(&seed_joints()), 0.0), (standard(&puma_joints()), 0.0), (offset_arm, -0.4)]
    {
        let ik = SphericalWristIk::new(&kin).unwrap();
        let q = SVector::<f64, 6>::new(0.3, 0.2, -0.4, 0.7, q5, 0.5);
        let target = kin.forward(&q);
        let solutions = ik.solve_all(&target).unwrap();
        let mut singular = 0;
        for (_, s) in solutions.iter() {
            assert!(s.iter().all(|x| x.is_finite()));
            assert!(pose_error(&kin.forward(s), &target) < 1e-9);
            // The other arm branches have their wrist elsewhere.
            if ik.measures(s).sin_q5.abs() < 1e-9 {
                assert_eq!(s[3], 0.0, "solve_all puts q4 at 0: {s}");
                singular += 1;
            }
        }
        assert!(singular >= 1);
        // With a previous sample, q4 stays and the solution is q itself.
        let near = ik.solve_near(&target, &q).unwrap();
        assert_eq!(near[3], q[3]);
        assert!((near - q).amax() < 1e-9, "{near} vs {q}");
        // From another previous q4, the rotation goes into q6.
        let mut previous = q;
        previous[3] = -1.2;
        let near = ik.solve_near(&target, &previous).unwrap();
        assert_eq!(near[3], -1.2);
        assert!(pose_error(&kin.forward(&near), &target) < 1e-9);
        assert!(((near[3] + near[5]) - (q[3] + q[5])).abs() < 1e-9, "{near}");
    }
}

#[test]
fn non_finite_poses_are_errors() {
    let ik = SphericalWristIk::new(&standard(&seed_joints())).unwrap();
    let target = pose([f64::NAN, 0.0, 0.3], [0.0, 0.0, 0.0]);
    assert_eq!(ik.solve_all(&target), Err(IkError::NonFinite));
    let fine = pose([0.5, 0.0, 0.3], [PI, 0.0, 0.0]);
    let mut previous = SVector::<f64, 6>::zeros();
    previous[1] = f64::INFINITY;
    assert_eq!(ik.solve_near(&fine, &previous), Err(IkError::NonFinite));
}

/// Follows a joint path through its forward kinematics with `solve_near`.
fn follow(
    kin: &Kinematics<6>,
    ik: &SphericalWristIk,
    path: impl Fn(f64) -> SVector<f64, 6>,
    samples: usize,
) -> Vec<(SVector<f64, 6>, SVector<f64, 6>)> {
    let mut previous = path(0.0);
    let mut out = Vec::new();
    for k in 1..=samples {
        let q = path(k as f64 / samples as f64);
        let solved = ik.solve_near(&kin.forward(&q), &previous).unwrap();
        out.push((q, solved));
        previous = solved;
    }
    out
}

#[test]
fn solve_near_follows_a_smooth_path_through_pi_and_near_sin_q5_zero() {
    // q1 and q6 cross ±pi, q5 crosses 0 (closest sample 1.1e-3 rad away).
    let path = |t: f64| {
        SVector::<f64, 6>::new(
            2.8 + 0.8 * t,
            0.3 + 0.4 * (3.0 * t).sin(),
            -0.6 + 0.5 * t,
            0.5 + 0.3 * (2.0 * t).sin(),
            0.3 - 0.61 * t,
            -3.0 - 0.5 * t,
        )
    };
    for (name, kin) in arms() {
        let ik = SphericalWristIk::new(&kin).unwrap();
        for (q, solved) in follow(&kin, &ik, path, 400) {
            assert!((solved - q).amax() < 1e-9, "{name}: {solved} is not {q}");
        }
    }
}

#[test]
fn solve_near_recovers_after_a_sample_exactly_at_the_wrist_singularity() {
    // q5 = 0 exactly at t = 0.5 while q4 moves: that sample keeps the previous
    // q4 (the pose still exact); the next sample is back on the path.
    let path = |t: f64| {
        SVector::<f64, 6>::new(
            0.4,
            0.2 - 0.2 * t,
            -0.5,
            0.3 + 0.5 * t,
            0.25 - 0.5 * t,
            1.0 - 0.3 * t,
        )
    };
    let kin = standard(&seed_joints());
    let ik = SphericalWristIk::new(&kin).unwrap();
    let samples = 100;
    let followed = follow(&kin, &ik, path, samples);
    for (k, (q, solved)) in followed.iter().enumerate() {
        assert!(pose_error(&kin.forward(solved), &kin.forward(q)) < 1e-9);
        if k + 1 == samples / 2 {
            assert_eq!(q[4], 0.0);
            assert_eq!(solved[3], followed[k - 1].1[3], "q4 kept at the singular sample");
            assert!(((solved[3] + solved[5]) - (q[3] + q[5])).abs() < 1e-9);
        } else {
            assert!((solved - q).amax() < 1e-9, "sample {k}: {solved} is not {q}");
        }
    }
}

#[test]
fn the_paper_scenario_is_reachable_and_continuous_with_the_base_raised() {
    // method.md: base 532 mm above the world origin, tool down, the line from
    // y = -500 mm to +500 mm at x = 500 mm, z = 500 mm. Joint 4 does not move.
    let base = Pose { xyz: [0.0, 0.0, 0.532], rpy: [0.0; 3] };
    let kin = build(Convention::Standard, &seed_joints(), &base, &Pose::IDENTITY);
    let ik = SphericalWristIk::new(&kin).unwrap();
    let at = |t: f64| pose([0.5, -0.5 + t, 0.5], [PI, 0.0, 0.0]);
    let start = ik.solve_all(&at(0.0)).unwrap();
    let (_, first) = start.iter().next().unwrap();
    let mut previous = *first;
    for k in 1..=500 {
        let target = at(k as f64 / 500.0);
        let q = ik.solve_near(&target, &previous).unwrap();
        assert!(pose_error(&kin.forward(&q), &target) < 1e-9);
        let step = (q - previous).amax();
        assert!(step < 0.01, "sample {k}: step {step} from {previous} to {q}");
        assert!((q[3] - first[3]).abs() < 1e-9, "joint 4 moved: {q}");
        previous = q;
    }
}

#[test]
fn the_wrist_centre_is_in_the_world_frame() {
    // The paper's scenario: base 532 mm above the world origin, tool down at
    // z = 500 mm; the wrist centre is 97 mm above the tool point, at world
    // z = 597 mm (65 mm in frame 0).
    let base = Pose { xyz: [0.0, 0.0, 0.532], rpy: [0.0; 3] };
    let kin = build(Convention::Standard, &seed_joints(), &base, &Pose::IDENTITY);
    let ik = SphericalWristIk::new(&kin).unwrap();
    let w = ik.wrist_centre(&pose([0.5, -0.5, 0.5], [PI, 0.0, 0.0]));
    assert!((w - Vector3::new(0.5, -0.5, 0.597)).amax() < 1e-12, "{w}");
    // Every arm (rotated bases and tools too): the point where axes 4, 5, 6
    // meet in the world.
    let mut rng = Rng::new(5);
    for (name, kin) in arms() {
        let ik = SphericalWristIk::new(&kin).unwrap();
        for _ in 0..20 {
            let q = rng.angles::<6>();
            let w = ik.wrist_centre(&kin.forward(&q));
            for frame in &kin.frames(&q)[3..] {
                let axis = frame.rotation * Vector3::z();
                let r = w - frame.translation.vector;
                let off_axis = (r - axis * r.dot(&axis)).norm();
                assert!(off_axis < 1e-12, "{name}: {w} is {off_axis} m off a wrist axis");
            }
        }
    }
}

/// The nearest of all solutions, as `solve_near` defines it.
fn nearest_of_all(
    ik: &SphericalWristIk,
    target: &Isometry3<f64>,
    previous: &SVector<f64, 6>,
) -> SVector<f64, 6> {
    let mut best: Option<(f64, SVector<f64, 6>)> = None;
    for (_, q) in ik.solve_all(target).unwrap().iter() {
        let unwrapped = SVector::<f64, 6>::from_fn(|i, _| {
            q[i] + 2.0 * PI * ((previous[i] - q[i]) / (2.0 * PI)).round()
        });
        let d = (unwrapped - previous).norm_squared();
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, unwrapped));
        }
    }
    best.unwrap().1
}

#[test]
fn solve_near_is_the_nearest_of_all_solutions_from_anywhere() {
    // The pruned search gives what the full search gives, from previous
    // configurations on any branch and far from the pose.
    let mut rng = Rng::new(77);
    for (name, kin) in arms() {
        let ik = SphericalWristIk::new(&kin).unwrap();
        let mut done = 0;
        while done < 100 {
            let q = rng.angles::<6>();
            if near_singular(&ik, &q) {
                continue;
            }
            done += 1;
            let target = kin.forward(&q);
            let previous = if done % 2 == 0 { rng.vector::<6>(7.0) } else { q + rng.vector(0.3) };
            let near = ik.solve_near(&target, &previous).unwrap();
            let expected = nearest_of_all(&ik, &target, &previous);
            assert!(
                (near - expected).amax() < 1e-9,
                "{name}: {near} vs {expected} from {previous}"
            );
            assert!(pose_error(&kin.forward(&near), &target) < 1e-9);
            assert!((near - previous).amax() <= PI + 1e-12, "{name}: not unwrapped: {near}");
        }
    }
}

#[test]
fn solve_near_takes_another_branch_when_its_own_does_not_reach() {
    // The seed arm reaches a wrist centre 28 mm from its shoulder from behind
    // only: from a configuration with the shoulder in front, the nearest
    // flipped-shoulder solution.
    let kin = standard(&seed_joints());
    let ik = SphericalWristIk::new(&kin).unwrap();
    let target = pose([0.15, 0.0, 0.02 - 0.097], [PI, 0.0, 0.0]);
    let previous = SVector::<f64, 6>::new(0.1, 0.3, -0.2, 0.0, 0.5, 0.0);
    assert!(!ik.branch_of(&previous).shoulder_flipped);
    let near = ik.solve_near(&target, &previous).unwrap();
    assert!(ik.branch_of(&near).shoulder_flipped);
    assert!(pose_error(&kin.forward(&near), &target) < 1e-9);
    assert!((near - nearest_of_all(&ik, &target, &previous)).amax() < 1e-9);
}
