//! The recursive Newton–Euler algorithm, written once over any [`Scalar`].
//!
//! This is the seed paper's recursion (`shared/seed/method.md`, eqs. 21-30,
//! Craig's form) in the body frames of [`crate::body`], with each body's
//! inertia taken about its frame origin (first moment `h = m c`, rotational
//! inertia `I_o`) so that the centre-of-mass acceleration never has to be
//! formed (Featherstone, *Rigid Body Dynamics Algorithms*, §5.3), and with
//! the customised Newton–Euler's matrix `U` (Khalil & Kleinfinger, "Minimum
//! operations and minimum parameters of the dynamic models of tree structure
//! robots", IEEE J. Robotics and Automation 3(6), 1987; Khalil & Dombre,
//! *Modeling, Identification and Control of Robots*, ch. 9):
//!
//! ```text
//! outward  w_i   = R^T w_p + qd_i z                                  (revolute)
//!          wd_i  = R^T wd_p + (R^T w_p) x (qd_i z) + qdd_i z
//!          U_i   = [wd_i]x + [w_i]x [w_i]x
//!          a_i   = R^T (a_p + U_p o_i)                               (+ 2 w_i x qd_i z + qdd_i z, prismatic)
//!          f_i   = m a_i + U_i h
//!          n_i   = I_o wd_i + w_i x (I_o w_i) + h x a_i
//! inward   f_i  += R_c f_c,   n_i += R_c n_c + o_c x (R_c f_c)
//!          tau_i = n_i . z  (revolute)   f_i . z  (prismatic)   + J_motor qdd_i
//! ```
//!
//! with `R`, `o_i` the rotation and origin of body `i` in its parent, `a_0 =
//! -g` (gravity entered as a base acceleration) and `c` the child body.
//! Friction is not here: `sign(qd)` is not a ring operation, and it is the
//! same one line in every implementation.
//!
//! `U p = wd x p + w x (w x p)` is the acceleration, relative to the origin,
//! of a point `p` fixed in the body. Its nine entries are built once per body
//! from `wd` and the six products `w_a w_b` (six multiplications, nine
//! additions) and then serve both `U_i h` and the next origin's `U_i o_c`,
//! a sharing that hash-consing cannot find in two separate pairs of nested
//! cross products. The gyroscopic moment is written in the same products,
//!
//! ```text
//! (w x I w)_x = (I_zz - I_yy) w_y w_z + I_xz w_x w_y - I_xy w_x w_z + I_yz (w_y² - w_z²)
//! ```
//!
//! and cyclically, three multiplications for a diagonal `I_o` where `I_o w`
//! and a cross product take nine. That is the symbolic scalar's form (it
//! folds the zero entries, [`Scalar::FOLDS_CONSTANTS`]); on `f64`, where
//! nothing folds, `w x (I_o w)` itself is fewer instructions. The origin `o_i` is constant (and sparse)
//! for a revolute joint, so `U_p o_i` needs only the columns of `U` it hits.
//! The first body's parent is the base, at rest (`w_p = wd_p = 0`, `U_p = 0`):
//! its step leaves those terms out, which only the generic solver notices.

use crate::body::{common_prefix, BodyModel};
use crate::frames::{constant_vector, Step};
use crate::inertia::Sym3;
use crate::Scalar;
use nalgebra::Vector3;

/// `U = [wd]x + [w]x [w]x` of one body (Khalil & Kleinfinger 1987; Khalil &
/// Dombre ch. 9, see the module documentation): the acceleration of a point
/// `p` fixed in the body, relative to the body origin, is
/// `wd x p + w x (w x p) = U p`. Formed once per body from the six
/// products `w_a w_b`, it serves both the first-moment force `U h` and the
/// acceleration `U o` of the next origin, and the same products give the
/// gyroscopic moment ([`Spin::gyroscopic`]).
#[derive(Clone, Copy, Debug)]
struct Spin<S> {
    /// `w_x^2, w_y^2, w_z^2`
    squares: Vector3<S>,
    /// `w_x w_y, w_x w_z, w_y w_z`
    xy: S,
    xz: S,
    yz: S,
    /// minus the diagonal of `U`: `(w_y^2 + w_z^2, w_x^2 + w_z^2, w_x^2 + w_y^2)`
    diagonal: Vector3<S>,
    /// `U[0][1], U[0][2], U[1][0], U[1][2], U[2][0], U[2][1]`
    u01: S,
    u02: S,
    u10: S,
    u12: S,
    u20: S,
    u21: S,
}

impl<S: Scalar> Spin<S> {
    /// All zeros: the base's, never read.
    #[inline(always)]
    fn zero() -> Self {
        let z = S::zero();
        Spin {
            squares: Vector3::zeros(),
            xy: z,
            xz: z,
            yz: z,
            diagonal: Vector3::zeros(),
            u01: z,
            u02: z,
            u10: z,
            u12: z,
            u20: z,
            u21: z,
        }
    }

    /// `U` of a body with angular velocity `w` and acceleration `wd`.
    #[inline(always)]
    fn new(w: Vector3<S>, wd: Vector3<S>) -> Self {
        let squares = Vector3::new(w.x * w.x, w.y * w.y, w.z * w.z);
        let (xy, xz, yz) = (w.x * w.y, w.x * w.z, w.y * w.z);
        Spin {
            squares,
            xy,
            xz,
            yz,
            diagonal: Vector3::new(
                squares.y + squares.z,
                squares.x + squares.z,
                squares.x + squares.y,
            ),
            u01: xy - wd.z,
            u02: xz + wd.y,
            u10: xy + wd.z,
            u12: yz - wd.x,
            u20: xz - wd.y,
            u21: yz + wd.x,
        }
    }

    /// `U p = wd x p + w x (w x p)`.
    #[inline(always)]
    fn apply(&self, p: Vector3<S>) -> Vector3<S> {
        Vector3::new(
            self.u01 * p.y + self.u02 * p.z - self.diagonal.x * p.x,
            self.u10 * p.x + self.u12 * p.z - self.diagonal.y * p.y,
            self.u20 * p.x + self.u21 * p.y - self.diagonal.z * p.z,
        )
    }

    /// `w x (I w)` for `I = [xx, yy, zz, xy, xz, yz]`, written in the
    /// products `w_a w_b`: with `I` diagonal, three multiplications.
    #[inline(always)]
    fn gyroscopic(&self, inertia: &[f64; 6]) -> Vector3<S> {
        let [ixy, ixz, iyz] = [inertia[3], inertia[4], inertia[5]].map(S::constant);
        let [dx, dy, dz] =
            [inertia[2] - inertia[1], inertia[0] - inertia[2], inertia[1] - inertia[0]]
                .map(S::constant);
        let sq = self.squares;
        Vector3::new(
            dx * self.yz + (ixz * self.xy - ixy * self.xz) + iyz * (sq.y - sq.z),
            dy * self.xz + (ixy * self.yz - iyz * self.xy) + ixz * (sq.z - sq.x),
            dz * self.xy + (iyz * self.xz - ixz * self.yz) + ixy * (sq.x - sq.y),
        )
    }
}

/// Per-body scratch space for [`rnea`]; the caller provides one per joint so
/// that the algorithm never allocates (an array on the stack for
/// [`NewtonEuler`](crate::NewtonEuler), a `Vec` for the code generator).
#[derive(Clone, Copy, Debug)]
pub struct RneaWork<S> {
    step: Step<S>,
    force: Vector3<S>,
    moment: Vector3<S>,
}

impl<S: Scalar> RneaWork<S> {
    /// Zeroed scratch.
    pub fn new() -> Self {
        RneaWork { step: Step::zeroed(), force: Vector3::zeros(), moment: Vector3::zeros() }
    }
}

impl<S: Scalar> Default for RneaWork<S> {
    fn default() -> Self {
        Self::new()
    }
}

/// Which terms of `tau = M qdd + V(q, qd) + G(q)` to compute.
#[derive(Clone, Copy, Debug)]
pub struct Terms<'a, S> {
    /// joint velocities; `None` for `qd = 0` (no Coriolis or centrifugal terms)
    pub qd: Option<&'a [S]>,
    /// joint accelerations; `None` for `qdd = 0`
    pub qdd: Option<&'a [S]>,
    /// base-frame gravity vector, m/s²; `None` to leave gravity out
    pub gravity: Option<[f64; 3]>,
}

/// Joint torques (forces for prismatic joints) by recursive Newton–Euler:
/// `tau = M(q) qdd + V(q, qd) + G(q)`, reflected motor inertia included,
/// friction and tool wrench excluded. Writes `tau[i]` for each body;
/// `bodies`, `q`, `work`, `tau` (and `qd`, `qdd` when given) must have one
/// entry per joint (the shortest wins; nothing panics).
///
/// Which of `qd`, `qdd` are given is decided once per call: each of the four
/// combinations runs its own copy of the recursion, in which the terms that
/// vanish (`w = 0` without velocities, `wd = 0` at rest) are never formed.
/// The arithmetic that remains is the same, in the same order, in every
/// copy, so a symbolic trace of any of them is the same graph.
pub fn rnea<S: Scalar>(
    bodies: &[BodyModel],
    q: &[S],
    terms: Terms<'_, S>,
    work: &mut [RneaWork<S>],
    tau: &mut [S],
) {
    let g = terms.gravity;
    match (terms.qd, terms.qdd) {
        (Some(qd), Some(qdd)) => newton_euler::<S, true, true>(bodies, q, qd, qdd, g, work, tau),
        (Some(qd), None) => newton_euler::<S, true, false>(bodies, q, qd, &[], g, work, tau),
        (None, Some(qdd)) => newton_euler::<S, false, true>(bodies, q, &[], qdd, g, work, tau),
        (None, None) => newton_euler::<S, false, false>(bodies, q, &[], &[], g, work, tau),
    }
}

/// [`rnea`] with velocities (`VELOCITY`) and accelerations (`ACCELERATION`)
/// present or identically zero, known at compile time.
#[inline(always)]
fn newton_euler<S: Scalar, const VELOCITY: bool, const ACCELERATION: bool>(
    bodies: &[BodyModel],
    q: &[S],
    qd: &[S],
    qdd: &[S],
    gravity: Option<[f64; 3]>,
    work: &mut [RneaWork<S>],
    tau: &mut [S],
) {
    // Every slice cut to one length `n` once, so that the loops below index
    // nothing.
    let limit = |mut n: usize| {
        n = n.min(tau.len());
        if VELOCITY {
            n = n.min(qd.len());
        }
        if ACCELERATION {
            n = n.min(qdd.len());
        }
        n
    };
    let Some((bodies, q, work)) = common_prefix(bodies, q, work, limit) else {
        return;
    };
    let n = bodies.len();
    let Some(tau) = tau.get_mut(..n) else {
        return;
    };
    let qd = qd.get(..n).unwrap_or_default();
    let qdd = qdd.get(..n).unwrap_or_default();
    let zero = S::zero();
    // Zeros past the end of an absent (empty) input; never read when absent.
    let qd_values = qd.iter().copied().chain(core::iter::repeat(zero));
    let qdd_values = qdd.iter().copied().chain(core::iter::repeat(zero));

    // Outward: velocities and accelerations, then each body's own wrench.
    // The first body's parent is the base, which does not move: its step
    // is a copy of the others with the parent's velocity terms left out.
    let mut motion = Motion {
        omega: Vector3::zeros(),
        omega_dot: Vector3::zeros(),
        spin: Spin::zero(),
        accel: match gravity {
            Some(g) => constant_vector([-g[0], -g[1], -g[2]]),
            None => Vector3::zeros(),
        },
    };
    Step::each(bodies, q, |i, step| {
        if let Some(state) = work.get_mut(i) {
            state.step = step;
        }
    });
    let mut outward = bodies.iter().zip(work.iter_mut()).zip(qd_values).zip(qdd_values);
    if let Some((((body, state), qd), qdd)) = outward.next() {
        *state =
            outward_step::<S, VELOCITY, ACCELERATION, true>(body, state.step, qd, qdd, &mut motion);
    }
    for (((body, state), qd), qdd) in outward {
        *state = outward_step::<S, VELOCITY, ACCELERATION, false>(
            body,
            state.step,
            qd,
            qdd,
            &mut motion,
        );
    }

    // Inward: accumulate the wrenches of the outer bodies and project on the
    // axes. Only the running sums change: `work` is read, not written.
    let (Some((tip, inner)), Some((tip_tau, inner_tau)), Some((tip_body, inner_bodies))) =
        (work.split_last(), tau.split_last_mut(), bodies.split_last())
    else {
        return;
    };
    *tip_tau = joint_torque::<S, ACCELERATION>(tip_body, tip.force, tip.moment, qdd.last());
    let (mut step, mut force, mut moment) = (tip.step, tip.force, tip.moment);
    for (i, ((body, state), tau_i)) in
        inner_bodies.iter().zip(inner).zip(inner_tau.iter_mut()).enumerate().rev()
    {
        let f = step.to_parent(force);
        force = state.force + f;
        moment = state.moment + step.to_parent(moment) + step.origin.cross(&f);
        *tau_i = joint_torque::<S, ACCELERATION>(body, force, moment, qdd.get(i));
        step = state.step;
    }
}

/// The motion carried from a body to its child: angular velocity and
/// acceleration, `U`, and the linear acceleration of the origin, all in the
/// body's axes.
#[derive(Clone, Copy, Debug)]
struct Motion<S> {
    omega: Vector3<S>,
    omega_dot: Vector3<S>,
    spin: Spin<S>,
    accel: Vector3<S>,
}

/// One body of the outward recursion: its motion from its parent's (updated
/// in place) and its own wrench. `FROM_BASE`: the parent is the base, at rest
/// (`w = wd = 0`, `U = 0`), so those terms are not formed.
#[inline(always)]
fn outward_step<
    S: Scalar,
    const VELOCITY: bool,
    const ACCELERATION: bool,
    const FROM_BASE: bool,
>(
    body: &BodyModel,
    step: Step<S>,
    qd: S,
    qdd: S,
    motion: &mut Motion<S>,
) -> RneaWork<S> {
    // `wd` is identically zero at rest: no velocity and no acceleration.
    let moving = VELOCITY || ACCELERATION;
    let zero = S::zero();
    let o = step.origin;
    let Motion { omega, omega_dot, spin, accel } = *motion;
    // Linear acceleration of this origin, still in parent axes.
    let mut accel_parent = accel;
    if VELOCITY && !FROM_BASE {
        accel_parent += spin.apply(o);
    } else if moving && !FROM_BASE {
        accel_parent += omega_dot.cross(&o);
    }
    let omega_in = if VELOCITY && !FROM_BASE { step.to_body(omega) } else { omega };
    let omega_dot_in = if moving && !FROM_BASE { step.to_body(omega_dot) } else { omega_dot };
    let mut accel = step.to_body(accel_parent);
    let (mut omega, mut omega_dot) = (omega_in, omega_dot_in);
    if body.is_prismatic() {
        // 2 w x (qd z) + qdd z
        if VELOCITY && !FROM_BASE {
            let two_qd = qd + qd;
            accel += Vector3::new(omega.y * two_qd, -(omega.x * two_qd), zero);
        }
        if ACCELERATION {
            accel.z += qdd;
        }
    } else {
        if VELOCITY && FROM_BASE {
            omega.z = qd;
        } else if VELOCITY {
            omega = Vector3::new(omega_in.x, omega_in.y, omega_in.z + qd);
            omega_dot = Vector3::new(
                omega_dot_in.x + omega_in.y * qd,
                omega_dot_in.y - omega_in.x * qd,
                omega_dot_in.z,
            );
        }
        if ACCELERATION && FROM_BASE {
            omega_dot.z = qdd;
        } else if ACCELERATION {
            omega_dot.z += qdd;
        }
    }
    let h = constant_vector(body.first_moment);
    let inertia = Sym3::constant(body.inertia);
    let m = S::constant(body.mass);
    let mut force = accel * m;
    let mut moment = h.cross(&accel);
    if moving {
        moment = inertia * omega_dot + moment;
    }
    let mut spin = spin;
    if VELOCITY {
        spin = Spin::new(omega, omega_dot);
        force += spin.apply(h);
        // The products form folds to three multiplications for a diagonal
        // inertia; on f64, where nothing folds, `I w` and a cross product
        // are fewer instructions (callgrind counts both).
        moment += if S::FOLDS_CONSTANTS {
            spin.gyroscopic(&body.inertia)
        } else {
            omega.cross(&(inertia * omega))
        };
    } else if moving {
        force += omega_dot.cross(&h);
    }
    *motion = Motion { omega, omega_dot, spin, accel };
    RneaWork { step, force, moment }
}

/// The projection of a body's total wrench on its joint axis, plus the
/// reflected motor inertia times the joint acceleration.
#[inline(always)]
fn joint_torque<S: Scalar, const ACCELERATION: bool>(
    body: &BodyModel,
    force: Vector3<S>,
    moment: Vector3<S>,
    qdd: Option<&S>,
) -> S {
    let axis = if body.is_prismatic() { force.z } else { moment.z };
    match qdd {
        Some(&qdd) if ACCELERATION && body.motor_inertia != 0.0 => {
            axis + S::constant(body.motor_inertia) * qdd
        }
        _ => axis,
    }
}
