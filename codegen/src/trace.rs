//! Symbolic traces of the generic algorithms.
//!
//! Nothing here re-implements dynamics: each function runs the very
//! [`robodyn_core::rnea::rnea`] or [`robodyn_core::crba::mass_matrix`] that the
//! run-time solver runs, on [`Sym`] instead of `f64`, with the robot's numbers
//! as constants. The terms that must vanish are left out of the trace rather
//! than subtracted afterwards (a graph would keep both and cancel nothing):
//! `V` traces `qdd = 0` without gravity. `G` uses the composite-first-moment
//! regrouping of [`robodyn_core::gravity`] (exact, and far cheaper than
//! tracing Newton–Euler with `qd = qdd = 0`).
//!
//! Every rigid-body function is traced on the robot's base parameters
//! ([`robodyn_core::base_parameters`]) and its finished graph goes through
//! [`crate::linear`]. Friction is [`robodyn_core::dynamics::friction_torque`]
//! traced like the rest (its sign a [`crate::expr::Node::Sign`]).

use crate::expr::{trace, trace_onto, Graph, Input, NodeId, Sym};
use robodyn_core::articulated_body::{self, ArticulatedWork};
use robodyn_core::base_parameters;
use robodyn_core::body::{BodyChain, BodyModel};
use robodyn_core::crba::{self, CrbaWork};
use robodyn_core::dual::Dual;
use robodyn_core::dynamics::friction_torque;
use robodyn_core::forward_dynamics::{self, ForwardWork};
use robodyn_core::gravity::{self, GravityWork};
use robodyn_core::kinematics;
use robodyn_core::nalgebra::Vector6;
use robodyn_core::num_traits::Zero;
use robodyn_core::rnea::{self, RneaWork, Terms};
use robodyn_core::Transform;

/// One traced function: its graph and the node of each output entry.
#[derive(Clone, Debug)]
pub struct Traced {
    /// the expression graph
    pub graph: Graph,
    /// `tau[i]`, or `M[i][j]` at `i * n + j`
    pub outputs: Vec<NodeId>,
}

/// Which of the dynamics functions to trace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    /// `M qdd + V + G + friction` (reflected motor inertia included)
    InverseDynamics,
    /// `M(q)`, row-major
    MassMatrix,
    /// `V(q, qd)`
    Coriolis,
    /// `G(q)`
    Gravity,
    /// `viscous * qd + coulomb * sign(qd)`
    Friction,
    /// `qdd = M^-1 (tau - V - G - friction)`
    ForwardDynamics,
    /// the same by the articulated-body algorithm
    /// ([`robodyn_core::articulated_body`]): traced for comparison, not
    /// emitted ([`crate::alternatives`])
    ForwardDynamicsByArticulatedBodies,
    /// `M(q)^-1`, row-major
    MassMatrixInverse,
    /// `d tau / d q` then `d tau / d qd`, each row-major
    InverseDynamicsDerivatives,
    /// the tool frame in the world: its rotation row-major, then its translation
    ToolPose,
    /// the tool Jacobian, `6 x N` row-major
    ToolJacobian,
    /// `Jd(q, qd) qd`, 6 entries
    ToolBiasAcceleration,
}

fn variables(input: Input, n: usize) -> Vec<Sym> {
    (0..n).map(|i| Sym::variable(input, i)).collect()
}

/// Traces one function of a body chain (with its base-frame gravity, its
/// base and its tool).
///
/// The rigid-body terms are traced on the robot's base parameters
/// ([`robodyn_core::base_parameters`]): the same torques, fewer nonzero
/// constants, so fewer operations survive constant folding. Friction is
/// per joint, traced as [`robodyn_core::dynamics::friction_torque`]
/// computes it, and added to inverse dynamics after [`crate::linear`], so
/// that it keeps the generic solver's rounding.
pub fn trace_function(chain: &BodyChain, function: Function) -> Traced {
    let (bodies, gravity) = (&chain.bodies[..], chain.gravity);
    let n = bodies.len();
    match function {
        Function::InverseDynamics => {
            let rigid = rigid_body(bodies, |bodies, q| {
                let (qd, qdd) = (variables(Input::Velocity, n), variables(Input::Acceleration, n));
                let terms =
                    Terms { qd: Some(&qd[..]), qdd: Some(&qdd[..]), gravity: Some(gravity) };
                newton_euler(bodies, q, terms)
            });
            let (graph, outputs) = trace_onto(rigid.graph, || {
                let friction = friction(bodies, &variables(Input::Velocity, n));
                let rigid = rigid.outputs.iter().map(|&tau| Sym(tau));
                rigid.zip(friction).map(|(rigid, friction)| (rigid + friction).0).collect()
            });
            Traced { graph, outputs }
        }
        Function::Coriolis => rigid_body(bodies, |bodies, q| {
            let qd = variables(Input::Velocity, n);
            newton_euler(bodies, q, Terms { qd: Some(&qd[..]), qdd: None, gravity: None })
        }),
        Function::Gravity => rigid_body(bodies, |bodies, q| {
            let mut work = vec![GravityWork::<Sym>::new(); n];
            let mut tau = vec![Sym::zero(); n];
            gravity::gravity_torques(bodies, q, gravity, &mut work, &mut tau);
            tau
        }),
        Function::MassMatrix => rigid_body(bodies, |bodies, q| {
            let mut work = vec![CrbaWork::<Sym>::new(); n];
            let mut mass = vec![Sym::zero(); n * n];
            crba::mass_matrix(bodies, q, &mut work, &mut mass);
            mass
        }),
        Function::Friction => {
            let (graph, friction) = trace(|| friction(bodies, &variables(Input::Velocity, n)));
            Traced { graph, outputs: friction.into_iter().map(|s| s.0).collect() }
        }
        Function::ForwardDynamics => rigid_body(bodies, |bodies, q| {
            let (qd, tau) = (variables(Input::Velocity, n), variables(Input::Torque, n));
            let mut scratch = ForwardScratch::new(n);
            let mut qdd = vec![Sym::zero(); n];
            forward_dynamics::forward_dynamics(
                bodies,
                gravity,
                q,
                &qd,
                &tau,
                &mut scratch.work(),
                &mut qdd,
            );
            qdd
        }),
        Function::ForwardDynamicsByArticulatedBodies => rigid_body(bodies, |bodies, q| {
            let (qd, tau) = (variables(Input::Velocity, n), variables(Input::Torque, n));
            let mut work = vec![ArticulatedWork::<Sym>::new(); n];
            let mut qdd = vec![Sym::zero(); n];
            articulated_body::forward_dynamics(bodies, gravity, q, &qd, &tau, &mut work, &mut qdd);
            qdd
        }),
        Function::MassMatrixInverse => rigid_body(bodies, |bodies, q| {
            let mut scratch = ForwardScratch::new(n);
            let mut inverse = vec![Sym::zero(); n * n];
            forward_dynamics::mass_matrix_inverse(bodies, q, &mut scratch.work(), &mut inverse);
            inverse
        }),
        Function::InverseDynamicsDerivatives => rigid_body(bodies, |bodies, q| {
            let (qd, qdd) = (variables(Input::Velocity, n), variables(Input::Acceleration, n));
            derivatives(bodies, gravity, q, &qd, &qdd)
        }),
        Function::ToolPose => tool_kinematics(chain, |_, _, tool| {
            // Row by row: the transpose's entries in nalgebra's column order.
            let rows = tool.rotation.transpose();
            rows.iter().copied().chain(tool.translation.iter().copied()).collect()
        }),
        Function::ToolJacobian => tool_kinematics(chain, |frames, _, tool| {
            let mut columns = vec![Vector6::zeros(); n];
            kinematics::jacobian(bodies, frames, &tool.translation, &mut columns);
            let columns = &columns;
            (0..6).flat_map(|row| columns.iter().filter_map(move |c| c.get(row).copied())).collect()
        }),
        Function::ToolBiasAcceleration => tool_kinematics(chain, |frames, q, tool| {
            let qd = variables(Input::Velocity, q.len());
            kinematics::bias_acceleration(bodies, frames, &tool.translation, &qd)
                .iter()
                .copied()
                .collect()
        }),
    }
}

/// `outputs(body frames, q, tool frame)` of the forward kinematics of
/// [`robodyn_core::kinematics`] (the file's base and tool included),
/// traced, then through [`crate::linear`]. The true inertial parameters do
/// not enter, so no regrouping.
fn tool_kinematics(
    chain: &BodyChain,
    outputs: impl FnOnce(&[Transform<Sym>], &[Sym], &Transform<Sym>) -> Vec<Sym>,
) -> Traced {
    let n = chain.bodies.len();
    let (graph, outputs) = trace(|| {
        let q = variables(Input::Position, n);
        let base = Transform::constant(&chain.base);
        let mut frames = vec![Transform::identity(); n];
        kinematics::body_frames(&chain.bodies, &base, &q, &mut frames);
        let tool = kinematics::tool_frame(&frames, &base, &Transform::constant(&chain.tool));
        outputs(&frames, &q, &tool).into_iter().map(|s| s.0).collect()
    });
    let (graph, outputs) = crate::linear::optimize(graph, outputs);
    Traced { graph, outputs }
}

/// `terms(base parameters, q)` traced, then through [`crate::linear`].
fn rigid_body(
    bodies: &[BodyModel],
    terms: impl FnOnce(&[BodyModel], &[Sym]) -> Vec<Sym>,
) -> Traced {
    let mut regrouped = bodies.to_vec();
    base_parameters::regroup(&mut regrouped);
    let (graph, outputs) = trace(|| {
        let q = variables(Input::Position, bodies.len());
        terms(&regrouped, &q).into_iter().map(|s| s.0).collect()
    });
    // Sums collected across the whole trace, now that use counts are known.
    let (graph, outputs) = crate::linear::optimize(graph, outputs);
    Traced { graph, outputs }
}

/// Scratch space for [`forward_dynamics`] on [`Sym`].
struct ForwardScratch {
    rnea: Vec<RneaWork<Sym>>,
    crba: Vec<CrbaWork<Sym>>,
    mass: Vec<Sym>,
    reciprocals: Vec<Sym>,
}

impl ForwardScratch {
    fn new(n: usize) -> Self {
        ForwardScratch {
            rnea: vec![RneaWork::new(); n],
            crba: vec![CrbaWork::new(); n],
            mass: vec![Sym::zero(); n * n],
            reciprocals: vec![Sym::zero(); n],
        }
    }

    fn work(&mut self) -> ForwardWork<'_, Sym> {
        ForwardWork {
            rnea: &mut self.rnea,
            crba: &mut self.crba,
            mass: &mut self.mass,
            reciprocals: &mut self.reciprocals,
        }
    }
}

/// `d tau / d q` then `d tau / d qd` (each `n x n`, row-major) of the full
/// inverse dynamics: forward-mode differentiation through the same
/// Newton–Euler on dual numbers, one direction per pass ([`Dual`] of one
/// tangent), every pass traced onto the same graph (so the value parts are
/// one set of nodes).
fn derivatives(
    bodies: &[BodyModel],
    gravity: [f64; 3],
    q: &[Sym],
    qd: &[Sym],
    qdd: &[Sym],
) -> Vec<Sym> {
    let n = bodies.len();
    let lift = |v: &[Sym], seed: Option<usize>| -> Vec<Dual<Sym, 1>> {
        v.iter()
            .enumerate()
            .map(
                |(k, &x)| {
                    if seed == Some(k) {
                        Dual::variable(x, 0)
                    } else {
                        Dual::constant_value(x)
                    }
                },
            )
            .collect()
    };
    let mut out = vec![Sym::zero(); 2 * n * n];
    for (matrix, by_velocity) in [(0, false), (1, true)] {
        for j in 0..n {
            let (q, qd) = if by_velocity {
                (lift(q, None), lift(qd, Some(j)))
            } else {
                (lift(q, Some(j)), lift(qd, None))
            };
            let qdd = lift(qdd, None);
            let terms = Terms { qd: Some(&qd[..]), qdd: Some(&qdd[..]), gravity: Some(gravity) };
            let mut work = vec![RneaWork::<Dual<Sym, 1>>::new(); n];
            let mut tau = vec![Dual::<Sym, 1>::zero(); n];
            rnea::rnea(bodies, &q, terms, &mut work, &mut tau);
            for (i, ((tau, body), &qd)) in tau.iter().zip(bodies).zip(&qd).enumerate() {
                let with_friction = *tau + friction_torque(body.viscous, body.coulomb, qd);
                if let Some(entry) = out.get_mut(matrix * n * n + i * n + j) {
                    let [derivative] = with_friction.tangent;
                    *entry = derivative;
                }
            }
        }
    }
    out
}

/// `tau` of Newton–Euler with the given terms.
fn newton_euler(bodies: &[BodyModel], q: &[Sym], terms: Terms<'_, Sym>) -> Vec<Sym> {
    let mut work = vec![RneaWork::<Sym>::new(); bodies.len()];
    let mut tau = vec![Sym::zero(); bodies.len()];
    rnea::rnea(bodies, q, terms, &mut work, &mut tau);
    tau
}

/// The friction torque of each joint at velocities `qd`.
fn friction(bodies: &[BodyModel], qd: &[Sym]) -> Vec<Sym> {
    bodies
        .iter()
        .zip(qd)
        .map(|(body, &qd)| friction_torque(body.viscous, body.coulomb, qd))
        .collect()
}
