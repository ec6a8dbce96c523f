//! Speed profiles: a scalar path coordinate `s(t)` from 0 to `L` over
//! `[0, T]`, at rest at both ends.
//!
//! # Two-segment quintic: which peak speeds are feasible
//!
//! The paper's profile splits at `tc = T/2`. With `u = t/tc`, `P = L/2`,
//! `W = v tc` (v the speed at the midpoint) and the ratio `r = W/P = v T / L`
//! of that speed to the mean speed `L/T`, the first half is
//!
//! ```text
//! s1 = P (c3 u³ + c4 u⁴ + c5 u⁵),  c3 = 10 - 4r,  c4 = -15 + 7r,  c5 = 6 - 3r
//! ds1/du  = P u² [(30 - 12r) + (28r - 60) u + (30 - 15r) u²]
//! d²s1/du² = P u (u - 1) [(120 - 60r) u + (24r - 60)]
//! ```
//!
//! and the second half its mirror `s(t) = L - s1(T - t)`, so `s'(t) =
//! s1'(T - t)`: whatever holds for the speed on the first half holds on the
//! second.
//!
//! *Monotone (never backwards, no overshoot)*: the bracket in `ds1/du` is a
//! quadratic `g(u)` with `g(0) = 30 - 12r` and `g(1) = r`. Its vertex, when it
//! opens upwards (`r < 2`), is at `u* = (30 - 14r)/(30 - 15r) > 1` for
//! `r > 0`; when it does not (`r >= 2`) the minimum over an interval is at an
//! end anyway. So `g >= 0` on `[0, 1]` exactly when `g(0) >= 0` and
//! `g(1) >= 0`: `0 <= r <= 5/2`, i.e. `0 <= v <= 2.5 L/T`. Above, `s1' < 0`
//! just after the start (the path runs backwards, and by the mirror overshoots
//! `L` before the end); below 0 it runs backwards before the midpoint.
//!
//! *The midpoint speed is the peak speed*: `s1'` must not rise above `v`
//! before `tc`, i.e. `s1'' >= 0` on `[0, tc]`. As `u (u - 1) < 0` inside, that
//! needs the linear factor `m(u) = (120 - 60r) u + 24r - 60 <= 0` on `[0, 1]`:
//! `m(0) = 24r - 60 <= 0` and `m(1) = 60 - 36r <= 0`, so `5/3 <= r <= 5/2`.
//! For `0 <= r < 5/3` the speed peaks at `u = (60 - 24r)/(120 - 60r) < 1`,
//! above `v`. (Any profile's peak speed is at least the mean `L/T`, `r >= 1`;
//! this profile needs `5/3`.)
//!
//! [`Profile::two_segment_quintic`] takes `v` as the peak speed and requires
//! `5/3 L/T <= v <= 5/2 L/T`; [`Profile::two_segment_quintic_midpoint_speed`]
//! takes it as the midpoint speed only and requires the monotonicity range
//! `0 <= v <= 5/2 L/T`. The scenario (L = 1 m, T = 7.29 s, v = 0.27 m/s) has
//! r = 1.968: inside both.
//!
//! # Trapezoid
//!
//! With peak speed `v` and acceleration `a`, the ramps take `ta = v/a` each
//! and cover `v²/(2a)` each, so `v²/a <= L` is needed (`v <= sqrt(a L)`; at
//! equality the cruise vanishes: a triangle) and then `T = L/v + v/a`. Given
//! the duration instead, `L = v (T - ta)` fixes `ta = T - L/v`, which must be
//! in `(0, T/2]`: `L/T < v <= 2 L/T`, and `a = v/ta`.

use nalgebra::SVector;

use super::poly::Quintic;
use super::{check_duration, clamp_time, finite_positive, ProfileKind, TrajectoryError};

/// Relative slack on the feasibility limits, so that a limit computed with
/// rounding (`5.0 / 3.0 * L / T`) is still accepted. A speed within the slack
/// beyond a limit is moved onto it (a change of a relative 1e-12 at most), so
/// the profile keeps the limit's guarantees exactly.
const SLACK: f64 = 1e-12;

/// `s`, `s'`, `s''` of a profile at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ProfileSample {
    /// path coordinate s(t), in `[0, L]`
    pub s: f64,
    /// path speed s'(t)
    pub s_dot: f64,
    /// path acceleration s''(t)
    pub s_ddot: f64,
}

/// How far along its length a profile is at one time: `s/L` and its rates
/// `s'/L`, `s''/L`, for the paths that scale one displacement by it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Progress {
    /// `s/L`, from 0 to 1
    pub(crate) fraction: f64,
    /// `s'/L`, 1/s
    pub(crate) rate: f64,
    /// `s''/L`, 1/s²
    pub(crate) rate_dot: f64,
}

impl Progress {
    /// `start + delta s/L`, with its rates `delta s'/L` and `delta s''/L`.
    pub(crate) fn along<const N: usize>(
        &self,
        start: &SVector<f64, N>,
        delta: &SVector<f64, N>,
    ) -> (SVector<f64, N>, SVector<f64, N>, SVector<f64, N>) {
        (start + delta * self.fraction, delta * self.rate, delta * self.rate_dot)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    /// one quintic over `[0, T]`
    Single(Quintic),
    /// `first` on `[0, T/2]`, then `L - first(T - t)`
    Mirrored(Quintic),
    /// ramps of `t_acc` at `±acc`, cruise at `speed` between
    Trapezoid { speed: f64, acc: f64, t_acc: f64 },
}

/// A rest-to-rest speed profile: `s(t)` from `s(0) = 0` to `s(T) = L`, with
/// `s'(0) = s'(T) = 0`.
///
/// Evaluation clamps `t` into `[0, T]` (NaN counts as 0): before the start
/// the profile is at rest at 0, after the end at rest at `L` (for the
/// trapezoid and triangle, `s''` is then the ramp's `±a`, the value at the
/// nearer end).
///
/// Lengths are in any unit (m for a Cartesian line, rad for a pure
/// reorientation); speeds and accelerations in that unit per s and s².
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Profile {
    kind: ProfileKind,
    length: f64,
    duration: f64,
    peak_speed: f64,
    peak_acceleration: f64,
    shape: Shape,
}

/// A profile's parameters without its length, for [`CartesianLine::new`],
/// which supplies the length (the line's, or the rotation angle for a pure
/// reorientation). [`ProfileSpec::build`] calls the matching [`Profile`]
/// constructor.
///
/// [`CartesianLine::new`]: super::CartesianLine::new
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ProfileSpec {
    /// [`Profile::quintic`]
    Quintic {
        /// T, s
        duration: f64,
    },
    /// [`Profile::two_segment_quintic`]
    TwoSegmentQuintic {
        /// T, s
        duration: f64,
        /// peak (= midpoint) speed
        peak_speed: f64,
    },
    /// [`Profile::two_segment_quintic_midpoint_speed`]
    TwoSegmentQuinticMidpointSpeed {
        /// T, s
        duration: f64,
        /// speed at `T/2`
        midpoint_speed: f64,
    },
    /// [`Profile::trapezoidal`]
    Trapezoidal {
        /// cruise speed
        peak_speed: f64,
        /// ramp acceleration
        peak_acceleration: f64,
    },
    /// [`Profile::trapezoidal_with_duration`]
    TrapezoidalWithDuration {
        /// T, s
        duration: f64,
        /// cruise speed
        peak_speed: f64,
    },
    /// [`Profile::triangular`]
    Triangular {
        /// T, s
        duration: f64,
    },
}

impl ProfileSpec {
    /// The profile over `length`.
    pub fn build(self, length: f64) -> Result<Profile, TrajectoryError> {
        match self {
            ProfileSpec::Quintic { duration } => Profile::quintic(length, duration),
            ProfileSpec::TwoSegmentQuintic { duration, peak_speed } => {
                Profile::two_segment_quintic(length, duration, peak_speed)
            }
            ProfileSpec::TwoSegmentQuinticMidpointSpeed { duration, midpoint_speed } => {
                Profile::two_segment_quintic_midpoint_speed(length, duration, midpoint_speed)
            }
            ProfileSpec::Trapezoidal { peak_speed, peak_acceleration } => {
                Profile::trapezoidal(length, peak_speed, peak_acceleration)
            }
            ProfileSpec::TrapezoidalWithDuration { duration, peak_speed } => {
                Profile::trapezoidal_with_duration(length, duration, peak_speed)
            }
            ProfileSpec::Triangular { duration } => Profile::triangular(length, duration),
        }
    }
}

fn check_length(length: f64) -> Result<f64, TrajectoryError> {
    finite_positive(length, |length| TrajectoryError::InvalidLength { length })
}

/// The checks every profile given a duration starts with, in this order.
fn length_and_duration(length: f64, duration: f64) -> Result<(f64, f64), TrajectoryError> {
    Ok((check_length(length)?, check_duration(duration)?))
}

/// As [`length_and_duration`], then a peak speed that must be finite (the
/// profile checks its range itself).
fn length_duration_and_speed(
    length: f64,
    duration: f64,
    speed: f64,
) -> Result<(f64, f64, f64), TrajectoryError> {
    let (length, duration) = length_and_duration(length, duration)?;
    if !speed.is_finite() {
        return Err(TrajectoryError::InvalidSpeed { speed });
    }
    Ok((length, duration, speed))
}

fn check_positive_speed(speed: f64) -> Result<f64, TrajectoryError> {
    finite_positive(speed, |speed| TrajectoryError::InvalidSpeed { speed })
}

/// The speed `v` of `profile` over `length` in `duration` s, moved onto
/// `max_speed` if it is above it by no more than the slack;
/// [`TrajectoryError::PeakSpeedTooHigh`] beyond.
fn speed_at_most(
    profile: ProfileKind,
    length: f64,
    duration: f64,
    v: f64,
    max_speed: f64,
) -> Result<f64, TrajectoryError> {
    if v > max_speed * (1.0 + SLACK) {
        return Err(TrajectoryError::PeakSpeedTooHigh {
            profile,
            length,
            duration,
            peak_speed: v,
            max_speed,
        });
    }
    Ok(v.min(max_speed))
}

fn finite_or_overflow(x: f64) -> Result<f64, TrajectoryError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(TrajectoryError::Overflow)
    }
}

impl Profile {
    /// Single rest-to-rest quintic, `s = L (10u³ - 15u⁴ + 6u⁵)`, `u = t/T`
    /// (zero acceleration at both ends). Peak speed `15/8 L/T`, peak
    /// acceleration `10/√3 L/T²`.
    pub fn quintic(length: f64, duration: f64) -> Result<Self, TrajectoryError> {
        let (length, duration) = length_and_duration(length, duration)?;
        let q = Quintic::rest_to_rest(0.0, length, duration)?;
        Ok(Profile {
            kind: ProfileKind::Quintic,
            length,
            duration,
            peak_speed: q.velocity(0.5 * duration),
            peak_acceleration: q.max_abs_acceleration(),
            shape: Shape::Single(q),
        })
    }

    /// The paper's profile (see the module documentation): two quintics
    /// split at `tc = T/2`, the first from rest (`s = s' = s'' = 0`) to
    /// `s(tc) = L/2`, `s'(tc) = peak_speed`, `s''(tc) = 0`, the second its
    /// mirror `s(t) = L - s1(T - t)`.
    ///
    /// `peak_speed` is the maximum of `s'`, reached at `tc`; that requires
    /// `5/3 L/T <= peak_speed <= 5/2 L/T`, else
    /// [`TrajectoryError::PeakSpeedTooLow`] or
    /// [`TrajectoryError::PeakSpeedTooHigh`].
    pub fn two_segment_quintic(
        length: f64,
        duration: f64,
        peak_speed: f64,
    ) -> Result<Self, TrajectoryError> {
        let (length, duration, peak_speed) =
            length_duration_and_speed(length, duration, peak_speed)?;
        let min_speed = 5.0 * length / (3.0 * duration);
        if peak_speed < min_speed * (1.0 - SLACK) {
            return Err(TrajectoryError::PeakSpeedTooLow {
                profile: ProfileKind::TwoSegmentQuintic,
                length,
                duration,
                peak_speed,
                min_speed,
            });
        }
        Self::two_segment(length, duration, peak_speed.max(min_speed))
    }

    /// As [`Profile::two_segment_quintic`], but `midpoint_speed` is only the
    /// speed at `tc`, not necessarily the peak: only monotonicity of `s` is
    /// required, `0 <= midpoint_speed <= 5/2 L/T`. Below `5/3 L/T` the speed
    /// peaks before `tc` above `midpoint_speed` ([`Profile::peak_speed`]
    /// reports the true peak). Errors: [`TrajectoryError::InvalidSpeed`] for
    /// a negative or non-finite speed, [`TrajectoryError::PeakSpeedTooHigh`].
    pub fn two_segment_quintic_midpoint_speed(
        length: f64,
        duration: f64,
        midpoint_speed: f64,
    ) -> Result<Self, TrajectoryError> {
        let (length, duration) = length_and_duration(length, duration)?;
        if !(midpoint_speed.is_finite() && midpoint_speed >= 0.0) {
            return Err(TrajectoryError::InvalidSpeed { speed: midpoint_speed });
        }
        Self::two_segment(length, duration, midpoint_speed)
    }

    fn two_segment(length: f64, duration: f64, v: f64) -> Result<Self, TrajectoryError> {
        let max_speed = 2.5 * length / duration;
        let v = speed_at_most(ProfileKind::TwoSegmentQuintic, length, duration, v, max_speed)?;
        let tc = 0.5 * duration;
        let first = Quintic::new(0.0, 0.0, 0.0, 0.5 * length, v, 0.0, tc)?;
        // speed extrema: u = 1 (v) and the root of the linear factor of s1''
        let r = v * duration / length;
        let mut peak_speed = v;
        let lin = 120.0 - 60.0 * r;
        if lin != 0.0 {
            let u = (60.0 - 24.0 * r) / lin;
            if u > 0.0 && u < 1.0 {
                peak_speed = peak_speed.max(first.velocity(u * tc));
            }
        }
        Ok(Profile {
            kind: ProfileKind::TwoSegmentQuintic,
            length,
            duration,
            peak_speed,
            peak_acceleration: first.max_abs_acceleration(),
            shape: Shape::Mirrored(first),
        })
    }

    /// Trapezoid from peak (cruise) speed and acceleration; the duration
    /// follows, `T = L/v + v/a` (see the module documentation).
    /// [`TrajectoryError::PeakSpeedUnreachable`] if `v²/a > L`; at equality
    /// the profile is a triangle.
    pub fn trapezoidal(
        length: f64,
        peak_speed: f64,
        peak_acceleration: f64,
    ) -> Result<Self, TrajectoryError> {
        let length = check_length(length)?;
        let v = check_positive_speed(peak_speed)?;
        let a = finite_positive(peak_acceleration, |acceleration| {
            TrajectoryError::InvalidAcceleration { acceleration }
        })?;
        if v * v > a * length * (1.0 + SLACK) {
            return Err(TrajectoryError::PeakSpeedUnreachable {
                length,
                peak_speed: v,
                peak_acceleration: a,
                max_speed: libm::sqrt(a * length),
            });
        }
        let t_acc = finite_or_overflow(v / a)?;
        let duration = finite_or_overflow(length / v + t_acc)?;
        Ok(Self::ramp(ProfileKind::Trapezoidal, length, duration, v, a, t_acc.min(0.5 * duration)))
    }

    /// Trapezoid from duration and peak (cruise) speed; the acceleration
    /// follows, `a = v / (T - L/v)`. Requires `L/T < v <= 2 L/T`
    /// ([`TrajectoryError::PeakSpeedTooLow`], [`TrajectoryError::PeakSpeedTooHigh`]);
    /// at `v = 2 L/T` it is the triangle.
    pub fn trapezoidal_with_duration(
        length: f64,
        duration: f64,
        peak_speed: f64,
    ) -> Result<Self, TrajectoryError> {
        let (length, duration, v) = length_duration_and_speed(length, duration, peak_speed)?;
        let mean = length / duration;
        let max_speed = 2.0 * mean;
        let low = TrajectoryError::PeakSpeedTooLow {
            profile: ProfileKind::Trapezoidal,
            length,
            duration,
            peak_speed: v,
            min_speed: mean,
        };
        if v <= mean {
            return Err(low);
        }
        let v = speed_at_most(ProfileKind::Trapezoidal, length, duration, v, max_speed)?;
        let t_acc = (duration - length / v).min(0.5 * duration);
        if t_acc <= 0.0 {
            return Err(low);
        }
        let a = finite_or_overflow(v / t_acc)?;
        Ok(Self::ramp(ProfileKind::Trapezoidal, length, duration, v, a, t_acc))
    }

    /// Triangle: constant acceleration `4L/T²` to the peak speed `2L/T` at
    /// `T/2`, then constant deceleration.
    pub fn triangular(length: f64, duration: f64) -> Result<Self, TrajectoryError> {
        let (length, duration) = length_and_duration(length, duration)?;
        let t_acc = 0.5 * duration;
        let v = finite_or_overflow(2.0 * length / duration)?;
        let a = finite_or_overflow(v / t_acc)?;
        Ok(Self::ramp(ProfileKind::Triangular, length, duration, v, a, t_acc))
    }

    fn ramp(kind: ProfileKind, length: f64, duration: f64, v: f64, a: f64, t_acc: f64) -> Self {
        Profile {
            kind,
            length,
            duration,
            peak_speed: v,
            peak_acceleration: a,
            shape: Shape::Trapezoid { speed: v, acc: a, t_acc },
        }
    }

    /// The profile over `length` described by `spec`.
    pub fn new(length: f64, spec: ProfileSpec) -> Result<Self, TrajectoryError> {
        spec.build(length)
    }

    /// Which profile this is.
    pub fn kind(&self) -> ProfileKind {
        self.kind
    }

    /// `L`, the value of `s` at the end.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// `T`, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Largest `s'` over the profile (exact, not sampled).
    pub fn peak_speed(&self) -> f64 {
        self.peak_speed
    }

    /// Largest `|s''|` over the profile (exact, not sampled).
    pub fn peak_acceleration(&self) -> f64 {
        self.peak_acceleration
    }

    /// `s`, `s'`, `s''` at time `t` (clamped into `[0, T]`).
    pub fn sample(&self, t: f64) -> ProfileSample {
        let t = clamp_time(t, self.duration);
        match self.shape {
            Shape::Single(q) => {
                let x = q.sample(t);
                ProfileSample { s: x.position, s_dot: x.velocity, s_ddot: x.acceleration }
            }
            Shape::Mirrored(first) => {
                if t <= 0.5 * self.duration {
                    let x = first.sample(t);
                    ProfileSample { s: x.position, s_dot: x.velocity, s_ddot: x.acceleration }
                } else {
                    let x = first.sample(self.duration - t);
                    ProfileSample {
                        s: self.length - x.position,
                        s_dot: x.velocity,
                        s_ddot: -x.acceleration,
                    }
                }
            }
            Shape::Trapezoid { speed, acc, t_acc } => {
                if t < t_acc {
                    ProfileSample { s: 0.5 * acc * t * t, s_dot: acc * t, s_ddot: acc }
                } else if t > self.duration - t_acc {
                    let tau = self.duration - t;
                    ProfileSample {
                        s: self.length - 0.5 * acc * tau * tau,
                        s_dot: acc * tau,
                        s_ddot: -acc,
                    }
                } else {
                    ProfileSample { s: speed * (t - 0.5 * t_acc), s_dot: speed, s_ddot: 0.0 }
                }
            }
        }
    }

    /// `s/L`, `s'/L`, `s''/L` at time `t` (clamped into `[0, T]`).
    pub(crate) fn progress(&self, t: f64) -> Progress {
        let p = self.sample(t);
        let l = self.length;
        Progress { fraction: p.s / l, rate: p.s_dot / l, rate_dot: p.s_ddot / l }
    }

    /// s(t)
    pub fn s(&self, t: f64) -> f64 {
        self.sample(t).s
    }

    /// s'(t)
    pub fn s_dot(&self, t: f64) -> f64 {
        self.sample(t).s_dot
    }

    /// s''(t)
    pub fn s_ddot(&self, t: f64) -> f64 {
        self.sample(t).s_ddot
    }
}
