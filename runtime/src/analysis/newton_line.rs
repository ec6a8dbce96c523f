//! A Cartesian line for any 6-joint arm ([`NewtonLineSampler`]): each
//! sample's joints by Newton's method from the sample before
//! ([`Kinematics::solve_near_numerically`]), for the arms whose inverse
//! kinematics has no closed form (a UR5's wrist axes do not meet).

use super::path::{failure, sampled, twists, PathSampler, Sampled};
use crate::kinematics::{IkError, Kinematics, ToolRates};
use crate::trajectory::CartesianLine;
use nalgebra::SVector;

/// The largest joint step (rad, or m) between two times Newton's method
/// continues across; a longer one is split in half, again and again.
/// Along a path the joints move far less than this between samples, so a
/// longer step means the solution jumped to another branch.
const MAX_JOINT_STEP: f64 = 0.1;

/// How many times a step between two samples may be halved: fewer than
/// `2^(MAX_HALVINGS + 1)` solves between two samples, then
/// [`IkError::JointJump`] (or the solver's error).
const MAX_HALVINGS: u32 = 12;

/// A Cartesian line through numerical inverse kinematics: the first sample
/// from a start configuration that picks the branch (Newton's method from
/// it), each later one continuing the one before. Between two samples
/// whose joints would move more than 0.1 rad (0.1 m) the line is followed
/// through intermediate poses, so the solution stays on its branch however
/// far apart the samples are; where it still jumps, or Newton's method
/// does not converge (a pose out of reach), the sample is an error naming
/// its time and pose.
///
/// The joint rates are `qd = J^-1 xd` and `qdd = J^-1 (xdd - Jd qd)` by LU
/// with the conditioning check of [`Kinematics::joint_rates`]: a singular
/// configuration is an [`IkError::SingularJacobian`]. Slower than
/// [`LineSampler`](super::LineSampler)'s closed form, one sample at a time.
#[derive(Clone, Copy, Debug)]
pub struct NewtonLineSampler<'a> {
    line: &'a CartesianLine,
    kinematics: &'a Kinematics<6>,
    /// the latest sample's joints (before the first: the start)
    previous: SVector<f64, 6>,
    /// the latest sample's time (`None` before the first)
    previous_t: Option<f64>,
}

impl<'a> NewtonLineSampler<'a> {
    /// `line` for the arm of `kinematics`, the first pose solved from `start`.
    pub fn new(
        line: &'a CartesianLine,
        kinematics: &'a Kinematics<6>,
        start: &SVector<f64, 6>,
    ) -> Self {
        NewtonLineSampler { line, kinematics, previous: *start, previous_t: None }
    }

    /// The joints at time `to` continuing joints `q` at time `from`,
    /// halving the step where it is too long (see [`MAX_JOINT_STEP`]).
    fn follow(
        &self,
        from: f64,
        q: &SVector<f64, 6>,
        to: f64,
        halvings: u32,
    ) -> Result<SVector<f64, 6>, IkError> {
        let target = self.line.sample(to).pose();
        let solved = self.kinematics.solve_near_numerically(&target, q);
        let jump = |next: &SVector<f64, 6>| {
            let step = next - q;
            let joint = step.iamax();
            let length = step.get(joint).copied().unwrap_or(f64::INFINITY).abs();
            (length > MAX_JOINT_STEP).then_some(IkError::JointJump { joint, step: length })
        };
        let failed = match solved {
            Ok(next) => match jump(&next) {
                None => return Ok(next),
                Some(e) => e,
            },
            Err(e) => e,
        };
        if halvings == 0 || from == to {
            return Err(failed);
        }
        let middle = 0.5 * (from + to);
        let q_middle = self.follow(from, q, middle, halvings - 1)?;
        self.follow(middle, &q_middle, to, halvings - 1)
    }
}

impl PathSampler<6> for NewtonLineSampler<'_> {
    fn duration(&self) -> f64 {
        self.line.duration()
    }

    fn sample(&mut self, t: f64) -> Sampled<6> {
        let c = self.line.sample(t);
        if !t.is_finite() {
            return Err(failure(t, &c, IkError::NonFinite));
        }
        let q = match self.previous_t {
            // The start only picks the branch: Newton's method from it, however far.
            None => self.kinematics.solve_near_numerically(&c.pose(), &self.previous),
            Some(from) => self.follow(from, &self.previous, t, MAX_HALVINGS),
        }
        .map_err(|e| failure(t, &c, e))?;
        let (xd, xdd) = twists(&c);
        let (qd, qdd) =
            self.kinematics.joint_rates(&q, &xd, &xdd).map_err(|e| failure(t, &c, e))?;
        let rates = ToolRates { qd, qdd, jacobian: self.kinematics.jacobian(&q), solved: true };
        let position = self.kinematics.forward(&q).translation.vector;
        let sample = sampled(t, &c, q, &rates, position, (xd, xdd));
        if sample.is_ok() {
            (self.previous, self.previous_t) = (q, Some(t));
        }
        sample
    }
}
