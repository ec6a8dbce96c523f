//! Closed-form inverse kinematics of 6R arms with a spherical wrist.
//!
//! # Structure
//!
//! [`SphericalWristIk::new`] checks, on the body chain (so in either D-H
//! convention), that the arm is
//!
//! - six revolute joints;
//! - axis 2 perpendicular to axis 1 (`alpha1 = ±pi/2` in a standard table),
//!   axis 3 parallel to axis 2 (`alpha2 = 0` or `pi`), at any distances: the
//!   joint-1 offset `a1`, shoulder offsets along axis 2 (`d2`, `d3`) and an
//!   elbow offset (`a3`, `d4`) are all allowed;
//! - a spherical wrist: axes 4, 5, 6 meet in one point (checked numerically at
//!   two configurations), consecutive wrist axes at right angles.
//!
//! The seed arm of `shared/seed/method.md`, the PUMA 560 and most industrial
//! 6R arms of the "anthropomorphic arm + spherical wrist" kind qualify; any
//! other structure is an [`IkError::Unsupported`] with the reason.
//!
//! # Solution
//!
//! The wrist centre `W` depends on joints 1-3 only. With `p` the wrist
//! centre in the frame of joint 1's axis, `h` the total offset along axis 2
//! and `(X, Y) = (±sqrt(px² + py² - h²), -h)` the wrist centre's horizontal
//! position after joint 1, joint 1 is `atan2(py, px) - atan2(Y, X)` (two
//! shoulder branches), joints 2 and 3 are a planar two-link arm (upper arm
//! `a3`, forearm from axis 3 to `W`) in the plane perpendicular to axis 2
//! (two elbow branches), and joints 4-6 are a roll-pitch-roll decomposition
//! of the wrist rotation (two wrist branches). Every solution is checked by
//! forward kinematics before it is returned.
//!
//! At the wrist singularity (axes 4 and 6 aligned, `sin q5 ≈ 0`) only
//! `q4 ± q6` is determined: `q4` is kept at the previous sample's value
//! ([`SphericalWristIk::solve_near`]) or 0 ([`SphericalWristIk::solve_all`])
//! and the rotation goes into `q6`. The joint-rate functions report the
//! singularity instead of returning unbounded rates.

use super::error::{IkError, Unsupported};
use super::forward::{Kinematics, WorldFrames};
use super::rates::all_finite;
use core::f64::consts::PI;
use nalgebra::{Isometry3, Matrix3, SVector, Vector3, Vector6};
use robodyn_core::body::{BodyModel, JointMotion};
use robodyn_core::frames::{rx_rz, Step};
use robodyn_core::Transform;

/// Angular structure checks (cosines and sines of twists).
const ANGLE_TOL: f64 = 1e-9;
/// Length checks, relative to the arm's size.
const LENGTH_TOL: f64 = 1e-9;
/// Clamping at the edge of the workspace, relative to the arm's size.
const REACH_TOL: f64 = 1e-10;
/// `|sin q5|` below which the wrist is treated as exactly singular.
const WRIST_SINGULAR: f64 = 1e-10;
/// Forward-kinematics check of every solution: m and rotation-matrix entries.
pub const VERIFY_TOLERANCE: f64 = 1e-8;

/// One of the up to eight solutions of a pose.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Branch {
    /// The wrist centre is on the negative side of joint 1's "forward"
    /// direction (the arm reaches over backwards, joint 1 turned by about pi
    /// from the other shoulder solution): `X < 0` in the module docs.
    pub shoulder_flipped: bool,
    /// The elbow angle (from the upper arm to the line elbow-wrist centre,
    /// about axis 3) has a negative sine.
    pub elbow_flipped: bool,
    /// `sin(theta5) < 0`.
    pub wrist_flipped: bool,
}

impl Branch {
    /// All eight, in [`Branch::index`] order.
    pub const ALL: [Branch; 8] = [
        Branch::from_bits(0),
        Branch::from_bits(1),
        Branch::from_bits(2),
        Branch::from_bits(3),
        Branch::from_bits(4),
        Branch::from_bits(5),
        Branch::from_bits(6),
        Branch::from_bits(7),
    ];

    const fn from_bits(i: usize) -> Branch {
        Branch {
            shoulder_flipped: i & 4 != 0,
            elbow_flipped: i & 2 != 0,
            wrist_flipped: i & 1 != 0,
        }
    }

    /// `4 shoulder + 2 elbow + wrist`, 0..8.
    pub fn index(&self) -> usize {
        4 * usize::from(self.shoulder_flipped)
            + 2 * usize::from(self.elbow_flipped)
            + usize::from(self.wrist_flipped)
    }
}

/// The solutions of one pose, by branch; a branch is `None` when it does not
/// reach the pose. At singular poses several branches can hold the same
/// configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolutions {
    /// indexed by [`Branch::index`]; angles in `[-pi, pi]`
    pub branches: [Option<SVector<f64, 6>>; 8],
}

impl IkSolutions {
    /// The solution of one branch.
    pub fn get(&self, branch: Branch) -> Option<&SVector<f64, 6>> {
        self.branches[branch.index()].as_ref()
    }

    /// The solutions present, with their branches.
    pub fn iter(&self) -> impl Iterator<Item = (Branch, &SVector<f64, 6>)> + '_ {
        Branch::ALL
            .iter()
            .zip(self.branches.iter())
            .filter_map(|(b, q)| q.as_ref().map(|q| (*b, q)))
    }

    /// Number of solutions present.
    pub fn len(&self) -> usize {
        self.branches.iter().filter(|q| q.is_some()).count()
    }

    /// No solution at all (never returned by [`SphericalWristIk::solve_all`],
    /// which reports an error instead).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// How close a configuration is to each singularity of the structure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingularityMeasures {
    /// sine of the angle between axes 4 and 6 (`sin theta5`); 0 at the wrist singularity
    pub sin_q5: f64,
    /// sine of the elbow angle; 0 with the arm stretched or folded
    pub sin_elbow: f64,
    /// cosine of the elbow angle, signed so that +1 is fully stretched
    pub cos_elbow: f64,
    /// signed distance (m) of the wrist centre from the plane through axis 1
    /// parallel to axis 2; 0 at the shoulder singularity
    pub shoulder_distance: f64,
}

/// The arm's geometry as the closed form uses it (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Geometry {
    /// `(Rx(alpha'1) Tx(a'1))^-1`: frame 0 into the frame of axis 1
    first_inverse: Transform<f64>,
    d1: f64,
    /// `sin alpha'2` (±1)
    s2: f64,
    /// `a'2`: axis 1 to axis 2
    a2: f64,
    /// `a'3`: axis 2 to axis 3 (the upper arm, signed)
    a3: f64,
    /// `cos alpha'3` (±1)
    c3: f64,
    /// total offset along axis 2 of the wrist centre
    height: f64,
    /// axis 3 to the wrist centre, perpendicular to axis 3
    forearm: f64,
    /// angle of the wrist centre about axis 3 in body frame 3
    phi: f64,
    /// the wrist centre in body frame 6
    wrist_in_6: Vector3<f64>,
    /// `Rx(alpha'4)^T`: body 3's axes into those of axis 4
    fixed4_transpose: Matrix3<f64>,
    offsets: [f64; 6],
    /// a length scale of the arm, m
    scale: f64,
}

/// Closed-form inverse kinematics of a 6R arm with a spherical wrist.
#[derive(Clone, Debug, PartialEq)]
pub struct SphericalWristIk {
    kin: Kinematics<6>,
    geometry: Geometry,
    tolerance: f64,
    /// frame 0 in the world, inverted
    base_inverse: Transform<f64>,
    /// the tool on body 6, inverted
    tool_inverse: Transform<f64>,
}

/// A solution of [`SphericalWristIk::solve_near`] with the world frames
/// its check by forward kinematics computed (for the path sampler, which
/// needs them for the Jacobian).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct NearSolution {
    /// the joint values, each unwrapped to within pi of the previous sample's
    pub(crate) q: SVector<f64, 6>,
    /// body frames 1-6 and the tool in the world
    pub(crate) frames: WorldFrames<6>,
    /// the wrist centre in the world, where axes 4, 5 and 6 meet
    pub(crate) wrist_centre: Vector3<f64>,
}

/// What the four arm branches of one wrist centre share (module docs).
struct ArmSetup {
    /// `atan2(py, px)` of the wrist centre in the frame of axis 1
    azimuth: f64,
    /// `|X|`
    x_abs: f64,
    /// `Y`
    y: f64,
    /// the wrist centre's height above the shoulder, in the arm's plane
    z: f64,
    /// the wrist centre is on axis 1: joint 1 is free
    on_axis_1: bool,
}

/// An arm solution, its body steps 1-3 and the wrist rotation it leaves.
struct ArmPose {
    q: [f64; 3],
    steps: [Step<f64>; 3],
    /// `M = Rz(t4) Rx(a5) Rz(t5) Rx(a6) Rz(t6)`
    m: Matrix3<f64>,
}

/// What the two wrist branches of an arm solution share.
struct WristShared {
    /// axes 4 and 6 aligned: `q4` is kept
    singular: bool,
    /// `|theta5|` (`theta5` at the singularity, on both branches)
    theta5_abs: f64,
    /// `theta4` of the two branches
    theta4: [f64; 2],
}

/// Joints 4-5 of one wrist branch.
#[derive(Clone, Copy)]
struct WristStart {
    theta4: f64,
    theta5: f64,
    /// `q4`, `q5`
    q: [f64; 2],
}

/// Joints 4-6 of one wrist branch, with the trigonometry of `theta4`, `theta5`.
#[derive(Clone, Copy)]
struct Wrist {
    /// `q4`, `q5`, `q6`
    q: [f64; 3],
    /// `(cos, sin)` of `theta4`, `theta5`
    trig: [(f64, f64); 2],
    theta6: f64,
}

impl SphericalWristIk {
    /// Checks the structure (see the module docs) and precomputes the
    /// geometry; [`IkError::Unsupported`] with the reason otherwise.
    pub fn new(kinematics: &Kinematics<6>) -> Result<Self, IkError> {
        let bodies = &kinematics.bodies;
        let mut offsets = [0.0; 6];
        let mut ds = [0.0; 6];
        for (i, body) in bodies.iter().enumerate() {
            match body.motion {
                JointMotion::Revolute { d, offset } => {
                    offsets[i] = offset;
                    ds[i] = d;
                }
                JointMotion::Prismatic { .. } => {
                    return Err(Unsupported::PrismaticJoint { joint: i + 1 }.into())
                }
            }
        }
        let finite = bodies.iter().all(|b| all_finite([b.cos_alpha, b.sin_alpha, b.a].iter()))
            && all_finite(offsets.iter().chain(ds.iter()))
            && kinematics.base.is_finite()
            && kinematics.tool.is_finite();
        if !finite {
            return Err(IkError::NonFinite);
        }
        let scale = 1.0
            + bodies.iter().map(|b| libm::fabs(b.a)).sum::<f64>()
            + ds.iter().map(|d| libm::fabs(*d)).sum::<f64>();

        if libm::fabs(bodies[1].cos_alpha) > ANGLE_TOL {
            return Err(
                Unsupported::ShoulderNotPerpendicular { cos_angle: bodies[1].cos_alpha }.into()
            );
        }
        if libm::fabs(bodies[2].sin_alpha) > ANGLE_TOL {
            return Err(Unsupported::ElbowNotParallel { sin_angle: bodies[2].sin_alpha }.into());
        }
        let wrist = wrist_centre(bodies, scale)?;

        let c3 = sign(bodies[2].cos_alpha);
        let w3 = wrist.in_frame_3;
        let forearm = libm::hypot(w3.x, w3.y);
        let a3 = bodies[2].a;
        if libm::fabs(a3) <= LENGTH_TOL * scale || forearm <= LENGTH_TOL * scale {
            return Err(Unsupported::NoElbow { upper_arm: libm::fabs(a3), forearm }.into());
        }
        let geometry = Geometry {
            first_inverse: Step::fixed(&bodies[0]).transform().inverse(),
            d1: ds[0],
            s2: sign(bodies[1].sin_alpha),
            a2: bodies[1].a,
            a3,
            c3,
            height: ds[1] + c3 * (w3.z + ds[2]),
            forearm,
            phi: libm::atan2(w3.y, w3.x),
            wrist_in_6: wrist.in_frame_6,
            fixed4_transpose: Step::<f64>::fixed(&bodies[3]).rotation().transpose(),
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

    /// The tolerance of the singularity checks of the joint-rate functions
    /// and of [`SphericalWristIk::singularity`]: `|sin q5|`, `|sin elbow|`
    /// and the shoulder distance over the reach below it are singular. Also
    /// sets the Jacobian's (see [`Kinematics::with_singularity_tolerance`]).
    pub fn with_singularity_tolerance(mut self, tolerance: f64) -> Self {
        self.tolerance = tolerance;
        self.kin.singularity_tolerance = tolerance;
        self
    }

    /// The kinematics this solves.
    pub fn kinematics(&self) -> &Kinematics<6> {
        &self.kin
    }

    /// Upper arm plus forearm: the largest shoulder to wrist-centre distance, m.
    pub fn reach(&self) -> f64 {
        libm::fabs(self.geometry.a3) + self.geometry.forearm
    }

    /// The wrist centre of a tool pose, both in the world frame: where axes
    /// 4, 5 and 6 meet when the tool is at `pose`.
    pub fn wrist_centre(&self, pose: &Isometry3<f64>) -> Vector3<f64> {
        Transform::from_isometry(pose).then(&self.tool_inverse).apply(&self.geometry.wrist_in_6)
    }

    /// All solutions of a tool pose (world frame), angles in `[-pi, pi]`,
    /// each checked by forward kinematics. At the wrist singularity `q4` is 0.
    /// An error when the pose is out of reach (the smallest excess over the
    /// branches) or not finite.
    pub fn solve_all(&self, pose: &Isometry3<f64>) -> Result<IkSolutions, IkError> {
        self.solve(&Transform::from_isometry(pose), None)
    }

    /// The solution that continues `previous` (the last sample of a path):
    /// the branch nearest to it, every angle unwrapped to within pi of its
    /// previous value, so a smooth path gives a smooth joint path (no branch
    /// swap at `sin q5 = 0`, no 2 pi jumps). At the wrist singularity `q4`
    /// keeps its previous value and `q6` takes the rotation.
    ///
    /// When the previous branch no longer reaches the pose while another
    /// does, the nearest other branch is returned: compare with `previous` if
    /// a large step matters. Joint limits are not checked.
    ///
    /// The result is that of solving every branch ([`SphericalWristIk::solve_all`],
    /// with `q4` kept at the singularity) and taking the verified solution
    /// nearest to `previous` (the first in [`Branch::index`] order on a tie),
    /// but the branches are solved nearest first, joint by joint, and a
    /// branch is dropped as soon as its first joints alone are farther from
    /// `previous` than a verified solution: along a path that is one arm
    /// branch, both wrist branches up to `q5` and one forward kinematics per
    /// sample. Errors (out of reach by how much, not verified) are those of
    /// the full search.
    pub fn solve_near(
        &self,
        pose: &Isometry3<f64>,
        previous: &SVector<f64, 6>,
    ) -> Result<SVector<f64, 6>, IkError> {
        self.solve_near_frame(&Transform::from_isometry(pose), previous).map(|s| s.q)
    }

    /// [`SphericalWristIk::solve_near`] for a tool pose as a frame, with the
    /// world frames of the solution.
    pub(crate) fn solve_near_frame(
        &self,
        target: &Transform<f64>,
        previous: &SVector<f64, 6>,
    ) -> Result<NearSolution, IkError> {
        if !all_finite(previous.iter()) || !target.is_finite() {
            return Err(IkError::NonFinite);
        }
        let t06 = self.base_to_wrist(target);
        let g = &self.geometry;
        let p = g.first_inverse.apply(&t06.apply(&g.wrist_in_6));
        if let Some(found) = self.nearest(&p, &t06.rotation, target, previous) {
            return Ok(found);
        }
        // No branch verified (or none reaches): the full search, for its
        // error. (It finds what the pruned search found, so an `Ok` here is
        // only a safety net.)
        let solutions = self.solve(target, Some(previous))?;
        let mut best: Option<(f64, SVector<f64, 6>)> = None;
        for (_, q) in solutions.iter() {
            let mut unwrapped = *q;
            for (u, p) in unwrapped.iter_mut().zip(previous.iter()) {
                *u = unwrap_to(*u, *p);
            }
            let distance = distance_squared(&unwrapped, previous);
            if best.is_none_or(|(d, _)| distance < d) {
                best = Some((distance, unwrapped));
            }
        }
        let (_, q) = best.ok_or(IkError::NotVerified {
            position_error: f64::INFINITY,
            rotation_error: f64::INFINITY,
        })?;
        Ok(self.near_solution(q, self.kin.world_frames(&q)))
    }

    /// The verified solution nearest to `previous` (see
    /// [`SphericalWristIk::solve_near`]), or `None` if no branch gives one.
    /// Candidates are ranked by `(squared distance, branch index)`; the
    /// partial sums of the squared distance over joints 1, 1-3 and 1-5 are
    /// lower bounds of a branch's, so a shoulder, arm or wrist branch whose
    /// partial sum does not beat the best so far is not solved further.
    fn nearest(
        &self,
        p: &Vector3<f64>,
        r06: &Matrix3<f64>,
        target: &Transform<f64>,
        previous: &SVector<f64, 6>,
    ) -> Option<NearSolution> {
        let g = &self.geometry;
        let hint = Some(previous);
        let setup = self.arm_setup(p).ok()?;
        let term = |i: usize, q: f64| square(unwrap_to(q, previous[i]) - previous[i]);
        let mut best: Option<(f64, usize, NearSolution)> = None;
        let better = |d: f64, index: usize, best: &Option<(f64, usize, NearSolution)>| match best {
            None => true,
            Some((bd, bi, _)) => d < *bd || (d == *bd && index < *bi),
        };

        let theta1 = self.theta1(&setup, hint);
        let d1 = theta1.map(|t| term(0, wrap(t - g.offsets[0])));
        let shoulders = if d1[1] < d1[0] { [1, 0] } else { [0, 1] };
        for s in shoulders {
            if !better(d1[s], 4 * s, &best) {
                continue;
            }
            let Ok(arms) = self.elbows(&setup, s == 1, theta1[s], hint) else { continue };
            let d3 = arms.map(|a| d1[s] + term(1, a[1]) + term(2, a[2]));
            let elbows = if d3[1] < d3[0] { [1, 0] } else { [0, 1] };
            for e in elbows {
                let arm_index = 2 * s + e;
                if !better(d3[e], 2 * arm_index, &best) {
                    continue;
                }
                let arm = self.arm_pose(arms[e], r06);
                let shared = self.wrist_shared(&arm.m);
                let starts = [false, true].map(|w| self.wrist_start(&shared, w, hint));
                let d5 = starts.map(|w| d3[e] + term(3, w.q[0]) + term(4, w.q[1]));
                let wrists = if d5[1] < d5[0] { [1, 0] } else { [0, 1] };
                for w in wrists {
                    let index = 2 * arm_index + w;
                    if !better(d5[w], index, &best) {
                        continue;
                    }
                    let wrist = self.wrist_finish(&arm.m, &starts[w]);
                    let distance = d5[w] + term(5, wrist.q[2]);
                    if !better(distance, index, &best) {
                        continue;
                    }
                    let (error, frames) = self.check(&arm, &wrist, target);
                    if verified(error) {
                        let q = SVector::<f64, 6>::from_fn(|i, _| {
                            let qi = if i < 3 { arm.q[i] } else { wrist.q[i - 3] };
                            unwrap_to(qi, previous[i])
                        });
                        best = Some((distance, index, self.near_solution(q, frames)));
                    }
                }
            }
        }
        best.map(|(_, _, found)| found)
    }

    fn near_solution(&self, q: SVector<f64, 6>, frames: WorldFrames<6>) -> NearSolution {
        let wrist_centre = frames.bodies[5].apply(&self.geometry.wrist_in_6);
        NearSolution { q, frames, wrist_centre }
    }

    /// The branch a configuration belongs to.
    pub fn branch_of(&self, q: &SVector<f64, 6>) -> Branch {
        let m = self.measures(q);
        Branch {
            shoulder_flipped: m.shoulder_distance < 0.0,
            elbow_flipped: m.sin_elbow < 0.0,
            wrist_flipped: m.sin_q5 < 0.0,
        }
    }

    /// How close `q` is to each singularity.
    pub fn measures(&self, q: &SVector<f64, 6>) -> SingularityMeasures {
        let g = &self.geometry;
        let theta = |i: usize| q[i] + g.offsets[i];
        let beta = theta(2) + g.phi;
        let (sb, cb) = libm::sincos(beta);
        let (s2, c2) = libm::sincos(theta(1));
        let along = g.a3 + g.forearm * cb;
        let across = g.c3 * g.forearm * sb;
        let x = g.a2 + along * c2 - across * s2;
        SingularityMeasures {
            sin_q5: libm::sin(theta(4)),
            sin_elbow: sb,
            cos_elbow: cb * sign(g.a3),
            shoulder_distance: x,
        }
    }

    /// The singularity `q` is in, if any (within the singularity tolerance), as
    /// the error the joint-rate functions return; wrist first, then elbow, then
    /// shoulder.
    pub fn singularity(&self, q: &SVector<f64, 6>) -> Option<IkError> {
        let m = self.measures(q);
        if below(m.sin_q5, self.tolerance) {
            Some(IkError::WristSingularity { sin_q5: m.sin_q5 })
        } else if below(m.sin_elbow, self.tolerance) {
            Some(IkError::ElbowSingularity { sin_elbow: m.sin_elbow, stretched: m.cos_elbow > 0.0 })
        } else if below(m.shoulder_distance, self.tolerance * self.reach()) {
            Some(IkError::ShoulderSingularity { distance: m.shoulder_distance })
        } else {
            None
        }
    }

    /// `qd = J^-1 xd`, or the singularity `q` is in (see
    /// [`Kinematics::joint_velocity`]).
    pub fn joint_velocity(
        &self,
        q: &SVector<f64, 6>,
        xd: &Vector6<f64>,
    ) -> Result<SVector<f64, 6>, IkError> {
        if !all_finite(q.iter()) {
            return Err(IkError::NonFinite);
        }
        if let Some(e) = self.singularity(q) {
            return Err(e);
        }
        self.kin.joint_velocity(q, xd)
    }

    /// `qd = J^-1 xd`, `qdd = J^-1 (xdd - Jd qd)`, or the singularity `q` is in
    /// (see [`Kinematics::joint_rates`]).
    pub fn joint_rates(
        &self,
        q: &SVector<f64, 6>,
        xd: &Vector6<f64>,
        xdd: &Vector6<f64>,
    ) -> Result<(SVector<f64, 6>, SVector<f64, 6>), IkError> {
        if !all_finite(q.iter()) {
            return Err(IkError::NonFinite);
        }
        if let Some(e) = self.singularity(q) {
            return Err(e);
        }
        self.kin.joint_rates(q, xd, xdd)
    }

    /// Body frame 6 in frame 0 for a tool pose in the world.
    fn base_to_wrist(&self, target: &Transform<f64>) -> Transform<f64> {
        self.base_inverse.then(target).then(&self.tool_inverse)
    }

    /// Every branch, each verified.
    fn solve(
        &self,
        target: &Transform<f64>,
        hint: Option<&SVector<f64, 6>>,
    ) -> Result<IkSolutions, IkError> {
        if !target.is_finite() {
            return Err(IkError::NonFinite);
        }
        let g = &self.geometry;
        let t06 = self.base_to_wrist(target);
        let p = g.first_inverse.apply(&t06.apply(&g.wrist_in_6));
        let arms = self.solve_arm(&p, hint)?;

        let mut out = IkSolutions { branches: [None; 8] };
        let mut best_error = (f64::INFINITY, f64::INFINITY);
        for (arm_index, arm) in arms.iter().enumerate() {
            let Some(arm) = arm else { continue };
            let arm = self.arm_pose(*arm, &t06.rotation);
            let shared = self.wrist_shared(&arm.m);
            for wrist_flipped in [false, true] {
                let start = self.wrist_start(&shared, wrist_flipped, hint);
                let wrist = self.wrist_finish(&arm.m, &start);
                let (error, _) = self.check(&arm, &wrist, target);
                if verified(error) {
                    let [q1, q2, q3] = arm.q;
                    let [q4, q5, q6] = wrist.q;
                    out.branches[2 * arm_index + usize::from(wrist_flipped)] =
                        Some(SVector::<f64, 6>::new(q1, q2, q3, q4, q5, q6));
                } else if error.0.max(error.1) < best_error.0.max(best_error.1) {
                    best_error = error;
                }
            }
        }
        if out.is_empty() {
            return Err(IkError::NotVerified {
                position_error: best_error.0,
                rotation_error: best_error.1,
            });
        }
        Ok(out)
    }

    /// What the arm branches share for a wrist centre `p` in the frame of
    /// axis 1; an error when it is inside the shoulder offset.
    fn arm_setup(&self, p: &Vector3<f64>) -> Result<ArmSetup, IkError> {
        let g = &self.geometry;
        let y = -g.s2 * g.height;
        let rho2 = p.x * p.x + p.y * p.y;
        let mut x2 = rho2 - y * y;
        if x2 < 0.0 {
            let rho = libm::sqrt(rho2);
            let offset = libm::fabs(g.height);
            if offset - rho > REACH_TOL * g.scale {
                return Err(IkError::InsideShoulderOffset { distance: rho, offset });
            }
            x2 = 0.0;
        }
        let on_axis_1 = rho2 <= square(REACH_TOL * g.scale);
        Ok(ArmSetup {
            azimuth: if on_axis_1 { 0.0 } else { libm::atan2(p.y, p.x) },
            x_abs: libm::sqrt(x2),
            y,
            z: g.s2 * (p.z - g.d1),
            on_axis_1,
        })
    }

    /// `theta1` (joint 1 plus its offset) of the two shoulder branches.
    fn theta1(&self, s: &ArmSetup, hint: Option<&SVector<f64, 6>>) -> [f64; 2] {
        if s.on_axis_1 {
            [hint.map_or(0.0, |h| h[0]) + self.geometry.offsets[0]; 2]
        } else {
            // X = -|X| on the flipped branch: one `atan2` for both.
            let a = libm::atan2(s.y, s.x_abs);
            [s.azimuth - a, s.azimuth - reflected(a, s.y)]
        }
    }

    /// Joints 1-3 of the two elbow branches of a shoulder branch (`theta1`
    /// from [`Self::theta1`]), or why it does not reach.
    fn elbows(
        &self,
        s: &ArmSetup,
        flipped: bool,
        theta1: f64,
        hint: Option<&SVector<f64, 6>>,
    ) -> Result<[[f64; 3]; 2], IkError> {
        let g = &self.geometry;
        let x = if flipped { -s.x_abs } else { s.x_abs };
        let px = x - g.a2;
        let distance = libm::hypot(px, s.z);
        let reach = libm::fabs(g.a3) + g.forearm;
        let inner = libm::fabs(libm::fabs(g.a3) - g.forearm);
        if distance - reach > REACH_TOL * g.scale {
            return Err(IkError::OutOfReach { distance, reach });
        }
        if inner - distance > REACH_TOL * g.scale {
            return Err(IkError::TooClose { distance, inner_reach: inner });
        }
        let cos_beta = ((distance * distance - g.a3 * g.a3 - g.forearm * g.forearm)
            / (2.0 * g.a3 * g.forearm))
            .clamp(-1.0, 1.0);
        let sin_beta = libm::sqrt((1.0 - cos_beta * cos_beta).max(0.0));
        // The flipped elbow has `-sin_beta`, so `-beta` and `-across`
        // (`atan2` is odd in its first argument).
        let beta = libm::atan2(sin_beta, cos_beta);
        let along = g.a3 + g.forearm * cos_beta;
        let across = g.c3 * g.forearm * sin_beta;
        let tol = REACH_TOL * g.scale;
        let degenerate = distance <= tol || along * along + across * across <= tol * tol;
        let (theta2, theta2_flipped) = if degenerate {
            let t = hint.map_or(0.0, |h| h[1]) + g.offsets[1];
            (t, t)
        } else {
            let elevation = libm::atan2(s.z, px);
            let lean = libm::atan2(across, along);
            (elevation - lean, elevation + lean)
        };
        let q1 = wrap(theta1 - g.offsets[0]);
        let q3 = |beta: f64| wrap(beta - g.phi - g.offsets[2]);
        Ok([
            [q1, wrap(theta2 - g.offsets[1]), q3(beta)],
            [q1, wrap(theta2_flipped - g.offsets[1]), q3(-beta)],
        ])
    }

    /// Joints 1-3 for a wrist centre `p` in the frame of axis 1, by
    /// `2 shoulder + elbow`; the error of the branch closest to reaching.
    fn solve_arm(
        &self,
        p: &Vector3<f64>,
        hint: Option<&SVector<f64, 6>>,
    ) -> Result<[Option<[f64; 3]>; 4], IkError> {
        let setup = self.arm_setup(p)?;
        let theta1 = self.theta1(&setup, hint);
        let mut out = [None; 4];
        let mut error: Option<IkError> = None;
        for shoulder_flipped in [false, true] {
            let theta1 = theta1[usize::from(shoulder_flipped)];
            match self.elbows(&setup, shoulder_flipped, theta1, hint) {
                Ok([up, down]) => {
                    let i = 2 * usize::from(shoulder_flipped);
                    out[i] = Some(up);
                    out[i + 1] = Some(down);
                }
                Err(e) => {
                    let closer = error.is_none_or(|old| {
                        e.unreachable_by().unwrap_or(f64::INFINITY)
                            < old.unreachable_by().unwrap_or(f64::INFINITY)
                    });
                    if closer {
                        error = Some(e);
                    }
                }
            }
        }
        match error {
            Some(e) if out.iter().all(Option::is_none) => Err(e),
            _ => Ok(out),
        }
    }

    /// The body steps of an arm solution and the wrist rotation `M` it
    /// leaves for the rotation `r06` of body 6 in frame 0.
    fn arm_pose(&self, q: [f64; 3], r06: &Matrix3<f64>) -> ArmPose {
        let b = &self.kin.bodies;
        let steps = [0, 1, 2].map(|i| Step::new(&b[i], q[i]));
        let r03 = steps[0].rotation() * steps[1].rotation() * steps[2].rotation();
        let m = self.geometry.fixed4_transpose * r03.transpose() * r06;
        ArmPose { q, steps, m }
    }

    /// What the wrist branches of `M` share: `M = Rz(t4) Rx(a5) Rz(t5) Rx(a6) Rz(t6)`.
    fn wrist_shared(&self, m: &Matrix3<f64>) -> WristShared {
        let b = &self.kin.bodies;
        let (c5, s5) = (b[4].cos_alpha, b[4].sin_alpha);
        let (c6, s6) = (b[5].cos_alpha, b[5].sin_alpha);
        let (mx, my, mz) = (m[(0, 2)], m[(1, 2)], m[(2, 2)]);
        let m_xy = libm::hypot(mx, my);
        let cos5 = ((c5 * c6 - mz) / (s5 * s6)).clamp(-1.0, 1.0);
        if m_xy < WRIST_SINGULAR {
            return WristShared {
                singular: true,
                theta5_abs: libm::atan2(0.0, cos5),
                theta4: [0.0; 2],
            };
        }
        let sin5_abs = m_xy / libm::fabs(s6);
        // `Rx(a5) Rz(t5) Rx(a6) z = (ux, uy, .)`; the flipped wrist has `-sin5`,
        // so `-theta5` and `-ux`.
        let (ux, uy) = (s6 * sin5_abs, -c5 * s6 * cos5 - s5 * c6);
        let azimuth = libm::atan2(my, mx);
        let lean = libm::atan2(uy, ux);
        WristShared {
            singular: false,
            theta5_abs: libm::atan2(sin5_abs, cos5),
            theta4: [azimuth - lean, azimuth - reflected(lean, uy)],
        }
    }

    /// Joints 4 and 5 of one wrist branch. At the singularity `q4` is kept
    /// (the hint's, or 0).
    fn wrist_start(
        &self,
        w: &WristShared,
        flipped: bool,
        hint: Option<&SVector<f64, 6>>,
    ) -> WristStart {
        let g = &self.geometry;
        let (theta4, theta5, q4) = if w.singular {
            let q4 = hint.map_or(0.0, |h| h[3]);
            (q4 + g.offsets[3], w.theta5_abs, q4)
        } else {
            let theta5 = if flipped { -w.theta5_abs } else { w.theta5_abs };
            let theta4 = w.theta4[usize::from(flipped)];
            (theta4, theta5, wrap(theta4 - g.offsets[3]))
        };
        WristStart { theta4, theta5, q: [q4, wrap(theta5 - g.offsets[4])] }
    }

    /// Joint 6 of a wrist branch: what `Rz(t4) Rx(a5) Rz(t5) Rx(a6)` leaves
    /// of `M` (so `theta6` takes up the rounding of `theta4` near the
    /// singularity).
    fn wrist_finish(&self, m: &Matrix3<f64>, start: &WristStart) -> Wrist {
        let b = &self.kin.bodies;
        let (s4, c4) = libm::sincos(start.theta4);
        let (st5, ct5) = libm::sincos(start.theta5);
        let (c5, s5) = (b[4].cos_alpha, b[4].sin_alpha);
        let (c6, s6) = (b[5].cos_alpha, b[5].sin_alpha);
        let partial = rx_rz(1.0, 0.0, c4, s4) * rx_rz(c5, s5, ct5, st5) * rx_rz(c6, s6, 1.0, 0.0);
        // Rz(t6): the first column of `partial^T M`.
        let first = m.column(0);
        let cos6 = partial.column(0).dot(&first);
        let sin6 = partial.column(1).dot(&first);
        let theta6 = libm::atan2(sin6, cos6);
        Wrist {
            q: [start.q[0], start.q[1], wrap(theta6 - self.geometry.offsets[5])],
            trig: [(c4, s4), (ct5, st5)],
            theta6,
        }
    }

    /// Forward kinematics of a solution from the trigonometry the solve
    /// computed (only `theta6`'s is new): the world frames of the bodies and
    /// of the tool, and the position error (m) and largest rotation-matrix
    /// entry error against `target` (infinite if not finite).
    fn check(
        &self,
        arm: &ArmPose,
        wrist: &Wrist,
        target: &Transform<f64>,
    ) -> ((f64, f64), WorldFrames<6>) {
        let b = &self.kin.bodies;
        let (s6, c6) = libm::sincos(wrist.theta6);
        let mut bodies = [Transform::identity(); 6];
        let mut current = self.kin.base;
        for (i, frame) in bodies.iter_mut().enumerate() {
            let step = match i {
                0..=2 => arm.steps[i],
                3 | 4 => Step::revolute(&b[i], wrist.trig[i - 3].1, wrist.trig[i - 3].0),
                _ => Step::revolute(&b[5], s6, c6),
            };
            current = current.then_step(&step);
            *frame = current;
        }
        let tool = current.then(&self.kin.tool);
        let position = (tool.translation - target.translation).norm();
        let rotation = (tool.rotation - target.rotation).amax();
        let error = if position.is_finite() && rotation.is_finite() {
            (position, rotation)
        } else {
            (f64::INFINITY, f64::INFINITY)
        };
        (error, WorldFrames { bodies, tool })
    }
}

/// `atan2(y, -x)` from `a = atan2(y, x)`: `±pi - a` with the sign of `y`
/// (signed zeros included; for `x < 0`, `y = ±0` it gives `+0` for `±0`).
fn reflected(a: f64, y: f64) -> f64 {
    libm::copysign(PI, y) - a
}

/// Both errors within [`VERIFY_TOLERANCE`].
fn verified((position, rotation): (f64, f64)) -> bool {
    position <= VERIFY_TOLERANCE && rotation <= VERIFY_TOLERANCE
}

/// `|a - b|²`, summed joint by joint in order (so that the partial sums
/// [`SphericalWristIk::solve_near`] prunes with are lower bounds of it).
fn distance_squared(a: &SVector<f64, 6>, b: &SVector<f64, 6>) -> f64 {
    a.iter().zip(b.iter()).fold(0.0, |d, (x, y)| d + square(x - y))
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

fn sign(x: f64) -> f64 {
    if x < 0.0 {
        -1.0
    } else {
        1.0
    }
}

/// `|x| < tolerance`, or NaN.
fn below(x: f64, tolerance: f64) -> bool {
    x.is_nan() || libm::fabs(x) < tolerance
}

fn square(x: f64) -> f64 {
    x * x
}

/// To `[-pi, pi]`.
pub(crate) fn wrap(x: f64) -> f64 {
    // Below pi `round` gives 0 (`x / 2 pi < 0.5`): no call, the same result.
    if libm::fabs(x) < PI {
        x
    } else {
        x - 2.0 * PI * libm::round(x / (2.0 * PI))
    }
}

/// `x + 2 pi k` nearest to `reference`.
pub(crate) fn unwrap_to(x: f64, reference: f64) -> f64 {
    if libm::fabs(reference - x) < PI {
        x
    } else {
        x + 2.0 * PI * libm::round((reference - x) / (2.0 * PI))
    }
}
