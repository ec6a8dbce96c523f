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
            usage.count_use(out, None);
        }
        for (id, node) in nodes.iter().enumerate().rev() {
            let id = id as NodeId;
            if !usage.is_reachable(id) {
                continue;
            }
            for operand in node.operands() {
                usage.count_use(operand, Some(id));
            }
        }
        usage
    }

    /// Whether an output depends on node `id` (`false` for an id not in the
    /// graph).
    pub fn is_reachable(&self, id: NodeId) -> bool {
        self.reachable.get(id as usize).copied().unwrap_or(false)
    }

    /// The uses of node `id` (0 for an id not in the graph).
    pub fn use_count(&self, id: NodeId) -> u32 {
        self.uses.get(id as usize).copied().unwrap_or(0)
    }

    /// The last user of node `id` ([`NO_USER`] for an id not in the graph).
    pub fn user_of(&self, id: NodeId) -> NodeId {
        self.user.get(id as usize).copied().unwrap_or(NO_USER)
    }

    /// One use of node `id`, by the node `user` or (`None`) by an output.
    /// Operands and outputs are nodes of the graph, so `id` is in range.
    fn count_use(&mut self, id: NodeId, user: Option<NodeId>) {
        let id = id as usize;
        if let Some(reachable) = self.reachable.get_mut(id) {
            *reachable = true;
        }
        if let Some(uses) = self.uses.get_mut(id) {
            *uses += 1;
        }
        if let (Some(user), Some(last)) = (user, self.user.get_mut(id)) {
            *last = user;
        }
    }
}
