//! The [`Dynamics`] trait and the generic run-time solver [`NewtonEuler`].

use crate::body::BodyModel;
use crate::crba::{self, CrbaWork};
use crate::dual::Dual;
use crate::forward_dynamics::{self, ForwardWork};
use crate::gravity::{self, GravityWork};
use crate::rnea::{self, RneaWork, Terms};
use crate::{Real, Scalar};
use nalgebra::{SMatrix, SVector};

/// The dynamics of an `N`-joint robot in state-space form,
/// `tau = M(q) qdd + V(q, qd) + G(q) + friction(qd)`, over the number type
/// `S` ([`Real`]: `f64` by default, `f32`, or SIMD lanes of several states,
/// [`crate::lanes`]).
///
/// Implemented by [`NewtonEuler`] (any robot, read at run time) and by the
/// code `#[robot_dynamics]` generates (one robot, specialised), both for
/// every `S`. `Dynamics<6>` is `Dynamics<6, f64>`. Joint values are rad,
/// rad/s, rad/s² (m, m/s, m/s² for prismatic joints); torques N·m (forces
/// N).
pub trait Dynamics<const N: usize, S: Real = f64> {
    /// M(q) qdd + V(q, qd) + G(q) + friction(qd)
    fn inverse_dynamics(
        &self,
        q: &SVector<S, N>,
        qd: &SVector<S, N>,
        qdd: &SVector<S, N>,
    ) -> SVector<S, N>;
    /// full symmetric mass matrix, reflected motor inertia included
    fn mass_matrix(&self, q: &SVector<S, N>) -> SMatrix<S, N, N>;
    /// Coriolis and centrifugal torques V(q, qd), no friction
    fn coriolis(&self, q: &SVector<S, N>, qd: &SVector<S, N>) -> SVector<S, N>;
    /// gravity torques G(q)
    fn gravity(&self, q: &SVector<S, N>) -> SVector<S, N>;
    /// viscous * qd + coulomb * sign(qd), sign(0) = 0
    fn friction(&self, qd: &SVector<S, N>) -> SVector<S, N>;
    /// `qdd = M(q)^-1 (tau - V(q, qd) - G(q) - friction(qd))`: the joint
    /// accelerations torques `tau` produce (reflected motor inertia in `M`;
    /// [`crate::forward_dynamics`]). `M` must be positive definite.
    fn forward_dynamics(
        &self,
        q: &SVector<S, N>,
        qd: &SVector<S, N>,
        tau: &SVector<S, N>,
    ) -> SVector<S, N>;
    /// `M(q)^-1`, full and symmetric.
    fn mass_matrix_inverse(&self, q: &SVector<S, N>) -> SMatrix<S, N, N>;
    /// `(d tau / d q, d tau / d qd)` of [`Dynamics::inverse_dynamics`],
    /// entry `(i, j)` the derivative of `tau_i` by `q_j` (by `qd_j`).
    /// Friction adds `viscous` on the diagonal of `d tau / d qd`; the
    /// derivative of `sign(qd)` is taken as 0. (`d tau / d qdd` is `M(q)`.)
    fn inverse_dynamics_derivatives(
        &self,
        q: &SVector<S, N>,
        qd: &SVector<S, N>,
        qdd: &SVector<S, N>,
    ) -> (SMatrix<S, N, N>, SMatrix<S, N, N>);
}

/// A robot file with another number of joints than the solver was built for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DofMismatch {
    /// joints the solver was built for (`N`)
    pub expected: usize,
    /// joints in the robot
    pub found: usize,
}

impl core::fmt::Display for DofMismatch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "the robot has {} joints but the solver was built for {}",
            self.found, self.expected
        )
    }
}

#[cfg(feature = "std")]
impl std::error::Error for DofMismatch {}

/// The generic solver: recursive Newton–Euler ([`rnea::rnea`]) and the
/// composite-rigid-body algorithm ([`crba::mass_matrix`]) over `f64`,
/// reading the model at run time. Allocation-free: scratch space lives on the
/// stack.
#[derive(Clone, Debug, PartialEq)]
pub struct NewtonEuler<const N: usize> {
    bodies: [BodyModel; N],
    gravity: [f64; 3],
}

impl<const N: usize> NewtonEuler<N> {
    /// From a body chain built by [`crate::body::build_bodies`] (for firmware
    /// that describes its robot in code) and gravity in base-frame axes.
    pub fn from_bodies(bodies: [BodyModel; N], gravity_in_base: [f64; 3]) -> Self {
        NewtonEuler { bodies, gravity: gravity_in_base }
    }

    /// From a robot file; an error if it does not have `N` joints.
    #[cfg(feature = "alloc")]
    pub fn new(robot: &crate::Robot) -> Result<Self, DofMismatch> {
        let chain = crate::body::BodyChain::from_robot(robot);
        let bodies: [BodyModel; N] = chain
            .bodies
            .as_slice()
            .try_into()
            .map_err(|_| DofMismatch { expected: N, found: robot.joints.len() })?;
        Ok(Self::from_bodies(bodies, chain.gravity))
    }

    /// The bodies, base to tip.
    pub fn bodies(&self) -> &[BodyModel; N] {
        &self.bodies
    }

    /// Gravity in base-frame axes, m/s².
    pub fn gravity_in_base(&self) -> [f64; 3] {
        self.gravity
    }

    fn run<S: Scalar>(&self, q: &SVector<S, N>, terms: Terms<'_, S>) -> SVector<S, N> {
        let mut work = [RneaWork::<S>::new(); N];
        let mut tau = SVector::<S, N>::zeros();
        rnea::rnea(&self.bodies, q.as_slice(), terms, &mut work, tau.as_mut_slice());
        tau
    }

    /// `M qdd + V + G + friction` on any scalar (numbers, dual numbers).
    fn full_inverse_dynamics<S: Scalar>(
        &self,
        q: &SVector<S, N>,
        qd: &SVector<S, N>,
        qdd: &SVector<S, N>,
    ) -> SVector<S, N> {
        let terms = Terms {
            qd: Some(qd.as_slice()),
            qdd: Some(qdd.as_slice()),
            gravity: Some(self.gravity),
        };
        let mut tau = self.run(q, terms);
        for ((tau_i, body), &qd_i) in tau.iter_mut().zip(&self.bodies).zip(qd.iter()) {
            *tau_i += friction_torque(body.viscous, body.coulomb, qd_i);
        }
        tau
    }
}

impl<const N: usize, S: Real> Dynamics<N, S> for NewtonEuler<N> {
    fn inverse_dynamics(
        &self,
        q: &SVector<S, N>,
        qd: &SVector<S, N>,
        qdd: &SVector<S, N>,
    ) -> SVector<S, N> {
        self.full_inverse_dynamics(q, qd, qdd)
    }

    fn mass_matrix(&self, q: &SVector<S, N>) -> SMatrix<S, N, N> {
        let mut work = [CrbaWork::<S>::new(); N];
        let mut mass = SMatrix::<S, N, N>::zeros();
        // Symmetric, so nalgebra's column-major storage reads the same as row-major.
        crba::mass_matrix(&self.bodies, q.as_slice(), &mut work, mass.as_mut_slice());
        mass
    }

    fn coriolis(&self, q: &SVector<S, N>, qd: &SVector<S, N>) -> SVector<S, N> {
        self.run(q, Terms { qd: Some(qd.as_slice()), qdd: None, gravity: None })
    }

    fn gravity(&self, q: &SVector<S, N>) -> SVector<S, N> {
        let mut work = [GravityWork::<S>::new(); N];
        let mut tau = SVector::<S, N>::zeros();
        gravity::gravity_torques(
            &self.bodies,
            q.as_slice(),
            self.gravity,
            &mut work,
            tau.as_mut_slice(),
        );
        tau
    }

    fn friction(&self, qd: &SVector<S, N>) -> SVector<S, N> {
        let mut tau = *qd;
        for (tau_i, body) in tau.iter_mut().zip(&self.bodies) {
            *tau_i = friction_torque(body.viscous, body.coulomb, *tau_i);
        }
        tau
    }

    fn forward_dynamics(
        &self,
        q: &SVector<S, N>,
        qd: &SVector<S, N>,
        tau: &SVector<S, N>,
    ) -> SVector<S, N> {
        let mut qdd = SVector::<S, N>::zeros();
        with_forward_work::<S, N>(|work| {
            forward_dynamics::forward_dynamics(
                &self.bodies,
                self.gravity,
                q.as_slice(),
                qd.as_slice(),
                tau.as_slice(),
                work,
                qdd.as_mut_slice(),
            )
        });
        qdd
    }

    fn mass_matrix_inverse(&self, q: &SVector<S, N>) -> SMatrix<S, N, N> {
        let mut inverse = SMatrix::<S, N, N>::zeros();
        with_forward_work::<S, N>(|work| {
            forward_dynamics::mass_matrix_inverse(
                &self.bodies,
                q.as_slice(),
                work,
                inverse.as_mut_slice(),
            )
        });
        inverse
    }

    /// One Newton–Euler pass on dual numbers per matrix ([`Dual`]): `q`
    /// (then `qd`) seeded with the unit directions, every torque's tangent
    /// its row of derivatives.
    fn inverse_dynamics_derivatives(
        &self,
        q: &SVector<S, N>,
        qd: &SVector<S, N>,
        qdd: &SVector<S, N>,
    ) -> (SMatrix<S, N, N>, SMatrix<S, N, N>) {
        let lift = |v: &SVector<S, N>| v.map(Dual::<S, N>::constant_value);
        let seeded = |v: &SVector<S, N>| {
            let mut dual = lift(v);
            for (k, x) in dual.iter_mut().enumerate() {
                *x = Dual::variable(x.value, k);
            }
            dual
        };
        let rows = |tau: SVector<Dual<S, N>, N>| {
            let mut m = SMatrix::<S, N, N>::zeros();
            for (mut row, tau_i) in m.row_iter_mut().zip(tau.iter()) {
                for (entry, &derivative) in row.iter_mut().zip(&tau_i.tangent) {
                    *entry = derivative;
                }
            }
            m
        };
        let by_q = self.full_inverse_dynamics(&seeded(q), &lift(qd), &lift(qdd));
        let by_qd = self.full_inverse_dynamics(&lift(q), &seeded(qd), &lift(qdd));
        (rows(by_q), rows(by_qd))
    }
}

/// Runs `f` on scratch space for [`forward_dynamics`] of `N` joints, on
/// the stack.
fn with_forward_work<S: Scalar, const N: usize>(f: impl FnOnce(&mut ForwardWork<'_, S>)) {
    let (mut rnea, mut crba) = ([RneaWork::<S>::new(); N], [CrbaWork::<S>::new(); N]);
    let (mut mass, mut reciprocals) = (SMatrix::<S, N, N>::zeros(), SVector::<S, N>::zeros());
    f(&mut ForwardWork {
        rnea: &mut rnea,
        crba: &mut crba,
        mass: mass.as_mut_slice(),
        reciprocals: reciprocals.as_mut_slice(),
    });
}

/// `viscous * qd + coulomb * sign(qd)`, with `sign(0) = sign(NaN) = 0`
/// ([`Scalar::sign`], branch-free on `f64`).
#[inline(always)]
pub fn friction_torque<S: Scalar>(viscous: f64, coulomb: f64, qd: S) -> S {
    S::constant(viscous) * qd + S::constant(coulomb) * qd.sign()
}

/// The generic solver sized at run time, for tools that meet robots with any
/// number of joints (the `robodyn eval` command). The same algorithms as
/// [`NewtonEuler`]; results are `Vec`s, the mass matrix row-major.
#[cfg(feature = "alloc")]
#[derive(Clone, Debug, PartialEq)]
pub struct DynamicNewtonEuler {
    chain: crate::body::BodyChain,
}

#[cfg(feature = "alloc")]
impl DynamicNewtonEuler {
    /// From a robot file.
    pub fn new(robot: &crate::Robot) -> Self {
        DynamicNewtonEuler { chain: crate::body::BodyChain::from_robot(robot) }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.chain.bodies.len()
    }

    fn check(&self, values: &[f64]) -> Result<(), DofMismatch> {
        if values.len() == self.dof() {
            Ok(())
        } else {
            Err(DofMismatch { expected: self.dof(), found: values.len() })
        }
    }

    fn run(&self, q: &[f64], terms: Terms<'_, f64>) -> Result<alloc::vec::Vec<f64>, DofMismatch> {
        self.check(q)?;
        for v in [terms.qd, terms.qdd].into_iter().flatten() {
            self.check(v)?;
        }
        let n = self.dof();
        let mut work = alloc::vec![RneaWork::<f64>::new(); n];
        let mut tau = alloc::vec![0.0; n];
        rnea::rnea(&self.chain.bodies, q, terms, &mut work, &mut tau);
        Ok(tau)
    }

    /// `M qdd + V + G + friction`.
    pub fn inverse_dynamics(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<alloc::vec::Vec<f64>, DofMismatch> {
        let gravity = Some(self.chain.gravity);
        let mut tau = self.run(q, Terms { qd: Some(qd), qdd: Some(qdd), gravity })?;
        for ((t, body), &v) in tau.iter_mut().zip(&self.chain.bodies).zip(qd) {
            *t += friction_torque(body.viscous, body.coulomb, v);
        }
        Ok(tau)
    }

    /// `M(q)`, row-major.
    pub fn mass_matrix(&self, q: &[f64]) -> Result<alloc::vec::Vec<f64>, DofMismatch> {
        self.check(q)?;
        let n = self.dof();
        let mut work = alloc::vec![CrbaWork::<f64>::new(); n];
        let mut mass = alloc::vec![0.0; n * n];
        crba::mass_matrix(&self.chain.bodies, q, &mut work, &mut mass);
        Ok(mass)
    }

    /// `V(q, qd)`.
    pub fn coriolis(&self, q: &[f64], qd: &[f64]) -> Result<alloc::vec::Vec<f64>, DofMismatch> {
        self.run(q, Terms { qd: Some(qd), qdd: None, gravity: None })
    }

    /// `G(q)`.
    pub fn gravity(&self, q: &[f64]) -> Result<alloc::vec::Vec<f64>, DofMismatch> {
        self.check(q)?;
        let n = self.dof();
        let mut work = alloc::vec![GravityWork::<f64>::new(); n];
        let mut tau = alloc::vec![0.0; n];
        gravity::gravity_torques(&self.chain.bodies, q, self.chain.gravity, &mut work, &mut tau);
        Ok(tau)
    }

    /// Why `M(q = 0)` has no inverse, if it has none: not finite (values
    /// too large for `f64`: no joint is to blame), or singular at the first
    /// pivot of its factorisation ([`crate::ldlt`], from the last joint to
    /// the first) that is not positive relative to `M`'s largest diagonal
    /// entry. That joint's pivot is its inertia with the joints after it
    /// free: zero when it moves no mass and no motor inertia at all (its
    /// own diagonal entry is zero too), too small to tell from the rounding
    /// of the largest entries (its diagonal entry positive but `1e-12` of
    /// the largest or less), or zero when the joints after it can move back
    /// whatever it moves (a later joint on its axis with nothing massive
    /// between them). Forward dynamics and `M⁻¹` do not exist for such a
    /// robot.
    pub fn mass_matrix_defect(&self) -> Option<MassMatrixDefect> {
        let n = self.dof();
        let mut mass = self.mass_matrix(&alloc::vec![0.0; n]).ok()?;
        if !mass.iter().all(|m| m.is_finite()) {
            return Some(MassMatrixDefect::NotFinite);
        }
        let diagonal: alloc::vec::Vec<f64> =
            (0..n).filter_map(|i| mass.get(i * n + i).copied()).collect();
        let scale = diagonal.iter().fold(0.0_f64, |a, &b| a.max(b.abs()));
        let negligible = |d: f64| d.is_nan() || d <= 1e-12 * scale;
        crate::ldlt::factor(&mut mass, n, &mut alloc::vec![0.0; n]);
        // (The pivots after it are not numbers.)
        let joint = (0..n).rev().find(|&j| mass.get(j * n + j).is_none_or(|&d| negligible(d)))?;
        Some(match diagonal.get(joint) {
            Some(&d) if !negligible(d) => MassMatrixDefect::Redundant { joint },
            // Some inertia, but no more than the rounding of the largest
            // entries: a wrong unit somewhere, as often as not (a mass in g,
            // a length in mm).
            Some(&d) if d > 0.0 => MassMatrixDefect::Negligible { joint },
            _ => MassMatrixDefect::NoInertia { joint },
        })
    }

    /// The joint (0-based) that makes `M(q = 0)` singular, if one does
    /// ([`DynamicNewtonEuler::mass_matrix_defect`]).
    pub fn singular_joint(&self) -> Option<usize> {
        self.mass_matrix_defect()?.joint()
    }
}

/// Why a mass matrix has no inverse ([`DynamicNewtonEuler::mass_matrix_defect`]).
#[cfg(feature = "alloc")]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MassMatrixDefect {
    /// an entry is NaN or infinite: the robot's values are too large for `f64`
    NotFinite,
    /// joint `joint` (0-based) moves no mass and no motor inertia
    NoInertia {
        /// the joint, 0-based
        joint: usize,
    },
    /// joint `joint` (0-based) moves some inertia, but less than `1e-12`
    /// of the largest diagonal entry of `M`: too little to tell from that
    /// entry's rounding in `f64`
    Negligible {
        /// the joint, 0-based
        joint: usize,
    },
    /// joint `joint` (0-based) moves mass, but the joints after it can move
    /// all of it back: moving it and them together can leave every body and
    /// motor at rest (a later joint on its axis, nothing massive between
    /// them)
    Redundant {
        /// the joint, 0-based
        joint: usize,
    },
}

#[cfg(feature = "alloc")]
impl MassMatrixDefect {
    /// The joint to blame (0-based), if one is.
    pub fn joint(&self) -> Option<usize> {
        match *self {
            MassMatrixDefect::NoInertia { joint }
            | MassMatrixDefect::Negligible { joint }
            | MassMatrixDefect::Redundant { joint } => Some(joint),
            MassMatrixDefect::NotFinite => None,
        }
    }

    /// What the blamed joint does, as messages put it after "joint 2
    /// (elbow)": `moves no mass and no motor inertia`; empty for
    /// [`MassMatrixDefect::NotFinite`].
    pub fn what_the_joint_does(&self) -> &'static str {
        match self {
            MassMatrixDefect::NoInertia { .. } => "moves no mass and no motor inertia",
            MassMatrixDefect::Negligible { .. } => {
                "moves an inertia less than 1e-12 of the largest joint's, too little to tell \
                 from the rounding of that one"
            }
            MassMatrixDefect::Redundant { .. } => {
                "moves only what the joints after it can move back (a later joint on its axis, \
                 nothing massive between them)"
            }
            MassMatrixDefect::NotFinite => "",
        }
    }

    /// What makes `M` invertible again, for the blamed joint.
    pub fn remedy(&self) -> &'static str {
        match self {
            MassMatrixDefect::NoInertia { .. } => {
                "give that joint's link a mass or its motor an inertia"
            }
            MassMatrixDefect::Negligible { .. } => {
                "check the robot's values for a wrong unit (a mass in g, a length in mm), or give \
                 that joint more inertia"
            }
            MassMatrixDefect::Redundant { .. } => {
                "give that joint's motor an inertia, or its link a mass or inertia that its \
                 own motion moves (off its axis, for a revolute joint)"
            }
            MassMatrixDefect::NotFinite => "use values that f64 can hold",
        }
    }
}
