//! Every rejection of the YAML loader, each with its exact line and column.
//! Columns are 1-based characters; the YAML is written out so they can be
//! counted.
#![cfg(feature = "yaml")]

use robodyn_core::{LoadError, Robot};

#[track_caller]
fn reject(text: &str, line: usize, column: usize, fragment: &str) -> LoadError {
    let e = match Robot::from_yaml_str(text, "arm.yaml") {
        Ok(r) => panic!("expected an error containing {fragment:?}, loaded {r:?}"),
        Err(e) => e,
    };
    assert_eq!(e.file(), "arm.yaml");
    assert!(e.message().contains(fragment), "message {:?} lacks {fragment:?}", e.message());
    assert_eq!((e.line(), e.column()), (Some(line), Some(column)), "{e}");
    assert_eq!(e.to_string(), format!("arm.yaml:{line}:{column}: {}", e.message()));
    assert!(!e.to_string().contains("NaN"), "{e}");
    e
}

/// `name: r` and one joint with the given lines (indented 4, after `  - `).
fn joint(body: &str) -> String {
    format!("name: r\njoints:\n  - {body}\n")
}

// ---- unknown keys (position: the key) ----

#[test]
fn unknown_top_level_key() {
    let e = reject(
        "name: r\njoints: [{}]\ngravty: [0, 0, -9.81]\n",
        3,
        1,
        "unknown key `gravty` at the top level",
    );
    assert!(e.message().contains("did you mean `gravity`?"), "{e}");
    assert!(e.message().contains("expected one of: name, description, convention, gravity"), "{e}");
}

#[test]
fn unknown_joint_key() {
    let e = reject(
        "name: r\njoints:\n  - a: 0\n    alpa: pi/2\n",
        4,
        5,
        "unknown key `alpa` in joints[0]",
    );
    assert!(e.message().contains("did you mean `alpha`?"), "{e}");
}

#[test]
fn unknown_nested_key() {
    reject(
        "name: r\njoints:\n  - a: 0\n  - link:\n      mass: 1\n      inertia: {xx: 1, ixx: 1}\n",
        6,
        24,
        "unknown key `ixx` in joints[1].link.inertia",
    );
    reject(&joint("limits: {speed: 1}"), 3, 14, "unknown key `speed` in joints[0].limits");
    reject(
        "name: r\njoints: [{}]\ntool: {xyz: [0, 0, 0], rot: [0, 0, 0]}\n",
        3,
        24,
        "unknown key `rot` in tool",
    );
    reject(
        "name: r\njoints: [{}]\npayload: {mass: 1, cog: [0, 0, 0]}\n",
        3,
        20,
        "unknown key `cog` in payload",
    );
}

#[test]
fn duplicate_key() {
    reject(
        "name: r\njoints:\n  - a: 1\n    a: 2\n",
        4,
        5,
        "duplicate key `a` in joints[0] (first given at line 3)",
    );
}

// ---- missing required keys (position: the mapping that lacks it) ----

#[test]
fn missing_name() {
    reject(
        "# a robot\njoints:\n  - a: 1\n",
        2,
        1,
        "the top level is missing the required key `name`",
    );
}

#[test]
fn missing_joints() {
    reject(
        "\nname: r\ngravity: [0, 0, -9.81]\n",
        2,
        1,
        "the top level is missing the required key `joints`",
    );
}

#[test]
fn missing_link_mass() {
    reject(
        "name: r\njoints:\n  - a: 1\n    link:\n      com: [0, 0, 0]\n",
        5,
        7,
        "joints[0].link is missing the required key `mass`",
    );
}

#[test]
fn missing_payload_mass() {
    reject(
        "name: r\njoints: [{}]\npayload: {com: [0, 0, 0.1]}\n",
        3,
        10,
        "payload is missing the required key `mass`",
    );
}

#[test]
fn missing_motor_inertia() {
    reject(
        &joint("motor: {gear_ratio: 50}"),
        3,
        12,
        "joints[0].motor is missing the required key `inertia`",
    );
}

// ---- no joints ----

#[test]
fn no_joints() {
    reject(
        "name: r\njoints: []\n",
        2,
        9,
        "joints must list at least one joint, found an empty list",
    );
    reject(
        "name: r\njoints:\n",
        2,
        7,
        "joints must be a list of joints (`- a: ...`), found nothing (null)",
    );
    reject(
        "name: r\njoints:\n  a: 1\n",
        3,
        3,
        "joints must be a list of joints (`- a: ...`), found a mapping",
    );
}

// ---- numbers that are not finite ----

#[test]
fn not_finite() {
    reject(&joint("a: .nan"), 3, 8, "joints[0].a must be finite, found .nan");
    reject(&joint("d: -.inf"), 3, 8, "joints[0].d must be finite, found -.inf");
    reject(&joint("a: 1e999"), 3, 8, "joints[0].a must be finite");
    reject(
        &joint("a: \"1e999\""),
        3,
        8,
        "joints[0].a must be finite, found \"1e999\", which overflows",
    );
    reject(
        &joint("a: 1/0"),
        3,
        8,
        "joints[0].a must be finite, found \"1/0\", which divides by zero",
    );
    reject(&joint("a: 0/0"), 3, 8, "which divides by zero");
    reject(&joint("a: 1/(1 - 1)"), 3, 8, "which divides by zero");
    reject(&joint("a: 1e300 * 1e300"), 3, 8, "which overflows");
    reject(&joint("a: 1e308 + 1e308 - 1e308"), 3, 8, "which overflows");
    reject(
        "name: r\ngravity: [0, 0, .inf]\njoints: [{}]\n",
        2,
        17,
        "gravity[2] must be finite, found .inf",
    );
}

// ---- units ----

#[test]
fn wrong_unit_dimension() {
    reject(
        &joint("a: 90 deg"),
        3,
        8,
        "joints[0].a is a length: allowed units are m, cm, mm, found `deg` (an angle) in \"90 deg\"",
    );
    reject(
        &joint("alpha: 5 mm"),
        3,
        12,
        "joints[0].alpha is an angle: allowed units are rad, deg, found `mm` (a length)",
    );
    reject(
        &joint("link: {mass: 3 m}"),
        3,
        18,
        "joints[0].link.mass is a mass: allowed units are kg, g, found `m` (a length)",
    );
    // position limits and offset take the joint's dimension
    reject(
        &joint("type: prismatic\n    limits: {position: [0, 90 deg]}"),
        4,
        28,
        "joints[0].limits.position[1] is a length: allowed units are m, cm, mm",
    );
    reject(
        &joint("limits: {position: [0 mm, 1]}"),
        3,
        25,
        "joints[0].limits.position[0] is an angle: allowed units are rad, deg",
    );
    reject(&joint("type: prismatic\n    offset: 5 deg"), 4, 13, "joints[0].offset is a length");
}

#[test]
fn an_offset_beyond_a_million_is_refused_at_it() {
    // Part of every joint value, q + offset: beyond ±1e6 rad f64 no longer
    // resolves the joint's motion (the bound of a path's joint values).
    reject(
        &joint("offset: 1e308"),
        3,
        13,
        "joints[0].offset = 1e308 rad is beyond ±1000000 rad, where f64 no longer resolves",
    );
    reject(&joint("type: prismatic\n    offset: -2e6"), 4, 13, "joints[0].offset = -2000000 m");
    assert!(Robot::from_yaml_str(&joint("offset: -1e6"), "arm.yaml").is_ok());
}

#[test]
fn fixed_angles_beyond_a_million_are_refused_at_them() {
    // alpha, a prismatic joint's theta and a pose's rpy: their sine and
    // cosine, like a joint value's, fade beyond ±1e6 rad.
    reject(
        &joint("alpha: 1e308"),
        3,
        12,
        "joints[0].alpha = 1e308 rad is beyond ±1000000 rad, where f64 no longer resolves its sine and cosine",
    );
    reject(
        &joint("type: prismatic\n    theta: -3e6"),
        4,
        12,
        "joints[0].theta = -3000000 rad is beyond",
    );
    reject(
        "name: r\nbase: {rpy: [0, 2e6, 0]}\njoints:\n  - {}\n",
        2,
        17,
        "base.rpy[1] = 2000000 rad is beyond ±1000000 rad",
    );
    reject(
        "name: r\njoints:\n  - {}\ntool:\n  rpy: [0, 0, 1e8 deg]\n",
        5,
        15,
        "tool.rpy[2] = 1745329.2",
    );
    assert!(Robot::from_yaml_str(&joint("alpha: -1e6"), "arm.yaml").is_ok());
    assert!(Robot::from_yaml_str(
        "name: r\nbase: {rpy: [1e6, 0, 0]}\njoints:\n  - {}\n",
        "arm.yaml"
    )
    .is_ok());
}

#[test]
fn unit_on_a_field_without_units() {
    reject(
        "name: r\ngravity: [0, 0, -9.81 m]\njoints: [{}]\n",
        2,
        17,
        "gravity[2] takes no unit suffix (it is in SI units), found `m`",
    );
    reject(
        &joint("friction: {viscous: 1 kg}"),
        3,
        25,
        "joints[0].friction.viscous takes no unit suffix",
    );
    reject(
        &joint("limits: {velocity: 90 deg}"),
        3,
        24,
        "joints[0].limits.velocity takes no unit suffix",
    );
    reject(
        &joint("link: {mass: 1, inertia: {xx: 1 kg}}"),
        3,
        35,
        "joints[0].link.inertia.xx takes no unit suffix",
    );
}

// ---- malformed expressions ----

#[test]
fn malformed_expressions() {
    reject(&joint("a: pi/"), 3, 8, "joints[0].a must be a length (a number or an expression like `0.1` or `130 mm`); in \"pi/\", expected a number, `pi` or `(` before the end at character 4");
    reject(&joint("a: 2 pi"), 3, 8, "expected an operator (+ - * /) or the end at character 3");
    reject(&joint("a: (1 + 2"), 3, 8, "expected `)` at character 7");
    reject(
        &joint("a: 1 + 2)"),
        3,
        8,
        "expected an operator or the end (this `)` has no `(`) at character 6",
    );
    reject(&joint("a: 2e"), 3, 8, "expected the digits of the exponent at character 3");
    reject(
        &joint("a: \"1,5\""),
        3,
        8,
        "in \"1,5\", expected a number, `pi`, an operator or a parenthesis at character 2",
    );
    reject(
        &joint("a: \"1 ^ 2\""),
        3,
        8,
        "expected a number, `pi`, an operator or a parenthesis at character 3",
    );
    reject(&joint("a: 2*foo"), 3, 8, "joints[0].a: unknown name `foo` in \"2*foo\" (expressions know `pi` and the unit suffixes m, cm, mm)");
    reject(
        &joint("a: 1 mm + 2"),
        3,
        8,
        "joints[0].a: the unit `mm` in \"1 mm + 2\" must come last",
    );
    reject(
        &joint("a: (1 cm) * 2"),
        3,
        8,
        "joints[0].a: the unit `cm` in \"(1 cm) * 2\" must come last",
    );
    reject(&joint("a: mm"), 3, 8, "expected a number before the unit at character 1");
    reject(&joint("a: \"\""), 3, 8, "joints[0].a must be a length, found an empty string");
    let deep = format!("a: \"{}1{}\"", "(".repeat(40), ")".repeat(40));
    reject(&joint(&deep), 3, 8, "nests parentheses or signs deeper than 32");
    let long = format!("a: \"{}\"", "1+".repeat(600) + "1");
    reject(&joint(&long), 3, 8, "joints[0].a: the expression is longer than 1000 characters");
}

// ---- wrong types ----

#[test]
fn wrong_types() {
    reject(&joint("a: [1]"), 3, 8, "joints[0].a must be a length (a number or an expression like `0.1` or `130 mm`), found a list of 1 item");
    reject(
        &joint("alpha: true"),
        3,
        12,
        "joints[0].alpha must be an angle (a number or an expression like `pi/2` or `-90 deg`), found `true`",
    );
    reject(&joint("d:\n    a: 1"), 3, 6, "joints[0].d must be a length (a number or an expression like `0.1` or `130 mm`), found nothing (null)");
    reject(
        &joint("link: {mass: 1, com: [1, 2]}"),
        3,
        26,
        "joints[0].link.com must be a list of 3 numbers [x, y, z], found a list of 2 items",
    );
    reject(&joint("link: 5"), 3, 11, "joints[0].link must be a mapping (key: value), found 5");
    reject(
        &joint("limits: {position: 1}"),
        3,
        24,
        "joints[0].limits.position must be a list [lower, upper], found 1",
    );
    reject(
        &joint("limits: {position: [1, 2, 3]}"),
        3,
        24,
        "joints[0].limits.position must be a list [lower, upper], found a list of 3 items",
    );
    reject(
        "name: r\nconvention: craig\njoints: [{}]\n",
        2,
        13,
        "convention must be `standard` or `modified`, found \"craig\"",
    );
    reject(
        &joint("type: rotary"),
        3,
        11,
        "joints[0].type must be `revolute` or `prismatic`, found \"rotary\"",
    );
    reject(
        "name: r\ndescription: [free, text]\njoints: [{}]\n",
        2,
        14,
        "description must be text, found a list of 2 items",
    );
    reject(
        "name: r\nbase: [0, 0, 0]\njoints: [{}]\n",
        2,
        7,
        "base must be a mapping (key: value), found a list of 3 items",
    );
    reject("name: r\njoints:\n  - 5\n", 3, 5, "joints[0] must be a mapping (key: value), found 5");
    reject(
        "- name: r\n",
        1,
        1,
        "the top level must be a mapping (key: value), found a list of 1 item",
    );
    reject(
        "name: r\njoints: [{}]\n[1]: 2\n",
        3,
        1,
        "keys at the top level must be names, found a list of 1 item",
    );
}

#[test]
fn empty_file() {
    reject("", 1, 1, "the file is empty");
    reject("# only a comment\n", 1, 1, "the file is empty");
    reject("---\n...\n", 1, 4, "the file is empty");
}

#[test]
fn yaml_syntax_error() {
    reject("name: r\njoints: [{a: 1}\n", 2, 9, "invalid YAML: ");
    reject("name: r\n  joints: []\n", 2, 9, "invalid YAML: ");
    reject(
        "name: r\njoints: [{}]\n---\nname: s\n",
        3,
        1,
        "a robot file holds one YAML document; found a second one",
    );
}

// ---- physics: mass ----

#[test]
fn negative_mass() {
    reject(
        "name: arm\njoints:\n  - a: 1\n  - a: 2\n  - link:\n      mass: -2\n",
        6,
        13,
        "joints[2].link.mass must be >= 0 kg, found -2",
    );
    reject(
        "name: r\njoints: [{}]\npayload: {mass: -500 g}\n",
        3,
        17,
        "payload.mass must be >= 0 kg, found -0.5",
    );
}

// ---- physics: inertia ----

#[test]
fn inertia_triangle_inequality() {
    // Armstrong's Puma link 3 (the reference file's comment): Ixx + Izz < Iyy.
    let e = reject(
        "name: arm\njoints:\n  - a: 1\n  - a: 2\n  - link:\n      mass: 4.8\n      inertia: {xx: 0.066, yy: 0.086, zz: 0.0125}\n",
        7,
        16,
        "joints[2].link.inertia breaks the triangle inequality xx + zz >= yy: 0.066 + 0.0125 < 0.086 (short by 0.0075 kg·m²)",
    );
    assert_eq!(
        e.to_string(),
        "arm.yaml:7:16: joints[2].link.inertia breaks the triangle inequality xx + zz >= yy: 0.066 + 0.0125 < 0.086 (short by 0.0075 kg·m²)"
    );
    reject(
        &joint("link: {mass: 1, inertia: {xx: 1, yy: 1, zz: 3}}"),
        3,
        30,
        "breaks the triangle inequality xx + yy >= zz: 1 + 1 < 3 (short by 1 kg·m²)",
    );
    reject(
        &joint(
            "link:\n      mass: 1\n      inertia:\n        xx: 2.5\n        yy: 1\n        zz: 1",
        ),
        6,
        9,
        "breaks the triangle inequality yy + zz >= xx: 1 + 1 < 2.5 (short by 0.5 kg·m²)",
    );
}

#[test]
fn inertia_tolerance_is_tight() {
    // 1e-9 relative is well beyond rounding (the tolerance is 1e-12)
    reject(
        &joint("link: {mass: 1, inertia: {xx: 1, yy: 1, zz: 2.000000001}}"),
        3,
        30,
        "breaks the triangle inequality xx + yy >= zz: 1 + 1 < 2.000000001 (short by 1e-9 kg·m²)",
    );
    reject(
        &joint("link: {mass: 1, inertia: {xx: 1, yy: 1, zz: 1, xy: 1.000000001}}"),
        3,
        30,
        "is not positive semi-definite",
    );
}

#[test]
fn inertia_principal_triangle_inequality() {
    // Principal moments 0, 0, 1 (a rod's, but with the axial moment): the
    // diagonal 0, 0.5, 0.5 passes, the principal moments do not.
    reject(
        &joint("link: {mass: 1, inertia: {xx: 0, yy: 0.5, zz: 0.5, yz: 0.5}}"),
        3,
        30,
        "joints[0].link.inertia breaks the triangle inequality of its principal moments (0, 0, 1 kg·m²): 0 + 0 < 1 (short by 1 kg·m²)",
    );
}

#[test]
fn inertia_not_positive_semi_definite() {
    reject(
        &joint("link: {mass: 1, inertia: {xx: 1, yy: 1, zz: 1, xy: 2}}"),
        3,
        30,
        "joints[0].link.inertia is not positive semi-definite: its principal moments are -1, 1, 3 kg·m² (all must be >= 0)",
    );
    reject(
        &joint("link: {mass: 1, inertia: {xx: -1, yy: 1, zz: 1}}"),
        3,
        30,
        "is not positive semi-definite: its principal moments are -1, 1, 1",
    );
    reject(
        "name: r\njoints: [{}]\npayload:\n  mass: 1\n  inertia: {xx: 1, yy: 1, zz: 1, xz: 1.5}\n",
        5,
        12,
        "payload.inertia is not positive semi-definite: its principal moments are -0.5, 1, 2.5 kg·m²",
    );
}

#[test]
fn payload_inertia_triangle() {
    reject(
        "name: r\njoints: [{}]\npayload: {mass: 1, inertia: {xx: 1, yy: 1, zz: 2.5}}\n",
        3,
        29,
        "payload.inertia breaks the triangle inequality xx + yy >= zz: 1 + 1 < 2.5",
    );
}

// ---- joint table ----

#[test]
fn position_limits_lower_above_upper() {
    reject(
        &joint("limits: {position: [90 deg, -90 deg]}"),
        3,
        24,
        "joints[0].limits.position must be [lower, upper] with lower <= upper, found lower 1.5707963267948966 rad > upper -1.5707963267948966 rad",
    );
    reject(
        &joint("type: prismatic\n    limits:\n      position: [0.5, 0.1]"),
        5,
        17,
        "lower 0.5 m > upper 0.1 m",
    );
}

#[test]
fn theta_on_revolute_joint() {
    reject(
        "name: r\njoints:\n  - type: revolute\n    theta: 0\n",
        4,
        5,
        "joints[0].theta is only for a prismatic joint; a revolute joint has theta = q + offset",
    );
    reject(
        "name: r\njoints:\n  - {a: 1, theta: pi}\n",
        3,
        12,
        "joints[0].theta is only for a prismatic joint",
    );
}

#[test]
fn nonzero_d_on_prismatic_joint() {
    reject(
        "name: r\njoints:\n  - type: prismatic\n    d: 0.2\n",
        4,
        8,
        "joints[0].d must not be set on a prismatic joint, which has d = q + offset; found 0.2 m",
    );
}

// ---- names ----

#[test]
fn invalid_robot_name() {
    reject("name: Puma560\njoints: [{}]\n", 1, 7, "name must match [a-z][a-z0-9_]* (a lowercase letter, then lowercase letters, digits or `_`), found \"Puma560\"");
    reject("name: 2dof\njoints: [{}]\n", 1, 7, "name must match [a-z][a-z0-9_]*");
    reject("name: my-arm\njoints: [{}]\n", 1, 7, "found \"my-arm\"");
    reject("name: \"\"\njoints: [{}]\n", 1, 7, "found \"\"");
    reject("name: 560\njoints: [{}]\n", 1, 7, "name must match [a-z][a-z0-9_]* (a lowercase letter, then lowercase letters, digits or `_`), found \"560\"");
    reject(
        "name: true\njoints: [{}]\n",
        1,
        7,
        "name must be a name matching [a-z][a-z0-9_]*, found `true`",
    );
}

#[test]
fn invalid_joint_name() {
    reject(
        "name: r\njoints:\n  - name: Waist\n",
        3,
        11,
        "joints[0].name must match [a-z][a-z0-9_]*",
    );
    reject(
        "name: r\njoints:\n  - {}\n  - name: wrist roll\n",
        4,
        11,
        "joints[1].name must match [a-z][a-z0-9_]*",
    );
}

#[test]
fn duplicate_joint_name() {
    reject(
        "name: r\njoints:\n  - name: elbow\n  - name: elbow\n",
        4,
        11,
        "joints[1].name `elbow` is already the name of joints[0]",
    );
    // an explicit name that a default name also takes
    reject(
        "name: r\njoints:\n  - {}\n  - name: joint1\n",
        4,
        11,
        "joints[1].name `joint1` is already the name of joints[0]",
    );
    reject(
        "name: r\njoints:\n  - name: joint2\n  - {}\n",
        4,
        5,
        "joints[1].name `joint2` is already the name of joints[0]",
    );
}

// ---- motor, friction and limit bounds ----

#[test]
fn negative_motor_inertia() {
    reject(
        &joint("motor: {inertia: -2.0e-4, gear_ratio: 62.6}"),
        3,
        22,
        "joints[0].motor.inertia must be >= 0, found -0.0002",
    );
}

#[test]
fn zero_gear_ratio() {
    reject(
        &joint("motor: {inertia: 1e-4, gear_ratio: 0}"),
        3,
        40,
        "joints[0].motor.gear_ratio must not be 0",
    );
}

#[test]
fn negative_friction() {
    reject(
        &joint("friction: {viscous: -0.1}"),
        3,
        25,
        "joints[0].friction.viscous must be >= 0, found -0.1",
    );
    reject(
        &joint("friction: {viscous: 0, coulomb: -3}"),
        3,
        37,
        "joints[0].friction.coulomb must be >= 0, found -3",
    );
}

#[test]
fn non_positive_limit_bounds() {
    reject(
        &joint("limits: {velocity: 0}"),
        3,
        24,
        "joints[0].limits.velocity must be > 0, found 0",
    );
    reject(
        &joint("limits: {acceleration: -10}"),
        3,
        28,
        "joints[0].limits.acceleration must be > 0, found -10",
    );
    reject(
        &joint("limits:\n      effort: -97.6"),
        4,
        15,
        "joints[0].limits.effort must be > 0, found -97.6",
    );
}

// ---- YAML features ----

#[test]
fn errors_through_aliases() {
    // An alias node is placed at the alias (`*l`), its contents where the
    // anchor defines them; the path is where the alias is used.
    reject(
        "name: r\njoints:\n  - link: &l {mass: 1, com: [0, 0]}\n  - link: *l\n",
        3,
        29,
        "joints[0].link.com must be a list of 3 numbers",
    );
    reject(
        "name: r\njoints:\n  - friction: &f {}\n  - link: *f\n",
        4,
        11,
        "joints[1].link is missing the required key `mass`",
    );
    reject(
        "name: r\njoints:\n  - &j {a: 1}\n  - {<<: *j, alpha: 1, limits: *j}\n",
        3,
        9,
        "unknown key `a` in joints[1].limits",
    );
}

#[test]
fn bad_merge_key() {
    reject(
        "name: r\njoints:\n  - <<: [1]\n",
        3,
        10,
        "a merge key `<<` takes a mapping or a list of mappings",
    );
}

#[test]
fn unknown_alias() {
    reject("name: r\njoints:\n  - link: *nowhere\n", 3, 11, "invalid YAML: ");
}

#[test]
fn unsupported_tag() {
    reject(
        "name: r\njoints:\n  - !joint {a: 1}\n",
        3,
        5,
        "the YAML tag `!joint` is not supported here",
    );
    reject(
        "name: r\njoints:\n  - a: !!binary aGVsbG8=\n",
        3,
        8,
        "the YAML tag `!!binary` is not supported here",
    );
}

// ---- size ----

#[test]
fn too_large_input_has_no_position() {
    let text = format!(
        "name: r\njoints: [{{}}]\ndescription: \"{}\"\n",
        "x".repeat(robodyn_core::loader::MAX_FILE_BYTES)
    );
    let e = Robot::from_yaml_str(&text, "big.yaml").unwrap_err();
    assert_eq!((e.line(), e.column()), (None, None));
    assert!(e.to_string().starts_with("big.yaml: the file is too large"), "{e}");
}

#[test]
fn deep_nesting_is_rejected_without_overflowing_the_stack() {
    for depth in [40, 1000, 100_000] {
        let text = format!("name: r\njoints: {}{}\n", "[".repeat(depth), "]".repeat(depth));
        let e = Robot::from_yaml_str(&text, "deep.yaml").unwrap_err();
        assert!(e.to_string().starts_with("deep.yaml:"), "{e}");
        let text = format!(
            "name: r\njoints:\n{}",
            (0..depth.min(300)).map(|i| format!("{}- \n", " ".repeat(2 * i))).collect::<String>()
        );
        let e = Robot::from_yaml_str(&text, "deep.yaml").unwrap_err();
        assert!(e.to_string().starts_with("deep.yaml:"), "{e}");
    }
}

#[test]
fn alias_bomb_is_rejected() {
    let mut text = String::from("a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n");
    for i in 1..10 {
        text.push_str(&format!(
            "a{i}: &a{i} [*a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}, *a{p}]\n",
            p = i - 1
        ));
    }
    let e = Robot::from_yaml_str(&text, "bomb.yaml").unwrap_err();
    assert!(e.to_string().starts_with("bomb.yaml:"), "{e}");
    assert!(e.message().contains("(counting alias copies)"), "{e}");
}

#[test]
fn values_beyond_the_bound_are_refused_at_the_value() {
    // Each at its line and column, in its SI unit, whatever unit it is
    // written in, in every kind of field: a mass, a length (from mm), a
    // number with no unit, an integer written in hex, a velocity limit.
    let at = |body: &str, needle: &str, fragment: &str| {
        let text = joint(body);
        let column = text.lines().nth(2).and_then(|l| l.find(needle)).expect("the value") + 1;
        reject(&text, 3, column, fragment)
    };
    let e = at("link: {mass: 1e308}", "1e308", "joints[0].link.mass = 1e308 kg is beyond ±1e9 kg");
    assert!(e.message().contains("inside f32's range"), "{e}");
    at("link: {mass: 1.5e9}", "1.5e9", "joints[0].link.mass = 1500000000 kg is beyond ±1e9 kg");
    at("d: 2e12 mm", "2e12", "joints[0].d = 2000000000 m is beyond ±1e9 m");
    at("link: {mass: 1, com: [0, -1e160, 0]}", "-1e160", "joints[0].link.com[1] = -1e160 m");
    at("motor: {inertia: 1, gear_ratio: 0x1000000000}", "0x", "gear_ratio = 68719476736 is beyond");
    at("link: {mass: 1, inertia: {xx: 2e9, yy: 2e9, zz: 2e9}}", "2e9", "inertia.xx = 2000000000");
    at(
        "limits: {velocity: 1e10}",
        "1e10",
        "joints[0].limits.velocity = 10000000000 is beyond ±1e9",
    );
    reject("name: r\ngravity: [0, 0, -1e10]\njoints: [{}]\n", 2, 17, "gravity[2] = -10000000000");
    // An angle keeps its own, tighter bound and message.
    at("alpha: 1e308", "1e308", "joints[0].alpha = 1e308 rad is beyond ±1000000 rad");
    // At the bound, and a revolute joint's position limits (angles, only
    // compared with), a robot.
    let text = joint(
        "{a: 1e9, d: -1e9, link: {mass: 1e9, com: [-1e9, 0, 0]}, limits: {position: [-1e300, \
         1e300], effort: 1e9}}",
    );
    let robot = Robot::from_yaml_str(&text, "arm.yaml").expect("within the bound");
    assert_eq!((robot.joints[0].a, robot.joints[0].link.mass), (1e9, 1e9));
}

#[test]
fn subnormal_numbers_are_refused_at_the_value() {
    // A mass of 1e-320 kg would load, and then every mass matrix would be
    // singular; in a unit too (1e-318 mm is 1e-321 m).
    let text = joint("link: {mass: 1e-320}");
    let column = text.lines().nth(2).and_then(|l| l.find("1e-320")).expect("the value") + 1;
    reject(&text, 3, column, "joints[0].link.mass = 1e-320 is subnormal (below 2.2e-308");
    let text = joint("d: 1e-318 mm");
    let column = text.lines().nth(2).and_then(|l| l.find("1e-318")).expect("the value") + 1;
    reject(&text, 3, column, "joints[0].d = 1e-321 is subnormal");
    // Zero, and the smallest normal number, are numbers.
    for value in ["0", "-0.0", "2.2250738585072014e-308"] {
        let text = joint(&format!("d: {value}"));
        assert!(Robot::from_yaml_str(&text, "arm.yaml").is_ok(), "{value}");
    }
}
