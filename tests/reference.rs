//! Third-party reference dynamics (Robotics Toolbox for Python 1.5.0 and
//! Pinocchio 4.1.0, `tests/data/reference/`, copied from `shared/reference/`)
//! through the generic solver and the generated code, and the copies against
//! the shared set (the forward-dynamics and derivative files too, which the
//! tests here do not read yet).

use robodyn::nalgebra::{SMatrix, SVector};
use robodyn::{Dynamics, NewtonEuler};
use robodyn_testkit::{assert_close, robot, shared_dir};
use serde_json::Value;

#[robodyn::robot_dynamics("robots/puma560.yaml")]
struct Puma560;

#[robodyn::robot_dynamics("robots/panda_mdh.yaml")]
struct PandaMdh;

fn reference(name: &str) -> Value {
    let path = format!("{}/tests/data/reference/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn vector<const N: usize>(value: &Value) -> SVector<f64, N> {
    let entries = value.as_array().expect("array");
    assert_eq!(entries.len(), N);
    SVector::from_fn(|i, _| entries[i].as_f64().expect("number"))
}

fn matrix<const N: usize>(value: &Value) -> SMatrix<f64, N, N> {
    let rows = value.as_array().expect("rows");
    assert_eq!(rows.len(), N);
    SMatrix::from_fn(|i, j| rows[i][j].as_f64().expect("number"))
}

/// `V` in the reference files is `V_rigid + friction`; `tau = M qdd + V + G`.
fn check<const N: usize>(name: &str, dynamics: &dyn Dynamics<N>, what: &str) {
    let data = reference(name);
    assert_eq!(data["payload_included"], Value::Bool(false));
    let states = data["states"].as_array().expect("states");
    assert_eq!(states.len(), 20);
    for (index, state) in states.iter().enumerate() {
        let (q, qd, qdd) =
            (vector::<N>(&state["q"]), vector::<N>(&state["qd"]), vector::<N>(&state["qdd"]));
        let context = |quantity: &str| format!("{name} {what} state {index}: {quantity}");
        assert_close(
            &dynamics.inverse_dynamics(&q, &qd, &qdd),
            &vector(&state["tau"]),
            1e-9,
            &context("tau"),
        );
        assert_close(&dynamics.mass_matrix(&q), &matrix(&state["M"]), 1e-9, &context("M"));
        assert_close(
            &dynamics.coriolis(&q, &qd),
            &vector(&state["V_rigid"]),
            1e-9,
            &context("V_rigid"),
        );
        assert_close(&dynamics.gravity(&q), &vector(&state["G"]), 1e-9, &context("G"));
        assert_close(
            &dynamics.friction(&qd),
            &vector(&state["friction"]),
            1e-9,
            &context("friction"),
        );
        assert_close(
            &(dynamics.coriolis(&q, &qd) + dynamics.friction(&qd)),
            &vector(&state["V"]),
            1e-9,
            &context("V"),
        );
    }
}

#[test]
fn puma560_generic_matches_reference() {
    check::<6>("puma560", &NewtonEuler::<6>::new(&robot("puma560")).expect("6 joints"), "generic");
}

#[test]
fn puma560_generated_matches_reference() {
    check::<6>("puma560", &Puma560, "generated");
}

#[test]
fn panda_generic_matches_reference() {
    check::<7>(
        "panda_mdh",
        &NewtonEuler::<7>::new(&robot("panda_mdh")).expect("7 joints"),
        "generic",
    );
}

#[test]
fn panda_generated_matches_reference() {
    check::<7>("panda_mdh", &PandaMdh, "generated");
}

/// The copies here are the project's shared reference set, unchanged:
/// every file of `tests/data/reference/` byte for byte, none missing from
/// either side, and the robot files in `robots/` the reference robots
/// (comments aside). Fails when `../shared` is missing.
#[test]
fn reference_copies_match_shared() {
    let shared = shared_dir().join("reference");
    let copies = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/reference");
    let names = |dir: &std::path::Path| -> std::collections::BTreeSet<String> {
        std::fs::read_dir(dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|entry| {
                entry.expect("a directory entry").file_name().into_string().expect("UTF-8")
            })
            .filter(|name| !name.ends_with(".yaml"))
            // robodyn's own tool-kinematics reference, not a copy (see
            // tests/reference_kinematics.rs)
            .filter(|name| name != "kinematics")
            .collect()
    };
    let copied = names(&copies);
    assert_eq!(
        copied,
        names(&shared),
        "tests/data/reference/ and shared/reference/ list different files"
    );
    for name in [
        "README.md",
        "puma560.json",
        "panda_mdh.json",
        "puma560.forward_and_derivatives.json",
        "panda_mdh.forward_and_derivatives.json",
    ] {
        assert!(copied.contains(name), "tests/data/reference/{name} is missing");
    }
    for name in &copied {
        let read = |path: std::path::PathBuf| {
            std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        };
        assert!(
            read(copies.join(name)) == read(shared.join(name)),
            "tests/data/reference/{name} differs from shared/reference/{name}"
        );
    }
    for name in ["puma560", "panda_mdh"] {
        let path = shared.join(format!("{name}.yaml"));
        let yaml = robodyn::Robot::from_yaml_file(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(yaml, robot(name), "robots/{name}.yaml differs from shared/reference");
    }
}
