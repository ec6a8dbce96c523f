//! Regrouping of the inertial parameters into *base parameters*: the same
//! joint torques from fewer nonzero numbers.
//!
//! Joint torques depend on the inertial parameters only through the robot's
//! Lagrangian, and some parts of a body's inertia contribute to it exactly as
//! if they belonged to the body's parent (Khalil and Kleinfinger 1987; Khalil
//! and Dombre, *Modeling, Identification and Control of Robots*, §9.3; Gautier
//! and Khalil 1990). Moving them there changes no torque, no mass matrix, no
//! gravity vector, but leaves zeros behind that the code generator's constant
//! folding turns into operations it never emits.
//!
//! Body `j` is processed tip first, so that whatever it received from its
//! children is regrouped with its own parameters:
//!
//! - **revolute joint**: the part of body `j` that is symmetric about the
//!   joint axis, mass `m`, first moment `(0, 0, h_z)` and inertia
//!   `diag(I_yy, I_yy, 0)` about the body origin, is unchanged by the joint's
//!   rotation, and since `diag(I_yy, I_yy, 0) z = 0` the joint's own rate adds
//!   nothing to its momentum or energy. It is moved into the parent. What
//!   stays is `m = 0`, `h = (h_x, h_y, 0)`, `I_xx - I_yy`, `I_yy = 0`, and the
//!   rest of `I` (Khalil's `XXR_j = XX_j - YY_j` and the elimination of
//!   `YY_j`, `MZ_j`, `M_j`).
//! - **prismatic joint**: the body turns with its parent, so its whole
//!   rotational inertia about its origin, `½ w^T I_o w` in the kinetic
//!   energy, is the parent's to carry. What stays is the mass and the first
//!   moment (Khalil's regrouping of `XX_j .. ZZ_j`).
//! - **the first body** turns (or slides) about a fixed axis, so what would be
//!   moved into the base is dropped, and a revolute first body keeps only
//!   `I_zz`, `h_x`, `h_y`: `w = qd z` sees nothing else. A prismatic first
//!   body keeps only its mass.
//!
//! The regrouped bodies are not physical (a zero mass with a nonzero first
//! moment, inertias that break the triangle inequality): they are for tracing
//! code, not for simulation. Newton–Euler is linear in the inertial
//! parameters, so it computes the same torques from them; the tests check
//! that against the original bodies on random robots.

use crate::body::{BodyModel, JointMotion};
use crate::frames::Step;
use crate::inertia::BodyInertia;

/// Regroups `bodies` (base to tip, as [`crate::body::build_bodies`] fills
/// them) into base parameters in place. Motor inertia and friction are left
/// as they are.
pub fn regroup(bodies: &mut [BodyModel]) {
    for j in (0..bodies.len()).rev() {
        let Some(body) = bodies.get_mut(j) else { continue };
        let [xx, yy, zz, xy, xz, yz] = body.inertia;
        let [hx, hy, hz] = body.first_moment;
        // What body `j` gives up: (mass, first moment, inertia about its origin).
        let moved = match body.motion {
            JointMotion::Revolute { .. } => {
                let moved = (body.mass, [0.0, 0.0, hz], [yy, yy, 0.0, 0.0, 0.0, 0.0]);
                body.mass = 0.0;
                body.first_moment = [hx, hy, 0.0];
                body.inertia = if j == 0 {
                    [0.0, 0.0, zz, 0.0, 0.0, 0.0]
                } else {
                    [xx - yy, 0.0, zz, xy, xz, yz]
                };
                moved
            }
            JointMotion::Prismatic { .. } => {
                let moved = (0.0, [0.0; 3], body.inertia);
                body.inertia = [0.0; 6];
                if j == 0 {
                    body.first_moment = [0.0; 3];
                }
                moved
            }
        };
        if j == 0 {
            break;
        }
        // The moved part is unchanged by the joint's motion (a rotation about
        // the axis it is symmetric about, or none at all), so any joint
        // angle carries it into the parent: take theta = 0, whose sine and
        // cosine are exact.
        let mut at_zero = *body;
        if let JointMotion::Revolute { .. } = body.motion {
            at_zero.motion = JointMotion::Revolute { offset: 0.0 };
        }
        let step = Step::<f64>::new(&at_zero, 0.0);
        let (mass, first_moment, inertia) = moved;
        let moved = BodyInertia::<f64>::constant(mass, first_moment, inertia).to_parent(&step);
        let Some(parent) = bodies.get_mut(j - 1) else { continue };
        parent.mass += moved.mass;
        for (entry, add) in parent.first_moment.iter_mut().zip(moved.first_moment.iter()) {
            *entry += add;
        }
        for (entry, add) in parent.inertia.iter_mut().zip(moved.rotational.entries()) {
            *entry += add;
        }
    }
}
