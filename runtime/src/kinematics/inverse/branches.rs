//! The closed-form branch solver: joints 1-3 (shoulder and elbow branches),
//! joints 4-6 (wrist branches), the forward-kinematics check of each
//! solution, and the pruned search of [`SphericalWristIk::solve_near`].

use super::number::IkNumber;
use super::{square, unwrap_to, verified, wrap, NearSolution, SphericalWristIk};
use super::{REACH_TOL, WRIST_SINGULAR};
use crate::kinematics::error::IkError;
use crate::kinematics::forward::WorldFrames;
use core::f64::consts::PI;
use nalgebra::{Matrix3, SVector, Vector3};
use robodyn_core::frames::{rx_rz, Step};
use robodyn_core::Transform;

/// What the four arm branches of one wrist centre share (the `inverse` module docs).
pub(super) struct ArmSetup<T: IkNumber> {
    /// `atan2(py, px)` of the wrist centre in the frame of axis 1
    azimuth: T,
    /// `|X|`
    x_abs: T,
    /// `Y`
    y: T,
    /// the wrist centre's height above the shoulder, in the arm's plane
    z: T,
    /// `px² + py²`
    rho2: T,
    /// the wrist centre is on axis 1: joint 1 is free
    pub(super) on_axis_1: T::Mask,
    /// `X² < 0`: the wrist centre is inside the shoulder offset (`X` is
    /// taken as 0; by more than rounding it is an error)
    pub(super) inside_offset: T::Mask,
}

/// The two elbow branches of a shoulder branch, and how far it reaches.
pub(super) struct Elbows<T: IkNumber> {
    /// joints 1-3 of the two elbow branches
    pub(super) arms: [[T; 3]; 2],
    /// the shoulder (axis 2) to the wrist centre, m
    distance: T,
    /// beyond the reach, by more than rounding
    pub(super) out_of_reach: T::Mask,
    /// within the inner reach, by more than rounding
    pub(super) too_close: T::Mask,
    /// the wrist centre on axis 2, or on axis 3's circle about it: joint 2
    /// is free (kept)
    pub(super) degenerate: T::Mask,
}

/// An arm solution, its body steps 1-3 and the wrist rotation it leaves.
pub(super) struct ArmPose<T: IkNumber> {
    pub(super) q: [T; 3],
    steps: [Step<T>; 3],
    /// `M = Rz(t4) Rx(a5) Rz(t5) Rx(a6) Rz(t6)`
    pub(super) m: Matrix3<T>,
}

/// What the two wrist branches of an arm solution share.
pub(super) struct WristShared<T: IkNumber> {
    /// axes 4 and 6 aligned: `q4` is kept
    pub(super) singular: T::Mask,
    /// `|theta5|` (`theta5` at the singularity, on both branches)
    theta5_abs: T,
    /// `theta4` of the two branches (0 at the singularity)
    theta4: [T; 2],
}

/// Joints 4-5 of one wrist branch.
#[derive(Clone, Copy)]
pub(super) struct WristStart<T> {
    theta4: T,
    theta5: T,
    /// `q4`, `q5`
    pub(super) q: [T; 2],
}

/// Joints 4-6 of one wrist branch, with the trigonometry of `theta4`, `theta5`.
#[derive(Clone, Copy)]
pub(super) struct Wrist<T> {
    /// `q4`, `q5`, `q6`
    pub(super) q: [T; 3],
    /// `(cos, sin)` of `theta4`, `theta5`
    pub(super) trig: [(T, T); 2],
    pub(super) theta6: T,
}

impl SphericalWristIk {
    /// Writes into `out` the verified solution nearest to `previous` (see
    /// [`SphericalWristIk::solve_near`]); `false` if no branch gives one
    /// (`out` then holds nothing of use). Candidates are ranked by
    /// `(squared distance, branch index)`; the partial sums of the squared
    /// distance over joints 1, 1-3 and 1-5 are lower bounds of a branch's,
    /// so a shoulder, arm or wrist branch whose partial sum does not beat the
    /// best so far is not solved further.
    ///
    /// The first candidate's check writes its frames straight into `out`
    /// (along a path it is the only one): a solution is some 750 bytes, and
    /// moving it through `Option`s and `Result`s cost more than the check.
    pub(super) fn nearest(
        &self,
        p: &Vector3<f64>,
        r06: &Matrix3<f64>,
        target: &Transform<f64>,
        previous: &SVector<f64, 6>,
        out: &mut NearSolution,
    ) -> bool {
        let g = &self.geometry;
        let hint = Some(previous);
        let Ok(setup) = self.arm_setup(p) else { return false };
        let term = |i: usize, q: f64| square(unwrap_to(q, previous[i]) - previous[i]);
        // `(distance, index)` of the solution in `out`.
        let mut best: Option<(f64, usize)> = None;
        let better = |d: f64, index: usize, best: &Option<(f64, usize)>| match best {
            None => true,
            Some((bd, bi)) => d < *bd || (d == *bd && index < *bi),
        };

        let theta1 = self.theta1(&setup, previous[0]);
        let d1 = both(theta1, |t| term(0, wrap(t - g.offsets[0])));
        for (s, d1, theta1) in nearest_first(d1, theta1) {
            if !better(d1, 4 * s, &best) {
                continue;
            }
            let Ok(arms) = self.elbows(&setup, s == 1, theta1, hint) else { continue };
            let d3 = both(arms, |a| d1 + term(1, a[1]) + term(2, a[2]));
            for (e, d3, arm) in nearest_first(d3, arms) {
                let arm_index = 2 * s + e;
                if !better(d3, 2 * arm_index, &best) {
                    continue;
                }
                let arm = self.arm_pose(arm, r06);
                let shared = self.wrist_shared(&arm.m);
                let kept_q4 = previous[3];
                let starts = both([false, true], |w| self.wrist_start(&shared, w, kept_q4));
                let d5 = both(starts, |w| d3 + term(3, w.q[0]) + term(4, w.q[1]));
                for (w, d5, start) in nearest_first(d5, starts) {
                    let index = 2 * arm_index + w;
                    if !better(d5, index, &best) {
                        continue;
                    }
                    let wrist = self.wrist_finish(&arm.m, &start);
                    let distance = d5 + term(5, wrist.q[2]);
                    if !better(distance, index, &best) {
                        continue;
                    }
                    let error = if best.is_none() {
                        self.check(&arm, &wrist, target, &mut out.frames)
                    } else {
                        // `out` holds the best so far: check elsewhere.
                        let mut frames = WorldFrames::IDENTITY;
                        let error = self.check(&arm, &wrist, target, &mut frames);
                        if verified(error) {
                            out.frames = frames;
                        }
                        error
                    };
                    if verified(error) {
                        let [q1, q2, q3] = arm.q;
                        let [q4, q5, q6] = wrist.q;
                        out.q = SVector::<f64, 6>::new(q1, q2, q3, q4, q5, q6)
                            .zip_map(previous, unwrap_to);
                        best = Some((distance, index));
                    }
                }
            }
        }
        if best.is_some() {
            out.wrist_centre = self.wrist_centre_in(&out.frames.bodies);
        }
        best.is_some()
    }

    /// What the arm branches share for a wrist centre `p` in the frame of
    /// axis 1; an error when it is inside the shoulder offset.
    fn arm_setup(&self, p: &Vector3<f64>) -> Result<ArmSetup<f64>, IkError> {
        let g = &self.geometry;
        let setup = self.arm_setup_of(p);
        if setup.inside_offset {
            let rho = libm::sqrt(setup.rho2);
            let offset = libm::fabs(g.height);
            if offset - rho > REACH_TOL * g.scale {
                return Err(IkError::InsideShoulderOffset { distance: rho, offset });
            }
        }
        Ok(setup)
    }

    /// [`Self::arm_setup`] on any number, what is wrong as masks.
    pub(super) fn arm_setup_of<T: IkNumber>(&self, p: &Vector3<T>) -> ArmSetup<T> {
        let g = &self.geometry;
        let k = T::constant;
        let y = -g.s2 * g.height;
        let rho2 = p.x * p.x + p.y * p.y;
        let x2 = rho2 - k(y * y);
        let inside_offset = x2.lt(T::zero());
        let on_axis_1 = rho2.le(k(square(REACH_TOL * g.scale)));
        ArmSetup {
            azimuth: T::choose(on_axis_1, T::zero, || p.y.atan2(p.x)),
            x_abs: T::choose(inside_offset, T::zero, || x2).sqrt(),
            y: k(y),
            z: k(g.s2) * (p.z - k(g.d1)),
            rho2,
            on_axis_1,
            inside_offset,
        }
    }

    /// `theta1` (joint 1 plus its offset) of the two shoulder branches;
    /// `kept_q1` (the hint's, or 0) where joint 1 is free.
    pub(super) fn theta1<T: IkNumber>(&self, s: &ArmSetup<T>, kept_q1: T) -> [T; 2] {
        let kept = || kept_q1 + T::constant(self.geometry.offsets[0]);
        // X = -|X| on the flipped branch: one `atan2` for both.
        let a = s.y.atan2(s.x_abs);
        [
            T::choose(s.on_axis_1, kept, || s.azimuth - a),
            T::choose(s.on_axis_1, kept, || s.azimuth - reflected(a, s.y)),
        ]
    }

    /// Joints 1-3 of the two elbow branches of a shoulder branch (`theta1`
    /// from [`Self::theta1`]), or why it does not reach.
    fn elbows(
        &self,
        s: &ArmSetup<f64>,
        flipped: bool,
        theta1: f64,
        hint: Option<&SVector<f64, 6>>,
    ) -> Result<[[f64; 3]; 2], IkError> {
        let g = &self.geometry;
        let elbows = self.elbows_of(s, flipped, theta1, hint.map_or(0.0, |h| h[1]));
        let (distance, reach) = (elbows.distance, self.reach());
        if elbows.out_of_reach {
            return Err(IkError::OutOfReach { distance, reach });
        }
        if elbows.too_close {
            let inner_reach = libm::fabs(libm::fabs(g.a3) - g.forearm);
            return Err(IkError::TooClose { distance, inner_reach });
        }
        Ok(elbows.arms)
    }

    /// [`Self::elbows`] on any number, what is wrong as masks; `kept_q2`
    /// (the hint's, or 0) where joint 2 is free.
    pub(super) fn elbows_of<T: IkNumber>(
        &self,
        s: &ArmSetup<T>,
        flipped: bool,
        theta1: T,
        kept_q2: T,
    ) -> Elbows<T> {
        let g = &self.geometry;
        let k = T::constant;
        let [offset1, offset2, offset3, ..] = g.offsets.map(k);
        let x = if flipped { -s.x_abs } else { s.x_abs };
        let px = x - k(g.a2);
        let distance = px.hypot(s.z);
        let inner = libm::fabs(libm::fabs(g.a3) - g.forearm);
        let tol = REACH_TOL * g.scale;
        let cos_beta = ((distance * distance - k(g.a3 * g.a3) - k(g.forearm * g.forearm))
            / k(2.0 * g.a3 * g.forearm))
        .clamp_to(-1.0, 1.0);
        let sin_squared = T::one() - cos_beta * cos_beta;
        let sin_beta = T::choose(sin_squared.lt(T::zero()), T::zero, || sin_squared).sqrt();
        // The flipped elbow has `-sin_beta`, so `-beta` and `-across`
        // (`atan2` is odd in its first argument).
        let beta = sin_beta.atan2(cos_beta);
        let along = k(g.a3) + k(g.forearm) * cos_beta;
        let across = k(g.c3 * g.forearm) * sin_beta;
        let degenerate = distance.le(k(tol)) | (along * along + across * across).le(k(tol * tol));
        let kept = || kept_q2 + offset2;
        let elevation = s.z.atan2(px);
        let lean = across.atan2(along);
        let theta2 = T::choose(degenerate, kept, || elevation - lean);
        let theta2_flipped = T::choose(degenerate, kept, || elevation + lean);
        let q1 = wrap(theta1 - offset1);
        let q3 = |beta: T| wrap(beta - k(g.phi) - offset3);
        Elbows {
            arms: [
                [q1, wrap(theta2 - offset2), q3(beta)],
                [q1, wrap(theta2_flipped - offset2), q3(-beta)],
            ],
            distance,
            out_of_reach: k(tol).lt(distance - k(self.reach())),
            too_close: k(tol).lt(k(inner) - distance),
            degenerate,
        }
    }

    /// Joints 1-3 for a wrist centre `p` in the frame of axis 1, by
    /// `2 shoulder + elbow`; the error of the branch closest to reaching.
    pub(super) fn solve_arm(
        &self,
        p: &Vector3<f64>,
        hint: Option<&SVector<f64, 6>>,
    ) -> Result<[Option<[f64; 3]>; 4], IkError> {
        let setup = self.arm_setup(p)?;
        let theta1 = self.theta1(&setup, hint.map_or(0.0, |h| h[0]));
        let mut out = [[None; 2]; 2];
        let mut error: Option<IkError> = None;
        for ((shoulder_flipped, theta1), out) in [false, true].into_iter().zip(theta1).zip(&mut out)
        {
            match self.elbows(&setup, shoulder_flipped, theta1, hint) {
                Ok([up, down]) => *out = [Some(up), Some(down)],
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
        let [[up, down], [up_flipped, down_flipped]] = out;
        let out = [up, down, up_flipped, down_flipped];
        match error {
            Some(e) if out.iter().all(Option::is_none) => Err(e),
            _ => Ok(out),
        }
    }

    /// The body steps of an arm solution and the wrist rotation `M` it
    /// leaves for the rotation `r06` of body 6 in frame 0.
    pub(super) fn arm_pose<T: IkNumber>(&self, q: [T; 3], r06: &Matrix3<T>) -> ArmPose<T> {
        let [b1, b2, b3, ..] = &self.kin.bodies;
        let [q1, q2, q3] = q;
        let steps = [Step::new(b1, q1), Step::new(b2, q2), Step::new(b3, q3)];
        let r03 = steps[0].rotation() * steps[1].rotation() * steps[2].rotation();
        let m = self.geometry.fixed4_transpose.map(T::constant) * r03.transpose() * r06;
        ArmPose { q, steps, m }
    }

    /// What the wrist branches of `M` share: `M = Rz(t4) Rx(a5) Rz(t5) Rx(a6) Rz(t6)`.
    pub(super) fn wrist_shared<T: IkNumber>(&self, m: &Matrix3<T>) -> WristShared<T> {
        let [.., dh5, dh6] = &self.geometry.table;
        let (c5, s5) = (dh5.cos_alpha, dh5.sin_alpha);
        let (c6, s6) = (dh6.cos_alpha, dh6.sin_alpha);
        let k = T::constant;
        let (mx, my, mz) = (m[(0, 2)], m[(1, 2)], m[(2, 2)]);
        let m_xy = mx.hypot(my);
        let cos5 = ((k(c5 * c6) - mz) / k(s5 * s6)).clamp_to(-1.0, 1.0);
        let singular = m_xy.lt(k(WRIST_SINGULAR));
        let sin5_abs = m_xy / k(libm::fabs(s6));
        // `Rx(a5) Rz(t5) Rx(a6) z = (ux, uy, .)`; the flipped wrist has `-sin5`,
        // so `-theta5` and `-ux`. (At the singularity `theta4` is not used.)
        let (ux, uy) = (k(s6) * sin5_abs, k(-c5 * s6) * cos5 - k(s5 * c6));
        let azimuth = my.atan2(mx);
        let lean = uy.atan2(ux);
        let regular = |theta4: T| T::choose(singular, T::zero, || theta4);
        WristShared {
            singular,
            theta5_abs: T::choose(singular, T::zero, || sin5_abs).atan2(cos5),
            theta4: [regular(azimuth - lean), regular(azimuth - reflected(lean, uy))],
        }
    }

    /// Joints 4 and 5 of one wrist branch. At the singularity `q4` is
    /// `kept_q4` (the hint's, or 0).
    pub(super) fn wrist_start<T: IkNumber>(
        &self,
        w: &WristShared<T>,
        flipped: bool,
        kept_q4: T,
    ) -> WristStart<T> {
        let [.., offset4, offset5, _] = self.geometry.offsets;
        let (offset4, offset5) = (T::constant(offset4), T::constant(offset5));
        let [theta4, theta4_flipped] = w.theta4;
        let theta4 = T::choose(
            w.singular,
            || kept_q4 + offset4,
            || if flipped { theta4_flipped } else { theta4 },
        );
        let theta5 = if flipped {
            T::choose(w.singular, || w.theta5_abs, || -w.theta5_abs)
        } else {
            w.theta5_abs
        };
        let q4 = T::choose(w.singular, || kept_q4, || wrap(theta4 - offset4));
        WristStart { theta4, theta5, q: [q4, wrap(theta5 - offset5)] }
    }

    /// Joint 6 of a wrist branch: what `Rz(t4) Rx(a5) Rz(t5) Rx(a6)` leaves
    /// of `M` (so `theta6` takes up the rounding of `theta4` near the
    /// singularity).
    pub(super) fn wrist_finish<T: IkNumber>(
        &self,
        m: &Matrix3<T>,
        start: &WristStart<T>,
    ) -> Wrist<T> {
        let (s4, c4) = start.theta4.sincos();
        let (st5, ct5) = start.theta5.sincos();
        let [.., dh5, dh6] = &self.geometry.table;
        let k = T::constant;
        let (c5, s5) = (k(dh5.cos_alpha), k(dh5.sin_alpha));
        let (c6, s6) = (k(dh6.cos_alpha), k(dh6.sin_alpha));
        let (one, zero) = (T::one(), T::zero());
        let partial = rx_rz(one, zero, c4, s4) * rx_rz(c5, s5, ct5, st5) * rx_rz(c6, s6, one, zero);
        // Rz(t6): the first column of `partial^T M`.
        let first = m.column(0);
        let cos6 = partial.column(0).dot(&first);
        let sin6 = partial.column(1).dot(&first);
        let theta6 = sin6.atan2(cos6);
        Wrist {
            q: [start.q[0], start.q[1], wrap(theta6 - k(self.geometry.offsets[5]))],
            trig: [(c4, s4), (ct5, st5)],
            theta6,
        }
    }

    /// Forward kinematics of a solution from the trigonometry the solve
    /// computed (only `theta6`'s is new): the world frames of the bodies and
    /// of the tool, written into `frames`, and the position error (m) and
    /// largest rotation-matrix entry error against `target` (infinite if not
    /// finite).
    pub(super) fn check(
        &self,
        arm: &ArmPose<f64>,
        wrist: &Wrist<f64>,
        target: &Transform<f64>,
        frames: &mut WorldFrames<6>,
    ) -> (f64, f64) {
        let (position, rotation) =
            self.check_of(arm, wrist, target, &mut frames.bodies, &mut frames.tool);
        if position.is_finite() && rotation.is_finite() {
            (position, rotation)
        } else {
            (f64::INFINITY, f64::INFINITY)
        }
    }

    /// [`Self::check`] on any number, the frames written into `bodies` and
    /// `tool`, the errors as they come (NaN for a NaN frame).
    pub(super) fn check_of<T: IkNumber>(
        &self,
        arm: &ArmPose<T>,
        wrist: &Wrist<T>,
        target: &Transform<T>,
        bodies: &mut [Transform<T>; 6],
        tool: &mut Transform<T>,
    ) -> (T, T) {
        let [.., b4, b5, b6] = &self.kin.bodies;
        let [(c4, s4), (c5, s5)] = wrist.trig;
        let (s6, c6) = wrist.theta6.sincos();
        let wrist_steps =
            [Step::revolute(b4, s4, c4), Step::revolute(b5, s5, c5), Step::revolute(b6, s6, c6)];
        // Each frame built where it is kept, from the one before: on lanes a
        // frame is 384 bytes, and a running frame copied into its slot was a
        // `memcpy` call per body (callgrind).
        let base = Transform::constant(&self.kin.base);
        let mut parent = &base;
        for (frame, step) in bodies.iter_mut().zip(arm.steps.iter().chain(&wrist_steps)) {
            *frame = parent.then_step(step);
            parent = frame;
        }
        *tool = parent.then(&Transform::constant(&self.kin.tool));
        // `norm` and `amax` as nalgebra computes them on `f64`: the sum of
        // squares in order, the largest `|entry|` (NaN entries skipped).
        let d = tool.translation - target.translation;
        let position = (d.x * d.x + d.y * d.y + d.z * d.z).sqrt();
        let rotation = (tool.rotation - target.rotation).iter().fold(T::zero(), |largest, e| {
            let e = e.abs();
            T::choose(largest.lt(e), || e, || largest)
        });
        (position, rotation)
    }
}

/// `[f(a), f(b)]`: `[T; 2]::map`, which is left as a call here (callgrind).
#[inline(always)]
fn both<T, U>([a, b]: [T; 2], mut f: impl FnMut(T) -> U) -> [U; 2] {
    [f(a), f(b)]
}

/// The two branches of a choice, each with its bit and partial distance,
/// nearest first (the branch with bit 0 on a tie).
fn nearest_first<T>(distances: [f64; 2], branches: [T; 2]) -> [(usize, f64, T); 2] {
    let [d0, d1] = distances;
    let [b0, b1] = branches;
    if d1 < d0 {
        [(1, d1, b1), (0, d0, b0)]
    } else {
        [(0, d0, b0), (1, d1, b1)]
    }
}

/// `atan2(y, -x)` from `a = atan2(y, x)`: `±pi - a` with the sign of `y`
/// (signed zeros included; for `x < 0`, `y = ±0` it gives `+0` for `±0`).
fn reflected<T: IkNumber>(a: T, y: T) -> T {
    T::constant(PI).copysign(y) - a
}
