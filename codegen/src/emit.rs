//! Traced graphs to flat Rust.
//!
//! Each function becomes straight-line `let` bindings: a node used more than
//! once (or a `sin_cos`) gets a name, a node used once is written inline
//! where it is used, with exactly the parentheses that keep the graph's
//! evaluation order (so the generated code rounds like the graph). Only
//! nodes that reach an output are written.

use crate::expr::{Graph, Input, Node, NodeId};
use crate::stats::OpCounts;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// Operator precedence of an emitted expression, to place parentheses.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Precedence {
    Sum = 1,
    Product = 2,
    Unary = 3,
    Atom = 4,
}

/// The body of one generated function.
pub struct EmittedBody {
    /// `let` statements, one per line
    pub statements: String,
    /// one expression per output entry
    pub outputs: Vec<String>,
    /// operations in the emitted code
    pub counts: OpCounts,
    /// the input variables the outputs depend on
    pub inputs: std::collections::BTreeSet<(Input, usize)>,
}

/// Names for the input variables: `q0`, `qd0`, `qdd0`, ...
pub fn input_name(input: Input, index: usize) -> String {
    match input {
        Input::Position => format!("q{index}"),
        Input::Velocity => format!("qd{index}"),
        Input::Acceleration => format!("qdd{index}"),
    }
}

/// Emits the nodes that `outputs` need.
pub fn emit_body(graph: &Graph, outputs: &[NodeId]) -> EmittedBody {
    let nodes = graph.nodes();
    // Uses of each node by reachable nodes and by the outputs.
    let mut reachable = vec![false; nodes.len()];
    let mut uses = vec![0u32; nodes.len()];
    for &out in outputs {
        reachable[out as usize] = true;
        uses[out as usize] += 1;
    }
    for id in (0..nodes.len()).rev() {
        if !reachable[id] {
            continue;
        }
        for operand in nodes[id].operands() {
            reachable[operand as usize] = true;
            uses[operand as usize] += 1;
        }
    }

    let mut counts = OpCounts::default();
    let mut names: Vec<Option<String>> = vec![None; nodes.len()];
    let mut statements = String::new();
    // One sin_cos per argument, named after it when it is a joint variable.
    let mut trig: BTreeMap<NodeId, (String, String)> = BTreeMap::new();
    let mut temporaries = 0usize;
    let mut inputs = std::collections::BTreeSet::new();

    // The joint angles whose sine or cosine the outputs need. When there are
    // several and each is a function of the inputs alone (`q_i` or
    // `q_i + offset`), one `sin_cos_n` call at the top computes them all: its
    // lanes share SIMD registers (padded to an even count, which LLVM needs
    // to vectorise).
    let mut angles: Vec<NodeId> = Vec::new();
    for (id, node) in nodes.iter().enumerate() {
        if let (true, Node::Sin(arg) | Node::Cos(arg)) = (reachable[id], *node) {
            if !angles.contains(&arg) {
                angles.push(arg);
            }
        }
    }
    if angles.len() >= 2 && angles.iter().all(|&a| inputs_only(graph, a)) {
        let (mut sines, mut cosines, mut arguments) = (Vec::new(), Vec::new(), Vec::new());
        for &arg in &angles {
            let stem = angle_stem(graph, arg);
            let sin_used = graph_find(graph, Node::Sin(arg), &reachable);
            let cos_used = graph_find(graph, Node::Cos(arg), &reachable);
            let sin_name = format!("{}s{stem}", if sin_used { "" } else { "_" });
            let cos_name = format!("{}c{stem}", if cos_used { "" } else { "_" });
            sines.push(sin_name.clone());
            cosines.push(cos_name.clone());
            arguments.push(expression(graph, arg, &names, Precedence::Sum).0);
            trig.insert(arg, (sin_name, cos_name));
            // The argument is written inside the call; its sine and cosine no
            // longer use it, so it is not bound to a name for them.
            uses[arg as usize] -= u32::from(sin_used) + u32::from(cos_used);
        }
        if angles.len() % 2 == 1 {
            sines.push("_".into());
            cosines.push("_".into());
            arguments.push("0.0".into());
        }
        let _ = writeln!(
            statements,
            "let ([{}], [{}]) = ::robodyn::__private::sin_cos_n([{}]);",
            sines.join(", "),
            cosines.join(", "),
            arguments.join(", ")
        );
        counts.trig += angles.len();
    }

    for id in 0..nodes.len() {
        if !reachable[id] {
            continue;
        }
        let node = nodes[id];
        match node {
            Node::Constant(_) => {}
            Node::Variable(input, index) => {
                inputs.insert((input, index));
                names[id] = Some(input_name(input, index));
            }
            Node::Sin(arg) | Node::Cos(arg) => {
                if let std::collections::btree_map::Entry::Vacant(slot) = trig.entry(arg) {
                    let stem = angle_stem(graph, arg);
                    let sin_used = graph_find(graph, Node::Sin(arg), &reachable);
                    let cos_used = graph_find(graph, Node::Cos(arg), &reachable);
                    let sin_name = format!("{}s{stem}", if sin_used { "" } else { "_" });
                    let cos_name = format!("{}c{stem}", if cos_used { "" } else { "_" });
                    let argument = expression(graph, arg, &names, Precedence::Sum).0;
                    let _ = writeln!(
                        statements,
                        "let ({sin_name}, {cos_name}) = ::robodyn::__private::sin_cos({argument});"
                    );
                    counts.trig += 1;
                    slot.insert((sin_name, cos_name));
                }
                let (s, c) = &trig[&arg];
                names[id] = Some(if matches!(node, Node::Sin(_)) { s.clone() } else { c.clone() });
            }
            Node::Add(..) | Node::Sub(..) => counts.add += 1,
            Node::Mul(..) => counts.mul += 1,
            Node::Neg(..) => counts.neg += 1,
        }
        let is_operation =
            matches!(node, Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Neg(..));
        if is_operation && uses[id] > 1 {
            let value = expression(graph, id as NodeId, &names, Precedence::Sum).0;
            let name = format!("x{temporaries}");
            temporaries += 1;
            let _ = writeln!(statements, "let {name} = {value};");
            names[id] = Some(name);
        }
    }

    let outputs =
        outputs.iter().map(|&out| expression(graph, out, &names, Precedence::Sum).0).collect();
    EmittedBody { statements, outputs, counts, inputs }
}

/// `i` for `q_i` or `q_i + offset`, else `_ID`: the suffix of `s`/`c` names.
fn angle_stem(graph: &Graph, arg: NodeId) -> String {
    let joint = |id: NodeId| match graph.node(id) {
        Node::Variable(Input::Position, i) => Some(i),
        _ => None,
    };
    let index = match graph.node(arg) {
        Node::Add(a, b) | Node::Sub(a, b) => joint(a).or(joint(b)),
        _ => joint(arg),
    };
    index.map_or_else(|| format!("_{arg}"), |i| i.to_string())
}

/// Whether a node is computed from inputs and constants only (no `sin`/`cos`).
fn inputs_only(graph: &Graph, id: NodeId) -> bool {
    match graph.node(id) {
        Node::Constant(_) | Node::Variable(..) => true,
        Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) => {
            inputs_only(graph, a) && inputs_only(graph, b)
        }
        Node::Neg(a) => inputs_only(graph, a),
        Node::Sin(_) | Node::Cos(_) => false,
    }
}

fn graph_find(graph: &Graph, node: Node, reachable: &[bool]) -> bool {
    graph.nodes().iter().enumerate().any(|(id, n)| *n == node && reachable[id])
}

/// `f64` literal that reads back to exactly `value`.
pub fn literal(value: f64) -> String {
    let text = format!("{value:?}");
    if text.contains(['.', 'e', 'E']) || !value.is_finite() {
        text
    } else {
        format!("{text}.0")
    }
}

/// The expression of `id` (inline unless named), parenthesised for a
/// context that needs at least precedence `context`.
fn expression(
    graph: &Graph,
    id: NodeId,
    names: &[Option<String>],
    context: Precedence,
) -> (String, Precedence) {
    let (text, precedence) = if let Some(name) = &names[id as usize] {
        (name.clone(), Precedence::Atom)
    } else {
        match graph.node(id) {
            Node::Constant(bits) => {
                let value = f64::from_bits(bits);
                let p = if value < 0.0 { Precedence::Unary } else { Precedence::Atom };
                (literal(value), p)
            }
            Node::Variable(input, index) => (input_name(input, index), Precedence::Atom),
            Node::Add(a, b) | Node::Sub(a, b) => {
                let op = if matches!(graph.node(id), Node::Add(..)) { "+" } else { "-" };
                let left = expression(graph, a, names, Precedence::Sum).0;
                // The right operand of + or - keeps its own grouping.
                let right = expression(graph, b, names, Precedence::Product).0;
                (format!("{left} {op} {right}"), Precedence::Sum)
            }
            Node::Mul(a, b) => {
                let left = expression(graph, a, names, Precedence::Product).0;
                let right = expression(graph, b, names, Precedence::Unary).0;
                (format!("{left} * {right}"), Precedence::Product)
            }
            Node::Neg(a) => {
                let inner = expression(graph, a, names, Precedence::Atom).0;
                (format!("-{inner}"), Precedence::Unary)
            }
            // Sin and Cos are always named by their sin_cos statement.
            Node::Sin(a) | Node::Cos(a) => {
                let inner = expression(graph, a, names, Precedence::Sum).0;
                let part = if matches!(graph.node(id), Node::Sin(_)) { 0 } else { 1 };
                (format!("::robodyn::__private::sin_cos({inner}).{part}"), Precedence::Atom)
            }
        }
    };
    if precedence < context {
        (format!("({text})"), Precedence::Atom)
    } else {
        (text, precedence)
    }
}
