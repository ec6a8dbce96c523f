//! How the loader's messages say things: numbers, quoted user text, keys,
//! places in the file (`joints[2].link`), "did you mean", and the messages
//! for a rejected key, a bad number expression or an impossible inertia.
//!
//! Nothing here knows YAML: a loader for another format words its errors the
//! same way, and [`LoadError`](super::LoadError) puts `FILE:LINE:COL:` in
//! front.

use std::borrow::ToOwned;
use std::format;
use std::string::String;
use std::vec::Vec;

use super::expr::{self, Dim, ExprError};
use super::inertia::InertiaProblem;
use crate::model::Inertia;

/// Longest piece of user text quoted back in a message, in characters.
pub(crate) const QUOTE_MAX: usize = 40;

/// `path.key`, or `key` at the top level.
pub(crate) fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_owned()
    } else {
        format!("{path}.{key}")
    }
}

/// `joints[2].link` or `the top level`, for messages.
pub(crate) fn place(path: &str) -> String {
    if path.is_empty() {
        "the top level".to_owned()
    } else {
        path.to_owned()
    }
}

/// `in joints[2].link` or `at the top level`, for messages.
pub(crate) fn in_place(path: &str) -> String {
    if path.is_empty() {
        "at the top level".to_owned()
    } else {
        format!("in {path}")
    }
}

/// A number for a message: shortest round-trip form, never `NaN`/`inf`.
pub fn num(v: f64) -> String {
    if v.is_nan() {
        ".nan".to_owned()
    } else if v.is_infinite() {
        if v > 0.0 { ".inf" } else { "-.inf" }.to_owned()
    } else {
        format!("{}", crate::readable::Readable(v))
    }
}

/// `v` rounded to 6 significant digits, for differences (`short by 0.0075`).
pub(crate) fn num6(v: f64) -> String {
    let rounded = format!("{v:.5e}").parse::<f64>().unwrap_or(v);
    num(rounded)
}

/// User text quoted for a message, as every loader message quotes it:
/// `"..."` around the text with control characters, quotes and backslashes
/// escaped as Rust escapes them, cut after 40 characters (then `…`), so that
/// hostile text neither floods nor garbles the message.
///
/// ```
/// use robodyn_core::loader::yaml::quote;
/// assert_eq!(quote("a\tb"), r#""a\tb""#);
/// assert_eq!(quote(&"x".repeat(50)), format!("\"{}…\"", "x".repeat(40)));
/// ```
pub fn quote(s: &str) -> String {
    format!("\"{}\"", escape(s))
}

/// A key for a message, in backticks.
pub(crate) fn tick(s: &str) -> String {
    format!("`{}`", escape(s))
}

/// User text made printable: escaped, and cut after [`QUOTE_MAX`] characters.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i == QUOTE_MAX {
            out.push('…');
            break;
        }
        out.extend(c.escape_debug());
    }
    out
}

/// `` unknown key `k` in PATH; expected one of: a, b, c``, with a "did you
/// mean" when an allowed key is within two edits.
pub(crate) fn unknown_key(key: &str, path: &str, allowed: &[&str]) -> String {
    let mut msg = format!(
        "unknown key {} {}; expected one of: {}",
        tick(key),
        in_place(path),
        allowed.join(", ")
    );
    if let Some(best) = did_you_mean(key, allowed) {
        msg.push_str(&format!(" (did you mean `{best}`?)"));
    }
    msg
}

/// `` duplicate key `k` in PATH (first given at line N)``.
pub(crate) fn duplicate_key(key: &str, path: &str, first_line: usize) -> String {
    format!("duplicate key {} {} (first given at line {first_line})", tick(key), in_place(path))
}

/// `` PATH is missing the required key `k` ``.
pub(crate) fn missing_key(key: &str, path: &str) -> String {
    format!("{} is missing the required key `{key}`", place(path))
}

/// The allowed key closest to `key`, if it is within two edits (and not
/// all of it replaced).
fn did_you_mean<'a>(key: &str, allowed: &[&'a str]) -> Option<&'a str> {
    if key.len() > QUOTE_MAX {
        return None;
    }
    allowed
        .iter()
        .map(|a| (distance(key, a), *a))
        .filter(|(d, a)| *d <= 2 && *d < a.len())
        .min_by_key(|(d, _)| *d)
        .map(|(_, a)| a)
}

/// Levenshtein distance, for "did you mean".
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = Vec::with_capacity(b.len() + 1);
        cur.push(i + 1);
        for (j, cb) in b.iter().enumerate() {
            let sub = prev.get(j).copied().unwrap_or(0) + usize::from(ca != *cb);
            let del = prev.get(j + 1).copied().unwrap_or(0) + 1;
            let ins = cur.get(j).copied().unwrap_or(0) + 1;
            cur.push(sub.min(del).min(ins));
        }
        prev = cur;
    }
    prev.last().copied().unwrap_or(0)
}

/// Why the inertia `i` at `path` is not physically possible.
pub(crate) fn inertia_message(path: &str, i: &Inertia, p: InertiaProblem) -> String {
    match p {
        InertiaProblem::NotPsd { moments: [m0, m1, m2] } => format!(
            "{path} is not positive semi-definite: its principal moments are {}, {}, {} kg·m² \
             (all must be >= 0)",
            num6(m0),
            num6(m1),
            num6(m2)
        ),
        InertiaProblem::Triangle { which } => {
            let (name_a, name_b, name_c) = which.pick(["xx", "yy", "zz"]);
            let (a, b, c) = which.pick([i.xx, i.yy, i.zz]);
            format!(
                "{path} breaks the triangle inequality {} + {} >= {}: {} + {} < {} (short by {} kg·m²)",
                name_a,
                name_b,
                name_c,
                num(a),
                num(b),
                num(c),
                num6(c - (a + b))
            )
        }
        InertiaProblem::NoPrincipalMoments => format!(
            "{path}: its principal moments could not be computed from these entries, so it \
             cannot be checked as physically possible"
        ),
        InertiaProblem::PrincipalTriangle { moments, which } => {
            let [m0, m1, m2] = moments;
            let (a, b, c) = which.pick(moments);
            format!(
                "{path} breaks the triangle inequality of its principal moments \
                 ({}, {}, {} kg·m²): {} + {} < {} (short by {} kg·m²)",
                num6(m0),
                num6(m1),
                num6(m2),
                num6(a),
                num6(b),
                num6(c),
                num6(c - (a + b))
            )
        }
    }
}

/// Why the expression `s` at `path`, expected of dimension `dim`, was rejected.
pub(crate) fn expr_message(path: &str, s: &str, dim: Dim, e: ExprError) -> String {
    let q = quote(s);
    match e {
        ExprError::Syntax { at, what } => {
            format!("{path} must be {}; in {q}, expected {what} at character {at}", dim.expected())
        }
        ExprError::UnknownName(name) => {
            let units = match dim {
                Dim::Plain => String::new(),
                _ => format!(" and the unit suffixes {}", dim.units()),
            };
            format!("{path}: unknown name {} in {q} (expressions know `pi`{units})", tick(&name))
        }
        ExprError::WrongUnit { unit, unit_dim } => match dim {
            Dim::Plain => {
                format!("{path} takes no unit suffix (it is in SI units), found `{unit}` in {q}")
            }
            _ => format!(
                "{path} is {}: allowed units are {}, found `{unit}` ({}) in {q}",
                dim.describe(),
                dim.units(),
                unit_dim.describe()
            ),
        },
        ExprError::UnitNotAtEnd(unit) => {
            format!("{path}: the unit `{unit}` in {q} must come last, after the whole expression")
        }
        ExprError::DivisionByZero => {
            format!("{path} must be finite, found {q}, which divides by zero")
        }
        ExprError::NotFinite => format!("{path} must be finite, found {q}, which overflows"),
        ExprError::TooDeep => {
            format!("{path}: {q} nests parentheses or signs deeper than {}", expr::MAX_DEPTH)
        }
        ExprError::TooLong => {
            format!("{path}: the expression is longer than {} characters", expr::MAX_LEN)
        }
        ExprError::Empty => format!("{path} must be {}, found an empty string", dim.describe()),
    }
}
