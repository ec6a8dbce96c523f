//! Generated functions run on `f32` too (one body over `S: Real`), so a
//! constant `f32` cannot hold would make every `f32` result infinite or
//! NaN: such a robot is refused, naming the function and the constant.

use robodyn_codegen::{GenerateError, GeneratedRobot};
use robodyn_core::Robot;

/// The two-link planar arm with its masses and inertias times `scale`
/// (built in code: a robot file bounds each value to ±1e9).
fn heavy_planar2(scale: f64) -> Robot {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/planar2.yaml");
    let mut robot = Robot::from_yaml_file(path).expect("planar2 loads");
    for joint in &mut robot.joints {
        let link = &mut joint.link;
        link.mass *= scale;
        let i = &mut link.inertia;
        for x in [&mut i.xx, &mut i.yy, &mut i.zz, &mut i.xy, &mut i.xz, &mut i.yz] {
            *x *= scale;
        }
    }
    robot
}

#[test]
fn a_constant_beyond_f32_is_refused_naming_the_function_and_the_constant() {
    // `M_11 = 1.88 + 0.8 cos q2` (robots/planar2.yaml's closed form) times
    // 1e39: constants of order 1e39, beyond f32's 3.4e38, from the first
    // function generated, inverse dynamics, on.
    let robot = heavy_planar2(1e39);
    let e = GeneratedRobot::new(&robot, "heavy.yaml").map(|_| ()).expect_err("beyond f32");
    let GenerateError::BeyondF32 { function, constant, .. } = &e else {
        panic!("expected BeyondF32, got {e:?}");
    };
    assert_eq!(*function, "inverse_dynamics");
    assert!(constant.is_finite() && constant.abs() > f64::from(f32::MAX), "{constant}");
    let shown = e.to_string();
    assert!(shown.starts_with("heavy.yaml: cannot generate `inverse_dynamics` of `planar2`"));
    assert!(shown.contains("beyond f32's range (±3.4e38)"), "{shown}");
    assert!(!shown.contains("inf") && !shown.contains("NaN"), "{shown}");
}

#[test]
fn constants_within_f32_generate() {
    // 1e30 times the arm's values: its constants stay below 1e32.
    let robot = heavy_planar2(1e30);
    GeneratedRobot::new(&robot, "heavy.yaml").expect("every constant fits f32");
}
