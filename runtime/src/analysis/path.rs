//! Joint states along a path, one sample at a time ([`PathSampler`]):
//! inverse kinematics and joint rates for a Cartesian line
//! ([`LineSampler`]), direct evaluation for a joint-space trajectory
//! ([`JointPathSampler`]), each with the tool's kinematics for the loads.

use super::load::{ToolLanes, ToolMotion, ToolState};
use crate::kinematics::inverse::{LaneSolutions, NearSolution};
use crate::kinematics::{
    IkError, SingularityMeasures, SphericalWristIk, ToolKinematics, ToolRates,
};
use crate::trajectory::{CartesianLine, CartesianSample, JointTrajectory};
use core::fmt;
use nalgebra::{Rotation3, SVector, Vector3, Vector6};
use robodyn_core::lanes::F64x4;
use robodyn_core::{Real, Transform};

/// The joint state at one time of a path. (Unlike
/// [`crate::trajectory::JointSample`] it carries its time and no jerk.)
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointSample<const N: usize> {
    /// s
    pub t: f64,
    /// rad (m)
    pub q: SVector<f64, N>,
    /// rad/s (m/s)
    pub qd: SVector<f64, N>,
    /// rad/s² (m/s²)
    pub qdd: SVector<f64, N>,
}

/// Why a path sample failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathFailure {
    /// inverse kinematics or the joint-rate solve: unreachable pose,
    /// singular configuration, non-finite input
    Kinematics(IkError),
    /// the dynamics gave a non-finite torque (a NaN or infinity in the model
    /// or in a load)
    NonFiniteTorque {
        /// index of the load in the analysis
        load: usize,
    },
}

impl fmt::Display for PathFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PathFailure::Kinematics(e) => write!(f, "{e}"),
            PathFailure::NonFiniteTorque { load } => write!(
                f,
                "non-finite joint torque with load {load} (NaN or infinity in the model or the \
                 load)"
            ),
        }
    }
}

/// A path sample that failed: when, where the tool was to be, and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathError {
    /// the sample time, s
    pub t: f64,
    /// the tool position asked for (world frame, m)
    pub position: Vector3<f64>,
    /// the tool orientation asked for (world frame) as roll, pitch, yaw,
    /// rad (`R = Rz(yaw) Ry(pitch) Rx(roll)`)
    pub rpy: [f64; 3],
    /// why
    pub reason: PathFailure,
}

impl PathError {
    /// The kinematic error, if that is the reason.
    pub fn ik_error(&self) -> Option<IkError> {
        match self.reason {
            PathFailure::Kinematics(e) => Some(e),
            PathFailure::NonFiniteTorque { .. } => None,
        }
    }

    /// How far (m) the pose is out of reach, if that is the reason
    /// ([`IkError::unreachable_by`]).
    pub fn unreachable_by(&self) -> Option<f64> {
        self.ik_error().and_then(|e| e.unreachable_by())
    }

    /// The tool orientation asked for, as a rotation matrix.
    pub fn rotation(&self) -> Rotation3<f64> {
        Rotation3::from_euler_angles(self.rpy[0], self.rpy[1], self.rpy[2])
    }
}

/// Roll, pitch, yaw of a rotation, rad (nalgebra's `euler_angles`, the
/// inverse of `Rotation3::from_euler_angles`).
pub fn rpy(rotation: &Rotation3<f64>) -> [f64; 3] {
    let (r, p, y) = rotation.euler_angles();
    [r, p, y]
}

impl fmt::Display for PathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // No "-0.0" for values that print as zero.
        let tidy = |x: f64| if libm::round(x * 10.0) == 0.0 { 0.0 } else { x };
        let p = (self.position * 1e3).map(tidy);
        let [r, pitch, y] = self.rpy.map(|a| tidy(a.to_degrees()));
        write!(
            f,
            "at t = {:.3} s, tool pose ({:.1}, {:.1}, {:.1}) mm, rpy ({:.1}, {:.1}, {:.1}) deg: {}",
            self.t, p.x, p.y, p.z, r, pitch, y, self.reason
        )
    }
}

#[cfg(feature = "std")]
impl std::error::Error for PathError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.reason {
            PathFailure::Kinematics(e) => Some(e),
            PathFailure::NonFiniteTorque { .. } => None,
        }
    }
}

/// The joint state at time `t` (clamped into the line's `[0, T]`; the
/// sample keeps `t` as given) of a Cartesian line: the pose by
/// [`SphericalWristIk::solve_near`] from `previous_q` (the previous sample,
/// or a start configuration that picks the branch), then
/// `qd = J^-1 xd` and `qdd = J^-1 (xdd - Jd qd)` from the line's own
/// velocity and acceleration (not by differencing samples).
///
/// Errors name the time, the pose and the reason: out of reach, a singular
/// configuration ([`SphericalWristIk::singularity`], checked before the
/// solve), a non-finite input.
pub fn sample_cartesian(
    line: &CartesianLine,
    ik: &SphericalWristIk,
    t: f64,
    previous_q: &SVector<f64, 6>,
) -> Result<JointSample<6>, PathError> {
    sample_cartesian_with_tool(line, ik, t, previous_q).map(|(sample, _)| sample)
}

/// As [`sample_cartesian`], also returning the sample's [`ToolState`] for
/// the load torques: the Jacobian at `q`, and the tool's rotation, twist and
/// acceleration *as the line commands them* (which `q, qd, qdd` reproduce to
/// rounding: `J qd = xd`, `J qdd + Jd qd = xdd`), so no further forward
/// kinematics is needed. For many samples, [`CartesianSampler`] saves
/// re-reading the arm's base and tool.
pub fn sample_cartesian_with_tool(
    line: &CartesianLine,
    ik: &SphericalWristIk,
    t: f64,
    previous_q: &SVector<f64, 6>,
) -> Result<(JointSample<6>, ToolState<6>), PathError> {
    CartesianSampler::new(ik).sample(line, t, previous_q)
}

/// [`sample_cartesian_with_tool`] for many samples of one arm.
///
/// Per sample: one inverse-kinematics solve ([`SphericalWristIk::solve_near`]:
/// the branch continuing the previous sample, verified by one forward
/// kinematics, whose world frames give `J`), the closed-form singularity
/// check, both solves by `J`'s block structure at the wrist centre (two
/// 3 x 3 inverses, `kinematics::rates`), and `Jd qd` by a recursion over
/// those frames (no second pass).
#[derive(Clone, Copy, Debug)]
pub struct CartesianSampler<'a> {
    ik: &'a SphericalWristIk,
}

impl<'a> CartesianSampler<'a> {
    /// For the arm `ik` solves.
    pub fn new(ik: &'a SphericalWristIk) -> Self {
        CartesianSampler { ik }
    }

    /// The joint state and tool state at `t`, continuing `previous_q` (see
    /// [`sample_cartesian`] and [`sample_cartesian_with_tool`]).
    pub fn sample(
        &self,
        line: &CartesianLine,
        t: f64,
        previous_q: &SVector<f64, 6>,
    ) -> Result<(JointSample<6>, ToolState<6>), PathError> {
        self.sample_after(line, t, previous_q, &mut None)
    }

    /// As [`CartesianSampler::sample`], continuing a previous *sample* of the
    /// path whose singularity measures are in `measures`: also an error
    /// ([`IkError::BranchChange`]) when the arm changed branch since
    /// then. On success `measures` holds this sample's, for the next one.
    /// (`None`: no previous sample, `previous_q` only picks the branch.)
    pub fn sample_after(
        &self,
        line: &CartesianLine,
        t: f64,
        previous_q: &SVector<f64, 6>,
        measures: &mut Option<SingularityMeasures>,
    ) -> Result<(JointSample<6>, ToolState<6>), PathError> {
        let solve =
            |target: &Transform<f64>, previous: &SVector<f64, 6>, out: &mut NearSolution| {
                self.ik.solve_near_frame(target, previous, out)
            };
        self.sample_solving(t, &line.sample(t), previous_q, measures, solve)
    }

    /// [`CartesianSampler::sample_after`] for the line's sample `c` at `t`,
    /// its inverse kinematics by `solve` (which must give
    /// [`SphericalWristIk::solve_near`]'s solution, or its error).
    fn sample_solving(
        &self,
        t: f64,
        c: &CartesianSample,
        previous_q: &SVector<f64, 6>,
        measures: &mut Option<SingularityMeasures>,
        solve: impl FnOnce(&Transform<f64>, &SVector<f64, 6>, &mut NearSolution) -> Result<(), IkError>,
    ) -> Sampled<6> {
        if !t.is_finite() {
            return Err(failure(t, c, IkError::NonFinite));
        }
        let mut solution = NearSolution::UNSOLVED;
        solve(&tool_target(c), previous_q, &mut solution).map_err(|e| failure(t, c, e))?;
        let now = self.checked(t, c, &solution.q, measures.as_ref())?;
        let (xd, xdd) = twists(c);
        let frames = &solution.frames;
        let bodies = self.ik.kinematics().bodies();
        let rates =
            ToolRates::of(bodies, &frames.bodies, &frames.tool, &solution.wrist_centre, &xd, &xdd);
        let sampled = sampled(t, c, solution.q, &rates, frames.tool.translation, (xd, xdd));
        if sampled.is_ok() {
            *measures = Some(now);
        }
        sampled
    }

    /// The singularity checks of joints `q` at `t`, after a sample whose
    /// measures are `before`: this sample's measures, or the error.
    fn checked(
        &self,
        t: f64,
        c: &CartesianSample,
        q: &SVector<f64, 6>,
        before: Option<&SingularityMeasures>,
    ) -> Result<SingularityMeasures, PathError> {
        // Closed form: for this structure J is singular exactly at these.
        let now = self.ik.measures(q);
        if let Some(e) = self.ik.singularity_of(&now) {
            return Err(failure(t, c, e));
        }
        // And between two samples, wherever they fall.
        if let Some(e) = before.and_then(|before| self.ik.branch_change(before, &now)) {
            return Err(failure(t, c, e));
        }
        Ok(now)
    }
}

/// The error of the line's sample `c` at `t`.
pub(super) fn failure(t: f64, c: &CartesianSample, e: IkError) -> PathError {
    PathError { t, position: c.position, rpy: rpy(&c.rotation), reason: PathFailure::Kinematics(e) }
}

/// The tool's twist `xd` and acceleration `xdd` (`[linear; angular]`,
/// world frame, at the tool point) that a line's sample commands.
pub(super) fn twists(c: &CartesianSample) -> (Vector6<f64>, Vector6<f64>) {
    let v = &c.velocity;
    let w = &c.angular_velocity;
    let a = &c.acceleration;
    let wd = &c.angular_acceleration;
    (Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z), Vector6::new(a.x, a.y, a.z, wd.x, wd.y, wd.z))
}

/// The sample of joints `q` at `t` with their rates, the tool where the
/// joints put it (`position`: the commanded pose to within the inverse
/// kinematics' check) and the rest of the tool's motion as the line
/// commands it (`(twist, acceleration)`: [`twists`] of `c`); an error where
/// the rates have no solution.
pub(super) fn sampled(
    t: f64,
    c: &CartesianSample,
    q: SVector<f64, 6>,
    rates: &ToolRates<f64>,
    position: Vector3<f64>,
    twists: (Vector6<f64>, Vector6<f64>),
) -> Sampled<6> {
    let mut slot = None;
    write_sampled(&mut slot, t, c, q, rates, position, twists);
    // (`write_sampled` always writes the slot.)
    slot.unwrap_or_else(|| Err(failure(t, c, IkError::NonFinite)))
}

/// [`sampled`] written into `slot`, where the caller keeps it; whether it
/// is a sample, not an error.
///
/// Field by field, into the slot's own sample: a sample built elsewhere and
/// moved in, or built whole in the slot, was one more `memcpy` of its 640
/// bytes, from a temporary. The patterns name every field, so a field
/// added to a sample's types fails to compile here rather than keeping
/// [`EMPTY_SAMPLE`]'s zero.
#[inline(always)]
fn write_sampled(
    slot: &mut Option<Sampled<6>>,
    t: f64,
    c: &CartesianSample,
    q: SVector<f64, 6>,
    rates: &ToolRates<f64>,
    position: Vector3<f64>,
    (twist, acceleration): (Vector6<f64>, Vector6<f64>),
) -> bool {
    if !rates.solved {
        let singular =
            IkError::SingularJacobian { smallest_singular_value: 0.0, condition: f64::INFINITY };
        *slot = Some(Err(failure(t, c, singular)));
        return false;
    }
    if !matches!(slot, Some(Ok(_))) {
        *slot = Some(Ok(EMPTY_SAMPLE));
    }
    if let Some(Ok((sample, tool))) = slot {
        let JointSample { t: at, q: joints, qd, qdd } = sample;
        let ToolState { jacobian, motion } = tool;
        let ToolMotion {
            position: at_position,
            rotation,
            twist: tool_twist,
            acceleration: tool_acceleration,
        } = motion;
        (*at, *joints, *qd, *qdd) = (t, q, rates.qd, rates.qdd);
        *jacobian = rates.jacobian;
        (*at_position, *rotation) = (position, c.rotation);
        (*tool_twist, *tool_acceleration) = (twist, acceleration);
    }
    true
}

/// What [`write_sampled`] puts in an empty slot before it writes each field.
const EMPTY_SAMPLE: (JointSample<6>, ToolState<6>) = {
    const ZERO6: SVector<f64, 6> = SVector::from_array_storage(nalgebra::ArrayStorage([[0.0; 6]]));
    const ZERO3: Vector3<f64> = Vector3::new(0.0, 0.0, 0.0);
    let zero_rotation = nalgebra::Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    (
        JointSample { t: 0.0, q: ZERO6, qd: ZERO6, qdd: ZERO6 },
        ToolState {
            jacobian: nalgebra::SMatrix::from_array_storage(nalgebra::ArrayStorage([[0.0; 6]; 6])),
            motion: ToolMotion {
                position: ZERO3,
                rotation: Rotation3::from_matrix_unchecked(zero_rotation),
                twist: ZERO6,
                acceleration: ZERO6,
            },
        },
    )
};

/// The tool frame a line's sample asks the inverse kinematics for.
fn tool_target(c: &CartesianSample) -> Transform<f64> {
    Transform { rotation: *c.rotation.matrix(), translation: c.position }
}

/// A path the analysis samples: the joint state and the tool's kinematics
/// at each time, asked for in increasing time order (a sampler may continue
/// from its previous sample, as the inverse kinematics of a line does).
pub trait PathSampler<const N: usize> {
    /// `T`, s: the samples run from 0 to `T`.
    fn duration(&self) -> f64;
    /// The joint state and tool state at `t`, or why there is none.
    fn sample(&mut self, t: f64) -> Sampled<N>;
    /// The samples at `times` (increasing) into `out`, in order: what
    /// [`PathSampler::sample`] gives for each, up to the first error (the
    /// slots after it are left as they are). The analysis asks for a block
    /// of samples at a time ([`PathAnalysis::run`]), so that a sampler can
    /// compute several at once, as [`LineSampler`] solves its inverse
    /// kinematics in SIMD lanes.
    ///
    /// [`PathAnalysis::run`]: super::PathAnalysis::run
    fn sample_block(&mut self, times: &[f64], out: &mut [Option<Sampled<N>>]) {
        sample_each(self, times, out);
    }

    /// The tool states, in lanes, of the first samples that the latest
    /// [`PathSampler::sample_block`] wrote, if the sampler computed them
    /// in lanes (as [`LineSampler`] does): the analysis then computes the
    /// loads' torques of those samples in lanes as well. Each lane must be
    /// its sample's [`ToolState`], bit for bit. `None` (the default): the
    /// loads take one sample at a time.
    fn tool_lanes(&self) -> Option<ToolLanes<'_, N>> {
        None
    }
}

/// A [`PathSampler`] whose copies can sample later parts of a path on
/// other threads ([`PathAnalysis::run_parallel`]): what it gives next
/// depends only on the joints of its latest sample, so a copy that took a
/// sample with the same joints, however it got there, continues bit for
/// bit as the original would. [`LineSampler`] continues its latest
/// sample's branch and turn; a [`JointPathSampler`] keeps nothing.
///
/// [`PathAnalysis::run_parallel`]: super::PathAnalysis::run_parallel
pub trait ResumableSampler<const N: usize>: PathSampler<N> + Clone + Send {}

/// [`PathSampler::sample_block`] by one [`PathSampler::sample`] a time.
fn sample_each<const N: usize, P: PathSampler<N> + ?Sized>(
    sampler: &mut P,
    times: &[f64],
    out: &mut [Option<Sampled<N>>],
) {
    for (t, slot) in times.iter().zip(out.iter_mut()) {
        if slot.insert(sampler.sample(*t)).is_err() {
            break;
        }
    }
}

/// A path sample: the joint state and tool state, or why there is none.
pub type Sampled<const N: usize> = Result<(JointSample<N>, ToolState<N>), PathError>;

/// A Cartesian line through closed-form inverse kinematics
/// ([`CartesianSampler`]), each sample continuing the previous one from a
/// start configuration that picks the branch (shoulder, elbow, wrist).
///
/// A sample on a singular configuration is an error, and so is a sample
/// whose branch is not the previous sample's ([`IkError::BranchChange`]):
/// the path crossed a singularity between the two, or the joints jumped to
/// another branch, so the verdict does not depend on whether a sample falls
/// near the singular point.
#[derive(Clone, Copy, Debug)]
pub struct LineSampler<'a> {
    sampler: CartesianSampler<'a>,
    line: &'a CartesianLine,
    previous: SVector<f64, 6>,
    /// the previous sample's singularity measures (`None` before the first:
    /// `start` only picks the branch)
    previous_measures: Option<SingularityMeasures>,
    /// where each block's lane solve writes (some 3 KB, every field
    /// rewritten by each solve: kept rather than cleared per block)
    lanes: LaneSolutions,
    /// the joint rates and Jacobian of the latest block solved in lanes,
    /// and the twists and accelerations the line commands there: with
    /// `lanes`, the loads' view of those samples ([`PathSampler::tool_lanes`])
    rates: ToolRates<F64x4>,
    commanded: (Vector6<F64x4>, Vector6<F64x4>),
    /// how many samples of the latest block those lanes hold
    lane_samples: usize,
}

impl<'a> LineSampler<'a> {
    /// `line` for the arm `ik` solves, from the branch nearest to `start`.
    pub fn new(line: &'a CartesianLine, ik: &'a SphericalWristIk, start: &SVector<f64, 6>) -> Self {
        LineSampler {
            sampler: CartesianSampler::new(ik),
            line,
            previous: *start,
            previous_measures: None,
            lanes: LaneSolutions::UNSOLVED,
            rates: ToolRates::UNSOLVED,
            commanded: (Vector6::zeros(), Vector6::zeros()),
            lane_samples: 0,
        }
    }
}

impl PathSampler<6> for LineSampler<'_> {
    fn duration(&self) -> f64 {
        self.line.duration()
    }

    /// Up to four samples with their inverse kinematics in `F64x4` lanes,
    /// on the previous sample's branch (`kinematics/inverse/lanes.rs`):
    /// each lane that is provably [`SphericalWristIk::solve_near`]'s
    /// solution is taken, any other sample is solved alone. The samples
    /// taken in order from the first, up to one solved alone or failing a
    /// singularity check, get their joint rates and Jacobian in lanes too,
    /// from the lanes' frames. The same samples as one
    /// [`PathSampler::sample`] each, bit for bit.
    fn sample_block(&mut self, times: &[f64], out: &mut [Option<Sampled<6>>]) {
        const LANES: usize = 4;
        self.lane_samples = 0;
        // Before the first sample there is no branch to continue; one
        // sample, or more than a pass, go one at a time.
        let (Some(measures), Some(last), 2..=LANES) =
            (self.previous_measures, times.last(), times.len())
        else {
            return sample_each(self, times, out);
        };
        let poses: [CartesianSample; LANES] =
            core::array::from_fn(|k| self.line.sample(*times.get(k).unwrap_or(last)));
        let targets = poses.each_ref().map(tool_target);
        let sampler = self.sampler;
        let ik = sampler.ik;
        let lanes = &mut self.lanes;
        ik.solve_in_lanes(&targets, measures.branch(), lanes);
        let lanes = &*lanes;

        // The samples whose joints the lanes give, in order, up to the first
        // that needs a solve of its own or fails a singularity check: their
        // rates, too, come from the lanes.
        let mut joints = [(SVector::zeros(), measures); LANES];
        let (mut previous, mut before) = (self.previous, measures);
        let mut taken = 0;
        let mut failed = None;
        for (lane, ((t, c), slot)) in times.iter().zip(&poses).zip(&mut joints).enumerate() {
            let Some(q) = lanes.accepted(lane, &previous).filter(|_| t.is_finite()) else {
                break;
            };
            match sampler.checked(*t, c, &q, Some(&before)) {
                Ok(now) => (previous, before) = (q, now),
                Err(e) => {
                    failed = Some(e);
                    break;
                }
            }
            *slot = (q, before);
            taken += 1;
        }
        if taken > 0 {
            let commanded = poses.each_ref().map(twists);
            // Kept in the sampler, with the rates, for the loads' view of
            // these samples (`tool_lanes`).
            self.commanded = (
                F64x4::pack(&commanded.map(|(xd, _)| xd)),
                F64x4::pack(&commanded.map(|(_, xdd)| xdd)),
            );
            self.rates = ToolRates::of(
                ik.kinematics().bodies(),
                &lanes.bodies,
                &lanes.tool,
                &lanes.wrist_centre,
                &self.commanded.0,
                &self.commanded.1,
            );
            let rates = self.rates.lanes();
            let positions = lanes.tool.translation.map(|x| x.to_array());
            let lane_samples = times.iter().zip(&poses).zip(&commanded);
            let lane_results = joints.iter().zip(&rates);
            let each = lane_samples.zip(lane_results).take(taken).enumerate();
            for (lane, (((t, c), twists), ((q, now), rates))) in each {
                let position = positions.map(|x| x.get(lane).copied().unwrap_or(0.0));
                let Some(slot) = out.get_mut(lane) else { return };
                if !write_sampled(slot, *t, c, *q, rates, position, *twists) {
                    return;
                }
                (self.previous, self.previous_measures) = (*q, Some(*now));
                self.lane_samples = lane + 1;
            }
        }
        if let Some(e) = failed {
            if let Some(slot) = out.get_mut(taken) {
                *slot = Some(Err(e));
            }
            return;
        }
        // The rest one sample at a time, each lane still taken where it can
        // be shown to be the solve's answer.
        let rest = times.iter().zip(out.iter_mut()).zip(&poses).enumerate().skip(taken);
        for (lane, ((t, slot), c)) in rest {
            let solve =
                |target: &Transform<f64>, previous: &SVector<f64, 6>, out: &mut NearSolution| {
                    if lanes.accept(lane, previous, out) {
                        Ok(())
                    } else {
                        ik.solve_near_frame(target, previous, out)
                    }
                };
            // Written straight into its slot (a sample is some 700 bytes).
            let sampled = slot.insert(sampler.sample_solving(
                *t,
                c,
                &self.previous,
                &mut self.previous_measures,
                solve,
            ));
            match sampled {
                Ok((sample, _)) => self.previous = sample.q,
                Err(_) => break,
            }
        }
    }

    /// The samples of the latest block whose joint rates came from lanes:
    /// the lanes' Jacobian, and the rotation, twist and acceleration the
    /// line commands (as in each sample's `ToolState`).
    fn tool_lanes(&self) -> Option<ToolLanes<'_, 6>> {
        (self.lane_samples > 0).then_some(ToolLanes {
            jacobian: &self.rates.jacobian,
            rotation: &self.lanes.target_rotation,
            twist: &self.commanded.0,
            acceleration: &self.commanded.1,
            samples: self.lane_samples,
        })
    }

    fn sample(&mut self, t: f64) -> Sampled<6> {
        // The result as it came (no unpacking and repacking: a copy of some
        // 600 bytes per sample).
        let sampled =
            self.sampler.sample_after(self.line, t, &self.previous, &mut self.previous_measures);
        if let Ok((sample, _)) = &sampled {
            self.previous = sample.q;
        }
        sampled
    }
}

// Its state is the latest sample's joints and their singularity measures
// (a function of the joints, `SphericalWristIk::measures`); the rest is
// rewritten by each block.
impl ResumableSampler<6> for LineSampler<'_> {}

/// A joint-space trajectory ([`JointTrajectory`]: a [`JointQuintic`],
/// a [`JointLine`]) with the tool kinematics ([`ToolKinematics`]: generated
/// code, or the generic [`Kinematics`]) for the tool's motion.
///
/// [`JointQuintic`]: crate::trajectory::JointQuintic
/// [`JointLine`]: crate::trajectory::JointLine
/// [`Kinematics`]: crate::kinematics::Kinematics
#[derive(Debug)]
pub struct JointPathSampler<'a, P: ?Sized, K: ?Sized> {
    path: &'a P,
    kinematics: &'a K,
}

// By hand: derived, they would ask `P` and `K` to be `Clone`, not only the
// references.
impl<P: ?Sized, K: ?Sized> Clone for JointPathSampler<'_, P, K> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<P: ?Sized, K: ?Sized> Copy for JointPathSampler<'_, P, K> {}

impl<'a, P: ?Sized, K: ?Sized> JointPathSampler<'a, P, K> {
    /// `path` on the robot whose tool `kinematics` gives.
    pub fn new(path: &'a P, kinematics: &'a K) -> Self {
        JointPathSampler { path, kinematics }
    }
}

impl<const N: usize, P, K> PathSampler<N> for JointPathSampler<'_, P, K>
where
    P: JointTrajectory<N> + ?Sized,
    K: ToolKinematics<N> + ?Sized,
{
    fn duration(&self) -> f64 {
        self.path.duration()
    }

    /// Never an error: a joint trajectory is defined everywhere.
    fn sample(&mut self, t: f64) -> Result<(JointSample<N>, ToolState<N>), PathError> {
        let s = sample_joint(self.path, t);
        Ok((s, ToolState::new(self.kinematics, &s.q, &s.qd, &s.qdd)))
    }
}

impl<const N: usize, P, K> ResumableSampler<N> for JointPathSampler<'_, P, K>
where
    P: JointTrajectory<N> + Sync + ?Sized,
    K: ToolKinematics<N> + Sync + ?Sized,
{
}

/// The joint state of a joint-space trajectory at `t` (clamped into its
/// `[0, T]`; the sample keeps `t` as given).
pub fn sample_joint<const N: usize, P: JointTrajectory<N> + ?Sized>(
    path: &P,
    t: f64,
) -> JointSample<N> {
    let s = path.state(t);
    JointSample { t, q: s.q, qd: s.qd, qdd: s.qdd }
}
