//! # robodyn-testkit
//!
//! What robodyn's tests and benchmarks share, in one place (a workspace
//! crate, `publish = false`, a dev-dependency only):
//!
//! - [`Rng`]: the one deterministic random-number generator (xorshift64), so
//!   every run sees the same inputs and a failure reproduces;
//! - [`close`] and [`assert_close`]: the one closeness rule (below);
//! - random physically valid models: [`Rng::inertia`], [`Rng::link`],
//!   [`Rng::payload`], [`Rng::joints`] (robodyn values) and
//!   [`Rng::robot_yaml`] (a robot file's text);
//! - [`BUNDLED_ROBOTS`] and [`with_bundled_robots!`]: the robots of
//!   `robots/`, from `robots/bundled.rs`, the list the command line uses too;
//! - the data paths: [`workspace_dir`], [`robot_path`], [`robot`],
//!   [`shared_dir`];
//! - [`elbow_down_start`]: the elbow-down inverse-kinematics solution the
//!   path tests and the analysis benchmark start from.
//!
//! ## The closeness rule
//!
//! Two values `a` and `b` (numbers, or vectors and matrices of the same
//! shape) are close to a tolerance `tol` when every entry of both is finite
//! and
//!
//! ```text
//! max |a_i - b_i|  <=  tol * max(1, max |a_i|, max |b_i|)
//! ```
//!
//! the maxima over all entries: an absolute tolerance for values up to 1, a
//! relative one (to the larger of the two values' largest entries) beyond.
//! A test that needs each entry held to its own size compares entry by entry.
//!
//! ## Where tests find data
//!
//! Tests read the repository's own copies: the robot files in `robots/` and
//! the reference data in `tests/data/`, found from this crate's
//! `CARGO_MANIFEST_DIR` ([`workspace_dir`]), never through an absolute path.
//! The project's shared reference set is read only to check that those
//! copies are unchanged, from `../shared` beside the checkout (as CI lays it
//! out); [`shared_dir`] panics when it is missing, so that check fails
//! instead of passing without comparing anything.

mod close;
mod kinematics;
mod paths;
mod random;
mod rng;

pub use close::{assert_close, close, Entries};
pub use kinematics::{check_tool_kinematics_by_differences, elbow_down_start, numeric_jacobian};
pub use paths::{robot, robot_path, shared_dir, workspace_dir};
pub use random::{principal_moments, rotated_inertia};
pub use rng::Rng;

include!("../../robots/bundled.rs");

/// One robot of `robots/`, as `robots/bundled.rs` lists it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BundledRobot {
    /// The robot file's `name:`.
    pub name: &'static str,
    /// The name of its generated dynamics type.
    pub type_name: &'static str,
    /// Its joint count.
    pub dof: usize,
    /// Its path from the repository root.
    pub file: &'static str,
}

macro_rules! bundled_robots {
    ($($name:ident => $type:ident, $dof:literal, $file:literal;)*) => {
        /// Every robot of `robots/` (`robots/bundled.rs`), in its order.
        pub const BUNDLED_ROBOTS: &[BundledRobot] = &[$(BundledRobot {
            name: stringify!($name),
            type_name: stringify!($type),
            dof: $dof,
            file: $file,
        }),*];
    };
}

with_bundled_robots!(bundled_robots);
