//! `robodyn simulate`: the bundled scenario tracked under computed torque
//! (errors at the integrator's, torques those of `analyze`), RK4's order,
//! the `--free` energy drift against closed forms, `--json`, `--out`, and
//! bad input: located errors, exit status 1 (2 for bad arguments), never a
//! panic or a NaN.

#[path = "analyze_support.rs"]
mod support;

use serde_json::Value;
use std::path::{Path, PathBuf};
use support::*;

/// The bundled scenario (robot path made absolute) with `simulation` appended.
fn seed_with(simulation: &str) -> String {
    format!("{}simulation: {simulation}\n", seed_scenario_absolute())
}

/// Writes `text` as a scenario in a fresh directory.
fn scenario_file(name: &str, text: &str) -> PathBuf {
    write(&temp_dir(name), "scenario.yaml", text)
}

fn path_str(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// A two-joint planar arm on a joint-space quintic, with `simulation`.
fn planar(simulation: &str) -> String {
    let robot = Path::new(ROOT).join("robots/planar2.yaml");
    format!(
        "robot: {}\npath: {{joint: {{from: [0, 0], to: [1.2, -0.8]}}}}\nprofile: {{kind: \
         quintic, duration: 1}}\nsamples: 101\nsimulation: {simulation}\n",
        robot.display()
    )
}

fn max_over_joints(v: &Value, load: usize, key: &str) -> f64 {
    let joints = v["loads"][load]["joints"].as_array().expect("joints");
    joints.iter().map(|j| j[key].as_f64().expect(key)).fold(0.0, f64::max)
}

/// Load `load` of a 6-joint simulation report at a 10 ms step followed
/// its path, with `analyze`'s torques.
fn assert_tracks_analyze(v: &Value, load: usize) {
    // RK4's global error is O(h⁴) (see rk4_converges_at_fourth_order);
    // at the default 1 ms the seed run's error is 2.3e-12 rad, so about
    // 2.3e-8 rad at 10 ms: the bound 1e-7 rad (0.1 µm at the arm's 1 m
    // reach) leaves a factor 4.
    let error = max_over_joints(v, load, "max_error");
    assert!(error < 1e-7, "load {load}: tracking error {error:e} rad");
    assert!(error > 0.0, "load {load}: an exact zero would mean no simulation ran");
    // At zero error the controller's torque is the inverse dynamics of
    // the path; the error adds M (Kp e + Kd ė): with e < 1e-7 rad,
    // ė about w e, and M below 5 kg·m², under 1e-3 N·m.
    let difference = max_over_joints(v, load, "max_torque_difference");
    assert!(difference < 1e-3, "load {load}: |tau - tau_ref| {difference:e} N·m");
    for joint in 0..6 {
        // The step times against analyze's samples: the same peak and RMS
        // to the sampling of a smooth curve.
        for (simulated, analyzed) in
            [("max_torque", "analyze_max_torque"), ("rms_torque", "analyze_rms_torque")]
        {
            let sim = stat(v, load, joint, simulated);
            let ana = stat(v, load, joint, analyzed);
            assert!(
                (sim - ana).abs() <= 1e-3 * ana.max(1.0),
                "load {load} joint {joint} {simulated}"
            );
        }
    }
}

#[test]
fn the_bundled_scenario_tracks_with_analyzes_torques() {
    // 10 ms rather than the default 1 ms, to keep the debug build quick.
    let path = scenario_file("seed", &seed_with("{step: 0.01}"));
    let v = json(&ok(&run(&["simulate", path_str(&path), "--json"])));
    assert_all_finite(&v, "report");
    assert_eq!(v["dynamics"], "generated");
    assert_eq!(v["simulation"]["steps"], 729);
    assert_eq!(v["simulation"]["step"], 0.01);
    assert_eq!(v["simulation"]["kp"], 400.0);
    assert_eq!(v["simulation"]["kd"], 40.0);
    let names: Vec<&str> =
        v["loads"].as_array().unwrap().iter().map(|l| l["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["unloaded", "5 kg", "10 kg"]);
    for load in 0..3 {
        assert_tracks_analyze(&v, load);
        // and analyze's own report rides along
        assert_eq!(v["analyze"]["loads"][load]["name"], names[load]);
    }
    // The paper's observation holds in the simulation too: joint 6 carries
    // exactly the external moment about the tool axis.
    for (load, moment) in [(1, 5.0), (2, 10.0)] {
        let tau6 = stat(&v, load, 5, "max_torque");
        assert!((tau6 - moment).abs() < 1e-6, "joint 6 under load {load}: {tau6}");
    }
}

#[test]
fn a_ur5_line_by_newtons_method_tracks_with_analyzes_torques() {
    // No closed form for the UR5: the line runs by Newton's method from
    // `start`. The simulation, integrating the dynamics under computed
    // torque, must follow that path as it does a closed-form one.
    let robot = Path::new(ROOT).join("robots/ur5.yaml");
    let text = format!(
        "robot: {}
path:
  line:
    from: {{xyz: [\"450 mm\", \"-200 mm\", \"300 mm\"], rpy: [pi, 0, 0]}}
    to: {{xyz: [\"350 mm\", \"200 mm\", \"400 mm\"], rpy: [pi, 0, 0]}}
    start: [0, -1.2, 1.6, -1.9, -1.57, 0]
profile: {{kind: two_segment_quintic, duration: 3, peak_speed: 0.25}}
samples: 601
loads:
  - {{name: unloaded}}
  - {{name: 3 kg, payload: {{mass: 3}}}}
simulation: {{step: 0.01}}
",
        robot.display()
    );
    let path = scenario_file("ur5_newton", &text);
    let v = json(&ok(&run(&["simulate", path_str(&path), "--json"])));
    assert_all_finite(&v, "report");
    assert_eq!(
        v["analyze"]["path"]["start"],
        serde_json::json!([0.0, -1.2, 1.6, -1.9, -1.57, 0.0])
    );
    for load in 0..2 {
        assert_tracks_analyze(&v, load);
    }
    // The shoulder lifts the 3 kg: more torque than unloaded.
    assert!(stat(&v, 1, 1, "max_torque") > stat(&v, 0, 1, "max_torque") + 5.0);
}

#[test]
fn the_text_report_has_the_tables_and_no_nan() {
    let path =
        scenario_file("text", &seed_with("{step: 0.05, natural_frequency: 10, damping: 0.7}"));
    let text = ok(&run(&["simulate", path_str(&path)]));
    assert_no_non_finite_text(&text);
    for needle in [
        "scenario:",
        "dynamics:  generated",
        "simulation: RK4, 146 steps of 49.932 ms (asked for 50.000 ms)",
        "natural frequency 10 rad/s, damping 0.7",
        "(Kp 100 1/s², Kd 14 1/s)",
        "Tracking error q_ref − q per load",
        "Torque per load: largest |τ|, simulated",
        "RMS torque per load",
        "max |τ − τ_ref| (N·m)",
        " 6 flange_roll",
    ] {
        assert!(text.contains(needle), "no {needle:?} in:\n{text}");
    }
}

/// RK4 is a fourth-order method: halving the step divides the tracking
/// error by about 16 on a smooth (quintic) path.
#[test]
fn rk4_converges_at_fourth_order() {
    let error = |step: &str| {
        let path = scenario_file("order", &planar(&format!("{{step: {step}}}")));
        let v = json(&ok(&run(&["simulate", path_str(&path), "--json"])));
        max_over_joints(&v, 0, "max_error")
    };
    let coarse = error("0.02");
    let fine = error("0.01");
    assert!(coarse > 0.0 && fine > 0.0, "{coarse:e} {fine:e}");
    let order = (coarse / fine).log2();
    assert!((3.5..4.5).contains(&order), "observed order {order} ({coarse:e}, {fine:e})");
}

#[test]
fn a_free_fall_keeps_its_energy() {
    let o = run(&[
        "simulate",
        "--free",
        "robots/seed_arm.yaml",
        "--duration",
        "1",
        "--step",
        "1e-4",
        "--json",
    ]);
    let v = json(&ok(&o));
    assert_all_finite(&v, "free");
    assert_eq!(v["steps"], 10_000);
    assert_eq!(v["dynamics"], "generated");
    assert_eq!(v["moved"], true);
    let kinetic = v["max_kinetic_energy"].as_f64().unwrap();
    // Starting at rest with the upper arm horizontal, it falls: the 15.6 kg
    // arm turns over tens of joules.
    assert!(kinetic > 10.0, "{kinetic}");
    let relative = v["relative_drift"].as_f64().unwrap();
    assert!(relative < 1e-6, "relative drift {relative:e}");
    let start = v["initial_energy"]["total"].as_f64().unwrap();
    let end = v["final_energy"]["total"].as_f64().unwrap();
    assert!((start - end).abs() <= v["max_drift"].as_f64().unwrap());
    assert_eq!(v["initial_energy"]["kinetic"], 0.0);
}

/// Spong, Hutchinson & Vidyasagar §7.4 for `robots/planar2.yaml`: the
/// kinetic and potential energy of every CSV row against the closed form.
#[test]
fn free_energy_matches_the_two_link_closed_form() {
    let dir = temp_dir("free-out");
    let out = dir.join("free");
    let v = json(&ok(&run(&[
        "simulate",
        "--free",
        "robots/planar2.yaml",
        "--duration",
        "0.5",
        "--step",
        "0.005",
        "--start=-1,0.5",
        "--json",
        "--out",
        path_str(&out),
    ])));
    assert_eq!(v["start"], serde_json::json!([-1.0, 0.5]));
    let text = std::fs::read_to_string(out.join("free.csv")).expect("free.csv");
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("t_s,q1_rad,q2_rad,qd1_rad_s,qd2_rad_s,kinetic_J,potential_J,total_J,drift_J")
    );
    let (m1, m2, l1, lc1, lc2, g) = (2.0, 1.0, 1.0, 0.5, 0.4, 9.81);
    let (i1, i2) = (m1 * l1 * l1 / 12.0, m2 * 0.8 * 0.8 / 12.0);
    let rows: Vec<Vec<f64>> =
        lines.map(|l| l.split(',').map(|x| x.parse().expect("number")).collect()).collect();
    assert_eq!(rows.len(), 101);
    assert_eq!(rows[0][..5], [0.0, -1.0, 0.5, 0.0, 0.0]);
    for row in &rows {
        let [_, q1, q2, qd1, qd2, kinetic, potential, total, drift] = row[..] else {
            panic!("{row:?}")
        };
        let c2 = q2.cos();
        let m11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2) + i1 + i2;
        let m12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
        let m22 = m2 * lc2 * lc2 + i2;
        let k = 0.5 * (m11 * qd1 * qd1 + 2.0 * m12 * qd1 * qd2 + m22 * qd2 * qd2);
        let p = g * (m1 * lc1 * q1.sin() + m2 * (l1 * q1.sin() + lc2 * (q1 + q2).sin()));
        assert!((kinetic - k).abs() < 1e-12 * k.max(1.0), "{row:?}: kinetic {k}");
        assert!((potential - p).abs() < 1e-12 * p.abs().max(1.0), "{row:?}: potential {p}");
        assert!((total - kinetic - potential).abs() < 1e-12 * total.abs().max(1.0));
        assert!(drift.abs() < 1e-6, "{row:?}");
    }
    assert!(rows.last().unwrap()[5] > 1.0, "it fell");
    for plot in ["energy", "energy_drift"] {
        for ext in ["svg", "png"] {
            let f = out.join(format!("{plot}.{ext}"));
            assert!(std::fs::metadata(&f).map_or(0, |m| m.len()) > 0, "{}", f.display());
        }
    }
}

#[test]
fn out_writes_a_csv_per_load_and_plots() {
    let dir = temp_dir("sim-out");
    let out = dir.join("results");
    let robot = Path::new(ROOT).join("robots/puma560.yaml");
    let text = std::fs::read_to_string(Path::new(ROOT).join("scenarios/puma_joint.yaml"))
        .expect("puma_joint.yaml")
        .replace("../robots/puma560.yaml", &robot.display().to_string())
        + "simulation: {step: 0.02}\n";
    let path = write(&dir, "puma.yaml", &text);
    let v = json(&ok(&run(&["simulate", path_str(&path), "--json", "--out", path_str(&out)])));
    let steps = v["simulation"]["steps"].as_u64().unwrap() as usize;
    let duration = v["simulation"]["duration"].as_f64().unwrap();
    let mut header = vec!["t_s".to_owned()];
    for (name, unit) in
        [("q", "rad"), ("q_ref", "rad"), ("error", "rad"), ("tau", "Nm"), ("tau_ref", "Nm")]
    {
        header.extend((1..=6).map(|i| format!("{name}{i}_{unit}")));
    }
    let files: Vec<&str> =
        v["files"].as_array().unwrap().iter().map(|f| f.as_str().unwrap()).collect();
    for slug in ["unloaded", "2_kg_gripper", "pressing_20_n"] {
        let csv = out.join(format!("{slug}.csv"));
        assert!(files.contains(&path_str(&csv)), "{files:?}");
        let text = std::fs::read_to_string(&csv).expect("csv");
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some(header.join(",").as_str()));
        let rows: Vec<Vec<f64>> =
            lines.map(|l| l.split(',').map(|x| x.parse().expect("number")).collect()).collect();
        assert_eq!(rows.len(), steps + 1, "{slug}");
        assert_eq!(rows[0][0], 0.0);
        assert_eq!(rows[steps][0], duration);
        for row in &rows {
            assert_eq!(row.len(), 31);
            assert!(row.iter().all(|x| x.is_finite()));
            for j in 0..6 {
                // error = q_ref - q, as printed (shortest round trip)
                let (q, q_ref, error) = (row[1 + j], row[7 + j], row[13 + j]);
                assert!((error - (q_ref - q)).abs() <= 1e-15 * q_ref.abs().max(1.0), "{row:?}");
            }
        }
        // the path's start state: no error, the controller's torque is the reference's
        assert!(rows[0][13..19].iter().all(|e| *e == 0.0));
        assert_eq!(rows[0][19..25], rows[0][25..31]);
        for plot in ["tracking_error", "torques"] {
            for ext in ["svg", "png"] {
                let f = out.join(format!("{plot}_{slug}.{ext}"));
                assert!(files.contains(&path_str(&f)), "{}", f.display());
                assert!(std::fs::metadata(&f).map_or(0, |m| m.len()) > 0, "{}", f.display());
            }
        }
    }
}

/// Runs `robodyn ARGS`, which must fail with exit status 1 and one error
/// line; returns it.
fn error_of_args(args: &[&str]) -> String {
    fails(&run(args))
}

/// The error line for scenario `text`, without `error: FILE:`.
fn scenario_error(name: &str, text: &str) -> String {
    let path = scenario_file(name, text);
    let line = error_of_args(&["simulate", path_str(&path)]);
    let prefix = format!("error: {}:", path.display());
    assert!(line.starts_with(&prefix), "{line}");
    line[prefix.len()..].to_owned()
}

#[test]
fn bad_simulation_settings_are_located() {
    // The `simulation:` line is the last: line 27 of the seed scenario + 1.
    let line = seed_scenario_absolute().lines().count() + 1;
    let cases = [
        ("{step: 0}", 20, "simulation.step must be > 0, found 0"),
        ("{step: -0.001}", 20, "simulation.step must be > 0, found -0.001"),
        ("{step: .nan}", 20, "simulation.step must be finite"),
        ("{step: 1 mm}", 20, "simulation.step takes no unit suffix"),
        ("{step: 8}", 20, "simulation.step 8 s is longer than the path, which takes 7.290000 s"),
        ("{step: 1e-9}", 20, "would take more than 100000000 steps"),
        ("{natural_frequency: 0}", 33, "simulation.natural_frequency must be > 0, found 0"),
        ("{damping: -1}", 23, "simulation.damping must be >= 0, found -1"),
        (
            "{stpe: 0.001}",
            14,
            "unknown key `stpe` in simulation; expected one of: step, natural_frequency, \
             damping (did you mean `step`?)",
        ),
        ("0.001", 13, "simulation must be a mapping"),
    ];
    for (value, column, message) in cases {
        let e = scenario_error("bad-setting", &seed_with(value));
        assert!(e.starts_with(&format!("{line}:{column}: ")), "{value}: {e}");
        assert!(e.contains(message), "{value}: {e}");
    }
}

#[test]
fn missing_files_are_errors() {
    let e = error_of_args(&["simulate", "no/such/scenario.yaml"]);
    assert!(e.contains("no/such/scenario.yaml") && e.contains("cannot read"), "{e}");
    let e = error_of_args(&["simulate", "--free", "no/such/robot.yaml", "--duration", "1"]);
    assert!(e.contains("no/such/robot.yaml"), "{e}");
    // a robot file with an error: its own line and column
    let dir = temp_dir("bad-robot");
    let text = std::fs::read_to_string(Path::new(ROOT).join("robots/planar2.yaml"))
        .unwrap()
        .replace("mass: 2", "mass: -2");
    let robot = write(&dir, "robot.yaml", &text);
    let e = error_of_args(&["simulate", "--free", path_str(&robot), "--duration", "1"]);
    assert!(e.contains(&format!("{}:", robot.display())) && e.contains("mass must be >= 0"), "{e}");
}

#[test]
fn bad_free_arguments() {
    let free = |extra: &[&str]| {
        let mut args = vec!["simulate", "--free", "robots/planar2.yaml"];
        args.extend_from_slice(extra);
        error_of_args(&args)
    };
    for (extra, message) in [
        (&["--duration", "-1"][..], "--duration must be a finite number of seconds > 0, found -1"),
        (&["--duration", "0"][..], "--duration must be a finite number of seconds > 0, found 0"),
        (
            &["--duration", "nan"][..],
            "--duration must be a finite number of seconds > 0, found NaN",
        ),
        (&["--duration", "1", "--step", "0"][..], "--step must be a finite number of seconds > 0"),
        (&["--duration", "1", "--step", "2"][..], "--step 2 s is longer than --duration 1 s"),
        (
            &["--duration", "1", "--start", "1,2,3"][..],
            "--start has 3 values, the robot `planar2` has 2 joints",
        ),
        (&["--duration", "1", "--start", "1,inf"][..], "--start value 2 must be finite"),
        (
            &["--duration", "1", "--start", "0,-1e308"][..],
            "--start value 2 = -1e308 rad is beyond ±1000000 rad",
        ),
    ] {
        let e = free(extra);
        assert!(e.contains(message), "{extra:?}: {e}");
    }
    // Bad arguments are clap's: exit status 2, a usage message, no panic.
    for args in [
        &["simulate", "--free"][..],
        &["simulate", "--free", "robots/planar2.yaml"][..],
        &["simulate", "--free", "robots/planar2.yaml", "--duration", "soon"][..],
        &["simulate", "--duration", "1"][..],
        &[
            "simulate",
            "scenarios/seed_paper.yaml",
            "--free",
            "robots/planar2.yaml",
            "--duration",
            "1",
        ][..],
    ] {
        let o = run(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
        assert!(stdout(&o).is_empty());
    }
}

#[test]
fn free_options_beside_a_scenario_are_an_error_and_a_urdf_takes_its_tip() {
    // clap's `requires = "free"` lets these through beside a scenario: they
    // would be ignored silently.
    let all = ["--duration", "99", "--step", "0.5", "--start", "1,2,3"];
    for extra in [&["--duration", "99"][..], &all[..], &["--tip", "link6"][..]] {
        let mut args = vec!["simulate", "scenarios/puma_joint.yaml"];
        args.extend_from_slice(extra);
        let e = error_of_args(&args);
        assert!(e.contains("apply to `simulate --free ROBOT` only"), "{extra:?}: {e}");
    }
    // A branching URDF (Panda and its two fingers) falls freely once its tip is named.
    let panda = ["simulate", "--free", "tests/data/urdf/panda.urdf", "--duration", "0.02"];
    assert!(error_of_args(&panda).contains("name the tip link"));
    let text = ok(&run(&[&panda[..], &["--tip", "panda_link8", "--json"]].concat()));
    let v = json(&text);
    assert_eq!(v["dof"], 7, "{text}");
    // Energy is kept (the integrator's drift alone) while the arm falls.
    let kinetic = v["final_energy"]["kinetic"].as_f64().expect("kinetic energy");
    assert!(kinetic > 1e-3, "{text}");
    assert!(v["max_drift"].as_f64().expect("drift").abs() < 1e-6 * kinetic, "{text}");
}

#[test]
fn a_huge_step_diverges_with_time_and_joint() {
    // h w = 0.5 s x 20 rad/s = 10, beyond RK4's stability limit (2.78).
    let line = seed_scenario_absolute().lines().count() + 1;
    let e = scenario_error("diverge", &seed_with("{step: 0.5}"));
    assert_no_non_finite_text(&e);
    assert!(
        e.starts_with(&format!("{line}:20: the simulation diverged under load `unloaded` at t = ")),
        "{e}"
    );
    let t: f64 = e
        .split("at t = ")
        .nth(1)
        .and_then(|s| s.split(" s").next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no time in {e}"));
    assert!(t > 0.0 && t <= 7.29, "{e}");
    assert!(e.contains(", joint "), "{e}");
    assert!(e.contains("above RK4's stability limit"), "{e}");
    // and a free motion the same way
    let e = error_of_args(&[
        "simulate",
        "--free",
        "robots/seed_arm.yaml",
        "--duration",
        "5",
        "--step",
        "0.25",
    ]);
    assert!(e.starts_with("error: robots/seed_arm.yaml: the free motion diverged at t = "), "{e}");
    assert!(e.contains(", joint "), "{e}");
    assert_no_non_finite_text(&e);
}

#[test]
fn simulate_help_points_to_the_doc() {
    let help = ok(&run(&["simulate", "--help"]));
    assert!(help.contains("docs/scenario.md"), "{help}");
    for option in ["--free", "--duration", "--step", "--start", "--json", "--out"] {
        assert!(help.contains(option), "{option}: {help}");
    }
}

#[test]
fn huge_and_tiny_numbers_in_errors_are_written_short() {
    // `{}` would write 1e300 with 301 digits.
    let e = error_of_args(&["simulate", "--free", "robots/planar2.yaml", "--duration", "1e300"]);
    assert!(e.ends_with("steps over 1e300 s"), "{e}");
    let e = fails(&run(&[
        "simulate",
        path_str(&scenario_file("tiny_step", &seed_with("{step: 1e-300}"))),
    ]));
    assert!(e.contains("simulation.step 1e-300 s would take more than"), "{e}");
    // The stability bound to 4 digits, not rounded to 0.0000.
    let e = fails(&run(&[
        "simulate",
        path_str(&scenario_file("stiff", &seed_with("{natural_frequency: 1e5, step: 0.001}"))),
    ]));
    assert!(e.contains("the step must be below 0.0000278 s"), "{e}");
    assert!(e.contains("the step times the natural frequency is 100, above"), "{e}");
    assert_no_non_finite_text(&e);
    // A natural frequency of 1e308 is beyond the bound on a scenario's
    // values, and said so in exponent form, not with 309 digits.
    let e = fails(&run(&[
        "simulate",
        path_str(&scenario_file("stiffest", &seed_with("{natural_frequency: 1e308, step: 0.001}"))),
    ]));
    assert!(e.contains("simulation.natural_frequency = 1e308 is beyond ±1e9"), "{e}");
    assert_no_non_finite_text(&e);
}

#[test]
fn a_massless_last_joint_is_named_when_the_simulation_stops() {
    // The NaN spreads from joint 2 to joint 1 (which the divergence reports
    // first); the message names the joint that moves no mass.
    let robot = "name: t\njoints:\n  - {a: 0.3, link: {mass: 1, com: [-0.15, 0, 0], inertia: \
                 {xx: 0.01, yy: 0.01, zz: 0.01}}}\n  - {a: 0.3, link: {mass: 0}}\n";
    let dir = temp_dir("massless_last");
    let robot = write(&dir, "massless_last.yaml", robot);
    let text = format!(
        "robot: {}\npath: {{joint: {{from: [0, 0], to: [1, 1]}}}}\nprofile: {{kind: quintic, \
         duration: 2}}\nsamples: 201\n",
        robot.display()
    );
    let e = fails(&run(&["simulate", path_str(&write(&dir, "scenario.yaml", &text))]));
    assert!(
        e.contains("the mass matrix is singular (at q = 0 joint 2 (joint2) moves no mass"),
        "{e}"
    );
}

#[test]
fn a_robot_with_more_joints_than_runs_take_is_named_with_its_file() {
    let joint = "  - {a: 0.1, link: {mass: 1, com: [0.05, 0, 0]}}\n";
    let robot = write(
        &temp_dir("thirteen"),
        "many.yaml",
        &format!("name: many\njoints:\n{}", joint.repeat(13)),
    );
    let e = error_of_args(&["simulate", "--free", path_str(&robot), "--duration", "0.1"]);
    assert_eq!(
        e,
        format!("error: {}: the robot `many` has 13 joints; runs take 1 to 12", robot.display())
    );
}
