//! Inverse-kinematics helpers for the path tests and the analysis benchmark.

use robodyn::kinematics::SphericalWristIk;
use robodyn::nalgebra::{Isometry3, SVector};

/// Of the inverse-kinematics solutions of `pose`, the one with the shoulder
/// and the wrist not flipped and the elbow below the line from the shoulder
/// (axis 2) to the wrist centre. Panics when there is none.
pub fn elbow_down_start(ik: &SphericalWristIk, pose: &Isometry3<f64>) -> SVector<f64, 6> {
    let solutions = ik.solve_all(pose).expect("the first pose is reachable");
    let kin = ik.kinematics();
    for (branch, q) in solutions.iter() {
        if branch.shoulder_flipped || branch.wrist_flipped {
            continue;
        }
        let frames = kin.frames(q);
        let shoulder = frames[1].translation.vector;
        let elbow = frames[2].translation.vector;
        // Body frame 5 sits on the wrist centre, where axes 4, 5, 6 meet.
        let wrist = frames[4].translation.vector;
        let d = wrist - shoulder;
        let on_line = shoulder + d * ((elbow - shoulder).dot(&d) / d.norm_squared());
        if elbow.z < on_line.z {
            return *q;
        }
    }
    panic!("no elbow-down solution among {solutions:?}");
}
