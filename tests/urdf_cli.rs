//! The `robodyn` binary on URDFs: `check` (chain, locked joints, masses,
//! warnings), `eval`, `generate`, `convert --to urdf` and a scenario whose
//! robot is a URDF, run as a user would.

use robodyn::loader::urdf::{self, UrdfOptions};
use robodyn::{Dynamics, NewtonEuler};
use robodyn_testkit::{assert_close, workspace_dir};
use std::process::Command;

fn robodyn(args: &[&str]) -> (i32, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_robodyn"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

fn temp_dir() -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("robodyn-urdf-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

#[test]
fn check_shows_the_chain_the_locked_joints_and_the_mass() {
    let (code, out, err) = robodyn(&[
        "check",
        "tests/data/urdf/panda.urdf",
        "--tip",
        "panda_link8",
        "--tool",
        "panda_hand_tcp",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("valid URDF"), "{out}");
    assert!(out.contains("chain:      panda_link0 -> panda_link1 ->"), "{out}");
    assert!(out.contains("-> panda_link8\n"), "{out}");
    assert!(out.contains("tool:       panda_hand_tcp"), "{out}");
    assert!(out.contains("joints:     7"), "{out}");
    assert!(out.contains("locked:     panda_finger_joint1, panda_finger_joint2"), "{out}");
    // The masses of the file's inertials, summed here: links 1 to 7, link8
    // (none), the hand and both fingers move; link 0 is fixed.
    let text =
        std::fs::read_to_string(workspace_dir().join("tests/data/urdf/panda.urdf")).expect("panda");
    let masses: Vec<f64> = text
        .match_indices("<mass value=\"")
        .map(|(i, m)| {
            let rest = &text[i + m.len()..];
            rest[..rest.find('"').expect("quote")].parse().expect("number")
        })
        .collect();
    let total: f64 = masses.iter().sum();
    let base = masses[0];
    assert!(
        out.contains(&format!("total mass: {:.3} kg moving (+ {base:.3} kg", total - base)),
        "{out}"
    );
}

#[test]
fn check_asks_for_a_tip_when_the_chain_branches() {
    let (code, out, err) = robodyn(&["check", "tests/data/urdf/panda.urdf"]);
    assert_eq!(code, 1);
    assert!(out.is_empty());
    assert!(err.starts_with("error: tests/data/urdf/panda.urdf:"), "{err}");
    assert!(err.contains("name the tip link"), "{err}");
}

#[test]
fn urdf_options_are_refused_with_a_yaml_file() {
    let (code, _, err) = robodyn(&["check", "robots/ur5.yaml", "--tip", "link6"]);
    assert_eq!(code, 1);
    assert!(err.contains("apply to URDF files only"), "{err}");
    let (code, _, err) = robodyn(&["check", "robots/ur5.sdf"]);
    assert_eq!(code, 1);
    assert!(
        err.contains(
            "unknown robot file extension `.sdf`: expected .yaml, .yml (robodyn's format) or .urdf"
        ),
        "{err}"
    );
}

#[test]
fn a_nonphysical_inertia_is_refused_or_accepted_with_a_warning() {
    let text =
        std::fs::read_to_string(workspace_dir().join("tests/data/urdf/ur5.urdf")).expect("ur5");
    // Break the forearm's triangle inequality: izz far above ixx + iyy.
    let start = text.find("<link name=\"forearm_link\">").expect("forearm");
    let at = start + text[start..].find("izz=\"").expect("izz") + 5;
    let end = at + text[at..].find('"').expect("quote");
    let broken = format!("{}100{}", &text[..at], &text[end..]);
    let path = temp_dir().join("ur5_broken.urdf");
    std::fs::write(&path, broken).expect("write");
    let path = path.to_str().expect("utf-8");
    let (code, _, err) = robodyn(&["check", path]);
    assert_eq!(code, 1);
    assert!(
        err.contains("the inertia of link \"forearm_link\" breaks the triangle inequality"),
        "{err}"
    );
    let (code, out, err) = robodyn(&["check", path, "--accept-nonphysical-inertia"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("warning: the inertia of link \"forearm_link\""), "{out}");
}

#[test]
fn eval_and_generate_take_a_urdf() {
    let states = temp_dir().join("states.json");
    std::fs::write(&states, r#"{"states": [{"q": [0.1, -0.4, 0.7, 0.2, -0.3, 0.5], "qd": [0.3, 0.1, -0.2, 0.4, 0.0, 0.1], "qdd": [1, -1, 0.5, 0, 2, -0.5]}]}"#)
        .expect("write");
    let (code, out, err) = robodyn(&[
        "eval",
        "tests/data/urdf/ur5.urdf",
        "--tool",
        "tool0",
        "--states",
        states.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 0, "{err}");
    let value: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let tau: Vec<f64> = value["states"][0]["tau"]
        .as_array()
        .expect("tau")
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect();
    let options = UrdfOptions { tool: Some("tool0".into()), ..UrdfOptions::default() };
    let robot = urdf::load_file(workspace_dir().join("tests/data/urdf/ur5.urdf"), &options)
        .expect("ur5")
        .robot;
    let q = robodyn::nalgebra::SVector::<f64, 6>::from([0.1, -0.4, 0.7, 0.2, -0.3, 0.5]);
    let qd = robodyn::nalgebra::SVector::<f64, 6>::from([0.3, 0.1, -0.2, 0.4, 0.0, 0.1]);
    let qdd = robodyn::nalgebra::SVector::<f64, 6>::from([1.0, -1.0, 0.5, 0.0, 2.0, -0.5]);
    let expected = NewtonEuler::<6>::new(&robot).expect("6").inverse_dynamics(&q, &qd, &qdd);
    assert_close(&tau[..], expected.as_slice(), 1e-15, "eval tau");
    let (code, out, err) = robodyn(&["generate", "tests/data/urdf/ur5.urdf", "--stats"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("ur5 (6 joints, tests/data/urdf/ur5.urdf)"), "{out}");
    let (code, out, err) =
        robodyn(&["generate", "tests/data/urdf/panda.urdf", "--tip", "panda_link8"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("pub struct Panda;"), "{out}");
}

#[test]
fn convert_writes_a_urdf_that_loads_back() {
    let out_path = temp_dir().join("puma560.urdf");
    let (code, out, err) = robodyn(&[
        "convert",
        "robots/puma560.yaml",
        "--to",
        "urdf",
        "-o",
        out_path.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.is_empty());
    let text = std::fs::read_to_string(&out_path).expect("written");
    assert!(text.contains("motor reflected inertia"), "the file says what it leaves out");
    let (code, out, err) = robodyn(&["check", out_path.to_str().expect("utf-8"), "--tool", "tool"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("chain:      world -> base_link -> link_1 ->"), "{out}");
    let (code, _, err) = robodyn(&["convert", "tests/data/urdf/ur5.urdf", "--to", "urdf"]);
    assert_eq!(code, 1);
    assert!(err.contains("is a URDF already"), "{err}");
}

#[test]
fn a_scenario_runs_a_urdf_robot_with_its_tip() {
    let dir = temp_dir();
    let urdf = workspace_dir().join("tests/data/urdf/panda.urdf");
    let scenario = format!(
        "robot: {}\ntip: panda_link8\ntool: panda_hand_tcp\npath:\n  joint:\n    from: [0, 0, 0, -1.5, 0, 1.5, 0]\n    to: [0.5, 0.3, 0, -1.2, 0, 1.8, 0.5]\nprofile: {{kind: trapezoidal, peak_speed: 1, peak_acceleration: 2}}\nsamples: 51\nloads:\n  - {{name: unloaded}}\n",
        urdf.display()
    );
    let path = dir.join("panda.yaml");
    std::fs::write(&path, &scenario).expect("write");
    let (code, out, err) = robodyn(&["analyze", path.to_str().expect("utf-8"), "--json"]);
    assert_eq!(code, 0, "{err}");
    let value: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(value["robot"], "panda", "{out}");
    assert_eq!(value["dof"], 7, "{out}");
    // Without the tip the fingers branch: the scenario names the URDF's error.
    std::fs::write(&path, scenario.replace("tip: panda_link8\n", "")).expect("write");
    let (code, _, err) = robodyn(&["analyze", path.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    assert!(err.contains("name the tip link"), "{err}");
}

/// The issue's bar for the body chain of placed joints: the UR5's URDF
/// generates code within 10 % of the operations of its D-H file, for every
/// generated function (README, "Operation counts, URDF against D-H").
#[test]
fn the_ur5_urdf_generates_code_as_cheap_as_its_dh_file() {
    let stats = |args: &[&str]| -> serde_json::Value {
        let (code, out, err) = robodyn(args);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str(&out).expect("stats JSON")
    };
    let urdf =
        stats(&["generate", "tests/data/urdf/ur5.urdf", "--tool", "tool0", "--stats", "--json"]);
    let dh = stats(&["generate", "robots/ur5.yaml", "--stats", "--json"]);
    let functions = dh.as_object().expect("functions");
    let emitted: Vec<_> = functions.iter().filter(|(name, _)| *name != "not_emitted").collect();
    assert!(emitted.len() >= 10, "{dh}");
    for (function, counts) in emitted {
        let total = |v: &serde_json::Value| v["total"].as_f64().expect("total");
        let (from_urdf, from_dh) = (total(&urdf[function]), total(counts));
        assert!(
            from_urdf <= 1.10 * from_dh,
            "{function}: {from_urdf} operations from the URDF against {from_dh} from the D-H file"
        );
    }
}
