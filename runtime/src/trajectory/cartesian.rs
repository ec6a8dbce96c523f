//! A straight Cartesian line with single-axis reorientation (paper eqs. 1-14,
//! 19-20).

use nalgebra::{
    Isometry3, Matrix3, Matrix4, Rotation3, Translation3, Unit, UnitQuaternion, Vector3,
};

use super::rotation::{axis_angle, rodrigues};
use super::{Endpoint, Profile, ProfileSpec, TrajectoryError};

/// Tolerance on `|RᵀR - I|` and `|det R - 1|` for the end orientations.
const ROTATION_TOLERANCE: f64 = 1e-9;

/// Relative tolerance of [`CartesianLine::with_profile`] on the profile length.
const LENGTH_TOLERANCE: f64 = 1e-9;

/// The pose and its rates at one time, world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartesianSample {
    /// p(t), m
    pub position: Vector3<f64>,
    /// p'(t), m/s
    pub velocity: Vector3<f64>,
    /// p''(t), m/s²
    pub acceleration: Vector3<f64>,
    /// R(t)
    pub rotation: Rotation3<f64>,
    /// ω(t), rad/s, world frame: `R' Rᵀ = [ω]×`
    pub angular_velocity: Vector3<f64>,
    /// ω'(t), rad/s², world frame
    pub angular_acceleration: Vector3<f64>,
}

impl CartesianSample {
    /// The pose as an isometry.
    pub fn pose(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::from(self.position),
            UnitQuaternion::from_rotation_matrix(&self.rotation),
        )
    }

    /// The pose as a homogeneous transform `[R p; 0 0 0 1]` (paper eq. 20).
    pub fn homogeneous(&self) -> Matrix4<f64> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(self.rotation.matrix());
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.position);
        m
    }
}

/// A straight line from pose `(p_i, R_i)` to `(p_f, R_f)`, world frame, with
/// the orientation turning about one fixed axis, both driven by one
/// [`Profile`].
///
/// - Position: `p(t) = p_i + (p_f - p_i) s(t)/L`, `L = |p_f - p_i|`.
/// - Orientation: `Q = R_iᵀ R_f` is a rotation by `alpha` about `k` (see
///   [`axis_angle`]); `R(t) = R_i Rodrigues(k, alpha s(t)/L)`: the angle
///   follows the same normalised profile as the position. The axis is fixed
///   in the tool frame (`k`) and in the world (`R_i k`), and
///   `ω = R_i k alpha s'/L`, `ω' = R_i k alpha s''/L`.
/// - Pure reorientation (`p_f == p_i` exactly, `alpha > 0`): the profile runs
///   over the angle instead, `L` is `alpha` in rad and its speeds are rad/s.
/// - Neither translation nor rotation: [`TrajectoryError::NoMotion`].
///
/// `sample` clamps `t` into `[0, T]` (NaN counts as 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartesianLine {
    geometry: Geometry,
    /// `R_i k`
    axis_world: Unit<Vector3<f64>>,
    /// `R(t)` of a line that does not turn (`alpha = 0`): `R_i Rodrigues(k,
    /// 0)` once, the bits every sample would compute (Rodrigues of a zero
    /// angle, either sign, is exactly `I`), not a sine and a 3 x 3 product
    /// per sample
    held_rotation: Option<Rotation3<f64>>,
    profile: Profile,
}

fn check_position(what: &'static str, p: &Vector3<f64>) -> Result<(), TrajectoryError> {
    match p.iter().find(|x| !x.is_finite()) {
        Some(&value) => Err(TrajectoryError::NonFinite { what, value }),
        None => Ok(()),
    }
}

fn check_rotation(pose: Endpoint, r: &Rotation3<f64>) -> Result<(), TrajectoryError> {
    let m = r.matrix();
    if m.iter().any(|x| !x.is_finite()) {
        return Err(TrajectoryError::NotARotation { pose, deviation: f64::INFINITY });
    }
    let e: Matrix3<f64> = m.transpose() * m - Matrix3::identity();
    let deviation = e.iter().fold((m.determinant() - 1.0).abs(), |d, x| d.max(x.abs()));
    if deviation > ROTATION_TOLERANCE {
        return Err(TrajectoryError::NotARotation { pose, deviation });
    }
    Ok(())
}

impl CartesianLine {
    /// The line from `(start_position, start_rotation)` to `(end_position,
    /// end_rotation)` with the profile `spec` over its length (or, for a pure
    /// reorientation, its angle).
    ///
    /// Errors: [`TrajectoryError::NonFinite`] for a position,
    /// [`TrajectoryError::NotARotation`] for an orientation that is not
    /// orthonormal with determinant +1 (to 1e-9),
    /// [`TrajectoryError::NoMotion`], and whatever the profile reports.
    pub fn new(
        start_position: Vector3<f64>,
        start_rotation: Rotation3<f64>,
        end_position: Vector3<f64>,
        end_rotation: Rotation3<f64>,
        spec: ProfileSpec,
    ) -> Result<Self, TrajectoryError> {
        let geometry = Geometry::new(start_position, start_rotation, end_position, end_rotation)?;
        let profile = spec.build(geometry.path_length())?;
        geometry.finish(profile)
    }

    /// As [`CartesianLine::new`], from two isometries.
    pub fn from_isometries(
        start: &Isometry3<f64>,
        end: &Isometry3<f64>,
        spec: ProfileSpec,
    ) -> Result<Self, TrajectoryError> {
        Self::new(
            start.translation.vector,
            start.rotation.to_rotation_matrix(),
            end.translation.vector,
            end.rotation.to_rotation_matrix(),
            spec,
        )
    }

    /// As [`CartesianLine::new`] with a ready-made profile, whose length must
    /// be the line's length (or the angle, for a pure reorientation) to a
    /// relative 1e-9 ([`TrajectoryError::ProfileLengthMismatch`]).
    pub fn with_profile(
        start_position: Vector3<f64>,
        start_rotation: Rotation3<f64>,
        end_position: Vector3<f64>,
        end_rotation: Rotation3<f64>,
        profile: Profile,
    ) -> Result<Self, TrajectoryError> {
        let geometry = Geometry::new(start_position, start_rotation, end_position, end_rotation)?;
        let path_length = geometry.path_length();
        if (profile.length() - path_length).abs() > LENGTH_TOLERANCE * path_length {
            return Err(TrajectoryError::ProfileLengthMismatch {
                profile_length: profile.length(),
                path_length,
            });
        }
        geometry.finish(profile)
    }

    /// Pose, velocities and accelerations at time `t` (clamped into `[0, T]`).
    pub fn sample(&self, t: f64) -> CartesianSample {
        let g = &self.geometry;
        let progress = self.profile.progress(t);
        let (position, velocity, acceleration) = progress.along(&g.start_position, &g.delta);
        CartesianSample {
            position,
            velocity,
            acceleration,
            rotation: match self.held_rotation {
                Some(held) => held,
                None => g.start_rotation * rodrigues(&g.axis, g.angle * progress.fraction),
            },
            angular_velocity: self.axis_world.as_ref() * (g.angle * progress.rate),
            angular_acceleration: self.axis_world.as_ref() * (g.angle * progress.rate_dot),
        }
    }

    /// `T`, s.
    pub fn duration(&self) -> f64 {
        self.profile.duration()
    }

    /// `|p_f - p_i|`, m.
    pub fn length(&self) -> f64 {
        self.geometry.delta.norm()
    }

    /// The rotation angle `alpha` from `R_i` to `R_f`, rad, in `[0, pi]`.
    pub fn angle(&self) -> f64 {
        self.geometry.angle
    }

    /// The rotation axis in the start tool frame, `k` (z when there is no
    /// rotation).
    pub fn axis(&self) -> Unit<Vector3<f64>> {
        self.geometry.axis
    }

    /// The rotation axis in the world frame, `R_i k`.
    pub fn axis_world(&self) -> Unit<Vector3<f64>> {
        self.axis_world
    }

    /// The profile driving the line (over the length, or over the angle for a
    /// pure reorientation).
    pub fn profile(&self) -> &Profile {
        &self.profile
    }

    /// Whether the line translates (else it is a pure reorientation).
    pub fn translates(&self) -> bool {
        self.geometry.delta != Vector3::zeros()
    }

    /// The start pose `(p_i, R_i)`.
    pub fn start(&self) -> (Vector3<f64>, Rotation3<f64>) {
        (self.geometry.start_position, self.geometry.start_rotation)
    }

    /// The end pose `(p_f, R_f)`.
    pub fn end(&self) -> (Vector3<f64>, Rotation3<f64>) {
        (self.geometry.end_position, self.geometry.end_rotation)
    }
}

/// A validated line without its profile.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Geometry {
    start_position: Vector3<f64>,
    start_rotation: Rotation3<f64>,
    end_position: Vector3<f64>,
    end_rotation: Rotation3<f64>,
    /// `p_f - p_i`
    delta: Vector3<f64>,
    /// axis in the start tool frame
    axis: Unit<Vector3<f64>>,
    angle: f64,
}

impl Geometry {
    fn new(
        start_position: Vector3<f64>,
        start_rotation: Rotation3<f64>,
        end_position: Vector3<f64>,
        end_rotation: Rotation3<f64>,
    ) -> Result<Self, TrajectoryError> {
        check_position("start position", &start_position)?;
        check_position("end position", &end_position)?;
        check_rotation(Endpoint::Start, &start_rotation)?;
        check_rotation(Endpoint::End, &end_rotation)?;
        let delta = end_position - start_position;
        if let Some(&value) = delta.iter().find(|x| !x.is_finite()) {
            return Err(TrajectoryError::NonFinite {
                what: "end position - start position",
                value,
            });
        }
        // nalgebra's `tr_mul` sums each entry of `aᵀ b` as one column dot product
        // in a fixed order, so `Rᵀ R` comes out exactly symmetric: equal end
        // orientations give an angle of exactly 0
        let q = start_rotation.matrix().tr_mul(end_rotation.matrix());
        let (axis, angle) = axis_angle(&q);
        if delta == Vector3::zeros() && angle == 0.0 {
            return Err(TrajectoryError::NoMotion);
        }
        Ok(Geometry {
            start_position,
            start_rotation,
            end_position,
            end_rotation,
            delta,
            axis,
            angle,
        })
    }

    /// What the profile runs over: the length, or the angle if that is 0.
    fn path_length(&self) -> f64 {
        let l = self.delta.norm();
        if l > 0.0 {
            l
        } else {
            self.angle
        }
    }

    fn finish(self, profile: Profile) -> Result<CartesianLine, TrajectoryError> {
        // rates per unit of s must stay finite for every sample
        let l = profile.length();
        let scale = self.delta.amax().max(self.angle);
        let bound = scale * (profile.peak_speed() / l).max(profile.peak_acceleration() / l);
        if !bound.is_finite() {
            return Err(TrajectoryError::Overflow);
        }
        let axis_world = Unit::new_normalize(self.start_rotation * self.axis.into_inner());
        let held_rotation =
            (self.angle == 0.0).then(|| self.start_rotation * rodrigues(&self.axis, 0.0));
        Ok(CartesianLine { geometry: self, axis_world, held_rotation, profile })
    }
}
