//! The URDF loader on small files written here: what it refuses (each
//! error at the `file:line:col` of the offending text, found in the input
//! by a marker rather than copied from the loader), and what it does with
//! fixed joints, locked joints, tools, limits, friction, right angles,
//! gravity and names.
#![cfg(feature = "yaml")]

use robodyn_core::body::BodyChain;
use robodyn_core::loader::urdf::{self, UrdfOptions};
use robodyn_core::{Dynamics, JointType, NewtonEuler, Robot};
use robodyn_testkit::{assert_close, workspace_dir, Rng};

const FILE: &str = "arm.urdf";

/// A three-link arm: base -> (revolute j1) -> upper -> (fixed) -> flange
/// -> (prismatic j2) -> fore -> (fixed) -> tool0; `EXTRA` is replaced by
/// more elements.
const ARM: &str = r#"<?xml version="1.0"?>
<robot name="Test-Arm 2">
  <link name="base"><inertial><mass value="5"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="upper">
    <inertial>
      <origin xyz="0.1 0 0.05" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><geometry><mesh filename="package://arm/meshes/upper.dae"/></geometry></visual>
  </link>
  <link name="flange"><inertial><origin xyz="0 0 0"/><mass value="1"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="fore">
    <inertial><mass value="1.5"/><inertia ixx="0.01" iyy="0.01" izz="0.005" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="tool0"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="150" velocity="3.15"/>
    <dynamics damping="0.5" friction="1.25"/>
  </joint>
  <joint name="upper_to_flange" type="fixed">
    <parent link="upper"/><child link="flange"/>
    <origin xyz="0.3 0 0" rpy="1.57079632679 0 0"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="flange"/><child link="fore"/>
    <origin xyz="0 0.05 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.4" effort="0" velocity="0.5"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="fore"/><child link="tool0"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <gazebo reference="fore"><material>Gazebo/Grey</material></gazebo>
  <transmission name="t1"><type>transmission_interface/SimpleTransmission</type></transmission>
  EXTRA
</robot>
"#;

fn arm(extra: &str) -> String {
    ARM.replace("EXTRA", extra)
}

fn load(text: &str, options: &UrdfOptions) -> Result<urdf::UrdfRobot, robodyn_core::LoadError> {
    urdf::load(text, FILE, options)
}

/// 1-based line and column (in characters) of byte offset `at` of `text`.
fn line_col(text: &str, at: usize) -> (usize, usize) {
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// `text` is refused with a message containing `message`, at the first
/// occurrence of `marker` (plus `skip` bytes, e.g. to a value after `="`).
#[track_caller]
fn refused_at(text: &str, options: &UrdfOptions, marker: &str, skip: usize, message: &str) {
    let at = text.find(marker).unwrap_or_else(|| panic!("marker {marker:?} not in the text"));
    refused_at_byte(text, options, at + skip, message);
}

#[track_caller]
fn refused_at_byte(text: &str, options: &UrdfOptions, at: usize, message: &str) {
    let (line, col) = line_col(text, at);
    let e = load(text, options).map(|_| ()).expect_err(message);
    let shown = e.to_string();
    assert!(shown.contains(message), "{shown}\nexpected: {message}");
    assert_eq!((e.line(), e.column()), (Some(line), Some(col)), "{shown}");
    assert!(shown.starts_with(&format!("{FILE}:{line}:{col}: ")), "{shown}");
}

/// The value of attribute `attr` in the first element that starts with `element`.
#[track_caller]
fn refused_value(text: &str, element: &str, attr: &str, message: &str) {
    refused_with_value(text, &UrdfOptions::default(), element, attr, message);
}

#[track_caller]
fn refused_with_value(text: &str, options: &UrdfOptions, element: &str, attr: &str, message: &str) {
    let start = text.find(element).unwrap_or_else(|| panic!("{element:?} not in the text"));
    let key = format!("{attr}=\"");
    let offset = text[start..].find(&key).unwrap_or_else(|| panic!("{key} after {element}"));
    refused_at_byte(text, options, start + offset + key.len(), message);
}

fn none() -> UrdfOptions {
    UrdfOptions::default()
}

fn tip(name: &str) -> UrdfOptions {
    UrdfOptions { tip: Some(name.to_owned()), ..UrdfOptions::default() }
}

#[test]
fn the_arm_loads_as_its_chain() {
    let loaded = load(&arm(""), &none()).expect("loads");
    let r = &loaded.robot;
    assert_eq!(r.name, "test_arm_2", "sanitised name");
    assert_eq!(r.joint_names, ["j1", "j2"]);
    assert_eq!(loaded.chain, ["base", "upper", "flange", "fore"]);
    assert_eq!(loaded.tool, "fore");
    assert!(loaded.locked.is_empty() && loaded.warnings.is_empty());
    assert_eq!(loaded.base_mass, 5.0);
    assert_eq!(r.gravity, [0.0, 0.0, -9.81]);
    assert_eq!(r.tool, robodyn_core::Pose::IDENTITY);
    let [j1, j2] = [r.joints[0], r.joints[1]];
    assert_eq!((j1.joint_type, j2.joint_type), (JointType::Revolute, JointType::Prismatic));
    assert_eq!(j1.limits.position, Some([-3.0, 3.0]));
    assert_eq!((j1.limits.effort, j1.limits.velocity), (Some(150.0), Some(3.15)));
    assert_eq!((j2.limits.effort, j2.limits.velocity), (None, Some(0.5)), "effort 0 = none");
    assert_eq!((j1.friction.viscous, j1.friction.coulomb), (0.5, 1.25));
    assert_eq!(j2.axis, [1.0, 0.0, 0.0]);
    // The printed right angle is snapped: exactly pi/2.
    assert_eq!(j2.origin.rpy[0], std::f64::consts::FRAC_PI_2);
    // Fixed joint merged: upper (2 kg at (0.1, 0, 0.05)) and flange (1 kg,
    // a point at (0.3, 0, 0)) in upper's frame.
    let link = j1.link;
    assert_eq!(link.mass, 3.0);
    let com = [(2.0 * 0.1 + 0.3) / 3.0, 0.0, 2.0 * 0.05 / 3.0];
    assert_close(&link.com, &com, 1e-15, "merged com");
    // About the merged com: each body's own inertia plus m (|d|^2 1 - d d^T).
    let d1 = [0.1 - com[0], 0.0, 0.05 - com[2]];
    let d2 = [0.3 - com[0], 0.0, -com[2]];
    let shift = |m: f64, d: [f64; 3], a: usize, b: usize| {
        let dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        m * (if a == b { dd } else { 0.0 } - d[a] * d[b])
    };
    let expected = [
        0.01 + shift(2.0, d1, 0, 0) + shift(1.0, d2, 0, 0),
        0.02 + shift(2.0, d1, 1, 1) + shift(1.0, d2, 1, 1),
        0.02 + shift(2.0, d1, 2, 2) + shift(1.0, d2, 2, 2),
        shift(2.0, d1, 0, 1) + shift(1.0, d2, 0, 1),
        shift(2.0, d1, 0, 2) + shift(1.0, d2, 0, 2),
        shift(2.0, d1, 1, 2) + shift(1.0, d2, 1, 2),
    ];
    let i = link.inertia;
    assert_close(&[i.xx, i.yy, i.zz, i.xy, i.xz, i.yz], &expected, 1e-14, "merged inertia");
    // The fixed joint's origin is carried into j2's.
    assert_close(&j2.origin.xyz, &[0.3, 0.0, 0.05], 1e-15, "carried origin");
    assert_eq!(r.total_mass(), 4.5);
}

#[test]
fn a_named_tool_is_the_rigidly_attached_link() {
    let options = UrdfOptions { tool: Some("tool0".to_owned()), ..none() };
    let loaded = load(&arm(""), &options).expect("loads");
    assert_eq!(loaded.tool, "tool0");
    assert_eq!(loaded.robot.tool.xyz, [0.0, 0.0, 0.1]);
}

/// A gripper finger (a movable joint off the chain) locked at zero has the
/// same dynamics as the same finger on a fixed joint, and is listed.
#[test]
fn locked_joints_are_fixed_at_zero() {
    let finger = |kind: &str, parent: &str| {
        arm(&format!(
            r#"<link name="finger"><inertial><origin xyz="0.02 0 0.01"/><mass value="0.3"/>
                 <inertia ixx="0.001" iyy="0.002" izz="0.002" ixy="0" ixz="0" iyz="0"/></inertial></link>
               <joint name="finger_joint" type="{kind}">
                 <parent link="{parent}"/><child link="finger"/><origin xyz="0 0.03 0.08" rpy="0.2 0 0"/>
                 <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
                 <mimic joint="j2" multiplier="1"/>
               </joint>"#
        ))
    };
    let refused = load(&finger("prismatic", "flange"), &none()).expect_err("branches");
    assert!(refused.message().contains("name the tip"), "{refused}");
    assert!(refused.message().contains("\"fore\"") && refused.message().contains("\"finger\""));
    let locked = load(&finger("prismatic", "flange"), &tip("fore")).expect("loads with a tip");
    assert_eq!(locked.locked, ["finger_joint"]);
    let fixed = load(&finger("fixed", "flange"), &none()).expect("loads");
    assert!(fixed.locked.is_empty());
    let a = NewtonEuler::<2>::new(&locked.robot).expect("2");
    let b = NewtonEuler::<2>::new(&fixed.robot).expect("2");
    let mut rng = Rng::new(5);
    for _ in 0..20 {
        let (q, qd, qdd) = (rng.vector::<2>(1.0), rng.vector::<2>(1.0), rng.vector::<2>(1.0));
        assert_close(
            &a.inverse_dynamics(&q, &qd, &qdd),
            &b.inverse_dynamics(&q, &qd, &qdd),
            0.0,
            "tau",
        );
    }
    // Beyond the tip, a tool through the locked joint is not rigidly attached.
    let options = UrdfOptions { tool: Some("finger".to_owned()), ..tip("fore") };
    refused_at(
        &finger("prismatic", "fore"),
        &options,
        "<link name=\"finger\">",
        0,
        "not rigidly attached to the tip",
    );
    // On the chain the mimic joint is refused, at its <mimic>.
    refused_at(&finger("prismatic", "fore"), &none(), "<mimic", 0, "mimics another joint");
}

#[test]
fn options_gravity_and_tip() {
    let options = UrdfOptions { gravity: Some([0.0, 9.8, 0.0]), ..tip("upper") };
    let loaded = load(&arm(""), &options).expect("loads");
    assert_eq!(loaded.robot.gravity, [0.0, 9.8, 0.0]);
    assert_eq!(loaded.robot.dof(), 1);
    assert_eq!(loaded.locked, ["j2"], "beyond the tip: locked");
    assert_eq!(loaded.robot.joints[0].link.mass, 4.5, "everything beyond j1 merged");
}

#[test]
fn continuous_joints_have_no_position_limit_and_axes_are_snapped() {
    let text = arm("")
        .replace(r#"type="revolute""#, r#"type="continuous""#)
        .replace(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0.00000000000001 -1.00000000000001 0"/>"#);
    let loaded = load(&text, &none()).expect("loads");
    let j1 = loaded.robot.joints[0];
    assert_eq!(j1.limits.position, None);
    assert_eq!(j1.limits.velocity, Some(3.15));
    assert_eq!(j1.axis, [0.0, -1.0, 0.0]);
}

/// Right angles printed rounded (UR's files) come out exact in the body
/// chain: every twist and turn of the UR5's placements is 0 or ±1.
#[test]
fn printed_right_angles_give_exact_placements() {
    let path = workspace_dir().join("tests/data/urdf/ur5.urdf");
    let robot = Robot::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
    let chain = BodyChain::from_robot(&robot);
    for body in &chain.bodies {
        let p = body.placement;
        for v in [p.cos_alpha, p.sin_alpha, p.cos_gamma, p.sin_gamma, p.cos_beta, p.sin_beta] {
            assert!([0.0, 1.0, -1.0].contains(&v), "{p:?}");
        }
    }
}

#[test]
fn from_file_goes_by_extension() {
    let dir = workspace_dir();
    let urdf = Robot::from_file(dir.join("tests/data/urdf/ur5.urdf")).expect("urdf");
    assert_eq!(urdf.name, "ur5");
    let yaml = Robot::from_file(dir.join("robots/ur5.yaml")).expect("yaml");
    assert_eq!(yaml.dof(), 6);
    let e = Robot::from_file("arm.sdf").expect_err("unknown extension");
    assert!(e.to_string().contains("`.sdf`"), "{e}");
    assert!(e.to_string().starts_with("arm.sdf: "), "{e}");
    let e = Robot::from_file("arm").expect_err("no extension");
    assert!(e.to_string().contains("no extension"), "{e}");
}

#[test]
fn names_are_sanitised_for_type_names() {
    assert_eq!(urdf::sanitized_name("UR5e"), "ur5e");
    assert_eq!(urdf::sanitized_name("kinova-j2s6s200"), "kinova_j2s6s200");
    assert_eq!(urdf::sanitized_name("2dof arm"), "r2dof_arm");
    assert_eq!(urdf::sanitized_name(""), "r");
}

#[test]
fn joint_types_refused() {
    for kind in ["floating", "planar"] {
        let text =
            arm("").replace(r#"name="j1" type="revolute""#, &format!(r#"name="j1" type="{kind}""#));
        refused_value(&text, "<joint name=\"j1\"", "type", "fixed-base chains only");
    }
    let text = arm("").replace(r#"name="j1" type="revolute""#, r#"name="j1" type="spherical""#);
    refused_value(&text, "<joint name=\"j1\"", "type", "unknown type \"spherical\"");
}

#[test]
fn tree_shape_refused() {
    // A second parent.
    let extra =
        r#"<joint name="again" type="fixed"><parent link="base"/><child link="fore"/></joint>"#;
    let text = arm(extra);
    refused_with_value(&text, &none(), "<child link=\"fore\"/></joint>", "link", "");
    let e = load(&text, &none()).expect_err("two parents");
    assert!(e.message().contains("child of joint \"j2\" and of joint \"again\""), "{e}");
    // A cycle beside the tree: a -> b -> a.
    let extra = r#"<link name="a"/><link name="b"/>
      <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
      <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>"#;
    refused_at(&arm(extra), &none(), "<link name=\"a\"", 0, "form a cycle");
    // Two roots.
    refused_at(&arm(r#"<link name="loose"/>"#), &none(), "<link name=\"loose\"", 0, "2 root links");
    // A joint naming no link.
    let text = arm("").replace(r#"<child link="fore"/>"#, r#"<child link="forearm"/>"#);
    refused_value(&text, "<child link=\"forearm", "link", "no link named \"forearm\"");
    // Duplicates.
    refused_value(
        &arm(r#"<link name="upper"/>"#),
        "<link name=\"upper\"/>",
        "name",
        "a second link named",
    );
    // No movable joint.
    let text = arm("")
        .replace(r#"type="revolute""#, r#"type="fixed""#)
        .replace(r#"type="prismatic""#, r#"type="fixed""#);
    refused_at(&text, &none(), "<robot", 0, "no movable joint");
}

#[test]
fn tip_and_tool_refused() {
    refused_at(&arm(""), &tip("hand"), "<robot", 0, "the tip link \"hand\" is not a link");
    let options = UrdfOptions { tool: Some("hand".to_owned()), ..none() };
    refused_at(&arm(""), &options, "<robot", 0, "the tool link \"hand\" is not a link");
    let options = UrdfOptions { tool: Some("upper".to_owned()), ..none() };
    refused_at(
        &arm(""),
        &options,
        "<link name=\"upper\"",
        0,
        "not rigidly attached to the tip \"fore\"",
    );
    refused_at(&arm(""), &tip("base"), "<link name=\"base\"", 0, "no movable joint between");
}

#[test]
fn axes_refused() {
    let text = arm("").replace(r#"<axis xyz="1 0 0"/>"#, r#"<axis xyz="0 0 0"/>"#);
    refused_value(&text, "<axis xyz=\"0 0 0", "xyz", "zero axis");
    let text = arm("").replace(r#"<axis xyz="1 0 0"/>"#, r#"<axis xyz="1 1 0"/>"#);
    refused_value(
        &text,
        "<axis xyz=\"1 1 0",
        "xyz",
        "must be a unit vector (within 1e-6), its length is 1.4142135623730951",
    );
    let text = arm("").replace(r#"<axis xyz="1 0 0"/>"#, r#"<axis xyz="1 0"/>"#);
    refused_value(&text, "<axis xyz=\"1 0\"", "xyz", "must be 3 numbers, found 2");
}

#[test]
fn numbers_refused() {
    let text = arm("").replace(r#"<mass value="2"/>"#, r#"<mass value="-2"/>"#);
    refused_value(
        &text,
        "<mass value=\"-2",
        "value",
        "the mass of link \"upper\" must be >= 0 kg, found -2",
    );
    for bad in ["nan", "inf", "-infinity", "1e999"] {
        let text = arm("").replace(r#"xyz="0 0 0.3""#, &format!(r#"xyz="0 {bad} 0.3""#));
        refused_value(&text, &format!("<origin xyz=\"0 {bad}"), "xyz", "must be finite");
    }
    // An angle whose sine f64 no longer resolves: the bound of joint values.
    let text = arm("").replace(r#"xyz="0 0 0.3" rpy="0 0 0""#, r#"xyz="0 0 0.3" rpy="0 1e308 0""#);
    refused_value(
        &text,
        "<origin xyz=\"0 0 0.3\" rpy=\"0 1e308",
        "rpy",
        "<origin rpy> angle 1e308 rad is beyond ±1000000 rad",
    );
    let text = arm("").replace(r#"xyz="0 0 0.3" rpy="0 0 0""#, r#"xyz="0 0 0.3" rpy="0 -1e6 0""#);
    assert!(load(&text, &none()).is_ok(), "-1e6 rad is within the bound");
    let text = arm("").replace(r#"<mass value="2"/>"#, r#"<mass value="two"/>"#);
    refused_value(
        &text,
        "<mass value=\"two",
        "value",
        "<mass value> must be a number, found \"two\"",
    );
    let text = arm("").replace(r#"lower="-3" upper="3""#, r#"lower="3" upper="-3""#);
    refused_at(&text, &none(), "<limit lower=\"3\"", 0, "limit lower 3 > upper -3");
    let text = arm("").replace(r#"damping="0.5""#, r#"damping="-0.5""#);
    refused_value(&text, "<dynamics damping=\"-0.5", "damping", "dynamics damping must be >= 0");
    let text = arm("").replace(r#"velocity="3.15""#, r#"velocity="-3.15""#);
    refused_value(&text, "<limit lower=\"-3\"", "velocity", "limit velocity must be >= 0");
}

#[test]
fn missing_attributes_refused() {
    let text = arm("").replace(r#"<joint name="j1" type="revolute">"#, r#"<joint name="j1">"#);
    refused_at(&text, &none(), "<joint name=\"j1\">", 0, "<joint> needs the attribute `type`");
    let text = arm("").replace(r#"<mass value="2"/>"#, r#"<mass/>"#);
    refused_at(&text, &none(), "<mass/>", 0, "<mass> needs the attribute `value`");
    let text = arm("").replace(r#"ixx="0.01" iyy="0.02""#, r#"iyy="0.02""#);
    refused_at(&text, &none(), "<inertia iyy=\"0.02\"", 0, "<inertia> needs the attribute `ixx`");
    let text = arm("").replace(r#"<robot name="Test-Arm 2">"#, "<robot>");
    refused_at(&text, &none(), "<robot>", 0, "<robot> needs the attribute `name`");
    let text = arm("").replace(r#"<parent link="flange"/>"#, "");
    refused_at(&text, &none(), "<joint name=\"j2\"", 0, "joint \"j2\" needs a <parent link=");
}

#[test]
fn impossible_inertia_refused_or_warned() {
    let text = arm("")
        .replace(r#"ixx="0.01" iyy="0.02" izz="0.02""#, r#"ixx="0.01" iyy="0.02" izz="0.05""#);
    let message = "the inertia of link \"upper\" breaks the triangle inequality xx + yy >= zz";
    refused_at(&text, &none(), "<inertia ixx=\"0.01\" iyy=\"0.02\" izz=\"0.05\"", 0, message);
    let options = UrdfOptions { accept_nonphysical_inertia: true, ..none() };
    let loaded = load(&text, &options).expect("accepted");
    assert_eq!(loaded.warnings.len(), 1);
    assert!(loaded.warnings[0].contains(message), "{:?}", loaded.warnings);
}

#[test]
fn documents_that_are_no_urdf_refused() {
    refused_at(
        "<sdf version=\"1.6\"/>",
        &none(),
        "<sdf",
        0,
        "root element is <robot>, found <sdf>",
    );
    let text = "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n  <xacro:macro name=\"m\"/>\n</robot>";
    refused_at(text, &none(), "<xacro:macro", 0, "expand the file with `xacro` first");
    let e = load("<robot name=\"r\">\n  <link name=\"a\">\n</robot>", &none()).expect_err("XML");
    assert!(e.message().starts_with("XML: "), "{e}");
    assert_eq!(e.line(), Some(3), "{e}");
    let e =
        load("<!DOCTYPE robot [<!ENTITY a \"b\">]><robot name=\"r\"/>", &none()).expect_err("DTD");
    assert!(e.message().starts_with("XML: "), "{e}");
    refused_at("<robot name=\"r\"/>", &none(), "<robot", 0, "the robot has no <link>");
}

#[test]
fn an_inertial_needs_one_inertia_and_a_link_one_inertial() {
    let fore = r#"<inertial><mass value="1.5"/><inertia ixx="0.01" iyy="0.01" izz="0.005" ixy="0" ixz="0" iyz="0"/></inertial>"#;
    assert!(ARM.contains(fore));
    // No <inertia>: urdfdom refuses it too (it is not a zero inertia).
    let text =
        ARM.replace(fore, r#"<inertial><mass value="1.5"/></inertial>"#).replace("EXTRA", "");
    refused_at(
        &text,
        &none(),
        r#"<inertial><mass value="1.5"/></inertial>"#,
        0,
        "<inertial> needs an <inertia>",
    );
    // A second <inertial> (or <mass>, <inertia>) would be dropped silently.
    let text = ARM.replace(fore, &format!("{fore}\n    {fore}")).replace("EXTRA", "");
    let second = text.find(fore).map(|at| at + fore.len() + 5).expect("the first");
    refused_at_byte(&text, &none(), second, "<link> has a second <inertial>: it takes one");
    let twice = fore.replace(r#"<mass value="1.5"/>"#, r#"<mass value="1.5"/><mass value="2.5"/>"#);
    let text = ARM.replace(fore, &twice).replace("EXTRA", "");
    refused_at(
        &text,
        &none(),
        r#"<mass value="2.5"/>"#,
        0,
        "<inertial> has a second <mass>: it takes one",
    );
}

#[test]
fn a_second_element_of_a_joint_is_refused_at_it() {
    // Each would be dropped silently by a reader that takes the first.
    for (first, second) in [
        (r#"<parent link="flange"/>"#, r#"<parent link="tool0"/>"#),
        (r#"<child link="fore"/>"#, r#"<child link="base"/>"#),
        (r#"<origin xyz="0 0.05 0" rpy="0 0 0"/>"#, r#"<origin xyz="0 0 1"/>"#),
        (r#"<axis xyz="1 0 0"/>"#, r#"<axis xyz="0 1 0"/>"#),
        (
            r#"<limit lower="0" upper="0.4" effort="0" velocity="0.5"/>"#,
            r#"<limit lower="0" upper="0.1" effort="0" velocity="0.5"/>"#,
        ),
    ] {
        let tag = &second[1..second.find(' ').expect("an attribute")];
        let text = arm("").replacen(first, &format!("{first}{second}"), 1);
        refused_at(
            &text,
            &none(),
            second,
            0,
            &format!("<joint> has a second <{tag}>: it takes one"),
        );
    }
    let text = arm("").replace(
        r#"<dynamics damping="0.5" friction="1.25"/>"#,
        r#"<dynamics damping="0.5" friction="1.25"/><dynamics damping="9"/>"#,
    );
    refused_at(
        &text,
        &none(),
        r#"<dynamics damping="9"/>"#,
        0,
        "<joint> has a second <dynamics>: it takes one",
    );
    // The inertial origin of a link too.
    let text = arm("").replace(
        r#"<origin xyz="0.1 0 0.05" rpy="0 0 0"/>"#,
        r#"<origin xyz="0.1 0 0.05" rpy="0 0 0"/><origin xyz="0 0 0"/>"#,
    );
    refused_at(
        &text,
        &none(),
        r#"<origin xyz="0 0 0"/>"#,
        0,
        "<inertial> has a second <origin>: it takes one",
    );
}

#[test]
fn values_beyond_the_bound_are_refused_at_the_value() {
    let text = ARM.replace(r#"<mass value="2"/>"#, r#"<mass value="1e308"/>"#);
    let beyond = "<mass value> = 1e308 is beyond ±1e9, the largest value";
    refused_value(&text, r#"<mass value="1e308""#, "value", beyond);
    let text = ARM.replace(r#"ixx="0.01" iyy="0.02""#, r#"ixx="2e9" iyy="0.02""#);
    refused_value(&text, r#"ixx="2e9""#, "ixx", "<inertia ixx> = 2000000000 is beyond ±1e9");
    let text = ARM.replace(r#"xyz="0.3 0 0""#, r#"xyz="0.3 -1e10 0""#);
    refused_value(&text, r#"xyz="0.3 -1e10"#, "xyz", "<origin xyz> = -10000000000 is beyond ±1e9");
    let text = ARM.replace(r#"damping="0.5""#, r#"damping="5e9""#);
    refused_value(
        &text,
        r#"damping="5e9""#,
        "damping",
        "<dynamics damping> = 5000000000 is beyond",
    );
    // An `rpy` angle keeps its tighter bound and message.
    let text = ARM.replace(r#"rpy="1.57079632679 0 0""#, r#"rpy="1e308 0 0""#);
    refused_value(
        &text,
        r#"rpy="1e308"#,
        "rpy",
        "<origin rpy> angle 1e308 rad is beyond ±1000000 rad",
    );
    // A `<limit>` is only compared with: URDFs write 1e16 for "none".
    let text = ARM.replace(r#"effort="150" velocity="3.15""#, r#"effort="1e16" velocity="1e16""#);
    let robot = load(&text, &none()).expect("a limit of 1e16 is no limit").robot;
    assert_eq!(robot.joints[0].limits.effort, Some(1e16));
    // At the bound, a robot (joint 1 carries the upper arm and the 1 kg
    // flange fixed to it).
    let text = ARM.replace(r#"<mass value="2"/>"#, r#"<mass value="1e9"/>"#);
    let robot = load(&text, &none()).expect("within the bound").robot;
    assert_eq!(robot.joints[0].link.mass, 1e9 + 1.0);
}

#[test]
fn subnormal_numbers_are_refused_at_the_value() {
    let text = arm("").replace(r#"<mass value="2"/>"#, r#"<mass value="1e-320"/>"#);
    refused_value(&text, r#"<mass value="1e-320""#, "value", "<mass value> = 1e-320 is subnormal");
    let text = arm("").replace(r#"<axis xyz="1 0 0"/>"#, r#"<axis xyz="1 5e-324 0"/>"#);
    refused_value(&text, r#"<axis xyz="1 5e-324"#, "xyz", "<axis xyz> = 5e-324 is subnormal");
}
