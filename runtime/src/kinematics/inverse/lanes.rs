//! Four poses of a path solved at once, in [`F64x4`] lanes, on the branch
//! of the sample before them: [`SphericalWristIk::nearest`]'s answer, bit
//! for bit, wherever it can be shown to be that answer without the poses
//! before (issue 10: the analysis through batches).
//!
//! Along a path every sample continues the previous sample's branch, so
//! the lanes solve that one branch for four poses with the generic solver
//! ([`IkNumber`](super::number::IkNumber)), and keep of the other branches
//! what bounds their distance from below: the other shoulder's `q1`, the
//! other elbow's `q2`, `q3`, the other wrist's `q4`, `q5` (the partial sums
//! that the pruned search compares). Then, sample after sample, [`LaneSolutions::accept`]
//! takes lane `k` when its solution passed the forward-kinematics check and
//! is strictly nearer to the previous sample than each bound: then it is
//! the verified solution nearest to it, which is what the search returns.
//! Otherwise (a tie, another branch nearer, a lane where the solver would
//! take a joint from the previous sample: joint 1 free, joint 2 free, the
//! wrist singular, the wrist centre inside the shoulder offset, or out of
//! reach) the caller solves that sample alone, as before. The lanes' frames
//! stay in lanes ([`LaneSolutions::bodies`], [`LaneSolutions::tool`]), for
//! the joint rates of the samples taken (`kinematics::rates::ToolRates`).

use super::{square, unwrap_to, verified, Branch, NearSolution, SphericalWristIk};
use crate::all_finite;
use nalgebra::{Matrix3, SVector, Vector3};
use robodyn_core::lanes::F64x4;
use robodyn_core::{Real, Transform};

/// Four poses solved on one branch (see the module docs).
#[derive(Clone, Copy, Debug)]
pub(crate) struct LaneSolutions {
    /// per lane: joints 1-6 of the branch, each in `[-pi, pi]`
    q: [[f64; 6]; 4],
    /// per lane: the other shoulder's `q1`, the other elbow's `q2`, `q3`,
    /// the other wrist's `q4`, `q5`
    others: [[f64; 5]; 4],
    /// the world frames of the solutions, one per lane: bodies 1-6
    pub(crate) bodies: [Transform<F64x4>; 6],
    /// and the tool
    pub(crate) tool: Transform<F64x4>,
    /// the solutions' wrist centres (world frame)
    pub(crate) wrist_centre: Vector3<F64x4>,
    /// the target poses' rotations (world frame)
    pub(crate) target_rotation: Matrix3<F64x4>,
    /// per lane: verified, and solved without the previous sample
    usable: [bool; 4],
}

impl LaneSolutions {
    /// Before a solve writes them: no lane usable.
    pub(crate) const UNSOLVED: LaneSolutions = {
        let zero = F64x4(wide::f64x4::new([0.0; 4]));
        let origin = Vector3::new(zero, zero, zero);
        let frame = Transform {
            rotation: Matrix3::new(zero, zero, zero, zero, zero, zero, zero, zero, zero),
            translation: origin,
        };
        LaneSolutions {
            q: [[0.0; 6]; 4],
            others: [[0.0; 5]; 4],
            bodies: [frame; 6],
            tool: frame,
            wrist_centre: origin,
            target_rotation: frame.rotation,
            usable: [false; 4],
        }
    };
}

/// `(this branch's, the other's)` of a choice's pair (bit 0 first).
fn ours<X>([unflipped, flipped]: [X; 2], is_flipped: bool) -> (X, X) {
    if is_flipped {
        (flipped, unflipped)
    } else {
        (unflipped, flipped)
    }
}

/// Joint values of four lanes into each lane's row, from entry `first` on.
fn unpack_joints<const N: usize>(lanes: &[F64x4], rows: &mut [[f64; N]; 4], first: usize) {
    for (i, x) in lanes.iter().enumerate() {
        for (row, value) in rows.iter_mut().zip(x.to_array()) {
            if let Some(slot) = row.get_mut(first + i) {
                *slot = value;
            }
        }
    }
}

impl SphericalWristIk {
    /// `targets` (tool poses in the world) solved on `branch` in lanes,
    /// into `out` (in place, every field written: some 3 KB, four solutions' frames).
    pub(crate) fn solve_in_lanes(
        &self,
        targets: &[Transform<f64>; 4],
        branch: Branch,
        out: &mut LaneSolutions,
    ) {
        let g = &self.geometry;
        let k = F64x4::splat;
        let target = Transform {
            rotation: F64x4::pack(&targets.each_ref().map(|t| t.rotation)),
            translation: F64x4::pack(&targets.each_ref().map(|t| t.translation)),
        };
        // As `solve_near_frame`: body 6 in frame 0, the wrist centre in the
        // frame of axis 1.
        let constant = Transform::<F64x4>::constant;
        let t06 = constant(&self.base_inverse).then(&target).then(&constant(&self.tool_inverse));
        let p = constant(&g.first_inverse).apply(&t06.apply(&g.wrist_in_6.map(k)));

        // Joints taken from the previous sample (0 here) make a lane unusable.
        let kept = k(0.0);
        let setup = self.arm_setup_of(&p);
        let theta1 = self.theta1(&setup, kept);
        let (theta1, theta1_other) = ours(theta1, branch.shoulder_flipped);
        let elbows = self.elbows_of(&setup, branch.shoulder_flipped, theta1, kept);
        let (arm, arm_other) = ours(elbows.arms, branch.elbow_flipped);
        let arm = self.arm_pose(arm, &t06.rotation);
        let shared = self.wrist_shared(&arm.m);
        let start = self.wrist_start(&shared, branch.wrist_flipped, kept);
        let other_start = self.wrist_start(&shared, !branch.wrist_flipped, kept);
        let wrist = self.wrist_finish(&arm.m, &start);
        let (position, rotation) =
            self.check_of(&arm, &wrist, &target, &mut out.bodies, &mut out.tool);
        out.wrist_centre = self.wrist_centre_in(&out.bodies);
        out.target_rotation = target.rotation;
        let unusable = setup.inside_offset
            | setup.on_axis_1
            | elbows.out_of_reach
            | elbows.too_close
            | elbows.degenerate
            | shared.singular;

        let q1_other = super::wrap(theta1_other - k(g.offsets[0]));
        unpack_joints(&arm.q, &mut out.q, 0);
        unpack_joints(&wrist.q, &mut out.q, 3);
        let [_, q2_other, q3_other] = arm_other;
        let [q4_other, q5_other] = other_start.q;
        unpack_joints(&[q1_other, q2_other, q3_other, q4_other, q5_other], &mut out.others, 0);
        let usable = (verified((position, rotation)) & !unusable).to_array();
        for (usable, lane) in out.usable.iter_mut().zip(usable) {
            *usable = lane.to_bits() != 0;
        }
    }
}

impl LaneSolutions {
    /// Lane `lane`'s joints as the solution continuing `previous` (what
    /// [`SphericalWristIk::solve_near`] gives), or `None` where that cannot
    /// be shown (see the module docs): the caller solves that pose alone.
    /// The lane's frames are [`LaneSolutions::bodies`] and
    /// [`LaneSolutions::tool`], its wrist centre [`LaneSolutions::wrist_centre`].
    pub(crate) fn accepted(
        &self,
        lane: usize,
        previous: &SVector<f64, 6>,
    ) -> Option<SVector<f64, 6>> {
        let (Some(q), Some(others), Some(true)) =
            (self.q.get(lane), self.others.get(lane), self.usable.get(lane).copied())
        else {
            return None;
        };
        if !all_finite(previous.as_slice()) {
            return None;
        }
        // The partial sums of the pruned search, in its order, of the
        // joints unwrapped next to the previous sample's (the solution).
        let p = previous;
        let unwrapped = SVector::<f64, 6>::from(*q).zip_map(previous, unwrap_to);
        let step = |i: usize, x: f64| square(x - p[i]);
        let term = |i: usize, q: f64| step(i, unwrap_to(q, p[i]));
        let [u1, u2, u3, u4, u5, u6] = unwrapped.into();
        let d1 = step(0, u1);
        let d3 = d1 + step(1, u2) + step(2, u3);
        let d5 = d3 + step(3, u4) + step(4, u5);
        let distance = d5 + step(5, u6);
        let [q1_other, q2_other, q3_other, q4_other, q5_other] = *others;
        let other_shoulder = term(0, q1_other);
        let other_elbow = d1 + term(1, q2_other) + term(2, q3_other);
        let other_wrist = d3 + term(3, q4_other) + term(4, q5_other);
        let nearest = distance < other_shoulder && distance < other_elbow && distance < other_wrist;
        nearest.then_some(unwrapped)
    }

    /// [`LaneSolutions::accepted`] with the lane's frames and wrist centre,
    /// into `out` (untouched when `false`).
    pub(crate) fn accept(
        &self,
        lane: usize,
        previous: &SVector<f64, 6>,
        out: &mut NearSolution,
    ) -> bool {
        let Some(q) = self.accepted(lane, previous) else {
            return false;
        };
        out.q = q;
        for (frame, lanes) in out.frames.bodies.iter_mut().zip(&self.bodies) {
            *frame = lane_of(lanes, lane);
        }
        out.frames.tool = lane_of(&self.tool, lane);
        out.wrist_centre = self.wrist_centre.map(|x| x.lane(lane));
        true
    }
}

/// Lane `lane` of a frame.
fn lane_of(frame: &Transform<F64x4>, lane: usize) -> Transform<f64> {
    Transform {
        rotation: frame.rotation.map(|x| x.lane(lane)),
        translation: frame.translation.map(|x| x.lane(lane)),
    }
}
