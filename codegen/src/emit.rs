//! Traced graphs to flat Rust.
//!
//! Each function becomes straight-line `let` bindings: a node used more than
//! once (or a `sin_cos`) gets a name, a node used once is written inline
//! where it is used, with exactly the parentheses that keep the graph's
//! evaluation order (so the generated code rounds like the graph). Only
//! nodes that reach an output are written. The operations are counted as
//! they are written, so the counts are those of the emitted code.

use crate::expr::{Graph, Input, Node, NodeId};
use crate::stats::OpCounts;
use crate::usage::Usage;
use std::collections::BTreeSet;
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
    /// one expression per output entry; with [`Outputs::Bound`], a name or
    /// a constant
    pub outputs: Vec<String>,
    /// operations in the emitted code
    pub counts: OpCounts,
    /// the input variables the emitted code reads
    pub inputs: BTreeSet<(Input, usize)>,
}

/// How [`emit_body`] hands back the outputs.
#[derive(Clone, Copy, Debug)]
pub enum Outputs<'a> {
    /// as expressions, for the caller to place (each written once there)
    Inline,
    /// each operation bound by a `let` to the name at its index, where it
    /// is computed, for a caller that refers to entries more than once (a
    /// symmetric matrix); entries that are one node are bound once, to the
    /// first entry's name, and entries that are no operation (a constant)
    /// are handed back as written
    Bound(&'a [String]),
}

/// The number type an emitted function computes in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Number<'a> {
    /// `f64`: constants are literals
    F64,
    /// a type parameter `S: robodyn::Real` of the given name: constants are
    /// `S::constant(literal)` (so rounded once for `f32`), the sines and
    /// cosines `S::sin_cos_n`
    Generic(&'a str),
}

/// The parameter an input is read from: `q`, `qd` or `qdd`.
pub fn parameter_name(input: Input) -> &'static str {
    match input {
        Input::Position => "q",
        Input::Velocity => "qd",
        Input::Acceleration => "qdd",
        Input::Torque => "tau",
    }
}

/// Names for the input variables: `q0`, `qd0`, `qdd0`, ...
pub fn input_name(input: Input, index: usize) -> String {
    format!("{}{index}", parameter_name(input))
}

/// Emits the nodes that `outputs` need, in `number`, naming the `robodyn`
/// crate `runtime` (`::robodyn` unless renamed).
pub fn emit_body(
    graph: &Graph,
    outputs: &[NodeId],
    binding: Outputs<'_>,
    runtime: &str,
    number: Number<'_>,
) -> EmittedBody {
    let nodes = graph.nodes();
    // `uses` is adjusted below for the angles a `sin_cos_n` call reads.
    let Usage { reachable, mut uses, .. } = Usage::of(graph, outputs);
    let is_reachable = |id: NodeId| reachable.get(id as usize).copied().unwrap_or(false);
    let mut writer = Writer {
        graph,
        runtime,
        number,
        names: vec![None; nodes.len()],
        counts: OpCounts::default(),
        inputs: BTreeSet::new(),
    };
    let mut statements = Statements::default();
    let mut temporaries = 0usize;
    // The name each bound output node gets: its first entry's.
    let mut bound: Vec<Option<&str>> = vec![None; nodes.len()];
    if let Outputs::Bound(names) = binding {
        for (&out, name) in outputs.iter().zip(names).rev() {
            if let Some(slot) = bound.get_mut(out as usize) {
                *slot = Some(name);
            }
        }
    }
    let used = |node: Node| graph.find(node).is_some_and(is_reachable);
    // `(s, c)` for a `sin_cos` of `arg`, `_`-prefixed where unused.
    let trig_binding = |arg: NodeId| {
        let name = |node: Node, sine: bool| {
            format!("{}{}", if used(node) { "" } else { "_" }, trig_name(graph, sine, arg))
        };
        (name(Node::Sin(arg), true), name(Node::Cos(arg), false))
    };
    // The arguments whose sin_cos has been written.
    let mut angles_written = BTreeSet::new();

    // The joint angles whose sine or cosine the outputs need. When there are
    // several and each is a function of the inputs alone (`q_i` or
    // `q_i + offset`), one `sin_cos_n` call at the top computes them all:
    // its lanes share SIMD registers (`Real::sin_cos_n`).
    let mut angles: Vec<NodeId> = Vec::new();
    for (node, &reachable) in nodes.iter().zip(&reachable) {
        if let (true, Node::Sin(arg) | Node::Cos(arg)) = (reachable, *node) {
            if !angles.contains(&arg) {
                angles.push(arg);
            }
        }
    }
    if angles.len() >= 2 && angles.iter().all(|&a| inputs_only(graph, a)) {
        let (mut sines, mut cosines, mut arguments) = (Vec::new(), Vec::new(), Vec::new());
        for &arg in &angles {
            let (sine, cosine) = trig_binding(arg);
            // The argument is written inside the call; its sine and cosine no
            // longer use it, so it is not bound to a name for them.
            if let Some(uses) = uses.get_mut(arg as usize) {
                *uses -= u32::from(used(Node::Sin(arg))) + u32::from(used(Node::Cos(arg)));
            }
            sines.push(sine);
            cosines.push(cosine);
            arguments.push(writer.expression(arg, Precedence::Sum).0);
        }
        let function = match number {
            Number::F64 => format!("{runtime}::__private::sin_cos_n"),
            Number::Generic(scalar) => format!("{scalar}::sin_cos_n"),
        };
        let text = format!(
            "let ([{}], [{}]) = {function}([{}]);",
            sines.join(", "),
            cosines.join(", "),
            arguments.join(", ")
        );
        statements.push(sines.iter().chain(&cosines).cloned().collect(), text);
        writer.counts.trig += angles.len();
        angles_written.extend(angles);
    }

    let entries = nodes.iter().zip(&reachable).zip(&uses).zip(&bound).enumerate();
    for (id, (((&node, &reachable), &uses), &bound)) in entries {
        if !reachable {
            continue;
        }
        match node {
            Node::Constant(_) | Node::Variable(..) => {}
            Node::Sin(arg) | Node::Cos(arg) => {
                if angles_written.insert(arg) {
                    let (sine, cosine) = trig_binding(arg);
                    let argument = writer.expression(arg, Precedence::Sum).0;
                    let function = match number {
                        Number::F64 => format!("{runtime}::__private::sin_cos"),
                        Number::Generic(scalar) => format!("{scalar}::sin_cos"),
                    };
                    let text = format!("let ({sine}, {cosine}) = {function}({argument});");
                    statements.push(vec![sine, cosine], text);
                    writer.counts.trig += 1;
                }
            }
            Node::Add(..)
            | Node::Sub(..)
            | Node::Mul(..)
            | Node::Div(..)
            | Node::Neg(_)
            | Node::Sign(_) => {
                let name = match bound {
                    Some(name) => name.to_string(),
                    None if uses > 1 => {
                        temporaries += 1;
                        format!("x{}", temporaries - 1)
                    }
                    None => continue,
                };
                let value = writer.expression(id as NodeId, Precedence::Sum).0;
                statements.push(vec![name.clone()], format!("let {name} = {value};"));
                writer.name(id as NodeId, name);
            }
        }
    }

    // Bound outputs are named by now, except those that are no operation
    // (a constant, an input, a sine), which are written as they are.
    let outputs: Vec<String> =
        outputs.iter().map(|&out| writer.expression(out, Precedence::Sum).0).collect();
    EmittedBody {
        statements: statements.text(&outputs),
        outputs,
        counts: writer.counts,
        inputs: writer.inputs,
    }
}

/// The `let` statements of a body, each with the names it binds.
#[derive(Default)]
struct Statements(Vec<(Vec<String>, String)>);

/// Above this many statements, [`Statements::text`] groups them.
const GROUP_ABOVE: usize = 256;
/// Statements per group.
const GROUP: usize = 128;

impl Statements {
    fn push(&mut self, names: Vec<String>, text: String) {
        self.0.push((names, text));
    }

    /// The statements, one per line. Every `let` opens a scope that the
    /// next one nests in (in the debug information too), and rustc's
    /// debug-info pass recurses over that nesting: a function of thousands
    /// of bindings overflows its stack. So a long body is written in groups
    /// of [`GROUP`] statements, each a block that hands out, as one tuple,
    /// the names that later groups or the `outputs` read (`let (x0, x7) = {
    /// let x0 = ..; ..; (x0, x7) };`), which bounds the nesting at the number
    /// of groups plus [`GROUP`].
    fn text(&self, outputs: &[String]) -> String {
        let mut out = String::new();
        if self.0.len() <= GROUP_ABOVE {
            for (_, text) in &self.0 {
                let _ = writeln!(out, "{text}");
            }
            return out;
        }
        // The identifiers read after each group, last group first.
        let groups: Vec<&[(Vec<String>, String)]> = self.0.chunks(GROUP).collect();
        let mut read_later: BTreeSet<&str> = outputs.iter().flat_map(|o| identifiers(o)).collect();
        let mut exported: Vec<Vec<&str>> = Vec::with_capacity(groups.len());
        for group in groups.iter().rev() {
            let names = group.iter().flat_map(|(names, _)| names.iter().map(String::as_str));
            exported.push(names.filter(|name| read_later.contains(name)).collect());
            read_later.extend(group.iter().flat_map(|(_, text)| identifiers(text)));
        }
        for (group, names) in groups.iter().zip(exported.iter().rev()) {
            let tuple = format!("({},)", names.join(", "));
            let _ = writeln!(out, "let {tuple} = {{");
            for (_, text) in group.iter() {
                let _ = writeln!(out, "{text}");
            }
            let _ = writeln!(out, "{tuple}\n}};");
        }
        out
    }
}

/// The words of Rust code made of identifier characters.
fn identifiers(code: &str) -> impl Iterator<Item = &str> {
    code.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).filter(|w| !w.is_empty())
}

/// `s1`, `c1`: the name of the sine or cosine of `arg`, by [`angle_stem`].
fn trig_name(graph: &Graph, sine: bool, arg: NodeId) -> String {
    format!("{}{}", if sine { "s" } else { "c" }, angle_stem(graph, arg))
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
        Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => {
            inputs_only(graph, a) && inputs_only(graph, b)
        }
        Node::Neg(a) | Node::Sign(a) => inputs_only(graph, a),
        Node::Sin(_) | Node::Cos(_) => false,
    }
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

/// Writes expressions, counting the operations it writes and the inputs it
/// reads.
struct Writer<'a> {
    graph: &'a Graph,
    runtime: &'a str,
    number: Number<'a>,
    /// the `let` name of each node bound so far
    names: Vec<Option<String>>,
    counts: OpCounts,
    inputs: BTreeSet<(Input, usize)>,
}

impl Writer<'_> {
    /// Binds node `id` (a node of the graph, so in range) to `name`.
    fn name(&mut self, id: NodeId, name: String) {
        if let Some(slot) = self.names.get_mut(id as usize) {
            *slot = Some(name);
        }
    }

    /// `a + b` or `a - b` as `S::plus_product(a, x, y)` (`a + x y`) or
    /// `S::minus_product(a, x, y)` when `b` is a product `x y` written
    /// inline (a named product is computed once, for all its uses), or as
    /// `S::product_plus(x, y, b)` (`x y + b`) or `S::product_minus(x, y, b)`
    /// when `a` is one and `b` is a name, an input or a constant; generic
    /// code only. The operands are written in the order of `a + x y` (and of
    /// `x y + b`: `b` has no operation of its own to move), and where these
    /// do not fuse they are the two operations as written
    /// ([`Real::plus_product`]): the results are the same bit for bit, and
    /// the code the compiler makes of them is too.
    ///
    /// [`Real::plus_product`]: robodyn_core::Real::plus_product
    fn fused_product(
        &mut self,
        a: NodeId,
        b: NodeId,
        subtract: bool,
    ) -> Option<(String, Precedence)> {
        let Number::Generic(scalar) = self.number else {
            return None;
        };
        let (function, operands) = match (self.inline_product(b), self.inline_product(a)) {
            (Some((x, y)), _) => {
                (if subtract { "minus_product" } else { "plus_product" }, [a, x, y])
            }
            (None, Some((x, y))) if self.is_atom(b) => {
                (if subtract { "product_minus" } else { "product_plus" }, [x, y, b])
            }
            _ => return None,
        };
        self.counts.mul += 1;
        let [first, second, third] = operands.map(|id| self.expression(id, Precedence::Sum).0);
        Some((format!("{scalar}::{function}({first}, {second}, {third})"), Precedence::Atom))
    }

    /// Whether `id` is written without an operation: a name, an input, a
    /// constant, a sine or cosine.
    fn is_atom(&self, id: NodeId) -> bool {
        matches!(self.names.get(id as usize), Some(Some(_)))
            || matches!(
                self.graph.node(id),
                Node::Constant(_) | Node::Variable(..) | Node::Sin(_) | Node::Cos(_)
            )
    }

    /// The factors of `id` when it is a product written inline, not bound
    /// to a name.
    fn inline_product(&self, id: NodeId) -> Option<(NodeId, NodeId)> {
        if let Some(Some(_)) = self.names.get(id as usize) {
            return None;
        }
        match self.graph.node(id) {
            Node::Mul(x, y) => Some((x, y)),
            _ => None,
        }
    }

    /// The expression of `id` (inline unless named), parenthesised for a
    /// context that needs at least precedence `context`.
    fn expression(&mut self, id: NodeId, context: Precedence) -> (String, Precedence) {
        let (text, precedence) = if let Some(Some(name)) = self.names.get(id as usize) {
            (name.clone(), Precedence::Atom)
        } else {
            match self.graph.node(id) {
                Node::Constant(bits) => {
                    let value = f64::from_bits(bits);
                    match self.number {
                        Number::F64 => {
                            let p = if value < 0.0 { Precedence::Unary } else { Precedence::Atom };
                            (literal(value), p)
                        }
                        Number::Generic(scalar) => {
                            (format!("{scalar}::constant({})", literal(value)), Precedence::Atom)
                        }
                    }
                }
                Node::Variable(input, index) => {
                    self.inputs.insert((input, index));
                    (input_name(input, index), Precedence::Atom)
                }
                // Bound by their `sin_cos` statement, written before any use.
                Node::Sin(a) => (trig_name(self.graph, true, a), Precedence::Atom),
                Node::Cos(a) => (trig_name(self.graph, false, a), Precedence::Atom),
                Node::Add(a, b) | Node::Sub(a, b) => {
                    self.counts.add += 1;
                    let subtract = matches!(self.graph.node(id), Node::Sub(..));
                    if let Some(fused) = self.fused_product(a, b, subtract) {
                        fused
                    } else {
                        let op = if subtract { "-" } else { "+" };
                        let left = self.expression(a, Precedence::Sum).0;
                        // The right operand of + or - keeps its own grouping.
                        let right = self.expression(b, Precedence::Product).0;
                        (format!("{left} {op} {right}"), Precedence::Sum)
                    }
                }
                Node::Mul(a, b) => {
                    self.counts.mul += 1;
                    let left = self.expression(a, Precedence::Product).0;
                    let right = self.expression(b, Precedence::Unary).0;
                    (format!("{left} * {right}"), Precedence::Product)
                }
                Node::Div(a, b) => {
                    self.counts.div += 1;
                    let left = self.expression(a, Precedence::Product).0;
                    let right = self.expression(b, Precedence::Unary).0;
                    (format!("{left} / {right}"), Precedence::Product)
                }
                Node::Neg(a) => {
                    self.counts.neg += 1;
                    let inner = self.expression(a, Precedence::Atom).0;
                    (format!("-{inner}"), Precedence::Unary)
                }
                Node::Sign(a) => {
                    // One subtraction of the two comparisons' 0 or 1.
                    self.counts.add += 1;
                    match self.number {
                        Number::F64 => {
                            let inner = self.expression(a, Precedence::Sum).0;
                            (
                                format!("{}::__private::sign({inner})", self.runtime),
                                Precedence::Atom,
                            )
                        }
                        Number::Generic(_) => {
                            let inner = self.expression(a, Precedence::Atom).0;
                            (format!("{inner}.sign()"), Precedence::Atom)
                        }
                    }
                }
            }
        };
        if precedence < context {
            (format!("({text})"), Precedence::Atom)
        } else {
            (text, precedence)
        }
    }
}
