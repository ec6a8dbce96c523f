//! The traced expression graphs, evaluated numerically, against the generic
//! solver's `f64` run of the same algorithms, on random robots.

use proptest::prelude::*;
use robodyn_codegen::expr::Input;
use robodyn_codegen::trace::{trace_function, Function};
use robodyn_core::body::build_bodies;
use robodyn_core::body::BodyChain;
use robodyn_core::crba::{self, CrbaWork};
use robodyn_core::dual::Dual;
use robodyn_core::dynamics::friction_torque;
use robodyn_core::forward_dynamics::{self, ForwardWork};
use robodyn_core::kinematics;
use robodyn_core::model::{Convention, Friction, Inertia, Joint, JointType, Link, Motor, Pose};
use robodyn_core::nalgebra::Rotation3;
use robodyn_core::nalgebra::Vector6;
use robodyn_core::rnea::{self, RneaWork, Terms};
use robodyn_core::{BodyModel, Transform};
use robodyn_testkit::{close, principal_moments, rotated_inertia};
use std::f64::consts::{FRAC_PI_2, PI};

fn twist() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), Just(FRAC_PI_2), Just(-FRAC_PI_2), Just(PI), -3.0..3.0f64]
}

fn length() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), -0.6..0.6f64]
}

/// A physically valid inertia (the testkit's rule): principal moments from
/// three non-negative second moments (so the triangle inequalities hold),
/// rotated by a random rotation.
fn inertia() -> impl Strategy<Value = Inertia> {
    (0.0..0.2f64, 0.0..0.2f64, 0.0..0.2f64, -3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64).prop_map(
        |(a, b, c, r, p, y)| {
            rotated_inertia(principal_moments([a, b, c]), &Rotation3::from_euler_angles(r, p, y))
        },
    )
}

fn joint() -> impl Strategy<Value = Joint> {
    (
        prop::bool::weighted(0.2),
        length(),
        twist(),
        length(),
        twist(),
        prop_oneof![Just(0.0), -1.0..1.0f64],
        (0.0..5.0f64, prop::array::uniform3(-0.3..0.3f64), inertia()),
        prop::option::of((0.0..1e-3f64, -100.0..100.0f64)),
        // none, viscous only, Coulomb only, or both
        (prop_oneof![Just(0.0), 0.0..10.0f64], prop_oneof![Just(0.0), 0.0..10.0f64]),
    )
        .prop_map(
            |(
                prismatic,
                a,
                alpha,
                d,
                theta,
                offset,
                (mass, com, inertia),
                motor,
                (viscous, coulomb),
            )| {
                Joint {
                    joint_type: if prismatic { JointType::Prismatic } else { JointType::Revolute },
                    a,
                    alpha,
                    d: if prismatic { 0.0 } else { d },
                    theta: if prismatic { theta } else { 0.0 },
                    offset,
                    motor: motor.map(|(inertia, gear_ratio)| Motor { inertia, gear_ratio }),
                    link: Link { mass, com, inertia },
                    friction: Friction { viscous, coulomb },
                    ..Joint::default()
                }
            },
        )
}

fn robot() -> impl Strategy<Value = (Convention, Vec<Joint>, Vec<[f64; 3]>)> {
    (
        prop::bool::ANY,
        prop::collection::vec(joint(), 1..=8),
        prop::collection::vec(prop::array::uniform3(-2.0..2.0f64), 3),
    )
        .prop_map(|(modified, joints, state)| {
            let convention = if modified { Convention::Modified } else { Convention::Standard };
            (convention, joints, state)
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn traced_graph_equals_numeric_solver((convention, joints, seeds) in robot()) {
        let n = joints.len();
        let payload = Link { mass: 1.5, com: [0.01, 0.02, 0.05], inertia: Inertia { xx: 0.01, yy: 0.01, zz: 0.01, ..Inertia::default() } };
        let mut bodies = vec![BodyModel::EMPTY; n];
        let tool = build_bodies(convention, &joints, &Pose { xyz: [0.0, 0.0, 0.1], rpy: [0.3, 0.0, 0.0] }, &payload, &mut bodies);
        let gravity = [0.3, -1.0, -9.81];
        let base = Transform::from_pose(&Pose { xyz: [0.1, -0.2, 0.3], rpy: [0.2, -0.4, 1.0] });
        let chain = BodyChain { bodies: bodies.clone(), gravity, base, tool };
        // Deterministic state from the three seed vectors.
        let q: Vec<f64> = (0..n).map(|i| seeds[0][i % 3] * (i as f64 + 1.0).sin()).collect();
        let qd: Vec<f64> = (0..n).map(|i| seeds[1][i % 3] + 0.1 * i as f64).collect();
        let qdd: Vec<f64> = (0..n).map(|i| seeds[2][i % 3] - 0.2 * i as f64).collect();
        // The torques of (q, qd, qdd), for the forward dynamics to invert.
        let tau_of_state: Vec<f64> = {
            let mut work = vec![RneaWork::<f64>::new(); n];
            let mut tau = vec![0.0; n];
            rnea::rnea(&bodies, &q, Terms { qd: Some(&qd), qdd: Some(&qdd), gravity: Some(gravity) }, &mut work, &mut tau);
            tau.iter().zip(&bodies).zip(&qd).map(|((t, b), &v)| t + friction_torque(b.viscous, b.coulomb, v)).collect()
        };
        let input = |which: Input, i: usize| match which {
            Input::Position => q[i],
            Input::Velocity => qd[i],
            Input::Acceleration => qdd[i],
            Input::Torque => tau_of_state[i],
        };

        let numeric = |terms: Terms<'_, f64>| {
            let mut work = vec![RneaWork::<f64>::new(); n];
            let mut tau = vec![0.0; n];
            rnea::rnea(&bodies, &q, terms, &mut work, &mut tau);
            tau
        };
        let friction: Vec<f64> =
            bodies.iter().zip(&qd).map(|(b, &qd)| friction_torque(b.viscous, b.coulomb, qd)).collect();
        let rigid = numeric(Terms { qd: Some(&qd), qdd: Some(&qdd), gravity: Some(gravity) });
        // The kinematics the tool functions trace, on f64.
        let mut frames = vec![Transform::identity(); n];
        kinematics::body_frames(&bodies, &base, &q, &mut frames);
        let tool_frame = kinematics::tool_frame(&frames, &base, &tool);
        let pose: Vec<f64> = tool_frame.rotation.transpose().iter().chain(tool_frame.translation.iter()).copied().collect();
        let mut columns = vec![Vector6::zeros(); n];
        kinematics::jacobian(&bodies, &frames, &tool_frame.translation, &mut columns);
        let jacobian: Vec<f64> = (0..6).flat_map(|r| columns.iter().map(move |c| c[r])).collect();
        let bias = kinematics::bias_acceleration(&bodies, &frames, &tool_frame.translation, &qd);
        // M^-1 numerically, and the derivatives by dual numbers on f64.
        let inverse = {
            let mut rnea_work = vec![RneaWork::<f64>::new(); n];
            let mut crba_work = vec![CrbaWork::<f64>::new(); n];
            let (mut mass, mut reciprocals, mut inverse) = (vec![0.0; n * n], vec![0.0; n], vec![0.0; n * n]);
            let mut work = ForwardWork { rnea: &mut rnea_work, crba: &mut crba_work, mass: &mut mass, reciprocals: &mut reciprocals };
            forward_dynamics::mass_matrix_inverse(&bodies, &q, &mut work, &mut inverse);
            inverse
        };
        let mut derivatives = vec![0.0; 2 * n * n];
        for (matrix, by_velocity) in [(0, false), (1, true)] {
            for j in 0..n {
                let lift = |v: &[f64], seeded: bool| -> Vec<Dual<f64, 1>> {
                    v.iter().enumerate().map(|(k, &x)| if seeded && k == j { Dual::variable(x, 0) } else { Dual::constant_value(x) }).collect()
                };
                let (dq, dqd, dqdd) = (lift(&q, !by_velocity), lift(&qd, by_velocity), lift(&qdd, false));
                let mut work = vec![RneaWork::<Dual<f64, 1>>::new(); n];
                let mut tau = vec![Dual::<f64, 1>::constant_value(0.0); n];
                rnea::rnea(&bodies, &dq, Terms { qd: Some(&dqd), qdd: Some(&dqdd), gravity: Some(gravity) }, &mut work, &mut tau);
                for (i, (t, b)) in tau.iter().zip(&bodies).enumerate() {
                    derivatives[matrix * n * n + i * n + j] = (*t + friction_torque(b.viscous, b.coulomb, dqd[i])).tangent[0];
                }
            }
        }
        let cases = [
            (Function::ForwardDynamics, qdd.clone()),
            (Function::ForwardDynamicsByArticulatedBodies, qdd.clone()),
            (Function::MassMatrixInverse, inverse),
            (Function::InverseDynamicsDerivatives, derivatives),
            (Function::InverseDynamics, rigid.iter().zip(&friction).map(|(r, f)| r + f).collect()),
            (Function::Coriolis, numeric(Terms { qd: Some(&qd), qdd: None, gravity: None })),
            (Function::Gravity, numeric(Terms { qd: None, qdd: None, gravity: Some(gravity) })),
            (Function::MassMatrix, {
                let mut work = vec![CrbaWork::<f64>::new(); n];
                let mut m = vec![0.0; n * n];
                crba::mass_matrix(&bodies, &q, &mut work, &mut m);
                m
            }),
            (Function::Friction, friction.clone()),
            (Function::ToolPose, pose),
            (Function::ToolJacobian, jacobian),
            (Function::ToolBiasAcceleration, bias.iter().copied().collect()),
        ];
        for (function, expected) in cases {
            let traced = trace_function(&chain, function);
            let got = traced.graph.evaluate(&traced.outputs, input);
            prop_assert_eq!(got.len(), expected.len());
            for (g, e) in got.iter().zip(&expected) {
                // The forward dynamics and the inverse go through the
                // factorisation of M, whose condition number a random robot
                // with small inertias can make large.
                let tol = match function {
                    Function::ForwardDynamics
                    | Function::ForwardDynamicsByArticulatedBodies
                    | Function::MassMatrixInverse => 1e-7,
                    _ => 1e-10,
                };
                prop_assert!(close(g, e, tol), "{:?}: graph {} vs solver {}", function, g, e);
            }
        }
    }
}
