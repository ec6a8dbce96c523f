//! `robots/planar2.yaml` against the textbook closed form written in its
//! header (Spong, Hutchinson & Vidyasagar, *Robot Modeling and Control*,
//! §7.4), through the generic solver and the generated code.

use robodyn::nalgebra::{Matrix2, Vector2};
use robodyn::{Dynamics, NewtonEuler};
use robodyn_testkit::{assert_close, robot, Rng};

#[robodyn::robot_dynamics("robots/planar2.yaml")]
struct Planar2;

/// `(M, V, G)` with the file's numbers substituted by hand.
fn closed_form(q: Vector2<f64>, qd: Vector2<f64>) -> (Matrix2<f64>, Vector2<f64>, Vector2<f64>) {
    let (s2, c2) = q[1].sin_cos();
    let d11 = 1.88 + 0.8 * c2;
    let d12 = 0.64 / 3.0 + 0.4 * c2;
    let d22 = 0.64 / 3.0;
    let h = -0.4 * s2;
    let v = Vector2::new(h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]), -h * qd[0] * qd[0]);
    let c12 = (q[0] + q[1]).cos();
    let g = Vector2::new(19.62 * q[0].cos() + 3.924 * c12, 3.924 * c12);
    (Matrix2::new(d11, d12, d12, d22), v, g)
}

#[test]
fn planar2_file_matches_spong() {
    let generic = NewtonEuler::<2>::new(&robot("planar2")).expect("2 joints");
    let mut rng = Rng::new(42);
    for _ in 0..500 {
        let (q, qd, qdd) = (rng.vector::<2>(3.2), rng.vector::<2>(3.0), rng.vector::<2>(8.0));
        let (m, v, g) = closed_form(q, qd);
        let tau = m * qdd + v + g;
        for (name, dynamics) in [("generic", &generic as &dyn Dynamics<2>), ("generated", &Planar2)]
        {
            assert_close(&dynamics.mass_matrix(&q), &m, 1e-12, name);
            assert_close(&dynamics.coriolis(&q, &qd), &v, 1e-12, name);
            assert_close(&dynamics.gravity(&q), &g, 1e-12, name);
            assert_close(&dynamics.inverse_dynamics(&q, &qd, &qdd), &tau, 1e-12, name);
        }
    }
}
