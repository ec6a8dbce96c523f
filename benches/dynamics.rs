//! Wall-clock benchmarks (criterion): the code `#[robot_dynamics]` generates
//! against the generic run-time solver `NewtonEuler::<N>` (dynamics) and the
//! generic `Kinematics::<N>` (tool pose and Jacobian), on the same robot
//! file, the same pool of 16,384 random states and in the same run.
//!
//! ```text
//! cargo bench --bench dynamics                 # everything, about three minutes
//! cargo bench --bench dynamics -- puma560      # one robot
//! ```
//!
//! Each benchmark is `ROBOT/FUNCTION/{generated,generic}`. After the run a
//! table of median ns per call, the generic/generated ratio of the medians
//! and the paired ratio (see [`Paired`]) is printed with the clock the run
//! got (see [`effective_clock_ghz`]), and written to
//! `TARGET/criterion/robodyn-summary.json` (read by `benches/pinocchio/run.sh`).

mod common;

use common::host::{criterion_dir, effective_clock_ghz, median_ns, paired_ratio};
use common::{states, Chain12, PandaMdh, Puma560, SeedArm, State, POOL};
use criterion::{Bencher, BenchmarkId, Criterion};
use robodyn::kinematics::{Kinematics, ToolKinematics};
use robodyn::{Dynamics, NewtonEuler};
use std::hint::black_box;
use std::time::{Duration, SystemTime};

/// The benchmarked functions, in table order.
const FUNCTIONS: [&str; 9] = [
    "inverse_dynamics",
    "mass_matrix",
    "coriolis",
    "gravity",
    "forward_dynamics",
    "mass_matrix_inverse",
    "inverse_dynamics_derivatives",
    "tool_pose",
    "tool_jacobian",
];

/// One robot's benchmarks: each function, generated then generic, under
/// criterion; then, when `paired` is given, their paired ratio (see
/// [`Paired`]).
fn bench_robot<const N: usize, G: Dynamics<N> + ToolKinematics<N>>(
    c: &mut Criterion,
    name: &str,
    generated: &G,
    generic: &NewtonEuler<N>,
    kinematics: &Kinematics<N>,
    pool: &[State<N>; POOL],
    mut paired: Option<&mut Paired>,
) {
    let mut group = c.benchmark_group(name);
    // `$call` on each side, with `$d` the generated code, then `$generic`
    // (the solver or the generic kinematics).
    macro_rules! function {
        ($function:literal, $generic:ident, |$d:ident, $s:ident| $call:expr) => {{
            let on_generated = |$s: &State<N>| {
                let $d = generated;
                $call
            };
            let on_generic = |$s: &State<N>| {
                let $d = $generic;
                $call
            };
            group.bench_function(BenchmarkId::new($function, "generated"), |b| {
                cycle(b, pool, &on_generated)
            });
            group.bench_function(BenchmarkId::new($function, "generic"), |b| {
                cycle(b, pool, &on_generic)
            });
            if let Some(paired) = paired.as_deref_mut() {
                paired.measure(name, $function, pool, &on_generated, &on_generic);
            }
        }};
    }
    function!("inverse_dynamics", generic, |d, s| d.inverse_dynamics(
        black_box(&s.q),
        black_box(&s.qd),
        black_box(&s.qdd)
    ));
    function!("mass_matrix", generic, |d, s| d.mass_matrix(black_box(&s.q)));
    function!("coriolis", generic, |d, s| d.coriolis(black_box(&s.q), black_box(&s.qd)));
    function!("gravity", generic, |d, s| d.gravity(black_box(&s.q)));
    function!("forward_dynamics", generic, |d, s| d.forward_dynamics(
        black_box(&s.q),
        black_box(&s.qd),
        black_box(&s.tau)
    ));
    function!("mass_matrix_inverse", generic, |d, s| d.mass_matrix_inverse(black_box(&s.q)));
    function!("inverse_dynamics_derivatives", generic, |d, s| d.inverse_dynamics_derivatives(
        black_box(&s.q),
        black_box(&s.qd),
        black_box(&s.qdd)
    ));
    function!("tool_pose", kinematics, |k, s| k.tool_pose(black_box(&s.q)));
    function!("tool_jacobian", kinematics, |k, s| k.tool_jacobian(black_box(&s.q)));
    group.finish();
    if let Some(paired) = paired {
        paired.measure_forward_over_inverse(name, pool, generated);
    }
}

/// Walks the pool: one state per call, never the same twice in a row.
fn cycle<const N: usize, R>(
    b: &mut Bencher,
    pool: &[State<N>; POOL],
    call: &impl Fn(&State<N>) -> R,
) {
    let mut next = 0usize;
    b.iter(|| {
        let state = &pool[next % POOL];
        next = next.wrapping_add(1);
        call(state)
    })
}

fn pool<const N: usize>(seed: u64) -> Box<[State<N>; POOL]> {
    states::<N>(seed).into_boxed_slice().try_into().expect("POOL states")
}

/// `sin_cos` alone, as the generated code calls it: the floor under every
/// generated function (one call per joint whose angle matters).
fn bench_trig(c: &mut Criterion) {
    let mut rng = robodyn_testkit::Rng::new(7);
    let angles: Box<[f64; POOL]> = (0..POOL)
        .map(|_| rng.uniform(-std::f64::consts::PI, std::f64::consts::PI))
        .collect::<Vec<_>>()
        .into_boxed_slice()
        .try_into()
        .expect("POOL angles");
    let mut group = c.benchmark_group("trig");
    let mut run = |id: &str, f: fn(f64) -> (f64, f64)| {
        group.bench_function(id, |b| {
            let mut next = 0usize;
            b.iter(|| {
                let x = angles[next % POOL];
                next = next.wrapping_add(1);
                f(black_box(x))
            })
        });
    };
    run("robodyn_sin_cos", robodyn::__private::sin_cos);
    run("libm_sincos", libm_sincos);
    run("std_sin_cos", f64::sin_cos);
    // The batched call a 6-joint function makes, exactly as the generated
    // PUMA 560 inverse dynamics makes it (its five angles and a padding lane,
    // read from a state of the pool): the trigonometric floor under it.
    let states = pool::<6>(6);
    group.bench_function("robodyn_sin_cos_n6", |b| {
        let mut next = 0usize;
        b.iter(|| {
            let q = black_box(&states[next % POOL].q);
            next = next.wrapping_add(1);
            let [[_q0, q1, q2, q3, q4, q5]] = q.data.0;
            robodyn::__private::sin_cos_n([q1, q2, q3, q4, q5, 0.0])
        })
    });
    group.finish();
}

fn libm_sincos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

fn main() {
    let started = SystemTime::now();
    let clock_before = effective_clock_ghz();
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(1200))
        .sample_size(40)
        .configure_from_args();

    // `cargo test --benches` runs each benchmark once, without `--bench`, and
    // measures nothing: no paired ratios and no table then.
    let measuring = std::env::args().any(|a| a == "--bench");
    let mut paired = Paired::new(started);
    macro_rules! robot {
        ($name:literal, $type:ident, $n:literal) => {{
            let generic = common::generic::<$n>($name);
            let kinematics = common::kinematics::<$n>($name);
            let paired = if measuring { Some(&mut paired) } else { None };
            bench_robot(&mut c, $name, &$type, &generic, &kinematics, &pool::<$n>($n), paired);
        }};
    }
    for_each_robot!(robot);
    bench_trig(&mut c);
    c.final_summary();

    if measuring {
        summary(started, &paired);
        if let (Some(before), Some(after)) = (clock_before, effective_clock_ghz()) {
            println!(
                "effective clock (one dependent add per cycle): {before:.2} GHz before the \
                 benchmarks, {after:.2} GHz after"
            );
        }
    }
}

/// Generic/generated time ratios measured in interleaved bursts.
///
/// Criterion measures each benchmark for about a second, one after the
/// other. On a virtual machine whose cores share their physical cores with
/// other tenants (as this one's do: a one-add-per-cycle loop runs at
/// 1.1-3.0 GHz from one second to the next), the generated and the generic
/// benchmark of a pair can run at different clock rates, and the ratio of
/// their medians then mixes speed with luck. Here the two functions run in
/// alternating bursts (`host::paired_ratio`: 128 calls, about 10-100 µs
/// each) on the same states, and each pair of bursts gives one ratio; the
/// median of 2,000 such ratios is what the table's "paired" column reports.
struct Paired {
    /// When this run started: criterion's estimates written since then are
    /// this run's.
    since: SystemTime,
    /// `ROBOT/FUNCTION` -> median generic/generated.
    ratios: std::collections::BTreeMap<String, f64>,
    /// `ROBOT` -> median generated forward / generated inverse dynamics.
    forward_over_inverse: std::collections::BTreeMap<String, f64>,
}

impl Paired {
    fn new(since: SystemTime) -> Self {
        Self { since, ratios: Default::default(), forward_over_inverse: Default::default() }
    }

    /// [`paired_ratio`] of generic time over generated time, if criterion
    /// measured both sides in this run (so a filter such as `-- puma560` or
    /// `-- gravity` applies here too).
    fn measure<const N: usize, R>(
        &mut self,
        name: &str,
        function: &str,
        pool: &[State<N>; POOL],
        generated: &impl Fn(&State<N>) -> R,
        generic: &impl Fn(&State<N>) -> R,
    ) {
        let dir = criterion_dir();
        let measured = ["generated", "generic"].iter().all(|side| {
            median_ns(&dir, &format!("{name}/{function}/{side}"), self.since).is_some()
        });
        if !measured {
            return;
        }
        let ratio = paired_ratio(pool.as_slice(), generated, generic);
        self.ratios.insert(format!("{name}/{function}"), ratio);
    }

    /// The generated forward dynamics' time over the generated inverse
    /// dynamics' (issue 11: at most 2x), paired as above, if criterion
    /// measured both in this run.
    fn measure_forward_over_inverse<const N: usize, G: Dynamics<N>>(
        &mut self,
        name: &str,
        pool: &[State<N>; POOL],
        generated: &G,
    ) {
        let dir = criterion_dir();
        let measured = ["inverse_dynamics", "forward_dynamics"].iter().all(|function| {
            median_ns(&dir, &format!("{name}/{function}/generated"), self.since).is_some()
        });
        if !measured {
            return;
        }
        let inverse = |s: &State<N>| {
            generated.inverse_dynamics(black_box(&s.q), black_box(&s.qd), black_box(&s.qdd))
        };
        let forward = |s: &State<N>| {
            generated.forward_dynamics(black_box(&s.q), black_box(&s.qd), black_box(&s.tau))
        };
        let ratio = paired_ratio(pool.as_slice(), inverse, forward);
        self.forward_over_inverse.insert(name.to_string(), ratio);
    }

    fn get(&self, name: &str, function: &str) -> Option<f64> {
        self.ratios.get(&format!("{name}/{function}")).copied()
    }
}

fn summary(since: SystemTime, paired: &Paired) {
    let dir = criterion_dir();
    let mut table = String::new();
    let mut robots = serde_json::Map::new();
    let mut header = false;
    for name in ["seed_arm", "puma560", "panda_mdh", "chain12"] {
        let mut functions = serde_json::Map::new();
        for function in FUNCTIONS {
            let generated = median_ns(&dir, &format!("{name}/{function}/generated"), since);
            let generic = median_ns(&dir, &format!("{name}/{function}/generic"), since);
            let (Some(generated), Some(generic)) = (generated, generic) else { continue };
            if !header {
                table.push_str(&format!(
                    "{:<11} {:<28} {:>12} {:>12} {:>19} {:>8}\n",
                    "robot",
                    "function",
                    "generated ns",
                    "generic ns",
                    "generic/generated",
                    "paired"
                ));
                header = true;
            }
            let paired = paired.get(name, function);
            let paired_text = paired.map(|r| format!("{r:.2}x")).unwrap_or_else(|| "-".into());
            table.push_str(&format!(
                "{name:<11} {function:<28} {generated:>12.1} {generic:>12.1} {:>18.2}x {paired_text:>8}\n",
                generic / generated
            ));
            functions.insert(
                function.into(),
                serde_json::json!({
                    "generated_ns": generated,
                    "generic_ns": generic,
                    "paired_ratio": paired,
                }),
            );
        }
        if !functions.is_empty() {
            robots.insert(name.into(), functions.into());
        }
    }
    for id in ["robodyn_sin_cos", "libm_sincos", "std_sin_cos", "robodyn_sin_cos_n6"] {
        if let Some(ns) = median_ns(&dir, &format!("trig/{id}"), since) {
            table.push_str(&format!("trig        {id:<28} {ns:>12.2} ns per call\n"));
            robots.entry("trig").or_insert_with(|| serde_json::json!({}))[id] = ns.into();
        }
    }
    for (name, ratio) in &paired.forward_over_inverse {
        table.push_str(&format!(
            "{name:<11} generated forward_dynamics / inverse_dynamics, paired: {ratio:.2}x\n"
        ));
    }
    if table.is_empty() {
        return;
    }
    println!(
        "\nmedian ns per call (same run, same states); paired: generic/generated from \
         interleaved bursts\n{table}"
    );
    let path = dir.join("robodyn-summary.json");
    let json = serde_json::to_string_pretty(&serde_json::Value::Object(robots)).unwrap_or_default();
    if std::fs::create_dir_all(&dir).and_then(|()| std::fs::write(&path, json)).is_ok() {
        println!("written to {}", path.display());
    }
}
