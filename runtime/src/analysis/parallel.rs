//! The analysis on several threads ([`PathAnalysis::run_parallel`], with
//! `std`), bit for bit the analysis on one.
//!
//! The path is cut into consecutive parts, a whole number of blocks each.
//! The calling thread runs the first part as [`PathAnalysis::run`] does.
//! Each later part is sampled on a thread of its own, with its robot and
//! load torques, by a copy of the sampler that starts from the sample just
//! before the part, solved on its own ([`ResumableSampler`]: what a sampler
//! gives next depends only on its latest sample's joints). When the part
//! before has been taken, the calling thread compares that sample's joints
//! with the copy's, bit for bit: if they are the same, the part's samples
//! and torques are what one thread would have computed, and go through the
//! statistics and the observer in order; if not (the copy took another
//! branch, or its solution another turn), the part is run again on the
//! calling thread. So the statistics, the observer and the errors are
//! exactly those of [`PathAnalysis::run`].

use super::load::Load;
use super::path::{PathError, ResumableSampler, Sampled};
use super::run::{first_error, taken, BlockTorques, LoadCase, PathAnalysis, PathPoint, LANES};
use nalgebra::SVector;
use robodyn_core::lanes::F64x4;
use robodyn_core::Dynamics;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread;
use std::vec::Vec;

/// The fewest samples, on average, a part of
/// [`PathAnalysis::run_parallel`] gets: a run of `n` samples takes at most
/// `n / MIN_PART_SAMPLES` threads. A thread takes 25 to 65 µs to start on
/// the 2-core machines the project is measured on, the time of 40 to 100
/// samples of the bundled scenario, so a shorter part would not pay for
/// its thread.
pub const MIN_PART_SAMPLES: usize = 256;

/// The calling thread's part of a run, as a fraction of each other
/// thread's part (`8 / 10`): it also takes the others' samples through the
/// statistics and the observer when they are done (about a sixth of what a
/// sample costs on the bundled scenario), so that it is not left to do
/// that alone for long.
const FIRST_PART_SHARE: (usize, usize) = (8, 10);

/// What a thread gave for its part of a path.
struct Part<const N: usize, P> {
    /// the joints of the sample just before the part, as the thread's
    /// copy of the sampler solved them: the part continues these
    seed: SVector<f64, N>,
    /// the part's samples in blocks of [`LANES`] slots, as
    /// [`PathAnalysis::run`] keeps them, up to the first error
    samples: Vec<Option<Sampled<N>>>,
    /// the joint torques of each sample taken, one per load, sample after
    /// sample
    torques: Vec<SVector<f64, N>>,
    /// the copy of the sampler after the part's samples
    path: P,
}

impl<D> PathAnalysis<'_, D> {
    /// [`PathAnalysis::run`] on up to `threads` threads (the calling one
    /// and `threads - 1` more, at most one per [`MIN_PART_SAMPLES`]
    /// samples; 0 or 1: `run` itself): the same statistics, torques,
    /// observer calls (on the calling thread, in order) and errors, bit for
    /// bit. `path` ends as `run` leaves it.
    ///
    /// Allocates the later parts' samples (some 800 bytes a sample for six
    /// joints and three loads). A thread that cannot be started, or a part
    /// whose start the calling thread does not confirm, is run on the
    /// calling thread instead.
    ///
    /// It pays in a process that runs analyses again and again, with a
    /// core to spare (README, "Batches of states", has the figures). In a
    /// process that runs one (as `robodyn analyze` does), starting the
    /// first thread and touching the parts' fresh memory cost more than the
    /// second core saves, whatever the sample count: there, call
    /// [`PathAnalysis::run`], or analyse several paths at once, one path to
    /// a thread.
    pub fn run_parallel<const N: usize, P, F>(
        &self,
        path: &mut P,
        cases: &mut [LoadCase<N>],
        threads: usize,
        mut observe: F,
    ) -> Result<(), PathError>
    where
        D: Dynamics<N, F64x4> + Sync,
        P: ResumableSampler<N>,
        F: FnMut(&PathPoint<'_, N>),
    {
        let parts = (self.samples / MIN_PART_SAMPLES).clamp(1, threads.max(1));
        if parts == 1 {
            return self.run(path, cases, observe);
        }
        // Whole blocks; with weights `w(0) = 0`, `w(i) = 8 + 10 (i - 1)`,
        // part `i` runs from block `B w(i) / w(parts)` to `B w(i + 1) / w(parts)`.
        let blocks = self.samples.div_ceil(LANES);
        let (share, whole) = FIRST_PART_SHARE;
        let weight = |i: usize| if i == 0 { 0 } else { share + whole * (i - 1) };
        let bound = |i: usize| (blocks * weight(i) / weight(parts) * LANES).min(self.samples);
        let ranges: Vec<(usize, usize)> = (1..parts).map(|i| (bound(i), bound(i + 1))).collect();
        let duration = path.duration();
        let loads: Vec<Load> = cases.iter().map(|case| case.load).collect();
        let cancelled = AtomicBool::new(false);
        thread::scope(|scope| {
            let workers: Vec<_> = ranges
                .iter()
                .map(|&(start, end)| {
                    let (copy, loads, cancelled) = (path.clone(), &loads, &cancelled);
                    thread::Builder::new()
                        .name(std::format!("robodyn analysis, samples {start} to {end}"))
                        .spawn_scoped(scope, move || {
                            self.sample_part(copy, duration, (start, end), loads, cancelled)
                        })
                        .ok()
                })
                .collect();
            let first = self.run_range(path, cases, duration, 0, bound(1), &mut observe);
            let mut last = first.inspect_err(|_| cancelled.store(true, Ordering::Relaxed))?;
            for (worker, &(start, end)) in workers.into_iter().zip(&ranges) {
                let part = worker.and_then(|handle| handle.join().ok()).flatten();
                let taken = match (part, last) {
                    // (A part is cut short only by an error, or by a
                    // cancel, which comes only after an error here.)
                    (Some(part), Some(before)) if same_bits(&part.seed, &before) => {
                        let taken = self.take_part(&part, cases, start, &mut observe);
                        *path = part.path;
                        taken
                    }
                    _ => self.run_range(path, cases, duration, start, end, &mut observe),
                };
                last = taken.inspect_err(|_| cancelled.store(true, Ordering::Relaxed))?;
            }
            Ok(())
        })
    }

    /// Samples `start` to `end` on a copy of the sampler, after solving
    /// sample `start - 1` on its own: each sample and its torques with
    /// `loads`. `None` where that sample failed (the calling thread then
    /// runs the part itself).
    fn sample_part<const N: usize, P>(
        &self,
        mut path: P,
        duration: f64,
        (start, end): (usize, usize),
        loads: &[Load],
        cancelled: &AtomicBool,
    ) -> Option<Part<N, P>>
    where
        D: Dynamics<N, F64x4>,
        P: ResumableSampler<N>,
    {
        let before = path.sample(self.sample_time(duration, start.checked_sub(1)?));
        let seed = before.ok()?.0.q;
        let count = end.saturating_sub(start);
        let mut samples = Vec::with_capacity(count.div_ceil(LANES) * LANES);
        let mut torques = Vec::with_capacity(count * loads.len());
        let mut first = start;
        while first < end && !cancelled.load(Ordering::Relaxed) {
            let at = samples.len();
            samples.resize(at + LANES, None);
            let block: &mut [Option<Sampled<N>>; LANES] =
                samples.get_mut(at..).and_then(|block| block.try_into().ok())?;
            let mut block_torques = BlockTorques::ZERO;
            let range = (first, end);
            self.sample_block(&mut path, duration, range, block, loads.iter(), &mut block_torques);
            for (k, (_, tool)) in taken(block).enumerate() {
                let each = loads.iter().enumerate();
                torques.extend(each.map(|(index, load)| {
                    block_torques.of(k, index, load, tool, &self.gravity_world)
                }));
            }
            if first_error(block).is_some() {
                break;
            }
            first += LANES;
        }
        Some(Part { seed, samples, torques, path })
    }

    /// A part's samples, from sample `start`, through the statistics and
    /// the observer: the joints of the last, if there is one.
    fn take_part<const N: usize, P, F>(
        &self,
        part: &Part<N, P>,
        cases: &mut [LoadCase<N>],
        start: usize,
        observe: &mut F,
    ) -> Result<Option<SVector<f64, N>>, PathError>
    where
        F: FnMut(&PathPoint<'_, N>),
    {
        let loads = cases.len();
        let mut last = None;
        for (k, (sample, tool)) in taken(&part.samples).enumerate() {
            let torques = part.torques.get(k * loads..(k + 1) * loads).unwrap_or(&[]);
            let torque =
                |index, _: &Load| torques.get(index).copied().unwrap_or_else(SVector::zeros);
            self.take(start + k, sample, tool, cases, torque, observe)?;
            last = Some(sample.q);
        }
        match first_error(&part.samples) {
            Some(e) => Err(e),
            None => Ok(last),
        }
    }
}

/// Whether `a` and `b` hold the same numbers, bit for bit (`0.0` and
/// `-0.0` differ: a sampler may tell them apart).
fn same_bits<const N: usize>(a: &SVector<f64, N>, b: &SVector<f64, N>) -> bool {
    a.iter().zip(b.iter()).all(|(x, y)| x.to_bits() == y.to_bits())
}
