//! Forward dynamics by the articulated-body algorithm (Featherstone,
//! *Rigid Body Dynamics Algorithms*, 2008, §7.3, Table 7.1), over any
//! [`Scalar`]: `O(n)`, three passes, no mass matrix.
//!
//! robodyn's forward dynamics is the mass matrix and an `L D L^T` solve
//! ([`crate::forward_dynamics`]); this is the other choice, kept so that
//! the two can be compared on the same robot, traced and run (README,
//! "Forward dynamics"), and as an independent check of the first. With `s`
//! the joint's axis in its body frame (`[z; 0]` revolute, `[0; z]`
//! prismatic), spatial vectors `[angular; linear]` about the body origin:
//!
//! ```text
//! out:  v_i = X_i v_p + s qd_i          c_i = v_i x s qd_i
//!       I_i = body inertia              p_i = v_i x* I_i v_i
//! in:   U = I_i s   D = s.U + motor     u = tau_i - friction_i - s.p_i
//!       Ia = I_i - U U^T / D            pa = p_i + Ia c_i + U u / D
//!       I_p += X^T Ia X                 p_p += X^T pa
//! out:  a'_i = X_i a_p + c_i            qdd_i = (u - U.a'_i) / D
//!       a_i = a'_i + s qdd_i            a_base = [0; -g]
//! ```
//!
//! The articulated inertia is kept as three 3x3 blocks `[[A, B], [B^T, C]]`
//! (`A`, `C` symmetric), moved to the parent by a rotation and a shift of
//! origin (Featherstone §2.8 written out blockwise), so that a traced run
//! does not multiply 6x6 matrices full of zeros. The reflected motor
//! inertia adds to `D` (it sits on `M`'s diagonal), as Pinocchio's
//! armature does.

use crate::body::{BodyModel, JointMotion};
use crate::dynamics::friction_torque;
use crate::frames::{constant_vector, Step};
use crate::inertia::Sym3;
use crate::Scalar;
use nalgebra::{Matrix3, Vector3};

/// A spatial vector `[angular; linear]`, body-frame axes, about the body
/// origin: a motion (angular velocity, velocity of the origin) or a force
/// (moment about the origin, force).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spatial<S> {
    /// the angular part
    pub angular: Vector3<S>,
    /// the linear part
    pub linear: Vector3<S>,
}

impl<S: Scalar> Spatial<S> {
    /// Zero.
    pub fn zero() -> Self {
        Spatial { angular: Vector3::zeros(), linear: Vector3::zeros() }
    }

    fn add(&self, o: &Self) -> Self {
        Spatial { angular: self.angular + o.angular, linear: self.linear + o.linear }
    }

    fn scaled(&self, k: S) -> Self {
        Spatial { angular: self.angular * k, linear: self.linear * k }
    }

    fn dot(&self, o: &Self) -> S {
        self.angular.dot(&o.angular) + self.linear.dot(&o.linear)
    }

    /// `self x m` for motions (Featherstone's `crm`).
    fn cross_motion(&self, m: &Self) -> Self {
        Spatial {
            angular: self.angular.cross(&m.angular),
            linear: self.angular.cross(&m.linear) + self.linear.cross(&m.angular),
        }
    }

    /// `self x* f` for a force (Featherstone's `crf`).
    fn cross_force(&self, f: &Self) -> Self {
        Spatial {
            angular: self.angular.cross(&f.angular) + self.linear.cross(&f.linear),
            linear: self.angular.cross(&f.linear),
        }
    }

    /// A motion of the parent frame seen in the body frame of `step`.
    fn motion_to_body(&self, step: &Step<S>) -> Self {
        Spatial {
            angular: step.to_body(self.angular),
            linear: step.to_body(self.linear + self.angular.cross(&step.origin)),
        }
    }

    /// A force on the body of `step` seen in its parent frame.
    fn force_to_parent(&self, step: &Step<S>) -> Self {
        let linear = step.to_parent(self.linear);
        Spatial { angular: step.to_parent(self.angular) + step.origin.cross(&linear), linear }
    }
}

/// `[v]x`, the matrix of `v x` (nalgebra's needs a field).
fn cross_matrix<S: Scalar>(v: &Vector3<S>) -> Matrix3<S> {
    let z = S::zero();
    Matrix3::new(z, -v.z, v.y, v.z, z, -v.x, -v.y, v.x, z)
}

/// The joint's axis `s` as a motion of its body: `[z; 0]` revolute, `[0; z]` prismatic.
fn axis<S: Scalar>(body: &BodyModel) -> Spatial<S> {
    let z = constant_vector([0.0, 0.0, 1.0]);
    match body.motion {
        JointMotion::Revolute { .. } => Spatial { angular: z, linear: Vector3::zeros() },
        JointMotion::Prismatic { .. } => Spatial { angular: Vector3::zeros(), linear: z },
    }
}

/// A spatial inertia `[[A, B], [B^T, C]]` about a frame origin (for a rigid
/// body `A` its rotational inertia about the origin, `B = [h]x` of its first
/// moment `h`, `C = m 1`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialInertia<S> {
    /// moment from angular motion
    pub a: Sym3<S>,
    /// moment from linear motion (and, transposed, force from angular motion)
    pub b: Matrix3<S>,
    /// force from linear motion
    pub c: Sym3<S>,
}

impl<S: Scalar> SpatialInertia<S> {
    /// No inertia.
    pub fn zero() -> Self {
        SpatialInertia { a: Sym3::zero(), b: Matrix3::zeros(), c: Sym3::zero() }
    }

    /// The rigid body of `body`, model constants.
    fn of_body(body: &BodyModel) -> Self {
        let h: Vector3<S> = constant_vector(body.first_moment);
        let m = body.mass;
        SpatialInertia {
            a: Sym3::constant(body.inertia),
            b: cross_matrix(&h),
            c: Sym3::constant([m, m, m, 0.0, 0.0, 0.0]),
        }
    }

    /// `I m` for a motion `m`.
    fn apply(&self, m: &Spatial<S>) -> Spatial<S> {
        Spatial {
            angular: self.a * m.angular + self.b * m.linear,
            linear: self.b.tr_mul(&m.angular) + self.c * m.linear,
        }
    }

    fn add(&self, o: &Self) -> Self {
        SpatialInertia { a: self.a + o.a, b: self.b + o.b, c: self.c + o.c }
    }

    /// `I - U U^T / D` for `U = [u_a; u_l]` and `1 / D`.
    fn minus_outer(&self, u: &Spatial<S>, inverse_d: S) -> Self {
        let (ua, ul) = (u.angular, u.linear);
        let outer = |x: Vector3<S>, y: Vector3<S>| x * (y * inverse_d).transpose();
        SpatialInertia {
            a: Sym3::from_upper(&(self.a.matrix() - outer(ua, ua))),
            b: self.b - outer(ua, ul),
            c: Sym3::from_upper(&(self.c.matrix() - outer(ul, ul))),
        }
    }

    /// `X^T I X`: the inertia of the body of `step` seen in its parent frame.
    /// Rotated to parent axes (`R A R^T`, `R B R^T`, `R C R^T`), then moved
    /// from the body origin to the parent origin by `P = [o]x`:
    /// `C' = C`, `B' = B + P C`, `A' = A - B P + P B'^T`.
    fn seen_from_parent(&self, step: &Step<S>) -> Self {
        let rotate = |m: &Matrix3<S>| {
            let r_m = Matrix3::from_columns(&[
                step.to_parent(m.column(0).into_owned()),
                step.to_parent(m.column(1).into_owned()),
                step.to_parent(m.column(2).into_owned()),
            ]);
            let rows = r_m.transpose();
            Matrix3::from_columns(&[
                step.to_parent(rows.column(0).into_owned()),
                step.to_parent(rows.column(1).into_owned()),
                step.to_parent(rows.column(2).into_owned()),
            ])
            .transpose()
        };
        let (a, b, c) = (step.sym_to_parent(&self.a), rotate(&self.b), step.sym_to_parent(&self.c));
        let p = cross_matrix(&step.origin);
        let c_matrix = c.matrix();
        let b_shifted = b + p * c_matrix;
        let a_shifted = a.matrix() - b * p + p * b_shifted.transpose();
        SpatialInertia { a: Sym3::from_upper(&a_shifted), b: b_shifted, c }
    }
}

/// Scratch space of [`forward_dynamics`], one per joint.
#[derive(Clone, Copy, Debug)]
pub struct ArticulatedWork<S> {
    step: Step<S>,
    velocity: Spatial<S>,
    bias_acceleration: Spatial<S>,
    inertia: SpatialInertia<S>,
    bias_force: Spatial<S>,
    u_vector: Spatial<S>,
    inverse_d: S,
    u: S,
}

impl<S: Scalar> ArticulatedWork<S> {
    /// Zeroed scratch.
    pub fn new() -> Self {
        ArticulatedWork {
            step: Step::zeroed(),
            velocity: Spatial::zero(),
            bias_acceleration: Spatial::zero(),
            inertia: SpatialInertia::zero(),
            bias_force: Spatial::zero(),
            u_vector: Spatial::zero(),
            inverse_d: S::zero(),
            u: S::zero(),
        }
    }
}

impl<S: Scalar> Default for ArticulatedWork<S> {
    fn default() -> Self {
        Self::new()
    }
}

/// `qdd = M^-1 (tau - V - G - friction)` into `qdd` by the articulated-body
/// algorithm, base-frame `gravity` (m/s²). `work` and `qdd` have one entry
/// per body (shorter slices compute fewer joints).
pub fn forward_dynamics<S: Scalar>(
    bodies: &[BodyModel],
    gravity: [f64; 3],
    q: &[S],
    qd: &[S],
    tau: &[S],
    work: &mut [ArticulatedWork<S>],
    qdd: &mut [S],
) {
    // Outward: velocities, velocity-product accelerations, rigid inertias and bias forces.
    let mut parent_velocity = Spatial::zero();
    for (((w, body), &q), &qd) in work.iter_mut().zip(bodies).zip(q).zip(qd) {
        w.step = Step::new(body, q);
        let joint = axis::<S>(body).scaled(qd);
        let velocity = parent_velocity.motion_to_body(&w.step).add(&joint);
        w.bias_acceleration = velocity.cross_motion(&joint);
        w.inertia = SpatialInertia::of_body(body);
        w.bias_force = velocity.cross_force(&w.inertia.apply(&velocity));
        w.velocity = velocity;
        parent_velocity = velocity;
    }
    // Inward: articulated inertias and bias forces, each handed to the parent.
    let mut carried: Option<(SpatialInertia<S>, Spatial<S>)> = None;
    let joints = work.iter_mut().zip(bodies).zip(tau).zip(qd).rev();
    for (((w, body), &tau), &qd) in joints {
        if let Some((inertia, force)) = carried.take() {
            w.inertia = w.inertia.add(&inertia);
            w.bias_force = w.bias_force.add(&force);
        }
        let s = axis::<S>(body);
        let u_vector = w.inertia.apply(&s);
        let d = s.dot(&u_vector) + S::constant(body.motor_inertia);
        w.inverse_d = S::one() / d;
        w.u = tau - friction_torque(body.viscous, body.coulomb, qd) - s.dot(&w.bias_force);
        w.u_vector = u_vector;
        let articulated = w.inertia.minus_outer(&u_vector, w.inverse_d);
        let force = w
            .bias_force
            .add(&articulated.apply(&w.bias_acceleration))
            .add(&u_vector.scaled(w.u * w.inverse_d));
        carried = Some((articulated.seen_from_parent(&w.step), force.force_to_parent(&w.step)));
    }
    // Outward: accelerations and joint accelerations, the base accelerating
    // up at g so that gravity needs no term of its own.
    let g: Vector3<S> = constant_vector(gravity);
    let mut parent_acceleration = Spatial { angular: Vector3::zeros(), linear: -g };
    for ((w, body), out) in work.iter().zip(bodies).zip(qdd.iter_mut()) {
        let a = parent_acceleration.motion_to_body(&w.step).add(&w.bias_acceleration);
        *out = (w.u - w.u_vector.dot(&a)) * w.inverse_d;
        parent_acceleration = a.add(&axis::<S>(body).scaled(*out));
    }
}
