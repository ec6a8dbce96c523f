//! The classical fourth-order Runge–Kutta step for a second-order system
//! `qdd = f(t, q, qd)`, written on the pair `(q, qd)`.

use nalgebra::SVector;

/// The joint state of a simulated robot: positions and rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State<const N: usize> {
    /// rad (m)
    pub q: SVector<f64, N>,
    /// rad/s (m/s)
    pub qd: SVector<f64, N>,
}

impl<const N: usize> State<N> {
    /// At `q`, moving with `qd`.
    pub fn new(q: SVector<f64, N>, qd: SVector<f64, N>) -> Self {
        State { q, qd }
    }

    /// At rest at `q`.
    pub fn at_rest(q: SVector<f64, N>) -> Self {
        State { q, qd: SVector::zeros() }
    }

    /// The first joint (0-based) whose position or rate is NaN or infinite.
    pub fn first_non_finite(&self) -> Option<usize> {
        self.q.iter().zip(self.qd.iter()).position(|(q, qd)| !(q.is_finite() && qd.is_finite()))
    }
}

/// Where in the step `[t, t + h]` a stage of [`rk4_step`] evaluates the
/// acceleration: at `t` (the first stage), `t + h/2` (the second and
/// third) or `t + h` (the fourth).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// `t`
    Start,
    /// `t + h/2`
    Middle,
    /// `t + h`
    End,
}

impl Stage {
    /// The stage's time as a fraction of the step: 0, 1/2 or 1.
    pub fn fraction(self) -> f64 {
        match self {
            Stage::Start => 0.0,
            Stage::Middle => 0.5,
            Stage::End => 1.0,
        }
    }
}

/// One RK4 step of length `h` from `state`: `acceleration(stage, s)` is
/// `qdd` at the stage's time (see [`Stage`]) and state `s`, called four
/// times in order (`Start`, `Middle`, `Middle`, `End`). Its first error
/// stops the step. No allocation; a non-finite acceleration gives a
/// non-finite state, which the caller checks ([`State::first_non_finite`]).
///
/// ```text
/// k1 = f(t,       q,             qd)
/// k2 = f(t + h/2, q + h/2 qd1,   qd + h/2 k1)      qd1 = qd
/// k3 = f(t + h/2, q + h/2 qd2,   qd + h/2 k2)      qd2 = qd + h/2 k1
/// k4 = f(t + h,   q + h qd3,     qd + h k3)        qd3 = qd + h/2 k2
/// q'  = q  + h/6 (qd1 + 2 qd2 + 2 qd3 + qd4)       qd4 = qd + h k3
/// qd' = qd + h/6 (k1 + 2 k2 + 2 k3 + k4)
/// ```
pub fn rk4_step<const N: usize, E>(
    state: &State<N>,
    h: f64,
    mut acceleration: impl FnMut(Stage, &State<N>) -> Result<SVector<f64, N>, E>,
) -> Result<State<N>, E> {
    let half = 0.5 * h;
    let (q, qd) = (state.q, state.qd);
    let v1 = qd;
    let a1 = acceleration(Stage::Start, state)?;
    let v2 = qd + a1 * half;
    let a2 = acceleration(Stage::Middle, &State::new(q + v1 * half, v2))?;
    let v3 = qd + a2 * half;
    let a3 = acceleration(Stage::Middle, &State::new(q + v2 * half, v3))?;
    let v4 = qd + a3 * h;
    let a4 = acceleration(Stage::End, &State::new(q + v3 * h, v4))?;
    let sixth = h / 6.0;
    Ok(State::new(
        q + (v1 + (v2 + v3) * 2.0 + v4) * sixth,
        qd + (a1 + (a2 + a3) * 2.0 + a4) * sixth,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::convert::Infallible;
    use nalgebra::Vector1;

    /// `q'' = -w² q` from `q = 1, qd = 0`: `q = cos wt`, `qd = -w sin wt`.
    /// RK4's global error is O(h⁴): halving the step divides it by about 16.
    #[test]
    fn harmonic_oscillator_to_fourth_order() {
        let w = 3.0;
        let run = |steps: usize| {
            let h = 2.0 / steps as f64;
            let mut s = State::new(Vector1::new(1.0), Vector1::new(0.0));
            for _ in 0..steps {
                s = rk4_step(&s, h, |_, s| Ok::<_, Infallible>(s.q * (-w * w))).unwrap();
            }
            let t = 2.0f64;
            let error_q = (s.q[0] - (w * t).cos()).abs();
            let error_qd = (s.qd[0] + w * (w * t).sin()).abs();
            error_q.max(error_qd)
        };
        let coarse = run(200);
        let fine = run(400);
        assert!(coarse < 1e-6, "error {coarse:e} at h = 0.01");
        let order = (coarse / fine).log2();
        assert!((order - 4.0).abs() < 0.1, "observed order {order}");
    }

    /// A time-dependent right-hand side, `q'' = 6 t` (from rest: `q = t³`),
    /// is integrated exactly: RK4 is exact for cubic solutions. The stages
    /// come in the documented order.
    #[test]
    fn stage_times_and_exact_cubic() {
        let h = 0.25;
        let mut s = State::new(Vector1::new(0.0), Vector1::new(0.0));
        let mut t = 0.0;
        let mut seen = [Stage::End; 4];
        for _ in 0..8 {
            let mut k = 0;
            s = rk4_step(&s, h, |stage, _| {
                seen[k] = stage;
                k += 1;
                Ok::<_, Infallible>(Vector1::new(6.0 * (t + stage.fraction() * h)))
            })
            .unwrap();
            t += h;
        }
        assert_eq!(seen, [Stage::Start, Stage::Middle, Stage::Middle, Stage::End]);
        assert!((s.q[0] - 8.0).abs() < 1e-12, "q(2) = {}", s.q[0]);
        assert!((s.qd[0] - 12.0).abs() < 1e-12, "qd(2) = {}", s.qd[0]);
    }

    #[test]
    fn an_error_stops_the_step() {
        let s = State::<1>::at_rest(Vector1::new(0.0));
        let mut calls = 0;
        let r = rk4_step(&s, 0.1, |stage, _| {
            calls += 1;
            if stage == Stage::Middle {
                Err("stop")
            } else {
                Ok(Vector1::new(1.0))
            }
        });
        assert_eq!(r, Err("stop"));
        assert_eq!(calls, 2);
        let nan = State::new(Vector1::new(f64::NAN), Vector1::new(0.0));
        assert_eq!(nan.first_non_finite(), Some(0));
        assert_eq!(s.first_non_finite(), None);
    }
}
