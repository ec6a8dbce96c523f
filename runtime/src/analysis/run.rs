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
        // Blocks of one SIMD pass: the states of up to `LANES` samples, their
        // robot torques in one batched call (bit-identical to one call per
        // sample, `crate::batch`), then each sample in order through the
        // loads, the statistics and the observer.
        const LANES: usize = <F64x4 as Real>::LANES;
        // Each sampler result stays in the slot it was written to (one is
        // some 700 bytes, and unpacking it into another slot was a copy per
        // sample).
        let mut first = 0;
        while first < self.samples {
            let mut block: [Option<Sampled<N>>; LANES] = [None; LANES];
            let count = (self.samples - first).min(LANES);
            let times: [f64; LANES] =
                core::array::from_fn(|k| self.sample_time(duration, first + k));
            path.sample_block(times.get(..count).unwrap_or(&times), &mut block);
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
            let mut robot = [SVector::<f64, N>::zeros(); LANES];
            Batch::<F64x4>::inverse_dynamics_of_equal_lengths(
                self.dynamics,
                &q,
                &qd,
                &qdd,
                &mut robot,
            );
            // The loads' torques of the samples the sampler solved in lanes,
            // in lanes too (the first `MAX_LOADS_IN_LANES` loads), each lane
            // bit for bit `load_torques` of its sample.
            let mut in_lanes = [[SVector::<f64, N>::zeros(); LANES]; MAX_LOADS_IN_LANES];
            let tool_lanes = path.tool_lanes();
            let lane_samples = tool_lanes.map_or(0, |lanes| lanes.samples.min(LANES));
            if let Some(lanes) = tool_lanes {
                for (torques, case) in in_lanes.iter_mut().zip(cases.iter()) {
                    if !case.load.is_none() {
                        let packed = load_torques_in_lanes(&lanes, &case.load, &self.gravity_world);
                        F64x4::unpack(&packed, torques);
                    }
                }
            }
            let samples = block.iter().map_while(|slot| slot.as_ref()?.as_ref().ok());
            for (k, ((sample, tool), robot)) in samples.zip(&robot).enumerate() {
                let index = first + k;
                let t = sample.t;
                for (load, case) in cases.iter_mut().enumerate() {
                    case.torque = *robot;
                    if !case.load.is_none() {
                        let from_lanes = in_lanes.get(load).and_then(|torques| torques.get(k));
                        case.torque += match from_lanes {
                            Some(torque) if k < lane_samples => *torque,
                            _ => load_torques(tool, &case.load, &self.gravity_world),
                        };
                    }
                    // The joint state is finite (the sampler checked it), so
                    // only the torque can be rejected.
                    let s = sample;
                    case.statistics.push(t, &s.q, &s.qd, &s.qdd, &case.torque).map_err(|_| {
                        PathError {
                            t,
                            position: tool.motion.position,
                            rpy: rpy(&tool.motion.rotation),
                            reason: PathFailure::NonFiniteTorque { load },
                        }
                    })?;
                }
                observe(&PathPoint { index, sample, tool, cases });
            }
            if let Some(Some(Err(e))) = block.iter().find(|slot| matches!(slot, Some(Err(_)))) {
                return Err(*e);
            }
            first += LANES;
        }
        Ok(())
    }
}
