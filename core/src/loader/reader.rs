//! Typed reading of a positioned YAML [`Node`] tree, with no knowledge of
//! what the file describes: checked mappings (unknown, duplicate and
//! missing keys), strings, keywords, non-empty lists, numbers with units and
//! bounds, 3-vectors. Every error is a [`LoadError`] at the offending node,
//! naming the field by the `path` given (`joints[2].link.mass`).
//!
//! The robot format's own pieces (poses, links, inertias, joints) are read
//! by `schema.rs`, through the same [`Reader`].

use std::borrow::ToOwned;
use std::format;
use std::string::String;
use std::vec::Vec;

use super::expr::{self, Dim};
use super::message::{
    duplicate_key, escape, expr_message, in_place, join, missing_key, num, place, quote,
    unknown_key,
};
use super::node::{Kind, Node};
use super::LoadError;

pub(crate) type R<T> = Result<T, LoadError>;

/// Reads values out of a [`Node`] tree with the robot format's rules and
/// messages: checked mappings, numbers with units, vectors, poses, links.
/// Every error is a [`LoadError`] at the offending node, naming the field by
/// the `path` given (`joints[2].link.mass`).
#[derive(Clone, Copy, Debug)]
pub struct Reader<'a> {
    file: &'a str,
}

/// A mapping whose keys have been checked against the allowed set
/// ([`Reader::fields`]): string keys, none unknown, no duplicates.
#[derive(Clone, Debug)]
pub struct Fields<'n> {
    node: &'n Node,
    path: String,
    /// (key, key node, value node), file order, no duplicates
    entries: Vec<(&'n str, &'n Node, &'n Node)>,
}

impl<'n> Fields<'n> {
    /// The value of `key`, if given.
    pub fn get(&self, key: &str) -> Option<&'n Node> {
        self.entries.iter().find(|e| e.0 == key).map(|e| e.2)
    }

    /// The node of the key `key` itself (where it is written), if given.
    pub fn key_node(&self, key: &str) -> Option<&'n Node> {
        self.entries.iter().find(|e| e.0 == key).map(|e| e.1)
    }

    /// `path.key`
    pub fn path(&self, key: &str) -> String {
        join(&self.path, key)
    }

    /// The mapping node.
    pub fn node(&self) -> &'n Node {
        self.node
    }

    /// The keys given, in file order.
    pub fn keys(&self) -> impl Iterator<Item = &'n str> + '_ {
        self.entries.iter().map(|e| e.0)
    }
}

/// What a node is, for `found ...` in a message: `nothing (null)`, `` `true` ``,
/// a number as written, a quoted string, `a list of 3 items`, `a mapping`.
pub fn found(n: &Node) -> String {
    match &n.kind {
        Kind::Null => "nothing (null)".to_owned(),
        Kind::Bool(b) => format!("`{b}`"),
        Kind::Plain(s) if looks_numeric(s) => escape(s),
        Kind::Plain(s) | Kind::Str(s) => quote(s),
        Kind::Seq(v) if v.is_empty() => "an empty list".to_owned(),
        Kind::Seq(v) if v.len() == 1 => "a list of 1 item".to_owned(),
        Kind::Seq(v) => format!("a list of {} items", v.len()),
        Kind::Map(_) => "a mapping".to_owned(),
    }
}

/// `.nan`, `.inf`, `-.Inf`, ...: YAML's non-finite spellings.
fn non_finite_spelling(s: &str) -> bool {
    let t = s.strip_prefix(['-', '+']).unwrap_or(s);
    matches!(t, ".inf" | ".Inf" | ".INF") || matches!(s, ".nan" | ".NaN" | ".NAN")
}

/// A plain scalar that reads as a number (shown without quotes).
fn looks_numeric(s: &str) -> bool {
    non_finite_spelling(s) || radix_int(s).is_some() || expr::eval(s, Dim::Plain).is_ok()
}

/// YAML 1.2 core `0x1F` / `0o17` integers.
fn radix_int(s: &str) -> Option<f64> {
    let (digits, radix) = if let Some(d) = s.strip_prefix("0x") {
        (d, 16)
    } else if let Some(d) = s.strip_prefix("0o") {
        (d, 8)
    } else {
        return None;
    };
    if digits.is_empty() {
        return None;
    }
    digits
        .chars()
        .try_fold(0.0f64, |v, c| c.to_digit(radix).map(|d| v * f64::from(radix) + f64::from(d)))
}

/// `` `a` or `b` ``, `` `a`, `b` or `c` ``: the words a keyword may be.
fn alternatives<T>(choices: &[(&str, T)]) -> String {
    let mut out = String::new();
    for (i, (word, _)) in choices.iter().enumerate() {
        if i > 0 {
            out.push_str(if i + 1 == choices.len() { " or " } else { ", " });
        }
        out.push_str(&format!("`{word}`"));
    }
    out
}

impl<'a> Reader<'a> {
    /// A reader whose errors name the file `file`.
    pub fn new(file: &'a str) -> Self {
        Reader { file }
    }

    /// The file name errors carry.
    pub fn file(&self) -> &'a str {
        self.file
    }

    /// An error at node `n`.
    pub fn err(&self, n: &Node, message: String) -> LoadError {
        LoadError::at(self.file, n.line, n.column, message)
    }

    /// Checks that `n` is a mapping with string keys from `allowed`, no duplicates.
    pub fn fields<'n>(&self, n: &'n Node, path: &str, allowed: &[&str]) -> R<Fields<'n>> {
        let Kind::Map(map) = &n.kind else {
            return Err(self.err(
                n,
                format!("{} must be a mapping (key: value), found {}", place(path), found(n)),
            ));
        };
        let mut entries: Vec<(&'n str, &'n Node, &'n Node)> = Vec::with_capacity(map.len());
        for (k, v) in map {
            let Some(key) = k.text() else {
                return Err(self
                    .err(k, format!("keys {} must be names, found {}", in_place(path), found(k))));
            };
            // Unknown keys first: then `entries` holds at most `allowed.len()`
            // keys, and the duplicate search stays short.
            if !allowed.contains(&key) {
                return Err(self.err(k, unknown_key(key, path, allowed)));
            }
            if let Some(first) = entries.iter().find(|e| e.0 == key) {
                return Err(self.err(k, duplicate_key(key, path, first.1.line)));
            }
            entries.push((key, k, v));
        }
        Ok(Fields { node: n, path: path.to_owned(), entries })
    }

    /// The document's root as a checked mapping of the keys `allowed`
    /// ([`Reader::fields`] at the top level). An empty document is rejected
    /// at its start as `the file is empty: expected a mapping with NEEDS`,
    /// `needs` naming the keys a file must have (`` `name` and `joints` ``).
    pub fn document<'n>(&self, root: &'n Node, allowed: &[&str], needs: &str) -> R<Fields<'n>> {
        if root.kind == Kind::Null {
            return Err(
                self.err(root, format!("the file is empty: expected a mapping with {needs}"))
            );
        }
        self.fields(root, "", allowed)
    }

    /// The value of the required key `key`, or an error at the mapping.
    pub fn required<'n>(&self, f: &Fields<'n>, key: &str) -> R<&'n Node> {
        f.get(key).ok_or_else(|| self.err(f.node, missing_key(key, &f.path)))
    }

    /// A string (plain or quoted); `what` says what was expected.
    pub fn string<'n>(&self, n: &'n Node, path: &str, what: &str) -> R<&'n str> {
        n.text().ok_or_else(|| self.err(n, format!("{path} must be {what}, found {}", found(n))))
    }

    /// One of the words `choices` lists, as the value paired with it:
    /// `` PATH must be `a` or `b`, found ... `` otherwise.
    pub fn keyword<T: Copy>(&self, n: &Node, path: &str, choices: &[(&str, T)]) -> R<T> {
        let word = n.text();
        choices.iter().find(|(w, _)| Some(*w) == word).map(|(_, v)| *v).ok_or_else(|| {
            self.err(n, format!("{path} must be {}, found {}", alternatives(choices), found(n)))
        })
    }

    /// A list of at least one `item`; `example` shows how an item starts
    /// (`- a: ...`) for the message when `n` is no list.
    pub fn non_empty_list<'n>(
        &self,
        n: &'n Node,
        path: &str,
        item: &str,
        example: &str,
    ) -> R<&'n [Node]> {
        match &n.kind {
            Kind::Seq(items) if !items.is_empty() => Ok(items),
            Kind::Seq(_) => {
                Err(self
                    .err(n, format!("{path} must list at least one {item}, found an empty list")))
            }
            _ => Err(self.err(
                n,
                format!("{path} must be a list of {item}s (`{example}`), found {}", found(n)),
            )),
        }
    }

    /// A number or expression of dimension `dim`, in SI.
    pub fn number(&self, n: &Node, path: &str, dim: Dim) -> R<f64> {
        let s = match &n.kind {
            Kind::Plain(s) => {
                if non_finite_spelling(s) {
                    return Err(self.err(n, format!("{path} must be finite, found {s}")));
                }
                if let Some(v) = radix_int(s) {
                    return if v.is_finite() {
                        self.in_range(n, path, v, dim)
                    } else {
                        Err(self.err(
                            n,
                            format!("{path} must be finite, found {}, which overflows", found(n)),
                        ))
                    };
                }
                s
            }
            Kind::Str(s) => s,
            _ => {
                return Err(
                    self.err(n, format!("{path} must be {}, found {}", dim.expected(), found(n)))
                )
            }
        };
        let v = expr::eval(s, dim).map_err(|e| self.err(n, expr_message(path, s, dim, e)))?;
        self.in_range(n, path, v, dim)
    }

    /// `v` unless [`super::value_error`] refuses it (an angle unbounded
    /// there: the field that reads it bounds it tighter, `alpha`, `offset`,
    /// `rpy`, a path's joint values): an error at `n`.
    fn in_range(&self, n: &Node, path: &str, v: f64, dim: Dim) -> R<f64> {
        match super::value_error(v, dim.si(), dim != Dim::Angle) {
            Some(why) => Err(self.err(n, format!("{path} = {why}"))),
            None => Ok(v),
        }
    }

    /// The number under `key` in `f`, or `default` when the key is absent.
    pub fn opt_number(&self, f: &Fields, key: &str, dim: Dim, default: f64) -> R<f64> {
        match f.get(key) {
            Some(n) => self.number(n, &f.path(key), dim),
            None => Ok(default),
        }
    }

    /// A number that must be `>= 0` (`> 0` if `strict`).
    pub fn bounded(&self, n: &Node, path: &str, dim: Dim, strict: bool) -> R<f64> {
        let v = self.number(n, path, dim)?;
        // `-0.0 >= 0.0`, so a negative zero passes as zero.
        let ok = if strict { v > 0.0 } else { v >= 0.0 };
        if ok {
            Ok(v)
        } else {
            let op = if strict { ">" } else { ">=" };
            Err(self.err(n, format!("{path} must be {op} 0{}, found {}", dim.si(), num(v))))
        }
    }

    /// A list of 3 numbers of dimension `dim`; `what` describes them (`[x, y, z]`).
    pub fn vec3(&self, n: &Node, path: &str, dim: Dim, what: &str) -> R<[f64; 3]> {
        match &n.kind {
            Kind::Seq(items) if items.len() == 3 => {
                let mut out = [0.0; 3];
                for (i, (item, o)) in items.iter().zip(out.iter_mut()).enumerate() {
                    *o = self.number(item, &format!("{path}[{i}]"), dim)?;
                }
                Ok(out)
            }
            _ => Err(self
                .err(n, format!("{path} must be a list of 3 numbers {what}, found {}", found(n)))),
        }
    }
}
