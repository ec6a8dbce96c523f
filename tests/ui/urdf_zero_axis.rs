// A URDF error: the loader's file:line:col on the path literal.
#[robodyn::robot_dynamics("tests/ui/urdf_zero_axis.urdf")]
pub struct BadAxis;

fn main() {}
