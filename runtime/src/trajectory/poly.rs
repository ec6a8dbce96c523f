//! Polynomial segments in local time: [`Cubic`] and [`Quintic`] (paper eqs.
//! 15-18).
//!
//! Each polynomial is stored twice, as its Taylor expansion about `t = 0` and
//! about `t = T`; the first half of the segment is evaluated with the first,
//! the second half with the second. So the boundary values come out exactly as
//! given (`p(T)` is `p1`, not `p0 + (p1 - p0)` with rounding), and each half is
//! evaluated where its expansion is best conditioned.

use super::{check_duration, clamp_time, TrajectoryError};

/// Position, velocity, acceleration and jerk of a scalar polynomial at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ScalarSample {
    /// p(t)
    pub position: f64,
    /// p'(t)
    pub velocity: f64,
    /// p''(t)
    pub acceleration: f64,
    /// p'''(t)
    pub jerk: f64,
}

/// A degree `M - 1` polynomial on `[0, T]`, kept as Taylor expansions about
/// both ends.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Poly<const M: usize> {
    duration: f64,
    /// `p(t) = Σ head[k] t^k`
    head: [f64; M],
    /// `p(t) = Σ tail[k] (t - T)^k`
    tail: [f64; M],
}

impl<const M: usize> Poly<M> {
    const ZERO: Self = Poly { duration: 1.0, head: [0.0; M], tail: [0.0; M] };

    /// Checks that the coefficients, and bounds on |p|, |p'|, |p''|, |p'''|
    /// over the segment, are finite: then no evaluation can overflow.
    fn checked(self) -> Result<Self, TrajectoryError> {
        let t = self.duration;
        for c in [&self.head, &self.tail] {
            if c.iter().any(|x| !x.is_finite()) {
                return Err(TrajectoryError::Overflow);
            }
            for order in 0..4usize {
                let mut bound = 0.0;
                for (k, &ck) in c.iter().enumerate().skip(order) {
                    // k! / (k - order)! |c_k| T^(k - order), multiplied from
                    // |c_k| up, so no intermediate exceeds the final term
                    let mut term = ck.abs();
                    for j in 0..order {
                        term *= (k - j) as f64;
                    }
                    for _ in 0..(k - order) {
                        term *= t;
                    }
                    bound += term;
                }
                if !bound.is_finite() {
                    return Err(TrajectoryError::Overflow);
                }
            }
        }
        Ok(self)
    }

    fn sample(&self, t: f64) -> ScalarSample {
        let t = clamp_time(t, self.duration);
        if t <= 0.5 * self.duration {
            horner(&self.head, t)
        } else {
            horner(&self.tail, t - self.duration)
        }
    }

    /// Largest |p''| on `[0, T]`: at an end or where the jerk vanishes. Exact
    /// for degree <= 5 (the jerk is then at most quadratic).
    fn max_abs_acceleration(&self) -> f64 {
        let c = &self.head;
        let mut best =
            self.sample(0.0).acceleration.abs().max(self.sample(self.duration).acceleration.abs());
        // jerk = 6 c3 + 24 c4 t + 60 c5 t²
        let coef = |k: usize| c.get(k).copied().unwrap_or(0.0);
        let (a, b, c0) = (60.0 * coef(5), 24.0 * coef(4), 6.0 * coef(3));
        for root in quadratic_roots(a, b, c0).into_iter().flatten() {
            if root > 0.0 && root < self.duration {
                best = best.max(self.sample(root).acceleration.abs());
            }
        }
        best
    }
}

/// Value and first three derivatives of `Σ c[k] x^k` (Horner, Taylor form).
fn horner<const M: usize>(c: &[f64; M], x: f64) -> ScalarSample {
    let (mut p, mut d1, mut d2, mut d3) = (0.0, 0.0, 0.0, 0.0);
    for &ck in c.iter().rev() {
        d3 = d3 * x + d2;
        d2 = d2 * x + d1;
        d1 = d1 * x + p;
        p = p * x + ck;
    }
    ScalarSample { position: p, velocity: d1, acceleration: 2.0 * d2, jerk: 6.0 * d3 }
}

/// Real roots of `a x² + b x + c` (either may be `None`); a degenerate
/// equation (all zero) has none.
fn quadratic_roots(a: f64, b: f64, c: f64) -> [Option<f64>; 2] {
    if a == 0.0 {
        return if b == 0.0 { [None, None] } else { [Some(-c / b), None] };
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return [None, None];
    }
    let sq = libm::sqrt(disc);
    // the numerically stable pair
    let q = -0.5 * (b + if b >= 0.0 { sq } else { -sq });
    if q == 0.0 {
        return [Some(0.0), None];
    }
    [Some(q / a), Some(c / q)]
}

/// The evaluation methods of a public segment type wrapping a `Poly`
/// (`Cubic`, `Quintic`): the same pass-throughs for each, written once;
/// the two doc strings that differ are given.
macro_rules! segment_evaluation {
    (jerk: $jerk_doc:literal, max_abs_acceleration: $max_doc:literal $(,)?) => {
        /// Duration `T`, s.
        pub fn duration(&self) -> f64 {
            self.0.duration
        }

        /// Position, velocity, acceleration and jerk at local time `t` (clamped).
        pub fn sample(&self, t: f64) -> ScalarSample {
            self.0.sample(t)
        }

        /// p(t)
        pub fn position(&self, t: f64) -> f64 {
            self.sample(t).position
        }

        /// p'(t)
        pub fn velocity(&self, t: f64) -> f64 {
            self.sample(t).velocity
        }

        /// p''(t)
        pub fn acceleration(&self, t: f64) -> f64 {
            self.sample(t).acceleration
        }

        #[doc = $jerk_doc]
        pub fn jerk(&self, t: f64) -> f64 {
            self.sample(t).jerk
        }

        #[doc = $max_doc]
        pub fn max_abs_acceleration(&self) -> f64 {
            self.0.max_abs_acceleration()
        }
    };
}

/// [`TrajectoryError::NonFinite`] naming the first of the named `values`
/// that is NaN or infinite.
fn check_finite(values: &[(&'static str, f64)]) -> Result<(), TrajectoryError> {
    match values.iter().find(|(_, value)| !value.is_finite()) {
        Some(&(what, value)) => Err(TrajectoryError::NonFinite { what, value }),
        None => Ok(()),
    }
}

/// Cubic segment `p(t) = x0 + x1 t + x2 t² + x3 t³` on `[0, T]` from position
/// and velocity at both ends (4 conditions; the acceleration is not
/// controlled).
///
/// Evaluation clamps `t` into `[0, T]` (NaN counts as 0): outside the
/// segment every quantity, velocity and acceleration included, is the one at
/// the nearer end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cubic(Poly<4>);

impl Cubic {
    /// The cubic with `p(0) = p0, p'(0) = v0, p(T) = p1, p'(T) = v1`.
    ///
    /// Errors: [`TrajectoryError::InvalidDuration`] unless `T` is finite and
    /// positive, [`TrajectoryError::NonFinite`] for a NaN or infinite value,
    /// [`TrajectoryError::Overflow`] if the derivatives would not fit an f64.
    pub fn new(p0: f64, v0: f64, p1: f64, v1: f64, duration: f64) -> Result<Self, TrajectoryError> {
        let t = check_duration(duration)?;
        check_finite(&[("p0", p0), ("v0", v0), ("p1", p1), ("v1", v1)])?;
        let inv = 1.0 / t;
        let h = p1 - p0;
        let (w0, w1) = (v0 * t, v1 * t);
        // normalised time u = t/T: p = p0 + w0 u + b2 u² + b3 u³
        let b2 = 3.0 * h - 2.0 * w0 - w1;
        let b3 = -2.0 * h + w0 + w1;
        // the reversed segment q(τ) = p(T - τ) in u' = τ/T, same formulas
        let e2 = -3.0 * h + 2.0 * w1 + w0;
        let e3 = 2.0 * h - w1 - w0;
        let inv2 = inv * inv;
        let inv3 = inv2 * inv;
        Poly {
            duration: t,
            head: [p0, v0, b2 * inv2, b3 * inv3],
            tail: [p1, v1, e2 * inv2, -e3 * inv3],
        }
        .checked()
        .map(Cubic)
    }

    segment_evaluation! {
        jerk: " p'''(t), constant",
        max_abs_acceleration: " Largest |p''| on `[0, T]` (at an end: the acceleration is linear).",
    }
}

/// Quintic segment `p(t) = x0 + x1 t + ... + x5 t⁵` on `[0, T]` from position,
/// velocity and acceleration at both ends (paper eqs. 15-18).
///
/// Evaluation clamps `t` into `[0, T]` (NaN counts as 0): outside the
/// segment every quantity, velocity and acceleration included, is the one at
/// the nearer end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quintic(Poly<6>);

impl Quintic {
    pub(crate) const ZERO: Self = Quintic(Poly::ZERO);

    /// The quintic with `p(0) = p0, p'(0) = v0, p''(0) = a0, p(T) = p1,
    /// p'(T) = v1, p''(T) = a1`.
    ///
    /// Errors: [`TrajectoryError::InvalidDuration`] unless `T` is finite and
    /// positive, [`TrajectoryError::NonFinite`] for a NaN or infinite value,
    /// [`TrajectoryError::Overflow`] if the derivatives would not fit an f64.
    pub fn new(
        p0: f64,
        v0: f64,
        a0: f64,
        p1: f64,
        v1: f64,
        a1: f64,
        duration: f64,
    ) -> Result<Self, TrajectoryError> {
        let t = check_duration(duration)?;
        check_finite(&[("p0", p0), ("v0", v0), ("a0", a0), ("p1", p1), ("v1", v1), ("a1", a1)])?;
        let inv = 1.0 / t;
        let h = p1 - p0;
        let (w0, w1) = (v0 * t, v1 * t);
        let (g0, g1) = (a0 * t * t, a1 * t * t);
        // normalised time u = t/T: p = p0 + w0 u + g0/2 u² + b3 u³ + b4 u⁴ + b5 u⁵
        let b = quintic_normalised(h, w0, w1, g0, g1);
        // the reversed segment q(τ) = p(T - τ): ends swapped, velocities negated
        let e = quintic_normalised(-h, -w1, -w0, g1, g0);
        let inv2 = inv * inv;
        let inv3 = inv2 * inv;
        let inv4 = inv2 * inv2;
        let inv5 = inv4 * inv;
        Poly {
            duration: t,
            head: [p0, v0, 0.5 * a0, b[0] * inv3, b[1] * inv4, b[2] * inv5],
            // (t - T)^k = (-τ)^k: odd reversed coefficients change sign
            tail: [p1, v1, 0.5 * a1, -e[0] * inv3, e[1] * inv4, -e[2] * inv5],
        }
        .checked()
        .map(Quintic)
    }

    /// Rest to rest: `p(0) = p0, p(T) = p1`, zero velocity and acceleration at
    /// both ends; `p = p0 + (p1 - p0)(10u³ - 15u⁴ + 6u⁵)`, `u = t/T`.
    pub fn rest_to_rest(p0: f64, p1: f64, duration: f64) -> Result<Self, TrajectoryError> {
        Self::new(p0, 0.0, 0.0, p1, 0.0, 0.0, duration)
    }

    segment_evaluation! {
        jerk: " p'''(t)",
        max_abs_acceleration: " Largest |p''| on `[0, T]`, exactly: at an end or at a root of \
                               the (quadratic) jerk.",
    }
}

/// `[b3, b4, b5]` of the quintic in normalised time `u = t/T` with
/// `p(0) = 0`, `p(1) = h`, `p'(0) = w0`, `p'(1) = w1`, `p''(0) = g0`,
/// `p''(1) = g1` (derivatives with respect to u).
fn quintic_normalised(h: f64, w0: f64, w1: f64, g0: f64, g1: f64) -> [f64; 3] {
    [
        10.0 * h - 6.0 * w0 - 4.0 * w1 - 1.5 * g0 + 0.5 * g1,
        -15.0 * h + 8.0 * w0 + 7.0 * w1 + 1.5 * g0 - g1,
        6.0 * h - 3.0 * w0 - 3.0 * w1 - 0.5 * g0 + 0.5 * g1,
    ]
}
