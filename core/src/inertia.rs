//! Rigid-body inertia over any [`Scalar`]: a symmetric 3x3 matrix stored
//! as its six entries ([`Sym3`]) and a body's mass, first moment and
//! rotational inertia about a frame origin ([`BodyInertia`]), moved between
//! frames.
//!
//! nalgebra has no symmetric storage; [`Sym3`] keeps the six distinct
//! entries so that a congruence `R S R^T` and a product `S v` form each
//! entry once (and a symbolic trace sees each once).

use crate::frames::{Step, Transform};
use crate::model::Link;
use crate::Scalar;
use core::ops::{Add, Mul};
use nalgebra::{Matrix3, Vector3};

/// A symmetric 3x3 matrix, stored as its six distinct entries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sym3<S> {
    /// `[0][0]`
    pub xx: S,
    /// `[1][1]`
    pub yy: S,
    /// `[2][2]`
    pub zz: S,
    /// `[0][1] = [1][0]`
    pub xy: S,
    /// `[0][2] = [2][0]`
    pub xz: S,
    /// `[1][2] = [2][1]`
    pub yz: S,
}

impl<S: Scalar> Sym3<S> {
    /// The zero matrix.
    pub fn zero() -> Self {
        let z = S::zero();
        Sym3 { xx: z, yy: z, zz: z, xy: z, xz: z, yz: z }
    }

    /// Model constants `[xx, yy, zz, xy, xz, yz]`.
    #[inline(always)]
    pub fn constant(v: [f64; 6]) -> Self {
        let [xx, yy, zz, xy, xz, yz] = v.map(S::constant);
        Sym3 { xx, yy, zz, xy, xz, yz }
    }

    /// The full matrix.
    pub fn matrix(&self) -> Matrix3<S> {
        Matrix3::new(
            self.xx, self.xy, self.xz, self.xy, self.yy, self.yz, self.xz, self.yz, self.zz,
        )
    }

    /// The upper triangle of a matrix taken as symmetric.
    pub fn from_upper(m: &Matrix3<S>) -> Self {
        Sym3 {
            xx: m[(0, 0)],
            yy: m[(1, 1)],
            zz: m[(2, 2)],
            xy: m[(0, 1)],
            xz: m[(0, 2)],
            yz: m[(1, 2)],
        }
    }

    /// `[xx, yy, zz, xy, xz, yz]`.
    pub fn entries(&self) -> [S; 6] {
        [self.xx, self.yy, self.zz, self.xy, self.xz, self.yz]
    }
}

impl<S: Scalar> Add for Sym3<S> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Sym3 {
            xx: self.xx + o.xx,
            yy: self.yy + o.yy,
            zz: self.zz + o.zz,
            xy: self.xy + o.xy,
            xz: self.xz + o.xz,
            yz: self.yz + o.yz,
        }
    }
}

impl<S: Scalar> Mul<Vector3<S>> for Sym3<S> {
    type Output = Vector3<S>;
    #[inline(always)]
    fn mul(self, v: Vector3<S>) -> Vector3<S> {
        Vector3::new(
            self.xx * v.x + self.xy * v.y + self.xz * v.z,
            self.xy * v.x + self.yy * v.y + self.yz * v.z,
            self.xz * v.x + self.yz * v.y + self.zz * v.z,
        )
    }
}

/// Mass `m`, first moment `h = m c` and rotational inertia `I` about the
/// origin of the frame they are expressed in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyInertia<S> {
    /// kg
    pub mass: S,
    /// `mass * centre of mass`, kg·m
    pub first_moment: Vector3<S>,
    /// about the frame origin, kg·m²
    pub rotational: Sym3<S>,
}

impl<S: Scalar> BodyInertia<S> {
    /// No mass.
    pub fn zero() -> Self {
        BodyInertia { mass: S::zero(), first_moment: Vector3::zeros(), rotational: Sym3::zero() }
    }

    /// Model constants.
    pub fn constant(mass: f64, first_moment: [f64; 3], rotational: [f64; 6]) -> Self {
        BodyInertia {
            mass: S::constant(mass),
            first_moment: crate::frames::constant_vector(first_moment),
            rotational: Sym3::constant(rotational),
        }
    }

    /// The same body seen from the parent of a body frame through its
    /// `step` (the parallel-axis shift of the rotated parts).
    #[inline(always)]
    pub fn to_parent(&self, step: &Step<S>) -> Self {
        self.shifted(
            step.to_parent(self.first_moment),
            step.sym_to_parent(&self.rotational),
            step.origin,
        )
    }

    /// The same body seen from a frame in which this one sits at `placement`.
    pub fn transformed(&self, placement: &Transform<S>) -> Self {
        let r = &placement.rotation;
        let rotated = Sym3::from_upper(&(r * self.rotational.matrix() * r.transpose()));
        self.shifted(r * self.first_moment, rotated, placement.translation)
    }

    /// The parallel-axis theorem about a new origin: with `h` and `I`
    /// already in the new axes, `o` the old origin in the new frame and
    /// `g = h + m o`,
    ///
    /// ```text
    /// h' = g
    /// I' = I + ((h + g).o) 1 - (g o^T + o h^T)
    /// ```
    ///
    /// (the shift `2 (h.o) + m o.o` on the diagonal, less
    /// `h o^T + o h^T + m o o^T`, regrouped).
    #[inline(always)]
    fn shifted(&self, h: Vector3<S>, rotated: Sym3<S>, o: Vector3<S>) -> Self {
        let m = self.mass;
        let mo = o * m;
        let g = h + mo;
        let u = (h + h) + mo;
        let diagonal = u.dot(&o);
        let shift = Sym3 {
            xx: diagonal - o.x * u.x,
            yy: diagonal - o.y * u.y,
            zz: diagonal - o.z * u.z,
            xy: -(g.x * o.y + o.x * h.y),
            xz: -(g.x * o.z + o.x * h.z),
            yz: -(g.y * o.z + o.y * h.z),
        };
        BodyInertia { mass: m, first_moment: g, rotational: rotated + shift }
    }
}

impl<S: Scalar> Add for BodyInertia<S> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        BodyInertia {
            mass: self.mass + o.mass,
            first_moment: self.first_moment + o.first_moment,
            rotational: self.rotational + o.rotational,
        }
    }
}

impl BodyInertia<f64> {
    /// A link (or payload) given in its own frame: inertia about the centre
    /// of mass moved to the frame origin.
    pub fn of_link(link: &Link) -> Self {
        let i = &link.inertia;
        let about_com = BodyInertia {
            mass: link.mass,
            first_moment: Vector3::zeros(),
            rotational: Sym3 { xx: i.xx, yy: i.yy, zz: i.zz, xy: i.xy, xz: i.xz, yz: i.yz },
        };
        let com = Transform { rotation: Matrix3::identity(), translation: Vector3::from(link.com) };
        about_com.transformed(&com)
    }
}
