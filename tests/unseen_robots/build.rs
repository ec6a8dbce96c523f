//! Generates code for a handful of random robots nobody has seen (1 to 8
//! joints, both conventions; `Rng::robot_yaml` of robodyn-testkit): the robot
//! files are written as YAML (so the loader reads them as a user's would),
//! generated with `robodyn_codegen::GeneratedRobot` as a build script would,
//! and `tests/matches_generic.rs` compares the compiled code against the
//! generic solver.

use robodyn::model::Convention;
use robodyn_testkit::Rng;
use std::fmt::Write as _;
use std::path::PathBuf;

/// The joint counts of the robots, `unseen0` to `unseen7`.
const DOFS: [usize; 8] = [1, 2, 3, 4, 5, 6, 7, 8];

fn fail(message: String) -> ! {
    println!("cargo:warning={message}");
    std::process::exit(1);
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let mut rng = Rng::new(0x5eed_1234_abcd_0001);
    let mut module = String::new();
    for (index, dof) in DOFS.into_iter().enumerate() {
        let name = format!("unseen{index}");
        let convention = if index % 2 == 0 { Convention::Standard } else { Convention::Modified };
        let yaml = rng.robot_yaml(&name, convention, dof);
        let file_name = format!("{name}.yaml");
        let file = out.join(&file_name);
        if let Err(e) = std::fs::write(&file, &yaml) {
            fail(format!("{}: {e}", file.display()));
        }
        let robot = robodyn::Robot::from_yaml_str(&yaml, &file_name)
            .unwrap_or_else(|e| fail(format!("random robot rejected: {e}")));
        let code = robodyn_codegen::GeneratedRobot::new(&robot, &file_name)
            .and_then(|generated| generated.file())
            .unwrap_or_else(|e| fail(e.to_string()));
        let _ = writeln!(module, "pub mod {name} {{\n{code}\n}}");
    }
    let path = out.join("unseen_robots.rs");
    if let Err(e) = std::fs::write(&path, module) {
        fail(format!("{}: {e}", path.display()));
    }
}
