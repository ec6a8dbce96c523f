//! `#[robot_dynamics("...", crate = "path")]`: the generated code names the
//! runtime crate by the given path. `crate::runtime` below re-exports
//! `robodyn` but has a `Dynamics` trait of its own, so `Puma560` implements
//! it, and the test compiles, only if the macro used the path.

// A renamed dependency, as far as paths go: `my_robodyn` is in the extern
// prelude like a crate renamed in Cargo.toml.
extern crate robodyn as my_robodyn;

use robodyn::nalgebra::{SMatrix, SVector};
use robodyn::NewtonEuler;
use robodyn_testkit::{assert_close, robot as robot_file, Rng};

/// The runtime reached through a path of the user's.
mod runtime {
    use super::{SMatrix, SVector};
    pub use robodyn::*;

    /// Not `robodyn::Dynamics`: shadows the one the glob brings in.
    pub trait Dynamics<const N: usize, S: Real = f64> {
        fn inverse_dynamics(
            &self,
            q: &SVector<S, N>,
            qd: &SVector<S, N>,
            qdd: &SVector<S, N>,
        ) -> SVector<S, N>;
        fn mass_matrix(&self, q: &SVector<S, N>) -> SMatrix<S, N, N>;
        fn coriolis(&self, q: &SVector<S, N>, qd: &SVector<S, N>) -> SVector<S, N>;
        fn gravity(&self, q: &SVector<S, N>) -> SVector<S, N>;
        fn friction(&self, qd: &SVector<S, N>) -> SVector<S, N>;
        fn forward_dynamics(
            &self,
            q: &SVector<S, N>,
            qd: &SVector<S, N>,
            tau: &SVector<S, N>,
        ) -> SVector<S, N>;
        fn mass_matrix_inverse(&self, q: &SVector<S, N>) -> SMatrix<S, N, N>;
        fn inverse_dynamics_derivatives(
            &self,
            q: &SVector<S, N>,
            qd: &SVector<S, N>,
            qdd: &SVector<S, N>,
        ) -> (SMatrix<S, N, N>, SMatrix<S, N, N>);
    }
}

#[robodyn::robot_dynamics("robots/puma560.yaml", crate = "crate::runtime")]
struct Puma560;

#[robodyn::robot_dynamics("robots/puma560.yaml", crate = "my_robodyn")]
struct Puma560Renamed;

/// All five functions through `runtime::Dynamics` only, against the
/// generic solver.
fn assert_matches_generic<T: runtime::Dynamics<6>>(robot: &T, what: &str) {
    use robodyn::Dynamics as _;
    let generic = NewtonEuler::<6>::new(&robot_file("puma560")).expect("joint count");
    let mut rng = Rng::new(0x0c4a_7e00);
    for _ in 0..100 {
        let q = rng.vector::<6>(std::f64::consts::PI);
        let qd = rng.vector::<6>(3.0);
        let qdd = rng.vector::<6>(10.0);
        let (tau, expected) =
            (robot.inverse_dynamics(&q, &qd, &qdd), generic.inverse_dynamics(&q, &qd, &qdd));
        assert_close(&tau, &expected, 1e-12, what);
        assert_close(&robot.mass_matrix(&q), &generic.mass_matrix(&q), 1e-12, what);
        assert_close(&robot.coriolis(&q, &qd), &generic.coriolis(&q, &qd), 1e-12, what);
        assert_close(&robot.gravity(&q), &generic.gravity(&q), 1e-12, what);
        assert_close(&robot.friction(&qd), &generic.friction(&qd), 1e-12, what);
        let tau = generic.inverse_dynamics(&q, &qd, &qdd);
        assert_close(&robot.forward_dynamics(&q, &qd, &tau), &qdd, 1e-9, what);
        assert_close(&robot.mass_matrix_inverse(&q), &generic.mass_matrix_inverse(&q), 1e-9, what);
        let (by_q, by_qd) = robot.inverse_dynamics_derivatives(&q, &qd, &qdd);
        let (generic_q, generic_qd) = generic.inverse_dynamics_derivatives(&q, &qd, &qdd);
        assert_close(&by_q, &generic_q, 1e-12, what);
        assert_close(&by_qd, &generic_qd, 1e-12, what);
    }
}

#[test]
fn generated_code_uses_the_given_crate_path() {
    assert_matches_generic(&Puma560, "crate = \"crate::runtime\"");
}

#[test]
fn a_plain_crate_name_is_an_extern_crate() {
    use robodyn::Dynamics;
    // `::my_robodyn::Dynamics` is `robodyn::Dynamics`.
    fn implements<T: Dynamics<6>>(_: &T) {}
    implements(&Puma560Renamed);
    let generic = NewtonEuler::<6>::new(&robot_file("puma560")).expect("joint count");
    let q = SVector::<f64, 6>::from_fn(|i, _| 0.3 * i as f64 - 0.7);
    assert_close(
        &Puma560Renamed.gravity(&q),
        &generic.gravity(&q),
        1e-12,
        "crate = \"my_robodyn\"",
    );
}
