//! The path sampler's kinematics (`analysis::CartesianSampler`): the
//! inverse-kinematics solve with its forward kinematics reused for `J`, and
//! the joint rates by `J`'s block structure at the wrist centre, checked
//! against the kinematics module's own `J`, `Jd` and LU joint rates on arms
//! with offsets, rotated bases and tools, in both conventions.

mod support;

use core::f64::consts::FRAC_PI_2;
use robodyn::analysis::sample_cartesian_with_tool;
use robodyn::kinematics::{Kinematics, SphericalWristIk};
use robodyn::model::{Convention, Pose};
use robodyn::nalgebra::{Isometry3, Translation3, UnitQuaternion};
use robodyn::trajectory::{CartesianLine, ProfileSpec};
use robodyn_testkit::Rng;
use support::kinematics::*;
use support::*;

fn arms() -> Vec<(&'static str, Kinematics<6>)> {
    let base = Pose { xyz: [0.2, -0.3, 0.532], rpy: [0.1, -0.2, 0.7] };
    let tool = Pose { xyz: [0.01, 0.02, 0.12], rpy: [0.3, -0.4, 0.5] };
    let mut with_offsets = puma_joints();
    for (j, o) in with_offsets.iter_mut().zip([0.3, FRAC_PI_2, -0.3, 1.0, 0.4, -2.0]) {
        j.offset = o;
    }
    let (m, t) = to_modified(&with_offsets, [0.0, 0.01, 0.1], 0.7);
    vec![
        ("seed", standard(&seed_joints())),
        ("seed with base and tool", build(Convention::Standard, &seed_joints(), &base, &tool)),
        ("puma with offsets, base, tool", build(Convention::Standard, &with_offsets, &base, &tool)),
        ("puma modified with offsets and base", build(Convention::Modified, &m, &base, &t)),
    ]
}

#[test]
fn sampled_joint_rates_match_the_kinematics_module() {
    let mut rng = Rng::new(11);
    for (name, kin) in arms() {
        let ik = SphericalWristIk::new(&kin).unwrap();
        let mut done = 0;
        while done < 40 {
            let q = rng.angles::<6>();
            let m = ik.measures(&q);
            if m.sin_q5.abs() < 0.05 || m.sin_elbow.abs() < 0.05 || m.shoulder_distance.abs() < 0.05
            {
                continue;
            }
            let start = kin.forward(&q);
            let shift = Translation3::from(rng.vector::<3>(0.03));
            let turn = UnitQuaternion::from_scaled_axis(rng.vector::<3>(0.1));
            let end = Isometry3::from_parts(shift * start.translation, turn * start.rotation);
            let line = CartesianLine::from_isometries(
                &start,
                &end,
                ProfileSpec::Quintic { duration: 1.0 },
            )
            .unwrap();
            let times = [0.0, 0.3, 0.5];
            let Ok(samples) = times
                .iter()
                .map(|&t| sample_cartesian_with_tool(&line, &ik, t, &q))
                .collect::<Result<Vec<_>, _>>()
            else {
                continue; // moved out of reach or into a singularity
            };
            done += 1;
            for (&t, (s, tool)) in times.iter().zip(samples) {
                let c = line.sample(t);
                let pose = kin.forward(&s.q);
                assert!((pose.translation.vector - c.position).amax() < 1e-9, "{name}");
                let xd = twist(&c.velocity, &c.angular_velocity);
                let xdd = twist(&c.acceleration, &c.angular_acceleration);
                let (j, jd) = kin.jacobian_and_dot(&s.q, &s.qd);
                assert!((tool.jacobian - j).amax() < 1e-12, "{name}: J");
                let scale = 1.0 + s.qd.amax() + s.qdd.amax();
                assert!((j * s.qd - xd).amax() < 1e-9 * scale, "{name}, t = {t}: J qd");
                assert!((j * s.qdd + jd * s.qd - xdd).amax() < 1e-9 * scale, "{name}: xdd");
                let (qd, qdd) = ik.joint_rates(&s.q, &xd, &xdd).unwrap();
                assert!((qd - s.qd).amax() < 1e-9 * scale, "{name}: {qd} vs {}", s.qd);
                assert!((qdd - s.qdd).amax() < 1e-9 * scale, "{name}: {qdd} vs {}", s.qdd);
            }
        }
    }
}
