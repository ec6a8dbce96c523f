//! The kinematics tests' robots: bare D-H tables (no inertial data) and
//! `Kinematics` built from them.

use core::f64::consts::FRAC_PI_2;
use robodyn::body::{build_bodies, BodyModel};
use robodyn::kinematics::Kinematics;
use robodyn::model::{Convention, Joint, JointType, Payload, Pose};
use robodyn::Transform;

pub fn revolute(a: f64, alpha: f64, d: f64, offset: f64) -> Joint {
    Joint { joint_type: JointType::Revolute, a, alpha, d, offset, ..Joint::default() }
}

pub fn prismatic(a: f64, alpha: f64, theta: f64, offset: f64) -> Joint {
    Joint { joint_type: JointType::Prismatic, a, alpha, theta, offset, ..Joint::default() }
}

/// Table 1 of the seed paper (standard D-H, m).
pub fn seed_joints() -> [Joint; 6] {
    [
        revolute(0.130, FRAC_PI_2, 0.0, 0.0),
        revolute(0.385, 0.0, 0.0, 0.0),
        revolute(0.115, FRAC_PI_2, 0.0, 0.0),
        revolute(0.0, -FRAC_PI_2, 0.271, 0.0),
        revolute(0.0, FRAC_PI_2, 0.0, 0.0),
        revolute(0.0, 0.0, 0.097, 0.0),
    ]
}

/// The PUMA 560 of `shared/reference/puma560.yaml` (standard D-H, m).
pub fn puma_joints() -> [Joint; 6] {
    [
        revolute(0.0, FRAC_PI_2, 0.6718299999999999, 0.0),
        revolute(0.4318, 0.0, 0.0, 0.0),
        revolute(0.0203, -FRAC_PI_2, 0.15005, 0.0),
        revolute(0.0, FRAC_PI_2, 0.4318, 0.0),
        revolute(0.0, -FRAC_PI_2, 0.0, 0.0),
        revolute(0.0, 0.0, 0.0, 0.0),
    ]
}

pub fn build<const N: usize>(
    convention: Convention,
    joints: &[Joint; N],
    base: &Pose,
    tool: &Pose,
) -> Kinematics<N> {
    let mut bodies = [BodyModel::EMPTY; N];
    let tool_in_body = build_bodies(convention, joints, tool, &Payload::default(), &mut bodies);
    Kinematics::new(bodies, &Transform::from_pose(base), &tool_in_body)
}

pub fn standard<const N: usize>(joints: &[Joint; N]) -> Kinematics<N> {
    build(Convention::Standard, joints, &Pose::IDENTITY, &Pose::IDENTITY)
}

/// The same robot as a standard table with tool `Tx(tool_x...) Rx(tool_roll)`,
/// written in modified D-H: `alpha_i = alpha_{i-1}`, `a_i = a_{i-1}` and the
/// last `Tx(a) Rx(alpha)` folded into the tool.
pub fn to_modified<const N: usize>(
    joints: &[Joint; N],
    tool_xyz: [f64; 3],
    tool_roll: f64,
) -> ([Joint; N], Pose) {
    let mut out = *joints;
    for i in 0..N {
        let (a, alpha) = if i == 0 { (0.0, 0.0) } else { (joints[i - 1].a, joints[i - 1].alpha) };
        out[i].a = a;
        out[i].alpha = alpha;
    }
    let last = &joints[N - 1];
    // Tx(a) Rx(alpha) * (p, Rx(roll)) = ((a, 0, 0) + Rx(alpha) p, Rx(alpha + roll))
    let (s, c) = last.alpha.sin_cos();
    let p = tool_xyz;
    let tool = Pose {
        xyz: [last.a + p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]],
        rpy: [last.alpha + tool_roll, 0.0, 0.0],
    };
    (out, tool)
}
