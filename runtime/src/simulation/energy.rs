//! Mechanical energy, and a free motion that should keep it.
//!
//! - kinetic `½ qdᵀ M(q) qd`, with the reflected motor inertia that `M`
//!   carries on its diagonal (each rotor's `gear_ratio² I_rotor qd_i² / 2`);
//! - potential `-Σ g · (m_i p_i + R_i h_i)` over the bodies: `p_i`, `R_i`
//!   body frame `i` in the world (forward kinematics), `h_i = m_i c_i` its
//!   first moment, `g` world gravity. The motors' masses are part of the
//!   links' in a robot file; their reflected inertia adds no potential.
//!
//! A free motion (zero torque, friction off) conserves the sum exactly; the
//! integrator's drift measures the dynamics and the step together.

use super::rk4::{rk4_step, Stage, State};
use super::{
    step_count, step_time, Divergence, DivergenceLimits, DivergenceReason, SimulationError,
};
use crate::kinematics::Kinematics;
use nalgebra::{SVector, Vector3};
use robodyn_core::Dynamics;

/// Kinetic and potential energy, J.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Energy {
    /// `½ qdᵀ M qd`
    pub kinetic: f64,
    /// `-Σ g · (m_i p_i + R_i h_i)` (zero at the world origin)
    pub potential: f64,
}

impl Energy {
    /// Kinetic plus potential.
    pub fn total(&self) -> f64 {
        self.kinetic + self.potential
    }
}

/// `½ qdᵀ M(q) qd`, J (reflected motor inertia included).
pub fn kinetic_energy<const N: usize, D: Dynamics<N> + ?Sized>(
    dynamics: &D,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
) -> f64 {
    0.5 * qd.dot(&(dynamics.mass_matrix(q) * qd))
}

/// `-Σ g · (m_i p_i + R_i h_i)`, J: the bodies of `kinematics` (a robot
/// file's, its payload in the last) in the world at `q`, under
/// `gravity_world` (m/s²). Independent of the dynamics code: forward
/// kinematics only.
pub fn potential_energy<const N: usize>(
    kinematics: &Kinematics<N>,
    gravity_world: &Vector3<f64>,
    q: &SVector<f64, N>,
) -> f64 {
    let frames = kinematics.world_frames(q);
    frames
        .bodies
        .iter()
        .zip(kinematics.bodies())
        .map(|(frame, body)| {
            let h = frame.rotation * Vector3::from(body.first_moment);
            -gravity_world.dot(&(h + frame.translation * body.mass))
        })
        .sum()
}

/// One time of a free motion, as the observer of [`FreeMotion::run`] sees it.
#[derive(Clone, Copy, Debug)]
pub struct FreePoint<'s, const N: usize> {
    /// 0 at the start, then the number of steps done
    pub index: usize,
    /// s
    pub t: f64,
    /// the state at `t`
    pub state: &'s State<N>,
    /// the energy at `t`
    pub energy: Energy,
}

/// What a free motion did to the energy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyDrift {
    /// at the start
    pub initial: Energy,
    /// at the end
    pub last: Energy,
    /// the largest `|E(t) - E(0)|`, J, `E` kinetic plus potential
    pub max_drift: f64,
    /// when it was reached, s
    pub max_drift_time: f64,
    /// the largest kinetic energy reached, J
    pub max_kinetic: f64,
    /// the largest `|qd|` of any joint, rad/s (m/s)
    pub max_speed: f64,
    /// steps taken
    pub steps: usize,
}

impl EnergyDrift {
    /// `max_drift` relative to the largest kinetic energy reached (the
    /// energy the motion turned over, independent of where the potential's
    /// zero is); `None` if the robot never moved (no kinetic energy: it
    /// started at rest in an equilibrium).
    pub fn relative(&self) -> Option<f64> {
        (self.max_kinetic > 0.0).then(|| self.max_drift / self.max_kinetic)
    }
}

/// A free motion: zero joint torque, friction off (the joints are given
/// exactly the friction torque the model would lose, so the generated or
/// generic forward dynamics run unchanged), from a start state for a
/// duration, at a fixed step ([`step_count`]).
#[derive(Clone, Copy, Debug)]
pub struct FreeMotion<'a, const N: usize, D: ?Sized> {
    /// the robot's dynamics
    pub dynamics: &'a D,
    /// its kinematics, for the potential energy
    pub kinematics: &'a Kinematics<N>,
    /// world-frame gravity, m/s² (the robot's)
    pub gravity_world: Vector3<f64>,
    /// the step asked for, s
    pub step: f64,
    /// s
    pub duration: f64,
    /// when to stop (only the speed limit applies)
    pub limits: DivergenceLimits,
}

impl<const N: usize, D: Dynamics<N> + ?Sized> FreeMotion<'_, N, D> {
    /// `qdd` of the frictionless robot under zero torque.
    fn acceleration(&self, state: &State<N>) -> SVector<f64, N> {
        let friction = self.dynamics.friction(&state.qd);
        self.dynamics.forward_dynamics(&state.q, &state.qd, &friction)
    }

    /// The energy at `state`.
    pub fn energy(&self, state: &State<N>) -> Energy {
        Energy {
            kinetic: kinetic_energy(self.dynamics, &state.q, &state.qd),
            potential: potential_energy(self.kinematics, &self.gravity_world, &state.q),
        }
    }

    /// Runs from `start`, calling `observe` at the start and after every
    /// step; stops at the first divergence (a non-finite state,
    /// acceleration or energy, or a speed beyond the limit).
    pub fn run<F: FnMut(&FreePoint<'_, N>)>(
        &self,
        start: State<N>,
        mut observe: F,
    ) -> Result<EnergyDrift, SimulationError> {
        let steps = step_count(self.duration, self.step)?;
        let mut state = start;
        self.check(&state, 0.0)?;
        let mut acceleration = self.finite(self.acceleration(&state), 0.0)?;
        let initial = self.finite_energy(&state, 0.0)?;
        let mut drift = EnergyDrift {
            initial,
            last: initial,
            max_drift: 0.0,
            max_drift_time: 0.0,
            max_kinetic: initial.kinetic,
            max_speed: state.qd.amax(),
            steps,
        };
        observe(&FreePoint { index: 0, t: 0.0, state: &state, energy: initial });
        for k in 0..steps {
            let t0 = step_time(self.duration, k, steps);
            let t1 = step_time(self.duration, k + 1, steps);
            let h = t1 - t0;
            let start = acceleration;
            state = rk4_step(&state, h, |stage, s| match stage {
                Stage::Start => Ok(start),
                _ => self.finite(self.acceleration(s), t0 + stage.fraction() * h),
            })?;
            self.check(&state, t1)?;
            acceleration = self.finite(self.acceleration(&state), t1)?;
            let energy = self.finite_energy(&state, t1)?;
            let d = libm::fabs(energy.total() - initial.total());
            if d > drift.max_drift {
                drift.max_drift = d;
                drift.max_drift_time = t1;
            }
            drift.max_kinetic = drift.max_kinetic.max(energy.kinetic);
            drift.max_speed = drift.max_speed.max(state.qd.amax());
            drift.last = energy;
            observe(&FreePoint { index: k + 1, t: t1, state: &state, energy });
        }
        Ok(drift)
    }

    fn check(&self, state: &State<N>, t: f64) -> Result<(), Divergence> {
        let fail = |joint, reason| Divergence { t, load: 0, joint, reason };
        if let Some(joint) = state.first_non_finite() {
            return Err(fail(joint, DivergenceReason::NonFiniteState));
        }
        // finite from here on
        let limit = self.limits.speed;
        match state.qd.iter().position(|qd| libm::fabs(*qd) > limit) {
            Some(joint) => {
                let speed = state.qd.get(joint).copied().unwrap_or(f64::INFINITY);
                Err(fail(joint, DivergenceReason::Speed { speed, limit }))
            }
            None => Ok(()),
        }
    }

    fn finite(&self, a: SVector<f64, N>, t: f64) -> Result<SVector<f64, N>, Divergence> {
        match a.iter().position(|x| !x.is_finite()) {
            None => Ok(a),
            Some(joint) => {
                Err(Divergence { t, load: 0, joint, reason: DivergenceReason::NonFiniteDynamics })
            }
        }
    }

    fn finite_energy(&self, state: &State<N>, t: f64) -> Result<Energy, Divergence> {
        let energy = self.energy(state);
        if energy.kinetic.is_finite() && energy.potential.is_finite() {
            Ok(energy)
        } else {
            Err(Divergence { t, load: 0, joint: 0, reason: DivergenceReason::NonFiniteDynamics })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use robodyn_core::NewtonEuler;
    use robodyn_testkit::robot;

    /// The gravity torques are the gradient of the potential energy
    /// (central differences), and a body raised by `dz` gains `m g dz`.
    #[test]
    fn gravity_is_the_gradient_of_the_potential() {
        for name in ["puma560", "seed_arm", "ur5"] {
            let file = robot(name);
            let generic = NewtonEuler::<6>::new(&file).expect("6 joints");
            let kinematics = Kinematics::<6>::from_robot(&file).expect("6 joints");
            let g = Vector3::from(file.gravity);
            let q = SVector::<f64, 6>::new(0.3, -0.7, 0.9, 0.2, -0.5, 1.1);
            let h = 1e-6;
            let gravity = generic.gravity(&q);
            for j in 0..6 {
                let mut dq = SVector::<f64, 6>::zeros();
                dq[j] = h;
                let slope = (potential_energy(&kinematics, &g, &(q + dq))
                    - potential_energy(&kinematics, &g, &(q - dq)))
                    / (2.0 * h);
                assert!(
                    (slope - gravity[j]).abs() < 1e-6 * gravity.amax().max(1.0),
                    "{name} joint {j}"
                );
            }
        }
    }

    /// The Puma 560 has friction and motor inertia: with friction off and
    /// no torque its fall keeps its energy; the motor inertia is in `M`.
    #[test]
    fn a_free_fall_with_motors_keeps_its_energy() {
        let file = robot("puma560");
        assert!(file.joints.iter().any(|j| j.friction.viscous != 0.0));
        let generic = NewtonEuler::<6>::new(&file).expect("6 joints");
        let kinematics = Kinematics::<6>::from_robot(&file).expect("6 joints");
        let free = FreeMotion {
            dynamics: &generic,
            kinematics: &kinematics,
            gravity_world: Vector3::from(file.gravity),
            step: 1e-3,
            duration: 0.5,
            limits: DivergenceLimits::DEFAULT,
        };
        let start = State::at_rest(SVector::<f64, 6>::new(0.2, -0.6, 0.8, 0.1, 0.7, -0.3));
        let mut points = 0;
        let drift = free.run(start, |_| points += 1).expect("runs");
        assert_eq!(points, 501);
        assert_eq!(drift.steps, 500);
        assert!(drift.max_kinetic > 1.0, "{drift:?}");
        let relative = drift.relative().expect("it moved");
        assert!(relative < 1e-6, "{drift:?}");
        assert_eq!(drift.initial.kinetic, 0.0);
    }
}
