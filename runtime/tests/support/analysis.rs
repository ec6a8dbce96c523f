//! The analysis tests' robots: D-H tables with inertial data, and `Arm`s
//! (kinematics and the generic dynamics) built from them.

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use robodyn::body::{build_bodies, gravity_in_base, BodyModel};
use robodyn::kinematics::Kinematics;
use robodyn::model::{Convention, Friction, Inertia, Joint, JointType, Link, Motor, Payload, Pose};
use robodyn::nalgebra::{Rotation3, Vector3};
use robodyn::trajectory::{CartesianLine, ProfileSpec};
use robodyn::NewtonEuler;
use robodyn::Transform;

pub fn inertia(xx: f64, yy: f64, zz: f64) -> Inertia {
    Inertia { xx, yy, zz, ..Inertia::default() }
}

pub fn link(mass: f64, com: [f64; 3], inertia: Inertia) -> Link {
    Link { mass, com, inertia }
}

pub fn revolute(a: f64, alpha: f64, d: f64, link: Link) -> Joint {
    Joint { joint_type: JointType::Revolute, a, alpha, d, link, ..Joint::default() }
}

/// Table 1 of the seed paper with the estimated inertial data of
/// `robots/seed_arm.yaml` (standard D-H, m, kg).
pub fn seed_joints() -> [Joint; 6] {
    [
        revolute(
            0.130,
            FRAC_PI_2,
            0.0,
            link(4.8428, [-0.0122, 0.0, 0.0], inertia(0.01029, 0.01626, 0.01092)),
        ),
        revolute(
            0.385,
            0.0,
            0.0,
            link(4.9606, [-0.078, 0.0, 0.0], inertia(0.01027, 0.08969, 0.08392)),
        ),
        revolute(
            0.115,
            FRAC_PI_2,
            0.0,
            link(2.3183, [-0.0209, 0.0, 0.0], inertia(0.003936, 0.006266, 0.007311)),
        ),
        revolute(
            0.0,
            -FRAC_PI_2,
            0.271,
            link(2.2531, [0.0, 0.0645, 0.0], inertia(0.02273, 0.002942, 0.02096)),
        ),
        revolute(
            0.0,
            FRAC_PI_2,
            0.0,
            link(1.0895, [0.0, 0.0, 0.0411], inertia(0.0009948, 0.0008663, 0.0005005)),
        ),
        revolute(
            0.0,
            0.0,
            0.097,
            link(0.1357, [0.0, 0.0, -0.005], inertia(5.542e-05, 5.542e-05, 0.0001086)),
        ),
    ]
}

/// The PUMA 560 of `shared/reference/puma560.yaml` (standard D-H), with its
/// motors and friction.
pub fn puma_joints() -> [Joint; 6] {
    let mut joints = [
        revolute(0.0, FRAC_PI_2, 0.67183, link(0.0, [0.0; 3], inertia(0.2, 0.35, 0.2))),
        revolute(
            0.4318,
            0.0,
            0.0,
            link(17.4, [-0.3638, 0.006, 0.2275], inertia(0.13, 0.524, 0.539)),
        ),
        revolute(
            0.0203,
            -FRAC_PI_2,
            0.15005,
            link(4.8, [-0.0203, -0.0141, 0.07], inertia(0.066, 0.086, 0.021)),
        ),
        revolute(
            0.0,
            FRAC_PI_2,
            0.4318,
            link(0.82, [0.0, 0.019, 0.0], inertia(0.0018, 0.0013, 0.0018)),
        ),
        revolute(0.0, -FRAC_PI_2, 0.0, link(0.34, [0.0; 3], inertia(0.0003, 0.0004, 0.0003))),
        revolute(0.0, 0.0, 0.0, link(0.09, [0.0, 0.0, 0.032], inertia(0.00015, 0.00015, 4e-05))),
    ];
    let drives = [
        (0.0002, -62.6111, 5.801821767950799, 25.9836065),
        (0.0002, 107.815, 9.496868641825, 10.6197775),
        (0.0002, -53.7063, 3.9804259903721997, 6.36419655),
        (3.3e-05, 76.0364, 0.411645229697152, 1.06831142),
        (3.3e-05, 71.923, 0.4272830209354, 0.85444524),
        (3.3e-05, 76.686, 0.2158232532732, 0.55443978),
    ];
    for (j, (inertia, gear_ratio, viscous, coulomb)) in joints.iter_mut().zip(drives) {
        j.motor = Some(Motor { inertia, gear_ratio });
        j.friction = Friction { viscous, coulomb };
    }
    joints
}

/// The Franka Panda of `shared/reference/panda_mdh.yaml` (modified D-H, a
/// tool 103 mm out and turned by -45 degrees).
pub fn panda_joints() -> ([Joint; 7], Pose) {
    let full = |mass, com, [xx, yy, zz, xy, xz, yz]: [f64; 6]| Link {
        mass,
        com,
        inertia: Inertia { xx, yy, zz, xy, xz, yz },
    };
    let joints = [
        revolute(
            0.0,
            0.0,
            0.333,
            full(
                4.970684,
                [0.003875, 0.002081, 0.0],
                [0.70337, 0.70661, 0.009117, -0.000139, 0.006772, 0.019169],
            ),
        ),
        revolute(
            0.0,
            -FRAC_PI_2,
            0.0,
            full(
                0.646926,
                [-0.003141, -0.02872, 0.003495],
                [0.007962, 0.02811, 0.025995, -0.003925, 0.010254, 0.000704],
            ),
        ),
        revolute(
            0.0,
            FRAC_PI_2,
            0.316,
            full(
                3.228604,
                [0.027518, 0.039252, -0.066502],
                [0.037242, 0.036155, 0.01083, -0.004761, -0.011396, -0.012805],
            ),
        ),
        revolute(
            0.0825,
            FRAC_PI_2,
            0.0,
            full(
                3.587895,
                [-0.05317, 0.104419, 0.027454],
                [0.025853, 0.019552, 0.028323, 0.007796, -0.001332, 0.008641],
            ),
        ),
        revolute(
            -0.0825,
            -FRAC_PI_2,
            0.384,
            full(
                1.225946,
                [-0.011953, 0.041065, -0.038437],
                [0.035549, 0.029474, 0.008627, -0.002117, -0.004037, 0.000229],
            ),
        ),
        revolute(
            0.0,
            FRAC_PI_2,
            0.0,
            full(
                1.666555,
                [0.060149, -0.014117, -0.010517],
                [0.001964, 0.004354, 0.005433, 0.000109, -0.001158, 0.000341],
            ),
        ),
        revolute(
            0.088,
            FRAC_PI_2,
            0.107,
            full(
                0.735522,
                [0.010517, -0.004252, -0.045403],
                [0.012516, 0.010027, 0.004815, -0.000428, -0.001196, -0.000741],
            ),
        ),
    ];
    (joints, Pose { xyz: [0.0, 0.0, 0.103], rpy: [0.0, 0.0, -FRAC_PI_4] })
}

/// A robot as the tests use it: kinematics and the generic dynamics.
pub struct Arm<const N: usize> {
    pub kinematics: Kinematics<N>,
    pub dynamics: NewtonEuler<N>,
    pub gravity_world: Vector3<f64>,
}

pub const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// Builds the arm with `payload` merged into its last link (as a robot file's
/// `payload` is).
pub fn build_with_payload<const N: usize>(
    convention: Convention,
    joints: &[Joint; N],
    base: &Pose,
    tool: &Pose,
    payload: &Payload,
) -> Arm<N> {
    let mut bodies = [BodyModel::EMPTY; N];
    let tool_in_body = build_bodies(convention, joints, tool, payload, &mut bodies);
    let base_transform = Transform::from_pose(base);
    let gravity = gravity_in_base(&base_transform, GRAVITY);
    Arm {
        kinematics: Kinematics::new(bodies, &base_transform, &tool_in_body),
        dynamics: NewtonEuler::from_bodies(bodies, gravity),
        gravity_world: Vector3::from(GRAVITY),
    }
}

pub fn build<const N: usize>(
    convention: Convention,
    joints: &[Joint; N],
    base: &Pose,
    tool: &Pose,
) -> Arm<N> {
    build_with_payload(convention, joints, base, tool, &Payload::default())
}

/// The seed arm mounted as the paper's scenario runs it (method.md): base
/// 532 mm above the world origin, no tool beyond d6.
pub fn seed_scenario_arm() -> Arm<6> {
    let base = Pose { xyz: [0.0, 0.0, 0.532], rpy: [0.0; 3] };
    build(Convention::Standard, &seed_joints(), &base, &Pose::IDENTITY)
}

/// method.md: tool down (rpy [pi, 0, 0]) from (0.5, -0.5, 0.5) to
/// (0.5, 0.5, 0.5) m, two-segment quintic, T = 7.29 s, peak 0.27 m/s.
pub fn scenario_line() -> CartesianLine {
    let down = Rotation3::from_euler_angles(PI, 0.0, 0.0);
    CartesianLine::new(
        Vector3::new(0.5, -0.5, 0.5),
        down,
        Vector3::new(0.5, 0.5, 0.5),
        down,
        ProfileSpec::TwoSegmentQuintic { duration: 7.29, peak_speed: 0.27 },
    )
    .expect("the paper's line is a valid line")
}
