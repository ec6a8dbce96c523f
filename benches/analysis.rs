//! Wall-clock benchmark (criterion) of the default analysis, issue 5's
//! acceptance: the seed paper's scenario (method.md, Table 2) with three
//! loads and 2,001 samples, inverse kinematics and generated dynamics, no
//! plots. Targets: under 5 ms per full analysis (issue 5), then 1 ms
//! (issue 10; README "Batches of states" says where it stands).
//!
//! ```text
//! cargo bench --bench analysis                 # everything, about 20 s
//! cargo bench --bench analysis -- default      # the full analysis only
//! ```
//!
//! Benchmarks (each one whole path of 2,001 samples):
//!
//! - `analysis/default`: `PathAnalysis::run` on a `LineSampler` with the
//!   three loads of Table 2 (unloaded, 5 kg + 5 N·m, 10 kg + 10 N·m), the
//!   loop `robodyn analyze --threads 1` runs;
//! - `analysis/two_threads`: the same on two threads
//!   (`PathAnalysis::run_parallel`, bit for bit the same results); with
//!   `--bench`, it then prints the wall time of 1,000 interleaved pairs of
//!   runs, one thread then two (minimum, median, 90th percentile, and the
//!   median of the pairs' ratios): on a shared host the times of one run
//!   spread over 2x, and a mean hides which runs had a second core;
//! - `analysis/no_dynamics`: the same loop with dynamics that cost nothing
//!   (every torque zero, [`NoDynamics`]): the floor under anything the
//!   robot's dynamics could gain; with `--bench`, it then prints the wall
//!   time of 1,000 interleaved pairs, the analysis then this;
//! - `analysis/line_sampler`: the `LineSampler` alone, four samples a call
//!   as the analysis asks for them (inverse kinematics in `F64x4` lanes,
//!   joint rates, Jacobian): what the analysis spends on the path, without
//!   the dynamics, the loads and the statistics;
//! - `analysis/sampling`: the `CartesianSampler` alone (inverse kinematics,
//!   joint rates, Jacobian), no dynamics;
//! - `analysis/solve_near`: `SphericalWristIk::solve_near` alone, on the
//!   path's poses.

use criterion::Criterion;
use robodyn::analysis::{CartesianSampler, LineSampler, Load, LoadCase, PathAnalysis, PathSampler};
use robodyn::kinematics::{Kinematics, SphericalWristIk};
use robodyn::lanes::F64x4;
use robodyn::nalgebra::{Isometry3, Rotation3, SMatrix, SVector, Vector3};
use robodyn::trajectory::{CartesianLine, Profile};
use robodyn::Dynamics;
use robodyn_testkit::{elbow_down_start, robot};
use std::f64::consts::PI;
use std::hint::black_box;
use std::time::{Duration, Instant};

/// The generated dynamics of the seed arm. Its gravity is in the base frame;
/// the scenario's base only translates, so it is the world's.
#[robodyn::robot_dynamics("robots/seed_arm.yaml")]
struct SeedArm;

/// Dynamics that cost nothing: every torque, matrix and derivative zero.
/// The analysis run on it is what the analysis costs besides the robot's
/// dynamics (the loads' torques, `-J^T w`, still computed).
struct NoDynamics;

/// A joint vector of four states in lanes.
type Lanes6 = SVector<F64x4, 6>;
/// A joint matrix of four states in lanes.
type Lanes6x6 = SMatrix<F64x4, 6, 6>;

impl Dynamics<6, F64x4> for NoDynamics {
    fn inverse_dynamics(&self, _: &Lanes6, _: &Lanes6, _: &Lanes6) -> Lanes6 {
        Lanes6::zeros()
    }
    fn mass_matrix(&self, _: &Lanes6) -> Lanes6x6 {
        Lanes6x6::zeros()
    }
    fn coriolis(&self, _: &Lanes6, _: &Lanes6) -> Lanes6 {
        Lanes6::zeros()
    }
    fn gravity(&self, _: &Lanes6) -> Lanes6 {
        Lanes6::zeros()
    }
    fn friction(&self, _: &Lanes6) -> Lanes6 {
        Lanes6::zeros()
    }
    fn forward_dynamics(&self, _: &Lanes6, _: &Lanes6, _: &Lanes6) -> Lanes6 {
        Lanes6::zeros()
    }
    fn mass_matrix_inverse(&self, _: &Lanes6) -> Lanes6x6 {
        Lanes6x6::zeros()
    }
    fn inverse_dynamics_derivatives(
        &self,
        _: &Lanes6,
        _: &Lanes6,
        _: &Lanes6,
    ) -> (Lanes6x6, Lanes6x6) {
        (Lanes6x6::zeros(), Lanes6x6::zeros())
    }
}

const SAMPLES: usize = 2001;

/// Everything the analysis needs, built once.
struct Scenario {
    ik: SphericalWristIk,
    line: CartesianLine,
    start: SVector<f64, 6>,
    loads: [Load; 3],
    gravity_world: Vector3<f64>,
}

/// Prints the wall times of 1,000 pairs of runs, `one` then `two` (named
/// by the labels), after 100 pairs of warm-up.
fn interleaved<T, U>(
    (one_label, one): (&str, &dyn Fn() -> T),
    (two_label, two): (&str, &dyn Fn() -> U),
) {
    const PAIRS: usize = 1000;
    fn time<R>(run: &dyn Fn() -> R) -> f64 {
        let began = Instant::now();
        black_box(run());
        began.elapsed().as_secs_f64() * 1e3
    }
    for _ in 0..100 {
        time(one);
        time(two);
    }
    let (mut ones, mut twos, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..PAIRS {
        let (a, b) = (time(one), time(two));
        ones.push(a);
        twos.push(b);
        ratios.push(a / b);
    }
    let quantile = |v: &mut Vec<f64>, q: f64| {
        v.sort_by(f64::total_cmp);
        v[((v.len() - 1) as f64 * q) as usize]
    };
    println!("\n| analysis, {PAIRS} interleaved pairs | minimum | median | 90th percentile |");
    println!("|---|---|---|---|");
    for (label, times) in [(one_label, &mut ones), (two_label, &mut twos)] {
        let (min, median, p90) = (quantile(times, 0.0), quantile(times, 0.5), quantile(times, 0.9));
        println!("| {label} | {min:.3} | {median:.3} | {p90:.3} |");
    }
    println!("| the first over the second, per pair | | {:.2}x | |", quantile(&mut ratios, 0.5));
}

fn scenario() -> Scenario {
    let mut robot = robot("seed_arm");
    // method.md: the base 532 mm above the world origin.
    robot.base.xyz = [0.0, 0.0, 0.532];
    let kinematics = Kinematics::<6>::from_robot(&robot).expect("six joints");
    let ik = SphericalWristIk::new(&kinematics).expect("a spherical wrist");
    // Tool down, y from -0.5 to 0.5 m at x = z = 0.5 m, the paper's profile.
    let down = Rotation3::from_euler_angles(PI, 0.0, 0.0);
    let profile = Profile::two_segment_quintic(1.0, 7.29, 0.27).expect("profile");
    let line = CartesianLine::with_profile(
        Vector3::new(0.5, -0.5, 0.5),
        down,
        Vector3::new(0.5, 0.5, 0.5),
        down,
        profile,
    )
    .expect("line");
    let start = elbow_down_start(&ik, &line.sample(0.0).pose());
    let loads = [
        Load::NONE,
        Load::point_mass(5.0).with_tool_moment(Vector3::new(0.0, 0.0, 5.0)),
        Load::point_mass(10.0).with_tool_moment(Vector3::new(0.0, 0.0, 10.0)),
    ];
    Scenario { ik, line, start, loads, gravity_world: Vector3::from(robot.gravity) }
}

fn main() {
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(4))
        .sample_size(50)
        .configure_from_args();
    let s = scenario();
    let analysis = PathAnalysis::new(&SeedArm, s.gravity_world);
    assert_eq!(analysis.samples, SAMPLES);
    let run = || {
        let mut cases = s.loads.map(LoadCase::new);
        let mut path = LineSampler::new(black_box(&s.line), &s.ik, black_box(&s.start));
        analysis.run(&mut path, &mut cases, |_| {}).expect("the scenario runs");
        cases
    };
    // Sanity: the run succeeds before it is timed.
    run();

    let run_on_two = || {
        let mut cases = s.loads.map(LoadCase::new);
        let mut path = LineSampler::new(black_box(&s.line), &s.ik, black_box(&s.start));
        analysis.run_parallel(&mut path, &mut cases, 2, |_| {}).expect("the scenario runs");
        cases
    };
    assert_eq!(run_on_two(), run(), "two threads give one thread's results");

    let free = PathAnalysis::new(&NoDynamics, s.gravity_world);
    let run_without_dynamics = || {
        let mut cases = s.loads.map(LoadCase::new);
        let mut path = LineSampler::new(black_box(&s.line), &s.ik, black_box(&s.start));
        free.run(&mut path, &mut cases, |_| {}).expect("the scenario runs");
        cases
    };
    // The loads' part of the torques is all that is left of them.
    let without = run_without_dynamics();
    assert!(without.iter().all(|case| case.statistics.samples() == SAMPLES));
    assert_eq!(without[0].statistics.joints()[1].max_torque, 0.0, "no load, no torque");
    assert!(without[2].statistics.joints()[1].max_torque > 0.0, "10 kg on the tool");

    let mut group = c.benchmark_group("analysis");
    group.bench_function("default", |b| b.iter(run));
    group.bench_function("two_threads", |b| b.iter(run_on_two));
    group.bench_function("no_dynamics", |b| b.iter(run_without_dynamics));
    // `cargo test --benches` runs each benchmark once and measures nothing.
    let filter: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with('-')).collect();
    let wanted = |name: &str| filter.is_empty() || filter.iter().any(|f| f.contains(name));
    if std::env::args().any(|a| a == "--bench") {
        if wanted("two_threads") {
            interleaved(
                ("one thread (`run`), ms", &run),
                ("two threads (`run_parallel`), ms", &run_on_two),
            );
        }
        if wanted("no_dynamics") {
            interleaved(
                ("the analysis (`run`), ms", &run),
                ("the same with dynamics that cost nothing, ms", &run_without_dynamics),
            );
        }
    }

    let times: Vec<f64> =
        (0..SAMPLES).map(|k| analysis.sample_time(s.line.duration(), k)).collect();
    let sampler = CartesianSampler::new(&s.ik);
    group.bench_function("sampling", |b| {
        b.iter(|| {
            let mut previous = s.start;
            for &t in &times {
                let (sample, tool) =
                    sampler.sample(black_box(&s.line), t, &previous).expect("reachable");
                black_box(&tool);
                previous = sample.q;
            }
            previous
        })
    });

    group.bench_function("line_sampler", |b| {
        b.iter(|| {
            let mut path = LineSampler::new(black_box(&s.line), &s.ik, black_box(&s.start));
            let mut last = 0.0;
            for chunk in times.chunks(4) {
                let mut block = [None; 4];
                path.sample_block(chunk, &mut block);
                for slot in block.iter().take(chunk.len()) {
                    let (sample, tool) =
                        slot.as_ref().expect("sampled").as_ref().expect("reachable");
                    black_box(tool);
                    last = sample.q[0];
                }
            }
            last
        })
    });

    let poses: Vec<Isometry3<f64>> = times.iter().map(|&t| s.line.sample(t).pose()).collect();
    group.bench_function("solve_near", |b| {
        b.iter(|| {
            let mut previous = s.start;
            for pose in &poses {
                previous = s.ik.solve_near(black_box(pose), &previous).expect("reachable");
            }
            previous
        })
    });
    group.finish();
    c.final_summary();
}
