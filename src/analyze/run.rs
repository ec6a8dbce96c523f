//! What the CLI adds to the runtime's analysis loop
//! ([`robodyn::analysis::PathAnalysis`]): the scenario's loads as
//! [`LoadCase`]s, an observer that feeds the `--out` recorder and the
//! progress bar, and the results as the report wants them.

use super::output::Recorder;
use super::progress::Progress;
use robodyn::analysis::{
    JointStatistics, LimitViolation, Load, LoadCase, PathAnalysis, PathError, PathSampler,
};
use robodyn::lanes::F64x4;
use robodyn::model::JointLimits;
use robodyn::nalgebra::Vector3;
use robodyn::trajectory::Profile;
use robodyn::Dynamics;

/// What one load gave over the whole path.
#[derive(Clone, Debug)]
pub struct LoadResult {
    pub joints: Vec<JointStatistics>,
    pub violations: Vec<LimitViolation>,
}

/// Why a run stopped.
#[derive(Debug)]
pub enum RunError {
    /// a sample failed (out of reach, singular, non-finite torque)
    Path(PathError),
    /// writing the time series failed
    Output(String),
}

impl From<PathError> for RunError {
    fn from(e: PathError) -> Self {
        RunError::Path(e)
    }
}

/// What the loop needs besides the dynamics and the path.
pub struct Context<'a> {
    pub loads: &'a [Load],
    /// the gravity the payloads feel, world frame
    pub gravity_world: Vector3<f64>,
    pub samples: usize,
    pub limits: &'a [JointLimits],
    pub recorder: Option<&'a mut Recorder>,
    pub progress: &'a mut Progress,
}

/// A joint-space path as the scenario gives it: every joint from `from`
/// to `to`, in proportion, along `profile` (over the largest travel; run
/// as [`robodyn::trajectory::JointLine`]).
#[derive(Clone, Debug)]
pub struct JointPath {
    pub from: Vec<f64>,
    pub to: Vec<f64>,
    pub profile: Profile,
}

/// Runs `path` with `dynamics` through [`PathAnalysis`].
pub fn run<const N: usize, D: Dynamics<N, F64x4>, P: PathSampler<N>>(
    dynamics: &D,
    path: &mut P,
    ctx: Context<'_>,
) -> Result<Vec<LoadResult>, RunError> {
    let mut limits = [JointLimits::default(); N];
    for (l, given) in limits.iter_mut().zip(ctx.limits) {
        *l = *given;
    }
    let mut cases: Vec<LoadCase<N>> =
        ctx.loads.iter().map(|load| LoadCase::with_limits(*load, limits)).collect();
    let analysis = PathAnalysis::new(dynamics, ctx.gravity_world).with_samples(ctx.samples);
    let mut recorder = ctx.recorder;
    let progress = ctx.progress;
    // The first write error; the rest of the run is not written.
    let mut output_error: Option<String> = None;
    analysis.run(path, &mut cases, |point| {
        if let (Some(rec), None) = (recorder.as_deref_mut(), &output_error) {
            let s = point.sample;
            let written = rec
                .kinematics(
                    point.index,
                    s.t,
                    &point.tool.motion.position,
                    s.q.as_slice(),
                    s.qd.as_slice(),
                    s.qdd.as_slice(),
                )
                .and_then(|()| {
                    point.cases.iter().enumerate().try_for_each(|(i, case)| {
                        let energy = case.statistics.cumulative_energy();
                        rec.load_row(i, case.torque.as_slice(), energy.as_slice())
                    })
                });
            output_error = written.err();
        }
        progress.tick(point.index + 1);
    })?;
    progress.finish();
    if let Some(e) = output_error {
        return Err(RunError::Output(e));
    }
    Ok(cases
        .iter()
        .map(|c| LoadResult {
            joints: c.statistics.joints().to_vec(),
            violations: c.statistics.violations().collect(),
        })
        .collect())
}
