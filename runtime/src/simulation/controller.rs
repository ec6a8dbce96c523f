//! The computed-torque controller:
//!
//! ```text
//! e   = q_ref - q,   ė = qd_ref - qd
//! tau = M_L(q) (qdd_ref + Kd ė + Kp e) + b_L(q, qd) = tau_L(q, qd, qdd_ref + Kd ė + Kp e)
//! ```
//!
//! with the loaded model of [`super::LoadedDynamics`] (`b_L` holds
//! Coriolis, gravity, friction and the load's wrench). When the model is the
//! plant's, the closed loop is `ë + Kd ė + Kp e = 0` for every joint; with
//! `Kp = w²`, `Kd = 2 zeta w` each joint's error decays as a second-order
//! system of natural frequency `w` (rad/s) and damping ratio `zeta`,
//! critically damped at `zeta = 1`. A fixed-step RK4 keeps that loop stable
//! for `h w` below about 2.78 (RK4's stability limit on the negative real
//! axis), so the step must be well below `1 / w`.

use super::rk4::State;
use crate::analysis::JointSample;
use nalgebra::SVector;

/// 20 rad/s: errors decay with a time constant of 50 ms; with the default
/// 1 ms step, `h w` = 0.02, far inside RK4's stability region.
pub const DEFAULT_NATURAL_FREQUENCY: f64 = 20.0;
/// Critically damped: the fastest decay without overshoot.
pub const DEFAULT_DAMPING: f64 = 1.0;

/// Per-joint proportional and derivative gains, 1/s² and 1/s (they act on
/// accelerations, so they are the same for a heavy and a light joint).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains<const N: usize> {
    /// `Kp`, 1/s²
    pub kp: SVector<f64, N>,
    /// `Kd`, 1/s
    pub kd: SVector<f64, N>,
}

impl<const N: usize> Default for Gains<N> {
    /// [`DEFAULT_NATURAL_FREQUENCY`], [`DEFAULT_DAMPING`].
    fn default() -> Self {
        Self::from_natural_frequency(DEFAULT_NATURAL_FREQUENCY, DEFAULT_DAMPING)
    }
}

impl<const N: usize> Gains<N> {
    /// Every joint `Kp = w²`, `Kd = 2 zeta w` (natural frequency `w`,
    /// rad/s, damping ratio `zeta`).
    pub fn from_natural_frequency(w: f64, zeta: f64) -> Self {
        Gains { kp: SVector::repeat(w * w), kd: SVector::repeat(2.0 * zeta * w) }
    }

    /// `qdd_ref + Kd ė + Kp e`: the acceleration the controller asks of the
    /// model at `state`, following `reference`.
    pub fn commanded_acceleration(
        &self,
        reference: &JointSample<N>,
        state: &State<N>,
    ) -> SVector<f64, N> {
        reference.qdd
            + self.kd.component_mul(&(reference.qd - state.qd))
            + self.kp.component_mul(&(reference.q - state.q))
    }
}

#[cfg(test)]
mod tests {
    use super::super::{rk4_step, LoadedDynamics};
    use super::*;
    use crate::analysis::Load;
    use crate::kinematics::Kinematics;
    use core::convert::Infallible;
    use nalgebra::{Vector1, Vector3};
    use robodyn_core::{Dynamics, NewtonEuler};
    use robodyn_testkit::{assert_close, robot, Rng};

    /// At zero error the controller's torque is the inverse dynamics of the
    /// reference, load included; with an error it adds `M_L (Kd ė + Kp e)`.
    #[test]
    fn zero_error_gives_the_reference_inverse_dynamics() {
        let file = robot("puma560");
        let generic = NewtonEuler::<6>::new(&file).expect("6 joints");
        let kinematics = Kinematics::<6>::from_robot(&file).expect("6 joints");
        let gains = Gains::<6>::default();
        assert_eq!(gains.kp[0], 400.0);
        assert_eq!(gains.kd[0], 40.0);
        let mut rng = Rng::new(77);
        for load in
            [Load::NONE, Load::point_mass(4.0).with_tool_moment(Vector3::new(0.0, 0.0, 3.0))]
        {
            let model =
                LoadedDynamics::new(&generic, &kinematics, load, Vector3::from(file.gravity));
            for _ in 0..10 {
                let reference = JointSample {
                    t: 0.0,
                    q: rng.vector::<6>(2.0),
                    qd: rng.vector::<6>(1.0),
                    qdd: rng.vector::<6>(3.0),
                };
                let exact = State::new(reference.q, reference.qd);
                let command = gains.commanded_acceleration(&reference, &exact);
                assert_eq!(command, reference.qdd);
                let tau = model.drive(&exact.q, &exact.qd, &command).torque;
                let want = model.inverse_dynamics(&reference.q, &reference.qd, &reference.qdd);
                assert_close(&tau, &want, 1e-14, "tau at zero error");
                if load.is_none() {
                    assert_eq!(
                        tau,
                        generic.inverse_dynamics(&reference.q, &reference.qd, &reference.qdd)
                    );
                }
                // off the reference: M_L (Kd ė + Kp e) more
                let off = State::new(
                    reference.q + rng.vector::<6>(0.01),
                    reference.qd + rng.vector::<6>(0.02),
                );
                let feedback = gains.kd.component_mul(&(reference.qd - off.qd))
                    + gains.kp.component_mul(&(reference.q - off.q));
                let tau = model
                    .drive(&off.q, &off.qd, &gains.commanded_acceleration(&reference, &off))
                    .torque;
                let want = model.mass_matrix(&off.q) * (reference.qdd + feedback)
                    + model.inverse_dynamics(&off.q, &off.qd, &SVector::zeros());
                assert_close(&tau, &want, 1e-12, "tau off the reference");
            }
        }
    }

    /// The error of a perfect-model loop decays as `ë + Kd ė + Kp e = 0`:
    /// critically damped from `e0`, `e(t) = e0 (1 + w t) exp(-w t)`.
    #[test]
    fn the_error_decays_critically_damped() {
        let w = 10.0;
        let gains = Gains::<1>::from_natural_frequency(w, 1.0);
        let reference = JointSample {
            t: 0.0,
            q: Vector1::new(0.0),
            qd: Vector1::new(0.0),
            qdd: Vector1::new(0.0),
        };
        let mut s = State::at_rest(Vector1::new(-0.1));
        let h = 1e-3;
        for _ in 0..300 {
            // the plant is a unit mass: qdd = tau = commanded
            s = rk4_step(&s, h, |_, s| {
                Ok::<_, Infallible>(gains.commanded_acceleration(&reference, s))
            })
            .unwrap();
        }
        let t = 0.3;
        let e = 0.1 * (1.0 + w * t) * (-w * t).exp();
        assert!((reference.q[0] - s.q[0] - e).abs() < 1e-9, "{} against {e}", -s.q[0]);
    }
}
