//! The test robots of `support` are the ones the other tests mean.

mod support;

use robodyn::model::Joint;
use support::{analysis, kinematics};

#[test]
fn robots_build_with_the_expected_joint_count() {
    use kinematics::*;
    assert_eq!(standard(&seed_joints()).bodies().len(), 6);
    assert_eq!(standard(&puma_joints()).bodies().len(), 6);
    let (joints, _) = to_modified(&seed_joints(), [0.0; 3], 0.0);
    assert_eq!(joints[1].a, 0.130);
    assert_eq!(joints[0].a, 0.0);
}

#[test]
fn the_test_robots_have_their_masses() {
    use analysis::*;
    let total = |joints: &[Joint; 6]| joints.iter().map(|j| j.link.mass).sum::<f64>();
    assert!((total(&seed_joints()) - 15.6).abs() < 1e-3, "the paper's 15.6 kg");
    assert!((total(&puma_joints()) - 23.45).abs() < 1e-9);
    let arm = seed_scenario_arm();
    assert!((arm.kinematics.base().translation.vector.z - 0.532).abs() < 1e-15);
}
