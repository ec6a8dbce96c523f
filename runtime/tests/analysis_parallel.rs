//! The analysis on several threads (`PathAnalysis::run_parallel`) against
//! the analysis on one (`PathAnalysis::run`): every observed sample, torque
//! and statistic bit for bit, the same errors, and the later parts sampled
//! on other threads (or again on the calling one, where a part's guessed
//! start was not the path's).

mod support;

use robodyn::analysis::*;
use robodyn::kinematics::{IkError, SphericalWristIk};
use robodyn::model::JointLimits;
use robodyn::nalgebra::{SVector, Vector3};
use robodyn::trajectory::JointQuintic;
use robodyn_testkit::elbow_down_start;
use std::sync::Mutex;
use std::thread::{self, ThreadId};
use support::analysis::*;

/// Table 2's loads, and a fourth with a tool force.
fn loads() -> Vec<Load> {
    vec![
        Load::NONE,
        Load::point_mass(5.0).with_tool_moment(Vector3::new(0.0, 0.0, 5.0)),
        Load::point_mass(10.0).with_tool_moment(Vector3::new(0.0, 0.0, 10.0)),
        Load::point_mass(1.0).with_tool_force(Vector3::new(3.0, -2.0, 1.0)),
    ]
}

/// Limits the scenario's joints exceed somewhere, so violations are
/// recorded too.
fn limits() -> [JointLimits; 6] {
    [JointLimits { velocity: Some(0.3), acceleration: Some(1.0), ..Default::default() }; 6]
}

/// What a run gave: every observed sample (index, joint state, tool state,
/// each load's torque and energy so far) and the final statistics, as
/// `Debug` text (exact for `f64`, and `-0.0` is not `0.0`), and the error.
#[derive(Debug, PartialEq)]
struct Outcome {
    observed: Vec<String>,
    statistics: String,
    result: Result<(), PathError>,
}

/// `path` analysed with `loads` over `samples` samples on `threads` threads
/// (`None`: `PathAnalysis::run`).
fn outcome<P: ResumableSampler<6>>(
    arm: &Arm<6>,
    mut path: P,
    loads: &[Load],
    samples: usize,
    threads: Option<usize>,
) -> (Outcome, P) {
    let analysis = PathAnalysis::new(&arm.dynamics, arm.gravity_world).with_samples(samples);
    let mut cases: Vec<LoadCase<6>> =
        loads.iter().map(|load| LoadCase::with_limits(*load, limits())).collect();
    let mut observed = Vec::new();
    let observe = |point: &PathPoint<'_, 6>| {
        let cases: Vec<_> = point
            .cases
            .iter()
            .map(|case| (case.torque, case.statistics.cumulative_energy()))
            .collect();
        observed.push(format!("{} {:?} {:?} {:?}", point.index, point.sample, point.tool, cases));
    };
    let result = match threads {
        None => analysis.run(&mut path, &mut cases, observe),
        Some(threads) => analysis.run_parallel(&mut path, &mut cases, threads, observe),
    };
    let statistics: Vec<_> = cases.iter().map(|case| format!("{:?}", case.statistics)).collect();
    (Outcome { observed, statistics: statistics.join("\n"), result }, path)
}

/// A sampler that notes which thread took each sample time; otherwise
/// `inner`'s samples and lanes, so it continues as `inner` does.
#[derive(Clone, Copy)]
struct Noting<'a, P> {
    inner: P,
    seen: &'a Mutex<Vec<(f64, ThreadId)>>,
}

impl<'a, P> Noting<'a, P> {
    fn note(&self, times: &[f64]) {
        let mut seen = self.seen.lock().expect("no sampler thread panicked holding the notes");
        seen.extend(times.iter().map(|t| (*t, thread::current().id())));
    }
}

impl<P: PathSampler<6>> PathSampler<6> for Noting<'_, P> {
    fn duration(&self) -> f64 {
        self.inner.duration()
    }

    fn sample(&mut self, t: f64) -> Sampled<6> {
        self.note(&[t]);
        self.inner.sample(t)
    }

    fn sample_block(&mut self, times: &[f64], out: &mut [Option<Sampled<6>>]) {
        self.note(times);
        self.inner.sample_block(times, out)
    }

    fn tool_lanes(&self) -> Option<ToolLanes<'_, 6>> {
        self.inner.tool_lanes()
    }
}

impl<P: ResumableSampler<6>> ResumableSampler<6> for Noting<'_, P> {}

/// How many times each sample time was sampled, and on which threads.
fn sampled_times(seen: &Mutex<Vec<(f64, ThreadId)>>) -> Vec<(f64, Vec<ThreadId>)> {
    let mut seen = seen.lock().expect("no sampler thread panicked holding the notes").clone();
    seen.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut times: Vec<(f64, Vec<ThreadId>)> = Vec::new();
    for (t, id) in seen {
        match times.last_mut() {
            Some((last, ids)) if *last == t => ids.push(id),
            _ => times.push((t, vec![id])),
        }
    }
    times
}

#[test]
fn the_scenario_on_threads_is_the_scenario_on_one_bit_for_bit() {
    let arm = seed_scenario_arm();
    let ik = SphericalWristIk::new(&arm.kinematics).expect("the seed arm has a spherical wrist");
    let line = scenario_line();
    let start = elbow_down_start(&ik, &line.sample(0.0).pose());
    let all = loads();
    // Part sizes on and off the 256-sample floor (one part to seven), and
    // no loads at all.
    for samples in [2001, 1024, 513, 511] {
        for loads in [&all[..], &all[..0]] {
            let (one, after_one) =
                outcome(&arm, LineSampler::new(&line, &ik, &start), loads, samples, None);
            assert!(one.result.is_ok(), "{:?}", one.result);
            assert_eq!(one.observed.len(), samples);
            for threads in [0, 1, 2, 3, 8] {
                let path = LineSampler::new(&line, &ik, &start);
                let (parallel, after) = outcome(&arm, path, loads, samples, Some(threads));
                let what = format!("{samples} samples, {} loads, {threads} threads", loads.len());
                assert!(parallel == one, "{what}");
                // The sampler ends where one thread leaves it.
                assert_eq!(format!("{after:?}"), format!("{after_one:?}"), "{what}");
            }
        }
    }
}

/// The first samples of the later parts of a run of `path` on `threads`
/// threads, from which thread took which sample (each part's copy of the
/// sampler also solves the sample before the part's first): checking that
/// every other sample was taken once, the parts' samples on their own
/// thread.
fn part_starts<P: ResumableSampler<6>>(
    arm: &Arm<6>,
    path: P,
    samples: usize,
    threads: usize,
) -> Vec<usize> {
    let seen = Mutex::new(Vec::new());
    let (parallel, _) =
        outcome(arm, Noting { inner: path, seen: &seen }, &loads(), samples, Some(threads));
    assert!(parallel.result.is_ok());
    let times = sampled_times(&seen);
    assert_eq!(times.len(), samples, "every sample time, and no other");
    let mut starts = Vec::new();
    let mut on = thread::current().id();
    for (k, (t, ids)) in times.iter().enumerate() {
        match ids[..] {
            [id] => assert_eq!(id, on, "sample {k} at t = {t}"),
            [a, b] if a != b && (a == on || b == on) => {
                // The sample before a part: this part's thread, and the
                // next part's.
                on = if a == on { b } else { a };
                starts.push(k + 1);
            }
            _ => panic!("sample {k} at t = {t} taken on {ids:?}"),
        }
    }
    starts
}

#[test]
fn each_later_part_is_sampled_once_on_its_own_thread() {
    let arm = seed_scenario_arm();
    let ik = SphericalWristIk::new(&arm.kinematics).expect("the seed arm has a spherical wrist");
    let line = scenario_line();
    let start = elbow_down_start(&ik, &line.sample(0.0).pose());
    let path = LineSampler::new(&line, &ik, &start);
    for threads in [2, 3, 7] {
        let starts = part_starts(&arm, path, 2001, threads);
        assert_eq!(starts.len(), threads - 1, "{threads} threads: parts from {starts:?}");
        // Whole blocks of four samples, each part at least 200 samples.
        let mut bounds = vec![0];
        bounds.extend(&starts);
        bounds.push(2001);
        for part in bounds.windows(2) {
            assert!(part[0] % 4 == 0 && part[1] - part[0] >= 200, "{threads} threads: {bounds:?}");
        }
    }
}

/// A joint path whose joint 1 also drifts with the previous sample's
/// (`q1 += 1e-3 q1_before`): what it gives next depends on its latest
/// sample's joints, as `ResumableSampler` allows, but a copy that starts
/// mid-path from nothing guesses that sample wrong.
#[derive(Clone, Copy)]
struct Drifting<P> {
    inner: P,
    before: f64,
}

impl<P: PathSampler<6>> PathSampler<6> for Drifting<P> {
    fn duration(&self) -> f64 {
        self.inner.duration()
    }

    fn sample(&mut self, t: f64) -> Sampled<6> {
        let mut sampled = self.inner.sample(t);
        if let Ok((sample, _)) = &mut sampled {
            sample.q[0] += 1e-3 * self.before;
            self.before = sample.q[0];
        }
        sampled
    }
}

impl<P: ResumableSampler<6>> ResumableSampler<6> for Drifting<P> {}

#[test]
fn a_part_whose_start_was_guessed_wrong_is_run_again_on_the_calling_thread() {
    let arm = seed_scenario_arm();
    let q0 = SVector::<f64, 6>::new(0.1, 0.5, -0.5, 0.0, 0.3, 0.0);
    let q1 = SVector::<f64, 6>::new(1.0, -0.2, 0.4, 0.8, -0.3, 2.0);
    let path = JointQuintic::rest_to_rest(&q0, &q1, 2.0).expect("a valid joint path");
    let drifting = Drifting { inner: JointPathSampler::new(&path, &arm.kinematics), before: 0.0 };
    let (one, one_end) = outcome(&arm, drifting, &loads(), 2001, None);
    let seen = Mutex::new(Vec::new());
    let noting = Noting { inner: drifting, seen: &seen };
    let (parallel, after) = outcome(&arm, noting, &loads(), 2001, Some(2));
    assert!(parallel == one);
    assert_eq!(after.inner.before.to_bits(), one_end.before.to_bits());
    // The later part was sampled twice: on its thread (wrong), then here.
    let here = thread::current().id();
    let times = sampled_times(&seen);
    assert_eq!(times.len(), 2001);
    let later = times.iter().position(|(_, ids)| ids.len() > 1).expect("a later part") + 1;
    assert!(later > 200 && later < 1800, "the later part from sample {later}");
    for (k, (t, ids)) in times.iter().enumerate().skip(later) {
        assert_eq!(ids.len(), 2, "sample {k} at t = {t}");
        assert_eq!(ids.iter().filter(|id| **id == here).count(), 1, "sample {k} at t = {t}");
    }
}

/// A joint path that fails from time `from` on (a stand-in for an
/// unreachable pose): a function of the time alone.
#[derive(Clone, Copy)]
struct FailingFrom<P> {
    inner: P,
    from: f64,
}

impl<P: PathSampler<6>> PathSampler<6> for FailingFrom<P> {
    fn duration(&self) -> f64 {
        self.inner.duration()
    }

    fn sample(&mut self, t: f64) -> Sampled<6> {
        if t >= self.from {
            return Err(PathError {
                t,
                position: Vector3::zeros(),
                rpy: [0.0; 3],
                reason: PathFailure::Kinematics(IkError::NonFinite),
            });
        }
        self.inner.sample(t)
    }
}

impl<P: ResumableSampler<6>> ResumableSampler<6> for FailingFrom<P> {}

#[test]
fn a_failing_sample_stops_the_threads_where_it_stops_one() {
    let arm = seed_scenario_arm();
    let q1 = SVector::<f64, 6>::new(1.0, -0.2, 0.4, 0.8, -0.3, 2.0);
    let path = JointQuintic::rest_to_rest(&SVector::zeros(), &q1, 1.0).expect("a valid joint path");
    let inner = JointPathSampler::new(&path, &arm.kinematics);
    // Failing in the first part, on the sample before a later part (so
    // that the part's guess fails too), on a part's first sample, within a
    // part, and on the very last sample.
    for threads in [2, 3] {
        let mut failing = vec![0, 5, 1999, 2000];
        for start in part_starts(&arm, inner, 2001, threads) {
            failing.extend([start - 1, start, start + 1, start + 100]);
        }
        for from_sample in failing {
            let from = from_sample as f64 / 2000.0;
            let sampler = FailingFrom { inner, from };
            let (one, _) = outcome(&arm, sampler, &loads(), 2001, None);
            assert_eq!(one.observed.len(), from_sample);
            assert_eq!(one.result.unwrap_err().t, from);
            let (parallel, _) = outcome(&arm, sampler, &loads(), 2001, Some(threads));
            assert!(parallel == one, "failing from sample {from_sample}, {threads} threads");
        }
    }
}

#[test]
fn a_nan_torque_stops_the_threads_at_the_first_sample_as_it_stops_one() {
    let arm = seed_scenario_arm();
    let q1 = SVector::<f64, 6>::new(1.0, -0.2, 0.4, 0.8, -0.3, 2.0);
    let path = JointQuintic::rest_to_rest(&SVector::zeros(), &q1, 1.0).expect("a valid joint path");
    let sampler = JointPathSampler::new(&path, &arm.kinematics);
    let loads = [Load::NONE, Load::point_mass(f64::NAN)];
    let (one, _) = outcome(&arm, sampler, &loads, 2001, None);
    let (parallel, _) = outcome(&arm, sampler, &loads, 2001, Some(2));
    assert_eq!(one.result.unwrap_err().reason, PathFailure::NonFiniteTorque { load: 1 });
    assert!(parallel == one);
}
