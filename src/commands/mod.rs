//! One function per subcommand; each returns what to print or the error line.

mod strict_json;
mod urdf;

pub use urdf::convert_to_urdf;

use robodyn::kinematics::{Kinematics, ToolKinematics};
use robodyn::loader::urdf::UrdfOptions;
use robodyn::loader::yaml::first_joint_value_error;
use robodyn::nalgebra::{SMatrix, SVector};
use robodyn::{DynamicNewtonEuler, Dynamics, JointType, MassMatrixDefect, NewtonEuler, Robot};
use robodyn_codegen::stats::OpCounts;
use serde_json::{json, Map, Value};
use std::fmt::Write as _;
use std::path::Path;

/// The robot file at `path`, YAML or URDF by its extension (the URDF
/// options refused for a YAML file).
pub fn load_robot(path: &Path, options: &UrdfOptions) -> Result<Robot, String> {
    let written = path.display().to_string();
    robodyn_codegen::load_with(path, &written, options).map_err(|e| e.to_string())
}

/// `robodyn check`.
pub fn check(path: &Path, options: &UrdfOptions) -> Result<String, String> {
    if robodyn::loader::RobotFormat::of(path).map_err(|e| e.to_string())?
        == robodyn::loader::RobotFormat::Urdf
    {
        return urdf::check(path, options);
    }
    let robot = load_robot(path, options)?;
    let mut out = String::new();
    let _ = writeln!(out, "{}: valid robot file", path.display());
    let _ = writeln!(out, "name:       {}", robot.name);
    if let Some(description) = &robot.description {
        let _ = writeln!(out, "about:      {description}");
    }
    let _ = writeln!(out, "convention: {:?} D-H", robot.convention);
    let _ = writeln!(out, "joints:     {}", robot.dof());
    let _ = writeln!(out, "total mass: {:.3} kg", robot.total_mass());
    let _ = writeln!(
        out,
        "\n  #  name          type        a [m]  alpha [deg]     d [m]  theta/offset"
    );
    for (i, (joint, name)) in robot.joints.iter().zip(&robot.joint_names).enumerate() {
        let (kind, variable) = match joint.joint_type {
            JointType::Revolute => ("revolute", format!("q + {:.4} rad", joint.offset)),
            JointType::Prismatic => (
                "prismatic",
                format!("theta {:.4} rad, d = q + {:.4} m", joint.theta, joint.offset),
            ),
        };
        let _ = writeln!(
            out,
            "{:>3}  {:<12}  {:<9} {:>8.4}  {:>11.3}  {:>8.4}  {}  (link {:.3} kg)",
            i + 1,
            name,
            kind,
            joint.a,
            joint.alpha.to_degrees(),
            joint.d,
            variable,
            joint.link.mass
        );
    }
    if let Some(warning) = singular_mass_matrix(&robot) {
        let _ = writeln!(out, "\nwarning: {warning}");
    }
    if robot.joints.iter().any(|j| j.motor.is_some()) {
        let _ = writeln!(
            out,
            "\nnote: motor reflected inertia (gear_ratio² × inertia) has no URDF element: \
             `robodyn convert --to urdf` leaves it out (in a comment)"
        );
    }
    Ok(out)
}

/// Why `M(q)` has no inverse at `q = 0`, if it has none
/// ([`DynamicNewtonEuler::mass_matrix_defect`]): forward dynamics and `M⁻¹`
/// do not exist for it.
pub fn singular_mass_matrix(robot: &Robot) -> Option<String> {
    let defect = DynamicNewtonEuler::new(robot).mass_matrix_defect()?;
    let Some(joint) = defect.joint() else {
        return Some(
            "the mass matrix at q = 0 is not finite: the robot's values are too large for f64"
                .to_string(),
        );
    };
    let name = robot.joint_names.get(joint).map_or("", String::as_str);
    let why = format!("joint {} ({name}) {}", joint + 1, defect.what_the_joint_does());
    let state = match defect {
        // Its pivot may still be exact (a tiny joint after a huge one): a
        // robot file this lopsided has a wrong unit more often than not.
        MassMatrixDefect::Negligible { .. } => format!("as good as singular at q = 0 ({why})"),
        _ => format!(
            "singular at q = 0 ({why}), so forward dynamics and M⁻¹ do not exist (`eval` refuses \
             them, `generate` and `#[robot_dynamics]` refuse the robot, `simulate` stops)"
        ),
    };
    Some(format!("the mass matrix is {state}: {}", defect.remedy()))
}

/// Where in `value` the first `null` is (`tau[1]`, `M[0][2]`), if any.
fn first_null(value: &Value) -> Option<String> {
    match value {
        Value::Null => Some(String::new()),
        Value::Array(items) => items
            .iter()
            .enumerate()
            .find_map(|(i, item)| first_null(item).map(|rest| format!("[{i}]{rest}"))),
        Value::Object(fields) => fields.iter().find_map(|(key, item)| {
            first_null(item).map(|rest| {
                if rest.is_empty() || rest.starts_with('[') {
                    format!("{key}{rest}")
                } else {
                    format!("{key}.{rest}")
                }
            })
        }),
        _ => None,
    }
}

fn read_vector(state: &Value, key: &str, index: usize, dof: usize) -> Result<Vec<f64>, String> {
    let values = state
        .get(key)
        .and_then(Value::as_array)
        .ok_or_else(|| format!("states[{index}].{key} is missing or not an array"))?;
    if values.len() != dof {
        return Err(format!(
            "states[{index}].{key} has {} entries, the robot has {dof} joints",
            values.len()
        ));
    }
    values
        .iter()
        .enumerate()
        .map(|(j, v)| {
            v.as_f64()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("states[{index}].{key}[{j}] is not a finite number"))
        })
        .collect()
}

/// `robodyn eval`.
pub fn eval(
    robot_path: &Path,
    states_path: &Path,
    options: &UrdfOptions,
) -> Result<String, String> {
    let robot = load_robot(robot_path, options)?;
    let text = std::fs::read_to_string(states_path)
        .map_err(|e| format!("{}: cannot read file: {e}", states_path.display()))?;
    let input: Value = strict_json::from_str(&text).map_err(|e| {
        format!("{}:{}:{}: invalid JSON: {e}", states_path.display(), e.line(), e.column())
    })?;
    let states = input
        .get("states")
        .and_then(Value::as_array)
        .ok_or_else(|| format!("{}: expected {{\"states\": [...]}}", states_path.display()))?;
    let file = states_path.display();
    let solver = DynamicNewtonEuler::new(&robot);
    let dof = solver.dof();
    let fixed_size = fixed_size_fields(&robot)?;
    let mut results = Vec::with_capacity(states.len());
    let mismatch = |e: robodyn::DofMismatch| e.to_string();
    for (index, state) in states.iter().enumerate() {
        let in_file = |e: String| format!("{file}: {e}");
        let q = read_vector(state, "q", index, dof).map_err(in_file)?;
        if let Some((j, why)) = first_joint_value_error(&robot, &q) {
            return Err(in_file(format!("states[{index}].q[{j}] = {why}")));
        }
        let qd = read_vector(state, "qd", index, dof).map_err(in_file)?;
        let qdd = read_vector(state, "qdd", index, dof).map_err(in_file)?;
        let applied_tau = match state.get("applied_tau") {
            Some(_) => Some(read_vector(state, "applied_tau", index, dof).map_err(in_file)?),
            None => None,
        };
        let mass = solver.mass_matrix(&q).map_err(mismatch)?;
        let rows: Vec<&[f64]> = mass.chunks(dof).collect();
        let mut result = json!({
            "q": q,
            "qd": qd,
            "qdd": qdd,
            "tau": solver.inverse_dynamics(&q, &qd, &qdd).map_err(mismatch)?,
            "M": rows,
            "V": solver.coriolis(&q, &qd).map_err(mismatch)?,
            "G": solver.gravity(&q).map_err(mismatch)?,
        });
        if let (Some(applied_tau), Value::Object(fields)) = (&applied_tau, &mut result) {
            fields.insert("applied_tau".into(), json!(applied_tau));
        }
        if let (Some(fixed_size), Value::Object(fields)) = (&fixed_size, &mut result) {
            let joints = Joints { q: &q, qd: &qd, qdd: &qdd, applied_tau: applied_tau.as_deref() };
            fields.extend(
                fixed_size(&joints)
                    .map_err(|e| format!("{}: states[{index}]: {e}", states_path.display()))?,
            );
        }
        // `json!` writes a NaN or an infinity as `null`: finite inputs whose
        // results overflow `f64` (velocities of 1e200, say).
        if let Some(field) = first_null(&result) {
            return Err(format!(
                "{file}: states[{index}]: {field} is not a finite number (the state's values, \
                 or the robot file's, are too large for f64)"
            ));
        }
        results.push(result);
    }
    let output = json!({ "robot": robot.name, "states": results });
    serde_json::to_string_pretty(&output).map(|s| s + "\n").map_err(|e| e.to_string())
}

/// One `eval` state's joint values, each of the robot's joint count
/// (checked when read).
struct Joints<'a> {
    q: &'a [f64],
    qd: &'a [f64],
    qdd: &'a [f64],
    applied_tau: Option<&'a [f64]>,
}

/// The fields of one `eval` state computed with a joint count fixed at
/// compile time.
type FixedSizeFields = Box<dyn Fn(&Joints<'_>) -> Result<Map<String, Value>, String>>;

/// The generic kinematics and solver of `robot` (`Kinematics::<N>`,
/// `NewtonEuler::<N>`, its joint count dispatched to the const generic here,
/// 1 to 12 as for `analyze`), as the fields `eval` adds per state; `None`
/// for a robot of more joints.
fn fixed_size_fields(robot: &Robot) -> Result<Option<FixedSizeFields>, String> {
    macro_rules! by_dof {
        ($($n:literal)*) => {
            match robot.dof() {
                $($n => {
                    let kinematics = Kinematics::<$n>::from_robot(robot).map_err(|e| e.to_string())?;
                    let solver = NewtonEuler::<$n>::new(robot).map_err(|e| e.to_string())?;
                    Ok(Some(Box::new(move |joints| {
                        let mut fields = tool_fields(&kinematics, joints.q, joints.qd);
                        fields.extend(dynamics_fields(&solver, joints)?);
                        Ok(fields)
                    })))
                })*
                _ => Ok(None),
            }
        };
    }
    by_dof!(1 2 3 4 5 6 7 8 9 10 11 12)
}

/// `tool_pose` (`{"rotation": rows, "translation"}`), `tool_jacobian` (6
/// rows, `vx vy vz wx wy wz`) and `tool_bias_acceleration` (`Jd qd`) at one
/// state, whose `q` and `qd` have `N` entries (checked by the caller).
fn tool_fields<const N: usize>(
    kinematics: &impl ToolKinematics<N>,
    q: &[f64],
    qd: &[f64],
) -> Map<String, Value> {
    let q = SVector::<f64, N>::from_iterator(q.iter().copied());
    let qd = SVector::<f64, N>::from_iterator(qd.iter().copied());
    let pose = kinematics.tool_pose(&q);
    let mut fields = Map::new();
    fields.insert(
        "tool_pose".into(),
        json!({
            "rotation": rows(&pose.rotation.to_rotation_matrix().into_inner()),
            "translation": pose.translation.vector.as_slice(),
        }),
    );
    fields.insert("tool_jacobian".into(), json!(rows(&kinematics.tool_jacobian(&q))));
    fields.insert(
        "tool_bias_acceleration".into(),
        json!(kinematics.tool_bias_acceleration(&q, &qd).as_slice()),
    );
    fields
}

/// `M_inverse` (rows), `dtau_dq` and `dtau_dqd` (rows, `[i][j]` = d tau_i /
/// d q_j) and, when the state gives `applied_tau`, `forward_dynamics` (the
/// `qdd` those torques produce) at one state of `N` joints; an error when
/// `M(q)` is singular, so that neither exists.
fn dynamics_fields<const N: usize>(
    solver: &impl Dynamics<N>,
    joints: &Joints<'_>,
) -> Result<Map<String, Value>, String> {
    let vector = |values: &[f64]| SVector::<f64, N>::from_iterator(values.iter().copied());
    let (q, qd, qdd) = (vector(joints.q), vector(joints.qd), vector(joints.qdd));
    let mut fields = Map::new();
    let inverse = solver.mass_matrix_inverse(&q);
    if !inverse.iter().all(|x| x.is_finite()) {
        return Err("the mass matrix M(q) is singular (a joint that moves no mass and no motor \
             inertia, or only what the joints after it can move back; `robodyn check` names \
             such a joint at q = 0): M_inverse and forward_dynamics do not exist"
            .into());
    }
    if let Some(applied_tau) = joints.applied_tau {
        let forward = solver.forward_dynamics(&q, &qd, &vector(applied_tau));
        fields.insert("forward_dynamics".into(), json!(forward.as_slice()));
    }
    fields.insert("M_inverse".into(), json!(rows(&inverse)));
    let (dtau_dq, dtau_dqd) = solver.inverse_dynamics_derivatives(&q, &qd, &qdd);
    fields.insert("dtau_dq".into(), json!(rows(&dtau_dq)));
    fields.insert("dtau_dqd".into(), json!(rows(&dtau_dqd)));
    Ok(fields)
}

/// A matrix as a list of its rows.
fn rows<const R: usize, const C: usize>(matrix: &SMatrix<f64, R, C>) -> Vec<Vec<f64>> {
    matrix.row_iter().map(|row| row.iter().copied().collect()).collect()
}

/// `robodyn generate`.
/// `text` written to `output` (and nothing to print), or returned to be
/// printed when there is no `output`.
fn write_or_return(output: Option<&Path>, text: String) -> Result<String, String> {
    match output {
        Some(path) => {
            std::fs::write(path, &text)
                .map_err(|e| format!("{}: cannot write file: {e}", path.display()))?;
            Ok(String::new())
        }
        None => Ok(text),
    }
}

pub fn generate(
    robot_path: &Path,
    output: Option<&Path>,
    stats: bool,
    json: bool,
    options: &UrdfOptions,
) -> Result<String, String> {
    let written = robot_path.display().to_string();
    let robot = load_robot(robot_path, options)?;
    let generated =
        robodyn_codegen::GeneratedRobot::new(&robot, &written).map_err(|e| e.to_string())?;
    let text = if stats {
        let alternatives = robodyn_codegen::alternatives(&robot, &written);
        if json {
            let mut map = serde_json::Map::new();
            let entry = |c: OpCounts| {
                json!({"add": c.add, "mul": c.mul, "div": c.div, "trig": c.trig,
                       "neg": c.neg, "total": c.total()})
            };
            for f in &generated.functions {
                map.insert(f.name.to_string(), entry(f.counts));
            }
            let alternatives: serde_json::Map<String, Value> =
                alternatives.iter().map(|a| (a.name.to_string(), entry(a.counts))).collect();
            map.insert("not_emitted".to_string(), Value::Object(alternatives));
            serde_json::to_string_pretty(&Value::Object(map)).map_err(|e| e.to_string())? + "\n"
        } else {
            let mut out = format!(
                "{} ({} joints, {written})\n{:<28} {:>6} {:>6} {:>4} {:>5} {:>6}\n",
                robot.name, generated.dof, "function", "add", "mul", "div", "trig", "total"
            );
            for f in &generated.functions {
                let c = f.counts;
                let _ = writeln!(
                    out,
                    "{:<28} {:>6} {:>6} {:>4} {:>5} {:>6}",
                    f.name,
                    c.add,
                    c.mul,
                    c.div,
                    c.trig,
                    c.total()
                );
            }
            out.push_str("\nnot emitted, traced for comparison:\n");
            for a in &alternatives {
                let c = a.counts;
                let instead = generated.functions.iter().find(|f| f.name == a.emitted_instead);
                let _ = writeln!(
                    out,
                    "{}: {} add, {} mul, {} div, {} trig, {} total (emitted `{}`: {})",
                    a.description,
                    c.add,
                    c.mul,
                    c.div,
                    c.trig,
                    c.total(),
                    a.emitted_instead,
                    instead.map_or(0, |f| f.counts.total())
                );
            }
            out
        }
    } else {
        generated.file().map_err(|e| e.to_string())?
    };
    write_or_return(output, text)
}
