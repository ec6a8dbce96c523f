//! Simulation: the robot moved by torques, integrated in time.
//!
//! ```text
//! rk4_step(state, h, acceleration)           one classical Runge–Kutta step of (q, qd)
//! LoadedDynamics::new(dyn, kin, load, g)     tau_L = M_L qdd + b_L and its inverse, any load
//! Gains::from_natural_frequency(w, zeta)     Kp = w², Kd = 2 zeta w (computed torque)
//! Tracking { .. }.run(path, cases, observe)  a path followed under computed torque, per load:
//!                                            tracking error, torques, divergence checks
//! FreeMotion { .. }.run(start, observe)      zero torque, friction off: energy drift
//! kinetic_energy, potential_energy           ½ qdᵀ M qd, -Σ g · (m_i p_i + R_i h_i)
//! ```
//!
//! # Tracking
//!
//! [`Tracking::run`] follows a [`PathSampler`](crate::analysis::PathSampler)'s reference `q_ref(t)`,
//! `qd_ref`, `qdd_ref` from the path's start state under the
//! computed-torque law ([`Gains`]), the plant being the same loaded
//! model as the controller's (a perfect model): for each [`TrackingCase`]
//! (one [`Load`](crate::analysis::Load) each) the state is integrated with [`rk4_step`] at a
//! fixed step over the path's duration, the controller evaluated at every
//! stage (a continuous-time control law, not a sampled one). The reference
//! is sampled once per time and shared by the loads: at each step's start
//! (the previous step's end), middle and end.
//!
//! With a perfect model the error obeys `ë + Kd ė + Kp e = 0` from `e = 0`,
//! so it stays at the integrator's error: what is left is RK4's truncation
//! of the reference motion (O(h⁴) where the reference acceleration is
//! smooth, O(h²) over a step where it jumps, as a trapezoidal profile's
//! does) and rounding, both corrected by the feedback.
//!
//! # Steps
//!
//! A run of duration `T` asked for step `h` takes `n = ceil(T / h)` equal
//! steps of `T / n` (`n = T / h` when that is a whole number to within
//! rounding), so the last one ends on `T` exactly: [`step_count`].
//!
//! # Divergence
//!
//! After every step each joint's position and rate must be finite, its
//! rate at most [`DivergenceLimits::speed`] and (tracking) its error at
//! most [`DivergenceLimits::tracking_error`]; a non-finite torque or
//! acceleration at any stage is caught where it appears. The first failure
//! stops the run with its time, load and joint ([`Divergence`]): nothing
//! non-finite is ever returned.
//!
//! Everything is allocation-free and `no_std`; nothing panics.
#![warn(missing_docs)]

mod controller;
mod energy;
mod loaded;
mod rk4;
mod tracking;

pub use controller::{Gains, DEFAULT_DAMPING, DEFAULT_NATURAL_FREQUENCY};
pub use energy::{kinetic_energy, potential_energy, Energy, EnergyDrift, FreeMotion, FreePoint};
pub use loaded::{payload_spatial_inertia, LoadedDynamics, Response};
pub use rk4::{rk4_step, Stage, State};
pub use tracking::{JointTracking, Tracking, TrackingCase, TrackingPoint, TrackingStatistics};

use crate::analysis::PathError;
use core::fmt;

/// The default step, 1 ms.
pub const DEFAULT_STEP: f64 = 1e-3;
/// The most steps a run takes.
pub const MAX_STEPS: usize = 100_000_000;

/// When a state counts as diverged (besides a NaN or an infinity).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DivergenceLimits {
    /// largest `|q_ref - q|`, rad (m): far beyond any tracking that works
    pub tracking_error: f64,
    /// largest `|qd|`, rad/s (m/s): far beyond any joint's speed
    pub speed: f64,
}

impl DivergenceLimits {
    /// 100 rad (m) of tracking error, 10,000 rad/s (m/s).
    pub const DEFAULT: DivergenceLimits = DivergenceLimits { tracking_error: 100.0, speed: 1e4 };
}

impl Default for DivergenceLimits {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Which quantity of a joint went wrong.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DivergenceReason {
    /// a NaN or infinity in the joint's position or rate
    NonFiniteState,
    /// a NaN or infinity in the joint's torque or acceleration (a singular
    /// mass matrix, a NaN in the model)
    NonFiniteDynamics,
    /// `|q_ref - q|` beyond the limit
    TrackingError {
        /// `q_ref - q`, rad (m)
        error: f64,
        /// the limit
        limit: f64,
    },
    /// `|qd|` beyond the limit
    Speed {
        /// `qd`, rad/s (m/s)
        speed: f64,
        /// the limit
        limit: f64,
    },
}

/// Where and why a run diverged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Divergence {
    /// s: the end of the step whose state diverged, or the stage's time for
    /// non-finite dynamics
    pub t: f64,
    /// index of the load (the [`TrackingCase`]) in the run; 0 for a free motion
    pub load: usize,
    /// 0-based joint (messages print it 1-based)
    pub joint: usize,
    /// what went wrong
    pub reason: DivergenceReason,
}

impl fmt::Display for Divergence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at t = {:.4} s, joint {}: ", self.t, self.joint + 1)?;
        match self.reason {
            DivergenceReason::NonFiniteState => {
                write!(f, "the position or rate is no longer finite")
            }
            DivergenceReason::NonFiniteDynamics => {
                write!(f, "the torque or acceleration is not finite")
            }
            DivergenceReason::TrackingError { error, limit } => {
                write!(f, "tracking error {error:.3e} beyond {limit:e} (rad or m)")
            }
            DivergenceReason::Speed { speed, limit } => {
                write!(f, "speed {speed:.3e} beyond {limit:e} (rad/s or m/s)")
            }
        }
    }
}

/// Why a simulation did not run to its end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SimulationError {
    /// the step is not finite and positive, is longer than the run, or
    /// makes more than [`MAX_STEPS`] steps; or the duration is not finite
    /// and positive
    InvalidStep {
        /// the step asked for, s
        step: f64,
        /// the run's duration, s
        duration: f64,
    },
    /// the reference path could not be sampled
    Path(PathError),
    /// the state diverged
    Diverged(Divergence),
}

impl From<PathError> for SimulationError {
    fn from(e: PathError) -> Self {
        SimulationError::Path(e)
    }
}

impl From<Divergence> for SimulationError {
    fn from(e: Divergence) -> Self {
        SimulationError::Diverged(e)
    }
}

impl fmt::Display for SimulationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimulationError::InvalidStep { step, duration } => write!(
                f,
                "a step of {step:e} s cannot run {duration:e} s (the step must be finite, > 0, \
                 at most the duration, and make at most {MAX_STEPS} steps)"
            ),
            SimulationError::Path(e) => write!(f, "the reference path failed: {e}"),
            SimulationError::Diverged(d) => write!(f, "the simulation diverged {d}"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for SimulationError {}

/// The number of equal steps a run of `duration` takes for the step `step`
/// (module documentation): `ceil(duration / step)`, or `duration / step`
/// when that is a whole number to within 1e-9 of a step.
pub fn step_count(duration: f64, step: f64) -> Result<usize, SimulationError> {
    let invalid = SimulationError::InvalidStep { step, duration };
    if !(duration.is_finite() && duration > 0.0 && step.is_finite() && step > 0.0) {
        return Err(invalid);
    }
    let ratio = duration / step;
    let nearest = libm::round(ratio);
    let n = if libm::fabs(ratio - nearest) <= 1e-9 { nearest } else { libm::ceil(ratio) };
    if step > duration || !(1.0..=MAX_STEPS as f64).contains(&n) {
        return Err(invalid);
    }
    // a whole number in [1, MAX_STEPS]: exact
    Ok(n as usize)
}

/// The time of step boundary `k` of `n` over `duration`: the first exactly
/// 0, the last exactly `duration`.
pub(crate) fn step_time(duration: f64, k: usize, n: usize) -> f64 {
    if k == 0 || n == 0 {
        0.0
    } else if k >= n {
        duration
    } else {
        duration * k as f64 / n as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_land_on_the_duration() {
        assert_eq!(step_count(7.29, 1e-3), Ok(7290));
        assert_eq!(step_count(1.0, 1e-4), Ok(10_000));
        assert_eq!(step_count(1.0, 0.3), Ok(4));
        assert_eq!(step_count(1.0, 1.0), Ok(1));
        for (duration, step) in
            [(1.0, 0.0), (1.0, -1.0), (1.0, f64::NAN), (0.0, 0.1), (1.0, 1.5), (1e9, 1e-9)]
        {
            let r = step_count(duration, step);
            assert!(
                matches!(r, Err(SimulationError::InvalidStep { .. })),
                "{duration} {step}: {r:?}"
            );
        }
        assert_eq!(step_time(7.29, 7290, 7290), 7.29);
        assert_eq!(step_time(7.29, 0, 7290), 0.0);
    }
}
