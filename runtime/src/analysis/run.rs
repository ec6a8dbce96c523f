//! The analysis loop: sample a path at evenly spaced times, the robot's
//! dynamics of four samples per pass ([`crate::batch`] on
//! [`F64x4`](robodyn_core::lanes::F64x4), bit-identical to one call each), each load's torques (`tau_robot - J^T w_load`,
//! [`super::load`]; four samples at once too where the sampler has them in
//! lanes, [`PathSampler::tool_lanes`]) and [`PathStatistics`] per load, with
//! an observer that sees every sample (for a recorder, a progress bar).

use super::load::{load_torques, load_torques_in_lanes, Load, ToolState};
use super::path::{rpy, JointSample, PathError, PathFailure, PathSampler, Sampled};
use super::stats::PathStatistics;
use crate::batch::Batch;
use nalgebra::{SVector, Vector3};
use robodyn_core::lanes::F64x4;
use robodyn_core::model::JointLimits;
use robodyn_core::{Dynamics, Real};

/// The samples of one SIMD pass of the dynamics.
pub(super) const LANES: usize = <F64x4 as Real>::LANES;

/// 2,001 samples, as the seed paper's scenario.
const DEFAULT_SAMPLES: usize = 2001;

/// How many loads of a run get their torques in lanes when the sampler has
/// its samples' tool states in lanes ([`PathSampler::tool_lanes`]); the rest
/// take one sample at a time. (Their torques stay on the stack: four
/// samples' each.)
const MAX_LOADS_IN_LANES: usize = 8;

/// One load of an analysis and what it gave so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadCase<const N: usize> {
    /// what the robot carries and what pushes on it
    pub load: Load,
    /// the statistics of the samples so far
    pub statistics: PathStatistics<N>,
    /// the joint torques of the latest sample, N·m (N)
    pub torque: SVector<f64, N>,
}

impl<const N: usize> LoadCase<N> {
    /// `load` before the first sample, no limits checked.
    pub fn new(load: Load) -> Self {
        Self::with_limits(load, [JointLimits::default(); N])
    }

    /// `load` before the first sample, checking `limits`.
    pub fn with_limits(load: Load, limits: [JointLimits; N]) -> Self {
        LoadCase { load, statistics: PathStatistics::with_limits(limits), torque: SVector::zeros() }
    }
}

/// One sample of an analysis run, as the observer of [`PathAnalysis::run`]
/// sees it, after every load's statistics took it in.
#[derive(Clone, Copy, Debug)]
pub struct PathPoint<'s, const N: usize> {
    /// 0-based sample number
    pub index: usize,
    /// the joint state
    pub sample: &'s JointSample<N>,
    /// the sample's kinematics (the tool's position, rotation, twist,
    /// acceleration, and the Jacobian)
    pub tool: &'s ToolState<N>,
    /// the loads in the analysis' order, this sample's torque and the
    /// statistics so far (this sample included): read
    /// `statistics.cumulative_energy()` for a time series
    pub cases: &'s [LoadCase<N>],
}

/// A whole path analysis: `samples` evenly spaced times over a path's
/// duration, each sample's joint state from a [`PathSampler`], the robot's
/// dynamics four samples per SIMD pass ([`crate::batch`]: the torques are
/// bit-identical to one `f64` call per sample), and each [`LoadCase`]'s
/// torques and statistics. `D` is the robot's dynamics on
/// [`F64x4`] lanes: the generated code and the generic solver both are.
#[derive(Clone, Copy, Debug)]
pub struct PathAnalysis<'d, D> {
    /// the robot's dynamics
    pub dynamics: &'d D,
    /// world-frame gravity the payloads feel, m/s² (the robot's, rotated to the world)
    pub gravity_world: Vector3<f64>,
    /// number of samples, first at `t = 0`, last at `t = T` (one sample: `t = 0` only)
    pub samples: usize,
}

impl<'d, D> PathAnalysis<'d, D> {
    /// The default sample count, 2,001.
    pub const DEFAULT_SAMPLES: usize = DEFAULT_SAMPLES;

    /// [`PathAnalysis::DEFAULT_SAMPLES`] samples.
    pub fn new(dynamics: &'d D, gravity_world: Vector3<f64>) -> Self {
        PathAnalysis { dynamics, gravity_world, samples: DEFAULT_SAMPLES }
    }

    /// With another sample count.
    pub fn with_samples(mut self, samples: usize) -> Self {
        self.samples = samples;
        self
    }

    /// The time of sample `k` over `duration`: `duration k / (samples - 1)`,
    /// the first exactly 0, the last exactly `duration`.
    pub fn sample_time(&self, duration: f64, k: usize) -> f64 {
        if self.samples <= 1 || k == 0 {
            0.0
        } else if k + 1 >= self.samples {
            duration
        } else {
            duration * k as f64 / (self.samples - 1) as f64
        }
    }

    /// [`PathAnalysis::run`] for `K` loads known at compile time, each
    /// checking `limits`: their statistics.
    pub fn statistics<const N: usize, const K: usize, P, F>(
        &self,
        path: &mut P,
        loads: [Load; K],
        limits: [JointLimits; N],
        observe: F,
    ) -> Result<[PathStatistics<N>; K], PathError>
    where
        D: Dynamics<N, F64x4>,
        P: PathSampler<N> + ?Sized,
        F: FnMut(&PathPoint<'_, N>),
    {
        let mut cases = loads.map(|load| LoadCase::with_limits(load, limits));
        self.run(path, &mut cases, observe)?;
        Ok(cases.map(|case| case.statistics))
    }

    /// Runs `path`, feeding every sample to each of `cases` (fresh, as
    /// [`LoadCase::new`] makes them) and then to `observe`. Stops at the
    /// first sample that fails, with its time, pose and reason: the
    /// sampler's (out of reach, singular, non-finite) or a non-finite
    /// torque (from a NaN in the model or a load).
    pub fn run<const N: usize, P, F>(
        &self,
        path: &mut P,
        cases: &mut [LoadCase<N>],
        mut observe: F,
    ) -> Result<(), PathError>
    where
        D: Dynamics<N, F64x4>,
        P: PathSampler<N> + ?Sized,
        F: FnMut(&PathPoint<'_, N>),
    {
        let duration = path.duration();
        self.run_range(path, cases, duration, 0, self.samples, &mut observe).map(|_| ())
    }

    /// [`PathAnalysis::run`] from sample `first` (a multiple of
    /// [`LANES`], so that the blocks are those of a whole run) up to `end`
    /// (not included): the joints of the last sample, if one was taken.
    pub(super) fn run_range<const N: usize, P, F>(
        &self,
        path: &mut P,
        cases: &mut [LoadCase<N>],
        duration: f64,
        mut first: usize,
        end: usize,
        observe: &mut F,
    ) -> Result<Option<SVector<f64, N>>, PathError>
    where
        D: Dynamics<N, F64x4>,
        P: PathSampler<N> + ?Sized,
        F: FnMut(&PathPoint<'_, N>),
    {
        // Blocks of one SIMD pass: the states of up to `LANES` samples, their
        // robot torques in one batched call (bit-identical to one call per
        // sample, `crate::batch`), then each sample in order through the
        // loads, the statistics and the observer. Each sampler result stays
        // in the slot it was written to (one is some 700 bytes, and
        // unpacking it into another slot was a copy per sample).
        let mut last = None;
        while first < end {
            let mut block: [Option<Sampled<N>>; LANES] = [None; LANES];
            let loads = cases.iter().map(|case| &case.load);
            let mut torques = BlockTorques::ZERO;
            self.sample_block(path, duration, (first, end), &mut block, loads, &mut torques);
            for (k, (sample, tool)) in taken(&block).enumerate() {
                let torque =
                    |index, load: &Load| torques.of(k, index, load, tool, &self.gravity_world);
                self.take(first + k, sample, tool, cases, torque, observe)?;
                last = Some(sample.q);
            }
            if let Some(e) = first_error(&block) {
                return Err(e);
            }
            first += LANES;
        }
        Ok(last)
    }

    /// The samples from `first` (up to [`LANES`] of them, before `end`)
    /// into `block`, and into `torques` (as [`BlockTorques::ZERO`] leaves
    /// it) their robot torques and the parts of `loads` computed in lanes.
    #[inline(always)]
    pub(super) fn sample_block<'l, const N: usize, P>(
        &self,
        path: &mut P,
        duration: f64,
        (first, end): (usize, usize),
        block: &mut [Option<Sampled<N>>; LANES],
        loads: impl Iterator<Item = &'l Load>,
        torques: &mut BlockTorques<N>,
    ) where
        D: Dynamics<N, F64x4>,
        P: PathSampler<N> + ?Sized,
    {
        let count = end.saturating_sub(first).min(LANES);
        let times: [f64; LANES] = core::array::from_fn(|k| self.sample_time(duration, first + k));
        path.sample_block(times.get(..count).unwrap_or(&times), block);
        // Empty slots (past the end, after a failure) compute a zero
        // state whose torque is dropped. (A loop: `array::from_fn` over
        // the slots was a tenth of the analysis in a profile.)
        let mut q = [SVector::<f64, N>::zeros(); LANES];
        let mut qd = q;
        let mut qdd = q;
        let states = q.iter_mut().zip(&mut qd).zip(&mut qdd);
        for (slot, ((q, qd), qdd)) in block.iter().zip(states) {
            if let Some(Ok((sample, _))) = slot {
                (*q, *qd, *qdd) = (sample.q, sample.qd, sample.qdd);
            }
        }
        Batch::<F64x4>::inverse_dynamics_of_equal_lengths(
            self.dynamics,
            &q,
            &qd,
            &qdd,
            &mut torques.robot,
        );
        // The loads' torques of the samples the sampler solved in lanes,
        // in lanes too (the first `MAX_LOADS_IN_LANES` loads), each lane
        // bit for bit `load_torques` of its sample.
        if let Some(lanes) = path.tool_lanes() {
            torques.lane_samples = lanes.samples.min(LANES);
            for (in_lanes, load) in torques.in_lanes.iter_mut().zip(loads) {
                if !load.is_none() {
                    let packed = load_torques_in_lanes(&lanes, load, &self.gravity_world);
                    F64x4::unpack(&packed, in_lanes);
                }
            }
        }
    }

    /// Sample `index` (`sample`, `tool`) through every case: its torque,
    /// `torque(load number, load)`, then its statistics; then `observe`.
    #[inline(always)]
    pub(super) fn take<const N: usize, F>(
        &self,
        index: usize,
        sample: &JointSample<N>,
        tool: &ToolState<N>,
        cases: &mut [LoadCase<N>],
        torque: impl Fn(usize, &Load) -> SVector<f64, N>,
        observe: &mut F,
    ) -> Result<(), PathError>
    where
        F: FnMut(&PathPoint<'_, N>),
    {
        let t = sample.t;
        for (load, case) in cases.iter_mut().enumerate() {
            case.torque = torque(load, &case.load);
            // The joint state is finite (the sampler checked it), so only
            // the torque can be rejected.
            let s = sample;
            case.statistics.push(t, &s.q, &s.qd, &s.qdd, &case.torque).map_err(|_| PathError {
                t,
                position: tool.motion.position,
                rpy: rpy(&tool.motion.rotation),
                reason: PathFailure::NonFiniteTorque { load },
            })?;
        }
        observe(&PathPoint { index, sample, tool, cases });
        Ok(())
    }
}

/// The samples of a block of [`LANES`] slots that the sampler gave, in
/// order, up to the first error or empty slot.
pub(super) fn taken<const N: usize>(
    block: &[Option<Sampled<N>>],
) -> impl Iterator<Item = &(JointSample<N>, ToolState<N>)> {
    block.iter().map_while(|slot| slot.as_ref()?.as_ref().ok())
}

/// The error of a block, if the sampler gave one.
pub(super) fn first_error<const N: usize>(block: &[Option<Sampled<N>>]) -> Option<PathError> {
    block.iter().find_map(|slot| slot.as_ref()?.as_ref().err()).copied()
}

/// What one block's joint torques are made of: each sample's robot torque
/// and, for the samples the sampler solved in lanes, the first
/// [`MAX_LOADS_IN_LANES`] loads' part (`-J^T w`). [`BlockTorques::of`]
/// adds the two, computing a load's part where the lanes do not have it.
pub(super) struct BlockTorques<const N: usize> {
    robot: [SVector<f64, N>; LANES],
    in_lanes: [[SVector<f64, N>; LANES]; MAX_LOADS_IN_LANES],
    /// how many samples, from the first, have their loads' part in `in_lanes`
    lane_samples: usize,
}

impl<const N: usize> BlockTorques<N> {
    /// Before a block: no torques, none from lanes.
    pub(super) const ZERO: Self = BlockTorques {
        robot: [SVector::from_array_storage(nalgebra::ArrayStorage([[0.0; N]])); LANES],
        in_lanes: [[SVector::from_array_storage(nalgebra::ArrayStorage([[0.0; N]])); LANES];
            MAX_LOADS_IN_LANES],
        lane_samples: 0,
    };

    /// The joint torque of the block's sample `k` (its tool state `tool`)
    /// with load number `index`, `load`: the robot's plus the load's part,
    /// from lanes where the sampler gave them.
    #[inline(always)]
    pub(super) fn of(
        &self,
        k: usize,
        index: usize,
        load: &Load,
        tool: &ToolState<N>,
        gravity_world: &Vector3<f64>,
    ) -> SVector<f64, N> {
        let mut torque = self.robot.get(k).copied().unwrap_or_else(SVector::zeros);
        if !load.is_none() {
            let from_lanes = self.in_lanes.get(index).and_then(|torques| torques.get(k));
            torque += match from_lanes {
                Some(lanes) if k < self.lane_samples => *lanes,
                _ => load_torques(tool, load, gravity_world),
            };
        }
        torque
    }
}
