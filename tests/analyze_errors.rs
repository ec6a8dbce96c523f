//! Scenarios that cannot run: `FILE:LINE:COL: message` errors, exit status
//! 1, never a panic, and the paper's path with the base at the origin
//! reported out of reach.

#[path = "analyze_support.rs"]
mod support;

use std::path::Path;
use support::*;

/// A scenario for the seed arm; `{robot}` is replaced by its absolute path.
fn scenario(body: &str) -> String {
    let robot = Path::new(ROOT).join("robots/seed_arm.yaml");
    body.replace("{robot}", &robot.display().to_string())
}

/// Runs `text` as `dir/name` and returns the error line without `error: FILE:`.
fn error_of(name: &str, text: &str) -> String {
    let dir = temp_dir(name);
    let path = write(&dir, "scenario.yaml", text);
    let line = fails(&run(&["analyze", path.to_str().unwrap()]));
    let prefix = format!("error: {}:", path.display());
    assert!(line.starts_with(&prefix), "{line}");
    line[prefix.len()..].to_owned()
}

const GOOD: &str = "\
robot: {robot}
base: {xyz: [0, 0, 0.532]}
path:
  line:
    from: {xyz: [\"500 mm\", \"-500 mm\", \"500 mm\"], rpy: [pi, 0, 0]}
    to: {xyz: [\"500 mm\", \"500 mm\", \"500 mm\"], rpy: [pi, 0, 0]}
profile: {kind: two_segment_quintic, duration: 7.29, peak_speed: 0.27}
samples: 101
";

#[test]
fn the_good_scenario_runs() {
    let dir = temp_dir("good");
    let path = write(&dir, "scenario.yaml", &scenario(GOOD));
    let v = json(&ok(&run(&["analyze", path.to_str().unwrap(), "--json"])));
    assert_eq!(v["samples"], 101);
    assert_eq!(v["loads"][0]["name"], "unloaded");
}

#[test]
fn base_at_the_origin_is_out_of_reach_at_t_0() {
    for (name, base) in [("origin", "base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}\n"), ("none", "")] {
        let text = scenario(GOOD).replace("base: {xyz: [0, 0, 0.532]}\n", base);
        let e = error_of(name, &text);
        // at the path
        let line = if base.is_empty() { 3 } else { 4 };
        assert!(e.starts_with(&format!("{line}:3: the path cannot be run: at t = 0.000 s")), "{e}");
        assert!(e.contains("tool pose (500.0, -500.0, 500.0) mm"), "{e}");
        let by = e
            .split("out of reach by ")
            .nth(1)
            .and_then(|s| s.split(" mm").next())
            .and_then(|s| s.parse::<f64>().ok())
            .unwrap_or_else(|| panic!("no distance in {e}"));
        // method.md: 151 mm beyond the wrist's reach with the tool down
        assert!((by - 151.0).abs() < 1.0, "{e}");
        assert!(e.contains("the arm's base is at (0.0, 0.0, 0.0) mm"), "{e}");
    }
}

#[test]
fn positioned_errors() {
    let robot = Path::new(ROOT).join("robots/seed_arm.yaml").display().to_string();
    let cases: Vec<(&str, String, &str, &str)> = vec![
        (
            "unknown key",
            scenario(GOOD).replace("samples: 101", "sample: 101"),
            "8:1:",
            "unknown key `sample` at the top level; expected one of: robot, tip, tool, base, \
             path, profile, samples, loads, simulation (did you mean `samples`?)",
        ),
        (
            "missing key",
            scenario(GOOD).replace("profile: {kind: two_segment_quintic, duration: 7.29, peak_speed: 0.27}\n", ""),
            "1:1:",
            "the top level is missing the required key `profile`",
        ),
        (
            "missing profile key",
            scenario(GOOD).replace(", peak_speed: 0.27", ""),
            "7:10:",
            "profile is missing the required key `peak_speed`",
        ),
        (
            "unit on a duration",
            scenario(GOOD).replace("duration: 7.29", "duration: 7.29 mm"),
            "7:48:",
            "profile.duration takes no unit suffix (it is in SI units), found `mm` in \"7.29 mm\"",
        ),
        (
            "mass unit on a length",
            scenario(GOOD).replace("from: {xyz: [\"500 mm\"", "from: {xyz: [\"500 kg\""),
            "5:18:",
            "path.line.from.xyz[0] is a length: allowed units are m, cm, mm, found `kg` (a mass) \
             in \"500 kg\"",
        ),
        (
            "bad profile kind",
            scenario(GOOD).replace("two_segment_quintic", "cubic"),
            "7:17:",
            "profile.kind must be one of two_segment_quintic, quintic, trapezoidal, triangular, \
             found \"cubic\"",
        ),
        (
            "key of another profile",
            scenario(GOOD).replace("peak_speed: 0.27", "peak_acceleration: 0.27"),
            "7:54:",
            "profile.peak_acceleration is not used by the two_segment_quintic profile",
        ),
        (
            "infeasible two-segment quintic",
            scenario(GOOD).replace("peak_speed: 0.27", "peak_speed: 0.2"),
            "7:66:",
            "profile not feasible: two-segment quintic over length 1 in 7.29 s: peak speed 0.2 \
             is below",
        ),
        (
            "unreachable trapezoid",
            scenario(GOOD).replace(
                "{kind: two_segment_quintic, duration: 7.29, peak_speed: 0.27}",
                "{kind: trapezoidal, peak_speed: 1, peak_acceleration: 0.5}",
            ),
            "7:42:",
            "profile not feasible: trapezoidal profile over length 1: peak speed 1 cannot be \
             reached at acceleration 0.5",
        ),
        (
            "trapezoid over-specified",
            scenario(GOOD).replace(
                "{kind: two_segment_quintic, duration: 7.29, peak_speed: 0.27}",
                "{kind: trapezoidal, peak_speed: 0.3, peak_acceleration: 0.5, duration: 4}",
            ),
            "7:47:",
            "a trapezoidal profile takes `peak_speed` with either `peak_acceleration` or `duration`, not both",
        ),
        ("one sample", scenario(GOOD).replace("samples: 101", "samples: 1"), "8:10:", "samples must be at least 2"),
        (
            "fractional samples",
            scenario(GOOD).replace("samples: 101", "samples: 2.5"),
            "8:10:",
            "samples must be a whole number, found 2.5",
        ),
        (
            "robot file not found",
            scenario(GOOD).replace(&robot, "no/such/robot.yaml"),
            "1:8:",
            "robot file ",
        ),
        (
            "both paths",
            scenario(GOOD).replace("path:\n", "path:\n  joint: {from: [0, 0, 0, 0, 0, 0], to: [1, 0, 0, 0, 0, 0]}\n"),
            "4:3:",
            "path takes one of `line` and `joint`, found both",
        ),
        (
            "joint count",
            scenario(GOOD).replace(
                "  line:\n    from: {xyz: [\"500 mm\", \"-500 mm\", \"500 mm\"], rpy: [pi, 0, 0]}\n    to: {xyz: [\"500 mm\", \"500 mm\", \"500 mm\"], rpy: [pi, 0, 0]}\n",
                "  joint: {from: [0, 0, 0], to: [1, 0, 0]}\n",
            ),
            "4:17:",
            "path.joint.from has 3 values, the robot `seed_arm` has 6 joints",
        ),
        (
            "length unit on a revolute joint",
            scenario(GOOD).replace(
                "  line:\n    from: {xyz: [\"500 mm\", \"-500 mm\", \"500 mm\"], rpy: [pi, 0, 0]}\n    to: {xyz: [\"500 mm\", \"500 mm\", \"500 mm\"], rpy: [pi, 0, 0]}\n",
                "  joint: {from: [0, 0, 0, 0, 0, 0], to: [1, \"2 mm\", 0, 0, 0, 0]}\n",
            ),
            "4:45:",
            "path.joint.to[1] is an angle: allowed units are rad, deg, found `mm` (a length)",
        ),
        (
            // 1e308 rad: f64 steps by 1e292 rad there; its sine is noise.
            "a joint angle too large to move from",
            scenario(GOOD).replace(
                "  line:\n    from: {xyz: [\"500 mm\", \"-500 mm\", \"500 mm\"], rpy: [pi, 0, 0]}\n    to: {xyz: [\"500 mm\", \"500 mm\", \"500 mm\"], rpy: [pi, 0, 0]}\n",
                "  joint: {from: [0, 1e308, 0, 0, 0, 0], to: [1, 0, 0, 0, 0, 0]}\n",
            ),
            "4:21:",
            "path.joint.from[1] = 1e308 rad is beyond ±1000000 rad, where f64 no longer resolves \
             a joint's motion: give the angle less its whole turns",
        ),
        (
            "no motion",
            scenario(GOOD).replace("\"500 mm\", \"500 mm\", \"500 mm\"", "\"500 mm\", \"-500 mm\", \"500 mm\""),
            "4:3:",
            "path not feasible: start and end poses coincide",
        ),
        (
            "unknown load key",
            scenario(GOOD) + "loads:\n  - {name: heavy, payloads: {mass: 5}}\n",
            "10:19:",
            "unknown key `payloads` in loads[0]; expected one of: name, payload, tool_force, \
             tool_moment (did you mean `payload`?)",
        ),
        (
            "negative payload mass",
            scenario(GOOD) + "loads:\n  - {name: heavy, payload: {mass: -5}}\n",
            "10:35:",
            "loads[0].payload.mass must be >= 0 kg, found -5",
        ),
        (
            "duplicate load names",
            scenario(GOOD) + "loads:\n  - {name: a}\n  - {name: a}\n",
            "11:12:",
            "loads[1].name \"a\" is already the name of loads[0]",
        ),
        (
            "empty loads",
            scenario(GOOD) + "loads: []\n",
            "9:8:",
            "loads must list at least one load, found an empty list",
        ),
        (
            // A duration of 1e-320 s: f64 keeps three digits of it.
            "a subnormal duration",
            scenario(GOOD).replace("duration: 7.29", "duration: 1e-320"),
            "7:48:",
            "profile.duration = 1e-320 is subnormal (below 2.2e-308, where f64 keeps few \
             digits): write 0 or a larger value",
        ),
        ("YAML syntax", scenario(GOOD).replace("samples: 101", "samples: [101"), "", "invalid YAML"),
        ("empty file", String::new(), "1:1:", "the file is empty"),
    ];
    for (name, text, position, message) in cases {
        let e = error_of(&name.replace(' ', "_"), &text);
        assert!(e.starts_with(position), "{name}: expected position {position} in {e}");
        assert!(e.contains(message), "{name}: expected {message:?} in {e}");
        // every error has a position
        let mut parts = e.splitn(3, ':');
        let line = parts.next().and_then(|l| l.parse::<usize>().ok());
        let column = parts.next().and_then(|c| c.parse::<usize>().ok());
        assert!(line.is_some() && column.is_some(), "{name}: no LINE:COL in {e}");
    }
}

#[test]
fn a_line_needs_a_six_joint_arm_and_a_start_without_a_spherical_wrist() {
    let planar = Path::new(ROOT).join("robots/planar2.yaml").display().to_string();
    let text = scenario(GOOD)
        .replace(&Path::new(ROOT).join("robots/seed_arm.yaml").display().to_string(), &planar);
    let e = error_of("planar_line", &text);
    assert!(e.starts_with("4:3: path.line needs a 6-joint arm"), "{e}");

    let ur5 = Path::new(ROOT).join("robots/ur5.yaml").display().to_string();
    let text = scenario(GOOD)
        .replace(&Path::new(ROOT).join("robots/seed_arm.yaml").display().to_string(), &ur5);
    let e = error_of("ur5_line", &text);
    assert!(e.starts_with("4:3: path.line on `ur5` needs `start: [...]`"), "{e}");
    assert!(e.contains("wrist axes 4, 5, 6 do not meet in one point"), "{e}");
}

#[test]
fn a_lines_start_joints_are_checked_where_they_are_written() {
    let ur5 = Path::new(ROOT).join("robots/ur5.yaml").display().to_string();
    let on_ur5 = |start: &str| {
        scenario(GOOD)
            .replace(&Path::new(ROOT).join("robots/seed_arm.yaml").display().to_string(), &ur5)
            .replace("rpy: [pi, 0, 0]}\nprofile", &format!("rpy: [pi, 0, 0]}}\n{start}profile"))
    };
    let cases = [
        (
            "five",
            "    start: [0, -1.2, 1.6, -1.9, -1.57]\n",
            "7:12:",
            "path.line.start has 5 values",
        ),
        (
            "both",
            "    elbow: up\n    start: [0, -1.2, 1.6, -1.9, -1.57, 0]\n",
            "8:5:",
            "path.line takes one of `elbow` (closed-form inverse kinematics) and `start`",
        ),
        ("a word", "    start: [0, -1.2, 1.6, -1.9, -1.57, up]\n", "7:40:", "path.line.start[5]"),
        (
            "beyond a million",
            "    start: [0, -1.2, 1.6, -1.9, -1.57, 1e7]\n",
            "7:40:",
            "path.line.start[5] = 10000000 rad is beyond ±1000000 rad",
        ),
    ];
    for (name, start, position, message) in cases {
        let text = on_ur5(start);
        assert!(text.contains(start), "{name}: the start was put in the scenario");
        let e = error_of(&format!("start_{}", name.replace(' ', "_")), &text);
        assert!(e.starts_with(position), "{name}: expected position {position} in {e}");
        assert!(e.contains(message), "{name}: expected {message:?} in {e}");
    }
}

#[test]
fn a_ur5_line_out_of_reach_stops_where_newton_cannot_follow() {
    // The UR5 reaches about 0.85 m: the line runs from 0.45 m to 1.5 m out.
    let ur5 = Path::new(ROOT).join("robots/ur5.yaml").display().to_string();
    let text = format!(
        "robot: {ur5}
path:
  line:
    from: {{xyz: [\"450 mm\", \"-200 mm\", \"300 mm\"], rpy: [pi, 0, 0]}}
    to: {{xyz: [\"1500 mm\", \"-200 mm\", \"300 mm\"], rpy: [pi, 0, 0]}}
    start: [0, -1.2, 1.6, -1.9, -1.57, 0]
profile: {{kind: two_segment_quintic, duration: 3, peak_speed: 0.6}}
samples: 301
"
    );
    let e = error_of("ur5_far", &text);
    assert!(e.starts_with("3:3: the path cannot be run: at t = "), "{e}");
    assert!(e.contains("Newton's method did not reach the pose"), "{e}");
    assert!(!e.contains("NaN") && !e.contains("inf"), "{e}");
}

#[test]
fn a_bad_robot_file_is_reported_where_it_is_wrong() {
    let dir = temp_dir("bad_robot");
    let robot = std::fs::read_to_string(Path::new(ROOT).join("robots/seed_arm.yaml")).unwrap();
    let robot_path = write(&dir, "arm.yaml", &robot.replace("mass: 4.8428", "mass: -1"));
    let text = scenario(GOOD)
        .replace(&Path::new(ROOT).join("robots/seed_arm.yaml").display().to_string(), "arm.yaml");
    let path = write(&dir, "scenario.yaml", &text);
    let e = fails(&run(&["analyze", path.to_str().unwrap()]));
    assert!(e.starts_with(&format!("error: {}:", robot_path.display())), "{e}");
    assert!(e.contains("joints[0].link.mass must be >= 0 kg, found -1"), "{e}");
}

#[test]
fn a_missing_scenario_file_is_one_error_line() {
    let e = fails(&run(&["analyze", "no/such/scenario.yaml"]));
    assert!(e.starts_with("error: no/such/scenario.yaml: cannot read file"), "{e}");
}

#[test]
fn a_scenario_file_that_is_not_utf8_is_reported_at_the_bad_byte() {
    let dir = temp_dir("not_utf8");
    let path = dir.join("scenario.yaml");
    // line 2, column 9: after the 8 characters `loads: é` (`é` is two bytes)
    std::fs::write(&path, b"robot: a.yaml\nloads: \xc3\xa9\xff\n").unwrap();
    let e = fails(&run(&["analyze", path.to_str().unwrap()]));
    assert_eq!(e, format!("error: {}:2:9: the file is not valid UTF-8", path.display()));
}

#[test]
fn a_scenario_file_too_large_names_the_limit() {
    let dir = temp_dir("too_large");
    let limit = robodyn::loader::MAX_FILE_BYTES;
    let path = write(&dir, "scenario.yaml", &"#".repeat(limit + 1));
    let e = fails(&run(&["analyze", path.to_str().unwrap()]));
    assert_eq!(
        e,
        format!("error: {}: the file is too large: more than {limit} bytes", path.display())
    );
}

#[test]
fn load_values_beyond_the_bound_are_errors_at_the_value() {
    // A payload so heavy that the torques would overflow f64, and a moment
    // the wrench takes in, finite but as large: each refused where it is
    // written, before any torque is computed.
    let column_of = |text: &str, line: usize, needle: &str| {
        let l = text.lines().nth(line - 1).expect("the line");
        l.find(needle).expect("the value on its line") + 1
    };
    let cases = [
        (
            "overflow",
            "  - {name: a planet, payload: {mass: 1e306}}\n",
            "1e306",
            "loads[1].payload.mass = 1e306 kg is beyond ±1e9 kg",
        ),
        (
            "overflow_moment",
            "  - name: a twist\n    tool_moment: [0, 0, 1e308]\n",
            "1e308",
            "loads[1].tool_moment[2] = 1e308 is beyond ±1e9",
        ),
    ];
    for (name, load, value, message) in cases {
        let text = scenario(GOOD) + "loads:\n  - {name: unloaded}\n" + load;
        let e = error_of(name, &text);
        let line = text.lines().position(|l| l.contains(value)).expect("the value") + 1;
        let at = format!("{line}:{}: ", column_of(&text, line, value));
        assert!(e.starts_with(&at), "{e}");
        assert!(e.contains(message), "{e}");
    }
    // At the bound itself, a scenario that runs.
    let text = scenario(GOOD)
        + "loads:\n  - {name: unloaded}\n  - name: a push\n    tool_force: [0, 0, 1e9]\n";
    let dir = temp_dir("at_the_bound");
    let path = write(&dir, "scenario.yaml", &text);
    let out = run(&["analyze", path.to_str().expect("utf-8")]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}
