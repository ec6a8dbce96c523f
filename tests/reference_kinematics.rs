//! The tool kinematics (`ToolKinematics`: `tool_pose`, `tool_jacobian`,
//! `tool_bias_acceleration`) against Pinocchio 4.1.0's, for every robot of
//! `robots/`: the code `#[robot_dynamics]` generates, the generic
//! `Kinematics::<N>` and `robodyn eval`'s tool fields.
//!
//! The reference files, `tests/data/reference/kinematics/ROBOT.json`, are
//! written by `bash benches/pinocchio/run.sh kinematics-reference` from a
//! Pinocchio model built from the robot file's D-H table (not from robodyn's
//! body chain), with a frame at the tool: the pose, the
//! `LOCAL_WORLD_ALIGNED` frame Jacobian and the classical acceleration at
//! `qdd = 0` (`definitions` in each file). Every robot must have one: a
//! missing file fails its tests.

use robodyn::kinematics::{Kinematics, ToolKinematics};
use robodyn::nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};
use robodyn_testkit::{assert_close, robot, with_bundled_robots, workspace_dir, BUNDLED_ROBOTS};
use serde_json::Value;
use std::path::PathBuf;

/// Entry by entry, the closeness rule's scale being each quantity's own
/// largest entry (and 1).
const TOLERANCE: f64 = 1e-12;

/// The states of each reference file.
const STATES: usize = 20;

fn reference_path(name: &str) -> PathBuf {
    workspace_dir().join(format!("tests/data/reference/kinematics/{name}.json"))
}

fn read_json(path: &std::path::Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (written by `bash benches/pinocchio/run.sh kinematics-reference`)",
            path.display()
        )
    });
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The reference file of `name`, its header checked: the robot file it
/// claims, `N` joints, [`STATES`] states, Pinocchio 4.1.0.
fn reference<const N: usize>(name: &str) -> Value {
    let data = read_json(&reference_path(name));
    assert_eq!(data["robot"], name, "{name}: robot");
    assert_eq!(data["source"], format!("robots/{name}.yaml"), "{name}: source");
    assert_eq!(data["dof"], N, "{name}: dof");
    assert_eq!(data["versions"]["pinocchio"], "4.1.0", "{name}: Pinocchio version");
    let states = data["states"].as_array().unwrap_or_else(|| panic!("{name}: states"));
    assert_eq!(states.len(), STATES, "{name}: states");
    assert_eq!(data["count"], STATES, "{name}: count");
    data
}

fn numbers(value: &Value, what: &str) -> Vec<f64> {
    value
        .as_array()
        .unwrap_or_else(|| panic!("{what}: not an array"))
        .iter()
        .map(|x| x.as_f64().unwrap_or_else(|| panic!("{what}: {x} is not a number")))
        .collect()
}

fn vector<const N: usize>(value: &Value, what: &str) -> SVector<f64, N> {
    let entries = numbers(value, what);
    assert_eq!(entries.len(), N, "{what}: entries");
    SVector::from_column_slice(&entries)
}

/// A matrix given as a list of rows.
fn matrix<const R: usize, const C: usize>(value: &Value, what: &str) -> SMatrix<f64, R, C> {
    let rows = value.as_array().unwrap_or_else(|| panic!("{what}: not a list of rows"));
    assert_eq!(rows.len(), R, "{what}: rows");
    let mut out = SMatrix::<f64, R, C>::zeros();
    for (i, row) in rows.iter().enumerate() {
        out.set_row(i, &vector::<C>(row, what).transpose());
    }
    out
}

/// One state's tool kinematics, read from a reference file or from
/// `robodyn eval`'s output (the same field names and layout).
struct Tool<const N: usize> {
    rotation: Matrix3<f64>,
    translation: Vector3<f64>,
    jacobian: SMatrix<f64, 6, N>,
    bias_acceleration: Vector6<f64>,
}

impl<const N: usize> Tool<N> {
    fn read(state: &Value, what: &str) -> Self {
        Tool {
            rotation: matrix(&state["tool_pose"]["rotation"], &format!("{what}: rotation")),
            translation: vector(
                &state["tool_pose"]["translation"],
                &format!("{what}: translation"),
            ),
            jacobian: matrix(&state["tool_jacobian"], &format!("{what}: tool_jacobian")),
            bias_acceleration: vector(
                &state["tool_bias_acceleration"],
                &format!("{what}: tool_bias_acceleration"),
            ),
        }
    }

    fn of(kinematics: &impl ToolKinematics<N>, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> Self {
        let pose = kinematics.tool_pose(q);
        Tool {
            rotation: pose.rotation.to_rotation_matrix().into_inner(),
            translation: pose.translation.vector,
            jacobian: kinematics.tool_jacobian(q),
            bias_acceleration: kinematics.tool_bias_acceleration(q, qd),
        }
    }

    #[track_caller]
    fn assert_matches(&self, reference: &Self, what: &str) {
        assert_close(&self.rotation, &reference.rotation, TOLERANCE, &format!("{what}: rotation"));
        assert_close(
            &self.translation,
            &reference.translation,
            TOLERANCE,
            &format!("{what}: translation"),
        );
        assert_close(
            &self.jacobian,
            &reference.jacobian,
            TOLERANCE,
            &format!("{what}: tool_jacobian"),
        );
        assert_close(
            &self.bias_acceleration,
            &reference.bias_acceleration,
            TOLERANCE,
            &format!("{what}: tool_bias_acceleration"),
        );
    }
}

/// `kinematics` on every state of `name`'s reference file.
fn check<const N: usize>(name: &str, kinematics: &impl ToolKinematics<N>, side: &str) {
    let data = reference::<N>(name);
    for (index, state) in data["states"].as_array().into_iter().flatten().enumerate() {
        let what = format!("{name} {side} state {index}");
        let q = vector::<N>(&state["q"], &format!("{what}: q"));
        let qd = vector::<N>(&state["qd"], &format!("{what}: qd"));
        Tool::of(kinematics, &q, &qd).assert_matches(&Tool::read(state, &what), &what);
    }
}

macro_rules! reference_kinematics {
    ($($name:ident => $type:ident, $n:literal, $file:literal;)*) => {$(
        mod $name {
            use super::*;

            #[robodyn::robot_dynamics($file)]
            struct $type;

            #[test]
            fn generated_matches_reference() {
                check::<$n>(stringify!($name), &$type, "generated");
            }

            #[test]
            fn generic_matches_reference() {
                let name = stringify!($name);
                let kinematics = Kinematics::<$n>::from_robot(&robot(name)).expect("joint count");
                check::<$n>(name, &kinematics, "generic");
            }

            #[test]
            fn eval_matches_reference() {
                eval_matches::<$n>(stringify!($name));
            }
        }
    )*};
}

with_bundled_robots!(reference_kinematics);

/// `robodyn eval` on the reference states (`qdd = 0`): its tool fields.
fn eval_matches<const N: usize>(name: &str) {
    let data = reference::<N>(name);
    let states: Vec<Value> = data["states"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|s| serde_json::json!({"q": s["q"], "qd": s["qd"], "qdd": vec![0.0; N]}))
        .collect();
    let input = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}.kinematics.json"));
    std::fs::write(&input, serde_json::json!({ "states": states }).to_string())
        .unwrap_or_else(|e| panic!("{}: {e}", input.display()));
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_robodyn"))
        .args(["eval", &format!("robots/{name}.yaml"), "--states"])
        .arg(&input)
        .current_dir(workspace_dir())
        .output()
        .expect("robodyn runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "robodyn eval {name}: {stderr}");
    let result: Value = serde_json::from_slice(&output.stdout).expect("eval prints JSON");
    let results = result["states"].as_array().expect("states");
    assert_eq!(results.len(), STATES, "{name}: eval states");
    for (index, (got, want)) in results.iter().zip(&states).enumerate() {
        let what = format!("{name} eval state {index}");
        assert_eq!(got["q"], want["q"], "{what}: q");
        let reference = &data["states"][index];
        Tool::<N>::read(got, &what).assert_matches(&Tool::read(reference, &what), &what);
    }
}

/// Every reference file belongs to a bundled robot (so it is tested above),
/// and every bundled robot has one (so none is skipped).
#[test]
fn every_robot_has_a_reference_file() {
    let dir = workspace_dir().join("tests/data/reference/kinematics");
    let mut found = std::collections::BTreeSet::new();
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.expect("a directory entry").path();
        if path.extension().is_some_and(|e| e == "json") {
            let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or_default().to_string();
            assert!(
                BUNDLED_ROBOTS.iter().any(|b| b.name == stem),
                "{}: no robot of robots/bundled.rs",
                path.display()
            );
            found.insert(stem);
        }
    }
    for robot in BUNDLED_ROBOTS {
        assert!(found.contains(robot.name), "no {}", reference_path(robot.name).display());
    }
}

/// The PUMA 560's and the Panda's states are those of the dynamics
/// reference (`tests/data/reference/ROBOT.json`), as the files say.
#[test]
fn shared_robots_use_the_dynamics_reference_states() {
    for name in ["puma560", "panda_mdh"] {
        let kinematics = read_json(&reference_path(name));
        let dynamics =
            read_json(&workspace_dir().join(format!("tests/data/reference/{name}.json")));
        assert_eq!(kinematics["seed"], dynamics["seed"], "{name}: seed");
        let (ours, theirs) = (&kinematics["states"], &dynamics["states"]);
        assert_eq!(ours.as_array().map(Vec::len), Some(STATES), "{name}: states");
        assert_eq!(theirs.as_array().map(Vec::len), Some(STATES), "{name}: dynamics states");
        for index in 0..STATES {
            for key in ["q", "qd"] {
                assert_eq!(ours[index][key], theirs[index][key], "{name} state {index}: {key}");
            }
        }
    }
}
