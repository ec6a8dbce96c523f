//! Where tests find data (crate docs, "Where tests find data").

use std::path::{Path, PathBuf};

/// The repository root: the directory above this crate's.
pub fn workspace_dir() -> &'static Path {
    let testkit = Path::new(env!("CARGO_MANIFEST_DIR"));
    testkit.parent().expect("testkit/ has a parent directory")
}

/// `robots/NAME.yaml` in the repository.
pub fn robot_path(name: &str) -> PathBuf {
    workspace_dir().join("robots").join(format!("{name}.yaml"))
}

/// The robot file `robots/NAME.yaml`, loaded; panics with the loader's
/// `file:line:col: message`.
pub fn robot(name: &str) -> robodyn::Robot {
    robodyn::Robot::from_yaml_file(robot_path(name)).unwrap_or_else(|e| panic!("{e}"))
}

/// The project's shared reference material, `../shared` beside the
/// checkout. Panics, naming the path, when it is missing: a test that
/// compares against it must fail then, not pass having compared nothing.
pub fn shared_dir() -> PathBuf {
    let shared = workspace_dir().join("../shared");
    assert!(
        shared.is_dir(),
        "{} is missing: the shared reference material must sit beside the checkout \
         (as CI lays it out)",
        shared.display()
    );
    shared
}
