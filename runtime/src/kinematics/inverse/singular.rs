//! Singular configurations: how close a configuration is to each, the
//! branch it belongs to, and joint rates that report a singularity instead
//! of returning unbounded rates.

use super::structure::sign;
use super::{Branch, SphericalWristIk};
use crate::all_finite;
use crate::kinematics::error::{IkError, Singularity};
use nalgebra::{SVector, Vector6};

/// How close a configuration is to each singularity of the structure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingularityMeasures {
    /// sine of the angle between axes 4 and 6 (`sin theta5`); 0 at the wrist singularity
    pub sin_q5: f64,
    /// sine of the elbow angle; 0 with the arm stretched or folded
    pub sin_elbow: f64,
    /// cosine of the elbow angle, signed so that +1 is fully stretched
    pub cos_elbow: f64,
    /// signed distance (m) of the wrist centre from the plane through axis 1
    /// parallel to axis 2; 0 at the shoulder singularity
    pub shoulder_distance: f64,
}

impl SingularityMeasures {
    /// The branch these measures' configuration belongs to: the sides of
    /// the three singularities it is on.
    pub fn branch(&self) -> Branch {
        Branch {
            shoulder_flipped: self.shoulder_distance < 0.0,
            elbow_flipped: self.sin_elbow < 0.0,
            wrist_flipped: self.sin_q5 < 0.0,
        }
    }
}

impl SphericalWristIk {
    /// The branch a configuration belongs to.
    pub fn branch_of(&self, q: &SVector<f64, 6>) -> Branch {
        self.measures(q).branch()
    }

    /// How close `q` is to each singularity.
    pub fn measures(&self, q: &SVector<f64, 6>) -> SingularityMeasures {
        let g = &self.geometry;
        let [_, offset2, offset3, _, offset5, _] = g.offsets;
        let (theta2, theta3, theta5) = (q[1] + offset2, q[2] + offset3, q[4] + offset5);
        let beta = theta3 + g.phi;
        let (sb, cb) = libm::sincos(beta);
        let (s2, c2) = libm::sincos(theta2);
        let along = g.a3 + g.forearm * cb;
        let across = g.c3 * g.forearm * sb;
        let x = g.a2 + along * c2 - across * s2;
        SingularityMeasures {
            sin_q5: libm::sin(theta5),
            sin_elbow: sb,
            cos_elbow: cb * sign(g.a3),
            shoulder_distance: x,
        }
    }

    /// The singularity `q` is in, if any (within the singularity tolerance), as
    /// the error the joint-rate functions return; wrist first, then elbow, then
    /// shoulder.
    pub fn singularity(&self, q: &SVector<f64, 6>) -> Option<IkError> {
        self.singularity_of(&self.measures(q))
    }

    /// [`SphericalWristIk::singularity`] from the measures of a configuration.
    pub fn singularity_of(&self, m: &SingularityMeasures) -> Option<IkError> {
        if below(m.sin_q5, self.tolerance) {
            Some(IkError::WristSingularity { sin_q5: m.sin_q5 })
        } else if below(m.sin_elbow, self.tolerance) {
            Some(IkError::ElbowSingularity { sin_elbow: m.sin_elbow, stretched: m.cos_elbow > 0.0 })
        } else if below(m.shoulder_distance, self.tolerance * self.reach()) {
            Some(IkError::ShoulderSingularity { distance: m.shoulder_distance })
        } else {
            None
        }
    }

    /// Whether a path changed branch ([`SphericalWristIk::branch_of`])
    /// between two of its configurations (their measures, `before` and
    /// `after`): [`IkError::BranchChange`] naming the first measure that
    /// flipped, wrist, then elbow, then shoulder. A continuous path changes
    /// branch only through a singularity, and a jump to another branch is
    /// no motion either, so this catches both between two samples, however
    /// they are spaced.
    pub fn branch_change(
        &self,
        before: &SingularityMeasures,
        after: &SingularityMeasures,
    ) -> Option<IkError> {
        let (b, a) = (before.branch(), after.branch());
        let changes = [
            (b.wrist_flipped != a.wrist_flipped, Singularity::Wrist, before.sin_q5, after.sin_q5),
            (
                b.elbow_flipped != a.elbow_flipped,
                Singularity::Elbow,
                before.sin_elbow,
                after.sin_elbow,
            ),
            (
                b.shoulder_flipped != a.shoulder_flipped,
                Singularity::Shoulder,
                before.shoulder_distance,
                after.shoulder_distance,
            ),
        ];
        changes.into_iter().find(|change| change.0).map(|(_, singularity, before, after)| {
            IkError::BranchChange { singularity, before, after }
        })
    }

    /// [`IkError::NonFinite`] for a non-finite `q`, else the singularity it
    /// is in, if any: what the joint-rate functions check before solving.
    fn check_regular(&self, q: &SVector<f64, 6>) -> Result<(), IkError> {
        if !all_finite(q.iter()) {
            return Err(IkError::NonFinite);
        }
        match self.singularity(q) {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// `qd = J^-1 xd`, or the singularity `q` is in (see
    /// [`Kinematics::joint_velocity`](crate::kinematics::Kinematics::joint_velocity)).
    pub fn joint_velocity(
        &self,
        q: &SVector<f64, 6>,
        xd: &Vector6<f64>,
    ) -> Result<SVector<f64, 6>, IkError> {
        self.check_regular(q)?;
        self.kin.joint_velocity(q, xd)
    }

    /// `qd = J^-1 xd`, `qdd = J^-1 (xdd - Jd qd)`, or the singularity `q` is in
    /// (see [`Kinematics::joint_rates`](crate::kinematics::Kinematics::joint_rates)).
    pub fn joint_rates(
        &self,
        q: &SVector<f64, 6>,
        xd: &Vector6<f64>,
        xdd: &Vector6<f64>,
    ) -> Result<(SVector<f64, 6>, SVector<f64, 6>), IkError> {
        self.check_regular(q)?;
        self.kin.joint_rates(q, xd, xdd)
    }
}

/// `|x| < tolerance`, or NaN.
fn below(x: f64, tolerance: f64) -> bool {
    x.is_nan() || libm::fabs(x) < tolerance
}
