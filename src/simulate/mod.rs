//! `robodyn simulate [SCENARIO.yaml] [--json] [--out DIR]`: a scenario's
//! path run as a simulation, and `robodyn simulate --free ROBOT.yaml
//! --duration T`: a robot falling freely.
//!
//! A scenario (read by `analyze`'s reader, its `simulation` section giving
//! the step and the gains) runs under each of its loads: the robot, from
//! the path's start state, is driven by the computed-torque controller of
//! [`robodyn::simulation`] with the loaded model as its own (a perfect
//! model) and integrated by RK4 at the fixed step, with the same dynamics
//! `analyze` runs (generated for a bundled robot). The report gives each
//! joint's tracking error and the controller's torques next to `analyze`'s
//! table for the same scenario.
//!
//! A free motion starts at rest (at `--start`, default all zero) with zero
//! torque and friction off, and reports the drift of kinetic plus potential
//! energy.
//!
//! This module reads the input, drives the runtime's simulation through
//! `analyze`'s dispatch and reports; the simulation itself is
//! [`robodyn::simulation`].

pub mod output;
pub mod report;

use crate::analyze::dispatch::{self, DynamicsJob, Failure, PathJob, RunDynamics};
use crate::analyze::progress::Progress;
use crate::analyze::scenario::{Pos, Scenario};
use crate::analyze::{self, bundled, output::slugs, robot_file, Solver};
use output::{FreeRecorder, TrackingRecorder};
use robodyn::analysis::{JointStatistics, LimitViolation, Load, PathSampler};
use robodyn::kinematics::ToolKinematics;
use robodyn::loader::yaml::first_joint_value_error;
use robodyn::model::JointLimits;
use robodyn::nalgebra::{SVector, Vector3};
use robodyn::readable::Readable;
use robodyn::simulation::{
    step_count, DivergenceLimits, DivergenceReason, EnergyDrift, FreeMotion, Gains, JointTracking,
    SimulationError, State, Tracking, TrackingCase, DEFAULT_STEP, MAX_STEPS,
};
use robodyn::{JointType, Robot};
use std::path::{Path, PathBuf};

/// RK4's stability limit on the negative real axis, `h w` (about 2.785):
/// above it the controller's error modes grow.
const RK4_STABILITY: f64 = 2.78;

/// What one load gave.
#[derive(Clone, Debug)]
pub struct TrackedLoad {
    pub tracking: Vec<JointTracking>,
    /// of the simulated motion and the controller's torques
    pub statistics: Vec<JointStatistics>,
    pub violations: Vec<LimitViolation>,
}

/// What a tracking run gave.
#[derive(Clone, Debug)]
pub struct TrackingResult {
    pub steps: usize,
    /// the step taken, s (the duration divided by `steps`)
    pub step: f64,
    pub loads: Vec<TrackedLoad>,
}

/// The tracking loop as a job for [`dispatch::with_path`].
struct TrackingJob<'a> {
    loads: &'a [Load],
    limits: &'a [JointLimits],
    gravity_world: Vector3<f64>,
    natural_frequency: f64,
    damping: f64,
    step: f64,
    recorder: Option<&'a mut TrackingRecorder>,
    progress: &'a mut Progress,
}

impl PathJob for TrackingJob<'_> {
    type Output = TrackingResult;

    fn run<const N: usize, D: RunDynamics<N>, K: ToolKinematics<N>, P: PathSampler<N>>(
        self,
        dynamics: &D,
        kinematics: &K,
        path: &mut P,
    ) -> Result<TrackingResult, Failure> {
        let mut limits = [JointLimits::default(); N];
        for (l, given) in limits.iter_mut().zip(self.limits) {
            *l = *given;
        }
        let mut cases: Vec<TrackingCase<N>> =
            self.loads.iter().map(|load| TrackingCase::with_limits(*load, limits)).collect();
        let tracking = Tracking::new(dynamics, kinematics, self.gravity_world)
            .with_gains(Gains::from_natural_frequency(self.natural_frequency, self.damping))
            .with_step(self.step);
        let mut recorder = self.recorder;
        let progress = self.progress;
        // The first write error; the rest of the run is not written.
        let mut output_error: Option<String> = None;
        let steps = tracking.run(path, &mut cases, |point| {
            if let (Some(rec), None) = (recorder.as_deref_mut(), &output_error) {
                output_error = rec.point(point).err();
            }
            progress.tick(point.index + 1);
        })?;
        progress.finish();
        if let Some(e) = output_error {
            return Err(Failure::Output(e));
        }
        Ok(TrackingResult {
            steps,
            step: path.duration() / steps as f64,
            loads: cases
                .iter()
                .map(|c| TrackedLoad {
                    tracking: c.tracking.joints().to_vec(),
                    statistics: c.statistics.joints().to_vec(),
                    violations: c.statistics.violations().collect(),
                })
                .collect(),
        })
    }
}

/// Where a problem with the simulation settings is reported: the `step`
/// value, else the `simulation` mapping, else `fallback`.
fn simulation_pos(s: &Scenario, fallback: Pos) -> Pos {
    s.simulation.step_pos.or(s.simulation.pos).unwrap_or(fallback)
}

/// The rad/m (or rad/s, m/s) unit of joint `j`.
fn unit_of(
    robot: &Robot,
    joint: usize,
    revolute: &'static str,
    prismatic: &'static str,
) -> &'static str {
    match robot.joints.get(joint).map(|j| j.joint_type) {
        Some(JointType::Prismatic) => prismatic,
        _ => revolute,
    }
}

/// ` 2 (shoulder)`.
fn joint_name(robot: &Robot, joint: usize) -> String {
    match robot.joint_names.get(joint) {
        Some(name) => format!("{} ({name})", joint + 1),
        None => format!("{}", joint + 1),
    }
}

/// The divergence as a sentence after "diverged".
fn divergence_text(robot: &Robot, d: &robodyn::simulation::Divergence) -> String {
    let what = match d.reason {
        DivergenceReason::NonFiniteState => "its position or rate is no longer finite".to_owned(),
        // NaN spreads to every joint from the one that makes M singular:
        // name that one when M(0) shows it.
        DivergenceReason::NonFiniteDynamics => {
            let defect = robodyn::DynamicNewtonEuler::new(robot).mass_matrix_defect();
            match defect.and_then(|d| Some((d.joint()?, d.what_the_joint_does()))) {
                Some((joint, what)) => format!(
                    "its torque or acceleration is not finite: the mass matrix is singular \
                     (at q = 0 joint {} {what})",
                    joint_name(robot, joint)
                ),
                None => {
                    "its torque or acceleration is not finite (a singular mass matrix?)".to_owned()
                }
            }
        }
        DivergenceReason::TrackingError { error, limit } => format!(
            "tracking error {error:.3e} {} beyond the limit of {limit} (the state ran away)",
            unit_of(robot, d.joint, "rad", "m")
        ),
        DivergenceReason::Speed { speed, limit } => format!(
            "speed {speed:.3e} {} beyond the limit of {limit} (the state ran away)",
            unit_of(robot, d.joint, "rad/s", "m/s")
        ),
    };
    format!("at t = {:.4} s, joint {}: {what}", d.t, joint_name(robot, d.joint))
}

/// `v` to 4 significant digits (`2.828e-5`, `0.1414`).
fn significant(v: f64) -> f64 {
    format!("{v:.3e}").parse().unwrap_or(v)
}

/// A hint when `h w` is beyond RK4's stability limit.
fn stability_hint(step: f64, natural_frequency: f64) -> String {
    let hw = step * natural_frequency;
    if hw > RK4_STABILITY {
        format!(
            "; the step times the natural frequency is {}, above RK4's stability limit of \
             about {RK4_STABILITY}: the step must be below {} s, and well below for accuracy",
            Readable(significant(hw)),
            Readable(significant(RK4_STABILITY / natural_frequency))
        )
    } else {
        String::new()
    }
}

/// Runs `robodyn simulate` on a scenario; returns what to print.
pub fn simulate(scenario: Option<&Path>, json: bool, out: Option<&Path>) -> Result<String, String> {
    let scenario = analyze::load_scenario(scenario)?;
    let robot = scenario.mounted_robot();
    let solver = analyze::choose_solver(&scenario);
    let motion = analyze::build_motion(&scenario, &robot)?;
    let settings = scenario.simulation;
    let duration = motion.duration();
    let at = simulation_pos(&scenario, scenario.profile.pos);
    let steps = step_count(duration, settings.step).map_err(|_| {
        let message = if settings.step > duration {
            format!(
                "simulation.step {} s is longer than the path, which takes {duration:.6} s",
                Readable(settings.step)
            )
        } else {
            format!(
                "simulation.step {} s would take more than {MAX_STEPS} steps over the path's \
                 {duration:.3} s",
                Readable(settings.step)
            )
        };
        scenario.error(at, message).to_string()
    })?;

    // analyze's table of the same scenario, for comparison
    let analysis = analyze::run_analysis(&scenario, &robot, &solver, &motion, None)?;

    let names: Vec<String> = scenario.loads.iter().map(|l| l.name.clone()).collect();
    let loads: Vec<Load> = scenario.loads.iter().map(|l| l.load).collect();
    let limits: Vec<JointLimits> = robot.joints.iter().map(|j| j.limits).collect();
    let types: Vec<JointType> = robot.joints.iter().map(|j| j.joint_type).collect();
    let slugs = slugs(&names);
    let mut recorder = match out {
        Some(dir) => Some(TrackingRecorder::new(dir, &slugs, &types, steps)?),
        None => None,
    };
    let mut progress = Progress::new(steps + 1, "robodyn simulate").counting("steps");
    let job = TrackingJob {
        loads: &loads,
        limits: &limits,
        gravity_world: Vector3::from(robot.gravity),
        natural_frequency: settings.natural_frequency,
        damping: settings.damping,
        step: settings.step,
        recorder: recorder.as_mut(),
        progress: &mut progress,
    };
    let result = dispatch::with_path(&robot, &solver, &motion, scenario.profile.spec, job)
        .map_err(|e| match e {
            Failure::Simulation(SimulationError::Diverged(d)) => {
                let load =
                    names.get(d.load).map_or(String::new(), |n| format!(" under load `{n}`"));
                let message = format!(
                    "the simulation diverged{load} {}{}",
                    divergence_text(&robot, &d),
                    stability_hint(settings.step, settings.natural_frequency)
                );
                scenario.error(simulation_pos(&scenario, scenario.path_pos), message).to_string()
            }
            other => analyze::run_error(&scenario, &robot, other),
        })?;
    drop(progress);
    report::check_tracking_finite(&result, &scenario.file, &names)?;

    let mut files: Vec<PathBuf> = Vec::new();
    if let (Some(dir), Some(rec)) = (out, recorder.as_mut()) {
        rec.finish()?;
        files.extend(rec.paths());
        files.extend(output::tracking_plots(dir, &robot, &names, &slugs, rec)?);
    }

    let r = report::TrackingReport {
        analyze: analyze::report::Report {
            scenario: &scenario,
            robot: &robot,
            robot_file: robot_file(&scenario),
            solver: &solver,
            motion: &motion,
            names: &names,
            results: &analysis,
            files: &[],
        },
        settings: &settings,
        result: &result,
        files: &files,
    };
    if json {
        r.json()
    } else {
        Ok(r.text())
    }
}

/// What a free motion gave.
#[derive(Clone, Copy, Debug)]
pub struct FreeResult {
    pub drift: EnergyDrift,
    pub step: f64,
}

/// The free motion as a job for [`dispatch::with_dynamics`].
struct FreeJob<'a> {
    robot: &'a Robot,
    start: &'a [f64],
    duration: f64,
    step: f64,
    recorder: Option<&'a mut FreeRecorder>,
    progress: &'a mut Progress,
}

impl DynamicsJob for FreeJob<'_> {
    type Output = FreeResult;

    fn run<const N: usize, D: RunDynamics<N>, K: ToolKinematics<N>>(
        self,
        dynamics: &D,
        _tool_kinematics: &K,
    ) -> Result<FreeResult, Failure> {
        // The potential energy from the generic forward kinematics, apart
        // from the dynamics code.
        let kinematics = dispatch::kinematics::<N>(self.robot)?;
        let free = FreeMotion {
            dynamics,
            kinematics: &kinematics,
            gravity_world: Vector3::from(self.robot.gravity),
            step: self.step,
            duration: self.duration,
            limits: DivergenceLimits::DEFAULT,
        };
        let start = SVector::<f64, N>::from_fn(|i, _| self.start.get(i).copied().unwrap_or(0.0));
        let mut recorder = self.recorder;
        let progress = self.progress;
        let mut output_error: Option<String> = None;
        let drift = free.run(State::at_rest(start), |point| {
            if let (Some(rec), None) = (recorder.as_deref_mut(), &output_error) {
                output_error = rec.point(point).err();
            }
            progress.tick(point.index + 1);
        })?;
        progress.finish();
        if let Some(e) = output_error {
            return Err(Failure::Output(e));
        }
        Ok(FreeResult { drift, step: self.duration / drift.steps as f64 })
    }
}

/// The command line of `robodyn simulate --free`.
pub struct FreeArgs<'a> {
    pub robot: &'a Path,
    pub duration: f64,
    pub step: Option<f64>,
    pub start: Option<&'a [f64]>,
    pub json: bool,
    pub out: Option<&'a Path>,
    /// how a URDF becomes a chain (`--tip`, `--tool`)
    pub urdf: &'a robodyn::loader::urdf::UrdfOptions,
}

/// Runs `robodyn simulate --free`; returns what to print.
pub fn free(args: FreeArgs<'_>) -> Result<String, String> {
    let robot = crate::commands::load_robot(args.robot, args.urdf)?;
    let duration = args.duration;
    if !(duration.is_finite() && duration > 0.0) {
        return Err(format!(
            "--duration must be a finite number of seconds > 0, found {}",
            Readable(duration)
        ));
    }
    let step = args.step.unwrap_or(DEFAULT_STEP);
    if !(step.is_finite() && step > 0.0) {
        return Err(format!(
            "--step must be a finite number of seconds > 0, found {}",
            Readable(step)
        ));
    }
    let steps = step_count(duration, step).map_err(|_| {
        let longer = step > duration;
        let (step, duration) = (Readable(step), Readable(duration));
        if longer {
            format!("--step {step} s is longer than --duration {duration} s")
        } else {
            format!("--step {step} s would take more than {MAX_STEPS} steps over {duration} s")
        }
    })?;
    let dof = robot.dof();
    let start: Vec<f64> = match args.start {
        None => vec![0.0; dof],
        Some(values) => {
            if values.len() != dof {
                return Err(format!(
                    "--start has {} value{}, the robot `{}` has {dof} joint{}",
                    values.len(),
                    if values.len() == 1 { "" } else { "s" },
                    robot.name,
                    if dof == 1 { "" } else { "s" }
                ));
            }
            if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(format!("--start value {} must be finite, found {v}", i + 1));
            }
            if let Some((i, e)) = first_joint_value_error(&robot, values) {
                return Err(format!("--start value {} = {e}", i + 1));
            }
            values.to_vec()
        }
    };
    let robot_file = args.robot.display().to_string();
    let solver = match bundled::matching(&robot) {
        Some(b) => Solver::Generated(b),
        None => Solver::Generic(format!("{robot_file} is not one of the bundled robot files")),
    };
    let types: Vec<JointType> = robot.joints.iter().map(|j| j.joint_type).collect();
    let mut recorder = match args.out {
        Some(dir) => Some(FreeRecorder::new(dir, &types, steps)?),
        None => None,
    };
    let mut progress = Progress::new(steps + 1, "robodyn simulate --free").counting("steps");
    let job = FreeJob {
        robot: &robot,
        start: &start,
        duration,
        step,
        recorder: recorder.as_mut(),
        progress: &mut progress,
    };
    let result = dispatch::with_dynamics(&robot, &solver, job).map_err(|e| match e {
        Failure::Simulation(SimulationError::Diverged(d)) => {
            format!(
                "{}: the free motion diverged {}",
                args.robot.display(),
                divergence_text(&robot, &d)
            )
        }
        Failure::Simulation(other) => other.to_string(),
        // About the robot (its joint count, say): named with its file.
        Failure::Message(m) | Failure::AtPath(m) => format!("{}: {m}", args.robot.display()),
        Failure::Output(m) => m,
        Failure::Path(p) => p.to_string(),
    })?;
    drop(progress);

    let mut files: Vec<PathBuf> = Vec::new();
    if let (Some(dir), Some(rec)) = (args.out, recorder.as_mut()) {
        rec.finish()?;
        files.push(rec.path());
        files.extend(output::free_plots(dir, &robot, rec)?);
    }
    let r = report::FreeReport {
        robot: &robot,
        robot_file: &robot_file,
        solver: &solver,
        start: &start,
        duration,
        result: &result,
        files: &files,
    };
    if args.json {
        r.json()
    } else {
        Ok(r.text())
    }
}
