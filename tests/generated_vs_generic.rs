//! Every robot in `robots/` (the bundled list, `robots/bundled.rs`),
//! compiled through `#[robot_dynamics]`, against the generic solver: all five
//! dynamics functions and the three tool-kinematics functions on 1,000
//! random states each, and the kinematics against finite differences.

use robodyn::kinematics::Kinematics;
use robodyn::nalgebra::Isometry3;
use robodyn::{Dynamics, NewtonEuler, ToolKinematics};
use robodyn_testkit::{
    assert_close, check_tool_kinematics_by_differences, robot, with_bundled_robots, Rng,
    BUNDLED_ROBOTS,
};

macro_rules! generated_matches_generic {
    ($($name:ident => $type:ident, $n:literal, $file:literal;)*) => {$(
        mod $name {
            use super::*;

            #[robodyn::robot_dynamics($file)]
            struct $type;

            #[test]
            fn generated_matches_generic() {
                let name = stringify!($name);
                assert_eq!($type::DOF, $n);
                assert_eq!($type::NAME, name);
                let generic = NewtonEuler::<$n>::new(&robot(name)).expect("joint count");
                let generated = $type;
                let mut rng = Rng::new(0x1234_5678 + $n);
                for _ in 0..1000 {
                    let q = rng.vector::<$n>(std::f64::consts::PI);
                    let qd = rng.vector::<$n>(3.0);
                    let qdd = rng.vector::<$n>(10.0);
                    assert_close(
                        &generated.inverse_dynamics(&q, &qd, &qdd),
                        &generic.inverse_dynamics(&q, &qd, &qdd),
                        1e-12,
                        "inverse_dynamics",
                    );
                    assert_close(&generated.mass_matrix(&q), &generic.mass_matrix(&q), 1e-12, "M");
                    assert_close(
                        &generated.coriolis(&q, &qd),
                        &generic.coriolis(&q, &qd),
                        1e-12,
                        "V",
                    );
                    assert_close(&generated.gravity(&q), &generic.gravity(&q), 1e-12, "G");
                    assert_close(
                        &generated.friction(&qd),
                        &generic.friction(&qd),
                        1e-12,
                        "friction",
                    );
                }
                // sign(0) = 0 in the generated friction too.
                let zero = robodyn::nalgebra::SVector::<f64, $n>::zeros();
                assert_eq!(generated.friction(&zero), zero);
            }

            #[test]
            fn generated_kinematics_match_generic() {
                let name = stringify!($name);
                let generic = Kinematics::<$n>::from_robot(&robot(name)).expect("joint count");
                let generated = $type;
                let mut rng = Rng::new(0x4b1e_0000 + $n);
                for _ in 0..1000 {
                    let q = rng.vector::<$n>(std::f64::consts::PI);
                    let qd = rng.vector::<$n>(3.0);
                    let (pose, expected) = (generated.tool_pose(&q), generic.tool_pose(&q));
                    let rotation = |p: &Isometry3<f64>| p.rotation.to_rotation_matrix().into_inner();
                    assert_close(&rotation(&pose), &rotation(&expected), 1e-12, "tool rotation");
                    assert_close(
                        &pose.translation.vector,
                        &expected.translation.vector,
                        1e-12,
                        "tool position",
                    );
                    assert_close(
                        &generated.tool_jacobian(&q),
                        &generic.tool_jacobian(&q),
                        1e-12,
                        "tool_jacobian",
                    );
                    assert_close(
                        &generated.tool_bias_acceleration(&q, &qd),
                        &generic.tool_bias_acceleration(&q, &qd),
                        1e-12,
                        "tool_bias_acceleration",
                    );
                }
                // The finite-difference checks the runtime's kinematics tests
                // run on the generic kinematics, on the generated code.
                check_tool_kinematics_by_differences(&generated, &mut rng, 25, name);
            }
        }
    )*};
}

with_bundled_robots!(generated_matches_generic);

/// Every file in `robots/` is covered above: the tests are made from the
/// bundled list, so a new robot file must be added to `robots/bundled.rs`.
#[test]
fn every_robot_file_is_tested() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/robots");
    let mut files = 0;
    for entry in std::fs::read_dir(dir).expect("robots/") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "yaml") {
            let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or_default().to_string();
            assert!(
                BUNDLED_ROBOTS.iter().any(|b| b.name == stem),
                "robots/{stem}.yaml is not tested here"
            );
            files += 1;
        }
    }
    assert_eq!(files, BUNDLED_ROBOTS.len(), "robots/bundled.rs lists a robot with no file");
}
