//! Per-joint statistics along a sampled path, and joint-limit checks.
//!
//! [`PathStatistics`] is fed samples `(t, q, qd, qdd, tau)` in time order and
//! keeps, per joint,
//!
//! - the largest `|qd|`, `|qdd|`, `|tau|` and the range of `q`;
//! - the power `P_i = tau_i qd_i`: its peak `|P_i|`, the energy
//!   `E_i = ∫ |P_i| dt` (the work the actuator does, never negative, the
//!   seed paper's "cumulative energy") and the net work `∫ P_i dt`;
//! - the RMS torque `sqrt(∫ tau_i² dt / T)`, `T` the time from the first
//!   sample to the last;
//! - the worst violation of each [`JointLimits`] bound.
//!
//! Integrals use the trapezoidal rule on the sampled values: the energy is
//! the trapezoid of `|P|` *at the samples* (`(|P_k| + |P_k+1|) dt / 2`), so it
//! is exact when the power is linear with one sign between samples and
//! over-estimates a step where `P` changes sign (by at most
//! `dt max(|P_k|, |P_k+1|) / 2`). With a single sample, `T = 0`, the
//! integrals are 0 and the RMS torque is that sample's `|tau|`.
//!
//! Everything lives in fixed-size arrays: no allocation.

use crate::all_finite;
use core::fmt;
use nalgebra::SVector;
use robodyn_core::model::JointLimits;

/// What a sample was rejected for; the statistics are left unchanged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SampleError {
    /// a NaN or infinity in the time or a joint value
    NonFinite {
        /// the sample's time (possibly itself not finite)
        t: f64,
    },
    /// the time is before the previous sample's
    TimeOrder {
        /// the previous sample's time, s
        previous: f64,
        /// this sample's time, s
        t: f64,
    },
}

impl fmt::Display for SampleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            SampleError::NonFinite { t } => {
                write!(f, "sample at t = {t:.3} s: non-finite joint value (NaN or infinity)")
            }
            SampleError::TimeOrder { previous, t } => write!(
                f,
                "sample at t = {t:.6} s comes before the previous one at t = {previous:.6} s"
            ),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for SampleError {}

/// Which bound of [`JointLimits`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LimitKind {
    /// `q` outside `[lower, upper]`
    Position,
    /// `|qd|` above the bound
    Velocity,
    /// `|qdd|` above the bound
    Acceleration,
    /// `|tau|` above the bound
    Effort,
}

impl LimitKind {
    /// All four, in [`LimitKind::index`] order.
    pub const ALL: [LimitKind; 4] =
        [LimitKind::Position, LimitKind::Velocity, LimitKind::Acceleration, LimitKind::Effort];

    /// 0..4, as [`LimitKind::ALL`].
    pub fn index(self) -> usize {
        match self {
            LimitKind::Position => 0,
            LimitKind::Velocity => 1,
            LimitKind::Acceleration => 2,
            LimitKind::Effort => 3,
        }
    }

    fn name(self) -> &'static str {
        match self {
            LimitKind::Position => "position",
            LimitKind::Velocity => "velocity",
            LimitKind::Acceleration => "acceleration",
            LimitKind::Effort => "effort",
        }
    }
}

/// The worst excess over one bound of one joint along the samples seen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LimitViolation {
    /// 0-based joint index (messages print it 1-based, as a D-H table)
    pub joint: usize,
    /// which bound
    pub kind: LimitKind,
    /// the value at the worst sample, signed (`q`, `qd`, `qdd` or `tau`)
    pub value: f64,
    /// the bound it exceeded: the lower or upper position bound it is beyond,
    /// or the `|.|` bound
    pub limit: f64,
    /// time of the worst sample, s
    pub time: f64,
    /// time of the first violating sample, s
    pub first_time: f64,
    /// number of violating samples
    pub samples: usize,
}

impl LimitViolation {
    /// How far beyond the bound the worst value is (positive).
    pub fn excess(&self) -> f64 {
        match self.kind {
            LimitKind::Position if self.value < self.limit => self.limit - self.value,
            LimitKind::Position => self.value - self.limit,
            _ => libm::fabs(self.value) - self.limit,
        }
    }
}

impl fmt::Display for LimitViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (what, unit) = match self.kind {
            LimitKind::Position => ("q", "rad or m"),
            LimitKind::Velocity => ("qd", "rad/s or m/s"),
            LimitKind::Acceleration => ("qdd", "rad/s² or m/s²"),
            LimitKind::Effort => ("tau", "N·m or N"),
        };
        let bound = match self.kind {
            LimitKind::Position if self.value < self.limit => "below the lower bound",
            LimitKind::Position => "above the upper bound",
            _ => "above the bound",
        };
        write!(
            f,
            "joint {} {} limit: {} = {:.4} {} {:.4} ({}) at t = {:.3} s, exceeded in {} sample{} \
             from t = {:.3} s",
            self.joint + 1,
            self.kind.name(),
            what,
            self.value,
            bound,
            self.limit,
            unit,
            self.time,
            self.samples,
            if self.samples == 1 { "" } else { "s" },
            self.first_time
        )
    }
}

/// The statistics of one joint over the samples seen so far.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct JointStatistics {
    /// smallest `q`
    pub min_position: f64,
    /// largest `q`
    pub max_position: f64,
    /// largest `|qd|`
    pub max_velocity: f64,
    /// largest `|qdd|`
    pub max_acceleration: f64,
    /// largest `|tau|`
    pub max_torque: f64,
    /// `sqrt(∫ tau² dt / T)` (trapezoidal); `|tau|` of the only sample when `T = 0`
    pub rms_torque: f64,
    /// largest `|tau qd|`, W
    pub peak_power: f64,
    /// `∫ |tau qd| dt` (trapezoid of `|P|` at the samples), J
    pub energy: f64,
    /// `∫ tau qd dt` (trapezoidal), J: the net mechanical work done by the joint
    pub net_work: f64,
}

/// Running statistics of an `N`-joint path: push samples in time order, read
/// [`PathStatistics::joints`] and [`PathStatistics::cumulative_energy`] at
/// any point (after every sample for a time series). See the
/// [module documentation](self).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathStatistics<const N: usize> {
    limits: [JointLimits; N],
    /// any bound given at all
    checks_limits: bool,
    samples: usize,
    start_time: f64,
    last_time: f64,
    running: Running<N>,
    /// the worst violation of each bound of each joint, in [`LimitKind::ALL`] order
    violations: [[Option<LimitViolation>; 4]; N],
}

/// What [`PathStatistics`] accumulates, one array per quantity (joint `i`
/// at index `i`): `push` updates each quantity of all joints in one loop,
/// which the compiler runs on SIMD lanes. (With an array of per-joint
/// structs and nalgebra's iterators a call took four times the
/// instructions: 1,360 against 380 for six joints, callgrind on
/// `benches/analysis.rs`.)
#[derive(Clone, Copy, Debug, PartialEq)]
struct Running<const N: usize> {
    min_position: [f64; N],
    max_position: [f64; N],
    max_velocity: [f64; N],
    max_acceleration: [f64; N],
    max_torque: [f64; N],
    peak_power: [f64; N],
    /// `∫ |tau qd| dt`
    energy: [f64; N],
    /// `∫ tau qd dt`
    net_work: [f64; N],
    /// `∫ tau² dt`
    torque_squared: [f64; N],
    /// `tau` and `qd` of the previous sample
    last_tau: [f64; N],
    last_qd: [f64; N],
}

impl<const N: usize> Running<N> {
    const ZERO: Self = Running {
        min_position: [0.0; N],
        max_position: [0.0; N],
        max_velocity: [0.0; N],
        max_acceleration: [0.0; N],
        max_torque: [0.0; N],
        peak_power: [0.0; N],
        energy: [0.0; N],
        net_work: [0.0; N],
        torque_squared: [0.0; N],
        last_tau: [0.0; N],
        last_qd: [0.0; N],
    };
}

impl<const N: usize> Default for PathStatistics<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> PathStatistics<N> {
    /// Empty, no limits checked.
    pub fn new() -> Self {
        Self::with_limits([JointLimits::default(); N])
    }

    /// Empty, checking `limits` (joint `i`'s bounds in `limits[i]`).
    pub fn with_limits(limits: [JointLimits; N]) -> Self {
        let checks_limits = limits.iter().any(|l| {
            l.position.is_some()
                || l.velocity.is_some()
                || l.acceleration.is_some()
                || l.effort.is_some()
        });
        PathStatistics {
            limits,
            checks_limits,
            samples: 0,
            start_time: 0.0,
            last_time: 0.0,
            running: Running::ZERO,
            violations: [[None; 4]; N],
        }
    }

    /// The limits checked.
    pub fn limits(&self) -> &[JointLimits; N] {
        &self.limits
    }

    /// Adds the sample at time `t` (s, not before the previous sample's; an
    /// equal time adds nothing to the integrals). A sample with a non-finite
    /// value or out of time order is rejected and changes nothing.
    pub fn push(
        &mut self,
        t: f64,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> Result<(), SampleError> {
        // Slices, not nalgebra's iterators, and one loop per quantity: this
        // runs for every sample of every load, and each loop runs on SIMD
        // lanes.
        let (q, qd, qdd, tau) = (q.as_slice(), qd.as_slice(), qdd.as_slice(), tau.as_slice());
        if !(t.is_finite() & all_finite(q) & all_finite(qd) & all_finite(qdd) & all_finite(tau)) {
            return Err(SampleError::NonFinite { t });
        }
        if self.samples > 0 && t < self.last_time {
            return Err(SampleError::TimeOrder { previous: self.last_time, t });
        }
        let first = self.samples == 0;
        let r = &mut self.running;
        if first {
            update(&mut r.min_position, q, |_, q| q);
            update(&mut r.max_position, q, |_, q| q);
        }
        let half_dt = 0.5 * (t - self.last_time);
        let mut power = [0.0; N];
        let mut previous_power = [0.0; N];
        for (((p, p0), (&tau, &qd)), (&tau0, &qd0)) in power
            .iter_mut()
            .zip(&mut previous_power)
            .zip(tau.iter().zip(qd))
            .zip(r.last_tau.iter().zip(&r.last_qd))
        {
            *p = tau * qd;
            *p0 = tau0 * qd0;
        }
        // The integrals start at the second sample.
        if !first {
            for ((e, p0), p) in r.energy.iter_mut().zip(&previous_power).zip(&power) {
                *e += half_dt * (libm::fabs(*p0) + libm::fabs(*p));
            }
            for ((w, p0), p) in r.net_work.iter_mut().zip(&previous_power).zip(&power) {
                *w += half_dt * (p0 + p);
            }
            for ((s, tau0), tau) in r.torque_squared.iter_mut().zip(&r.last_tau).zip(tau) {
                *s += half_dt * (tau0 * tau0 + tau * tau);
            }
        }
        update(&mut r.min_position, q, f64::min);
        update(&mut r.max_position, q, f64::max);
        update(&mut r.max_velocity, qd, |m, qd| m.max(libm::fabs(qd)));
        update(&mut r.max_acceleration, qdd, |m, qdd| m.max(libm::fabs(qdd)));
        update(&mut r.max_torque, tau, |m, tau| m.max(libm::fabs(tau)));
        update(&mut r.peak_power, &power, |m, p| m.max(libm::fabs(p)));
        update(&mut r.last_tau, tau, |_, tau| tau);
        update(&mut r.last_qd, qd, |_, qd| qd);
        if self.checks_limits {
            let joints = self.violations.iter_mut().zip(&self.limits).enumerate();
            let values = q.iter().zip(qd).zip(qdd).zip(tau);
            for ((i, (violations, limits)), (((&q, &qd), &qdd), &tau)) in joints.zip(values) {
                check_limits(violations, limits, i, t, [q, qd, qdd, tau]);
            }
        }
        if first {
            self.start_time = t;
        }
        self.last_time = t;
        self.samples += 1;
        Ok(())
    }

    /// Number of samples accepted.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// Time of the first sample, s (0 before any).
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// Time from the first sample to the last, s.
    pub fn duration(&self) -> f64 {
        if self.samples == 0 {
            0.0
        } else {
            self.last_time - self.start_time
        }
    }

    /// The statistics of joint `i` (0-based), `None` out of range.
    pub fn joint(&self, i: usize) -> Option<JointStatistics> {
        let r = &self.running;
        let at = |quantity: &[f64; N]| quantity.get(i).copied();
        let duration = self.duration();
        let last_tau = at(&r.last_tau)?;
        let rms_torque = if duration > 0.0 {
            libm::sqrt((at(&r.torque_squared)? / duration).max(0.0))
        } else if self.samples > 0 {
            libm::fabs(last_tau)
        } else {
            0.0
        };
        Some(JointStatistics {
            min_position: at(&r.min_position)?,
            max_position: at(&r.max_position)?,
            max_velocity: at(&r.max_velocity)?,
            max_acceleration: at(&r.max_acceleration)?,
            max_torque: at(&r.max_torque)?,
            rms_torque,
            peak_power: at(&r.peak_power)?,
            energy: at(&r.energy)?,
            net_work: at(&r.net_work)?,
        })
    }

    /// The statistics of every joint.
    pub fn joints(&self) -> [JointStatistics; N] {
        let mut out = [JointStatistics::default(); N];
        for (i, o) in out.iter_mut().enumerate() {
            if let Some(s) = self.joint(i) {
                *o = s;
            }
        }
        out
    }

    /// `∫ |P_i| dt` up to the last sample, per joint, J: write it after every
    /// [`PathStatistics::push`] for a cumulative-energy time series.
    pub fn cumulative_energy(&self) -> SVector<f64, N> {
        SVector::from(self.running.energy)
    }

    /// The sum over the joints of [`PathStatistics::cumulative_energy`], J.
    pub fn total_energy(&self) -> f64 {
        self.running.energy.iter().sum()
    }

    /// The worst violation of one bound of joint `i` (0-based), if any.
    pub fn violation(&self, joint: usize, kind: LimitKind) -> Option<LimitViolation> {
        self.violations.get(joint).and_then(|v| v.get(kind.index()).copied().flatten())
    }

    /// Every violated bound, joint by joint, in [`LimitKind::ALL`] order.
    pub fn violations(&self) -> impl Iterator<Item = LimitViolation> + '_ {
        self.violations.iter().flat_map(|joint| joint.iter().flatten().copied())
    }

    /// Whether any bound was exceeded.
    pub fn has_violations(&self) -> bool {
        self.violations().next().is_some()
    }
}

/// `out[i] = f(out[i], x[i])` for every joint `i`.
#[inline(always)]
fn update<const N: usize>(out: &mut [f64; N], x: &[f64], f: impl Fn(f64, f64) -> f64) {
    for (out, &x) in out.iter_mut().zip(x) {
        *out = f(*out, x);
    }
}

/// `(bound, |x| - bound)` when `|x|` exceeds `bound`.
fn excess(x: f64, bound: f64) -> Option<(f64, f64)> {
    let by = libm::fabs(x) - bound;
    if by > 0.0 {
        Some((bound, by))
    } else {
        None
    }
}

/// Records in `violations` (one joint's, [`LimitKind::ALL`] order) the
/// bounds of `limits` that `values` (`q`, `qd`, `qdd`, `tau` of joint `joint`
/// at time `t`) exceed.
fn check_limits(
    violations: &mut [Option<LimitViolation>; 4],
    limits: &JointLimits,
    joint: usize,
    t: f64,
    values: [f64; 4],
) {
    let [q, qd, qdd, tau] = values;
    let bounds = [
        limits.position.and_then(|[lower, upper]| {
            if q < lower {
                Some((lower, lower - q))
            } else if q > upper {
                Some((upper, q - upper))
            } else {
                None
            }
        }),
        limits.velocity.and_then(|b| excess(qd, b)),
        limits.acceleration.and_then(|b| excess(qdd, b)),
        limits.effort.and_then(|b| excess(tau, b)),
    ];
    let bounds = bounds.into_iter().zip(violations).zip(LimitKind::ALL.iter().zip(values));
    for ((bound, entry), (&kind, value)) in bounds {
        let Some((limit, by)) = bound else { continue };
        match entry {
            None => {
                *entry = Some(LimitViolation {
                    joint,
                    kind,
                    value,
                    limit,
                    time: t,
                    first_time: t,
                    samples: 1,
                })
            }
            Some(v) => {
                v.samples += 1;
                if by > v.excess() {
                    v.value = value;
                    v.limit = limit;
                    v.time = t;
                }
            }
        }
    }
}
