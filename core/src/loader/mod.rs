//! The YAML robot-file loader: [`Robot::from_yaml_file`] and
//! [`Robot::from_yaml_str`], for the format of `docs/robot-description.md`.
//!
//! Every rejection is a [`LoadError`] displayed as `FILE:LINE:COL: MESSAGE`,
//! where the position is that of the rejected value (for a missing key: the
//! mapping that lacks it; for an unknown, duplicate or misplaced key: the
//! key), and the message names the field as a user writes it
//! (`joints[2].link.mass`, 0-based index), what was expected and what was found.
//!
//! # Defaults
//!
//! Required: `name` and `joints` (a non-empty list); within a `link` or the
//! `payload`, `mass`; within a `motor`, `inertia`. Everything else is optional:
//!
//! | key | default |
//! |---|---|
//! | `description` | none |
//! | `convention` | `standard` |
//! | `gravity` | `[0, 0, -9.80665]` ([`STANDARD_GRAVITY`](crate::model::STANDARD_GRAVITY)) |
//! | `base`, `tool` | identity; within them `xyz` and `rpy` default to `[0, 0, 0]` |
//! | `joints[i].name` | `joint1`, `joint2`, ... (1-based) |
//! | `joints[i].type` | `revolute` |
//! | `a`, `alpha`, `d`, `theta`, `offset` | `0` |
//! | `limits` | no limits; each of `position`, `velocity`, `acceleration`, `effort` absent = unbounded |
//! | `friction` | none; `viscous`, `coulomb` default `0` |
//! | `motor` | none (`Joint::motor == None`); `gear_ratio` defaults to `1` |
//! | `link` | massless (all zero) |
//! | `link.com`, `payload.com` | `[0, 0, 0]` |
//! | `link.inertia`, `payload.inertia` | all zero; each of `xx yy zz xy xz yz` defaults to `0` |
//! | `payload` | none (massless) |
//!
//! A key given with no value (`mass:`, `~`, `null`) is rejected like a value
//! of the wrong type, never taken as "use the default".
//!
//! # Numbers and units
//!
//! A number is a YAML number (decimal, `2.0e-4`, and YAML 1.2's `0x1F`,
//! `0o17`) or a string expression, plain or quoted: decimal numbers, `pi`,
//! `+ - * /`, unary signs and parentheses, then one optional unit suffix that
//! applies to the whole expression: `pi/2`, `-90 deg`, `"130 mm"`,
//! `(1 + 2) cm`. Only lengths (`m cm mm`: `a`, `d`, `com`, `xyz`), angles
//! (`rad deg`: `alpha`, `theta`, `rpy`) and masses (`kg g`: `mass`) take a
//! suffix; `offset` and `limits.position` take the joint's dimension (angle
//! for a revolute joint, length for a prismatic one). Every other number
//! (gravity, inertia, friction, motor, velocity, acceleration and effort
//! limits) is in SI units and takes no suffix. Conversions divide (`130 mm`
//! is exactly `0.13`, `-45 deg` is exactly `-pi/4`). Nesting is limited to 32
//! levels and an expression to 1000 characters.
//!
//! # YAML
//!
//! One document; anchors, aliases and merge keys (`<<: *a`) work. Through an
//! alias, the path is where the alias is used, the position of the aliased
//! node itself is the alias and positions inside it are where the anchor
//! defines them. `null`/`~`/empty and `true`/`false` are YAML 1.2's; all
//! other plain scalars are text until a field reads them. Tags other than
//! `!!str`, `!!int`, `!!float`, `!!map`, `!!seq` are rejected. Limits
//! against hostile input: 8 MiB of text, nesting 32 deep, 200,000 values and
//! 32 MiB of scalar text counting alias copies (alias bombs stop there).

//! # Rejections
//!
//! From the format: unknown keys; missing required keys; no joints, or more
//! than [`MAX_JOINTS`](crate::model::MAX_JOINTS); a number
//! that is not finite (`.nan`, `1e999`, `"1/0"`, overflow), subnormal, or,
//! but for an angle, beyond ±1e9 in SI units
//! ([`MAX_MAGNITUDE`](crate::model::MAX_MAGNITUDE)); a unit of the wrong
//! dimension; negative mass; an inertia (a link's or the payload's) that is
//! not positive semi-definite or breaks a triangle inequality
//! (`xx + yy >= zz` and its rotations, then the same for the principal
//! moments, which matters only with off-diagonal terms), with a relative
//! tolerance of 1e-12 so that exactly degenerate bodies pass;
//! `limits.position` with lower > upper; `theta` on a revolute joint; a name
//! not matching `[a-z][a-z0-9_]*`.
//!
//! Added by this loader:
//! - a nonzero `d` on a prismatic joint (whose `d = q + offset`: the value would
//!   be silently ignored; `d: 0` is accepted);
//! - joint names must match `[a-z][a-z0-9_]*` too, and be unique;
//! - negative `motor.inertia`, `motor.gear_ratio` of 0, negative
//!   `friction.viscous` / `friction.coulomb`;
//! - `limits.velocity`, `acceleration`, `effort` that are not > 0;
//! - duplicate keys; values of the wrong type (a list for a number, ...); an
//!   empty file; YAML syntax errors (positioned by the YAML parser); a second
//!   YAML document; unsupported tags; a file that is not UTF-8 or beyond the
//!   limits above (a file too large has no position).
//!
//! The loader never panics.
//!
//! # Reuse
//!
//! The loader is in layers: `node.rs` parses YAML into a positioned node
//! tree; `reader.rs` reads that tree without knowing what it describes
//! (checked mappings, strings, keywords, lists, numbers with units);
//! `message.rs` words the messages (numbers, quoted text, keys, "did you
//! mean", bad expressions, impossible inertias) without knowing YAML, so a
//! loader for another format can word its errors alike; `schema.rs` is the
//! robot format on top of the reader. [`yaml`] makes the positioned node tree, the number expressions with
//! units and the field reader public, so that other YAML formats (the
//! command line's scenario files) read numbers and report errors exactly as
//! robot files do.

use core::fmt;
use std::borrow::ToOwned;
use std::format;
use std::path::Path;
use std::string::{String, ToString};
use std::vec::Vec;

use crate::model::Robot;

mod expr;
mod inertia;
mod message;
mod node;
mod reader;
mod schema;
pub mod urdf;
mod urdf_export;
pub mod yaml;

/// Largest file accepted, in bytes.
pub const MAX_FILE_BYTES: usize = 8 * 1024 * 1024;

/// A robot file that could not be loaded: where, and why.
///
/// `Display` is `FILE:LINE:COL: MESSAGE`, or `FILE: MESSAGE` when there is no
/// position (the file could not be read, or is too large).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LoadError {
    file: String,
    line: Option<usize>,
    column: Option<usize>,
    message: String,
}

impl LoadError {
    /// An error at a 1-based position; a 0 line or column (unknown) drops the position.
    pub fn at(file: &str, line: usize, column: usize, message: String) -> Self {
        if line == 0 || column == 0 {
            return Self::nowhere(file, message);
        }
        LoadError { file: file.to_owned(), line: Some(line), column: Some(column), message }
    }

    /// An error about the whole file (no position).
    pub fn nowhere(file: &str, message: String) -> Self {
        LoadError { file: file.to_owned(), line: None, column: None, message }
    }

    /// The file `file` could not be read: displayed `FILE: cannot read file: ERROR`.
    pub fn io(file: &str, error: &std::io::Error) -> Self {
        Self::nowhere(file, format!("cannot read file: {error}"))
    }

    /// The file name, as given to the loader.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// 1-based line of the offending value, if there is one.
    pub fn line(&self) -> Option<usize> {
        self.line
    }

    /// 1-based column (in characters) of the offending value, if there is one.
    pub fn column(&self) -> Option<usize> {
        self.column
    }

    /// What is wrong, without the file and position.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.column) {
            (Some(l), Some(c)) => write!(f, "{}:{l}:{c}: {}", self.file, self.message),
            _ => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for LoadError {}

impl Robot {
    /// Loads a robot file; errors name the file as `path` displays.
    pub fn from_yaml_file(path: impl AsRef<Path>) -> Result<Robot, LoadError> {
        let path = path.as_ref();
        let name = path.display().to_string();
        let text = read_text_file(path, &name)?;
        Self::from_yaml_str(&text, &name)
    }

    /// Loads a robot file of either format, chosen by the extension: `.urdf`
    /// (with default [`urdf::UrdfOptions`]) or `.yaml` / `.yml`.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Robot, LoadError> {
        let path = path.as_ref();
        match RobotFormat::of(path)? {
            RobotFormat::Urdf => Self::from_urdf_file(path),
            RobotFormat::Yaml => Self::from_yaml_file(path),
        }
    }

    /// Loads a robot from YAML text; errors name the file `name_for_errors`.
    pub fn from_yaml_str(text: &str, name_for_errors: &str) -> Result<Robot, LoadError> {
        if text.len() > MAX_FILE_BYTES {
            return Err(LoadError::nowhere(name_for_errors, too_large(text.len())));
        }
        let root = node::parse(text, name_for_errors)?;
        schema::robot(name_for_errors, &root)
    }
}

/// The two robot-file formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RobotFormat {
    /// `docs/robot-description.md`'s YAML (`.yaml`, `.yml`)
    Yaml,
    /// URDF (`.urdf`), read by [`urdf`]
    Urdf,
}

impl RobotFormat {
    /// The format of `path` by its extension (case-insensitive); an error
    /// naming the extension otherwise.
    pub fn of(path: &Path) -> Result<Self, LoadError> {
        let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
        match ext.as_deref() {
            Some("urdf") => Ok(RobotFormat::Urdf),
            Some("yaml" | "yml") => Ok(RobotFormat::Yaml),
            other => Err(LoadError::nowhere(
                &path.display().to_string(),
                match other {
                    Some(e) => format!(
                        "unknown robot file extension `.{e}`: expected .yaml, .yml (robodyn's format) or .urdf"
                    ),
                    None => "a robot file's name ends in .yaml, .yml or .urdf; this one has no extension"
                        .to_owned(),
                },
            )),
        }
    }
}

/// Why a finite `value` is no number for a robot or a scenario, as the rest
/// of a sentence that names the value first; `None` when it is one. For
/// both loaders and the scenario reader.
///
/// - Subnormal (not zero, below `f64::MIN_POSITIVE`, 2.2e-308): `f64` keeps
///   few digits there, and no product of it with a robot's other values is
///   meaningful (a mass of 1e-320 loads, then every mass matrix is
///   singular).
/// - With `bounded`, beyond ±[`MAX_MAGNITUDE`](crate::model::MAX_MAGNITUDE)
///   (`value` in SI units, `unit` its suffix in the message: `" kg"`, or
///   `""` where the field says it). Unbounded are the angles, which the
///   fields that read them bound tighter, and a URDF's `<limit>`, which is
///   only compared with.
pub fn value_error(value: f64, unit: &str, bounded: bool) -> Option<String> {
    use crate::model::MAX_MAGNITUDE;
    let readable = crate::readable::Readable(value);
    if value != 0.0 && value.abs() < f64::MIN_POSITIVE {
        return Some(format!(
            "{readable} is subnormal (below 2.2e-308, where f64 keeps few digits): write 0 or a \
             larger value"
        ));
    }
    (bounded && value.abs() > MAX_MAGNITUDE).then(|| {
        format!(
            "{readable}{unit} is beyond ±{MAX_MAGNITUDE:e}{unit}, the largest value a robot or \
             scenario file may give (in SI units; it keeps the dynamics' products of them inside \
             f32's range)"
        )
    })
}

fn too_large(len: usize) -> String {
    format!("the file is too large: {len} bytes (at most {MAX_FILE_BYTES})")
}

/// The text of the file at `path`, errors naming it `name`: at most
/// [`MAX_FILE_BYTES`], and UTF-8 (an invalid byte is an error at its line
/// and column). For any text format a loader reads.
pub fn read_text_file(path: &Path, name: &str) -> Result<String, LoadError> {
    let bytes = read_file(path, name)?;
    String::from_utf8(bytes).map_err(|e| {
        let bytes = e.as_bytes();
        let valid = bytes.get(..e.utf8_error().valid_up_to()).unwrap_or(&[]);
        // The prefix is valid UTF-8 by construction.
        let prefix = std::str::from_utf8(valid).unwrap_or("");
        let line = prefix.matches('\n').count() + 1;
        let column = prefix.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        LoadError::at(name, line, column, "the file is not valid UTF-8".to_owned())
    })
}

/// The file's bytes, or why they cannot be had (as a message).
fn read_file(path: &Path, name: &str) -> Result<Vec<u8>, LoadError> {
    use std::io::Read;
    let file = std::fs::File::open(path).map_err(|e| LoadError::io(name, &e))?;
    let mut bytes = Vec::new();
    // Read one byte past the limit to tell "at the limit" from "over it".
    file.take(MAX_FILE_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| LoadError::io(name, &e))?;
    if bytes.len() > MAX_FILE_BYTES {
        return Err(LoadError::nowhere(
            name,
            format!("the file is too large: more than {MAX_FILE_BYTES} bytes"),
        ));
    }
    Ok(bytes)
}
