//! The report: the seed paper's Table 2 layout as text, or JSON.

use super::run::LoadResult;
use super::scenario::{Elbow, LineStart, Scenario};
use super::{Motion, Solver};
use robodyn::analysis::{rpy, JointStatistics, LimitKind, LimitViolation};
use robodyn::trajectory::{CartesianLine, ProfileKind};
use robodyn::{JointType, Robot};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Everything the report shows.
pub struct Report<'a> {
    pub scenario: &'a Scenario,
    /// the robot as mounted (scenario base)
    pub robot: &'a Robot,
    pub robot_file: String,
    pub solver: &'a Solver,
    pub motion: &'a Motion,
    pub names: &'a [String],
    pub results: &'a [LoadResult],
    pub files: &'a [PathBuf],
}

/// A joint's statistics, each with its name in [`check_finite`]'s errors.
fn stat_values(s: &JointStatistics) -> [(f64, &'static str); 9] {
    [
        (s.min_position, "lowest position"),
        (s.max_position, "highest position"),
        (s.max_velocity, "largest velocity"),
        (s.max_acceleration, "largest acceleration"),
        (s.max_torque, "largest torque"),
        (s.rms_torque, "RMS torque"),
        (s.peak_power, "peak power"),
        (s.energy, "energy"),
        (s.net_work, "net work"),
    ]
}

/// An error if any result is NaN or infinite (nothing non-finite is
/// printed), naming the scenario file, the quantity, the joint and the load.
pub fn check_finite(
    results: &[LoadResult],
    scenario: &Scenario,
    robot: &Robot,
) -> Result<(), String> {
    let too_large = "is not finite: the scenario's values are too large for f64";
    for (k, r) in results.iter().enumerate() {
        let load = scenario.loads.get(k);
        let load_name = load.map_or("", |l| l.name.as_str());
        // At the load, where the scenario has one written.
        let error = |message: String| match load.and_then(|l| l.pos) {
            Some(pos) => scenario.error(pos, message).to_string(),
            None => format!("{}: {message}", scenario.file),
        };
        for (i, s) in r.joints.iter().enumerate() {
            if let Some((_, quantity)) = stat_values(s).into_iter().find(|(v, _)| !v.is_finite()) {
                let joint = robot.joint_names.get(i).map_or("", String::as_str);
                return Err(error(format!(
                    "the {quantity} of joint {} ({joint}) under load `{load_name}` {too_large}",
                    i + 1
                )));
            }
        }
        for v in &r.violations {
            if ![v.value, v.limit, v.time, v.first_time].iter().all(|x| x.is_finite()) {
                return Err(error(format!(
                    "a limit violation under load `{load_name}` {too_large}"
                )));
            }
        }
    }
    Ok(())
}

pub fn kind_name(kind: ProfileKind) -> &'static str {
    match kind {
        ProfileKind::Quintic => "quintic",
        ProfileKind::TwoSegmentQuintic => "two_segment_quintic",
        ProfileKind::Trapezoidal => "trapezoidal",
        ProfileKind::Triangular => "triangular",
    }
}

fn limit_name(kind: LimitKind) -> &'static str {
    match kind {
        LimitKind::Position => "position",
        LimitKind::Velocity => "velocity",
        LimitKind::Acceleration => "acceleration",
        LimitKind::Effort => "effort",
    }
}

/// One column of a text table.
pub struct Col {
    pub group: String,
    pub head: String,
    pub cells: Vec<String>,
}

/// Renders columns under spanning group labels; the first column is
/// left-aligned, the others right-aligned.
pub fn render(cols: &[Col]) -> String {
    let len = |s: &str| s.chars().count();
    let mut widths: Vec<usize> = cols
        .iter()
        .map(|c| c.cells.iter().map(|s| len(s)).chain([len(&c.head)]).max().unwrap_or(0))
        .collect();
    // spans of equal consecutive groups
    let mut spans: Vec<(usize, usize)> = Vec::new();
    let mut start = 0;
    for i in 1..=cols.len() {
        if i == cols.len() || cols[i].group != cols[start].group {
            spans.push((start, i));
            start = i;
        }
    }
    for &(a, b) in &spans {
        let need = len(&cols[a].group);
        let have: usize = widths[a..b].iter().sum::<usize>() + 2 * (b - a - 1);
        // spread what the label needs beyond the columns over them, evenly
        for k in 0..need.saturating_sub(have) {
            widths[b - 1 - k % (b - a)] += 1;
        }
    }
    let sep = "  ";
    let mut out = String::new();
    // group line
    let mut line = String::new();
    for (n, &(a, b)) in spans.iter().enumerate() {
        let w: usize = widths[a..b].iter().sum::<usize>() + 2 * (b - a - 1);
        if n > 0 {
            line.push_str(sep);
        }
        if a == 0 {
            let _ = write!(line, "{:<w$}", cols[a].group);
        } else {
            // centred over its columns
            let g = len(&cols[a].group);
            let left = (w - g) / 2;
            let _ =
                write!(line, "{}{}{}", " ".repeat(left), cols[a].group, " ".repeat(w - g - left));
        }
    }
    out.push_str(line.trim_end());
    out.push('\n');
    let row = |cells: Vec<&str>| {
        let mut line = String::new();
        for (i, (c, w)) in cells.iter().zip(&widths).enumerate() {
            if i > 0 {
                line.push_str(sep);
            }
            if i == 0 {
                let _ = write!(line, "{c:<w$}");
            } else {
                let _ = write!(line, "{c:>w$}");
            }
        }
        line.trim_end().to_owned() + "\n"
    };
    out.push_str(&row(cols.iter().map(|c| c.head.as_str()).collect()));
    let total: usize = widths.iter().sum::<usize>() + 2 * (widths.len().saturating_sub(1));
    out.push_str(&"-".repeat(total));
    out.push('\n');
    let rows = cols.first().map_or(0, |c| c.cells.len());
    for r in 0..rows {
        out.push_str(&row(cols.iter().map(|c| c.cells[r].as_str()).collect()));
    }
    out
}

/// The revolute unit, the prismatic one, or both (`"rad | m"`), for the
/// joint types `robot` has: the label of a quantity in joint space.
pub(crate) fn joint_unit(robot: &Robot, revolute: &str, prismatic: &str) -> String {
    let has = |kind: JointType| robot.joints.iter().any(|j| j.joint_type == kind);
    match (has(JointType::Revolute), has(JointType::Prismatic)) {
        (true, true) => format!("{revolute} | {prismatic}"),
        (false, true) => prismatic.to_owned(),
        _ => revolute.to_owned(),
    }
}

/// One end of a line: the tool point (m) and its roll, pitch, yaw (rad).
struct LineEnd {
    xyz: [f64; 3],
    rpy: [f64; 3],
}

/// The start and the end of `line`, as the report prints them.
fn line_ends(line: &CartesianLine) -> [LineEnd; 2] {
    [line.start(), line.end()].map(|(p, r)| LineEnd { xyz: [p.x, p.y, p.z], rpy: rpy(&r) })
}

fn mm3(v: &[f64; 3]) -> String {
    let m = v.map(|x| fixed(x * 1e3, 1));
    format!("({}, {}, {}) mm", m[0], m[1], m[2])
}

fn deg3(v: &[f64; 3]) -> String {
    let d = v.map(|x| fixed(x.to_degrees(), 1));
    format!("({}, {}, {}) deg", d[0], d[1], d[2])
}

/// `0.00` rather than `-0.00`.
pub fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_owned()
    } else {
        s
    }
}

fn short(v: f64) -> String {
    let s = format!("{v}");
    if s == "-0" {
        "0".to_owned()
    } else {
        s
    }
}

impl Report<'_> {
    /// The revolute or prismatic unit, or both, for the joints present.
    fn unit(&self, revolute: &str, prismatic: &str) -> String {
        joint_unit(self.robot, revolute, prismatic)
    }

    fn path_text(&self) -> String {
        let list = |v: &[f64]| v.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>().join(", ");
        match self.motion {
            Motion::Line { line, start: line_start } => {
                let [start, end] = line_ends(line);
                let branch = match line_start {
                    LineStart::Elbow(Elbow::Down) => "elbow down".to_owned(),
                    LineStart::Elbow(Elbow::Up) => "elbow up".to_owned(),
                    LineStart::Joints(q) => {
                        format!("by Newton's method from [{}] ({})", list(q), self.unit("rad", "m"))
                    }
                };
                format!(
                    "line from {} rpy {}\n           to   {} rpy {}\n           {:.1} mm, \
                     turning {:.1} deg, {branch}",
                    mm3(&start.xyz),
                    deg3(&start.rpy),
                    mm3(&end.xyz),
                    deg3(&end.rpy),
                    line.length() * 1e3,
                    line.angle().to_degrees(),
                )
            }
            Motion::Joint(p) => {
                format!(
                    "joint space from [{}]\n           to   [{}] ({})",
                    list(&p.from),
                    list(&p.to),
                    self.unit("rad", "m")
                )
            }
        }
    }

    fn profile_text(&self) -> String {
        let p = self.motion.profile();
        let (speed, acc) = match self.motion {
            Motion::Line { line, .. } if line.translates() => ("m/s", "m/s²"),
            Motion::Line { .. } => ("rad/s", "rad/s²"),
            Motion::Joint(_) => ("rad/s", "rad/s²"),
        };
        let whose = match self.motion {
            Motion::Joint(_) => " (of the joint that moves farthest)",
            Motion::Line { .. } => "",
        };
        format!(
            "{}, duration {:.3} s, peak speed {:.4} {speed}, peak acceleration {:.4} {acc}{whose}",
            p.kind(),
            p.duration(),
            p.peak_speed(),
            p.peak_acceleration()
        )
    }

    fn loads_text(&self) -> String {
        let mut parts = Vec::new();
        for l in &self.scenario.loads {
            let mut what = Vec::new();
            let p = &l.load.payload;
            if p.mass != 0.0 {
                what.push(format!("payload {} kg", short(p.mass)));
            }
            let f = l.load.tool_force;
            if f.iter().any(|x| *x != 0.0) {
                what.push(format!("tool force ({}, {}, {}) N", short(f.x), short(f.y), short(f.z)));
            }
            let m = l.load.tool_moment;
            if m.iter().any(|x| *x != 0.0) {
                what.push(format!(
                    "tool moment ({}, {}, {}) N·m",
                    short(m.x),
                    short(m.y),
                    short(m.z)
                ));
            }
            if what.is_empty() {
                what.push("no load".to_owned());
            }
            parts.push(format!("{}: {}", l.name, what.join(", ")));
        }
        parts.join("\n           ")
    }

    /// ` 1 waist`, ...: the first column of the tables.
    pub fn joint_labels(&self) -> Vec<String> {
        self.robot
            .joint_names
            .iter()
            .zip(&self.robot.joints)
            .enumerate()
            .map(|(i, (name, j))| {
                let mark = if j.joint_type == JointType::Prismatic { " (P)" } else { "" };
                format!("{:>2} {name}{mark}", i + 1)
            })
            .collect()
    }

    /// The lines that say what ran: scenario, robot, base, dynamics, path,
    /// profile, samples, loads.
    pub fn header(&self) -> String {
        let s = self.scenario;
        let r = self.robot;
        let mut out = String::new();
        let duration = self.motion.duration();
        let _ = writeln!(out, "scenario:  {}", s.file);
        let _ = writeln!(
            out,
            "robot:     {}, {} joints, {:.3} kg, from {}",
            r.name,
            r.dof(),
            r.total_mass(),
            self.robot_file
        );
        let _ = writeln!(
            out,
            "base:      xyz {}, rpy {}{}",
            mm3(&r.base.xyz),
            deg3(&r.base.rpy),
            if s.base.is_some() { " (the scenario's)" } else { " (the robot file's)" }
        );
        let _ = writeln!(out, "dynamics:  {}", self.solver.describe(r.dof()));
        let _ = writeln!(out, "path:      {}", self.path_text());
        let _ = writeln!(out, "profile:   {}", self.profile_text());
        let _ = writeln!(
            out,
            "samples:   {} over {:.3} s (every {:.3} ms)",
            s.samples,
            duration,
            duration / (s.samples - 1) as f64 * 1e3
        );
        let _ = writeln!(out, "loads:     {}", self.loads_text());
        out
    }

    /// The text report.
    pub fn text(&self) -> String {
        let r = self.robot;
        let mut out = self.header();
        out.push('\n');

        let labels = self.joint_labels();
        let first = |group: &str| Col {
            group: group.to_owned(),
            head: "joint".to_owned(),
            cells: labels.clone(),
        };
        let per_joint = |f: &dyn Fn(&JointStatistics) -> f64| -> Vec<String> {
            self.results
                .first()
                .map(|res| res.joints.iter().map(|j| fixed(f(j), 2)).collect())
                .unwrap_or_default()
        };
        let per_load = |group: String, f: &dyn Fn(&JointStatistics) -> f64| -> Vec<Col> {
            self.names
                .iter()
                .zip(self.results)
                .map(|(name, res)| Col {
                    group: group.clone(),
                    head: name.clone(),
                    cells: res.joints.iter().map(|j| fixed(f(j), 2)).collect(),
                })
                .collect()
        };
        let torque = self.unit("N·m", "N");
        let _ = writeln!(
            out,
            "Table 2: largest |velocity| and |acceleration| per joint; largest |torque| and \
             energy ∫|τ q̇| dt per load"
        );
        let mut cols = vec![
            first(""),
            Col {
                group: "velocity".to_owned(),
                head: format!("({})", self.unit("rad/s", "m/s")),
                cells: per_joint(&|j| j.max_velocity),
            },
            Col {
                group: "acceleration".to_owned(),
                head: format!("({})", self.unit("rad/s²", "m/s²")),
                cells: per_joint(&|j| j.max_acceleration),
            },
        ];
        cols.extend(per_load(format!("max torque ({torque})"), &|j| j.max_torque));
        cols.extend(per_load("energy (J)".to_owned(), &|j| j.energy));
        out.push_str(&render(&cols));
        out.push('\n');

        let _ = writeln!(out, "Motor sizing: per load, the RMS torque and the peak |power|");
        let mut cols = vec![first("")];
        cols.extend(per_load(format!("RMS torque ({torque})"), &|j| j.rms_torque));
        cols.extend(per_load("peak power (W)".to_owned(), &|j| j.peak_power));
        out.push_str(&render(&cols));
        out.push('\n');

        let has_limits = r.joints.iter().any(|j| {
            let l = &j.limits;
            l.position.is_some()
                || l.velocity.is_some()
                || l.acceleration.is_some()
                || l.effort.is_some()
        });
        let violations: Vec<(&String, &LimitViolation)> = self
            .names
            .iter()
            .zip(self.results)
            .flat_map(|(n, res)| res.violations.iter().map(move |v| (n, v)))
            .collect();
        if !has_limits {
            let _ = writeln!(out, "Limits: none checked (the robot file gives no joint limits)");
        } else if violations.is_empty() {
            let _ = writeln!(out, "Limits: none exceeded");
        } else {
            let _ = writeln!(out, "Limit violations ({}):", violations.len());
            for (name, v) in violations {
                let _ = writeln!(out, "  {name}: {v} (by {:.4})", v.excess());
            }
        }
        write_file_list(&mut out, self.files);
        out
    }

    /// The JSON report.
    pub fn json(&self) -> Result<String, String> {
        finish_json(self.value())
    }

    /// The JSON report as a value.
    pub fn value(&self) -> Value {
        let r = self.robot;
        let s = self.scenario;
        let p = self.motion.profile();
        let path = match self.motion {
            Motion::Line { line, start: line_start } => {
                let [start, end] = line_ends(line);
                let mut path = json!({
                    "kind": "line",
                    "from": {"xyz": start.xyz, "rpy": start.rpy},
                    "to": {"xyz": end.xyz, "rpy": end.rpy},
                    "length": line.length(),
                    "angle": line.angle(),
                });
                let (key, value) = match line_start {
                    LineStart::Elbow(Elbow::Down) => ("elbow", json!("down")),
                    LineStart::Elbow(Elbow::Up) => ("elbow", json!("up")),
                    LineStart::Joints(q) => ("start", json!(q)),
                };
                if let Some(fields) = path.as_object_mut() {
                    fields.insert(key.to_owned(), value);
                }
                path
            }
            Motion::Joint(jp) => json!({"kind": "joint", "from": jp.from, "to": jp.to}),
        };
        let loads: Vec<Value> = self
            .scenario
            .loads
            .iter()
            .zip(self.results)
            .map(|(l, res)| {
                let joints: Vec<Value> = res
                    .joints
                    .iter()
                    .zip(&r.joint_names)
                    .map(|(j, name)| {
                        json!({
                            "name": name,
                            "max_velocity": j.max_velocity,
                            "max_acceleration": j.max_acceleration,
                            "max_torque": j.max_torque,
                            "rms_torque": j.rms_torque,
                            "peak_power": j.peak_power,
                            "energy": j.energy,
                            "net_work": j.net_work,
                            "min_position": j.min_position,
                            "max_position": j.max_position,
                        })
                    })
                    .collect();
                let violations: Vec<Value> = res
                    .violations
                    .iter()
                    .map(|v| {
                        json!({
                            "joint": v.joint + 1,
                            "kind": limit_name(v.kind),
                            "value": v.value,
                            "limit": v.limit,
                            "excess": v.excess(),
                            "time": v.time,
                            "first_time": v.first_time,
                            "samples": v.samples,
                        })
                    })
                    .collect();
                let pl = &l.load.payload;
                json!({
                    "name": l.name,
                    "payload": {"mass": pl.mass, "com": pl.com},
                    "tool_force": [l.load.tool_force.x, l.load.tool_force.y, l.load.tool_force.z],
                    "tool_moment": [l.load.tool_moment.x, l.load.tool_moment.y, l.load.tool_moment.z],
                    "joints": joints,
                    "total_energy": res.joints.iter().map(|j| j.energy).sum::<f64>(),
                    "violations": violations,
                })
            })
            .collect();
        json!({
            "scenario": s.file,
            "robot": r.name,
            "robot_file": self.robot_file,
            "dof": r.dof(),
            "dynamics": self.solver.name(),
            "dynamics_detail": self.solver.describe(r.dof()),
            "base": {"xyz": r.base.xyz, "rpy": r.base.rpy},
            "samples": s.samples,
            "duration": self.motion.duration(),
            "path": path,
            "profile": {
                "kind": kind_name(p.kind()),
                "duration": p.duration(),
                "peak_speed": p.peak_speed(),
                "peak_acceleration": p.peak_acceleration(),
            },
            "loads": loads,
            "files": self.files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>(),
        })
    }
}

/// A JSON report as text: an error if any value is not a finite number
/// (NaN and infinities would be `null`), `-0.0` printed as `0.0`.
/// The closing "Wrote N files:" list of a text report (nothing for none).
pub fn write_file_list(out: &mut String, files: &[PathBuf]) {
    if !files.is_empty() {
        let _ = writeln!(out, "\nWrote {} files:", files.len());
        for f in files {
            let _ = writeln!(out, "  {}", f.display());
        }
    }
}

pub fn finish_json(value: Value) -> Result<String, String> {
    if let Some(where_) = first_non_number(&value, "") {
        return Err(format!("internal error: a non-finite value in the report at {where_}"));
    }
    let value = positive_zero(value);
    serde_json::to_string_pretty(&value).map(|s| s + "\n").map_err(|e| e.to_string())
}

/// `-0.0` printed as `0.0`.
fn positive_zero(v: Value) -> Value {
    match v {
        Value::Number(n) if n.as_f64() == Some(0.0) && n.is_f64() => json!(0.0),
        Value::Array(items) => Value::Array(items.into_iter().map(positive_zero).collect()),
        Value::Object(map) => {
            Value::Object(map.into_iter().map(|(k, x)| (k, positive_zero(x))).collect())
        }
        other => other,
    }
}

/// serde_json turns NaN and infinities into `null`: the report has no
/// `null`, so any is a non-finite number that slipped through.
fn first_non_number(v: &Value, at: &str) -> Option<String> {
    match v {
        Value::Null => Some(at.to_owned()),
        Value::Number(n) if n.as_f64().is_some_and(|x| !x.is_finite()) => Some(at.to_owned()),
        Value::Array(items) => {
            items.iter().enumerate().find_map(|(i, x)| first_non_number(x, &format!("{at}[{i}]")))
        }
        Value::Object(map) => {
            map.iter().find_map(|(k, x)| first_non_number(x, &format!("{at}.{k}")))
        }
        _ => None,
    }
}
