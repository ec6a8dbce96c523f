//! `robodyn analyze [SCENARIO.yaml] [--json] [--out DIR]`: a robot along a
//! path under several loads, reported as the seed paper's Table 2 (per
//! joint: peak velocity, acceleration, torque and energy per load) with the
//! motor-sizing columns (RMS torque, peak power) and limit violations.
//!
//! - [`scenario`]: the scenario file (robot, base, path, profile, samples, loads);
//! - [`bundled`]: the default scenario and the robots with generated dynamics;
//! - [`dispatch`]: the robot's dynamics (generated or generic) and the
//!   motion handed to a loop generic over the joint count;
//! - [`run`]: the sampling loop over the runtime's `analysis` pieces;
//! - [`report`]: the text table and the JSON;
//! - [`output`], [`plot`]: `--out` CSVs and SVG/PNG plots;
//! - [`progress`]: a progress bar for long runs on a terminal.
//!
//! # Dynamics
//!
//! A scenario whose robot file loads to exactly the [`Robot`] of one of the
//! bundled `robots/` files runs that robot's generated dynamics
//! (`#[robot_dynamics]`); any other robot runs the generic
//! [`NewtonEuler`]. Generated code has the file's gravity in the base frame
//! baked in, so a scenario `base` whose rotation changes gravity in the base
//! frame (any rotation but one about the gravity axis) also runs the generic
//! solver, built with the scenario's base; a base translation changes
//! nothing in the dynamics. The report says which ran, and why.

pub mod bundled;
pub mod dispatch;
pub mod output;
pub mod plot;
pub mod progress;
pub mod report;
pub mod run;
pub mod scenario;

use bundled::BundledRobot;
use dispatch::{Failure, PathJob, RunDynamics};
use output::Recorder;
use progress::Progress;
use robodyn::analysis::{PathError, PathFailure, PathSampler};
use robodyn::kinematics::{IkError, SphericalWristIk, ToolKinematics};
use robodyn::model::JointLimits;
use robodyn::nalgebra::{Rotation3, SVector, Vector3};
use robodyn::trajectory::{CartesianLine, Profile};
use robodyn::{Pose, Robot};
use run::{Context, JointPath, LoadResult};
use scenario::{Elbow, LineStart, PathSpec, RobotResolver, RobotSource, Scenario};
use std::path::{Path, PathBuf};

/// Largest joint count a joint path runs with (the dispatch below).
pub const MAX_JOINTS: usize = 12;

/// Which dynamics ran, and why.
#[derive(Clone, Debug)]
pub enum Solver {
    /// generated for this bundled robot file
    Generated(BundledRobot),
    /// the generic solver, for the reason given
    Generic(String),
}

impl Solver {
    /// `generated` or `generic`.
    pub fn name(&self) -> &'static str {
        match self {
            Solver::Generated(_) => "generated",
            Solver::Generic(_) => "generic",
        }
    }

    /// A sentence for the report.
    pub fn describe(&self, dof: usize) -> String {
        match self {
            Solver::Generated(b) => format!(
                "generated (code specialised to {} at compile time, #[robot_dynamics])",
                b.file
            ),
            Solver::Generic(reason) => {
                format!("generic (robodyn::NewtonEuler::<{dof}>: {reason})")
            }
        }
    }
}

/// The motion, built and checked.
pub enum Motion {
    Line { line: Box<CartesianLine>, start: LineStart },
    Joint(JointPath),
}

impl Motion {
    /// The profile driving it.
    pub fn profile(&self) -> &Profile {
        match self {
            Motion::Line { line, .. } => line.profile(),
            Motion::Joint(p) => &p.profile,
        }
    }

    /// T, s.
    pub fn duration(&self) -> f64 {
        self.profile().duration()
    }
}

/// Reads the scenario file, or the bundled default scenario without one.
pub fn load_scenario(path: Option<&Path>) -> Result<Scenario, String> {
    match path {
        Some(path) => scenario::load_file(path),
        None => {
            let seed = bundled::seed_arm();
            scenario::load_str(
                bundled::DEFAULT_SCENARIO,
                bundled::DEFAULT_SCENARIO_NAME,
                RobotResolver::Bundled {
                    written: bundled::DEFAULT_ROBOT_WRITTEN,
                    text: seed.text,
                    name: "robots/seed_arm.yaml (bundled)",
                },
            )
        }
    }
    .map_err(|e| e.to_string())
}

/// Runs `robodyn analyze`; returns what to print on stdout.
pub fn analyze(scenario: Option<&Path>, json: bool, out: Option<&Path>) -> Result<String, String> {
    let scenario = load_scenario(scenario)?;
    let robot = scenario.mounted_robot();
    let solver = choose_solver(&scenario);
    let motion = build_motion(&scenario, &robot)?;
    let names: Vec<String> = scenario.loads.iter().map(|l| l.name.clone()).collect();
    let types: Vec<_> = robot.joints.iter().map(|j| j.joint_type).collect();

    let slugs = output::slugs(&names);
    let mut recorder = match out {
        Some(dir) => Some(Recorder::new(dir, &slugs, &types, scenario.samples)?),
        None => None,
    };
    let results = run_analysis(&scenario, &robot, &solver, &motion, recorder.as_mut())?;

    let mut files: Vec<PathBuf> = Vec::new();
    if let (Some(dir), Some(rec)) = (out, recorder.as_mut()) {
        rec.finish()?;
        files.extend(rec.paths());
        let plots = plot::Plots {
            robot: &robot,
            names: &names,
            slugs: &slugs,
            series: &rec.series,
            title: &robot.name,
        };
        files.extend(plot::write_all(dir, &plots)?);
    }

    let r = report::Report {
        scenario: &scenario,
        robot: &robot,
        robot_file: robot_file(&scenario),
        solver: &solver,
        motion: &motion,
        names: &names,
        results: &results,
        files: &files,
    };
    if json {
        r.json()
    } else {
        Ok(r.text())
    }
}

/// The analysis of `scenario` (its robot mounted as `robot`, run with
/// `solver` along `motion`): per load, the statistics; every sample also
/// to `recorder`, if given. A progress bar on a terminal for long runs.
pub fn run_analysis(
    scenario: &Scenario,
    robot: &Robot,
    solver: &Solver,
    motion: &Motion,
    recorder: Option<&mut Recorder>,
) -> Result<Vec<LoadResult>, String> {
    let loads: Vec<_> = scenario.loads.iter().map(|l| l.load).collect();
    let limits: Vec<JointLimits> = robot.joints.iter().map(|j| j.limits).collect();
    let mut progress = Progress::new(scenario.samples, "robodyn analyze");
    let ctx = Context {
        loads: &loads,
        gravity_world: Vector3::from(robot.gravity),
        samples: scenario.samples,
        limits: &limits,
        recorder,
        progress: &mut progress,
    };
    let results =
        dispatch::with_path(robot, solver, motion, scenario.profile.spec, AnalyzeJob { ctx })
            .map_err(|e| run_error(scenario, robot, e))?;
    drop(progress);
    report::check_finite(&results, scenario, robot)?;
    Ok(results)
}

/// The robot file as the report names it.
pub fn robot_file(s: &Scenario) -> String {
    match &s.robot_source {
        RobotSource::File(p) => p.display().to_string(),
        RobotSource::Bundled { name, .. } => (*name).to_owned(),
    }
}

/// Generated dynamics for a bundled robot, unless the scenario's base
/// changes gravity in the base frame (which the generated code has built
/// in): a base rotation about the gravity axis, or a translation, keeps
/// it; the generic solver otherwise.
pub fn choose_solver(s: &Scenario) -> Solver {
    let Some(b) = bundled::matching(&s.robot) else {
        return Solver::Generic(format!("{} is not one of the bundled robot files", robot_file(s)));
    };
    let g = Vector3::from(s.robot.gravity);
    let in_base = |pose: &Pose| pose.rotation().transpose() * g;
    let file_gravity = in_base(&s.robot.base);
    let kept = s
        .base
        .is_none_or(|base| (in_base(&base) - file_gravity).amax() <= 1e-12 * g.amax().max(1.0));
    if kept {
        Solver::Generated(b)
    } else {
        let e = in_base(&s.base.unwrap_or(s.robot.base));
        Solver::Generic(format!(
            "the scenario's base rotation turns gravity in the base frame to ({:.4}, {:.4}, \
             {:.4}) m/s², but {}'s generated code has ({:.4}, {:.4}, {:.4}) built in",
            e.x + 0.0,
            e.y + 0.0,
            e.z + 0.0,
            b.file,
            file_gravity.x + 0.0,
            file_gravity.y + 0.0,
            file_gravity.z + 0.0
        ))
    }
}

/// The scenario's motion, checked (a located error otherwise).
pub fn build_motion(s: &Scenario, robot: &Robot) -> Result<Motion, String> {
    let e = |err: &robodyn::trajectory::TrajectoryError| {
        s.profile.error(s, s.path_pos, err).to_string()
    };
    match &s.path {
        PathSpec::Line { from, to, start } => {
            if robot.dof() != 6 {
                return Err(s
                    .error(
                        s.path_pos,
                        format!(
                            "path.line needs a 6-joint arm; the robot `{}` has {} joint{}: give \
                             the path in joint space (`path: {{joint: {{from: [...], to: \
                             [...]}}}}`)",
                            robot.name,
                            robot.dof(),
                            if robot.dof() == 1 { "" } else { "s" }
                        ),
                    )
                    .to_string());
            }
            let rot = |p: &Pose| Rotation3::from_matrix_unchecked(p.rotation());
            let line = CartesianLine::new(
                Vector3::from(from.xyz),
                rot(from),
                Vector3::from(to.xyz),
                rot(to),
                s.profile.spec,
            )
            .map_err(|err| e(&err))?;
            Ok(Motion::Line { line: Box::new(line), start: start.clone() })
        }
        PathSpec::Joint { from, to } => {
            if robot.dof() > MAX_JOINTS {
                return Err(s
                    .error(
                        s.path_pos,
                        format!(
                            "the robot `{}` has {} joints; analyze runs at most {MAX_JOINTS}",
                            robot.name,
                            robot.dof()
                        ),
                    )
                    .to_string());
            }
            let delta: Vec<f64> = to.iter().zip(from).map(|(b, a)| b - a).collect();
            let travel = delta.iter().fold(0.0f64, |m, d| m.max(d.abs()));
            if travel == 0.0 {
                return Err(s
                    .error(
                        s.path_pos,
                        "path not feasible: path.joint.from and path.joint.to are the same \
                         configuration: nothing to move"
                            .to_owned(),
                    )
                    .to_string());
            }
            if !travel.is_finite() || delta.iter().any(|d| !d.is_finite()) {
                return Err(s
                    .error(s.path_pos, "path.joint: the joint travel overflows".to_owned())
                    .to_string());
            }
            let profile = Profile::new(travel, s.profile.spec).map_err(|err| e(&err))?;
            Ok(Motion::Joint(JointPath { from: from.clone(), to: to.clone(), profile }))
        }
    }
}

/// The configuration to start a line from: of the inverse-kinematics
/// solutions of the first pose, shoulder and wrist not flipped, with the
/// elbow below (`Elbow::Down`) or above the line from the shoulder (axis 2)
/// to the wrist centre, "below" against gravity (world z without gravity);
/// failing that, shoulder and wrist not flipped; failing that, the first.
pub fn start_configuration(
    ik: &SphericalWristIk,
    line: &CartesianLine,
    elbow: Elbow,
    gravity: &Vector3<f64>,
) -> Result<SVector<f64, 6>, PathError> {
    let first = line.sample(0.0);
    let pose = first.pose();
    let (r, p, y) = first.rotation.euler_angles();
    let fail = |e: IkError| PathError {
        t: 0.0,
        position: first.position,
        rpy: [r, p, y],
        reason: PathFailure::Kinematics(e),
    };
    let solutions = ik.solve_all(&pose).map_err(fail)?;
    let up = if gravity.norm() > 0.0 { -gravity.normalize() } else { Vector3::z() };
    let wrist = ik.wrist_centre(&pose);
    let kin = ik.kinematics();
    let elbow_down = |q: &SVector<f64, 6>| -> Option<bool> {
        let frames = kin.frames(q);
        let shoulder = frames[1].translation.vector;
        let elbow = frames[2].translation.vector;
        let d = wrist - shoulder;
        let n2 = d.norm_squared();
        if n2 == 0.0 {
            return None;
        }
        let on_line = shoulder + d * ((elbow - shoulder).dot(&d) / n2);
        let height = (elbow - on_line).dot(&up);
        if height == 0.0 {
            None
        } else {
            Some(height < 0.0)
        }
    };
    let unflipped: Vec<SVector<f64, 6>> = solutions
        .iter()
        .filter(|(b, _)| !b.shoulder_flipped && !b.wrist_flipped)
        .map(|(_, q)| *q)
        .collect();
    let want_down = elbow == Elbow::Down;
    if let Some(q) = unflipped.iter().find(|q| elbow_down(q) == Some(want_down)) {
        return Ok(*q);
    }
    if let Some(q) = unflipped.first() {
        return Ok(*q);
    }
    let any = solutions.iter().next().map(|(_, q)| *q);
    any.ok_or_else(|| {
        fail(IkError::NotVerified { position_error: f64::INFINITY, rotation_error: f64::INFINITY })
    })
}

/// Why a run failed, as the one error line.
pub fn run_error(s: &Scenario, robot: &Robot, e: Failure) -> String {
    match e {
        Failure::Message(m) | Failure::Output(m) => m,
        Failure::AtPath(m) => s.error(s.path_pos, m).to_string(),
        Failure::Path(p) => {
            let mut message = format!("the path cannot be run: {p}");
            if p.unreachable_by().is_some() {
                let b = robot.base.xyz.map(|x| x * 1e3);
                message.push_str(&format!(
                    " (the arm's base is at ({:.1}, {:.1}, {:.1}) mm in the world{})",
                    b[0],
                    b[1],
                    b[2],
                    if s.base.is_some() { ", the scenario's `base`" } else { "" }
                ));
            }
            s.error(s.path_pos, message).to_string()
        }
        Failure::Simulation(e) => e.to_string(),
    }
}

/// The analysis loop ([`run::run`]) as a job for [`dispatch::with_path`].
struct AnalyzeJob<'a> {
    ctx: Context<'a>,
}

impl PathJob for AnalyzeJob<'_> {
    type Output = Vec<LoadResult>;

    fn run<const N: usize, D: RunDynamics<N>, K: ToolKinematics<N>, P: PathSampler<N>>(
        self,
        dynamics: &D,
        _kinematics: &K,
        path: &mut P,
    ) -> Result<Vec<LoadResult>, Failure> {
        Ok(run::run(dynamics, path, self.ctx)?)
    }
}
