//! The `robodyn` binary: `check`, `eval` and `generate`, run as a user would.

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

fn temp_file(name: &str, contents: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("robodyn-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, contents).expect("write");
    path
}

#[test]
fn check_summarises_a_valid_robot() {
    let (code, out, _) = robodyn(&["check", "robots/seed_arm.yaml"]);
    assert_eq!(code, 0);
    assert!(out.contains("seed_arm"), "{out}");
    assert!(out.contains("joints:     6"), "{out}");
    assert!(out.contains("Standard"), "{out}");
    // The file's masses add up to the paper's 15.6 kg.
    assert!(out.contains("total mass: 15.600 kg"), "{out}");
}

#[test]
fn check_rejects_a_bad_file_with_its_position() {
    let path = temp_file("bad.yaml", "name: bad\njoints:\n  - a: 0.1\n    link: {mass: -1}\n");
    let (code, out, err) = robodyn(&["check", path.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    assert!(out.is_empty());
    assert!(err.contains("bad.yaml:4:"), "{err}");
    assert!(err.contains("mass must be >= 0 kg, found -1"), "{err}");
    let (code, _, err) = robodyn(&["check", "robots/does_not_exist.yaml"]);
    assert_eq!(code, 1);
    assert!(err.contains("does_not_exist.yaml: cannot read file"), "{err}");
}

#[test]
fn eval_agrees_with_the_reference_data() {
    // The reference states of puma560 through the command line.
    let reference: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/reference/puma560.json"
        ))
        .expect("reference"),
    )
    .expect("json");
    let (code, out, err) =
        robodyn(&["eval", "robots/puma560.yaml", "--states", "tests/data/reference/puma560.json"]);
    assert_eq!(code, 0, "{err}");
    let result: serde_json::Value = serde_json::from_str(&out).expect("eval prints JSON");
    assert_eq!(result["robot"], "puma560");
    let states = result["states"].as_array().expect("states");
    assert_eq!(states.len(), 20);
    for (got, want) in states.iter().zip(reference["states"].as_array().expect("states")) {
        for (key, reference_key) in [("tau", "tau"), ("V", "V_rigid"), ("G", "G")] {
            let g = got[key].as_array().expect(key);
            let w = want[reference_key].as_array().expect(key);
            for (a, b) in g.iter().zip(w) {
                let (a, b) = (a.as_f64().expect("number"), b.as_f64().expect("number"));
                assert!((a - b).abs() <= 1e-9 * (1.0 + b.abs()), "{key}: {a} vs {b}");
            }
        }
        let m = got["M"].as_array().expect("M");
        assert_eq!(m.len(), 6);
        let m00 = m[0][0].as_f64().expect("M[0][0]");
        let w00 = want["M"][0][0].as_f64().expect("M[0][0]");
        assert!((m00 - w00).abs() <= 1e-9 * w00.abs());
    }
}

#[test]
fn eval_prints_forward_dynamics_the_inverse_mass_matrix_and_derivatives() {
    // Pinocchio's forward dynamics, M^-1 and derivatives at the reference
    // states, each state's torques given as `applied_tau`.
    let read = |file: &str| -> serde_json::Value {
        let path = format!("{}/tests/data/reference/{file}", env!("CARGO_MANIFEST_DIR"));
        serde_json::from_str(&std::fs::read_to_string(&path).expect(&path)).expect("json")
    };
    for robot in ["puma560", "panda_mdh"] {
        let reference = read(&format!("{robot}.forward_and_derivatives.json"));
        let reference = reference["states"].as_array().expect("states");
        let states: Vec<serde_json::Value> = reference
            .iter()
            .map(|s| {
                serde_json::json!({"q": s["q"], "qd": s["qd"], "qdd": s["qdd"], "applied_tau": s["tau"]})
            })
            .collect();
        let path = temp_file(
            &format!("{robot}.applied.json"),
            &serde_json::json!({ "states": states }).to_string(),
        );
        let file = format!("robots/{robot}.yaml");
        let (code, out, err) = robodyn(&["eval", &file, "--states", path.to_str().expect("utf-8")]);
        assert_eq!(code, 0, "{err}");
        let result: serde_json::Value = serde_json::from_str(&out).expect("eval prints JSON");
        let results = result["states"].as_array().expect("states");
        assert_eq!(results.len(), reference.len());
        let numbers = |value: &serde_json::Value| -> Vec<f64> {
            let rows = value.as_array().expect("an array");
            rows.iter()
                .flat_map(|row| match row.as_array() {
                    Some(entries) => entries.iter().map(|x| x.as_f64().expect("number")).collect(),
                    None => vec![row.as_f64().expect("number")],
                })
                .collect()
        };
        for (index, (got, want)) in results.iter().zip(reference).enumerate() {
            assert_eq!(got["applied_tau"], want["tau"], "{robot} state {index}");
            for (key, reference_key) in [
                ("forward_dynamics", "qdd_fd"),
                ("M_inverse", "Minv"),
                ("dtau_dq", "dtau_dq"),
                ("dtau_dqd", "dtau_dqd"),
            ] {
                let (g, w) = (numbers(&got[key]), numbers(&want[reference_key]));
                assert_eq!(g.len(), w.len(), "{robot} state {index} {key}");
                let scale = w.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
                for (a, b) in g.iter().zip(&w) {
                    assert!(
                        (a - b).abs() <= 1e-9 * scale,
                        "{robot} state {index} {key}: {a} vs {b}"
                    );
                }
            }
        }
    }
    // Without `applied_tau`, no forward dynamics (there are no torques).
    let (code, out, err) =
        robodyn(&["eval", "robots/puma560.yaml", "--states", "tests/data/reference/puma560.json"]);
    assert_eq!(code, 0, "{err}");
    let result: serde_json::Value = serde_json::from_str(&out).expect("eval prints JSON");
    let first = &result["states"][0];
    assert!(first.get("forward_dynamics").is_none(), "{first}");
    assert_eq!(first["M_inverse"].as_array().map(Vec::len), Some(6));
}

#[test]
fn eval_names_the_state_of_the_wrong_length() {
    let path = temp_file(
        "states.json",
        r#"{"states": [{"q": [0,0,0,0,0,0], "qd": [0,0,0,0,0,0], "qdd": [0,0,0,0,0,0]},
                        {"q": [0,0,0], "qd": [0,0,0,0,0,0], "qdd": [0,0,0,0,0,0]}]}"#,
    );
    let (code, out, err) =
        robodyn(&["eval", "robots/seed_arm.yaml", "--states", path.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    assert!(out.is_empty());
    assert!(err.contains("states[1].q has 3 entries, the robot has 6 joints"), "{err}");
    let path = temp_file(
        "applied.json",
        r#"{"states": [{"q": [0,0,0,0,0,0], "qd": [0,0,0,0,0,0], "qdd": [0,0,0,0,0,0],
                        "applied_tau": [0,0]}]}"#,
    );
    let (code, _, err) =
        robodyn(&["eval", "robots/seed_arm.yaml", "--states", path.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    assert!(err.contains("states[0].applied_tau has 2 entries, the robot has 6 joints"), "{err}");
    let bad = temp_file("broken.json", "{\"states\": [}");
    let (code, _, err) =
        robodyn(&["eval", "robots/seed_arm.yaml", "--states", bad.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    assert!(err.contains("broken.json:1:"), "{err}");
}

#[test]
fn generate_writes_code_and_counts_operations() {
    let out_path = temp_file("puma560.rs", "");
    let (code, _, err) =
        robodyn(&["generate", "robots/puma560.yaml", "-o", out_path.to_str().expect("utf-8")]);
    assert_eq!(code, 0, "{err}");
    let generated = std::fs::read_to_string(&out_path).expect("written");
    assert!(generated.contains("pub struct Puma560;"));
    assert!(generated.contains("impl<S: ::robodyn::Real> ::robodyn::Dynamics<6, S> for Puma560"));
    assert!(generated.contains("impl ::robodyn::ToolKinematics<6> for Puma560"));
    for function in [
        "inverse_dynamics",
        "mass_matrix",
        "coriolis",
        "gravity",
        "friction",
        "tool_pose",
        "tool_jacobian",
        "tool_bias_acceleration",
    ] {
        assert!(generated.contains(&format!("fn {function}(")), "{function} missing");
    }
    // Straight-line code: no loops, no indexing, no allocation, no panics.
    for line in generated.lines().map(str::trim) {
        for keyword in ["for ", "while ", "loop ", "if ", "match "] {
            assert!(!line.starts_with(keyword), "generated code branches or loops: {line}");
        }
    }
    for forbidden in ["vec!", "Vec<", "panic!", "unwrap", ".sin()", ".cos()", "q[", "std::"] {
        assert!(!generated.contains(forbidden), "generated code contains {forbidden:?}");
    }

    let (code, out, _) = robodyn(&["generate", "robots/puma560.yaml", "--stats", "--json"]);
    assert_eq!(code, 0);
    let stats: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    for function in ["inverse_dynamics", "mass_matrix", "coriolis", "gravity", "friction"] {
        let entry = &stats[function];
        let total = entry["total"].as_u64().expect("total");
        let parts: u64 =
            ["add", "mul", "div", "trig"].iter().map(|k| entry[*k].as_u64().expect(k)).sum();
        assert_eq!(total, parts, "{function}");
    }
    // The PUMA's first joint angle never matters to M or G (its axis is
    // vertical), nor does the last one to M (link 6 is symmetric about its
    // axis, xx = yy: the simplifier's cos² + sin² = 1 removes q6).
    assert_eq!(stats["mass_matrix"]["trig"], 4);
    assert!(stats["gravity"]["trig"].as_u64().expect("trig") <= 5);
    assert!(stats["inverse_dynamics"]["total"].as_u64().expect("total") < 900);
    // The forward dynamics emitted (M and L D L^T) is the cheaper of the
    // two algorithms traced for a 6-joint arm (README, "Forward dynamics").
    let total = |entry: &serde_json::Value| entry["total"].as_u64().expect("total");
    let by_aba = total(&stats["not_emitted"]["forward_dynamics_by_articulated_bodies"]);
    assert!(total(&stats["forward_dynamics"]) < by_aba, "ABA {by_aba}");
    let (code, text, _) = robodyn(&["generate", "robots/puma560.yaml", "--stats"]);
    assert_eq!(code, 0);
    assert!(text.contains("forward dynamics by the articulated-body algorithm: "), "{text}");

    let (code, _, err) = robodyn(&["generate", "robots/puma560.yaml", "--json"]);
    assert_eq!(code, 2, "--json without --stats is a usage error: {err}");
}

/// A robot whose last joint moves nothing (a massless link, no motor) has
/// a singular mass matrix: `eval` says so for the state instead of printing
/// `M_inverse` and `forward_dynamics` as nulls or infinities.
#[test]
fn eval_names_a_singular_mass_matrix() {
    let planar = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/planar2.yaml"),
    )
    .expect("planar2.yaml");
    let elbow = planar.find("- name: elbow").expect("the elbow joint");
    let (shoulder, elbow_part) = planar.split_at(elbow);
    let massless =
        elbow_part.replace("mass: 1\n", "mass: 0\n").replace("\"1 * 0.8 * 0.8 / 12\"", "0");
    assert_ne!(massless, elbow_part, "the elbow's link was made massless");
    let robot = temp_file("massless_tip.yaml", &format!("{shoulder}{massless}"));
    let states = temp_file(
        "massless_states.json",
        r#"{"states": [{"q": [0.1, 0.2], "qd": [0, 0], "qdd": [0, 0], "applied_tau": [1, 1]}]}"#,
    );
    let (code, out, err) = robodyn(&[
        "eval",
        robot.to_str().expect("utf-8"),
        "--states",
        states.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 1, "{out}");
    assert!(out.is_empty(), "{out}");
    assert!(err.contains("states[0]") && err.contains("mass matrix M(q) is singular"), "{err}");
    // `check` warns about it, naming the joint.
    let (code, out, err) = robodyn(&["check", robot.to_str().expect("utf-8")]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains(
            "warning: the mass matrix is singular at q = 0 (joint 2 (elbow) moves no mass"
        ),
        "{out}"
    );
    // A joint that moves mass, but only what a later joint on its axis
    // moves back: named for that, not for moving no mass.
    let coaxial = temp_file(
        "coaxial.yaml",
        "name: coaxial\njoints:\n  - {a: 0, alpha: 0, link: {mass: 0}}\n  - {a: 0.3, link: \
         {mass: 1, com: [0.15, 0, 0]}}\n",
    );
    let (code, out, err) = robodyn(&["check", coaxial.to_str().expect("utf-8")]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains(
            "singular at q = 0 (joint 1 (joint1) moves only what the joints after it can move back \
             (a later joint on its axis"
        ),
        "{out}"
    );
    let (code, _, err) = robodyn(&["generate", coaxial.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    assert!(err.contains("give that joint's motor an inertia"), "{err}");
    let (code, out, err) = robodyn(&["check", "robots/planar2.yaml"]);
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains("singular"), "{out}");
    // The same states on the robot with its elbow's mass: forward dynamics exist.
    let (code, out, err) =
        robodyn(&["eval", "robots/planar2.yaml", "--states", states.to_str().expect("utf-8")]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\"forward_dynamics\"") && !out.contains("null"), "{out}");
}

#[test]
fn output_that_cannot_be_written_is_an_error_not_a_panic() {
    use std::io::Read;
    use std::process::Stdio;
    // A reader that stops after the first bytes (`robodyn generate ... | head -c 1`):
    // the rest of the output meets a closed pipe.
    let mut child = Command::new(env!("CARGO_BIN_EXE_robodyn"))
        .args(["generate", "robots/chain12.yaml"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    let mut first = [0u8; 1];
    child.stdout.take().expect("stdout").read_exact(&mut first).expect("some output");
    let output = child.wait_with_output().expect("exits");
    let err = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(0), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // A full disk: the error says so, and the exit code is 1.
    let full = std::fs::File::create("/dev/full").expect("/dev/full (Linux)");
    let output = Command::new(env!("CARGO_BIN_EXE_robodyn"))
        .args(["check", "robots/puma560.yaml"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(full)
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{err}");
    assert!(err.contains("error: cannot write the output"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn generate_refuses_a_robot_whose_mass_matrix_is_singular() {
    // A zero-mass joint: no finite forward dynamics or M⁻¹ to write (their
    // constants would be NaN and inf, which are no Rust literals).
    let (code, out, err) = robodyn(&["generate", "tests/ui/massless_joint.yaml"]);
    assert_eq!(code, 1, "{out}");
    assert!(out.is_empty());
    assert!(err.contains("tests/ui/massless_joint.yaml: cannot generate `"), "{err}");
    assert!(err.contains("joint 2 (joint2) moves no mass and no motor inertia"), "{err}");
    // The same file with a mass on the second link generates.
    let massive = std::fs::read_to_string("tests/ui/massless_joint.yaml")
        .expect("tests/ui/massless_joint.yaml")
        .replace("{mass: 0.0}", "{mass: 0.5, com: [0.1, 0, 0]}");
    let path = temp_file("massive_joint.yaml", &massive);
    let (code, out, err) = robodyn(&["generate", path.to_str().expect("utf-8")]);
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains("NaN") && !out.contains("inf"), "{out}");
    // A centre of mass beyond the bound on a robot's values: refused where
    // it is written (before the bound, `check` passed it and warned that M
    // was not finite).
    let line = "  - {a: 0.1, link: {mass: 1, com: [1e160, 0, 0]}}";
    let path = temp_file("huge.yaml", &format!("name: huge\njoints:\n{line}\n"));
    let (code, _, err) = robodyn(&["check", path.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    let at = format!("huge.yaml:3:{}: ", line.find("1e160").expect("the value") + 1);
    assert!(err.contains(&at), "{err}");
    assert!(err.contains("joints[0].link.com[0] = 1e160 m is beyond ±1e9 m"), "{err}");
    // Within the bound, a joint that moves some inertia, but too little
    // beside the first joint's for f64 to keep in their sums: said so, not
    // "no mass", and not that `generate` refuses it (its constants are
    // finite: it generates).
    let path = temp_file(
        "lopsided.yaml",
        "name: lopsided\njoints:\n  - {a: 1e9, link: {mass: 1e9, com: [-5e8, 0, 0]}}\n  - {a: \
         0.1, link: {mass: 0.001, com: [-0.05, 0, 0]}}\n",
    );
    let (code, out, _) = robodyn(&["check", path.to_str().expect("utf-8")]);
    assert_eq!(code, 0);
    let negligible = "joint 2 (joint2) moves an inertia less than 1e-12 of the largest joint's";
    assert!(out.contains("the mass matrix is as good as singular at q = 0"), "{out}");
    assert!(out.contains(negligible) && out.contains("a wrong unit"), "{out}");
    assert!(!out.contains("moves no mass") && !out.contains("refuse"), "{out}");
    let (code, out, err) = robodyn(&["generate", path.to_str().expect("utf-8")]);
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains("NaN") && !out.contains("inf"), "{out}");
}

#[test]
fn generated_types_do_not_collide_with_the_number_type_or_a_keyword() {
    let one_joint = |name: &str| {
        format!("name: {name}\njoints:\n  - {{a: 0.1, link: {{mass: 1, com: [0.05, 0, 0]}}}}\n")
    };
    for (name, type_name) in [("s", "SRobot"), ("self", "SelfRobot")] {
        let path = temp_file(&format!("{name}.yaml"), &one_joint(name));
        let (code, out, err) = robodyn(&["generate", path.to_str().expect("utf-8")]);
        assert_eq!(code, 0, "{name}: {err}");
        assert!(out.contains(&format!("pub struct {type_name};")), "{name}: {out}");
        assert!(out.contains(&format!("::robodyn::Dynamics<1, S> for {type_name} {{")), "{out}");
    }
}

#[test]
fn eval_refuses_repeated_keys_and_results_that_are_not_finite() {
    let eval = |name: &str, states: &str| {
        let path = temp_file(name, states);
        robodyn(&["eval", "robots/planar2.yaml", "--states", path.to_str().expect("utf-8")])
    };
    let zero = r#""q": [0, 0], "qd": [0, 0], "qdd": [0, 0]"#;
    // serde_json alone keeps the last of two `states`: no state at all.
    let (code, _, err) =
        eval("twice.json", &format!(r#"{{"states": [{{{zero}}}], "states": []}}"#));
    assert_eq!(code, 1);
    assert!(err.contains("twice.json:1:") && err.contains("duplicate key `states`"), "{err}");
    // Finite inputs whose results overflow: an error, not `null`.
    let (code, out, err) =
        eval("huge.json", r#"{"states": [{"q": [0, 0], "qd": [1e200, 1e200], "qdd": [0, 0]}]}"#);
    assert_eq!(code, 1, "{out}");
    assert!(out.is_empty());
    assert!(
        err.contains("huge.json: states[0]: ")
            && err.contains("is not a finite number (the state's values, or the robot file's,"),
        "{err}"
    );
    // The file is named in the errors of a state too.
    let (code, _, err) =
        eval("short.json", r#"{"states": [{"q": [0], "qd": [0, 0], "qdd": [0, 0]}]}"#);
    assert_eq!(code, 1);
    assert!(err.contains("short.json: states[0].q has 1 entries, the robot has 2 joints"), "{err}");
}

#[test]
fn robots_beyond_the_joint_limits_are_refused_at_once() {
    use robodyn::model::MAX_JOINTS;
    use robodyn_codegen::MAX_GENERATED_JOINTS;
    let chain = |joints: usize| {
        let joint = "  - {a: 0.1, link: {mass: 1, com: [0.05, 0, 0]}}\n";
        format!("name: long\njoints:\n{}", joint.repeat(joints))
    };
    // Code generation stops before tracing (which grows as N³).
    let path = temp_file("long_generated.yaml", &chain(MAX_GENERATED_JOINTS + 1));
    let (code, out, err) = robodyn(&["generate", path.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    assert!(out.is_empty());
    let expected =
        format!("has {} joints; robodyn generates code for at most", MAX_GENERATED_JOINTS + 1);
    assert!(err.contains(&expected), "{err}");
    // ... while the generic solver takes it.
    let (code, _, err) = robodyn(&["check", path.to_str().expect("utf-8")]);
    assert_eq!(code, 0, "{err}");
    // Loading stops beyond MAX_JOINTS, at the `joints` key, in YAML and URDF.
    let path = temp_file("too_long.yaml", &chain(MAX_JOINTS + 1));
    let (code, _, err) = robodyn(&["check", path.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    assert!(
        err.contains(&format!("too_long.yaml:3:3: joints lists {} joints", MAX_JOINTS + 1)),
        "{err}"
    );
    let mut urdf = String::from("<robot name=\"long\">\n<link name=\"l0\"/>\n");
    for i in 1..=MAX_JOINTS + 1 {
        urdf += &format!(
            "<link name=\"l{i}\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" \
             izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n\
             <joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{i}\"/>\
             <origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/></joint>\n",
            i - 1
        );
    }
    urdf += "</robot>\n";
    let path = temp_file("too_long.urdf", &urdf);
    let (code, _, err) = robodyn(&["check", path.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    assert!(err.contains(&format!("has {} movable joints, more than", MAX_JOINTS + 1)), "{err}");
}

#[test]
fn convert_refuses_a_urdf_it_could_not_read_back() {
    // A centre of mass 1e9 m out, at the bound: in the URDF's link frame it
    // is 1e9 + 0.1 m out, beyond it, so the URDF would not read back.
    let path = temp_file(
        "far_out.yaml",
        "name: far_out\njoints:\n  - {a: 0.1, link: {mass: 1e9, com: [1e9, 0, 0], inertia: \
         {xx: 1, yy: 1, zz: 1}}}\n",
    );
    let (code, out, err) = robodyn(&["convert", path.to_str().expect("utf-8"), "--to", "urdf"]);
    assert_eq!(code, 1);
    assert!(out.is_empty(), "{out}");
    assert!(err.contains("far_out.yaml: cannot be converted to URDF: reading it back"), "{err}");
    assert!(err.contains("<origin xyz> = 1000000000.1 is beyond ±1e9"), "{err}");
}

#[test]
fn eval_refuses_joint_values_beyond_the_bound() {
    let eval = |name: &str, states: &str| {
        let path = temp_file(name, states);
        robodyn(&["eval", "robots/planar2.yaml", "--states", path.to_str().expect("utf-8")])
    };
    // Angles where f64 no longer resolves a sine: refused as in a robot
    // file, a scenario and `simulate --start`.
    let (code, out, err) =
        eval("far.json", r#"{"states": [{"q": [0, 1e308], "qd": [0, 0], "qdd": [0, 0]}]}"#);
    assert_eq!(code, 1, "{out}");
    assert!(out.is_empty(), "{out}");
    assert!(err.contains("far.json: states[0].q[1] = 1e308 rad is beyond ±1000000 rad"), "{err}");
    // At the bound, a state is read.
    let (code, out, err) =
        eval("near.json", r#"{"states": [{"q": [-1e6, 1e6], "qd": [0, 0], "qdd": [0, 0]}]}"#);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\"tau\""), "{out}");
}

#[test]
fn a_robot_file_that_is_not_utf8_is_refused_at_the_byte() {
    // `check`, `eval` and `generate` read a robot file as the loaders do:
    // an invalid byte is an error at its line and column.
    let path = temp_file("latin1.yaml", "");
    std::fs::write(&path, b"name: r\njoints:\n  - {a: 0.1, link: {mass: 1}}\n# caf\xe9\n")
        .expect("write");
    let path = path.to_str().expect("utf-8");
    let states = temp_file("rest.json", r#"{"states": [{"q": [0], "qd": [0], "qdd": [0]}]}"#);
    for args in [
        vec!["check", path],
        vec!["generate", path],
        vec!["eval", path, "--states", states.to_str().expect("utf-8")],
    ] {
        let (code, out, err) = robodyn(&args);
        assert_eq!(code, 1, "{args:?}: {out}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert!(
            err.contains(&format!("{path}:4:6: the file is not valid UTF-8")),
            "{args:?}: {err}"
        );
    }
}
