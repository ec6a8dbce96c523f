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
use robodyn_core::base_parameters;
use robodyn_core::body::BodyModel;
use robodyn_core::crba::{self, CrbaWork};
use robodyn_core::dynamics::friction_torque;
use robodyn_core::gravity::{self, GravityWork};
use robodyn_core::num_traits::Zero;
use robodyn_core::rnea::{self, RneaWork, Terms};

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
}

fn variables(input: Input, n: usize) -> Vec<Sym> {
    (0..n).map(|i| Sym::variable(input, i)).collect()
}

/// Traces one function of a body chain with base-frame `gravity`.
///
/// The rigid-body terms are traced on the robot's base parameters
/// ([`robodyn_core::base_parameters`]): the same torques, fewer nonzero
/// constants, so fewer operations survive constant folding. Friction is
/// per joint, traced as [`robodyn_core::dynamics::friction_torque`]
/// computes it, and added to inverse dynamics after [`crate::linear`], so
/// that it keeps the generic solver's rounding.
pub fn trace_function(bodies: &[BodyModel], gravity: [f64; 3], function: Function) -> Traced {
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
    }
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
