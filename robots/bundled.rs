// The robots bundled with robodyn: every robot file of `robots/`, one list
// for the command line (which compiles each one with `#[robot_dynamics]`) and
// the tests (`robodyn-testkit` re-exports the macro). Both `include!` this
// file; `robodyn-testkit`'s tests check that the list and the files agree.
//
// `with_bundled_robots!(callback)` calls the macro `callback` once with
//
//     name => Type, dof, "robots/name.yaml";
//
// per robot: `name` is the robot file's `name:` (an identifier, so
// `stringify!(name)` gives the string), `Type` a name for its generated
// dynamics, `dof` its joint count and the last its path from the repository
// root (`#[robot_dynamics]` resolves it against CARGO_MANIFEST_DIR).

/// Calls `$callback! { name => Type, dof, "robots/name.yaml"; ... }` with
/// every robot of `robots/` (see `robots/bundled.rs`).
#[macro_export]
macro_rules! with_bundled_robots {
    ($callback:ident) => {
        $callback! {
            planar2 => Planar2, 2, "robots/planar2.yaml";
            seed_arm3 => SeedArm3, 3, "robots/seed_arm3.yaml";
            seed_arm => SeedArm, 6, "robots/seed_arm.yaml";
            puma560 => Puma560, 6, "robots/puma560.yaml";
            ur5 => Ur5, 6, "robots/ur5.yaml";
            panda_mdh => PandaMdh, 7, "robots/panda_mdh.yaml";
            chain12 => Chain12, 12, "robots/chain12.yaml";
        }
    };
}
