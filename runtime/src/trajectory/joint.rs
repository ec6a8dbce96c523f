//! Joint-space quintic interpolation.

use nalgebra::SVector;

use super::{check_duration, Profile, ProfileSpec, Quintic, TrajectoryError};
use robodyn_core::model::MAX_JOINT_VALUE;

/// A joint position (finite) within ±[`MAX_JOINT_VALUE`]: beyond it `f64`
/// no longer resolves a joint's motion (the sine of 1e20 rad is noise).
fn check_position(joint: usize, what: &'static str, value: f64) -> Result<(), TrajectoryError> {
    if value.abs() <= MAX_JOINT_VALUE {
        return Ok(());
    }
    Err(TrajectoryError::JointValueTooLarge { joint, what, value })
}

/// Joint positions, velocities and accelerations at one end of a segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointState<const N: usize> {
    /// q, rad (m for prismatic joints)
    pub q: SVector<f64, N>,
    /// q', rad/s
    pub qd: SVector<f64, N>,
    /// q'', rad/s²
    pub qdd: SVector<f64, N>,
}

impl<const N: usize> JointState<N> {
    /// At rest at `q`: zero velocity and acceleration.
    pub fn at_rest(q: SVector<f64, N>) -> Self {
        JointState { q, qd: SVector::zeros(), qdd: SVector::zeros() }
    }
}

/// Joint values and their first three derivatives at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointSample<const N: usize> {
    /// q(t)
    pub q: SVector<f64, N>,
    /// q'(t)
    pub qd: SVector<f64, N>,
    /// q''(t)
    pub qdd: SVector<f64, N>,
    /// q'''(t)
    pub qddd: SVector<f64, N>,
}

/// A joint-space motion: the joint state at any time of `[0, T]`.
pub trait JointTrajectory<const N: usize> {
    /// `T`, s.
    fn duration(&self) -> f64;
    /// q, q', q'' at time `t` (clamped into `[0, T]`).
    fn state(&self, t: f64) -> JointState<N>;
}

/// One [`Quintic`] per joint over a common duration: each joint meets its
/// position, velocity and acceleration at both ends.
///
/// `sample` clamps `t` into `[0, T]` (NaN counts as 0), like [`Quintic`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointQuintic<const N: usize> {
    joints: [Quintic; N],
    duration: f64,
}

impl<const N: usize> JointQuintic<N> {
    /// From `start` to `end` in `duration` s.
    ///
    /// Errors: [`TrajectoryError::InvalidDuration`],
    /// [`TrajectoryError::JointNonFinite`] (naming the joint and the value:
    /// `q0`, `qd0`, `qdd0`, `q1`, `qd1`, `qdd1`),
    /// [`TrajectoryError::JointValueTooLarge`] (a position beyond
    /// ±[`MAX_JOINT_VALUE`]), [`TrajectoryError::Overflow`].
    pub fn new(
        start: &JointState<N>,
        end: &JointState<N>,
        duration: f64,
    ) -> Result<Self, TrajectoryError> {
        let duration = check_duration(duration)?;
        let mut joints = [Quintic::ZERO; N];
        let starts = start.q.iter().zip(start.qd.iter()).zip(start.qdd.iter());
        let ends = end.q.iter().zip(end.qd.iter()).zip(end.qdd.iter());
        let boundaries = starts.zip(ends);
        for (i, (joint, (((&q0, &qd0), &qdd0), ((&q1, &qd1), &qdd1)))) in
            joints.iter_mut().zip(boundaries).enumerate()
        {
            let values = [
                ("q0", q0),
                ("qd0", qd0),
                ("qdd0", qdd0),
                ("q1", q1),
                ("qd1", qd1),
                ("qdd1", qdd1),
            ];
            if let Some(&(what, value)) = values.iter().find(|(_, v)| !v.is_finite()) {
                return Err(TrajectoryError::JointNonFinite { joint: i, what, value });
            }
            check_position(i, "q0", q0)?;
            check_position(i, "q1", q1)?;
            let [p0, v0, a0, p1, v1, a1] = values.map(|(_, v)| v);
            *joint = Quintic::new(p0, v0, a0, p1, v1, a1, duration)?;
        }
        Ok(JointQuintic { joints, duration })
    }

    /// Rest to rest from `q0` to `q1` in `duration` s.
    pub fn rest_to_rest(
        q0: &SVector<f64, N>,
        q1: &SVector<f64, N>,
        duration: f64,
    ) -> Result<Self, TrajectoryError> {
        Self::new(&JointState::at_rest(*q0), &JointState::at_rest(*q1), duration)
    }

    /// `T`, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Joint `i`'s quintic, if `i < N`.
    pub fn joint(&self, i: usize) -> Option<&Quintic> {
        self.joints.get(i)
    }

    /// q, q', q'', q''' at time `t` (clamped into `[0, T]`).
    pub fn sample(&self, t: f64) -> JointSample<N> {
        let samples = self.joints.map(|joint| joint.sample(t));
        JointSample {
            q: SVector::from(samples.map(|x| x.position)),
            qd: SVector::from(samples.map(|x| x.velocity)),
            qdd: SVector::from(samples.map(|x| x.acceleration)),
            qddd: SVector::from(samples.map(|x| x.jerk)),
        }
    }

    /// q(t)
    pub fn q(&self, t: f64) -> SVector<f64, N> {
        self.sample(t).q
    }

    /// q'(t)
    pub fn qd(&self, t: f64) -> SVector<f64, N> {
        self.sample(t).qd
    }

    /// q''(t)
    pub fn qdd(&self, t: f64) -> SVector<f64, N> {
        self.sample(t).qdd
    }
}

impl<const N: usize> JointTrajectory<N> for JointQuintic<N> {
    fn duration(&self) -> f64 {
        self.duration
    }

    fn state(&self, t: f64) -> JointState<N> {
        let s = self.sample(t);
        JointState { q: s.q, qd: s.qd, qdd: s.qdd }
    }
}

/// Every joint from `from` to `to` at once, in proportion, along one speed
/// profile over the largest travel `L = max |to_i - from_i|`:
/// `q(t) = from + (to - from) s(t) / L`, so the joint that travels farthest
/// follows the profile and the others scale with it.
///
/// `state` clamps `t` into `[0, T]` (NaN counts as 0), like [`Profile`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLine<const N: usize> {
    from: SVector<f64, N>,
    delta: SVector<f64, N>,
    profile: Profile,
}

impl<const N: usize> JointLine<N> {
    /// From `from` to `to` along the profile `spec` over the largest travel.
    ///
    /// Errors: [`TrajectoryError::JointNonFinite`] for a non-finite end
    /// (`q0` for `from`, `q1` for `to`),
    /// [`TrajectoryError::JointValueTooLarge`] for one beyond
    /// ±[`MAX_JOINT_VALUE`], [`TrajectoryError::Overflow`] when a travel is
    /// not finite, and the profile's own errors (a zero travel is
    /// [`TrajectoryError::InvalidLength`]).
    pub fn new(
        from: &SVector<f64, N>,
        to: &SVector<f64, N>,
        spec: ProfileSpec,
    ) -> Result<Self, TrajectoryError> {
        for (what, end) in [("q0", from), ("q1", to)] {
            if let Some((joint, &value)) = end.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(TrajectoryError::JointNonFinite { joint, what, value });
            }
            for (joint, &value) in end.iter().enumerate() {
                check_position(joint, what, value)?;
            }
        }
        let delta = to - from;
        let travel = delta.iter().fold(0.0f64, |m, d| m.max(d.abs()));
        if !travel.is_finite() || delta.iter().any(|d| !d.is_finite()) {
            return Err(TrajectoryError::Overflow);
        }
        Ok(JointLine { from: *from, delta, profile: spec.build(travel)? })
    }

    /// The profile along the largest travel.
    pub fn profile(&self) -> &Profile {
        &self.profile
    }
}

impl<const N: usize> JointTrajectory<N> for JointLine<N> {
    fn duration(&self) -> f64 {
        self.profile.duration()
    }

    fn state(&self, t: f64) -> JointState<N> {
        let (q, qd, qdd) = self.profile.progress(t).along(&self.from, &self.delta);
        JointState { q, qd, qdd }
    }
}
