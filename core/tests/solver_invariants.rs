//! Physical invariants of the generic solver on random robots: CRBA against
//! Newton–Euler columns, `M` symmetric positive definite, `tau = M qdd + V +
//! G + friction`, standard and modified D-H agreeing, and energy balance of a
//! free motion.

use robodyn_core::body::build_bodies;
use robodyn_core::model::{Convention, Friction, Inertia, Joint, JointType, Link, Pose};
use robodyn_core::nalgebra::{SMatrix, SVector};
use robodyn_core::{BodyModel, Dynamics, JointMotion, NewtonEuler};
use robodyn_testkit::{assert_close, Rng};

fn solver<const N: usize>(
    convention: Convention,
    joints: &[Joint; N],
    gravity: [f64; 3],
) -> NewtonEuler<N> {
    let mut bodies = [BodyModel::EMPTY; N];
    let payload = Link {
        mass: 0.7,
        com: [0.0, 0.01, 0.03],
        inertia: Inertia { xx: 1e-3, yy: 1e-3, zz: 1e-3, ..Inertia::default() },
    };
    build_bodies(
        convention,
        joints,
        &Pose { xyz: [0.0, 0.0, 0.08], rpy: [0.0; 3] },
        &payload,
        &mut bodies,
    );
    NewtonEuler::from_bodies(bodies, gravity)
}

#[test]
fn crba_equals_newton_euler_columns_and_is_spd() {
    let mut rng = Rng::new(0x9e37_79b9_7f4a_7c15);
    for case in 0..50 {
        let joints = rng.joints::<7>(case % 2 == 0);
        let convention = if case % 3 == 0 { Convention::Modified } else { Convention::Standard };
        let ne = solver(convention, &joints, [0.0, 0.0, -9.81]);
        let q = rng.vector::<7>(3.0);
        let m = ne.mass_matrix(&q);
        // Column j of M is the Newton–Euler torque of a unit qdd_j at rest,
        // without gravity: tau(q, 0, e_j) - G(q) - friction(0).
        let zero = SVector::<f64, 7>::zeros();
        let g = ne.gravity(&q);
        for j in 0..7 {
            let column = ne.inverse_dynamics(&q, &zero, &SVector::<f64, 7>::ith(j, 1.0)) - g;
            assert_close(&m.column(j).into_owned(), &column, 1e-12, "M column");
        }
        assert_close(&m, &m.transpose(), 0.0, "M symmetric");
        assert!(m.cholesky().is_some(), "M not positive definite: {m}");
    }
}

#[test]
fn inverse_dynamics_is_mass_coriolis_gravity_friction() {
    let mut rng = Rng::new(12345);
    for case in 0..100 {
        let joints = rng.joints::<6>(case % 4 == 0);
        let ne = solver(Convention::Standard, &joints, [0.5, -0.2, -9.81]);
        let (q, qd, qdd) = (rng.vector::<6>(3.0), rng.vector::<6>(2.0), rng.vector::<6>(5.0));
        let tau = ne.inverse_dynamics(&q, &qd, &qdd);
        let sum =
            ne.mass_matrix(&q) * qdd + ne.coriolis(&q, &qd) + ne.gravity(&q) + ne.friction(&qd);
        assert_close(&tau, &sum, 1e-12, "tau = M qdd + V + G + F");
    }
}

#[test]
fn friction_sign_of_zero_is_zero() {
    let mut rng = Rng::new(7);
    let joints = rng.joints::<3>(false);
    let ne = solver(Convention::Standard, &joints, [0.0; 3]);
    let f = ne.friction(&SVector::<f64, 3>::new(0.0, 2.0, -1.0));
    let expected = |i: usize, qd: f64| {
        joints[i].friction.viscous * qd + joints[i].friction.coulomb * qd.signum()
    };
    assert_eq!(f[0], 0.0);
    assert!((f[1] - expected(1, 2.0)).abs() < 1e-15);
    assert!((f[2] - expected(2, -1.0)).abs() < 1e-15);
}

/// The same physical arm written in standard and in modified D-H: modified
/// `(alpha_i, a_i)` are standard `(alpha_{i-1}, a_{i-1})`, the last standard
/// `(a, alpha)` moves into the tool, and each link's inertial data is moved
/// from the standard link frame (far end) to the modified one (near end).
#[test]
fn standard_and_modified_conventions_agree() {
    let mut rng = Rng::new(99);
    for _ in 0..30 {
        let standard = rng.joints::<6>(true);
        let mut modified = standard;
        for i in 0..6 {
            let (alpha, a) =
                if i == 0 { (0.0, 0.0) } else { (standard[i - 1].alpha, standard[i - 1].a) };
            modified[i].alpha = alpha;
            modified[i].a = a;
            // Standard link frame i = modified frame i * Tx(a_i) Rx(alpha_i).
            let (s, c) = standard[i].alpha.sin_cos();
            let rot = [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]];
            let com = standard[i].link.com;
            let moved: [f64; 3] = core::array::from_fn(|r| {
                standard[i].a * f64::from(u8::from(r == 0))
                    + (0..3).map(|k| rot[r][k] * com[k]).sum::<f64>()
            });
            let im = standard[i].link.inertia.matrix();
            let e = |r: usize, col: usize| -> f64 {
                (0..3)
                    .flat_map(|k| (0..3).map(move |l| (k, l)))
                    .map(|(k, l)| rot[r][k] * im[(k, l)] * rot[col][l])
                    .sum()
            };
            modified[i].link.com = moved;
            modified[i].link.inertia = Inertia {
                xx: e(0, 0),
                yy: e(1, 1),
                zz: e(2, 2),
                xy: e(0, 1),
                xz: e(0, 2),
                yz: e(1, 2),
            };
        }
        let gravity = [0.1, 0.2, -9.81];
        let a = solver(Convention::Standard, &standard, gravity);
        // The tool (and payload) of the standard arm sits after Tx(a_6) Rx(alpha_6).
        let mut bodies = [BodyModel::EMPTY; 6];
        let last = standard[5];
        let tool = Pose { xyz: [last.a, 0.0, 0.0], rpy: [last.alpha, 0.0, 0.0] };
        let payload_pose_in_tool = [0.0, 0.0, 0.08];
        // Standard tool = Tx Rx * Tz(0.08); express as one pose: translate (a,0,0) + Rx(alpha) (0,0,0.08).
        let (s, c) = last.alpha.sin_cos();
        let tool = Pose {
            xyz: [tool.xyz[0], -s * payload_pose_in_tool[2], c * payload_pose_in_tool[2]],
            rpy: tool.rpy,
        };
        let payload = Link {
            mass: 0.7,
            com: [0.0, 0.01, 0.03],
            inertia: Inertia { xx: 1e-3, yy: 1e-3, zz: 1e-3, ..Inertia::default() },
        };
        build_bodies(Convention::Modified, &modified, &tool, &payload, &mut bodies);
        let b = NewtonEuler::from_bodies(bodies, gravity);
        let (q, qd, qdd) = (rng.vector::<6>(3.0), rng.vector::<6>(2.0), rng.vector::<6>(5.0));
        assert_close(
            &a.inverse_dynamics(&q, &qd, &qdd),
            &b.inverse_dynamics(&q, &qd, &qdd),
            1e-12,
            "tau",
        );
        assert_close(&a.mass_matrix(&q), &b.mass_matrix(&q), 1e-12, "M");
        assert_close(&a.gravity(&q), &b.gravity(&q), 1e-12, "G");
    }
}

/// Potential energy `-sum m_i g . c_i`, from forward kinematics of the body
/// chain (independent of the Newton–Euler recursion).
fn potential_energy<const N: usize>(ne: &NewtonEuler<N>, q: &SVector<f64, N>) -> f64 {
    let g = ne.gravity_in_base();
    let mut rotation = SMatrix::<f64, 3, 3>::identity();
    let mut origin = SVector::<f64, 3>::zeros();
    let mut energy = 0.0;
    for (body, &qi) in ne.bodies().iter().zip(q.iter()) {
        // The placement's rotation and origin, then the joint's motion.
        let fixed = body.placement.rotation();
        let placed = SVector::<f64, 3>::from(body.placement.origin);
        let (step, step_origin) = match body.motion {
            JointMotion::Revolute { offset } => {
                let theta = qi + offset;
                let (s, c) = (theta.sin(), theta.cos());
                let rz = SMatrix::<f64, 3, 3>::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
                (fixed * rz, placed)
            }
            JointMotion::Prismatic { offset } => {
                (fixed, placed + fixed * SVector::<f64, 3>::new(0.0, 0.0, qi + offset))
            }
        };
        origin += rotation * step_origin;
        rotation *= step;
        let h = SVector::<f64, 3>::from(body.first_moment);
        let com_moment = rotation * h + origin * body.mass;
        energy -= SVector::<f64, 3>::from(g).dot(&com_moment);
    }
    energy
}

#[test]
fn free_motion_conserves_energy() {
    let mut rng = Rng::new(2024);
    let mut joints = rng.joints::<6>(true);
    for j in &mut joints {
        j.friction = Friction::default();
    }
    let ne = solver(Convention::Standard, &joints, [0.0, 0.0, -9.81]);
    let accel = |q: &SVector<f64, 6>, qd: &SVector<f64, 6>| {
        let rhs = -(ne.coriolis(q, qd) + ne.gravity(q));
        ne.mass_matrix(q).cholesky().expect("M positive definite").solve(&rhs)
    };
    let energy = |q: &SVector<f64, 6>, qd: &SVector<f64, 6>| {
        0.5 * qd.dot(&(ne.mass_matrix(q) * qd)) + potential_energy(&ne, q)
    };
    let mut q = rng.vector::<6>(1.0);
    let mut qd = rng.vector::<6>(1.0);
    let e0 = energy(&q, &qd);
    let h = 1e-4;
    let mut worst: f64 = 0.0;
    for _ in 0..10_000 {
        // Classical RK4 on (q, qd).
        let k1q = qd;
        let k1v = accel(&q, &qd);
        let k2q = qd + k1v * (h / 2.0);
        let k2v = accel(&(q + k1q * (h / 2.0)), &k2q);
        let k3q = qd + k2v * (h / 2.0);
        let k3v = accel(&(q + k2q * (h / 2.0)), &k3q);
        let k4q = qd + k3v * h;
        let k4v = accel(&(q + k3q * h), &k4q);
        q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0);
        qd += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
        worst = worst.max((energy(&q, &qd) - e0).abs());
    }
    let scale = e0.abs().max(0.5 * qd.dot(&(ne.mass_matrix(&q) * qd)));
    assert!(worst <= 1e-6 * scale, "energy drift {worst} J of {e0} J");
    // And the test can tell: without the Coriolis terms energy is not conserved.
    assert!(ne.coriolis(&q, &qd).amax() > 1e-3);
}

/// The composite-first-moment gravity of `NewtonEuler::gravity` against the
/// Newton–Euler recursion at rest (`tau(q, 0, 0) - friction(0)`).
#[test]
fn gravity_equals_newton_euler_at_rest() {
    let mut rng = Rng::new(31337);
    for case in 0..100 {
        let joints = rng.joints::<7>(case % 2 == 1);
        let convention = if case % 3 == 0 { Convention::Modified } else { Convention::Standard };
        let ne = solver(convention, &joints, [1.0, -2.0, -9.81]);
        let q = rng.vector::<7>(3.0);
        let zero = SVector::<f64, 7>::zeros();
        assert_close(&ne.gravity(&q), &ne.inverse_dynamics(&q, &zero, &zero), 1e-12, "G");
    }
}

/// Base-parameter regrouping (`robodyn_core::base_parameters`) must leave
/// every joint torque unchanged: the regrouped bodies, run through the same
/// solver, give the same `tau`, `M`, `V` and `G` as the originals, for
/// revolute and prismatic joints anywhere in the chain (the first one
/// included) and gravity in any direction. And it must actually regroup:
/// every revolute body gives up its mass.
#[test]
fn base_parameters_keep_every_torque() {
    let mut rng = Rng::new(0x5eed_ba5e);
    for case in 0..60 {
        let mut joints = rng.joints::<6>(case % 2 == 0);
        if case % 3 == 0 {
            // A prismatic first joint, and a prismatic joint with a revolute child.
            for i in [0, 4] {
                joints[i].joint_type = JointType::Prismatic;
                joints[i].d = 0.0;
                joints[i].theta = rng.uniform(-1.0, 1.0);
            }
        }
        let convention = if case % 4 < 2 { Convention::Modified } else { Convention::Standard };
        let gravity = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), -9.81];
        let original = solver(convention, &joints, gravity);
        let mut bodies = *original.bodies();
        robodyn_core::base_parameters::regroup(&mut bodies);
        for (body, before) in bodies.iter().zip(original.bodies()) {
            if !body.is_prismatic() {
                assert_eq!(body.mass, 0.0);
                assert_eq!(body.inertia[1], 0.0, "I_yy of a revolute body is regrouped");
            }
            assert_eq!(body.motor_inertia, before.motor_inertia);
        }
        let regrouped = NewtonEuler::from_bodies(bodies, gravity);
        for _ in 0..5 {
            let (q, qd, qdd) = (rng.vector::<6>(3.0), rng.vector::<6>(2.0), rng.vector::<6>(5.0));
            let what = |f: &str| format!("case {case}: {f} after regrouping");
            assert_close(
                &regrouped.inverse_dynamics(&q, &qd, &qdd),
                &original.inverse_dynamics(&q, &qd, &qdd),
                1e-12,
                &what("tau"),
            );
            assert_close(&regrouped.mass_matrix(&q), &original.mass_matrix(&q), 1e-12, &what("M"));
            assert_close(
                &regrouped.coriolis(&q, &qd),
                &original.coriolis(&q, &qd),
                1e-12,
                &what("V"),
            );
            assert_close(&regrouped.gravity(&q), &original.gravity(&q), 1e-12, &what("G"));
        }
    }
}
