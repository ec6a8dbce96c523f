//! The one error type of the trajectory module.

use core::fmt;
use robodyn_core::model::MAX_JOINT_VALUE;
use robodyn_core::readable::Readable;

/// Which profile an error is about (also returned by [`Profile::kind`]).
///
/// [`Profile::kind`]: super::Profile::kind
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProfileKind {
    /// single rest-to-rest quintic, `s = L (10u³ - 15u⁴ + 6u⁵)`, `u = t/T`
    Quintic,
    /// the paper's: two quintics split at `T/2`, the second the mirror of the first
    TwoSegmentQuintic,
    /// constant acceleration, cruise, constant deceleration
    Trapezoidal,
    /// constant acceleration then constant deceleration, no cruise
    Triangular,
}

impl fmt::Display for ProfileKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ProfileKind::Quintic => "quintic",
            ProfileKind::TwoSegmentQuintic => "two-segment quintic",
            ProfileKind::Trapezoidal => "trapezoidal",
            ProfileKind::Triangular => "triangular",
        })
    }
}

/// Which end of a segment an error is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Endpoint {
    /// the initial pose
    Start,
    /// the final pose
    End,
}

impl fmt::Display for Endpoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Endpoint::Start => "start",
            Endpoint::End => "end",
        })
    }
}

/// Why a trajectory could not be built. Every constructor of this module
/// checks its request and returns one of these instead of producing NaN,
/// infinities or a motion other than the one asked for.
///
/// Lengths are in the profile's unit (m for a Cartesian line, rad for a pure
/// reorientation), speeds in that unit per second.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TrajectoryError {
    /// The duration is zero, negative, NaN or infinite.
    InvalidDuration {
        /// the duration given, s
        duration: f64,
    },
    /// A path length that is zero, negative, NaN or infinite.
    InvalidLength {
        /// the length given
        length: f64,
    },
    /// A speed that is zero, negative, NaN or infinite (a two-segment
    /// midpoint speed may be zero).
    InvalidSpeed {
        /// the speed given
        speed: f64,
    },
    /// An acceleration that is zero, negative, NaN or infinite.
    InvalidAcceleration {
        /// the acceleration given
        acceleration: f64,
    },
    /// A boundary value (position, velocity, acceleration) is NaN or infinite.
    NonFinite {
        /// which value (`"p0"`, `"v1"`, `"start position"`, ...)
        what: &'static str,
        /// the value (or the first non-finite component)
        value: f64,
    },
    /// A joint's boundary value is NaN or infinite.
    JointNonFinite {
        /// the joint index, from 0
        joint: usize,
        /// which value (`"q0"`, `"qd1"`, ...)
        what: &'static str,
        /// the value
        value: f64,
    },
    /// A joint position (`q0`, `q1`) beyond ±[`MAX_JOINT_VALUE`] rad or m,
    /// where `f64` no longer resolves a joint's motion (give an angle less
    /// its whole turns).
    ///
    /// [`MAX_JOINT_VALUE`]: robodyn_core::model::MAX_JOINT_VALUE
    JointValueTooLarge {
        /// the joint index, from 0
        joint: usize,
        /// which value (`"q0"`, `"q1"`)
        what: &'static str,
        /// the value
        value: f64,
    },
    /// The motion's derivatives are not representable in `f64` (a duration
    /// far too short, or too long, for the distance).
    Overflow,
    /// The requested peak speed is below what the profile can use:
    ///
    /// - two-segment quintic: below `5/3 L/T`. The midpoint speed is then not
    ///   the maximum: the speed rises above it before the midpoint (use
    ///   [`Profile::two_segment_quintic_midpoint_speed`] to allow that);
    /// - trapezoid of given duration: not above the mean speed `L/T`, so the
    ///   length cannot be covered in the duration.
    ///
    /// [`Profile::two_segment_quintic_midpoint_speed`]: super::Profile::two_segment_quintic_midpoint_speed
    PeakSpeedTooLow {
        /// the profile asked for
        profile: ProfileKind,
        /// path length `L`
        length: f64,
        /// duration `T`, s
        duration: f64,
        /// the peak speed asked for
        peak_speed: f64,
        /// the lowest admissible peak speed (exclusive for the trapezoid)
        min_speed: f64,
    },
    /// The requested peak speed is above what the profile can use:
    ///
    /// - two-segment quintic: above `5/2 L/T`. The first quintic would then
    ///   start with a negative speed: the path runs backwards after the start
    ///   and, by the mirror, overshoots the end before arriving;
    /// - trapezoid of given duration: above `2 L/T`, the triangular profile's
    ///   peak: accelerating to it would take more than half the duration.
    PeakSpeedTooHigh {
        /// the profile asked for
        profile: ProfileKind,
        /// path length `L`
        length: f64,
        /// duration `T`, s
        duration: f64,
        /// the peak speed asked for
        peak_speed: f64,
        /// the highest admissible peak speed
        max_speed: f64,
    },
    /// Trapezoid from peak speed and acceleration: accelerating to the peak
    /// speed and braking from it takes `v²/a`, more than the length. The
    /// highest reachable peak speed is `sqrt(a L)`.
    PeakSpeedUnreachable {
        /// path length `L`
        length: f64,
        /// the peak speed asked for
        peak_speed: f64,
        /// the acceleration asked for
        peak_acceleration: f64,
        /// `sqrt(a L)`
        max_speed: f64,
    },
    /// A rotation matrix that is not orthonormal with determinant +1 (to 1e-9).
    NotARotation {
        /// which pose
        pose: Endpoint,
        /// largest entry of `|RᵀR - I|`, or `1 - det` if that is larger
        deviation: f64,
    },
    /// A Cartesian line whose start and end poses coincide (no translation,
    /// no rotation): there is nothing to drive a profile over.
    NoMotion,
    /// [`CartesianLine::with_profile`] given a profile whose length is not the
    /// line's length (or, for a pure reorientation, its angle).
    ///
    /// [`CartesianLine::with_profile`]: super::CartesianLine::with_profile
    ProfileLengthMismatch {
        /// the profile's length
        profile_length: f64,
        /// the line's length (m) or, if it does not translate, its angle (rad)
        path_length: f64,
    },
}

impl fmt::Display for TrajectoryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use TrajectoryError::*;
        // Every number through `Readable`: an input of 1e300 is not written
        // with 301 digits.
        let r = Readable;
        match *self {
            InvalidDuration { duration } => {
                write!(f, "duration {} s: it must be finite and positive", r(duration))
            }
            InvalidLength { length } => {
                write!(f, "path length {}: it must be finite and positive", r(length))
            }
            InvalidSpeed { speed } => {
                write!(f, "speed {}: it must be finite and positive", r(speed))
            }
            InvalidAcceleration { acceleration } => {
                write!(f, "acceleration {}: it must be finite and positive", r(acceleration))
            }
            NonFinite { what, value } => write!(f, "{what} is {value}: it must be finite"),
            JointNonFinite { joint, what, value } => {
                write!(f, "joint {joint}: {what} is {value}: it must be finite")
            }
            JointValueTooLarge { joint, what, value } => write!(
                f,
                "joint {joint}: {what} is {}: it is beyond ±{} (rad or m), where f64 no longer \
                 resolves a joint's motion",
                r(value),
                r(MAX_JOINT_VALUE)
            ),
            Overflow => f.write_str(
                "the motion's velocity, acceleration or jerk overflows f64 \
                 (the duration is far too short or too long for the distance)",
            ),
            // Finite inputs whose ratio is not (a length of 1e9 in 1e-300 s):
            // said so, not "inf".
            PeakSpeedTooLow { profile, length, duration, .. }
            | PeakSpeedTooHigh { profile, length, duration, .. }
                if !(length / duration).is_finite() =>
            {
                write!(
                    f,
                    "{profile} profile over length {} in {} s: the mean speed (length / \
                     duration) overflows f64: the duration is far too short for the length",
                    r(length),
                    r(duration)
                )
            }
            PeakSpeedTooLow { profile, length, duration, peak_speed, min_speed } => {
                let mean = r(length / duration);
                let (length, duration, peak_speed, min_speed) =
                    (r(length), r(duration), r(peak_speed), r(min_speed));
                match profile {
                    ProfileKind::TwoSegmentQuintic => write!(
                        f,
                        "two-segment quintic over length {length} in {duration} s: peak speed \
                         {peak_speed} is below {min_speed} (5/3 of the mean speed {mean}); \
                         the speed would rise above it before the midpoint"
                    ),
                    _ => write!(
                        f,
                        "{profile} profile over length {length} in {duration} s: peak speed \
                         {peak_speed} must exceed the mean speed {min_speed} to cover the \
                         length in time"
                    ),
                }
            }
            PeakSpeedTooHigh { profile, length, duration, peak_speed, max_speed } => {
                let mean = r(length / duration);
                let (length, duration, peak_speed, max_speed) =
                    (r(length), r(duration), r(peak_speed), r(max_speed));
                match profile {
                    ProfileKind::TwoSegmentQuintic => write!(
                        f,
                        "two-segment quintic over length {length} in {duration} s: peak speed \
                         {peak_speed} is above {max_speed} (5/2 of the mean speed {mean}); \
                         the path would run backwards after the start and overshoot the end"
                    ),
                    _ => write!(
                        f,
                        "{profile} profile over length {length} in {duration} s: peak speed \
                         {peak_speed} is above {max_speed} (twice the mean speed {mean}, the \
                         triangular profile's peak): reaching it would take more than half \
                         the duration"
                    ),
                }
            }
            PeakSpeedUnreachable { length, peak_speed, peak_acceleration, max_speed } => {
                write!(
                    f,
                    "trapezoidal profile over length {}: peak speed {} cannot be reached at \
                     acceleration {} (accelerating to it and braking from it take a length v²/a ",
                    r(length),
                    r(peak_speed),
                    r(peak_acceleration),
                )?;
                match peak_speed / peak_acceleration * peak_speed {
                    needed if needed.is_finite() => write!(f, "= {}", r(needed))?,
                    _ => f.write_str("beyond f64's range")?,
                }
                write!(f, "); the highest reachable peak speed is {}", r(max_speed))
            }
            NotARotation { pose, deviation } => write!(
                f,
                "the {pose} orientation is not a rotation matrix (deviation {deviation} from \
                 orthonormal with determinant +1, tolerance 1e-9)"
            ),
            NoMotion => f.write_str(
                "start and end poses coincide (no translation, no rotation): nothing to move",
            ),
            ProfileLengthMismatch { profile_length, path_length } => {
                let (covered, long) = (r(profile_length), r(path_length));
                write!(f, "the profile covers {covered} but the line is {long} long")
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for TrajectoryError {}
