//! Test only (publish = false): the code `build.rs` generated for random
//! robots nobody has seen, module `unseenK` with the unit struct `UnseenK`
//! for the robot file `unseenK.yaml` in [`ROBOT_DIR`].
//!
//! A package of its own so that building the command line does not
//! generate test code; `tests/matches_generic.rs` holds the test.

/// Where `build.rs` wrote the robot files.
pub const ROBOT_DIR: &str = env!("OUT_DIR");

include!(concat!(env!("OUT_DIR"), "/unseen_robots.rs"));
