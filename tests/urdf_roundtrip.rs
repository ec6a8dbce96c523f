//! Every robot of `robots/` written as URDF (`robodyn convert --to urdf`,
//! `robodyn::loader::urdf::to_urdf`) and loaded back: the same dynamics and
//! tool kinematics as the YAML robot within 1e-12, motor inertia excepted
//! (URDF cannot express it: the converter leaves it out, in a comment). The
//! URDFs committed in `tests/data/urdf/roundtrip/` (Pinocchio's references
//! are computed from them) are what the converter writes today.

use robodyn::kinematics::Kinematics;
use robodyn::loader::urdf::{self, UrdfOptions};
use robodyn::{Dynamics, NewtonEuler, ToolKinematics};
use robodyn_testkit::{assert_close, robot, workspace_dir, Rng};

const TOLERANCE: f64 = 1e-12;

macro_rules! roundtrip {
    ($($name:ident => $type:ident, $n:literal, $file:literal;)*) => {$(
        #[test]
        fn $name() {
            let name = stringify!($name);
            let yaml = robot(name);
            let text = urdf::to_urdf(&yaml, $file);
            let committed = workspace_dir().join(format!("tests/data/urdf/roundtrip/{name}.urdf"));
            let committed = std::fs::read_to_string(&committed)
                .unwrap_or_else(|e| panic!("{}: {e}", committed.display()));
            assert_eq!(text, committed, "{name}: the committed URDF is not what convert writes \
                (rerun `bash benches/pinocchio/run.sh urdf-reference`)");
            let has_motors = yaml.joints.iter().any(|j| j.motor.is_some());
            assert_eq!(text.contains("motor reflected inertia"), has_motors, "{name}: motor comment");
            let options = UrdfOptions {
                tool: Some("tool".to_owned()),
                gravity: Some(yaml.gravity),
                ..UrdfOptions::default()
            };
            let loaded = urdf::load(&text, &format!("{name}.urdf"), &options)
                .unwrap_or_else(|e| panic!("{e}"));
            assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
            assert!(loaded.locked.is_empty());
            assert_eq!(loaded.robot.joint_names, yaml.joint_names);
            assert_eq!(loaded.robot.name, yaml.name);
            let mut rigid = yaml.clone();
            for joint in &mut rigid.joints {
                joint.motor = None;
            }
            for (back, joint) in loaded.robot.joints.iter().zip(&yaml.joints) {
                assert_eq!(back.limits.position, joint.limits.position, "{name}: position limits");
                assert_eq!(back.limits.velocity, joint.limits.velocity, "{name}: velocity limit");
                assert_eq!(back.limits.effort, joint.limits.effort, "{name}: effort limit");
                assert_eq!(back.friction, joint.friction, "{name}: friction");
            }
            assert_close(&[loaded.robot.total_mass()][..], &[yaml.total_mass()][..], TOLERANCE, "mass");
            let from_yaml = NewtonEuler::<$n>::new(&rigid).expect("joint count");
            let from_urdf = NewtonEuler::<$n>::new(&loaded.robot).expect("joint count");
            let kinematics_yaml = Kinematics::<$n>::from_robot(&rigid).expect("joint count");
            let kinematics_urdf = Kinematics::<$n>::from_robot(&loaded.robot).expect("joint count");
            let mut rng = Rng::new(0x0u64 + 7 * $n);
            for _ in 0..200 {
                let q = rng.vector::<$n>(std::f64::consts::PI);
                let qd = rng.vector::<$n>(3.0);
                let qdd = rng.vector::<$n>(10.0);
                assert_close(
                    &from_urdf.inverse_dynamics(&q, &qd, &qdd),
                    &from_yaml.inverse_dynamics(&q, &qd, &qdd),
                    TOLERANCE,
                    "tau",
                );
                assert_close(&from_urdf.mass_matrix(&q), &from_yaml.mass_matrix(&q), TOLERANCE, "M");
                assert_close(&from_urdf.coriolis(&q, &qd), &from_yaml.coriolis(&q, &qd), TOLERANCE, "V");
                assert_close(&from_urdf.gravity(&q), &from_yaml.gravity(&q), TOLERANCE, "G");
                let (a, b) = (kinematics_urdf.tool_pose(&q), kinematics_yaml.tool_pose(&q));
                assert_close(&a.translation.vector, &b.translation.vector, TOLERANCE, "tool position");
                assert_close(
                    &a.rotation.to_rotation_matrix().into_inner(),
                    &b.rotation.to_rotation_matrix().into_inner(),
                    TOLERANCE,
                    "tool rotation",
                );
            }
        }
    )*};
}

robodyn_testkit::with_bundled_robots!(roundtrip);

/// Motor inertia is the one thing lost: with it, the YAML robot's mass
/// matrix differs from the URDF's by exactly the reflected inertias.
#[test]
fn motor_inertia_is_what_the_urdf_leaves_out() {
    let yaml = robot("puma560");
    let options = UrdfOptions {
        tool: Some("tool".to_owned()),
        gravity: Some(yaml.gravity),
        ..UrdfOptions::default()
    };
    let loaded =
        urdf::load(&urdf::to_urdf(&yaml, "puma560.yaml"), "puma560.urdf", &options).expect("loads");
    let with_motors = NewtonEuler::<6>::new(&yaml).expect("6");
    let from_urdf = NewtonEuler::<6>::new(&loaded.robot).expect("6");
    let q = Rng::new(3).vector::<6>(1.0);
    let difference = with_motors.mass_matrix(&q) - from_urdf.mass_matrix(&q);
    let reflected: Vec<f64> =
        yaml.joints.iter().map(|j| j.motor.map_or(0.0, |m| m.reflected_inertia())).collect();
    assert!(reflected.iter().all(|&r| r > 0.0));
    assert_close(
        &difference,
        &robodyn::nalgebra::SMatrix::<f64, 6, 6>::from_diagonal(
            &robodyn::nalgebra::SVector::from_column_slice(&reflected),
        ),
        1e-12,
        "M difference",
    );
}
