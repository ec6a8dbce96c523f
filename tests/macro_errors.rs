//! Compile errors of `#[robot_dynamics]` (trybuild): each one is spanned on
//! the path literal and carries the loader's `file:line:col: message` (or,
//! for a robot with no forward dynamics, the file and the joint), except a
//! struct the generated impls cannot name (`S`), spanned on its name.
//!
//! trybuild compiles each case in a project of its own,
//! `<target>/tests/trybuild/robodyn-cli/`, which is that build's
//! CARGO_MANIFEST_DIR, and so the base of the macro's relative paths. The
//! cases name their robot files as this package sees them
//! (`tests/ui/NAME.yaml`, `.urdf`); the test puts copies at the same place in
//! trybuild's project first, wherever the target directory is
//! (CARGO_TARGET_DIR or not). Were trybuild's project elsewhere, the cases
//! would report "cannot read file" instead of the expected line and column,
//! and the test would fail.

use std::path::{Path, PathBuf};
use std::process::Command;

/// trybuild's project directory: the target directory as `cargo metadata`
/// reports it (as trybuild itself finds it), then `tests/trybuild/<crate>`.
fn trybuild_project_dir() -> PathBuf {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let output = Command::new(cargo)
        .args(["metadata", "--no-deps", "--format-version=1"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(
        output.status.success(),
        "cargo metadata failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let metadata: serde_json::Value =
        serde_json::from_slice(&output.stdout).expect("cargo metadata prints JSON");
    let target = metadata["target_directory"].as_str().expect("a target_directory");
    Path::new(target).join("tests/trybuild").join(env!("CARGO_PKG_NAME"))
}

#[test]
fn macro_errors_point_at_the_path_and_the_file_position() {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/ui");
    let mirror = trybuild_project_dir().join("tests/ui");
    std::fs::create_dir_all(&mirror).unwrap_or_else(|e| panic!("{}: {e}", mirror.display()));
    let mut copied = 0;
    for entry in std::fs::read_dir(&source).expect("tests/ui/") {
        let path = entry.expect("a directory entry").path();
        if path.extension().is_some_and(|e| e == "yaml" || e == "urdf") {
            let to = mirror.join(path.file_name().expect("a file name"));
            std::fs::copy(&path, &to).unwrap_or_else(|e| panic!("{}: {e}", to.display()));
            copied += 1;
        }
    }
    assert_eq!(copied, 4, "the robot files of tests/ui/");
    let cases = trybuild::TestCases::new();
    cases.compile_fail("tests/ui/*.rs");
}
