//! A path followed under computed torque, one [`TrackingCase`] per load
//! (the [module documentation](super)).

use super::controller::Gains;
use super::loaded::LoadedDynamics;
use super::rk4::{rk4_step, Stage, State};
use super::{
    step_count, step_time, Divergence, DivergenceLimits, DivergenceReason, SimulationError,
};
use crate::analysis::{JointSample, Load, PathSampler, PathStatistics};
use crate::kinematics::ToolKinematics;
use nalgebra::{SVector, Vector3};
use robodyn_core::model::JointLimits;
use robodyn_core::Dynamics;

/// How well one joint followed its reference.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct JointTracking {
    /// largest `|q_ref - q|`, rad (m)
    pub max_error: f64,
    /// `sqrt(mean (q_ref - q)²)` over the step times, rad (m)
    pub rms_error: f64,
    /// largest `|qd_ref - qd|`, rad/s (m/s)
    pub max_velocity_error: f64,
    /// largest `|tau - tau_ref|`: the controller's torque against the
    /// inverse dynamics of the reference (what the path analysis gives), N·m (N)
    pub max_torque_difference: f64,
}

/// Running tracking statistics over the step times.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingStatistics<const N: usize> {
    samples: usize,
    joints: [JointTracking; N],
    /// `sum (q_ref - q)²` per joint
    error_squared: [f64; N],
}

impl<const N: usize> Default for TrackingStatistics<N> {
    fn default() -> Self {
        TrackingStatistics {
            samples: 0,
            joints: [JointTracking::default(); N],
            error_squared: [0.0; N],
        }
    }
}

impl<const N: usize> TrackingStatistics<N> {
    /// Adds one time: the position and rate errors and `tau - tau_ref`.
    pub fn push(
        &mut self,
        error: &SVector<f64, N>,
        velocity_error: &SVector<f64, N>,
        torque_difference: &SVector<f64, N>,
    ) {
        let values = error.iter().zip(velocity_error.iter()).zip(torque_difference.iter());
        for ((joint, squared), ((&e, &v), &d)) in
            self.joints.iter_mut().zip(self.error_squared.iter_mut()).zip(values)
        {
            joint.max_error = joint.max_error.max(libm::fabs(e));
            joint.max_velocity_error = joint.max_velocity_error.max(libm::fabs(v));
            joint.max_torque_difference = joint.max_torque_difference.max(libm::fabs(d));
            *squared += e * e;
        }
        self.samples += 1;
    }

    /// Number of times pushed.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// Every joint's statistics so far.
    pub fn joints(&self) -> [JointTracking; N] {
        let mut joints = self.joints;
        let count = self.samples.max(1) as f64;
        for (joint, squared) in joints.iter_mut().zip(&self.error_squared) {
            joint.rms_error = libm::sqrt(squared / count);
        }
        joints
    }
}

/// One load of a tracking run, its current state and what it gave so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingCase<const N: usize> {
    /// what the robot carries and what pushes on it
    pub load: Load,
    /// the simulated state at the latest time
    pub state: State<N>,
    /// the plant's acceleration at the latest time
    pub acceleration: SVector<f64, N>,
    /// the controller's torque at the latest time, N·m (N)
    pub torque: SVector<f64, N>,
    /// the inverse dynamics of the reference at the latest time, load
    /// included: the path analysis' torque there
    pub reference_torque: SVector<f64, N>,
    /// errors so far
    pub tracking: TrackingStatistics<N>,
    /// the simulated motion's statistics so far (`q`, `qd`, the plant's
    /// `qdd`, the controller's torque): peak and RMS torque, power, energy,
    /// limit violations, as a path analysis reports them
    pub statistics: PathStatistics<N>,
}

impl<const N: usize> TrackingCase<N> {
    /// `load` before the run, no limits checked.
    pub fn new(load: Load) -> Self {
        Self::with_limits(load, [JointLimits::default(); N])
    }

    /// `load` before the run, its statistics checking `limits`.
    pub fn with_limits(load: Load, limits: [JointLimits; N]) -> Self {
        TrackingCase {
            load,
            state: State::at_rest(SVector::zeros()),
            acceleration: SVector::zeros(),
            torque: SVector::zeros(),
            reference_torque: SVector::zeros(),
            tracking: TrackingStatistics::default(),
            statistics: PathStatistics::with_limits(limits),
        }
    }
}

/// One time of a tracking run, as the observer of [`Tracking::run`] sees
/// it, after every case took it in.
#[derive(Clone, Copy, Debug)]
pub struct TrackingPoint<'s, const N: usize> {
    /// 0 at the start, then the number of steps done
    pub index: usize,
    /// s
    pub t: f64,
    /// the reference at `t`
    pub reference: &'s JointSample<N>,
    /// the loads in the run's order, at `t`
    pub cases: &'s [TrackingCase<N>],
}

/// A tracking simulation (the [module documentation](super)): the robot's
/// dynamics and tool kinematics (for the loads), the gravity the payloads
/// feel, the gains, the step and the divergence limits.
#[derive(Clone, Copy, Debug)]
pub struct Tracking<'a, const N: usize, D: ?Sized, K: ?Sized> {
    /// the robot's dynamics, generated or generic
    pub dynamics: &'a D,
    /// its tool kinematics
    pub kinematics: &'a K,
    /// world-frame gravity, m/s² (the robot's)
    pub gravity_world: Vector3<f64>,
    /// the controller's gains
    pub gains: Gains<N>,
    /// the step asked for, s ([`step_count`] makes it divide the duration)
    pub step: f64,
    /// when to stop
    pub limits: DivergenceLimits,
}

impl<'a, const N: usize, D, K> Tracking<'a, N, D, K>
where
    D: Dynamics<N> + ?Sized,
    K: ToolKinematics<N> + ?Sized,
{
    /// Default gains, step ([`super::DEFAULT_STEP`]) and limits.
    pub fn new(dynamics: &'a D, kinematics: &'a K, gravity_world: Vector3<f64>) -> Self {
        Tracking {
            dynamics,
            kinematics,
            gravity_world,
            gains: Gains::default(),
            step: super::DEFAULT_STEP,
            limits: DivergenceLimits::DEFAULT,
        }
    }

    /// With these gains.
    pub fn with_gains(mut self, gains: Gains<N>) -> Self {
        self.gains = gains;
        self
    }

    /// With this step, s.
    pub fn with_step(mut self, step: f64) -> Self {
        self.step = step;
        self
    }

    fn model(&self, load: Load) -> LoadedDynamics<'a, D, K> {
        LoadedDynamics::new(self.dynamics, self.kinematics, load, self.gravity_world)
    }

    /// Follows `path` from its start state, every case (fresh, as
    /// [`TrackingCase::new`] makes them; each starts at the path's start)
    /// at once, calling `observe` at the start and after every step.
    /// Returns the number of steps. Stops at the first sample of the path
    /// that fails or the first divergence, with the time, load and joint.
    pub fn run<P, F>(
        &self,
        path: &mut P,
        cases: &mut [TrackingCase<N>],
        mut observe: F,
    ) -> Result<usize, SimulationError>
    where
        P: PathSampler<N> + ?Sized,
        F: FnMut(&TrackingPoint<'_, N>),
    {
        let duration = path.duration();
        let steps = step_count(duration, self.step)?;
        let (mut reference, _) = path.sample(0.0)?;
        for (load, case) in cases.iter_mut().enumerate() {
            case.state = State::new(reference.q, reference.qd);
            self.settle(case, load, &reference, 0.0)?;
        }
        observe(&TrackingPoint { index: 0, t: 0.0, reference: &reference, cases });
        for k in 0..steps {
            let t0 = step_time(duration, k, steps);
            let t1 = step_time(duration, k + 1, steps);
            let h = t1 - t0;
            let t_middle = t0 + 0.5 * h;
            let (middle, _) = path.sample(t_middle)?;
            let (end, _) = path.sample(t1)?;
            for (load, case) in cases.iter_mut().enumerate() {
                let model = self.model(case.load);
                let start = case.acceleration;
                case.state = rk4_step(&case.state, h, |stage, s| {
                    let (r, t) = match stage {
                        // the previous step's end, already evaluated
                        Stage::Start => return Ok(start),
                        Stage::Middle => (&middle, t_middle),
                        Stage::End => (&end, t1),
                    };
                    let command = self.gains.commanded_acceleration(r, s);
                    let a = model.drive(&s.q, &s.qd, &command).acceleration;
                    match a.iter().position(|x| !x.is_finite()) {
                        None => Ok(a),
                        Some(joint) => Err(Divergence {
                            t,
                            load,
                            joint,
                            reason: DivergenceReason::NonFiniteDynamics,
                        }),
                    }
                })?;
                self.check(&case.state, &end, t1, load)?;
                self.settle(case, load, &end, t1)?;
            }
            reference = end;
            observe(&TrackingPoint { index: k + 1, t: t1, reference: &reference, cases });
        }
        Ok(steps)
    }

    /// The state at `t` against the limits.
    fn check(
        &self,
        state: &State<N>,
        reference: &JointSample<N>,
        t: f64,
        load: usize,
    ) -> Result<(), Divergence> {
        let fail = |joint, reason| Divergence { t, load, joint, reason };
        if let Some(joint) = state.first_non_finite() {
            return Err(fail(joint, DivergenceReason::NonFiniteState));
        }
        // Finite from here on (the sampler checks the reference).
        let limits = &self.limits;
        for (joint, ((&q, &qd), &q_ref)) in
            state.q.iter().zip(state.qd.iter()).zip(reference.q.iter()).enumerate()
        {
            let error = q_ref - q;
            if libm::fabs(error) > limits.tracking_error {
                let limit = limits.tracking_error;
                return Err(fail(joint, DivergenceReason::TrackingError { error, limit }));
            }
            if libm::fabs(qd) > limits.speed {
                let limit = limits.speed;
                return Err(fail(joint, DivergenceReason::Speed { speed: qd, limit }));
            }
        }
        Ok(())
    }

    /// The controller and the plant at the case's state and `reference`
    /// (time `t`), the reference's own torque, and the statistics.
    fn settle(
        &self,
        case: &mut TrackingCase<N>,
        load: usize,
        reference: &JointSample<N>,
        t: f64,
    ) -> Result<(), Divergence> {
        let model = self.model(case.load);
        let s = case.state;
        let response = model.drive(&s.q, &s.qd, &self.gains.commanded_acceleration(reference, &s));
        let reference_torque = model.inverse_dynamics(&reference.q, &reference.qd, &reference.qdd);
        let values = response.torque.iter().zip(response.acceleration.iter());
        let bad = values.zip(reference_torque.iter()).position(|((tau, a), tau_ref)| {
            !(tau.is_finite() && a.is_finite() && tau_ref.is_finite())
        });
        let fail =
            |joint| Divergence { t, load, joint, reason: DivergenceReason::NonFiniteDynamics };
        if let Some(joint) = bad {
            return Err(fail(joint));
        }
        case.torque = response.torque;
        case.acceleration = response.acceleration;
        case.reference_torque = reference_torque;
        case.tracking.push(
            &(reference.q - s.q),
            &(reference.qd - s.qd),
            &(response.torque - reference_torque),
        );
        // Finite and in time order (checked above), so never rejected.
        case.statistics
            .push(t, &s.q, &s.qd, &response.acceleration, &response.torque)
            .map_err(|_| fail(0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::{JointPathSampler, PathAnalysis};
    use crate::kinematics::Kinematics;
    use crate::trajectory::{JointLine, ProfileSpec};
    use robodyn_core::NewtonEuler;
    use robodyn_testkit::robot;

    /// A joint move of the Puma 560 (its Coulomb friction off: see below),
    /// unloaded and with a payload: the error stays at the integrator's,
    /// the torques equal the path analysis' at every step time, and the run
    /// ends on the path's end.
    #[test]
    fn a_perfect_model_tracks_and_matches_the_analysis() {
        let mut file = robot("puma560");
        // Coulomb friction jumps at zero speed: where the reference comes
        // to rest (qd_ref = 0 exactly) the simulated joint's speed is a
        // rounding error of either sign, and the torque carries the full
        // Coulomb term that the analysis, at exactly zero, does not.
        for joint in &mut file.joints {
            joint.friction.coulomb = 0.0;
        }
        let generic = NewtonEuler::<6>::new(&file).expect("6 joints");
        let kinematics = Kinematics::<6>::from_robot(&file).expect("6 joints");
        let from = SVector::<f64, 6>::zeros();
        let to = SVector::<f64, 6>::new(1.0, 0.5, -1.0, 0.3, 0.6, -0.2);
        let line =
            JointLine::new(&from, &to, ProfileSpec::Quintic { duration: 1.0 }).expect("line");
        let g = Vector3::from(file.gravity);
        let sim = Tracking::new(&generic, &kinematics, g).with_step(0.002);
        let loads =
            [Load::NONE, Load::point_mass(3.0).with_tool_moment(Vector3::new(0.0, 0.0, 2.0))];
        let mut cases = loads.map(TrackingCase::new);
        let mut last_t = -1.0;
        let mut torques = [[SVector::<f64, 6>::zeros(); 501]; 2];
        let steps = sim
            .run(&mut JointPathSampler::new(&line, &kinematics), &mut cases, |p| {
                assert!(p.t > last_t);
                last_t = p.t;
                for (k, case) in p.cases.iter().enumerate() {
                    torques[k][p.index] = case.torque;
                }
            })
            .expect("runs");
        assert_eq!(steps, 500);
        assert_eq!(last_t, 1.0);
        // The analysis at the same times.
        let analysis = PathAnalysis::new(&generic, g).with_samples(501);
        let mut samples = 0;
        analysis
            .run(
                &mut JointPathSampler::new(&line, &kinematics),
                &mut loads.map(crate::analysis::LoadCase::new),
                |p| {
                    for (case, sim) in p.cases.iter().zip(&torques) {
                        let d = (case.torque - sim[p.index]).amax();
                        assert!(
                            d < 1e-6 * case.torque.amax().max(1.0),
                            "sample {}: {d:e}",
                            p.index
                        );
                    }
                    samples += 1;
                },
            )
            .expect("analysis");
        assert_eq!(samples, 501);
        for case in &cases {
            for j in case.tracking.joints() {
                // RK4's error is O(h^4): 3.8e-7 rad at h = 10 ms, so about
                // 6e-10 rad at 2 ms for the joint that travels 1 rad.
                assert!(j.max_error < 2e-9, "{j:?}");
                assert!(j.rms_error <= j.max_error);
                assert!(j.max_torque_difference < 1e-5, "{j:?}");
            }
            assert_eq!(case.tracking.samples(), 501);
            assert_eq!(case.statistics.samples(), 501);
        }
    }

    /// A step far beyond RK4's stability limit (h w = 20) diverges and says
    /// when and where, never a NaN.
    #[test]
    fn a_huge_step_diverges_with_time_and_joint() {
        let file = robot("puma560");
        let generic = NewtonEuler::<6>::new(&file).expect("6 joints");
        let kinematics = Kinematics::<6>::from_robot(&file).expect("6 joints");
        let from = SVector::<f64, 6>::zeros();
        let to = SVector::<f64, 6>::repeat(1.0);
        let line =
            JointLine::new(&from, &to, ProfileSpec::Quintic { duration: 20.0 }).expect("line");
        let sim = Tracking::new(&generic, &kinematics, Vector3::from(file.gravity)).with_step(1.0);
        let mut cases = [TrackingCase::new(Load::NONE)];
        let e = sim
            .run(&mut JointPathSampler::new(&line, &kinematics), &mut cases, |_| {})
            .expect_err("diverges");
        let SimulationError::Diverged(d) = e else { panic!("{e:?}") };
        assert!(d.t > 0.0 && d.t <= 20.0 && d.joint < 6, "{d:?}");
        assert!(
            matches!(
                d.reason,
                DivergenceReason::TrackingError { .. } | DivergenceReason::Speed { .. }
            ),
            "{d:?}"
        );
        let state = cases[0].state;
        // the stored state is the diverged one, finite
        assert_eq!(state.first_non_finite(), None, "{state:?}");
    }
}
