//! `robodyn check` of a URDF, and `robodyn convert --to urdf`.

use robodyn::loader::urdf::{self, UrdfOptions};
use robodyn::{JointType, Robot};
use std::fmt::Write as _;
use std::path::Path;

/// `robodyn check ARM.urdf`: the chain, its joints (origin, axis, moved
/// mass, limits), the locked joints, the masses and any warning.
pub fn check(path: &Path, options: &UrdfOptions) -> Result<String, String> {
    let loaded = urdf::load_file(path, options).map_err(|e| e.to_string())?;
    let robot = &loaded.robot;
    let mut out = String::new();
    let _ = writeln!(out, "{}: valid URDF", path.display());
    let _ = writeln!(out, "name:       {}", robot.name);
    let _ = writeln!(out, "chain:      {}", loaded.chain.join(" -> "));
    let _ = writeln!(out, "tool:       {}", loaded.tool);
    let _ = writeln!(out, "joints:     {}", robot.dof());
    let locked = if loaded.locked.is_empty() {
        "none".to_string()
    } else {
        format!("{} (at zero, their links merged)", loaded.locked.join(", "))
    };
    let _ = writeln!(out, "locked:     {locked}");
    let _ = writeln!(
        out,
        "total mass: {:.3} kg moving (+ {:.3} kg fixed to the root)",
        robot.total_mass(),
        loaded.base_mass
    );
    let g = robot.gravity;
    let _ = writeln!(out, "gravity:    {} {} {} m/s² (root link frame)", g[0], g[1], g[2]);
    let _ = writeln!(
        out,
        "\n  #  name                  type       axis               origin xyz [m]               rpy [rad]                 moved mass [kg]"
    );
    for (i, (joint, name)) in robot.joints.iter().zip(&robot.joint_names).enumerate() {
        let kind = match (joint.joint_type, joint.limits.position) {
            (JointType::Prismatic, _) => "prismatic",
            (JointType::Revolute, Some(_)) => "revolute",
            (JointType::Revolute, None) => "continuous",
        };
        let v3 = |v: [f64; 3]| format!("{:>7.4} {:>7.4} {:>7.4}", v[0], v[1], v[2]);
        let _ = writeln!(
            out,
            "{:>3}  {:<20}  {:<9}  {}  {}  {}  {:.3}",
            i + 1,
            name,
            kind,
            v3(joint.axis),
            v3(joint.origin.xyz),
            v3(joint.origin.rpy),
            joint.link.mass
        );
    }
    for warning in &loaded.warnings {
        let _ = writeln!(out, "\nwarning: {warning}");
    }
    if let Some(warning) = super::singular_mass_matrix(robot) {
        let _ = writeln!(out, "\nwarning: {warning}");
    }
    Ok(out)
}

/// `robodyn convert ROBOT.yaml --to urdf [-o FILE]`.
pub fn convert_to_urdf(robot_path: &Path, output: Option<&Path>) -> Result<String, String> {
    let robot = match robodyn::loader::RobotFormat::of(robot_path).map_err(|e| e.to_string())? {
        robodyn::loader::RobotFormat::Yaml => {
            Robot::from_yaml_file(robot_path).map_err(|e| e.to_string())?
        }
        robodyn::loader::RobotFormat::Urdf => {
            return Err(format!("{}: is a URDF already", robot_path.display()))
        }
    };
    let text = urdf::to_urdf(&robot, &robot_path.display().to_string());
    // Read back before it is written: a value URDF's frames derive from the
    // robot's (a centre of mass moved into the joint's frame) can fall
    // outside what a robot file may hold, and would otherwise be written
    // into a file that robodyn itself refuses.
    if let Err(e) = Robot::from_urdf_str(&text, "the converted URDF") {
        return Err(format!(
            "{}: cannot be converted to URDF: reading it back fails: {e}",
            robot_path.display()
        ));
    }
    super::write_or_return(output, text)
}
