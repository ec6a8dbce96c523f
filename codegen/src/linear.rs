//! Sums as linear combinations: a pass over a finished trace.
//!
//! While a trace is built, a sum only sees its two operands, so like terms
//! that meet in a larger sum (`k1 x + (y + k2 x)`) are not collected. This
//! pass rebuilds the graph with every maximal tree of single-use sums,
//! differences, negations and constant multiples flattened into one linear
//! combination `c + Σ kᵢ tᵢ`: equal terms collected, constants folded,
//! `k cos² + k sin² = k`, a factor common to several single-use products
//! taken out (`a x + a y = a (x + y)`), terms with the same coefficient
//! summed before one multiplication (`k x + k y = k (x + y)`), then summed
//! as a balanced tree. Shared subexpressions are never flattened (that would
//! repeat their additions), and a rebuilt graph is kept only when it has
//! fewer operations than the one it came from.

use crate::expr::{Graph, Node, NodeId};
use crate::usage::{Usage, NO_USER};
use robodyn_core::scalar::snap_unit;
use std::collections::{BTreeMap, HashMap, HashSet};

/// An old node not built yet.
const UNSET: NodeId = NodeId::MAX;

/// At most this many rebuilds (each is kept only if it saves operations).
const MAX_PASSES: usize = 4;

/// The graph for `outputs`, rebuilt with normalised sums while that saves
/// operations.
pub fn optimize(graph: Graph, outputs: Vec<NodeId>) -> (Graph, Vec<NodeId>) {
    let mut best_cost = cost(&graph, &outputs);
    let mut best = (graph, outputs);
    for _ in 0..MAX_PASSES {
        let candidate = Rebuild::run(&best.0, &best.1);
        let candidate_cost = cost(&candidate.0, &candidate.1);
        if candidate_cost >= best_cost {
            break;
        }
        best_cost = candidate_cost;
        best = candidate;
    }
    best
}

/// Additions and multiplications that `outputs` need.
pub fn cost(graph: &Graph, outputs: &[NodeId]) -> usize {
    let usage = Usage::of(graph, outputs);
    graph
        .nodes()
        .iter()
        .zip(&usage.reachable)
        .filter(|(node, &reachable)| {
            reachable
                && matches!(node, Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Div(..))
        })
        .count()
}

/// Whether a node is a sum, difference, negation or constant multiple.
fn is_linear(graph: &Graph, id: NodeId) -> bool {
    match graph.node(id) {
        Node::Add(..) | Node::Sub(..) | Node::Neg(_) => true,
        Node::Mul(a, b) => graph.constant_value(a).is_some() || graph.constant_value(b).is_some(),
        _ => false,
    }
}

/// One term of a linear combination.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Term {
    /// a node of the new graph
    Atom(NodeId),
    /// the product of two nodes of the new graph, not built yet (the old
    /// graph's product was used by this sum alone)
    Product(NodeId, NodeId),
}

/// `constant + Σ coefficient * term`.
#[derive(Clone, Debug, Default)]
struct Form {
    constant: f64,
    terms: Vec<(f64, Term)>,
}

/// Identity of a term's value: a product and a built node of the same
/// product are one term.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Key {
    Single(NodeId),
    Pair(NodeId, NodeId),
}

struct Rebuild<'a> {
    old: &'a Graph,
    /// old nodes collected by their only user (a linear node) instead of built
    inlined: Vec<bool>,
    /// old node -> new node
    map: Vec<NodeId>,
    new: Graph,
    /// the linear combination each rebuilt sum was made from
    forms: HashMap<NodeId, Form>,
    /// new sums used only by one single-use product (so they may be rebuilt)
    exclusive: HashSet<NodeId>,
}

impl Rebuild<'_> {
    fn run(old: &Graph, outputs: &[NodeId]) -> (Graph, Vec<NodeId>) {
        let usage = Usage::of(old, outputs);
        let n = old.nodes().len();
        let inlined: Vec<bool> = old
            .nodes()
            .iter()
            .enumerate()
            .map(|(id, node)| {
                let id = id as NodeId;
                let user = usage.user_of(id);
                usage.is_reachable(id)
                    && usage.use_count(id) == 1
                    && user != NO_USER
                    && is_linear(old, user)
                    && matches!(node, Node::Add(..) | Node::Sub(..) | Node::Neg(_) | Node::Mul(..))
            })
            .collect();
        let mut rebuild = Rebuild {
            old,
            inlined,
            map: Vec::with_capacity(n),
            new: Graph::default(),
            forms: HashMap::new(),
            exclusive: HashSet::new(),
        };
        // In id order, so that `map` holds every operand of the node built.
        for id in (0..n).map(|id| id as NodeId) {
            if !usage.is_reachable(id) || rebuild.is_inlined(id) {
                rebuild.map.push(UNSET);
                continue;
            }
            let before = rebuild.new.nodes().len();
            let built = rebuild.build(id);
            rebuild.map.push(built);
            // The operand of a product that only a sum uses.
            let user = usage.user_of(id);
            let fresh = built as usize >= before;
            if fresh && usage.use_count(id) == 1 && user != NO_USER && rebuild.is_inlined(user) {
                rebuild.exclusive.insert(built);
            } else {
                rebuild.exclusive.remove(&built);
            }
        }
        let outputs = outputs.iter().map(|&out| rebuild.get(out)).collect();
        (rebuild.new, outputs)
    }

    /// The new node of an old one built before ([`UNSET`] for one that was
    /// not, which is not a node of the new graph).
    fn get(&self, old: NodeId) -> NodeId {
        let id = self.map.get(old as usize).copied().unwrap_or(UNSET);
        debug_assert_ne!(id, UNSET, "operand {old} not built");
        id
    }

    /// Whether an old node is collected by its user instead of built.
    fn is_inlined(&self, old: NodeId) -> bool {
        self.inlined.get(old as usize).copied().unwrap_or(false)
    }

    fn build(&mut self, id: NodeId) -> NodeId {
        match self.old.node(id) {
            Node::Constant(bits) => self.new.constant(f64::from_bits(bits)),
            Node::Variable(input, index) => self.new.variable(input, index),
            Node::Sin(a) => self.new.sin_cos(self.get(a)).0,
            Node::Cos(a) => self.new.sin_cos(self.get(a)).1,
            Node::Sign(a) => self.new.sign(self.get(a)),
            Node::Div(a, b) => self.new.div(self.get(a), self.get(b)),
            Node::Mul(a, b) if !is_linear(self.old, id) => self.new.mul(self.get(a), self.get(b)),
            _ => {
                let mut form = Form::default();
                self.expand(id, 1.0, &mut form);
                self.realize(form)
            }
        }
    }

    /// Adds `coefficient * id` to `form`, `id` a linear node.
    fn expand(&mut self, id: NodeId, coefficient: f64, form: &mut Form) {
        match self.old.node(id) {
            Node::Add(a, b) => {
                self.operand(a, coefficient, form);
                self.operand(b, coefficient, form);
            }
            Node::Sub(a, b) => {
                self.operand(a, coefficient, form);
                self.operand(b, -coefficient, form);
            }
            Node::Neg(a) => self.operand(a, -coefficient, form),
            Node::Mul(a, b) => match (self.old.constant_value(a), self.old.constant_value(b)) {
                (Some(k), _) => self.operand(b, coefficient * k, form),
                (_, Some(k)) => self.operand(a, coefficient * k, form),
                _ => unreachable!("not a constant multiple"),
            },
            _ => unreachable!("not a linear node"),
        }
    }

    fn operand(&mut self, id: NodeId, coefficient: f64, form: &mut Form) {
        if let Some(value) = self.old.constant_value(id) {
            form.constant += coefficient * value;
        } else if !self.is_inlined(id) {
            form.terms.push((coefficient, Term::Atom(self.get(id))));
        } else if is_linear(self.old, id) {
            self.expand(id, coefficient, form);
        } else if let Node::Mul(a, b) = self.old.node(id) {
            form.terms.push((coefficient, Term::Product(self.get(a), self.get(b))));
        }
    }

    /// `(k, x)` with `k * x = term`, `x` free of negations and constant factors
    /// where it is a node; constants come back as `(value, None)`.
    fn normal(&self, coefficient: f64, term: Term) -> (f64, Option<Term>) {
        match term {
            Term::Atom(id) => match self.new.node(id) {
                Node::Neg(x) => self.normal(-coefficient, Term::Atom(x)),
                Node::Constant(bits) => (coefficient * f64::from_bits(bits), None),
                _ => (coefficient, Some(term)),
            },
            Term::Product(a, b) => {
                if let Some(k) = self.new.constant_value(a) {
                    return self.normal(coefficient * k, Term::Atom(b));
                }
                if let Some(k) = self.new.constant_value(b) {
                    return self.normal(coefficient * k, Term::Atom(a));
                }
                match (self.new.node(a), self.new.node(b)) {
                    (Node::Neg(x), _) => self.normal(-coefficient, Term::Product(x, b)),
                    (_, Node::Neg(y)) => self.normal(-coefficient, Term::Product(a, y)),
                    _ => (coefficient, Some(Term::Product(a.min(b), a.max(b)))),
                }
            }
        }
    }

    fn key(&self, term: Term) -> Key {
        match term {
            Term::Product(a, b) => Key::Pair(a.min(b), a.max(b)),
            Term::Atom(id) => match self.new.node(id) {
                Node::Mul(a, b)
                    if self.new.constant_value(a).is_none()
                        && self.new.constant_value(b).is_none() =>
                {
                    Key::Pair(a.min(b), a.max(b))
                }
                _ => Key::Single(id),
            },
        }
    }

    /// The two factors of a product term.
    fn factors(&self, term: Term) -> Option<(NodeId, NodeId)> {
        match term {
            Term::Product(a, b) => Some((a, b)),
            Term::Atom(id) => match self.new.node(id) {
                Node::Mul(a, b)
                    if self.new.constant_value(a).is_none()
                        && self.new.constant_value(b).is_none() =>
                {
                    Some((a, b))
                }
                _ => None,
            },
        }
    }

    /// Negations and constants taken out of the terms, equal terms collected.
    fn normalise(&self, form: Form) -> Form {
        let mut constant = form.constant;
        let mut terms = Vec::with_capacity(form.terms.len());
        for (coefficient, term) in form.terms {
            match self.normal(coefficient, term) {
                (value, None) => constant += value,
                (k, Some(t)) => terms.push((k, t)),
            }
        }
        // A scaled node `k x` is written `(c k) x` when `x` is also another term.
        let mut bases: BTreeMap<Key, usize> = BTreeMap::new();
        let scaled: Vec<Option<(f64, NodeId)>> = terms
            .iter()
            .map(|&(_, term)| match term {
                Term::Atom(id) => {
                    let (k, x) = self.new.scaled_parts(id);
                    (x != id).then_some((k, x))
                }
                Term::Product(..) => None,
            })
            .collect();
        for (&(_, term), scaled) in terms.iter().zip(&scaled) {
            let key = match scaled {
                Some((_, x)) => self.key(Term::Atom(*x)),
                None => self.key(term),
            };
            *bases.entry(key).or_default() += 1;
        }
        for (entry, scaled) in terms.iter_mut().zip(&scaled) {
            if let Some((k, x)) = *scaled {
                if bases.get(&self.key(Term::Atom(x))).is_some_and(|&count| count >= 2) {
                    if let (c, Some(t)) = self.normal(entry.0 * k, Term::Atom(x)) {
                        *entry = (c, t);
                    }
                }
            }
        }
        // Collect equal terms, keeping the first occurrence's place; a built
        // node wins over an unbuilt product.
        let mut index: BTreeMap<Key, usize> = BTreeMap::new();
        let mut collected: Vec<(f64, Term)> = Vec::with_capacity(terms.len());
        for (coefficient, term) in terms {
            let key = self.key(term);
            match index.get(&key).and_then(|&i| collected.get_mut(i)) {
                Some(entry) => {
                    entry.0 += coefficient;
                    if matches!(term, Term::Atom(_)) {
                        entry.1 = term;
                    }
                }
                None => {
                    index.insert(key, collected.len());
                    collected.push((coefficient, term));
                }
            }
        }
        collected.retain_mut(|(coefficient, _)| {
            *coefficient = snap_unit(*coefficient);
            *coefficient != 0.0
        });
        Form { constant, terms: collected }
    }

    /// `k cos² + k sin² = k` for the cosine and sine of one angle, and
    /// `a cos² + b sin² = a + (b - a) sin²` (or the same with `cos²` kept,
    /// when only that square is a built node).
    fn pythagoras(&mut self, form: &mut Form) {
        let square = |graph: &Graph, term: Term| {
            let (a, b) = match term {
                Term::Product(a, b) => (a, b),
                Term::Atom(id) => match graph.node(id) {
                    Node::Mul(a, b) => (a, b),
                    _ => return None,
                },
            };
            match (a == b, graph.node(a)) {
                (true, Node::Sin(p)) => Some((true, p)),
                (true, Node::Cos(p)) => Some((false, p)),
                _ => None,
            }
        };
        let mut i = 0;
        while let Some(&(k, term)) = form.terms.get(i) {
            let Some((sine, angle)) = square(&self.new, term) else {
                i += 1;
                continue;
            };
            let partner = form
                .terms
                .iter()
                .enumerate()
                .find(|&(_, &(_, other))| square(&self.new, other) == Some((!sine, angle)));
            let Some((j, &(kj, other))) = partner else {
                i += 1;
                continue;
            };
            if k == kj {
                form.constant += k;
                form.terms.remove(i.max(j));
                form.terms.remove(i.min(j));
                continue;
            }
            // Keep the sine's square unless only the cosine's is built.
            let (ks, sine_term, kc, cosine_term) =
                if sine { (k, term, kj, other) } else { (kj, other, k, term) };
            let (keep, k_keep, k_dropped) =
                if matches!(cosine_term, Term::Atom(_)) && !matches!(sine_term, Term::Atom(_)) {
                    (cosine_term, kc, ks)
                } else {
                    (sine_term, ks, kc)
                };
            form.constant += k_dropped;
            let (low, high) = (i.min(j), i.max(j));
            form.terms.remove(high);
            form.terms.remove(low);
            let coefficient = snap_unit(k_keep - k_dropped);
            if coefficient != 0.0 {
                form.terms.insert(low, (coefficient, keep));
            }
            i = low + 1;
        }
    }

    /// Builds `form` in the new graph.
    fn realize(&mut self, form: Form) -> NodeId {
        let mut form = self.normalise(form);
        self.cross_cancel(&mut form);
        self.pythagoras(&mut form);
        self.factor_out(&mut form);
        let form = self.normalise(form);
        let recorded = form.clone();
        let id = self.sum_of(form);
        self.forms.insert(id, recorded);
        id
    }

    /// `form` summed: terms with the same coefficient added before one
    /// multiplication, then all in a balanced tree.
    fn sum_of(&mut self, form: Form) -> NodeId {
        // Terms grouped by the magnitude of their coefficient.
        let mut groups: BTreeMap<u64, Vec<(bool, NodeId)>> = BTreeMap::new();
        for (coefficient, term) in form.terms {
            let id = match term {
                Term::Atom(id) => id,
                Term::Product(a, b) => self.new.mul(a, b),
            };
            groups.entry(coefficient.abs().to_bits()).or_default().push((coefficient < 0.0, id));
        }
        let mut pieces = Vec::new();
        for (bits, group) in groups {
            let magnitude = f64::from_bits(bits);
            if magnitude == 1.0 {
                pieces.extend(group);
            } else {
                let (negative, sum) = self.balanced_sum(group);
                let k = self.new.constant(magnitude);
                let product = self.new.mul(sum, k);
                pieces.push(self.signed(negative, product));
            }
        }
        if pieces.is_empty() {
            return self.new.constant(form.constant);
        }
        let (negative, sum) = self.balanced_sum(pieces);
        let constant = self.new.constant(form.constant);
        if negative {
            self.new.sub(constant, sum)
        } else {
            self.new.add(sum, constant)
        }
    }

    /// `(negative, x)` for `±id`, `x` not a negation.
    fn signed(&self, negative: bool, id: NodeId) -> (bool, NodeId) {
        match self.new.node(id) {
            Node::Neg(x) => self.signed(!negative, x),
            _ => (negative, id),
        }
    }

    /// The sum of signed nodes as `(negative, x)`: pairwise, in order of
    /// node id, negative only when every piece is.
    fn balanced_sum(&mut self, mut pieces: Vec<(bool, NodeId)>) -> (bool, NodeId) {
        pieces.sort_by_key(|&(negative, id)| (id, negative));
        while pieces.len() > 1 {
            let mut next = Vec::with_capacity(pieces.len().div_ceil(2));
            for pair in pieces.chunks(2) {
                next.push(match *pair {
                    [(false, a), (false, b)] => {
                        let sum = self.new.add(a, b);
                        self.signed(false, sum)
                    }
                    [(true, a), (true, b)] => {
                        let sum = self.new.add(a, b);
                        self.signed(true, sum)
                    }
                    [(false, a), (true, b)] | [(true, b), (false, a)] => {
                        let difference = self.new.sub(a, b);
                        self.signed(false, difference)
                    }
                    [single] => single,
                    _ => unreachable!(),
                });
            }
            // A negative piece left over pairs with a positive one next time.
            pieces = next;
        }
        // Callers never pass an empty list; an empty sum is zero all the same.
        match pieces.first() {
            Some(&piece) => piece,
            None => (false, self.new.constant(0.0)),
        }
    }

    /// In `form`, the terms of the products `f (.. + d g X ..)` and
    /// `h (.. + e f X ..)` (`X` a common factor or nothing), whose sums
    /// `f` and `h` multiply and nothing else uses, cancel when the
    /// coefficients do (`s (a - k c) + c (b + k s) = s a + c b`), and
    /// `s (.. + k s X ..) + c (.. + k c X ..)` leaves `k X` for the sine and
    /// cosine of one angle.
    fn cross_cancel(&mut self, form: &mut Form) {
        // (term index, its coefficient, outer factor, sum)
        let candidates = |this: &Self, form: &Form| {
            let mut found = Vec::new();
            for (i, &(k, term)) in form.terms.iter().enumerate() {
                if let Term::Product(a, b) = term {
                    for (outer, sum) in [(a, b), (b, a)] {
                        if this.exclusive.contains(&sum) && this.forms.contains_key(&sum) {
                            found.push((i, k, outer, sum));
                        }
                    }
                }
            }
            found
        };
        // The terms of `sum` (a candidate's, so it has a form) that are
        // `d * factor * X`, as (index, d, X).
        let with_factor = |this: &Self, sum: NodeId, factor: NodeId| {
            let mut found = Vec::new();
            let terms = this.forms.get(&sum).into_iter().flat_map(|form| form.terms.iter());
            for (index, &(d, term)) in terms.enumerate() {
                match (term, this.factors(term)) {
                    (Term::Atom(id), _) if id == factor => found.push((index, d, None)),
                    (_, Some((a, b))) if a == factor => found.push((index, d, Some(b))),
                    (_, Some((a, b))) if b == factor => found.push((index, d, Some(a))),
                    _ => {}
                }
            }
            found
        };
        let close = |x: f64, y: f64| (x - y).abs() <= 8.0 * f64::EPSILON * x.abs().max(y.abs());
        'search: loop {
            let found = candidates(self, form);
            for &(i, ki, f, sum_i) in &found {
                for &(j, kj, h, sum_j) in &found {
                    if i == j || sum_i == sum_j {
                        continue;
                    }
                    let angle = |id: NodeId| match self.new.node(id) {
                        Node::Sin(p) => Some((true, p)),
                        Node::Cos(p) => Some((false, p)),
                        _ => None,
                    };
                    let sine_cosine = matches!(
                        (angle(f), angle(h)),
                        (Some((true, p)), Some((false, q))) if p == q
                    );
                    // f sum_i + h sum_j with sum_i ∋ d h X, sum_j ∋ e f X: cancel.
                    // f sum_i + h sum_j with sum_i ∋ d f X, sum_j ∋ e h X, f = sin,
                    // h = cos of one angle, ki d = kj e: leaves ki d X.
                    let mut hit = None;
                    'pairs: for (first, second, pythagorean) in [(h, f, false), (f, h, true)] {
                        if pythagorean && !sine_cosine {
                            continue;
                        }
                        for (ti, d, x) in with_factor(self, sum_i, first) {
                            for (tj, e, y) in with_factor(self, sum_j, second) {
                                let matched = x == y
                                    && if pythagorean {
                                        close(ki * d, kj * e)
                                    } else {
                                        close(ki * d, -(kj * e))
                                    };
                                if matched {
                                    hit = Some((ti, tj, pythagorean.then_some((ki * d, x))));
                                    break 'pairs;
                                }
                            }
                        }
                    }
                    let Some((ti, tj, left)) = hit else {
                        continue;
                    };
                    // Candidates' sums have forms.
                    let (Some(form_i), Some(form_j)) =
                        (self.forms.get(&sum_i), self.forms.get(&sum_j))
                    else {
                        continue;
                    };
                    let (mut form_i, mut form_j) = (form_i.clone(), form_j.clone());
                    form_i.terms.remove(ti);
                    form_j.terms.remove(tj);
                    let new_i = self.realize_exclusive(form_i);
                    let new_j = self.realize_exclusive(form_j);
                    for (index, outer, sum) in [(i, f, new_i), (j, h, new_j)] {
                        if let Some(term) = form.terms.get_mut(index) {
                            term.1 = Term::Product(outer, sum);
                        }
                    }
                    match left {
                        Some((k, None)) => form.constant += k,
                        Some((k, Some(x))) => form.terms.push((k, Term::Atom(x))),
                        None => {}
                    }
                    *form = self.normalise(std::mem::take(form));
                    continue 'search;
                }
            }
            return;
        }
    }

    /// [`realize`](Self::realize) for the operand of one product: the sum
    /// may be rebuilt again if it is a new node.
    fn realize_exclusive(&mut self, form: Form) -> NodeId {
        let before = self.new.nodes().len();
        let id = self.realize(form);
        if id as usize >= before {
            self.exclusive.insert(id);
        }
        id
    }

    /// Takes a factor common to several single-use products out of them:
    /// `a x + a y = a (x + y)`.
    fn factor_out(&mut self, form: &mut Form) {
        loop {
            let mut counts: BTreeMap<NodeId, usize> = BTreeMap::new();
            for &(_, term) in &form.terms {
                if let Term::Product(a, b) = term {
                    *counts.entry(a).or_default() += 1;
                    if b != a {
                        *counts.entry(b).or_default() += 1;
                    }
                }
            }
            // The most frequent factor, the lowest id among equals.
            let Some((factor, count)) =
                counts.into_iter().fold(None, |best: Option<(NodeId, usize)>, (id, count)| {
                    match best {
                        Some((_, c)) if c >= count => best,
                        _ => Some((id, count)),
                    }
                })
            else {
                return;
            };
            if count < 2 {
                return;
            }
            let mut inner = Form::default();
            form.terms.retain(|&(coefficient, term)| match term {
                Term::Product(a, b) if a == factor || b == factor => {
                    let other = if a == factor { b } else { a };
                    inner.terms.push((coefficient, Term::Atom(other)));
                    false
                }
                _ => true,
            });
            let sum = self.realize(inner);
            let product = self.new.mul(factor, sum);
            form.terms.push((1.0, Term::Atom(product)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::{trace, Input, Sym};
    use robodyn_core::Scalar;

    fn evaluate(graph: &Graph, outputs: &[NodeId]) -> Vec<f64> {
        graph.evaluate(outputs, |input, i| match input {
            Input::Position => 0.3 + i as f64,
            Input::Velocity => -1.7 + 0.5 * i as f64,
            Input::Acceleration => 2.1 - i as f64,
            Input::Torque => 0.9 + i as f64,
        })
    }

    #[test]
    fn like_terms_apart_are_collected() {
        let (graph, outputs) = trace(|| {
            let x = Sym::variable(Input::Position, 0);
            let y = Sym::variable(Input::Position, 1);
            let z = Sym::variable(Input::Position, 2);
            let k = |v| Sym::constant(v);
            // 0.35 x + (y z + 0.75 x), and x + (c + x) - (y + 2)
            let a = x * k(0.35) + (y * z + x * k(0.75));
            let b = x + (k(3.0) + x) - (y + k(2.0));
            vec![a.0, b.0]
        });
        let before = cost(&graph, &outputs);
        let expected = evaluate(&graph, &outputs);
        let (optimized, new_outputs) = optimize(graph, outputs);
        // a: 1 product, 1 scaling, 1 sum; b: 1 scaling, 2 sums.
        assert_eq!(cost(&optimized, &new_outputs), 6);
        assert!(before > 6);
        for (got, want) in evaluate(&optimized, &new_outputs).iter().zip(&expected) {
            assert!((got - want).abs() <= 1e-14 * want.abs().max(1.0), "{got} vs {want}");
        }
    }

    #[test]
    fn rotated_terms_cancel() {
        let (graph, outputs) = trace(|| {
            let q = Sym::variable(Input::Position, 0);
            let x = Sym::variable(Input::Velocity, 0);
            let y = Sym::variable(Input::Velocity, 1);
            let (s, c) = q.sin_cos();
            let k = Sym::constant(9.81);
            let m = Sym::constant(0.25);
            // s (x - k c) + c (y + k s) = s x + c y, and
            // s (x + m s) + c (y + m c) = s x + c y + m
            let cancel = s * (x - k * c) + c * (y + k * s);
            let unit = s * (x + m * s) + c * (y + m * c);
            // a s² + b c² = b + (a - b) s²
            let squares = Sym::constant(2.0) * (s * s) + Sym::constant(5.0) * (c * c);
            vec![cancel.0, unit.0, squares.0]
        });
        let expected = evaluate(&graph, &outputs);
        let (optimized, new_outputs) = optimize(graph, outputs);
        // cancel: 2 products and a sum; unit: the same shared, one more sum;
        // squares: a square, a scaling, a sum.
        assert_eq!(cost(&optimized, &new_outputs), 7);
        for (got, want) in evaluate(&optimized, &new_outputs).iter().zip(&expected) {
            assert!((got - want).abs() <= 1e-14 * want.abs().max(1.0), "{got} vs {want}");
        }
    }

    #[test]
    fn shared_sums_are_not_repeated() {
        let (graph, outputs) = trace(|| {
            let v = |i| Sym::variable(Input::Position, i);
            let shared = v(0) + v(1) + v(2);
            vec![(shared + v(3)).0, (shared + v(4)).0, (shared * v(5)).0]
        });
        let before = cost(&graph, &outputs);
        let (optimized, new_outputs) = optimize(graph, outputs);
        assert!(cost(&optimized, &new_outputs) <= before);
    }
}
