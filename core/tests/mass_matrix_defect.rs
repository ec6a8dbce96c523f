//! `DynamicNewtonEuler::mass_matrix_defect`: which joint makes `M(q = 0)`
//! singular, and why, checked against `M` itself. A `NoInertia` joint has a
//! zero diagonal entry; a `Redundant` one has a positive diagonal entry and
//! a motion `v` (its own rate 1, the joints before it still, the joints after
//! it what cancels it) with `M v = 0`: kinetic energy zero, nothing moves.

use robodyn_core::{DynamicNewtonEuler, MassMatrixDefect, Robot};

fn robot(yaml: &str) -> Robot {
    Robot::from_yaml_str(yaml, "test.yaml").expect("a valid robot")
}

/// `M(q = 0)`, row-major, and its joint count.
fn mass_matrix(robot: &Robot) -> (Vec<f64>, usize) {
    let solver = DynamicNewtonEuler::new(robot);
    let n = solver.dof();
    (solver.mass_matrix(&vec![0.0; n]).expect("n joints"), n)
}

/// `v` with `v_j = 1`, `v_i = 0` before `j`, and after `j` the solution of
/// `M_{>j,>j} x = -M_{>j,j}` (Gaussian elimination, the block is positive
/// definite when the joints after `j` are sound): `M v` is then zero in the
/// rows after `j`, and in row `j` it is the pivot of joint `j`.
fn cancelling_motion(m: &[f64], n: usize, j: usize) -> Vec<f64> {
    let k = n - j - 1;
    let mut a: Vec<Vec<f64>> = (0..k)
        .map(|r| {
            let mut row: Vec<f64> = (0..k).map(|c| m[(j + 1 + r) * n + j + 1 + c]).collect();
            row.push(-m[(j + 1 + r) * n + j]);
            row
        })
        .collect();
    for p in 0..k {
        let pivot_row = a[p].clone();
        for row in a.iter_mut().skip(p + 1) {
            let f = row[p] / pivot_row[p];
            for (x, y) in row.iter_mut().zip(&pivot_row).skip(p) {
                *x -= f * y;
            }
        }
    }
    let mut x = vec![0.0; k];
    for r in (0..k).rev() {
        let s: f64 = (r + 1..k).map(|c| a[r][c] * x[c]).sum();
        x[r] = (a[r][k] - s) / a[r][r];
    }
    let mut v = vec![0.0; n];
    v[j] = 1.0;
    v[j + 1..].copy_from_slice(&x);
    v
}

fn largest_diagonal(m: &[f64], n: usize) -> f64 {
    (0..n).map(|i| m[i * n + i].abs()).fold(0.0, f64::max)
}

#[test]
fn a_joint_that_moves_no_mass_has_no_inertia() {
    let r = robot(
        "name: t\njoints:\n  - {a: 0.3, link: {mass: 1.0, com: [0.15, 0, 0]}}\n  - {a: 0.2, link: \
         {mass: 0.0}}\n",
    );
    let defect = DynamicNewtonEuler::new(&r).mass_matrix_defect();
    assert_eq!(defect, Some(MassMatrixDefect::NoInertia { joint: 1 }));
    let (m, n) = mass_matrix(&r);
    assert!(m[n + 1].abs() <= 1e-12 * largest_diagonal(&m, n), "{m:?}");
}

#[test]
fn a_joint_whose_motion_a_later_coaxial_joint_cancels_is_redundant() {
    // Joints 1 and 2 turn about the same axis (a = alpha = d = 0 between
    // them) and link 1 has no mass: turning joint 1 one way and joint 2 the
    // other moves nothing, though joint 1 alone moves the whole arm.
    let r = robot(
        "name: t\njoints:\n  - {a: 0, alpha: 0, link: {mass: 0.0}}\n  - {a: 0.3, link: {mass: \
         1.0, com: [0.15, 0, 0]}}\n  - {a: 0.2, link: {mass: 0.5, com: [0.1, 0, 0]}}\n",
    );
    let defect = DynamicNewtonEuler::new(&r).mass_matrix_defect();
    assert_eq!(defect, Some(MassMatrixDefect::Redundant { joint: 0 }));
    let (m, n) = mass_matrix(&r);
    let scale = largest_diagonal(&m, n);
    assert!(m[0] > 0.1 * scale, "joint 1 moves the arm: M_11 = {}", m[0]);
    let v = cancelling_motion(&m, n, 0);
    let energy: f64 = (0..n).map(|i| (0..n).map(|c| v[i] * m[i * n + c] * v[c]).sum::<f64>()).sum();
    assert!(energy.abs() <= 1e-12 * scale, "v = {v:?}, v^T M v = {energy}");
    // The joint after it turns back: v = (1, -1, 0).
    assert!((v[1] + 1.0).abs() < 1e-9 && v[2].abs() < 1e-9, "{v:?}");
    assert!(defect.is_some_and(|d| d.what_the_joint_does().contains("can move back")));
}

#[test]
fn a_prismatic_joint_with_a_parallel_one_after_it_is_redundant() {
    // Two sliders along the same line, nothing between them: sliding the
    // first and the second back moves no mass. The first is to blame.
    let r = robot(
        "name: t\njoints:\n  - {type: prismatic, link: {mass: 0.0}}\n  - {type: prismatic, \
         link: {mass: 2.0}}\n",
    );
    let defect = DynamicNewtonEuler::new(&r).mass_matrix_defect();
    assert_eq!(defect, Some(MassMatrixDefect::Redundant { joint: 0 }));
    let (m, n) = mass_matrix(&r);
    let v = cancelling_motion(&m, n, 0);
    let mv: Vec<f64> = (0..n).map(|i| (0..n).map(|c| m[i * n + c] * v[c]).sum()).collect();
    assert!(mv.iter().all(|x| x.abs() <= 1e-12 * largest_diagonal(&m, n)), "M v = {mv:?}");
}

#[test]
fn a_motor_inertia_on_the_redundant_joint_mends_it() {
    // The remedy the message gives: the rotor turns with joint 1 alone.
    let r = robot(
        "name: t\njoints:\n  - {a: 0, alpha: 0, link: {mass: 0.0}, motor: {gear_ratio: 10, \
         inertia: 1e-4}}\n  - {a: 0.3, link: {mass: 1.0, com: [0.15, 0, 0]}}\n",
    );
    assert_eq!(DynamicNewtonEuler::new(&r).mass_matrix_defect(), None);
}

#[test]
fn a_sound_arm_has_no_defect() {
    let r = robot(
        "name: t\njoints:\n  - {a: 0.3, link: {mass: 1.0, com: [0.15, 0, 0]}}\n  - {a: 0.2, link: \
         {mass: 0.5, com: [0.1, 0, 0]}}\n",
    );
    assert_eq!(DynamicNewtonEuler::new(&r).mass_matrix_defect(), None);
}

#[test]
fn a_joint_with_too_little_inertia_beside_the_others_is_negligible_not_massless() {
    // Joint 2 moves 1 g, 5 cm out; joint 1 moves 1e9 kg, 5e8 m out (a wrong
    // unit, as often as not): its pivot is lost to rounding beside joint 1's.
    let arm = |first_mass: &str, reach: &str| {
        robot(&format!(
            "name: t\njoints:\n  - {{a: {reach}, link: {{mass: {first_mass}, com: [-0.5, 0, 0]}}}}\n  \
             - {{a: 0.1, link: {{mass: 0.001, com: [-0.05, 0, 0]}}}}\n"
        ))
    };
    let r = arm("1e9", "1e9");
    let defect = DynamicNewtonEuler::new(&r).mass_matrix_defect();
    assert_eq!(defect, Some(MassMatrixDefect::Negligible { joint: 1 }));
    let (m, n) = mass_matrix(&r);
    let diagonal = m[n + 1];
    assert!(diagonal > 0.0 && diagonal <= 1e-12 * largest_diagonal(&m, n), "{m:?}");
    assert!(defect.is_some_and(|d| d.what_the_joint_does().contains("less than 1e-12")));
    // The same arm at sizes f64 keeps side by side: sound.
    assert_eq!(DynamicNewtonEuler::new(&arm("1", "1")).mass_matrix_defect(), None);
}
