//! The other half of the dynamics, generated and generic: forward dynamics,
//! the inverse mass matrix and the inverse-dynamics derivatives.
//!
//! - `forward_dynamics(q, qd, inverse_dynamics(q, qd, qdd)) == qdd` and
//!   `mass_matrix_inverse(q) M(q) == I` on every robot of `robots/` and on
//!   random robots (1e-9 relative);
//! - against Pinocchio 4.1 (`tests/data/reference/ROBOT.forward_and_derivatives.json`:
//!   `aba`, `computeMinverse`, `computeRNEADerivatives`) within 1e-9 of the
//!   largest magnitude of each quantity;
//! - the derivatives against central differences of `inverse_dynamics`;
//! - the articulated-body algorithm (the O(n) alternative, not emitted)
//!   against the mass-matrix solve on every robot and random robots, and
//!   against Pinocchio's `aba`;
//! - a free fall (friction off) through the generated forward dynamics keeps
//!   kinetic plus potential energy within 1e-6 relative over 1 s at 1e-4 s.

use robodyn::nalgebra::{SMatrix, SVector};
use robodyn::{Dynamics, NewtonEuler};
use robodyn_testkit::{assert_close, robot, with_bundled_robots, Rng};
use serde_json::Value;

/// The round trips and the derivatives against differences, on `states`
/// random states.
fn check_robot<const N: usize, R: Dynamics<N>>(robot: &R, what: &str, seed: u64, states: usize) {
    let mut rng = Rng::new(seed);
    let identity = SMatrix::<f64, N, N>::identity();
    let h = 1e-6;
    for _ in 0..states {
        let q = rng.vector::<N>(std::f64::consts::PI);
        let qd = rng.vector::<N>(2.0);
        let qdd = rng.vector::<N>(5.0);
        let tau = robot.inverse_dynamics(&q, &qd, &qdd);
        assert_close(&robot.forward_dynamics(&q, &qd, &tau), &qdd, 1e-9, &format!("{what}: FD∘ID"));
        let m = robot.mass_matrix(&q);
        let inverse = robot.mass_matrix_inverse(&q);
        assert_close(&(inverse * m), &identity, 1e-9, &format!("{what}: M^-1 M"));
        assert_close(&inverse, &inverse.transpose(), 0.0, &format!("{what}: M^-1 symmetric"));

        // Central differences along each q_j and qd_j; the Coulomb term's
        // sign does not change over a step of 1e-6 unless qd is within it
        // of zero, which random states are not.
        let (by_q, by_qd) = robot.inverse_dynamics_derivatives(&q, &qd, &qdd);
        let mut numeric_q = SMatrix::<f64, N, N>::zeros();
        let mut numeric_qd = SMatrix::<f64, N, N>::zeros();
        for j in 0..N {
            let step = SVector::<f64, N>::from_fn(|i, _| if i == j { h } else { 0.0 });
            let dq = (robot.inverse_dynamics(&(q + step), &qd, &qdd)
                - robot.inverse_dynamics(&(q - step), &qd, &qdd))
                / (2.0 * h);
            let dqd = (robot.inverse_dynamics(&q, &(qd + step), &qdd)
                - robot.inverse_dynamics(&q, &(qd - step), &qdd))
                / (2.0 * h);
            numeric_q.set_column(j, &dq);
            numeric_qd.set_column(j, &dqd);
        }
        assert_close(&by_q, &numeric_q, 1e-6, &format!("{what}: d tau / d q"));
        assert_close(&by_qd, &numeric_qd, 1e-6, &format!("{what}: d tau / d qd"));
    }
}

macro_rules! every_robot {
    ($($name:ident => $type:ident, $n:literal, $file:literal;)*) => {$(
        mod $name {
            use super::*;

            #[robodyn::robot_dynamics($file)]
            pub struct $type;

            #[test]
            fn generated_forward_dynamics_inverse_and_derivatives() {
                check_robot::<$n, _>(&$type, concat!(stringify!($name), " generated"), 11, 100);
            }

            #[test]
            fn generic_forward_dynamics_inverse_and_derivatives() {
                let generic = NewtonEuler::<$n>::new(&robot(stringify!($name))).expect("joints");
                check_robot::<$n, _>(&generic, concat!(stringify!($name), " generic"), 12, 100);
            }

            #[test]
            fn generated_equals_generic() {
                let generic = NewtonEuler::<$n>::new(&robot(stringify!($name))).expect("joints");
                let mut rng = Rng::new(13);
                for _ in 0..200 {
                    let q = rng.vector::<$n>(std::f64::consts::PI);
                    let qd = rng.vector::<$n>(2.0);
                    let tau = rng.vector::<$n>(20.0);
                    let qdd = rng.vector::<$n>(5.0);
                    assert_close(
                        &$type.forward_dynamics(&q, &qd, &tau),
                        &generic.forward_dynamics(&q, &qd, &tau),
                        1e-9,
                        "forward_dynamics",
                    );
                    assert_close(&$type.mass_matrix_inverse(&q), &generic.mass_matrix_inverse(&q), 1e-9, "M^-1");
                    let (a, b) = $type.inverse_dynamics_derivatives(&q, &qd, &qdd);
                    let (c, d) = generic.inverse_dynamics_derivatives(&q, &qd, &qdd);
                    assert_close(&a, &c, 1e-12, "d tau / d q");
                    assert_close(&b, &d, 1e-12, "d tau / d qd");
                }
            }
        }
    )*};
}

with_bundled_robots!(every_robot);

#[test]
fn random_robots_round_trip() {
    let mut rng = Rng::new(0xfd);
    for index in 0..12 {
        let convention = if index % 2 == 0 {
            robodyn::Convention::Standard
        } else {
            robodyn::Convention::Modified
        };
        let yaml = rng.robot_yaml(&format!("random{index}"), convention, 6);
        let robot = robodyn::Robot::from_yaml_str(&yaml, "random.yaml").expect("random robot");
        let generic = NewtonEuler::<6>::new(&robot).expect("six joints");
        check_robot::<6, _>(&generic, &format!("random{index}"), index, 20);
    }
}

/// `qdd` by [`robodyn::articulated_body`] on the generic solver's bodies.
fn articulated<const N: usize>(
    generic: &NewtonEuler<N>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    tau: &SVector<f64, N>,
) -> SVector<f64, N> {
    let mut work = [robodyn::articulated_body::ArticulatedWork::new(); N];
    let mut qdd = SVector::<f64, N>::zeros();
    let bodies = generic.bodies();
    let gravity = generic.gravity_in_base();
    let (q, qd, tau) = (q.as_slice(), qd.as_slice(), tau.as_slice());
    robodyn::articulated_body::forward_dynamics(
        bodies,
        gravity,
        q,
        qd,
        tau,
        &mut work,
        qdd.as_mut_slice(),
    );
    qdd
}

/// The articulated-body algorithm against the mass-matrix solve and the
/// inverse dynamics it must undo.
fn check_articulated<const N: usize>(generic: &NewtonEuler<N>, what: &str, seed: u64) {
    let mut rng = Rng::new(seed);
    for _ in 0..100 {
        let q = rng.vector::<N>(std::f64::consts::PI);
        let qd = rng.vector::<N>(2.0);
        let qdd = rng.vector::<N>(5.0);
        let tau = generic.inverse_dynamics(&q, &qd, &qdd);
        let by_aba = articulated(generic, &q, &qd, &tau);
        assert_close(&by_aba, &qdd, 1e-9, &format!("{what}: ABA∘ID"));
        let by_ldlt = generic.forward_dynamics(&q, &qd, &tau);
        assert_close(&by_aba, &by_ldlt, 1e-9, &format!("{what}: ABA against M^-1 (tau - b)"));
    }
}

#[test]
fn the_articulated_body_algorithm_agrees_with_the_mass_matrix_solve() {
    macro_rules! each {
        ($($name:ident => $type:ident, $n:literal, $file:literal;)*) => {$(
            let generic = NewtonEuler::<$n>::new(&robot(stringify!($name))).expect("joints");
            check_articulated(&generic, stringify!($name), 21);
        )*};
    }
    with_bundled_robots!(each);
    let mut rng = Rng::new(0xaba);
    for index in 0..12 {
        let convention = if index % 2 == 0 {
            robodyn::Convention::Standard
        } else {
            robodyn::Convention::Modified
        };
        let yaml = rng.robot_yaml(&format!("random{index}"), convention, 6);
        let robot = robodyn::Robot::from_yaml_str(&yaml, "random.yaml").expect("random robot");
        check_articulated(&NewtonEuler::<6>::new(&robot).expect("six joints"), "random", index);
    }
    // And Pinocchio's own `aba` on the reference states.
    for (name, generic) in [("puma560", NewtonEuler::<6>::new(&robot("puma560")).expect("6"))] {
        let data = reference(name);
        let mut batch = Batch::<6, 1>::new();
        for state in data["states"].as_array().expect("states") {
            let v = |key: &str| {
                SVector::<f64, 6>::from_fn(|i, _| state[key][i].as_f64().expect("number"))
            };
            batch.ours.push(articulated(&generic, &v("q"), &v("qd"), &v("tau")));
            batch.theirs.push(v("qdd_fd"));
        }
        batch.check(1e-9, &format!("{name}: ABA against Pinocchio's aba"));
    }
}

fn reference(name: &str) -> Value {
    let path = format!(
        "{}/tests/data/reference/{name}.forward_and_derivatives.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// `|a - b|` over the batch within `tol` of the largest `|b|` of the batch.
struct Batch<const R: usize, const C: usize> {
    ours: Vec<SMatrix<f64, R, C>>,
    theirs: Vec<SMatrix<f64, R, C>>,
}

impl<const R: usize, const C: usize> Batch<R, C> {
    fn new() -> Self {
        Batch { ours: Vec::new(), theirs: Vec::new() }
    }

    fn check(&self, tol: f64, what: &str) {
        let scale = self.theirs.iter().fold(0.0f64, |m, t| m.max(t.amax()));
        let error =
            self.ours.iter().zip(&self.theirs).fold(0.0f64, |m, (o, t)| m.max((o - t).amax()));
        assert!(error <= tol * scale, "{what}: error {error:e}, largest {scale:e}");
    }
}

/// Pinocchio's `aba`, `computeMinverse` and `computeRNEADerivatives` on the
/// reference states.
fn against_pinocchio<const N: usize, R: Dynamics<N>>(name: &str, robot: &R, what: &str) {
    let data = reference(name);
    let states = data["states"].as_array().expect("states");
    assert_eq!(states.len(), 20, "{name}: 20 reference states");
    let vector = |v: &Value| SVector::<f64, N>::from_fn(|i, _| v[i].as_f64().expect("number"));
    let matrix =
        |v: &Value| SMatrix::<f64, N, N>::from_fn(|i, j| v[i][j].as_f64().expect("number"));
    let (mut qdd, mut minv, mut by_q, mut by_qd) =
        (Batch::new(), Batch::new(), Batch::new(), Batch::new());
    for state in states {
        let (q, qd, qdd_state, tau) = (
            vector(&state["q"]),
            vector(&state["qd"]),
            vector(&state["qdd"]),
            vector(&state["tau"]),
        );
        qdd.ours.push(robot.forward_dynamics(&q, &qd, &tau));
        qdd.theirs.push(vector(&state["qdd_fd"]));
        minv.ours.push(robot.mass_matrix_inverse(&q));
        minv.theirs.push(matrix(&state["Minv"]));
        let (dq, dqd) = robot.inverse_dynamics_derivatives(&q, &qd, &qdd_state);
        by_q.ours.push(dq);
        by_q.theirs.push(matrix(&state["dtau_dq"]));
        by_qd.ours.push(dqd);
        by_qd.theirs.push(matrix(&state["dtau_dqd"]));
    }
    qdd.check(1e-9, &format!("{name} {what}: forward dynamics against aba"));
    minv.check(1e-9, &format!("{name} {what}: M^-1 against computeMinverse"));
    by_q.check(1e-9, &format!("{name} {what}: d tau / d q against computeRNEADerivatives"));
    by_qd.check(1e-9, &format!("{name} {what}: d tau / d qd against computeRNEADerivatives"));
}

#[test]
fn pinocchio_reference_generated_and_generic() {
    against_pinocchio::<6, _>("puma560", &puma560::Puma560, "generated");
    against_pinocchio::<6, _>(
        "puma560",
        &NewtonEuler::<6>::new(&robot("puma560")).expect("6 joints"),
        "generic",
    );
    against_pinocchio::<7, _>("panda_mdh", &panda_mdh::PandaMdh, "generated");
    against_pinocchio::<7, _>(
        "panda_mdh",
        &NewtonEuler::<7>::new(&robot("panda_mdh")).expect("7 joints"),
        "generic",
    );
}

/// Potential energy `-sum g . (R_i h_i + m_i p_i)` from the body frames in
/// the world (the generic kinematics), independent of the dynamics.
fn potential_energy<const N: usize>(
    bodies: &[robodyn::BodyModel; N],
    gravity_world: &SVector<f64, 3>,
    kinematics: &robodyn::kinematics::Kinematics<N>,
    q: &SVector<f64, N>,
) -> f64 {
    let frames = kinematics.frames(q);
    frames
        .iter()
        .zip(bodies)
        .map(|(frame, body)| {
            let h = frame.rotation * SVector::<f64, 3>::from(body.first_moment);
            -gravity_world.dot(&(h + frame.translation.vector * body.mass))
        })
        .sum()
}

#[test]
fn a_free_fall_keeps_its_energy_through_the_generated_forward_dynamics() {
    // The seed arm has no friction: with zero torque, kinetic plus potential
    // energy (reflected motor inertia included) is constant.
    let file = robot("seed_arm");
    assert!(file.joints.iter().all(|j| j.friction.viscous == 0.0 && j.friction.coulomb == 0.0));
    let generated = seed_arm::SeedArm;
    let kinematics = robodyn::kinematics::Kinematics::<6>::from_robot(&file).expect("6 joints");
    let bodies = *NewtonEuler::<6>::new(&file).expect("6 joints").bodies();
    let gravity = SVector::<f64, 3>::from(file.gravity);
    let energy = |q: &SVector<f64, 6>, qd: &SVector<f64, 6>| {
        0.5 * qd.dot(&(generated.mass_matrix(q) * qd))
            + potential_energy(&bodies, &gravity, &kinematics, q)
    };
    let zero = SVector::<f64, 6>::zeros();
    let accel =
        |q: &SVector<f64, 6>, qd: &SVector<f64, 6>| generated.forward_dynamics(q, qd, &zero);
    let (mut q, mut qd) = (SVector::<f64, 6>::new(0.3, -0.8, 0.6, 0.2, 0.9, -0.4), zero);
    let start = energy(&q, &qd);
    let scale = start.abs().max(1.0);
    let dt = 1e-4;
    let mut worst = 0.0f64;
    for _ in 0..10_000 {
        // RK4 on (q, qd).
        let k1 = (qd, accel(&q, &qd));
        let k2 =
            (qd + k1.1 * (dt / 2.0), accel(&(q + k1.0 * (dt / 2.0)), &(qd + k1.1 * (dt / 2.0))));
        let k3 =
            (qd + k2.1 * (dt / 2.0), accel(&(q + k2.0 * (dt / 2.0)), &(qd + k2.1 * (dt / 2.0))));
        let k4 = (qd + k3.1 * dt, accel(&(q + k3.0 * dt), &(qd + k3.1 * dt)));
        q += (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (dt / 6.0);
        qd += (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (dt / 6.0);
        worst = worst.max((energy(&q, &qd) - start).abs() / scale);
    }
    assert!(qd.amax() > 1.0, "the arm fell: |qd| = {}", qd.amax());
    assert!(worst < 1e-6, "energy drift {worst:e} relative");
}
