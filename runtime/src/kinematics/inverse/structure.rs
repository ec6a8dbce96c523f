//! The structure check: which arms the closed form solves, and the
//! geometry it precomputes for them.

use super::{SphericalWristIk, ANGLE_TOL, LENGTH_TOL};
use crate::all_finite;
use crate::kinematics::error::{IkError, Unsupported};
use crate::kinematics::forward::Kinematics;
use nalgebra::{Matrix3, Vector3};
use robodyn_core::body::{BodyModel, DhStep, JointMotion};
use robodyn_core::frames::Step;
use robodyn_core::Transform;

/// The arm's geometry as the closed form uses it (see the `inverse` module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Geometry {
    /// `(Rx(alpha'1) Tx(a'1))^-1`: frame 0 into the frame of axis 1
    pub(super) first_inverse: Transform<f64>,
    pub(super) d1: f64,
    /// `sin alpha'2` (±1)
    pub(super) s2: f64,
    /// `a'2`: axis 1 to axis 2
    pub(super) a2: f64,
    /// `a'3`: axis 2 to axis 3 (the upper arm, signed)
    pub(super) a3: f64,
    /// `cos alpha'3` (±1)
    pub(super) c3: f64,
    /// total offset along axis 2 of the wrist centre
    pub(super) height: f64,
    /// axis 3 to the wrist centre, perpendicular to axis 3
    pub(super) forearm: f64,
    /// angle of the wrist centre about axis 3 in body frame 3
    pub(super) phi: f64,
    /// the wrist centre in body frame 6
    pub(super) wrist_in_6: Vector3<f64>,
    /// `Rx(alpha'4)^T`: body 3's axes into those of axis 4
    pub(super) fixed4_transpose: Matrix3<f64>,
    pub(super) offsets: [f64; 6],
    /// the arm's D-H table, as the body chain has it
    pub(super) table: [DhStep; 6],
    /// a length scale of the arm, m
    pub(super) scale: f64,
}

/// `Rx(alpha') Tx(a')`: the fixed part of a D-H step before the joint's
/// motion and its `d`.
fn x_step(dh: &DhStep) -> Transform<f64> {
    let (c, s) = (dh.cos_alpha, dh.sin_alpha);
    Transform {
        rotation: Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
        translation: Vector3::new(dh.a, 0.0, 0.0),
    }
}

impl SphericalWristIk {
    /// Checks the structure (see the `inverse` module docs) and precomputes the
    /// geometry; [`IkError::Unsupported`] with the reason otherwise.
    pub fn new(kinematics: &Kinematics<6>) -> Result<Self, IkError> {
        let bodies = &kinematics.bodies;
        let mut offsets = [0.0; 6];
        let mut ds = [0.0; 6];
        let mut table = [DhStep { cos_alpha: 1.0, sin_alpha: 0.0, a: 0.0, d: 0.0 }; 6];
        for (i, (((body, body_offset), body_d), dh)) in
            bodies.iter().zip(&mut offsets).zip(&mut ds).zip(&mut table).enumerate()
        {
            match body.motion {
                JointMotion::Revolute { offset } => *body_offset = offset,
                JointMotion::Prismatic { .. } => {
                    return Err(Unsupported::PrismaticJoint { joint: i + 1 }.into())
                }
            }
            *dh = body.dh().ok_or(Unsupported::NotDenavitHartenberg { joint: i + 1 })?;
            *body_d = dh.d;
        }
        let finite = table.iter().all(|b| all_finite([b.cos_alpha, b.sin_alpha, b.a].iter()))
            && all_finite(offsets.iter().chain(ds.iter()))
            && kinematics.base.is_finite()
            && kinematics.tool.is_finite();
        if !finite {
            return Err(IkError::NonFinite);
        }
        let scale = 1.0
            + table.iter().map(|b| libm::fabs(b.a)).sum::<f64>()
            + ds.iter().map(|d| libm::fabs(*d)).sum::<f64>();

        let [dh1, dh2, dh3, dh4, ..] = table;
        if libm::fabs(dh2.cos_alpha) > ANGLE_TOL {
            return Err(Unsupported::ShoulderNotPerpendicular { cos_angle: dh2.cos_alpha }.into());
        }
        if libm::fabs(dh3.sin_alpha) > ANGLE_TOL {
            return Err(Unsupported::ElbowNotParallel { sin_angle: dh3.sin_alpha }.into());
        }
        let wrist = wrist_centre(bodies, scale)?;

        let c3 = sign(dh3.cos_alpha);
        let w3 = wrist.in_frame_3;
        let forearm = libm::hypot(w3.x, w3.y);
        let a3 = dh3.a;
        if libm::fabs(a3) <= LENGTH_TOL * scale || forearm <= LENGTH_TOL * scale {
            return Err(Unsupported::NoElbow { upper_arm: libm::fabs(a3), forearm }.into());
        }
        let geometry = Geometry {
            first_inverse: x_step(&dh1).inverse(),
            d1: ds[0],
            s2: sign(dh2.sin_alpha),
            a2: dh2.a,
            a3,
            c3,
            height: ds[1] + c3 * (w3.z + ds[2]),
            forearm,
            phi: libm::atan2(w3.y, w3.x),
            wrist_in_6: wrist.in_frame_6,
            fixed4_transpose: x_step(&dh4).rotation.transpose(),
            table,
            offsets,
            scale,
        };
        Ok(SphericalWristIk {
            kin: kinematics.clone(),
            geometry,
            tolerance: kinematics.singularity_tolerance,
            base_inverse: kinematics.base.inverse(),
            tool_inverse: kinematics.tool.inverse(),
        })
    }
}

/// Where the wrist axes meet.
struct WristCentre {
    in_frame_3: Vector3<f64>,
    in_frame_6: Vector3<f64>,
}

/// Finds the common point of axes 4, 5, 6 numerically, at two generic
/// configurations of the wrist, and checks the wrist is orthogonal.
fn wrist_centre(bodies: &[BodyModel; 6], scale: f64) -> Result<WristCentre, IkError> {
    let mut centres = [(Vector3::zeros(), Vector3::zeros()); 2];
    let mut gap: f64 = 0.0;
    for (centre, q) in centres.iter_mut().zip([[0.4, 0.7, -0.3], [-1.9, 2.3, 1.1]]) {
        let f4 = Step::new(&bodies[3], q[0]).transform();
        let f5 = f4.then_step(&Step::new(&bodies[4], q[1]));
        let f6 = f5.then_step(&Step::new(&bodies[5], q[2]));
        let axis = |f: &Transform<f64>| (f.translation, f.rotation.column(2).into_owned());
        let (l4, l5, l6) = (axis(&f4), axis(&f5), axis(&f6));
        for (joint, (a, b)) in [(4, (l4, l5)), (5, (l5, l6))] {
            let cross = a.1.cross(&b.1).norm();
            if cross <= ANGLE_TOL {
                return Err(Unsupported::WristAxesParallel { joint }.into());
            }
            let cos_angle = a.1.dot(&b.1);
            if libm::fabs(cos_angle) > ANGLE_TOL {
                return Err(Unsupported::WristNotOrthogonal { joint, cos_angle }.into());
            }
        }
        let w = closest_point(&l4, &l5);
        for line in [&l4, &l5, &l6] {
            gap = gap.max(distance_to_line(&w, line));
        }
        *centre = (w, f6.inverse().apply(&w));
    }
    gap = gap.max((centres[0].0 - centres[1].0).norm()).max((centres[0].1 - centres[1].1).norm());
    if gap.is_nan() || gap > LENGTH_TOL * scale {
        return Err(Unsupported::WristNotSpherical { gap }.into());
    }
    // On axis 6 exactly: drop the rounding off-axis.
    let w6 = centres[0].1;
    Ok(WristCentre { in_frame_3: centres[0].0, in_frame_6: Vector3::new(0.0, 0.0, w6.z) })
}

/// The midpoint of the common perpendicular of two non-parallel lines.
fn closest_point(
    (p1, d1): &(Vector3<f64>, Vector3<f64>),
    (p2, d2): &(Vector3<f64>, Vector3<f64>),
) -> Vector3<f64> {
    let r = p1 - p2;
    let (a, b, c) = (d1.dot(d1), d1.dot(d2), d2.dot(d2));
    let (d, e) = (d1.dot(&r), d2.dot(&r));
    let denominator = a * c - b * b;
    let s = (b * e - c * d) / denominator;
    let t = (a * e - b * d) / denominator;
    ((p1 + d1 * s) + (p2 + d2 * t)) * 0.5
}

fn distance_to_line(w: &Vector3<f64>, (p, d): &(Vector3<f64>, Vector3<f64>)) -> f64 {
    let r = w - p;
    (r - d * (r.dot(d) / d.dot(d))).norm()
}

pub(super) fn sign(x: f64) -> f64 {
    if x < 0.0 {
        -1.0
    } else {
        1.0
    }
}
