//! Which nodes a function's outputs need and how often each is used: the
//! one pass that both [`crate::linear`] (what may be flattened) and
//! [`crate::emit`] (what gets a name) read.

use crate::expr::{Graph, NodeId};

/// The `user` of a node that only the outputs use.
pub const NO_USER: NodeId = NodeId::MAX;

/// Reachability and use counts of the nodes of a graph, for some outputs.
#[derive(Clone, Debug)]
pub struct Usage {
    /// whether an output depends on the node
    pub reachable: Vec<bool>,
    /// uses by reachable nodes and by the outputs (an output listed twice counts twice)
    pub uses: Vec<u32>,
    /// the last user found, the only one when `uses == 1`; [`NO_USER`] for
    /// a node that only the outputs use
    pub user: Vec<NodeId>,
}

impl Usage {
    /// One pass from the outputs down: node ids are a topological order, so
    /// every user is visited before its operands.
    pub fn of(graph: &Graph, outputs: &[NodeId]) -> Usage {
        let nodes = graph.nodes();
        let mut usage = Usage {
            reachable: vec![false; nodes.len()],
            uses: vec![0; nodes.len()],
            user: vec![NO_USER; nodes.len()],
        };
        for &out in outputs {
            usage.reachable[out as usize] = true;
            usage.uses[out as usize] += 1;
        }
        for id in (0..nodes.len()).rev() {
            if !usage.reachable[id] {
                continue;
            }
            for operand in nodes[id].operands() {
                usage.reachable[operand as usize] = true;
                usage.uses[operand as usize] += 1;
                usage.user[operand as usize] = id as NodeId;
            }
        }
        usage
    }
}
