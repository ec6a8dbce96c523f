//! Writes `OUT_DIR/ROBOT.rs` for each benchmarked robot: the code
//! `robodyn generate robots/ROBOT.yaml` writes (a unit struct implementing
//! `robodyn::Dynamics<N, S>`), then the articulated-body algorithm that
//! codegen traces but does not emit, as an `impl` of this crate's
//! `ArticulatedBodies<N, S>` ([`robodyn_codegen::alternatives_impl`]).

use std::path::{Path, PathBuf};

/// The robots of `robots/`, as `src/lib.rs` includes them.
const ROBOTS: [&str; 3] = ["puma560", "panda_mdh", "chain12"];

fn main() {
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let robots = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../robots");
    for name in ROBOTS {
        let path = robots.join(format!("{name}.yaml"));
        println!("cargo:rerun-if-changed={}", path.display());
        // Named as the repository names it, in the doc comments.
        let source = format!("robots/{name}.yaml");
        let robot = robodyn_codegen::load(&path, &source).unwrap_or_else(|e| panic!("{e}"));
        let generated = robodyn_codegen::GeneratedRobot::new(&robot, &source)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let type_name = robodyn_codegen::type_name(&robot.name);
        let alternatives = robodyn_codegen::alternatives_impl(
            &robot,
            &source,
            "crate::ArticulatedBodies",
            &type_name,
        );
        let code = format!(
            "{}\n{}",
            generated.file().unwrap_or_else(|e| panic!("{name}: {e}")),
            robodyn_codegen::format_code(&alternatives).unwrap_or_else(|e| panic!("{name}: {e}"))
        );
        let file = out.join(format!("{name}.rs"));
        std::fs::write(&file, code).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    }
}
