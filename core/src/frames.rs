//! Frames over any [`Scalar`]: the step from one body frame to the next at a
//! joint position ([`Step`]) and general rigid transforms ([`Transform`]).
//!
//! A [`Step`] is what every algorithm walks the chain with. Its rotation is
//! `R = Rz(gamma) Rx(alpha) Rz(theta)` ([`crate::body`]; `gamma = 0` for a
//! D-H step), kept as plane rotations rather than a 3x3 matrix: rotating a
//! vector through a D-H step is two plane rotations (8 multiplications)
//! where a general matrix takes 9, and a symmetric matrix `R S R^T` is two
//! plane congruences.
//! A [`Transform`] is a general rotation and translation (nalgebra's
//! `Matrix3<S>` and `Vector3<S>`), for the base, the tool and the world
//! frames of forward kinematics; [`Transform::then_step`] composes one with
//! a step at the cost of the step's structure.

use crate::body::{BodyModel, JointMotion};
use crate::inertia::Sym3;
use crate::model::Pose;
use crate::Scalar;
use nalgebra::{Matrix3, Vector3};

/// A vector of model constants.
#[inline(always)]
pub fn constant_vector<S: Scalar>(v: [f64; 3]) -> Vector3<S> {
    Vector3::new(S::constant(v[0]), S::constant(v[1]), S::constant(v[2]))
}

/// The transform from a parent body frame into a body frame at one
/// configuration: `R = Rz(gamma) Rx(alpha) Rz(theta)`, origin `o` in parent
/// axes (see [`crate::body`]; `gamma` is zero for every D-H step, and its
/// rotation is then skipped).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step<S> {
    turns_gamma: bool,
    cos_gamma: S,
    sin_gamma: S,
    cos_alpha: S,
    sin_alpha: S,
    cos_theta: S,
    sin_theta: S,
    /// the body origin in parent-frame axes
    pub origin: Vector3<S>,
}

/// `Rz v` for `Rz = [[c, -s, 0], [s, c, 0], [0, 0, 1]]`.
#[inline(always)]
fn rz<S: Scalar>(c: S, s: S, v: Vector3<S>) -> Vector3<S> {
    Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
}

/// `Rz^T v`.
#[inline(always)]
fn rz_transpose<S: Scalar>(c: S, s: S, v: Vector3<S>) -> Vector3<S> {
    Vector3::new(c * v.x + s * v.y, c * v.y - s * v.x, v.z)
}

impl<S: Scalar> Step<S> {
    /// All zeros: a placeholder for scratch space, not a rotation.
    pub fn zeroed() -> Self {
        let z = S::zero();
        Step {
            turns_gamma: false,
            cos_gamma: z,
            sin_gamma: z,
            cos_alpha: z,
            sin_alpha: z,
            cos_theta: z,
            sin_theta: z,
            origin: Vector3::zeros(),
        }
    }

    /// The step of `body` at joint position `q` (one `sin_cos` per revolute joint).
    #[inline(always)]
    pub fn new(body: &BodyModel, q: S) -> Self {
        match Self::angle(body, q) {
            Some(theta) => {
                let (sin_theta, cos_theta) = theta.sin_cos();
                Self::revolute(body, sin_theta, cos_theta)
            }
            None => Self::prismatic(body, q),
        }
    }

    /// A step of `body`'s placement with the given `theta` and origin.
    #[inline(always)]
    fn with(body: &BodyModel, cos_theta: S, sin_theta: S, origin: Vector3<S>) -> Self {
        let p = &body.placement;
        Step {
            turns_gamma: p.turns_gamma(),
            cos_gamma: S::constant(p.cos_gamma),
            sin_gamma: S::constant(p.sin_gamma),
            cos_alpha: S::constant(p.cos_alpha),
            sin_alpha: S::constant(p.sin_alpha),
            cos_theta,
            sin_theta,
            origin,
        }
    }

    /// The joint frame of `body` before its motion: its placement alone
    /// (`q + offset = 0` for either kind of joint).
    pub fn fixed(body: &BodyModel) -> Self {
        let p = &body.placement;
        let (cos_beta, sin_beta) = (S::constant(p.cos_beta), S::constant(p.sin_beta));
        Self::with(body, cos_beta, sin_beta, constant_vector(p.origin))
    }

    /// `theta = q + offset` of a revolute joint; `None` for a prismatic one.
    #[inline(always)]
    pub fn angle(body: &BodyModel, q: S) -> Option<S> {
        match body.motion {
            JointMotion::Revolute { offset } => {
                Some(if offset == 0.0 { q } else { q + S::constant(offset) })
            }
            JointMotion::Prismatic { .. } => None,
        }
    }

    /// The step of a revolute `body` from the sine and cosine of its angle
    /// `theta = q + offset` ([`Step::angle`]), for callers that have them.
    #[inline(always)]
    pub fn revolute(body: &BodyModel, sin_theta: S, cos_theta: S) -> Self {
        Self::with(body, cos_theta, sin_theta, constant_vector(body.placement.origin))
    }

    /// The step of a prismatic `body` at joint position `q`: the placement's
    /// rotation, its origin moved by `q + offset` along the joint axis.
    #[inline(always)]
    fn prismatic(body: &BodyModel, q: S) -> Self {
        let p = &body.placement;
        let offset = body.offset();
        let d = if offset == 0.0 { q } else { q + S::constant(offset) };
        let [x, y, z] = p.origin.map(S::constant);
        // The axis in parent axes: Rz(gamma) Rx(alpha) z = Rz(gamma) (0, -sa, ca).
        let (ca, sa) = (S::constant(p.cos_alpha), S::constant(p.sin_alpha));
        let origin = if p.turns_gamma() {
            let axis = rz(
                S::constant(p.cos_gamma),
                S::constant(p.sin_gamma),
                Vector3::new(S::zero(), -sa, ca),
            );
            Vector3::new(x, y, z) + axis * d
        } else {
            Vector3::new(x, y - sa * d, z + ca * d)
        };
        Self::with(body, S::constant(p.cos_beta), S::constant(p.sin_beta), origin)
    }

    /// The steps of all `bodies` at `q`, each handed to `set(index, step)`,
    /// with the sines and cosines of the revolute joints taken two at a time
    /// ([`Scalar::sin_cos_pair`]: on `f64` both angles share one SIMD
    /// register; a symbolic scalar makes the same two calls as
    /// [`Step::new`]).
    #[inline(always)]
    pub fn each(bodies: &[BodyModel], q: &[S], mut set: impl FnMut(usize, Step<S>)) {
        let mut waiting: Option<(usize, &BodyModel, S)> = None;
        for (i, (body, &qi)) in bodies.iter().zip(q).enumerate() {
            let Some(theta) = Self::angle(body, qi) else {
                set(i, Self::prismatic(body, qi));
                continue;
            };
            match waiting.take() {
                Some((j, first, first_theta)) => {
                    let [(s_j, c_j), (s_i, c_i)] = S::sin_cos_pair(first_theta, theta);
                    set(j, Self::revolute(first, s_j, c_j));
                    set(i, Self::revolute(body, s_i, c_i));
                }
                None => waiting = Some((i, body, theta)),
            }
        }
        if let Some((j, body, theta)) = waiting {
            let (s, c) = theta.sin_cos();
            set(j, Self::revolute(body, s, c));
        }
    }

    /// `R^T v`: parent-frame axes to body-frame axes.
    #[inline(always)]
    pub fn to_body(&self, v: Vector3<S>) -> Vector3<S> {
        // Rz(gamma)^T, Rx(alpha)^T, then Rz(theta)^T.
        let v = if self.turns_gamma { rz_transpose(self.cos_gamma, self.sin_gamma, v) } else { v };
        let y = self.cos_alpha * v.y + self.sin_alpha * v.z;
        let z = self.cos_alpha * v.z - self.sin_alpha * v.y;
        Vector3::new(
            self.cos_theta * v.x + self.sin_theta * y,
            self.cos_theta * y - self.sin_theta * v.x,
            z,
        )
    }

    /// `R v`: body-frame axes to parent-frame axes.
    #[inline(always)]
    pub fn to_parent(&self, v: Vector3<S>) -> Vector3<S> {
        // Rz(theta) first, then Rx(alpha), then Rz(gamma).
        let x = self.cos_theta * v.x - self.sin_theta * v.y;
        let y = self.sin_theta * v.x + self.cos_theta * v.y;
        let v = Vector3::new(
            x,
            self.cos_alpha * y - self.sin_alpha * v.z,
            self.sin_alpha * y + self.cos_alpha * v.z,
        );
        if self.turns_gamma {
            rz(self.cos_gamma, self.sin_gamma, v)
        } else {
            v
        }
    }

    /// `(R v).z`, the same arithmetic as the z of [`Step::to_parent`]
    /// (`Rz(gamma)` keeps z).
    #[inline(always)]
    pub fn z_to_parent(&self, v: Vector3<S>) -> S {
        self.sin_alpha * (self.sin_theta * v.x + self.cos_theta * v.y) + self.cos_alpha * v.z
    }

    /// The body's z axis (its joint axis) in parent axes: `R e_z`, the
    /// third column of `R`, `Rz(gamma) (0, -sin alpha, cos alpha)`.
    #[inline(always)]
    pub fn axis(&self) -> Vector3<S> {
        let axis = Vector3::new(S::zero(), -self.sin_alpha, self.cos_alpha);
        if self.turns_gamma {
            rz(self.cos_gamma, self.sin_gamma, axis)
        } else {
            axis
        }
    }

    /// `R S R^T` of a symmetric matrix given in body axes: `Rz(theta)` and
    /// then `Rx(alpha)`, each a congruence by a plane rotation (23
    /// operations each where six matrix-vector products would take 72; with
    /// alpha a right angle or zero the second is a signed permutation and
    /// costs nothing in generated code).
    pub fn sym_to_parent(&self, s: &Sym3<S>) -> Sym3<S> {
        // Rz: rotates the (x, y) plane, z fixed.
        let (xx, yy, xy, xz, yz) =
            plane_congruence(self.cos_theta, self.sin_theta, s.xx, s.yy, s.xy, s.xz, s.yz);
        // Rx: rotates the (y, z) plane, x fixed.
        let (yy, zz, yz, xy, xz) =
            plane_congruence(self.cos_alpha, self.sin_alpha, yy, s.zz, yz, xy, xz);
        if !self.turns_gamma {
            return Sym3 { xx, yy, zz, xy, xz, yz };
        }
        // Rz(gamma): the (x, y) plane again.
        let (xx, yy, xy, xz, yz) =
            plane_congruence(self.cos_gamma, self.sin_gamma, xx, yy, xy, xz, yz);
        Sym3 { xx, yy, zz, xy, xz, yz }
    }

    /// `R = Rz(gamma) Rx(alpha) Rz(theta)` as a matrix.
    pub fn rotation(&self) -> Matrix3<S> {
        let r = rx_rz(self.cos_alpha, self.sin_alpha, self.cos_theta, self.sin_theta);
        if !self.turns_gamma {
            return r;
        }
        let (c, s, zero, one) = (self.cos_gamma, self.sin_gamma, S::zero(), S::one());
        Matrix3::new(c, -s, zero, s, c, zero, zero, zero, one) * r
    }

    /// The step as a general transform.
    pub fn transform(&self) -> Transform<S> {
        Transform { rotation: self.rotation(), translation: self.origin }
    }
}

/// `Rx(alpha) Rz(theta)` from the cosines and sines of the two angles.
#[inline(always)]
pub fn rx_rz<S: Scalar>(cos_alpha: S, sin_alpha: S, cos_theta: S, sin_theta: S) -> Matrix3<S> {
    let (ca, sa, ct, st) = (cos_alpha, sin_alpha, cos_theta, sin_theta);
    Matrix3::new(ct, -st, S::zero(), ca * st, ca * ct, -sa, sa * st, sa * ct, ca)
}

/// `R S R^T` for the rotation `R = [[c, -s], [s, c]]` of one coordinate
/// plane `(u, v)`, the third axis `w` fixed: `(uu, vv, uv, uw, vw)` to the
/// same entries of the result (`ww` is unchanged).
#[inline(always)]
fn plane_congruence<S: Scalar>(c: S, s: S, uu: S, vv: S, uv: S, uw: S, vw: S) -> (S, S, S, S, S) {
    let (cc, ss, cs) = (c * c, s * s, c * s);
    let cross = cs * uv + cs * uv;
    (
        cc * uu + ss * vv - cross,
        ss * uu + cc * vv + cross,
        cs * (uu - vv) + (cc - ss) * uv,
        c * uw - s * vw,
        s * uw + c * vw,
    )
}

/// A rigid transform: `p_parent = rotation * p_child + translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform<S: Scalar> {
    /// the child frame's axes in parent axes
    pub rotation: Matrix3<S>,
    /// the child frame's origin in the parent frame, m
    pub translation: Vector3<S>,
}

impl<S: Scalar> Transform<S> {
    /// The identity.
    #[inline]
    pub fn identity() -> Self {
        Transform { rotation: Matrix3::identity(), translation: Vector3::zeros() }
    }

    /// A transform of model constants.
    pub fn constant(t: &Transform<f64>) -> Self {
        Transform {
            rotation: t.rotation.map(S::constant),
            translation: t.translation.map(S::constant),
        }
    }

    /// `self * other`.
    pub fn then(&self, other: &Transform<S>) -> Transform<S> {
        Transform {
            rotation: self.rotation * other.rotation,
            translation: self.rotation * other.translation + self.translation,
        }
    }

    /// `self * step`: each row `r` of the rotation becomes `R_step^T r`
    /// ([`Step::to_body`]), so the step's structure is kept.
    #[inline]
    pub fn then_step(&self, step: &Step<S>) -> Transform<S> {
        // Rows by hand, not `[0, 1, 2].map`: the array maps were left as
        // calls in the `f64` inverse kinematics (callgrind).
        let row = |i: usize| step.to_body(self.rotation.row(i).transpose()).transpose();
        Transform {
            rotation: Matrix3::from_rows(&[row(0), row(1), row(2)]),
            translation: self.rotation * step.origin + self.translation,
        }
    }

    /// The inverse transform.
    pub fn inverse(&self) -> Transform<S> {
        let rotation = self.rotation.transpose();
        Transform { rotation, translation: -(rotation * self.translation) }
    }

    /// A point of the child frame in the parent frame.
    pub fn apply(&self, p: &Vector3<S>) -> Vector3<S> {
        self.rotation * p + self.translation
    }

    /// The child frame's z axis in parent axes.
    pub fn z_axis(&self) -> Vector3<S> {
        self.rotation.column(2).into_owned()
    }
}

impl Transform<f64> {
    /// From a file's `xyz` + `rpy` pose.
    pub fn from_pose(pose: &Pose) -> Self {
        Transform { rotation: pose.rotation(), translation: Vector3::from(pose.xyz) }
    }

    /// `Tx(a) Rx(alpha)`: the trailing part of a standard D-H step (the
    /// twist's sine and cosine snapped, [`crate::scalar::exact_sin_cos`]).
    pub fn x_step(a: f64, alpha: f64) -> Self {
        let (s, c) = crate::scalar::exact_sin_cos(alpha);
        Transform {
            rotation: Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
            translation: Vector3::new(a, 0.0, 0.0),
        }
    }

    /// Whether every entry is finite.
    pub fn is_finite(&self) -> bool {
        self.rotation.iter().chain(self.translation.iter()).all(|x| x.is_finite())
    }

    /// As an isometry (the rotation through a unit quaternion).
    pub fn to_isometry(&self) -> nalgebra::Isometry3<f64> {
        let rotation = nalgebra::UnitQuaternion::from_rotation_matrix(
            &nalgebra::Rotation3::from_matrix_unchecked(self.rotation),
        );
        nalgebra::Isometry3::from_parts(nalgebra::Translation3::from(self.translation), rotation)
    }

    /// From an isometry.
    pub fn from_isometry(t: &nalgebra::Isometry3<f64>) -> Self {
        Transform {
            rotation: t.rotation.to_rotation_matrix().into_inner(),
            translation: t.translation.vector,
        }
    }
}
