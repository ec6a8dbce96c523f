//! The robot format's YAML machinery, for other file formats built on it
//! (the `robodyn analyze` scenario files): a positioned node tree, number
//! expressions with unit suffixes, and a [`Reader`] that reads fields with
//! the robot loader's rules and messages.
//!
//! Robot files are read with exactly this code; nothing here changes how a
//! robot file loads.
//!
//! ```
//! use robodyn_core::loader::yaml::{self, Dim, Reader};
//!
//! let text = "speed: 0.27\nwhere: {xyz: [\"500 mm\", 0, 0.5]}\n";
//! let root = yaml::parse(text, "scenario.yaml").unwrap();
//! let r = Reader::new("scenario.yaml");
//! let f = r.fields(&root, "", &["speed", "where"]).unwrap();
//! let speed = r.number(r.required(&f, "speed").unwrap(), "speed", Dim::Plain).unwrap();
//! let pose = r.pose(f.get("where").unwrap(), "where").unwrap();
//! assert_eq!((speed, pose.xyz), (0.27, [0.5, 0.0, 0.5]));
//!
//! let bad = yaml::parse("speed: 3 mm\n", "scenario.yaml").unwrap();
//! let f = r.fields(&bad, "", &["speed"]).unwrap();
//! let e = r.number(f.get("speed").unwrap(), "speed", Dim::Plain).unwrap_err();
//! assert_eq!(e.to_string(),
//!     "scenario.yaml:1:8: speed takes no unit suffix (it is in SI units), found `mm` in \"3 mm\"");
//! ```
//!
//! - [`parse`]: text to a [`Node`] tree (line and column on every node),
//!   with the loader's limits (size, nesting, alias expansion), YAML 1.2
//!   core schema for null and booleans, every other plain scalar kept as
//!   text ([`Kind::Plain`]);
//! - [`eval`]: a number expression (`pi/2`, `"130 mm"`, `(1 + 2) cm`) of a
//!   [`Dim`], in SI units;
//! - [`Reader`]: the document's root ([`Reader::document`]: an empty file
//!   rejected), checked mappings ([`Reader::fields`], [`Fields`]: unknown
//!   and duplicate keys rejected, with "did you mean"), required keys,
//!   keywords, non-empty lists, numbers, 3-vectors, poses, links (mass,
//!   com, inertia);
//! - [`joint_dim`]: whether a joint value is an angle or a length;
//!   [`joint_value_error`]: one too large to move from;
//! - [`found`], [`num`], [`quote`]: how messages describe a node, print a
//!   number and quote user text.

pub use super::expr::{eval, Dim, ExprError, MAX_DEPTH as MAX_EXPR_DEPTH, MAX_LEN as MAX_EXPR_LEN};
pub use super::message::{num, quote};
pub use super::node::{Kind, Node};
pub use super::reader::{found, Fields, Reader};
pub use super::schema::{
    first_joint_value_error, fixed_angle_error, joint_dim, joint_value_error, MAX_JOINT_VALUE,
};

use super::{too_large, LoadError, MAX_FILE_BYTES};

/// Parses YAML text into its document's root node (`Kind::Null` for an
/// empty document); errors name the file `file`. At most
/// [`MAX_FILE_BYTES`] of text.
pub fn parse(text: &str, file: &str) -> Result<Node, LoadError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(LoadError::nowhere(file, too_large(text.len())));
    }
    super::node::parse(text, file)
}
