//! The generic solver against closed-form textbook dynamics and against
//! itself in the other D-H convention.

use robodyn_core::body::build_bodies;
use robodyn_core::model::{Convention, Inertia, Joint, Link, Pose};
use robodyn_core::nalgebra::{SMatrix, SVector};
use robodyn_core::{BodyModel, Dynamics, NewtonEuler};
use robodyn_testkit::{close, Rng};

/// Spong, Hutchinson & Vidyasagar, *Robot Modeling and Control*, §7.4.1:
/// the two-link planar elbow arm, gravity along -y of the base frame.
struct Planar {
    l1: f64,
    lc1: f64,
    lc2: f64,
    m1: f64,
    m2: f64,
    i1: f64,
    i2: f64,
    l2: f64,
    g: f64,
}

impl Planar {
    fn solver(&self) -> NewtonEuler<2> {
        let rod = |m: f64, l: f64, lc: f64, izz: f64| Joint {
            a: l,
            link: Link {
                mass: m,
                // frame i sits at the far end of link i (standard D-H)
                com: [-(l - lc), 0.0, 0.0],
                inertia: Inertia { zz: izz, yy: izz, ..Inertia::default() },
            },
            ..Joint::default()
        };
        let joints =
            [rod(self.m1, self.l1, self.lc1, self.i1), rod(self.m2, self.l2, self.lc2, self.i2)];
        let mut bodies = [BodyModel::EMPTY; 2];
        build_bodies(Convention::Standard, &joints, &Pose::IDENTITY, &Link::default(), &mut bodies);
        NewtonEuler::from_bodies(bodies, [0.0, -self.g, 0.0])
    }

    fn mass(&self, q2: f64) -> SMatrix<f64, 2, 2> {
        let c2 = q2.cos();
        let m11 = self.m1 * self.lc1.powi(2)
            + self.m2 * (self.l1.powi(2) + self.lc2.powi(2) + 2.0 * self.l1 * self.lc2 * c2)
            + self.i1
            + self.i2;
        let m12 = self.m2 * (self.lc2.powi(2) + self.l1 * self.lc2 * c2) + self.i2;
        let m22 = self.m2 * self.lc2.powi(2) + self.i2;
        SMatrix::<f64, 2, 2>::new(m11, m12, m12, m22)
    }

    fn coriolis(&self, q2: f64, qd: [f64; 2]) -> SVector<f64, 2> {
        let h = -self.m2 * self.l1 * self.lc2 * q2.sin();
        SVector::<f64, 2>::new(h * qd[1] * qd[1] + 2.0 * h * qd[0] * qd[1], -h * qd[0] * qd[0])
    }

    fn gravity(&self, q: [f64; 2]) -> SVector<f64, 2> {
        let c1 = q[0].cos();
        let c12 = (q[0] + q[1]).cos();
        SVector::<f64, 2>::new(
            (self.m1 * self.lc1 + self.m2 * self.l1) * self.g * c1
                + self.m2 * self.lc2 * self.g * c12,
            self.m2 * self.lc2 * self.g * c12,
        )
    }
}

#[test]
fn planar_two_link_matches_spong() {
    let arm = Planar {
        l1: 0.7,
        l2: 0.5,
        lc1: 0.3,
        lc2: 0.2,
        m1: 2.5,
        m2: 1.3,
        i1: 0.11,
        i2: 0.04,
        g: 9.81,
    };
    let solver = arm.solver();
    let mut rng = Rng::new(0x2545_f491_4f6c_dd1d);
    let mut next = move || rng.uniform(-3.0, 3.0);
    for _ in 0..200 {
        let q = SVector::<f64, 2>::new(next(), next());
        let qd = SVector::<f64, 2>::new(next(), next());
        let qdd = SVector::<f64, 2>::new(next(), next());
        let m = solver.mass_matrix(&q);
        let v = solver.coriolis(&q, &qd);
        let g = solver.gravity(&q);
        let tau = solver.inverse_dynamics(&q, &qd, &qdd);
        let m_ref = arm.mass(q[1]);
        let v_ref = arm.coriolis(q[1], [qd[0], qd[1]]);
        let g_ref = arm.gravity([q[0], q[1]]);
        for i in 0..2 {
            for j in 0..2 {
                assert!(close(&m[(i, j)], &m_ref[(i, j)], 1e-12), "M {m} vs {m_ref}");
            }
            assert!(close(&v[i], &v_ref[i], 1e-12), "V {v} vs {v_ref}");
            assert!(close(&g[i], &g_ref[i], 1e-12), "G {g} vs {g_ref}");
        }
        let tau_ref = m_ref * qdd + v_ref + g_ref;
        for i in 0..2 {
            assert!(close(&tau[i], &tau_ref[i], 1e-12), "tau {tau} vs {tau_ref}");
        }
    }
}
