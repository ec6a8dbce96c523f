//! Why inverse kinematics or a joint-rate solve failed, with the numbers.

use core::fmt;

/// Why an arm's structure is not one [`super::SphericalWristIk`] solves.
/// Joints are numbered from 1, as in a D-H table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Unsupported {
    /// a prismatic joint (the closed form is for six revolute joints)
    PrismaticJoint {
        /// 1-based
        joint: usize,
    },
    /// a joint's placement is not a D-H step (the closed form reads the arm's
    /// D-H table; a placed robot, as from a URDF, whose frames are not D-H
    /// frames has none)
    NotDenavitHartenberg {
        /// 1-based
        joint: usize,
    },
    /// axis 2 is not perpendicular to axis 1
    ShoulderNotPerpendicular {
        /// cosine of the angle between axes 1 and 2
        cos_angle: f64,
    },
    /// axis 3 is not parallel to axis 2
    ElbowNotParallel {
        /// sine of the angle between axes 2 and 3
        sin_angle: f64,
    },
    /// the upper arm (axis 2 to axis 3) or the forearm (axis 3 to the wrist
    /// centre, perpendicular to axis 3) has no length, so there is no elbow
    NoElbow {
        /// m
        upper_arm: f64,
        /// m
        forearm: f64,
    },
    /// two consecutive wrist axes are parallel
    WristAxesParallel {
        /// the first of the two joints (4 or 5)
        joint: usize,
    },
    /// the wrist axes 4, 5, 6 do not meet in one point
    WristNotSpherical {
        /// the largest distance between the axes and their common point, m
        gap: f64,
    },
    /// consecutive wrist axes are not at right angles
    WristNotOrthogonal {
        /// the first of the two joints (4 or 5)
        joint: usize,
        /// cosine of the angle between the two axes
        cos_angle: f64,
    },
}

impl fmt::Display for Unsupported {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Unsupported::PrismaticJoint { joint } => {
                write!(f, "joint {joint} is prismatic (six revolute joints needed)")
            }
            Unsupported::NotDenavitHartenberg { joint } => write!(
                f,
                "joint {joint}'s frame is not a Denavit-Hartenberg step (the closed form needs \
                 the arm as a D-H table)"
            ),
            Unsupported::ShoulderNotPerpendicular { cos_angle } => {
                write!(f, "axes 1 and 2 are not perpendicular (cos of their angle {cos_angle:.3e})")
            }
            Unsupported::ElbowNotParallel { sin_angle } => {
                write!(f, "axes 2 and 3 are not parallel (sin of their angle {sin_angle:.3e})")
            }
            Unsupported::NoElbow { upper_arm, forearm } => write!(
                f,
                "no elbow: upper arm {:.1} mm, forearm {:.1} mm",
                upper_arm * 1e3,
                forearm * 1e3
            ),
            Unsupported::WristAxesParallel { joint } => {
                write!(f, "wrist axes {} and {} are parallel", joint, joint + 1)
            }
            Unsupported::WristNotSpherical { gap } => write!(
                f,
                "wrist axes 4, 5, 6 do not meet in one point (they miss by {:.3} mm)",
                gap * 1e3
            ),
            Unsupported::WristNotOrthogonal { joint, cos_angle } => write!(
                f,
                "wrist axes {} and {} are not at right angles (cos of their angle {:.3e})",
                joint,
                joint + 1,
                cos_angle
            ),
        }
    }
}

/// The singular configurations of a 6R arm with a spherical wrist.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Singularity {
    /// axes 4 and 6 aligned (`sin q5 = 0`)
    Wrist,
    /// the arm fully stretched or folded (the elbow's sine 0)
    Elbow,
    /// the wrist centre on the plane through axis 1 parallel to axis 2
    Shoulder,
}

impl fmt::Display for Singularity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Singularity::Wrist => "wrist",
            Singularity::Elbow => "elbow",
            Singularity::Shoulder => "shoulder",
        })
    }
}

/// An inverse-kinematics or joint-rate failure. Lengths are in m, the
/// messages print mm. The caller (a path sampler) adds the sample time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IkError {
    /// the arm's structure has no closed form here
    Unsupported(Unsupported),
    /// a NaN or infinity in the input
    NonFinite,
    /// the wrist centre is farther from the shoulder (axis 2) than the arm reaches
    OutOfReach {
        /// shoulder to wrist centre, in the plane of the arm, m
        distance: f64,
        /// upper arm + forearm, m
        reach: f64,
    },
    /// the wrist centre is closer to the shoulder than the folded arm reaches
    TooClose {
        /// shoulder to wrist centre, in the plane of the arm, m
        distance: f64,
        /// |upper arm - forearm|, m
        inner_reach: f64,
    },
    /// the wrist centre is closer to axis 1 than the shoulder offset lets it be
    InsideShoulderOffset {
        /// wrist centre to axis 1, m
        distance: f64,
        /// the shoulder offset along axis 2 (d2 + d3 and the like), m
        offset: f64,
    },
    /// wrist singularity: axes 4 and 6 aligned, only `q4 + q6` (or `q4 - q6`)
    /// is determined and joint rates are unbounded
    WristSingularity {
        /// sine of the angle between axes 4 and 6 (`sin q5` up to its offset)
        sin_q5: f64,
    },
    /// elbow singularity: the arm fully stretched or folded
    ElbowSingularity {
        /// sine of the elbow angle
        sin_elbow: f64,
        /// stretched (`true`) or folded back (`false`)
        stretched: bool,
    },
    /// shoulder singularity: the wrist centre on the plane through axis 1
    /// parallel to axis 2
    ShoulderSingularity {
        /// wrist centre to that plane, m
        distance: f64,
    },
    /// between the previous sample of a path and this one the solution
    /// changed branch ([`super::Branch`]): the sign of `sin q5`, of the
    /// elbow's sine or of the shoulder distance flipped. A continuous joint
    /// path does that only through that singularity, where the joint rates
    /// are unbounded; otherwise the joints jumped to another branch near it.
    /// Either way the path cannot be followed there, and this is reported
    /// wherever the samples fall, so that a path's verdict does not depend
    /// on its sample count.
    BranchChange {
        /// the first measure that flipped: wrist, then elbow, then shoulder
        singularity: Singularity,
        /// its value at the previous sample ([`super::SingularityMeasures`]:
        /// `sin_q5`, `sin_elbow`, or `shoulder_distance` in m)
        before: f64,
        /// the same at this sample, of the other sign
        after: f64,
    },
    /// the Jacobian is singular (or too badly conditioned to invert)
    SingularJacobian {
        /// smallest singular value of `J`
        smallest_singular_value: f64,
        /// largest over smallest singular value (infinite when singular)
        condition: f64,
    },
    /// Newton's method ([`Kinematics::solve_near_numerically`]) did not
    /// reach the pose: out of reach, or too far from where it started
    ///
    /// [`Kinematics::solve_near_numerically`]: super::Kinematics::solve_near_numerically
    NotConverged {
        /// the tool's remaining position error, m
        position_error: f64,
        /// the tool's remaining rotation error, rad
        rotation_error: f64,
    },
    /// along a path followed numerically, a joint moved more between two
    /// nearby times than a continuous motion can: the solution jumped to
    /// another branch, or the path passes a singular configuration
    JointJump {
        /// the joint, 0-based
        joint: usize,
        /// its step, rad (m for a prismatic joint)
        step: f64,
    },
    /// no solution branch reproduced the pose by forward kinematics (a bug:
    /// please report it with the pose)
    NotVerified {
        /// best position error, m
        position_error: f64,
        /// best rotation-matrix error (largest entry)
        rotation_error: f64,
    },
}

impl IkError {
    /// How far (m) the wrist centre lies outside the arm's workspace, when the
    /// error is that the pose is unreachable; `None` for any other error.
    pub fn unreachable_by(&self) -> Option<f64> {
        match *self {
            IkError::OutOfReach { distance, reach } => Some(distance - reach),
            IkError::TooClose { distance, inner_reach } => Some(inner_reach - distance),
            IkError::InsideShoulderOffset { distance, offset } => Some(offset - distance),
            _ => None,
        }
    }

    /// Whether the pose is out of the arm's reach ([`IkError::unreachable_by`] is `Some`).
    pub fn is_unreachable(&self) -> bool {
        self.unreachable_by().is_some()
    }

    /// Whether the error is a singular configuration (joint rates unbounded).
    pub fn is_singularity(&self) -> bool {
        matches!(
            self,
            IkError::WristSingularity { .. }
                | IkError::ElbowSingularity { .. }
                | IkError::ShoulderSingularity { .. }
                | IkError::BranchChange { .. }
                | IkError::SingularJacobian { .. }
        )
    }
}

impl From<Unsupported> for IkError {
    fn from(u: Unsupported) -> Self {
        IkError::Unsupported(u)
    }
}

impl fmt::Display for IkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mm = |x: f64| x * 1e3;
        match *self {
            IkError::Unsupported(u) => {
                write!(f, "closed-form inverse kinematics not supported for this arm: {u}")
            }
            IkError::NonFinite => write!(f, "non-finite input (NaN or infinity)"),
            IkError::OutOfReach { distance, reach } => write!(
                f,
                "wrist centre {:.1} mm from the shoulder, reach {:.1} mm: out of reach by {:.1} mm",
                mm(distance),
                mm(reach),
                mm(distance - reach)
            ),
            IkError::TooClose { distance, inner_reach } => write!(
                f,
                "wrist centre {:.1} mm from the shoulder, the folded arm reaches no closer than \
                 {:.1} mm: out of reach by {:.1} mm",
                mm(distance),
                mm(inner_reach),
                mm(inner_reach - distance)
            ),
            IkError::InsideShoulderOffset { distance, offset } => write!(
                f,
                "wrist centre {:.1} mm from axis 1, inside the shoulder offset of {:.1} mm: \
                 out of reach by {:.1} mm",
                mm(distance),
                mm(offset),
                mm(offset - distance)
            ),
            IkError::WristSingularity { sin_q5 } => write!(
                f,
                "wrist singularity: axes 4 and 6 aligned (sin q5 = {sin_q5:.2e}), joint rates \
                 unbounded"
            ),
            IkError::ElbowSingularity { sin_elbow, stretched } => write!(
                f,
                "elbow singularity: arm fully {} (sin of the elbow angle {:.2e}), joint rates \
                 unbounded",
                if stretched { "stretched" } else { "folded" },
                sin_elbow
            ),
            IkError::ShoulderSingularity { distance } => write!(
                f,
                "shoulder singularity: wrist centre {:.3} mm from the plane through axis 1 \
                 parallel to axis 2, joint rates unbounded",
                mm(distance)
            ),
            IkError::BranchChange { singularity, before, after } => {
                let (measure, before, after, unit) = match singularity {
                    Singularity::Wrist => ("sin q5", before, after, ""),
                    Singularity::Elbow => ("the sine of the elbow angle", before, after, ""),
                    Singularity::Shoulder => {
                        let measure = "the wrist centre's distance from the plane through axis 1 \
                                       parallel to axis 2";
                        (measure, mm(before), mm(after), " mm")
                    }
                };
                write!(
                    f,
                    "the arm changed branch at the {singularity} singularity since the previous \
                     sample ({measure} from {before:.2e}{unit} to {after:.2e}{unit}): the path \
                     crosses it, or the joints jump, and joint rates are unbounded there"
                )
            }
            IkError::SingularJacobian { smallest_singular_value, condition } => write!(
                f,
                "singular Jacobian: smallest singular value {smallest_singular_value:.2e}, \
                 condition number {condition:.2e}"
            ),
            IkError::NotConverged { position_error, rotation_error } => write!(
                f,
                "Newton's method did not reach the pose: still {:.2e} mm and {:.2e} rad away \
                 (out of reach, or too far from the previous sample's joints)",
                mm(position_error),
                rotation_error
            ),
            IkError::JointJump { joint, step } => write!(
                f,
                "joint {} moved {step:.3} rad (m if prismatic) between two nearby times: the \
                 solution jumped to another branch, or the path passes a singular configuration",
                joint + 1
            ),
            IkError::NotVerified { position_error, rotation_error } => write!(
                f,
                "no inverse-kinematics branch reproduced the pose (best errors {:.2e} mm, \
                 {:.2e} in rotation); this is a bug",
                mm(position_error),
                rotation_error
            ),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for IkError {}
