//! Real URDFs (the arms of Pinocchio's `example-robot-data`, copied into
//! `tests/data/urdf/` with their licences, README there) loaded by robodyn
//! against Pinocchio 4.1.0's own URDF parser (`buildModelFromUrdf`, then
//! `buildReducedModel` locking every joint off the chain at zero): the
//! generic solver and the code `#[robot_dynamics]` generates, tau, M, V, G
//! and the tool pose, within 1e-9 relative.
//!
//! The references (`tests/data/urdf/NAME.json`) are written by
//! `bash benches/pinocchio/run.sh urdf-reference`. Pinocchio's dynamics have
//! no friction (it ignores `<dynamics damping friction>`): robodyn's
//! friction torque is subtracted from tau, and V and G have none.
//!
//! Round trips: `tests/data/urdf/roundtrip/ROBOT.urdf` is `robodyn convert
//! robots/ROBOT.yaml --to urdf` and `roundtrip/ROBOT.json` Pinocchio's
//! dynamics of that file; both are checked here, and the conversion is
//! redone and compared with the YAML robot in tests/urdf_roundtrip.rs.

use robodyn::kinematics::Kinematics;
use robodyn::loader::urdf::{self, UrdfOptions, UrdfRobot};
use robodyn::nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use robodyn::{Dynamics, NewtonEuler, ToolKinematics};
use robodyn_testkit::{assert_close, workspace_dir};
use serde_json::Value;

/// Entry by entry, each quantity's scale being its own largest entry (and 1).
const TOLERANCE: f64 = 1e-9;
const STATES: usize = 20;

fn read_json(path: &std::path::Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (written by `bash benches/pinocchio/run.sh urdf-reference`)",
            path.display()
        )
    });
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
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

fn matrix<const R: usize, const C: usize>(value: &Value, what: &str) -> SMatrix<f64, R, C> {
    let rows = value.as_array().unwrap_or_else(|| panic!("{what}: not a list of rows"));
    assert_eq!(rows.len(), R, "{what}: rows");
    let mut out = SMatrix::<f64, R, C>::zeros();
    for (i, row) in rows.iter().enumerate() {
        out.set_row(i, &vector::<C>(row, what).transpose());
    }
    out
}

/// A reference file, its header checked against the robodyn load of the
/// same URDF (same chain, same locked joints, same gravity).
fn reference(dir: &str, name: &str, options: &UrdfOptions, dof: usize) -> (Value, UrdfRobot) {
    let base = workspace_dir().join("tests/data/urdf").join(dir);
    let data = read_json(&base.join(format!("{name}.json")));
    let loaded = urdf::load_file(base.join(format!("{name}.urdf")), options)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(data["robot"], name);
    assert_eq!(data["dof"], dof, "{name}: dof");
    assert_eq!(data["versions"]["pinocchio"], "4.1.0", "{name}: Pinocchio version");
    assert_eq!(data["count"], STATES, "{name}: count");
    let joints: Vec<&str> = data["joints"]
        .as_array()
        .expect("joints")
        .iter()
        .map(|j| j.as_str().expect("name"))
        .collect();
    assert_eq!(loaded.robot.joint_names, joints, "{name}: the chain's joints");
    let locked: Vec<&str> = data["locked"]
        .as_array()
        .expect("locked")
        .iter()
        .map(|j| j.as_str().expect("name"))
        .collect();
    assert_eq!(loaded.locked, locked, "{name}: locked joints");
    assert_eq!(data["tip"].as_str(), loaded.chain.last().map(String::as_str), "{name}: tip");
    assert_eq!(data["tool"].as_str(), Some(loaded.tool.as_str()), "{name}: tool");
    assert_eq!(numbers(&data["gravity"], "gravity"), loaded.robot.gravity, "{name}: gravity");
    (data, loaded)
}

/// Rigid-body dynamics (friction off) and the tool pose of `dynamics`
/// against the reference states.
fn check<const N: usize>(
    name: &str,
    data: &Value,
    dynamics: &impl Dynamics<N>,
    kinematics: &impl ToolKinematics<N>,
) {
    let states = data["states"].as_array().expect("states");
    assert_eq!(states.len(), STATES, "{name}: states");
    for (k, s) in states.iter().enumerate() {
        let what = |q: &str| format!("{name} state {k}: {q}");
        let q = vector::<N>(&s["q"], "q");
        let qd = vector::<N>(&s["qd"], "qd");
        let qdd = vector::<N>(&s["qdd"], "qdd");
        let rigid = dynamics.inverse_dynamics(&q, &qd, &qdd) - dynamics.friction(&qd);
        assert_close(&rigid, &vector::<N>(&s["tau"], "tau"), TOLERANCE, &what("tau"));
        assert_close(
            &dynamics.mass_matrix(&q),
            &matrix::<N, N>(&s["M"], "M"),
            TOLERANCE,
            &what("M"),
        );
        assert_close(
            &dynamics.coriolis(&q, &qd),
            &vector::<N>(&s["V"], "V"),
            TOLERANCE,
            &what("V"),
        );
        assert_close(&dynamics.gravity(&q), &vector::<N>(&s["G"], "G"), TOLERANCE, &what("G"));
        let pose = kinematics.tool_pose(&q);
        let rotation: Matrix3<f64> = matrix::<3, 3>(&s["tool_pose"]["rotation"], "rotation");
        assert_close(
            &pose.rotation.to_rotation_matrix().into_inner(),
            &rotation,
            TOLERANCE,
            &what("tool rotation"),
        );
        let translation: Vector3<f64> = vector::<3>(&s["tool_pose"]["translation"], "translation");
        assert_close(&pose.translation.vector, &translation, TOLERANCE, &what("tool translation"));
    }
}

fn options(tip: Option<&str>, tool: Option<&str>) -> UrdfOptions {
    UrdfOptions {
        tip: tip.map(str::to_owned),
        tool: tool.map(str::to_owned),
        ..UrdfOptions::default()
    }
}

macro_rules! urdf_against_pinocchio {
    ($($name:ident => $type:ident, $n:literal, $dir:literal, $file:literal, [$($arg:tt)*], $tip:expr, $tool:expr;)*) => {$(
        mod $name {
            use super::*;

            #[robodyn::robot_dynamics($file, $($arg)*)]
            struct $type;

            #[test]
            fn generic_matches_pinocchio() {
                let name = stringify!($name);
                let (data, loaded) = reference($dir, name, &options($tip, $tool), $n);
                let generic = NewtonEuler::<$n>::new(&loaded.robot).expect("joint count");
                let kinematics = Kinematics::<$n>::from_robot(&loaded.robot).expect("joint count");
                check::<$n>(name, &data, &generic, &kinematics);
            }

            #[test]
            fn generated_matches_pinocchio() {
                let name = stringify!($name);
                let (data, _) = reference($dir, name, &options($tip, $tool), $n);
                assert_eq!($type::DOF, $n);
                check::<$n>(name, &data, &$type, &$type);
            }
        }
    )*};
}

urdf_against_pinocchio! {
    ur3 => Ur3, 6, "", "tests/data/urdf/ur3.urdf", [tool = "tool0"], None, Some("tool0");
    ur5 => Ur5, 6, "", "tests/data/urdf/ur5.urdf", [tool = "tool0"], None, Some("tool0");
    ur10 => Ur10, 6, "", "tests/data/urdf/ur10.urdf", [tool = "tool0"], None, Some("tool0");
    panda => Panda, 7, "", "tests/data/urdf/panda.urdf",
        [tip = "panda_link8", tool = "panda_hand_tcp"], Some("panda_link8"), Some("panda_hand_tcp");
    kinova => Kinova, 6, "", "tests/data/urdf/kinova.urdf",
        [tool = "j2s6s200_end_effector"], None, Some("j2s6s200_end_effector");
    xarm7 => Xarm7, 7, "", "tests/data/urdf/xarm7.urdf", [], None, None;
    so101 => So101, 6, "", "tests/data/urdf/so101.urdf", [], None, None;
}

/// `robots/ROBOT.yaml` through `robodyn convert --to urdf`, loaded by
/// robodyn (tool `tool`, the YAML's gravity, since URDF has none) against
/// Pinocchio's load of the same URDF.
macro_rules! roundtrip_against_pinocchio {
    ($($name:ident => $type:ident, $n:literal, $file:literal;)*) => {
        mod roundtrip {
            use super::*;
            $(
                #[test]
                fn $name() {
                    let name = stringify!($name);
                    let yaml = robodyn_testkit::robot(name);
                    let options = UrdfOptions {
                        tool: Some("tool".to_owned()),
                        gravity: Some(yaml.gravity),
                        ..UrdfOptions::default()
                    };
                    let (data, loaded) = reference("roundtrip", name, &options, $n);
                    let generic = NewtonEuler::<$n>::new(&loaded.robot).expect("joint count");
                    let kinematics = Kinematics::<$n>::from_robot(&loaded.robot).expect("joint count");
                    check::<$n>(name, &data, &generic, &kinematics);
                }
            )*
        }
    };
}

robodyn_testkit::with_bundled_robots!(roundtrip_against_pinocchio);
