// `S` is the generated impls' number type parameter.
#[robodyn::robot_dynamics("robots/planar2.yaml")]
pub struct S;

fn main() {}
