// The path is relative to CARGO_MANIFEST_DIR: trybuild's project, where
// tests/macro_errors.rs copies the robot files of tests/ui/.
#[robodyn::robot_dynamics("tests/ui/massless_joint.yaml")]
pub struct MasslessJoint;

fn main() {}
