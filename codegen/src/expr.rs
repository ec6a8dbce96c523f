//! The symbolic scalar: a hash-consed expression graph, simplified as it is
//! built.
//!
//! Every value is a [`Sym`], an index into the graph of the trace in
//! progress. Building a node first simplifies it (constants folded, `x*0`,
//! `x*1`, `x+0`, `-(-x)`, `x-x`, `(x+y)-x`, `k cos² + k sin²` removed, like
//! terms `k1 x + k2 x` collected, negations pushed outward so that they
//! cancel, operands of `+` and `*` put in a canonical order) and then looks it
//! up: structurally equal subexpressions are one node, so common
//! subexpressions are shared by construction. Node ids grow in creation
//! order, which is a topological order.
//!
//! The graph lives in a thread-local slot for the duration of one
//! [`trace`], so that `Sym` can be `Copy` and implement the plain arithmetic
//! operators the generic algorithms are written with.

use robodyn_core::num_traits::{One, Zero};
use robodyn_core::scalar::{sign, snap_unit};
use robodyn_core::Scalar;
use std::cell::RefCell;
use std::collections::HashMap;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// Index of a node in a [`Graph`].
pub type NodeId = u32;

/// Which input array a variable comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Input {
    /// joint position `q`
    Position,
    /// joint velocity `qd`
    Velocity,
    /// joint acceleration `qdd`
    Acceleration,
    /// joint torque `tau` (the forward dynamics' input)
    Torque,
}

/// One node of the graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// a constant, stored by its bits (`-0.0` is stored as `0.0`)
    Constant(u64),
    /// `input[index]`
    Variable(Input, usize),
    /// `a + b`
    Add(NodeId, NodeId),
    /// `a - b`
    Sub(NodeId, NodeId),
    /// `a * b`
    Mul(NodeId, NodeId),
    /// `a / b` (forward dynamics: the pivots of the mass matrix's
    /// factorisation)
    Div(NodeId, NodeId),
    /// `-a`
    Neg(NodeId),
    /// `sin a` (emitted together with `Cos` of the same argument as one `sin_cos`)
    Sin(NodeId),
    /// `cos a`
    Cos(NodeId),
    /// `sign a`: 1, -1, or 0 for zero (either sign) and NaN, as in
    /// [`robodyn_core::dynamics::friction_torque`]
    Sign(NodeId),
}

impl Node {
    /// The nodes this one reads, in order.
    pub fn operands(self) -> impl Iterator<Item = NodeId> {
        let (a, b) = match self {
            Node::Constant(_) | Node::Variable(..) => (None, None),
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => {
                (Some(a), Some(b))
            }
            Node::Neg(a) | Node::Sin(a) | Node::Cos(a) | Node::Sign(a) => (Some(a), None),
        };
        a.into_iter().chain(b)
    }
}

/// A hash-consed expression graph.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    nodes: Vec<Node>,
    lookup: HashMap<Node, NodeId>,
}

impl Graph {
    /// All nodes; a node's operands always have smaller ids.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The node behind an id. Ids come from this graph; one that does not
    /// (from another graph) reads as a NaN constant, which shows in every
    /// value computed from it.
    pub fn node(&self, id: NodeId) -> Node {
        self.nodes.get(id as usize).copied().unwrap_or(Node::Constant(f64::NAN.to_bits()))
    }

    /// The id of `node`, if the graph has it.
    pub fn find(&self, node: Node) -> Option<NodeId> {
        self.lookup.get(&node).copied()
    }

    /// The value of a constant node.
    pub fn constant_value(&self, id: NodeId) -> Option<f64> {
        match self.node(id) {
            Node::Constant(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    fn intern(&mut self, node: Node) -> NodeId {
        if let Some(&id) = self.lookup.get(&node) {
            return id;
        }
        // The `Sym` operators have no error path, and 2^32 nodes would take
        // over 100 GiB: no trace gets near it.
        #[allow(clippy::expect_used)]
        let id = NodeId::try_from(self.nodes.len()).expect("expression graph over 2^32 nodes");
        self.nodes.push(node);
        self.lookup.insert(node, id);
        id
    }

    /// A constant, snapped to exactly 0 or ±1 when within a few ulps of them.
    pub fn constant(&mut self, value: f64) -> NodeId {
        let value = snap_unit(value);
        let value = if value == 0.0 { 0.0 } else { value };
        self.intern(Node::Constant(value.to_bits()))
    }

    /// `input[index]`.
    pub fn variable(&mut self, input: Input, index: usize) -> NodeId {
        self.intern(Node::Variable(input, index))
    }

    fn negated(&self, id: NodeId) -> Option<NodeId> {
        match self.node(id) {
            Node::Neg(inner) => Some(inner),
            _ => None,
        }
    }

    /// `-a`.
    pub fn neg(&mut self, a: NodeId) -> NodeId {
        if let Some(c) = self.constant_value(a) {
            return self.constant(-c);
        }
        match self.node(a) {
            Node::Neg(inner) => inner,
            Node::Sub(x, y) => self.sub(y, x),
            _ => self.intern(Node::Neg(a)),
        }
    }

    /// `(k, x)` with `id = k * x` for a constant `k` (`(1, id)` if no constant factor).
    pub(crate) fn scaled_parts(&self, id: NodeId) -> (f64, NodeId) {
        match self.node(id) {
            Node::Mul(a, b) => match (self.constant_value(a), self.constant_value(b)) {
                (Some(k), None) => (k, b),
                (None, Some(k)) => (k, a),
                _ => (1.0, id),
            },
            Node::Neg(inner) => {
                let (k, x) = self.scaled_parts(inner);
                (-k, x)
            }
            _ => (1.0, id),
        }
    }

    /// `(k, x)` with `id = x + k` for a constant `k` (`(0, id)` if none).
    fn offset_parts(&self, id: NodeId) -> (f64, NodeId) {
        match self.node(id) {
            Node::Add(a, b) => match (self.constant_value(a), self.constant_value(b)) {
                (Some(k), None) => (k, b),
                (None, Some(k)) => (k, a),
                _ => (0.0, id),
            },
            Node::Sub(a, b) => match self.constant_value(b) {
                Some(k) if self.constant_value(a).is_none() => (-k, a),
                _ => (0.0, id),
            },
            _ => (0.0, id),
        }
    }

    /// Folds `k1 x + k2 x` into `(k1 + k2) x` and `(x + k1) + k2` into
    /// `x + (k1 + k2)`; `sign` is +1 for a sum, -1 for a difference.
    fn combine_like_terms(&mut self, a: NodeId, b: NodeId, sign: f64) -> Option<NodeId> {
        if let Some(c) = self.constant_value(b) {
            let (k, x) = self.offset_parts(a);
            if k != 0.0 {
                let total = self.constant(k + sign * c);
                return Some(self.add(x, total));
            }
            return None;
        }
        let (ka, xa) = self.scaled_parts(a);
        let (kb, xb) = self.scaled_parts(b);
        if xa == xb && self.constant_value(xa).is_none() && (ka != 1.0 || kb != 1.0) {
            return Some(self.scale(xa, ka + sign * kb));
        }
        None
    }

    /// Whether `a` and `b` are `c*c` and `s*s` (in either order) for the
    /// cosine and sine of one angle.
    fn is_pythagorean_pair(&self, a: NodeId, b: NodeId) -> bool {
        let square_of = |id: NodeId| match self.node(id) {
            Node::Mul(x, y) if x == y => Some(self.node(x)),
            _ => None,
        };
        matches!(
            (square_of(a), square_of(b)),
            (Some(Node::Cos(p)), Some(Node::Sin(q))) | (Some(Node::Sin(p)), Some(Node::Cos(q))) if p == q
        )
    }

    /// `a + b`.
    pub fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        // (x - y) + y = x
        if let Node::Sub(x, y) = self.node(a) {
            if y == b {
                return x;
            }
        }
        if let Node::Sub(x, y) = self.node(b) {
            if y == a {
                return x;
            }
        }
        // k cos² + k sin² = k
        let ((ka, xa), (kb, xb)) = (self.scaled_parts(a), self.scaled_parts(b));
        if ka == kb && self.is_pythagorean_pair(xa, xb) {
            return self.constant(ka);
        }
        match (self.constant_value(a), self.constant_value(b)) {
            (Some(x), Some(y)) => return self.constant(x + y),
            (Some(0.0), None) => return b,
            (None, Some(0.0)) => return a,
            // x + (-c) = x - c: keep literals positive
            (Some(x), None) if x < 0.0 => {
                let c = self.constant(-x);
                return self.sub(b, c);
            }
            (None, Some(y)) if y < 0.0 => {
                let c = self.constant(-y);
                return self.sub(a, c);
            }
            _ => {}
        }
        if let Some(folded) = self.combine_like_terms(a, b, 1.0) {
            return folded;
        }
        if self.constant_value(a).is_some() {
            if let Some(folded) = self.combine_like_terms(b, a, 1.0) {
                return folded;
            }
        }
        match (self.negated(a), self.negated(b)) {
            (Some(x), Some(y)) => {
                let sum = self.add(x, y);
                self.neg(sum)
            }
            (None, Some(y)) => self.sub(a, y),
            (Some(x), None) => self.sub(b, x),
            (None, None) => {
                let (a, b) = if a <= b { (a, b) } else { (b, a) };
                self.intern(Node::Add(a, b))
            }
        }
    }

    /// `a - b`.
    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if a == b {
            return self.constant(0.0);
        }
        // (x + y) - x = y, (x + y) - y = x
        if let Node::Add(x, y) = self.node(a) {
            if x == b {
                return y;
            }
            if y == b {
                return x;
            }
        }
        // x - (x + y) = -y
        if let Node::Add(x, y) = self.node(b) {
            if x == a {
                return self.neg(y);
            }
            if y == a {
                return self.neg(x);
            }
        }
        match (self.constant_value(a), self.constant_value(b)) {
            (Some(x), Some(y)) => return self.constant(x - y),
            (Some(0.0), None) => return self.neg(b),
            (None, Some(0.0)) => return a,
            // x - (-c) = x + c
            (None, Some(y)) if y < 0.0 => {
                let c = self.constant(-y);
                return self.add(a, c);
            }
            _ => {}
        }
        if let Some(folded) = self.combine_like_terms(a, b, -1.0) {
            return folded;
        }
        match (self.negated(a), self.negated(b)) {
            // -x - (-y) = y - x
            (Some(x), Some(y)) => self.sub(y, x),
            // a - (-y) = a + y
            (None, Some(y)) => self.add(a, y),
            // -x - b = -(x + b)
            (Some(x), None) => {
                let sum = self.add(x, b);
                self.neg(sum)
            }
            (None, None) => self.intern(Node::Sub(a, b)),
        }
    }

    /// `a * b`.
    pub fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.constant_value(a), self.constant_value(b)) {
            (Some(x), Some(y)) => return self.constant(x * y),
            (Some(c), None) => return self.scale(b, c),
            (None, Some(c)) => return self.scale(a, c),
            _ => {}
        }
        match (self.negated(a), self.negated(b)) {
            (Some(x), Some(y)) => self.mul(x, y),
            (Some(x), None) => {
                let product = self.mul(x, b);
                self.neg(product)
            }
            (None, Some(y)) => {
                let product = self.mul(a, y);
                self.neg(product)
            }
            (None, None) => {
                let (a, b) = if a <= b { (a, b) } else { (b, a) };
                self.intern(Node::Mul(a, b))
            }
        }
    }

    /// `c * a` for a constant `c`: 0, ±1 vanish; negative constants become a
    /// negation of the positive product (so `-k*x` and `k*x` share `k*x`), and
    /// `c1 * (c2 * x)` folds to `(c1 c2) * x`.
    fn scale(&mut self, a: NodeId, c: f64) -> NodeId {
        let c = snap_unit(c);
        if c == 0.0 {
            return self.constant(0.0);
        }
        if c == 1.0 {
            return a;
        }
        if c == -1.0 {
            return self.neg(a);
        }
        if c < 0.0 {
            let product = self.scale(a, -c);
            return self.neg(product);
        }
        match self.node(a) {
            Node::Neg(inner) => {
                let product = self.scale(inner, c);
                self.neg(product)
            }
            Node::Mul(x, y) => match (self.constant_value(x), self.constant_value(y)) {
                (Some(k), None) => self.scale(y, k * c),
                (None, Some(k)) => self.scale(x, k * c),
                _ => self.intern_scaled(a, c),
            },
            _ => self.intern_scaled(a, c),
        }
    }

    fn intern_scaled(&mut self, a: NodeId, c: f64) -> NodeId {
        let k = self.constant(c);
        let (a, b) = if k <= a { (k, a) } else { (a, k) };
        self.intern(Node::Mul(a, b))
    }

    /// `(sin a, cos a)`.
    pub fn sin_cos(&mut self, a: NodeId) -> (NodeId, NodeId) {
        if let Some(x) = self.constant_value(a) {
            let (s, c) = robodyn_core::scalar::exact_sin_cos(x);
            return (self.constant(s), self.constant(c));
        }
        (self.intern(Node::Sin(a)), self.intern(Node::Cos(a)))
    }

    /// `a / b`. A constant divisor becomes a multiplication by its
    /// reciprocal (within an ulp of the division, and cheaper); a quotient of
    /// constants folds; negations move out, as for products.
    pub fn div(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.constant_value(a), self.constant_value(b)) {
            (Some(x), Some(y)) => return self.constant(x / y),
            (Some(0.0), None) => return self.constant(0.0),
            (_, Some(y)) => {
                let reciprocal = self.constant(1.0 / y);
                return self.mul(a, reciprocal);
            }
            _ => {}
        }
        if a == b {
            return self.constant(1.0);
        }
        match (self.negated(a), self.negated(b)) {
            (Some(x), Some(y)) => self.div(x, y),
            (Some(x), None) => {
                let quotient = self.div(x, b);
                self.neg(quotient)
            }
            (None, Some(y)) => {
                let quotient = self.div(a, y);
                self.neg(quotient)
            }
            (None, None) => self.intern(Node::Div(a, b)),
        }
    }

    /// `sign a`.
    pub fn sign(&mut self, a: NodeId) -> NodeId {
        match self.constant_value(a) {
            Some(x) => self.constant(sign(x)),
            None => self.intern(Node::Sign(a)),
        }
    }

    /// Evaluates the nodes `outputs` with the given inputs.
    pub fn evaluate(&self, outputs: &[NodeId], input: impl Fn(Input, usize) -> f64) -> Vec<f64> {
        // In id order: a node's operands are computed before it (an id not
        // in the graph reads as NaN).
        let mut values: Vec<f64> = Vec::with_capacity(self.nodes.len());
        for node in &self.nodes {
            let v = |n: NodeId| values.get(n as usize).copied().unwrap_or(f64::NAN);
            let value = match *node {
                Node::Constant(bits) => f64::from_bits(bits),
                Node::Variable(which, index) => input(which, index),
                Node::Add(a, b) => v(a) + v(b),
                Node::Sub(a, b) => v(a) - v(b),
                Node::Mul(a, b) => v(a) * v(b),
                Node::Div(a, b) => v(a) / v(b),
                Node::Neg(a) => -v(a),
                Node::Sin(a) => v(a).sin(),
                Node::Cos(a) => v(a).cos(),
                Node::Sign(a) => sign(v(a)),
            };
            values.push(value);
        }
        outputs.iter().map(|&id| values.get(id as usize).copied().unwrap_or(f64::NAN)).collect()
    }
}

thread_local! {
    static GRAPH: RefCell<Graph> = RefCell::new(Graph::default());
}

fn with_graph<R>(f: impl FnOnce(&mut Graph) -> R) -> R {
    GRAPH.with(|graph| f(&mut graph.borrow_mut()))
}

/// Runs `f` on a fresh graph and returns the graph with `f`'s result.
/// Traces on one thread must not nest.
pub fn trace<R>(f: impl FnOnce() -> R) -> (Graph, R) {
    trace_onto(Graph::default(), f)
}

/// Runs `f` on `graph`, extended by the nodes `f` builds (its node ids stay
/// valid), and returns it with `f`'s result. Traces on one thread must not
/// nest.
pub fn trace_onto<R>(graph: Graph, f: impl FnOnce() -> R) -> (Graph, R) {
    with_graph(|current| *current = graph);
    let result = f();
    let graph = with_graph(std::mem::take);
    (graph, result)
}

/// A symbolic scalar: a node of the graph of the current [`trace`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sym(pub NodeId);

impl Sym {
    /// `input[index]` as a symbol.
    pub fn variable(input: Input, index: usize) -> Sym {
        Sym(with_graph(|g| g.variable(input, index)))
    }
}

impl Add for Sym {
    type Output = Sym;
    fn add(self, o: Sym) -> Sym {
        Sym(with_graph(|g| g.add(self.0, o.0)))
    }
}

impl Sub for Sym {
    type Output = Sym;
    fn sub(self, o: Sym) -> Sym {
        Sym(with_graph(|g| g.sub(self.0, o.0)))
    }
}

impl Mul for Sym {
    type Output = Sym;
    fn mul(self, o: Sym) -> Sym {
        Sym(with_graph(|g| g.mul(self.0, o.0)))
    }
}

impl Neg for Sym {
    type Output = Sym;
    fn neg(self) -> Sym {
        Sym(with_graph(|g| g.neg(self.0)))
    }
}

impl AddAssign for Sym {
    fn add_assign(&mut self, o: Sym) {
        *self = *self + o;
    }
}

impl SubAssign for Sym {
    fn sub_assign(&mut self, o: Sym) {
        *self = *self - o;
    }
}

impl Div for Sym {
    type Output = Sym;
    fn div(self, o: Sym) -> Sym {
        Sym(with_graph(|g| g.div(self.0, o.0)))
    }
}

impl DivAssign for Sym {
    fn div_assign(&mut self, o: Sym) {
        *self = *self / o;
    }
}

impl MulAssign for Sym {
    fn mul_assign(&mut self, o: Sym) {
        *self = *self * o;
    }
}

impl Zero for Sym {
    fn zero() -> Sym {
        Sym::constant(0.0)
    }

    fn is_zero(&self) -> bool {
        with_graph(|g| g.constant_value(self.0) == Some(0.0))
    }
}

impl One for Sym {
    fn one() -> Sym {
        Sym::constant(1.0)
    }
}

impl Scalar for Sym {
    const FOLDS_CONSTANTS: bool = true;

    fn constant(value: f64) -> Sym {
        Sym(with_graph(|g| g.constant(value)))
    }

    fn sin_cos(self) -> (Sym, Sym) {
        let (s, c) = with_graph(|g| g.sin_cos(self.0));
        (Sym(s), Sym(c))
    }

    fn sign(self) -> Sym {
        Sym(with_graph(|g| g.sign(self.0)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simplifications() {
        let (graph, (zero, same, twice_neg, cancel, half_pi_cos, folded, commuted)) = trace(|| {
            let x = Sym::variable(Input::Position, 0);
            let y = Sym::variable(Input::Position, 1);
            let zero = x * Sym::constant(0.0) + (x - x);
            let same = x * Sym::constant(1.0) + Sym::constant(0.0);
            let twice_neg = -(-x);
            let cancel = (x + y) - (y + x);
            let half_pi_cos = Sym::constant(std::f64::consts::FRAC_PI_2).sin_cos().1;
            let folded = Sym::constant(2.0) * (Sym::constant(3.0) * x);
            let commuted = (x * y, y * x);
            (zero, same, twice_neg, cancel, half_pi_cos, folded, commuted)
        });
        assert_eq!(graph.constant_value(zero.0), Some(0.0));
        assert_eq!(
            same.0,
            graph.nodes().iter().position(|n| *n == Node::Variable(Input::Position, 0)).unwrap()
                as u32
        );
        assert_eq!(twice_neg, same);
        assert_eq!(graph.constant_value(cancel.0), Some(0.0));
        assert_eq!(graph.constant_value(half_pi_cos.0), Some(0.0));
        match graph.node(folded.0) {
            Node::Mul(a, b) => {
                assert_eq!(graph.constant_value(a).or(graph.constant_value(b)), Some(6.0))
            }
            other => panic!("expected 6 * x, got {other:?}"),
        }
        assert_eq!(commuted.0, commuted.1);
    }

    #[test]
    fn sums_that_cancel_and_pythagoras() {
        let (graph, (difference, restored, unit, y)) = trace(|| {
            let x = Sym::variable(Input::Position, 0);
            let y = Sym::variable(Input::Velocity, 0);
            let difference = (x + y) - x;
            let restored = (x - y) + y;
            let (s, c) = x.sin_cos();
            let k = Sym::constant(0.25);
            let unit = k * (c * c) + k * (s * s);
            (difference, restored, unit, y)
        });
        assert_eq!(difference, y);
        assert_eq!(
            restored.0,
            graph.nodes().iter().position(|n| *n == Node::Variable(Input::Position, 0)).unwrap()
                as u32
        );
        assert_eq!(graph.constant_value(unit.0), Some(0.25));
    }
}
