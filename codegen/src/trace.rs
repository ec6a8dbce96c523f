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
//! Every function is traced on the robot's base parameters
//! ([`robodyn_core::base_parameters`]) and its finished graph goes through
//! [`crate::linear`].

use crate::expr::{trace, Graph, Input, NodeId, Sym};
use robodyn_core::base_parameters;
use robodyn_core::body::BodyModel;
use robodyn_core::crba::{self, CrbaWork};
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
    /// `M qdd + V + G` (rigid body and reflected motor inertia; friction is emitted separately)
    InverseDynamics,
    /// `M(q)`, row-major
    MassMatrix,
    /// `V(q, qd)`
    Coriolis,
    /// `G(q)`
    Gravity,
}

fn variables(input: Input, n: usize) -> Vec<Sym> {
    (0..n).map(|i| Sym::variable(input, i)).collect()
}

/// Traces one function of a body chain with base-frame `gravity`.
///
/// The bodies are first regrouped into base parameters
/// ([`robodyn_core::base_parameters`]): the same torques, fewer nonzero
/// constants, so fewer operations survive constant folding.
pub fn trace_function(bodies: &[BodyModel], gravity: [f64; 3], function: Function) -> Traced {
    let n = bodies.len();
    let mut regrouped = bodies.to_vec();
    base_parameters::regroup(&mut regrouped);
    let bodies = &regrouped[..];
    let (graph, outputs) = trace(|| {
        let q = variables(Input::Position, n);
        if function == Function::Gravity {
            let mut work = vec![GravityWork::<Sym>::new(); n];
            let mut tau = vec![Sym::zero(); n];
            gravity::gravity_torques(bodies, &q, gravity, &mut work, &mut tau);
            return tau.into_iter().map(|s| s.0).collect();
        }
        if function == Function::MassMatrix {
            let mut work = vec![CrbaWork::<Sym>::new(); n];
            let mut mass = vec![Sym::zero(); n * n];
            crba::mass_matrix(bodies, &q, &mut work, &mut mass);
            return mass.into_iter().map(|s| s.0).collect::<Vec<_>>();
        }
        let qd = variables(Input::Velocity, n);
        let qdd = variables(Input::Acceleration, n);
        let terms = match function {
            Function::InverseDynamics => {
                Terms { qd: Some(&qd[..]), qdd: Some(&qdd[..]), gravity: Some(gravity) }
            }
            Function::Coriolis => Terms { qd: Some(&qd[..]), qdd: None, gravity: None },
            Function::Gravity | Function::MassMatrix => {
                Terms { qd: None, qdd: None, gravity: Some(gravity) }
            }
        };
        let mut work = vec![RneaWork::<Sym>::new(); n];
        let mut tau = vec![Sym::zero(); n];
        rnea::rnea(bodies, &q, terms, &mut work, &mut tau);
        tau.into_iter().map(|s| s.0).collect()
    });
    // Sums collected across the whole trace, now that use counts are known.
    let (graph, outputs) = crate::linear::optimize(graph, outputs);
    Traced { graph, outputs }
}
