//! `robots/bundled.rs` lists exactly the robot files of `robots/`, each with
//! its name and joint count.

use robodyn_testkit::{robot, workspace_dir, BUNDLED_ROBOTS};
use std::collections::BTreeSet;

#[test]
fn the_list_is_the_robot_files() {
    let dir = workspace_dir().join("robots");
    let files: BTreeSet<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("a directory entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "yaml"))
        .map(|path| format!("robots/{}", path.file_name().and_then(|n| n.to_str()).expect("UTF-8")))
        .collect();
    let listed: BTreeSet<String> = BUNDLED_ROBOTS.iter().map(|b| b.file.to_string()).collect();
    assert_eq!(listed.len(), BUNDLED_ROBOTS.len(), "a file listed twice");
    assert_eq!(listed, files, "robots/bundled.rs and the files of robots/ differ");
    assert_eq!(BUNDLED_ROBOTS.len(), 7);
}

#[test]
fn each_entry_names_its_file_robot_and_joint_count() {
    let mut types = BTreeSet::new();
    for bundled in BUNDLED_ROBOTS {
        assert_eq!(bundled.file, format!("robots/{}.yaml", bundled.name));
        let loaded = robot(bundled.name);
        assert_eq!(loaded.name, bundled.name, "{}", bundled.file);
        assert_eq!(loaded.dof(), bundled.dof, "{}", bundled.file);
        assert!(types.insert(bundled.type_name), "type {} twice", bundled.type_name);
    }
}
