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
pub(super) struct ArmPose {
    pub(super) q: [f64; 3],
    steps: [Step<f64>; 3],
    /// `M = Rz(t4) Rx(a5) Rz(t5) Rx(a6) Rz(t6)`
    pub(super) m: Matrix3<f64>,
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

        let theta1 = self.theta1(&setup, hint);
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
            out.wrist_centre = self.wrist_centre_of(&out.frames);
        }
        best.is_some()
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
    pub(super) fn solve_arm(
        &self,
        p: &Vector3<f64>,
        hint: Option<&SVector<f64, 6>>,
    ) -> Result<[Option<[f64; 3]>; 4], IkError> {
        let setup = self.arm_setup(p)?;
        let theta1 = self.theta1(&setup, hint);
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
    pub(super) fn arm_pose(&self, q: [f64; 3], r06: &Matrix3<f64>) -> ArmPose {
        let [b1, b2, b3, ..] = &self.kin.bodies;
        let [q1, q2, q3] = q;
        let steps = [Step::new(b1, q1), Step::new(b2, q2), Step::new(b3, q3)];
        let r03 = steps[0].rotation() * steps[1].rotation() * steps[2].rotation();
        let m = self.geometry.fixed4_transpose * r03.transpose() * r06;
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
        arm: &ArmPose,
        wrist: &Wrist<f64>,
        target: &Transform<f64>,
        frames: &mut WorldFrames<6>,
    ) -> (f64, f64) {
        let [.., b4, b5, b6] = &self.kin.bodies;
        let [step1, step2, step3] = arm.steps;
        let [(c4, s4), (c5, s5)] = wrist.trig;
        let (s6, c6) = libm::sincos(wrist.theta6);
        let steps = [
            step1,
            step2,
            step3,
            Step::revolute(b4, s4, c4),
            Step::revolute(b5, s5, c5),
            Step::revolute(b6, s6, c6),
        ];
        let mut current = self.kin.base;
        for (frame, step) in frames.bodies.iter_mut().zip(&steps) {
            current = current.then_step(step);
            *frame = current;
        }
        let tool = current.then(&self.kin.tool);
        frames.tool = tool;
        let position = (tool.translation - target.translation).norm();
        let rotation = (tool.rotation - target.rotation).amax();
        if position.is_finite() && rotation.is_finite() {
            (position, rotation)
        } else {
            (f64::INFINITY, f64::INFINITY)
        }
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
