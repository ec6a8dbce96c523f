//! The YAML loader on valid files: the reference robots, expressions and
//! units, and the defaults.
#![cfg(feature = "yaml")]

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use robodyn_core::model::STANDARD_GRAVITY;
use robodyn_core::{Convention, JointType, LoadError, Pose, Robot};
use robodyn_testkit::robot;

fn load(text: &str) -> Robot {
    match Robot::from_yaml_str(text, "test.yaml") {
        Ok(r) => r,
        Err(e) => panic!("{e}"),
    }
}

fn load_err(text: &str) -> LoadError {
    match Robot::from_yaml_str(text, "test.yaml") {
        Ok(r) => panic!("expected an error, loaded {r:?}"),
        Err(e) => e,
    }
}

/// A one-joint robot whose joint has the `a` value `value`.
fn with_a(value: &str) -> String {
    format!("name: r\njoints:\n  - a: {value}\n")
}

fn a_of(value: &str) -> f64 {
    load(&with_a(value)).joints[0].a
}

fn deg(v: f64) -> f64 {
    v / 180.0 * PI
}

#[test]
fn puma560_loads() {
    let r = robot("puma560");
    assert_eq!(r.name, "puma560");
    assert_eq!(r.description.as_deref(), Some("Unimation Puma 560 (RTB Puma560)"));
    assert_eq!(r.convention, Convention::Standard);
    assert_eq!(r.gravity, [0.0, 0.0, -9.81]);
    assert_eq!(r.dof(), 6);
    assert_eq!(r.joint_names, ["joint1", "joint2", "joint3", "joint4", "joint5", "joint6"]);
    let j = &r.joints;
    assert!(j.iter().all(|j| j.joint_type == JointType::Revolute));
    assert_eq!(j[0].alpha, FRAC_PI_2);
    assert_eq!(j[2].alpha, -FRAC_PI_2);
    assert_eq!(j[0].d, 0.6718299999999999);
    assert_eq!(j[1].a, 0.4318);
    let [lo, hi] = j[0].limits.position.unwrap();
    assert!((lo - (-160.0f64).to_radians()).abs() < 1e-15, "{lo}");
    assert!((hi - 160.0f64.to_radians()).abs() < 1e-15, "{hi}");
    assert_eq!(j[1].limits.position.unwrap()[0], -FRAC_PI_4);
    assert_eq!(j[0].limits.velocity, None);
    let m = j[0].motor.unwrap();
    assert_eq!((m.inertia, m.gear_ratio), (0.0002, -62.6111));
    assert_eq!(j[3].motor.unwrap().inertia, 3.3e-05);
    assert_eq!(j[0].friction.viscous, 5.801821767950799);
    assert_eq!(j[0].friction.coulomb, 25.983606500000004);
    assert_eq!(j[1].link.mass, 17.4);
    assert_eq!(j[1].link.com, [-0.3638, 0.006, 0.2275]);
    assert_eq!(j[2].link.inertia.zz, 0.021);
    assert_eq!(j[5].link.inertia.zz, 4e-05);
    assert_eq!(r.base, Pose::IDENTITY);
    assert_eq!(r.tool, Pose::IDENTITY);
    assert_eq!(r.payload.mass, 0.0);
    assert!((r.total_mass() - (17.4 + 4.8 + 0.82 + 0.34 + 0.09)).abs() < 1e-12);
}

#[test]
fn panda_mdh_loads() {
    let r = robot("panda_mdh");
    assert_eq!(r.name, "panda_mdh");
    assert_eq!(r.convention, Convention::Modified);
    assert_eq!(r.gravity, [0.0, 0.0, -9.81]);
    assert_eq!(r.dof(), 7);
    assert_eq!(r.tool.xyz, [0.0, 0.0, 0.10300000000000001]);
    assert_eq!(r.tool.rpy, [0.0, 0.0, -FRAC_PI_4]);
    let j = &r.joints;
    assert_eq!(j[0].d, 0.333);
    assert_eq!(j[1].alpha, -FRAC_PI_2);
    assert_eq!(j[4].a, -0.0825);
    assert_eq!(j[3].limits.position, Some([-3.0718, -0.0698]));
    assert!(j.iter().all(|j| j.motor.is_none()));
    let i = j[0].link.inertia;
    assert_eq!(
        (i.xx, i.yy, i.zz, i.xy, i.xz, i.yz),
        (0.70337, 0.70661, 0.009117, -0.000139, 0.006772, 0.019169)
    );
    assert_eq!(j[6].link.com, [0.010517, -0.004252, -0.045403]);
}

#[test]
fn missing_file_names_the_file_without_position() {
    let e = Robot::from_yaml_file("/nonexistent/arm.yaml").unwrap_err();
    assert_eq!(e.file(), "/nonexistent/arm.yaml");
    assert_eq!((e.line(), e.column()), (None, None));
    assert!(e.to_string().starts_with("/nonexistent/arm.yaml: cannot read file: "), "{e}");
    assert!(e.message().starts_with("cannot read file: "), "{e}");
}

#[test]
fn io_error_constructor() {
    let io = std::io::Error::new(std::io::ErrorKind::NotFound, "gone");
    let e = LoadError::io("arm.yaml", &io);
    assert_eq!(e.to_string(), "arm.yaml: cannot read file: gone");
    assert_eq!(
        (e.file(), e.line(), e.column(), e.message()),
        ("arm.yaml", None, None, "cannot read file: gone")
    );
    let dir = std::env::temp_dir();
    let e = Robot::from_yaml_file(&dir).unwrap_err();
    assert!(e.to_string().starts_with(&format!("{}: cannot read file: ", dir.display())), "{e}");
}

#[test]
fn file_errors_carry_the_given_name_and_position() {
    let dir = std::env::temp_dir().join(format!("robodyn-loader-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("arm.yaml");
    std::fs::write(&path, "name: arm\njoints:\n  - link:\n      mass: -2\n").unwrap();
    let e = Robot::from_yaml_file(&path).unwrap_err();
    let bad = dir.join("bad.yaml");
    std::fs::write(&bad, b"name: arm\n  \xff\n").unwrap();
    let e2 = Robot::from_yaml_file(&bad).unwrap_err();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(e.file(), path.display().to_string());
    assert_eq!(
        e.to_string(),
        format!("{}:4:13: joints[0].link.mass must be >= 0 kg, found -2", path.display())
    );
    assert_eq!((e2.line(), e2.column()), (Some(2), Some(3)));
    assert!(e2.message().contains("not valid UTF-8"), "{e2}");
}

#[test]
fn display_is_file_line_col_message() {
    let e = load_err("name: arm\njoints:\n  - a: 1\n    link: {mass: -2}\n");
    assert_eq!(e.file(), "test.yaml");
    assert_eq!(e.line(), Some(4));
    assert_eq!(e.column(), Some(18));
    assert_eq!(e.message(), "joints[0].link.mass must be >= 0 kg, found -2");
    assert_eq!(e.to_string(), "test.yaml:4:18: joints[0].link.mass must be >= 0 kg, found -2");
    let boxed: Box<dyn std::error::Error> = Box::new(e);
    assert!(boxed.to_string().starts_with("test.yaml:4:18: "));
}

#[test]
fn expressions() {
    assert_eq!(a_of("pi/2"), FRAC_PI_2);
    assert_eq!(a_of("-pi/2"), -FRAC_PI_2);
    assert_eq!(a_of("2*(1+2)/3"), 2.0);
    assert_eq!(a_of("\"2 * (1 + 2) / 3\""), 2.0);
    assert_eq!(a_of("1 - 2 - 3"), -4.0); // left associative
    assert_eq!(a_of("8 / 4 / 2"), 1.0);
    assert_eq!(a_of("1 + 2 * 3"), 7.0); // precedence
    assert_eq!(a_of("-(1 + 2)"), -3.0);
    assert_eq!(a_of("--1"), 1.0);
    assert_eq!(a_of("+1"), 1.0);
    assert_eq!(a_of("2 * -3"), -6.0);
    assert_eq!(a_of("((((3))))"), 3.0);
    assert_eq!(a_of("1e-3"), 1e-3);
    assert_eq!(a_of("\"1e-3\""), 1e-3);
    assert_eq!(a_of("2.0e-4"), 2.0e-4);
    assert_eq!(a_of("\"2.5E+2 / 1e2\""), 2.5);
    assert_eq!(a_of("\".5\""), 0.5);
    assert_eq!(a_of("\"3.\""), 3.0);
    assert_eq!(a_of("\"0.1\""), 0.1);
    assert_eq!(a_of("2*pi"), 2.0 * PI);
    assert_eq!(a_of("7"), 7.0);
    assert_eq!(a_of("-0.25"), -0.25);
}

#[test]
fn units() {
    assert_eq!(a_of("\"130 mm\""), 0.13);
    assert_eq!(a_of("130 mm"), 0.13);
    assert_eq!(a_of("130mm"), 0.13);
    assert_eq!(a_of("\"13 cm\""), 0.13);
    assert_eq!(a_of("0.13 m"), 0.13);
    assert_eq!(a_of("1e-3 m"), 1e-3);
    assert_eq!(a_of("(100 + 30) mm"), 0.13);
    assert_eq!(a_of("\"0 mm\""), 0.0);
    let r = load(
        "name: r\njoints:\n  - alpha: -90 deg\n    offset: \"-45 deg\"\n    \
         limits: {position: [-160 deg, pi/2 rad]}\n    link: {mass: 500 g}\n",
    );
    let j = &r.joints[0];
    assert_eq!(j.alpha, -FRAC_PI_2);
    assert_eq!(j.offset, -FRAC_PI_4);
    assert_eq!(j.limits.position, Some([deg(-160.0), FRAC_PI_2]));
    assert_eq!(j.link.mass, 0.5);
    let r = load(
        "name: r\njoints:\n  - {alpha: 180 deg, link: {mass: 2 kg, com: [1 cm, 2 mm, 0.5 m]}}\n",
    );
    assert_eq!(r.joints[0].alpha, PI);
    assert_eq!(r.joints[0].link.mass, 2.0);
    assert_eq!(r.joints[0].link.com, [0.01, 0.002, 0.5]);
}

#[test]
fn prismatic_joint_uses_lengths_for_offset_and_limits() {
    let r = load(
        "name: r\njoints:\n  - type: prismatic\n    theta: 90 deg\n    offset: 10 cm\n    \
         limits: {position: [0 mm, 500 mm]}\n  - type: prismatic\n    d: 0\n",
    );
    let j = &r.joints[0];
    assert_eq!(j.joint_type, JointType::Prismatic);
    assert_eq!(j.theta, FRAC_PI_2);
    assert_eq!(j.offset, 0.1);
    assert_eq!(j.d, 0.0);
    assert_eq!(j.limits.position, Some([0.0, 0.5]));
    assert_eq!(r.joints[1].d, 0.0);
}

#[test]
fn wrong_unit_is_rejected() {
    let e = load_err("name: r\njoints:\n  - a: 90 deg\n");
    assert_eq!((e.line(), e.column()), (Some(3), Some(8)));
    assert_eq!(
        e.message(),
        "joints[0].a is a length: allowed units are m, cm, mm, found `deg` (an angle) in \"90 deg\""
    );
    let e = load_err("name: r\njoints:\n  - alpha: \"1 m\"\n");
    assert_eq!((e.line(), e.column()), (Some(3), Some(12)));
    assert!(e.message().contains("joints[0].alpha is an angle: allowed units are rad, deg"), "{e}");
}

#[test]
fn defaults() {
    let r = load("name: minimal\njoints:\n  - {}\n  - a: 1\n  - name: tip\n  - {}\n");
    assert_eq!(r.gravity, STANDARD_GRAVITY);
    assert_eq!(r.gravity, [0.0, 0.0, -9.80665]);
    assert_eq!(r.convention, Convention::Standard);
    assert_eq!(r.description, None);
    assert_eq!(r.joint_names, ["joint1", "joint2", "tip", "joint4"]);
    assert_eq!(r.base, Pose::IDENTITY);
    assert_eq!(r.tool, Pose::IDENTITY);
    let j = &r.joints[0];
    assert_eq!(j.joint_type, JointType::Revolute);
    assert_eq!((j.a, j.alpha, j.d, j.theta, j.offset), (0.0, 0.0, 0.0, 0.0, 0.0));
    assert_eq!(j.limits, Default::default());
    assert_eq!(j.friction, Default::default());
    assert_eq!(j.motor, None);
    assert_eq!(j.link, Default::default());
    assert_eq!(r.payload, Default::default());
    assert_eq!(r.joints[1].a, 1.0);
}

#[test]
fn defaults_within_blocks() {
    let r = load(
        "name: r\nbase: {xyz: [1, 2, 3]}\ntool: {rpy: [0, 0, pi]}\njoints:\n  - motor: {inertia: 1e-4}\n    \
         friction: {viscous: 0.5}\n    limits: {velocity: 2}\n    link: {mass: 1, inertia: {zz: 0.1, xx: 0.05, yy: 0.05}}\n\
         payload: {mass: 2}\n",
    );
    assert_eq!(r.base.xyz, [1.0, 2.0, 3.0]);
    assert_eq!(r.base.rpy, [0.0; 3]);
    assert_eq!(r.tool.xyz, [0.0; 3]);
    assert_eq!(r.tool.rpy, [0.0, 0.0, PI]);
    let j = &r.joints[0];
    assert_eq!(j.motor.unwrap().gear_ratio, 1.0);
    assert_eq!(j.motor.unwrap().inertia, 1e-4);
    assert_eq!(j.friction.coulomb, 0.0);
    assert_eq!(j.friction.viscous, 0.5);
    assert_eq!(j.limits.velocity, Some(2.0));
    assert_eq!((j.limits.position, j.limits.acceleration, j.limits.effort), (None, None, None));
    assert_eq!(j.link.com, [0.0; 3]);
    let i = j.link.inertia;
    assert_eq!((i.xx, i.yy, i.zz, i.xy, i.xz, i.yz), (0.05, 0.05, 0.1, 0.0, 0.0, 0.0));
    assert_eq!(r.payload.mass, 2.0);
    assert_eq!(r.payload.com, [0.0; 3]);
}

#[test]
fn full_spec_example_loads() {
    // The example of docs/robot-description.md, with a second (prismatic) joint.
    let r = load(
        r#"name: puma560                    # required: [a-z][a-z0-9_]*
description: Unimation PUMA 560  # optional free text
convention: standard             # standard (default) | modified
gravity: [0, 0, -9.81]           # world-frame gravity
base:
  xyz: [0, 0, 0]
  rpy: [0, 0, 0]
joints:
  - name: waist
    type: revolute
    a: 0
    alpha: pi/2
    d: 0
    offset: 0
    limits:
      position: [-2.79, 2.79]
      velocity: 2.0
      acceleration: 10.0
      effort: 97.6
    friction:
      viscous: 0.0
      coulomb: 0.0
    motor:
      inertia: 2.0e-4
      gear_ratio: 62.6
    link:
      mass: 17.4
      com: [-0.3638, 0.006, 0.2275]
      inertia:
        xx: 0.13
        yy: 0.524
        zz: 0.539
        xy: 0
        xz: 0
        yz: 0
  - name: slide
    type: prismatic
    theta: 0
tool:
  xyz: [0, 0, 0.1]
  rpy: [0, 0, 0]
payload:
  mass: 0
  com: [0, 0, 0]
  inertia: {xx: 0, yy: 0, zz: 0, xy: 0, xz: 0, yz: 0}
"#,
    );
    assert_eq!(r.description.as_deref(), Some("Unimation PUMA 560"));
    assert_eq!(r.joint_names, ["waist", "slide"]);
    let l = r.joints[0].limits;
    assert_eq!(
        (l.position, l.velocity, l.acceleration, l.effort),
        (Some([-2.79, 2.79]), Some(2.0), Some(10.0), Some(97.6))
    );
    assert_eq!(r.joints[0].motor.unwrap().reflected_inertia(), 62.6 * 62.6 * 2.0e-4);
    assert_eq!(r.joints[1].joint_type, JointType::Prismatic);
    assert_eq!(r.tool.xyz, [0.0, 0.0, 0.1]);
}

#[test]
fn degenerate_inertias_pass() {
    // A point mass, a thin rod along x (xx = 0, yy = zz), a flat plate in the
    // xy plane (zz = xx + yy), and the same rod turned 45 degrees about z
    // (off-diagonal terms; principal moments 0, m, m).
    for inertia in [
        "{}",
        "{xx: 0, yy: 1/12, zz: 1/12}",
        "{xx: 0.1, yy: 0.2, zz: 0.1 + 0.2}",
        "{xx: 0.5, yy: 0.5, zz: 1, xy: -0.5}",
        "{xx: 1/3, yy: 1/3, zz: 2/3, xy: -1/3}",
    ] {
        let text = format!("name: r\njoints:\n  - link: {{mass: 1, inertia: {inertia}}}\n");
        if let Err(e) = Robot::from_yaml_str(&text, "t.yaml") {
            panic!("{inertia}: {e}");
        }
    }
}

#[test]
fn yaml_number_spellings() {
    assert_eq!(a_of("0x10"), 16.0);
    assert_eq!(a_of("0o17"), 15.0);
    assert_eq!(a_of("!!str 0.5"), 0.5);
    assert_eq!(a_of("!!float 2"), 2.0);
    assert_eq!(a_of("'0.25'"), 0.25);
    assert_eq!(a_of("+1.5"), 1.5);
    assert_eq!(a_of("-.5"), -0.5);
    assert_eq!(a_of("1."), 1.0);
    assert_eq!(a_of("4e-05"), 4e-05);
    assert_eq!(a_of("0.6718299999999999"), 0.6718299999999999);
    // free text stays as written
    let r = load("name: r\ndescription: 2024\njoints: [{}]\n");
    assert_eq!(r.description.as_deref(), Some("2024"));
    let r = load("name: r\ndescription: |\n  two\n  lines\njoints: [{}]\n");
    assert_eq!(r.description.as_deref(), Some("two\nlines\n"));
}

#[test]
fn yaml_anchors_aliases_and_merge_keys() {
    let r = load(
        "name: r\njoints:\n  - &j\n    a: 1\n    link: &l {mass: 3}\n  - *j\n  - <<: *j\n    a: 2\n  - link: *l\n",
    );
    assert_eq!(r.dof(), 4);
    assert_eq!([r.joints[0].a, r.joints[1].a, r.joints[2].a, r.joints[3].a], [1.0, 1.0, 2.0, 0.0]);
    assert!(r.joints.iter().all(|j| j.link.mass == 3.0));
}
