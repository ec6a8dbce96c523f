//! Scenario files: which robot, how it is mounted, the motion and the loads.
//!
//! The format (every key, unit, default and profile, with examples that the
//! tests run) is specified in `docs/scenario.md`. Every rejection is
//! `FILE:LINE:COL: MESSAGE` at the offending value, with the robot loader's
//! rules and messages (through [`robodyn::loader::yaml`]).

use robodyn::analysis::Load;
use robodyn::loader::urdf::{self, UrdfOptions};
use robodyn::loader::yaml::{
    self, found, joint_dim, joint_value_error, num, quote, Dim, Fields, Kind, Node, Reader,
};
use robodyn::loader::RobotFormat;
use robodyn::nalgebra::Vector3;
use robodyn::simulation;
use robodyn::trajectory::{ProfileSpec, TrajectoryError};
use robodyn::{LoadError, Pose, Robot};
use std::path::{Path, PathBuf};

/// Default sample count (the paper's scenario).
pub const DEFAULT_SAMPLES: usize = 2001;
/// Most samples accepted.
pub const MAX_SAMPLES: usize = 100_000_000;

const TOP_KEYS: &[&str] =
    &["robot", "tip", "tool", "base", "path", "profile", "samples", "loads", "simulation"];
const PATH_KEYS: &[&str] = &["line", "joint"];
const LINE_KEYS: &[&str] = &["from", "to", "elbow", "start"];
const JOINT_KEYS: &[&str] = &["from", "to"];
const PROFILE_KEYS: &[&str] = &["kind", "duration", "peak_speed", "peak_acceleration"];
const LOAD_KEYS: &[&str] = &["name", "payload", "tool_force", "tool_moment"];
const SIMULATION_KEYS: &[&str] = &["step", "natural_frequency", "damping"];
const KINDS: &str = "two_segment_quintic, quintic, trapezoidal, triangular";

/// A position in the scenario file (1-based line and column).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pos {
    pub line: usize,
    pub column: usize,
}

impl Pos {
    fn of(n: &Node) -> Self {
        Pos { line: n.line, column: n.column }
    }
}

/// Where the robot file comes from.
#[derive(Clone, Debug)]
pub enum RobotSource {
    /// a file on disk, as resolved against the scenario's directory
    File(PathBuf),
    /// embedded in the binary (the bundled scenario's robot)
    Bundled { name: &'static str },
}

/// Which inverse-kinematics branch a line starts on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Elbow {
    Down,
    Up,
}

/// How a line's first configuration is found.
#[derive(Clone, Debug, PartialEq)]
pub enum LineStart {
    /// the closed-form solution of the first pose on this elbow branch
    Elbow(Elbow),
    /// Newton's method from these joints (rad or m), for any 6-joint arm
    Joints(Vec<f64>),
}

/// The motion.
#[derive(Clone, Debug)]
pub enum PathSpec {
    /// a Cartesian line between two world poses
    Line { from: Pose, to: Pose, start: LineStart },
    /// a joint-space path, one value per joint (rad or m)
    Joint { from: Vec<f64>, to: Vec<f64> },
}

/// A load of the scenario.
#[derive(Clone, Debug)]
pub struct NamedLoad {
    pub name: String,
    pub load: Load,
    /// where the load is written (`None`: no `loads`, the default one)
    pub pos: Option<Pos>,
}

/// The profile as written, with where each part is.
#[derive(Clone, Copy, Debug)]
pub struct ProfileInput {
    pub spec: ProfileSpec,
    /// the `profile` mapping
    pub pos: Pos,
    pub duration_pos: Option<Pos>,
    pub peak_speed_pos: Option<Pos>,
    pub peak_acceleration_pos: Option<Pos>,
}

impl ProfileInput {
    /// The trajectory error as a scenario error, at the value it is about.
    pub fn error(&self, scenario: &Scenario, path_pos: Pos, e: &TrajectoryError) -> LoadError {
        use TrajectoryError::*;
        let pos = match e {
            InvalidDuration { .. } => self.duration_pos,
            InvalidSpeed { .. }
            | PeakSpeedTooLow { .. }
            | PeakSpeedTooHigh { .. }
            | PeakSpeedUnreachable { .. } => self.peak_speed_pos,
            InvalidAcceleration { .. } => self.peak_acceleration_pos,
            NoMotion
            | InvalidLength { .. }
            | NonFinite { .. }
            | JointNonFinite { .. }
            | JointValueTooLarge { .. } => Some(path_pos),
            _ => None,
        }
        .unwrap_or(self.pos);
        let what = match e {
            NoMotion | InvalidLength { .. } => "path",
            _ => "profile",
        };
        scenario.error(pos, format!("{what} not feasible: {e}"))
    }
}

/// The `simulation` section (`robodyn simulate`; `analyze` reads and
/// ignores it), with where each value is.
#[derive(Clone, Copy, Debug)]
pub struct SimulationInput {
    /// the fixed RK4 step asked for, s
    pub step: f64,
    /// the controller's natural frequency `w`, rad/s (`Kp = w²`)
    pub natural_frequency: f64,
    /// its damping ratio `zeta` (`Kd = 2 zeta w`)
    pub damping: f64,
    /// the `simulation` mapping, if given
    pub pos: Option<Pos>,
    /// the `step` value, if given
    pub step_pos: Option<Pos>,
}

impl Default for SimulationInput {
    fn default() -> Self {
        SimulationInput {
            step: simulation::DEFAULT_STEP,
            natural_frequency: simulation::DEFAULT_NATURAL_FREQUENCY,
            damping: simulation::DEFAULT_DAMPING,
            pos: None,
            step_pos: None,
        }
    }
}

/// A loaded scenario file.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// the scenario's name in messages
    pub file: String,
    /// where it was read from
    pub robot_source: RobotSource,
    /// the robot as its file describes it (its own base)
    pub robot: Robot,
    /// the `base` override, if given
    pub base: Option<Pose>,
    pub path: PathSpec,
    /// the `path` mapping
    pub path_pos: Pos,
    pub profile: ProfileInput,
    pub samples: usize,
    pub loads: Vec<NamedLoad>,
    pub simulation: SimulationInput,
}

impl Scenario {
    /// An error at `pos` of the scenario file.
    pub fn error(&self, pos: Pos, message: String) -> LoadError {
        LoadError::at(&self.file, pos.line, pos.column, message)
    }

    /// The robot as the scenario mounts it: the file's robot with the
    /// scenario's base, if given.
    pub fn mounted_robot(&self) -> Robot {
        let mut robot = self.robot.clone();
        if let Some(base) = self.base {
            robot.base = base;
        }
        robot
    }
}

/// How the scenario's `robot:` is resolved.
pub enum RobotResolver<'a> {
    /// relative to the directory of the scenario file
    RelativeTo(&'a Path),
    /// the bundled scenario: its robot path names the bundled file
    Bundled { written: &'static str, text: &'static str, name: &'static str },
}

/// Reads a scenario file.
pub fn load_file(path: &Path) -> Result<Scenario, LoadError> {
    let name = path.display().to_string();
    let text = robodyn::loader::read_text_file(path, &name)?;
    let dir = path.parent().unwrap_or_else(|| Path::new(""));
    load_str(&text, &name, RobotResolver::RelativeTo(dir))
}

/// Reads scenario text named `file` in messages.
pub fn load_str(
    text: &str,
    file: &str,
    resolver: RobotResolver<'_>,
) -> Result<Scenario, LoadError> {
    let root = yaml::parse(text, file)?;
    let r = Reader::new(file);
    let f = r.document(&root, TOP_KEYS, "`robot`, `path` and `profile`")?;

    // The robot first: joint paths need its joint count and types.
    let robot_node = r.required(&f, "robot")?;
    let robot_written = r.string(robot_node, "robot", "the path of a robot file")?.to_owned();
    let mut urdf = UrdfOptions::default();
    let mut urdf_key = None;
    for key in ["tip", "tool"] {
        if let Some(n) = f.get(key) {
            let link = r.string(n, key, "the name of a URDF link")?.to_owned();
            urdf_key = urdf_key.or(f.key_node(key));
            *(if key == "tip" { &mut urdf.tip } else { &mut urdf.tool }) = Some(link);
        }
    }
    let (robot_source, robot) =
        load_robot(&r, robot_node, &robot_written, resolver, &urdf, urdf_key)?;

    let base = match f.get("base") {
        Some(n) => Some(r.pose(n, "base")?),
        None => None,
    };

    let path_node = r.required(&f, "path")?;
    let path = read_path(&r, path_node, &robot)?;
    let profile = read_profile(&r, r.required(&f, "profile")?)?;

    let samples = match f.get("samples") {
        Some(n) => read_samples(&r, n)?,
        None => DEFAULT_SAMPLES,
    };

    let loads = match f.get("loads") {
        Some(n) => read_loads(&r, n)?,
        None => vec![NamedLoad { name: "unloaded".to_owned(), load: Load::NONE, pos: None }],
    };

    let simulation = match f.get("simulation") {
        Some(n) => read_simulation(&r, n)?,
        None => SimulationInput::default(),
    };

    Ok(Scenario {
        file: file.to_owned(),
        robot_source,
        robot,
        base,
        path,
        path_pos: Pos::of(path_node),
        profile,
        samples,
        loads,
        simulation,
    })
}

fn load_robot(
    r: &Reader<'_>,
    node: &Node,
    written: &str,
    resolver: RobotResolver<'_>,
    urdf: &UrdfOptions,
    urdf_key: Option<&Node>,
) -> Result<(RobotSource, Robot), LoadError> {
    match resolver {
        RobotResolver::Bundled { written: bundled, text, name } if written == bundled => {
            let robot = Robot::from_yaml_str(text, name)?;
            Ok((RobotSource::Bundled { name }, robot))
        }
        RobotResolver::Bundled { .. } => Err(r.err(
            node,
            format!("robot: the bundled scenario has no robot file {}", quote(written)),
        )),
        RobotResolver::RelativeTo(dir) => {
            let path = dir.join(written);
            if written.trim().is_empty() {
                return Err(r.err(
                    node,
                    "robot must be the path of a robot file, found an empty string".to_owned(),
                ));
            }
            match std::fs::metadata(&path) {
                Err(e) => {
                    return Err(
                        r.err(node, format!("robot file {} cannot be read: {e}", path.display()))
                    )
                }
                Ok(m) if m.is_dir() => {
                    return Err(r.err(node, format!("robot file {} is a directory", path.display())))
                }
                Ok(_) => {}
            }
            let format = RobotFormat::of(&path)
                .map_err(|e| r.err(node, format!("robot: {}", e.message())))?;
            if let (RobotFormat::Yaml, Some(key)) = (format, urdf_key) {
                return Err(r.err(
                    key,
                    "tip and tool apply to a URDF robot (a YAML robot file is one chain with its own tool)"
                        .to_owned(),
                ));
            }
            let loaded = match format {
                RobotFormat::Urdf => urdf::load_file(&path, urdf).map(|u| u.robot),
                RobotFormat::Yaml => Robot::from_yaml_file(&path),
            };
            let robot = loaded.map_err(|e| {
                if e.line().is_none() {
                    // unreadable, too large: say so where the scenario names it
                    r.err(node, format!("robot file {e}"))
                } else {
                    e
                }
            })?;
            Ok((RobotSource::File(path), robot))
        }
    }
}

fn read_path(r: &Reader<'_>, node: &Node, robot: &Robot) -> Result<PathSpec, LoadError> {
    let f = r.fields(node, "path", PATH_KEYS)?;
    match (f.get("line"), f.get("joint")) {
        (Some(_), Some(_)) => Err(r.err(
            f.key_node("joint").unwrap_or(node),
            "path takes one of `line` and `joint`, found both".to_owned(),
        )),
        (None, None) => Err(r.err(
            node,
            "path must give `line: {from: POSE, to: POSE}` or `joint: {from: [...], to: [...]}`"
                .to_owned(),
        )),
        (Some(line), None) => {
            let g = r.fields(line, "path.line", LINE_KEYS)?;
            let from = read_pose(r, &g, "from")?;
            let to = read_pose(r, &g, "to")?;
            let start = match (g.get("elbow"), g.get("start")) {
                (Some(_), Some(_)) => {
                    return Err(r.err(
                        g.key_node("start").unwrap_or(line),
                        "path.line takes one of `elbow` (closed-form inverse kinematics) and \
                         `start` (Newton's method from those joints), found both"
                            .to_owned(),
                    ))
                }
                (None, None) => LineStart::Elbow(Elbow::Down),
                (Some(n), None) => LineStart::Elbow(r.keyword(
                    n,
                    "path.line.elbow",
                    &[("down", Elbow::Down), ("up", Elbow::Up)],
                )?),
                (None, Some(_)) => LineStart::Joints(read_joint_values(r, &g, "start", robot)?),
            };
            Ok(PathSpec::Line { from, to, start })
        }
        (None, Some(joint)) => {
            let g = r.fields(joint, "path.joint", JOINT_KEYS)?;
            let from = read_joint_values(r, &g, "from", robot)?;
            let to = read_joint_values(r, &g, "to", robot)?;
            Ok(PathSpec::Joint { from, to })
        }
    }
}

/// A pose whose `xyz` is required (`rpy` defaults to `[0, 0, 0]`).
fn read_pose(r: &Reader<'_>, f: &Fields<'_>, key: &str) -> Result<Pose, LoadError> {
    let n = r.required(f, key)?;
    let path = f.path(key);
    let pose = r.pose(n, &path)?;
    let g = r.fields(n, &path, &["xyz", "rpy"])?;
    r.required(&g, "xyz")?;
    Ok(pose)
}

fn read_joint_values(
    r: &Reader<'_>,
    f: &Fields<'_>,
    key: &str,
    robot: &Robot,
) -> Result<Vec<f64>, LoadError> {
    let n = r.required(f, key)?;
    let path = f.path(key);
    let dof = robot.dof();
    let Kind::Seq(items) = &n.kind else {
        return Err(
            r.err(n, format!("{path} must be a list of {dof} joint values, found {}", found(n)))
        );
    };
    if items.len() != dof {
        return Err(r.err(
            n,
            format!(
                "{path} has {} value{}, the robot `{}` has {dof} joint{}",
                items.len(),
                if items.len() == 1 { "" } else { "s" },
                robot.name,
                if dof == 1 { "" } else { "s" }
            ),
        ));
    }
    items
        .iter()
        .zip(&robot.joints)
        .enumerate()
        .map(|(i, (item, joint))| {
            let value = r.number(item, &format!("{path}[{i}]"), joint_dim(joint.joint_type))?;
            match joint_value_error(joint.joint_type, value) {
                Some(e) => Err(r.err(item, format!("{path}[{i}] = {e}"))),
                None => Ok(value),
            }
        })
        .collect()
}

fn read_profile(r: &Reader<'_>, node: &Node) -> Result<ProfileInput, LoadError> {
    let f = r.fields(node, "profile", PROFILE_KEYS)?;
    let kind_node = r.required(&f, "kind")?;
    let kind = kind_node.text().unwrap_or("");
    let (allowed, needed): (&[&str], &[&str]) = match kind {
        "two_segment_quintic" => (&["duration", "peak_speed"], &["duration", "peak_speed"]),
        "quintic" => (&["duration"], &["duration"]),
        "trapezoidal" => (&["duration", "peak_speed", "peak_acceleration"], &["peak_speed"]),
        "triangular" => (&["duration"], &["duration"]),
        _ => {
            return Err(r.err(
                kind_node,
                format!("profile.kind must be one of {KINDS}, found {}", found(kind_node)),
            ))
        }
    };
    for key in f.keys() {
        if key != "kind" && !allowed.contains(&key) {
            let at = f.key_node(key).unwrap_or(node);
            return Err(r.err(
                at,
                format!(
                    "profile.{key} is not used by the {kind} profile, which takes: kind, {}",
                    allowed.join(", ")
                ),
            ));
        }
    }
    for key in needed {
        r.required(&f, key)?;
    }
    let value = |key: &str| -> Result<Option<(f64, Pos)>, LoadError> {
        match f.get(key) {
            Some(n) => Ok(Some((r.number(n, &f.path(key), Dim::Plain)?, Pos::of(n)))),
            None => Ok(None),
        }
    };
    let duration = value("duration")?;
    let speed = value("peak_speed")?;
    let acceleration = value("peak_acceleration")?;
    let get = |v: Option<(f64, Pos)>| v.map_or(0.0, |x| x.0);
    let spec = match kind {
        "two_segment_quintic" => {
            ProfileSpec::TwoSegmentQuintic { duration: get(duration), peak_speed: get(speed) }
        }
        "quintic" => ProfileSpec::Quintic { duration: get(duration) },
        "triangular" => ProfileSpec::Triangular { duration: get(duration) },
        _ => match (duration, acceleration) {
            (Some(_), Some(_)) => {
                return Err(r.err(
                    f.key_node("peak_acceleration").unwrap_or(node),
                    "profile: a trapezoidal profile takes `peak_speed` with either \
                     `peak_acceleration` or `duration`, not both"
                        .to_owned(),
                ))
            }
            (None, None) => {
                return Err(r.err(
                    node,
                    "profile: a trapezoidal profile needs `peak_acceleration` or `duration` \
                     besides `peak_speed`"
                        .to_owned(),
                ))
            }
            (None, Some((a, _))) => {
                ProfileSpec::Trapezoidal { peak_speed: get(speed), peak_acceleration: a }
            }
            (Some((t, _)), None) => {
                ProfileSpec::TrapezoidalWithDuration { duration: t, peak_speed: get(speed) }
            }
        },
    };
    Ok(ProfileInput {
        spec,
        pos: Pos::of(node),
        duration_pos: duration.map(|x| x.1),
        peak_speed_pos: speed.map(|x| x.1),
        peak_acceleration_pos: acceleration.map(|x| x.1),
    })
}

fn read_samples(r: &Reader<'_>, n: &Node) -> Result<usize, LoadError> {
    let v = r.number(n, "samples", Dim::Plain)?;
    if v.fract() != 0.0 {
        return Err(r.err(n, format!("samples must be a whole number, found {}", num(v))));
    }
    if v < 2.0 {
        return Err(r.err(
            n,
            format!("samples must be at least 2 (the start and the end), found {}", num(v)),
        ));
    }
    if v > MAX_SAMPLES as f64 {
        return Err(r.err(n, format!("samples must be at most {MAX_SAMPLES}, found {}", num(v))));
    }
    // a whole number in [2, MAX_SAMPLES]: exact
    Ok(v as usize)
}

fn read_simulation(r: &Reader<'_>, n: &Node) -> Result<SimulationInput, LoadError> {
    let f = r.fields(n, "simulation", SIMULATION_KEYS)?;
    let mut input = SimulationInput { pos: Some(Pos::of(n)), ..SimulationInput::default() };
    if let Some(v) = f.get("step") {
        input.step = r.bounded(v, &f.path("step"), Dim::Plain, true)?;
        input.step_pos = Some(Pos::of(v));
    }
    if let Some(v) = f.get("natural_frequency") {
        input.natural_frequency = r.bounded(v, &f.path("natural_frequency"), Dim::Plain, true)?;
    }
    if let Some(v) = f.get("damping") {
        input.damping = r.bounded(v, &f.path("damping"), Dim::Plain, false)?;
    }
    Ok(input)
}

fn read_loads(r: &Reader<'_>, n: &Node) -> Result<Vec<NamedLoad>, LoadError> {
    let items = r.non_empty_list(n, "loads", "load", "- name: ...")?;
    let mut loads: Vec<NamedLoad> = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        let path = format!("loads[{i}]");
        let f = r.fields(item, &path, LOAD_KEYS)?;
        let name = match f.get("name") {
            Some(nn) => {
                let name = r.string(nn, &f.path("name"), "a name")?.trim().to_owned();
                if name.is_empty() {
                    return Err(r.err(nn, format!("{path}.name must not be empty")));
                }
                if name.chars().count() > 40 || name.chars().any(char::is_control) {
                    return Err(
                        r.err(nn, format!("{path}.name must be at most 40 printable characters"))
                    );
                }
                if let Some(j) = loads.iter().position(|l| l.name == name) {
                    return Err(r.err(
                        nn,
                        format!("{path}.name {} is already the name of loads[{j}]", quote(&name)),
                    ));
                }
                name
            }
            None => format!("load {}", i + 1),
        };
        let mut load = Load::NONE;
        if let Some(p) = f.get("payload") {
            load.payload = r.link(p, &f.path("payload"))?;
        }
        if let Some(v) = f.get("tool_force") {
            load.tool_force =
                Vector3::from(r.vec3(v, &f.path("tool_force"), Dim::Plain, "[fx, fy, fz] (N)")?);
        }
        if let Some(v) = f.get("tool_moment") {
            load.tool_moment = Vector3::from(r.vec3(
                v,
                &f.path("tool_moment"),
                Dim::Plain,
                "[nx, ny, nz] (N·m)",
            )?);
        }
        loads.push(NamedLoad { name, load, pos: Some(Pos::of(item)) });
    }
    Ok(loads)
}
