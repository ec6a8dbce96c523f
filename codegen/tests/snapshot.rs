//! The generated code for `planar2`, reviewed as a snapshot: any change to
//! the emitter shows up here as a diff (`cargo insta review` to accept).

use robodyn_testkit::{robot, robot_path};

#[test]
fn planar2_generated_code() {
    let code = robodyn_codegen::GeneratedRobot::new(&robot("planar2"), "robots/planar2.yaml")
        .and_then(|generated| generated.file())
        .expect("formats");
    insta::assert_snapshot!(code);
}

#[test]
fn generation_is_deterministic() {
    let path = robot_path("puma560");
    let first = robodyn_codegen::generate(&path).expect("generates");
    let second = robodyn_codegen::generate(&path).expect("generates");
    assert_eq!(first, second);
}
