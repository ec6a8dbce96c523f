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

mod branches;
mod lanes;
mod number;
mod singular;
mod structure;

use super::error::IkError;
use super::forward::{Kinematics, WorldFrames};
use crate::all_finite;
use core::f64::consts::PI;
use nalgebra::{Isometry3, SVector, Vector3};
use robodyn_core::Transform;
use structure::Geometry;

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

pub(crate) use lanes::LaneSolutions;
pub(crate) use number::IkNumber;
pub use singular::SingularityMeasures;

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
        self.branches.get(branch.index()).and_then(Option::as_ref)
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

impl NearSolution {
    /// Before a solve writes one.
    pub(crate) const UNSOLVED: NearSolution = NearSolution {
        q: SVector::<f64, 6>::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        frames: WorldFrames::IDENTITY,
        wrist_centre: Vector3::new(0.0, 0.0, 0.0),
    };
}

impl SphericalWristIk {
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
        let mut solution = NearSolution::UNSOLVED;
        self.solve_near_frame(&Transform::from_isometry(pose), previous, &mut solution)?;
        Ok(solution.q)
    }

    /// [`SphericalWristIk::solve_near`] for a tool pose as a frame, written
    /// into `out` with the world frames of the solution (in place: see
    /// `branches.rs::nearest`).
    pub(crate) fn solve_near_frame(
        &self,
        target: &Transform<f64>,
        previous: &SVector<f64, 6>,
        out: &mut NearSolution,
    ) -> Result<(), IkError> {
        if !all_finite(previous.as_slice()) || !target.is_finite() {
            return Err(IkError::NonFinite);
        }
        let t06 = self.base_to_wrist(target);
        let g = &self.geometry;
        let p = g.first_inverse.apply(&t06.apply(&g.wrist_in_6));
        if self.nearest(&p, &t06.rotation, target, previous, out) {
            return Ok(());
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
        out.q = q;
        out.frames = self.kin.world_frames(&q);
        out.wrist_centre = self.wrist_centre_in(&out.frames.bodies);
        Ok(())
    }

    /// Where axes 4, 5 and 6 meet, for the world frames of a
    /// configuration's bodies (one per lane).
    pub(crate) fn wrist_centre_in<T: IkNumber>(
        &self,
        [.., body6]: &[Transform<T>; 6],
    ) -> Vector3<T> {
        body6.apply(&self.geometry.wrist_in_6.map(T::constant))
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
        let mut frames = WorldFrames::IDENTITY;
        let mut best_error = (f64::INFINITY, f64::INFINITY);
        let kept_q4 = hint.map_or(0.0, |h| h[3]);
        // Branch `2 arm + wrist`: the two wrist branches of each arm in turn.
        for (arm, branches) in arms.iter().zip(out.branches.chunks_exact_mut(2)) {
            let Some(arm) = arm else { continue };
            let arm = self.arm_pose(*arm, &t06.rotation);
            let shared = self.wrist_shared(&arm.m);
            for (wrist_flipped, branch) in [false, true].into_iter().zip(branches) {
                let start = self.wrist_start(&shared, wrist_flipped, kept_q4);
                let wrist = self.wrist_finish(&arm.m, &start);
                let error = self.check(&arm, &wrist, target, &mut frames);
                if verified(error) {
                    let [q1, q2, q3] = arm.q;
                    let [q4, q5, q6] = wrist.q;
                    *branch = Some(SVector::<f64, 6>::new(q1, q2, q3, q4, q5, q6));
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
}

/// Both errors within [`VERIFY_TOLERANCE`] (NaN is not).
fn verified<T: IkNumber>((position, rotation): (T, T)) -> T::Mask {
    let tolerance = T::constant(VERIFY_TOLERANCE);
    position.le(tolerance) & rotation.le(tolerance)
}

/// `|a - b|²`, summed joint by joint in order (so that the partial sums
/// [`SphericalWristIk::solve_near`] prunes with are lower bounds of it).
fn distance_squared(a: &SVector<f64, 6>, b: &SVector<f64, 6>) -> f64 {
    a.iter().zip(b.iter()).fold(0.0, |d, (x, y)| d + square(x - y))
}

fn square(x: f64) -> f64 {
    x * x
}

/// To `[-pi, pi]`.
pub(crate) fn wrap<T: IkNumber>(x: T) -> T {
    // Below pi `round` gives 0 (`x / 2 pi < 0.5`): not computed, the same
    // result (but for the sign of a zero).
    let turn = T::constant(2.0 * PI);
    T::choose(x.abs().lt(T::constant(PI)), || x, || x - turn * (x / turn).round())
}

/// `x + 2 pi k` nearest to `reference`.
pub(crate) fn unwrap_to(x: f64, reference: f64) -> f64 {
    if libm::fabs(reference - x) < PI {
        x
    } else {
        x + 2.0 * PI * libm::round((reference - x) / (2.0 * PI))
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use core::f64::consts::FRAC_PI_2;
    use robodyn_core::body::{build_bodies, BodyModel};
    use robodyn_core::model::{Convention, Joint, JointType, Payload, Pose};

    /// The PUMA 560's table (standard D-H, m).
    pub(crate) fn puma() -> Kinematics<6> {
        let revolute = |a: f64, alpha: f64, d: f64| Joint {
            joint_type: JointType::Revolute,
            a,
            alpha,
            d,
            ..Joint::default()
        };
        let joints = [
            revolute(0.0, FRAC_PI_2, 0.67183),
            revolute(0.4318, 0.0, 0.0),
            revolute(0.0203, -FRAC_PI_2, 0.15005),
            revolute(0.0, FRAC_PI_2, 0.4318),
            revolute(0.0, -FRAC_PI_2, 0.0),
            revolute(0.0, 0.0, 0.0),
        ];
        let mut bodies = [BodyModel::EMPTY; 6];
        let tool = build_bodies(
            Convention::Standard,
            &joints,
            &Pose::IDENTITY,
            &Payload::default(),
            &mut bodies,
        );
        Kinematics::new(bodies, &Transform::identity(), &tool)
    }

    #[test]
    fn the_frames_of_a_near_solution_are_those_of_its_joints() {
        // `solve_near_frame` writes the frames of the first verified
        // candidate in place and, when a later one is nearer, copies its
        // frames over them: either way they must be the returned joints'.
        // Previous configurations far from the pose make later candidates
        // win often.
        let kin = puma();
        let ik = SphericalWristIk::new(&kin).unwrap();
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut uniform = move |scale: f64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            scale * (2.0 * (state >> 11) as f64 / (1u64 << 53) as f64 - 1.0)
        };
        let mut solved = 0;
        for case in 0..2000 {
            let q = SVector::<f64, 6>::from_fn(|_, _| uniform(PI));
            let previous = SVector::<f64, 6>::from_fn(|_, _| uniform(7.0));
            let target = kin.world_frames(&q).tool;
            let mut out = NearSolution::UNSOLVED;
            if ik.solve_near_frame(&target, &previous, &mut out).is_err() {
                continue;
            }
            solved += 1;
            let expected = kin.world_frames(&out.q);
            let frames = expected.bodies.iter().chain([&expected.tool]);
            let written = out.frames.bodies.iter().chain([&out.frames.tool]);
            for (i, (e, w)) in frames.zip(written).enumerate() {
                let error =
                    (e.rotation - w.rotation).amax().max((e.translation - w.translation).amax());
                assert!(error < 1e-9, "case {case}, frame {i}: {error}");
            }
            let centre = expected.bodies[5].apply(&ik.geometry.wrist_in_6);
            assert!((centre - out.wrist_centre).amax() < 1e-9, "case {case}: wrist centre");
        }
        assert!(solved > 1900, "{solved} of 2000 poses solved");
    }

    #[test]
    fn the_wrist_on_lanes_is_the_wrist_of_each_lane() {
        // The wrist solve on `F64x4` lanes against the same solve of each
        // lane's `f64`, bit for bit: wrist rotations of every kind, a lane
        // at or next to the singularity (`theta5` 0 or pi, or within
        // 1e-10 of it, both sides of the threshold) in one vector out of
        // two, angles beyond pi for `wrap`.
        use nalgebra::Matrix3;
        use robodyn_core::frames::rx_rz;
        use robodyn_core::lanes::F64x4;
        let ik = SphericalWristIk::new(&puma()).unwrap();
        let [.., dh5, dh6] = &ik.geometry.table;
        let mut rng = robodyn_testkit::Rng::new(0x9e37_79b9);
        let mut uniform = move |scale: f64| rng.uniform(-scale, scale);
        let bits = |x: f64| x.to_bits();
        let mut singular_lanes = 0;
        for round in 0..20_000 {
            let m: [Matrix3<f64>; 4] = core::array::from_fn(|lane| {
                let mut t5 = uniform(PI);
                if round % 2 == 0 && lane == round / 2 % 4 {
                    let near = [0.0, PI, -PI, 1e-11, 3e-10, PI - 5e-11][round / 8 % 6];
                    t5 = near;
                }
                let rz = |t: f64| rx_rz(1.0, 0.0, libm::cos(t), libm::sin(t));
                let rx =
                    |dh: &robodyn_core::body::DhStep| rx_rz(dh.cos_alpha, dh.sin_alpha, 1.0, 0.0);
                rz(uniform(4.0)) * rx(dh5) * rz(t5) * rx(dh6) * rz(uniform(4.0))
            });
            let kept: [f64; 4] = core::array::from_fn(|_| uniform(7.0));
            let lanes = Matrix3::from_fn(|r, c| F64x4::from_array(m.map(|m| m[(r, c)])));
            let shared = ik.wrist_shared(&lanes);
            for flipped in [false, true] {
                let start = ik.wrist_start(&shared, flipped, F64x4::from_array(kept));
                let wrist = ik.wrist_finish(&lanes, &start);
                for lane in 0..4 {
                    let one = ik.wrist_shared(&m[lane]);
                    singular_lanes += usize::from(one.singular && !flipped);
                    let one_start = ik.wrist_start(&one, flipped, kept[lane]);
                    let one_wrist = ik.wrist_finish(&m[lane], &one_start);
                    let got = wrist.q.map(|q| bits(q.to_array()[lane]));
                    assert_eq!(got, one_wrist.q.map(bits), "round {round}, lane {lane}");
                    let trig = |t: [(F64x4, F64x4); 2]| {
                        t.map(|(c, s)| (bits(c.to_array()[lane]), bits(s.to_array()[lane])))
                    };
                    let one_trig = one_wrist.trig.map(|(c, s)| (bits(c), bits(s)));
                    assert_eq!(trig(wrist.trig), one_trig, "round {round}, lane {lane}");
                    assert_eq!(bits(wrist.theta6.to_array()[lane]), bits(one_wrist.theta6));
                }
            }
        }
        assert!(singular_lanes > 4_000, "{singular_lanes} singular lanes");
    }

    #[test]
    fn four_poses_in_lanes_are_the_nearest_solutions_where_accepted() {
        // Paths of the PUMA 560 (smooth joint paths, their tool poses), four
        // poses a block solved in lanes on the previous sample's branch:
        // every accepted lane must be `solve_near_frame`'s solution bit for
        // bit (joints, frames, wrist centre), and along a smooth path
        // nearly every lane must be accepted. Some blocks start from a far
        // previous configuration, where another branch is nearer, and some
        // paths pass the wrist singularity: those lanes must be refused.
        let kin = puma();
        let ik = SphericalWristIk::new(&kin).unwrap();
        let bits = |x: &f64| x.to_bits();
        let frame_bits = |f: &Transform<f64>| {
            let mut out = [0u64; 12];
            for (o, x) in out.iter_mut().zip(f.rotation.iter().chain(f.translation.iter())) {
                *o = x.to_bits();
            }
            out
        };
        let (mut accepted, mut refused, mut far_accepted) = (0usize, 0usize, 0usize);
        for path in 0..40 {
            let start = SVector::<f64, 6>::from_fn(|i, _| 0.3 + 0.4 * (path * 7 + i) as f64 % 2.5);
            let rate = SVector::<f64, 6>::from_fn(|i, _| 0.8 - 0.3 * i as f64 + 0.05 * path as f64);
            let singular_wrist = path % 5 == 0;
            let q_at = |t: f64| {
                let mut q = start + rate * t + rate.map(|r| 0.2 * libm::sin(5.0 * r * t));
                if singular_wrist {
                    q[4] = 0.02 - 0.04 * t;
                }
                q
            };
            let mut previous = q_at(0.0);
            for block in 0..50 {
                let times: [f64; 4] = core::array::from_fn(|k| (4 * block + k + 1) as f64 * 0.005);
                let targets = times.map(|t| kin.world_frames(&q_at(t)).tool);
                let far = block % 10 == 9;
                if far {
                    previous[0] += PI;
                }
                let mut lanes = LaneSolutions::UNSOLVED;
                ik.solve_in_lanes(&targets, ik.branch_of(&previous), &mut lanes);
                for (lane, target) in targets.iter().enumerate() {
                    let mut alone = NearSolution::UNSOLVED;
                    ik.solve_near_frame(target, &previous, &mut alone).unwrap();
                    let mut from_lanes = NearSolution::UNSOLVED;
                    if lanes.accept(lane, &previous, &mut from_lanes) {
                        accepted += 1;
                        far_accepted += usize::from(far && lane == 0);
                        let case = (path, block, lane);
                        assert_eq!(
                            from_lanes.q.map(|x| bits(&x)),
                            alone.q.map(|x| bits(&x)),
                            "{case:?}"
                        );
                        let written =
                            from_lanes.frames.bodies.iter().chain([&from_lanes.frames.tool]);
                        let want = alone.frames.bodies.iter().chain([&alone.frames.tool]);
                        for (w, a) in written.zip(want) {
                            assert_eq!(frame_bits(w), frame_bits(a), "{case:?}");
                        }
                        assert_eq!(
                            from_lanes.wrist_centre.map(|x| bits(&x)),
                            alone.wrist_centre.map(|x| bits(&x))
                        );
                    } else {
                        refused += 1;
                    }
                    previous = alone.q;
                }
            }
        }
        assert!(accepted > 6_800, "{accepted} accepted, {refused} refused");
        assert!(refused > 100, "{refused} refused: the far and singular lanes must be");
        // (A joint 1 turned by pi puts the previous configuration on the
        // other shoulder branch, nearly always nearer another solution.)
        assert!(far_accepted < 20, "{far_accepted} of 200 far blocks accepted");
    }
}
