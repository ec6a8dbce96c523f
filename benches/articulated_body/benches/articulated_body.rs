//! Forward dynamics in ns: the mass matrix and `L D L^T` solve that codegen
//! emits (`forward_dynamics`) against the articulated-body algorithm that it
//! traces but does not emit (`forward_dynamics_by_articulated_bodies`),
//! generated (both written by robodyn-codegen, `build.rs`) and generic
//! (`NewtonEuler::<N>::forward_dynamics` and `robodyn::articulated_body`
//! on the same body chain), on puma560, panda_mdh and chain12.
//!
//! ```text
//! bash benches/articulated_body/run.sh                  # everything, about a minute
//! bash benches/articulated_body/run.sh chain12          # one robot
//! ```
//!
//! Each benchmark is `ROBOT/{generated,generic}/{ldlt,aba}`, on a pool of
//! random states, one state per call. Before any is timed, the four are
//! checked to agree on every state of the pool (`1e-9` relative, the
//! testkit's closeness rule). After the run: a table of median ns per call,
//! ABA/LDLᵀ of the medians, and the paired ratio ABA/LDLᵀ from interleaved
//! bursts (as `benches/dynamics.rs` measures it on this shared host: 2,000
//! pairs of bursts of 128 calls, alternating which side goes first, median
//! of the per-pair ratios), with the clock the run got.

#[path = "../../common/host.rs"]
mod host;

use criterion::{Bencher, BenchmarkId, Criterion};
use host::{criterion_dir, effective_clock_ghz, median_ns, paired_ratio};
use robodyn::nalgebra::SVector;
use robodyn::{Dynamics, NewtonEuler};
use robodyn_articulated_body_bench::{
    generic_articulated_bodies, ArticulatedBodies, Chain12, PandaMdh, Puma560,
};
use robodyn_testkit::{assert_close, Rng};
use std::collections::BTreeMap;
use std::hint::black_box;
use std::time::{Duration, SystemTime};

/// States in a pool, as `benches/common/mod.rs` has it: enough that neither
/// the compiler nor the branch predictor can learn the inputs.
const POOL: usize = 16_384;
/// The agreement asked of the four, relative (`max |a - b| <= TOLERANCE *
/// max(1, max |a|, max |b|)`).
const TOLERANCE: f64 = 1e-9;

/// One state: what the forward dynamics read.
#[derive(Clone, Copy, Debug)]
struct State<const N: usize> {
    q: SVector<f64, N>,
    qd: SVector<f64, N>,
    tau: SVector<f64, N>,
}

/// `POOL` random states: `q` in [-pi, pi], `qd` in [-3, 3], and the torque
/// `tau = inverse_dynamics(q, qd, qdd)` of a `qdd` in [-10, 10], so that the
/// torques have the robot's own scale.
fn pool<const N: usize>(robot: &impl Dynamics<N>, seed: u64) -> Vec<State<N>> {
    let mut rng = Rng::new(seed);
    (0..POOL)
        .map(|_| {
            let (q, qd, qdd) =
                (rng.vector(std::f64::consts::PI), rng.vector(3.0), rng.vector(10.0));
            State { q, qd, tau: robot.inverse_dynamics(&q, &qd, &qdd) }
        })
        .collect()
}

/// The four sides of one robot, each a call on a state.
struct Sides<'a, const N: usize, G> {
    generated: &'a G,
    generic: &'a NewtonEuler<N>,
}

impl<const N: usize, G: Dynamics<N> + ArticulatedBodies<N>> Sides<'_, N, G> {
    fn generated_ldlt(&self, s: &State<N>) -> SVector<f64, N> {
        self.generated.forward_dynamics(black_box(&s.q), black_box(&s.qd), black_box(&s.tau))
    }
    fn generated_aba(&self, s: &State<N>) -> SVector<f64, N> {
        self.generated.forward_dynamics_by_articulated_bodies(
            black_box(&s.q),
            black_box(&s.qd),
            black_box(&s.tau),
        )
    }
    fn generic_ldlt(&self, s: &State<N>) -> SVector<f64, N> {
        self.generic.forward_dynamics(black_box(&s.q), black_box(&s.qd), black_box(&s.tau))
    }
    fn generic_aba(&self, s: &State<N>) -> SVector<f64, N> {
        generic_articulated_bodies(
            self.generic,
            black_box(&s.q),
            black_box(&s.qd),
            black_box(&s.tau),
        )
    }
}

/// The pool's every state through all four; panics on the first that
/// differs from the generated `L D L^T` solve.
fn check<const N: usize, G: Dynamics<N> + ArticulatedBodies<N>>(
    name: &str,
    sides: &Sides<'_, N, G>,
    pool: &[State<N>],
) {
    for (i, s) in pool.iter().enumerate() {
        let reference = sides.generated_ldlt(s);
        assert_close(
            &sides.generated_aba(s),
            &reference,
            TOLERANCE,
            &format!("{name} state {i}: generated ABA"),
        );
        assert_close(
            &sides.generic_ldlt(s),
            &reference,
            TOLERANCE,
            &format!("{name} state {i}: generic LDLT"),
        );
        assert_close(
            &sides.generic_aba(s),
            &reference,
            TOLERANCE,
            &format!("{name} state {i}: generic ABA"),
        );
    }
}

/// Walks the pool: one state per call, never the same twice in a row.
fn cycle<const N: usize, R>(b: &mut Bencher, pool: &[State<N>], call: impl Fn(&State<N>) -> R) {
    let mut next = 0usize;
    b.iter(|| {
        let state = &pool[next % pool.len()];
        next = next.wrapping_add(1);
        call(state)
    })
}

/// One robot: the check, criterion's four benchmarks and, when measuring,
/// the two paired ratios (generated, generic) into `paired`.
fn bench_robot<const N: usize, G: Dynamics<N> + ArticulatedBodies<N>>(
    c: &mut Criterion,
    name: &str,
    generated: &G,
    generic: &NewtonEuler<N>,
    seed: u64,
    paired_ratios: Option<&mut BTreeMap<String, f64>>,
) {
    let pool = pool(generated, seed);
    let sides = Sides { generated, generic };
    check(name, &sides, &pool);
    let mut group = c.benchmark_group(name);
    group.bench_function(BenchmarkId::new("generated", "ldlt"), |b| {
        cycle(b, &pool, |s| sides.generated_ldlt(s))
    });
    group.bench_function(BenchmarkId::new("generated", "aba"), |b| {
        cycle(b, &pool, |s| sides.generated_aba(s))
    });
    group.bench_function(BenchmarkId::new("generic", "ldlt"), |b| {
        cycle(b, &pool, |s| sides.generic_ldlt(s))
    });
    group.bench_function(BenchmarkId::new("generic", "aba"), |b| {
        cycle(b, &pool, |s| sides.generic_aba(s))
    });
    group.finish();
    if let Some(ratios) = paired_ratios {
        // Only for the sides criterion measured (a filter applies here too).
        let since = run_started();
        let dir = criterion_dir();
        let measured = |side: &str| {
            ["ldlt", "aba"]
                .iter()
                .all(|a| median_ns(&dir, &format!("{name}/{side}/{a}"), since).is_some())
        };
        if measured("generated") {
            let ratio =
                paired_ratio(&pool, |s| sides.generated_ldlt(s), |s| sides.generated_aba(s));
            ratios.insert(format!("{name}/generated"), ratio);
        }
        if measured("generic") {
            let ratio = paired_ratio(&pool, |s| sides.generic_ldlt(s), |s| sides.generic_aba(s));
            ratios.insert(format!("{name}/generic"), ratio);
        }
    }
}

/// When this run started: criterion's estimates written since then are its own.
fn run_started() -> SystemTime {
    static STARTED: std::sync::OnceLock<SystemTime> = std::sync::OnceLock::new();
    *STARTED.get_or_init(SystemTime::now)
}

fn main() {
    run_started();
    let clock_before = effective_clock_ghz();
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(1200))
        .sample_size(40)
        .configure_from_args();
    // `cargo test --benches` runs each benchmark once, without `--bench`,
    // and measures nothing: no paired ratios and no table then.
    let measuring = std::env::args().any(|a| a == "--bench");
    let mut ratios = BTreeMap::new();
    macro_rules! robot {
        ($name:literal, $type:ident, $n:literal) => {{
            let generic = NewtonEuler::<$n>::new(&robodyn_testkit::robot($name))
                .unwrap_or_else(|e| panic!("{}: {e}", $name));
            let paired = if measuring { Some(&mut ratios) } else { None };
            bench_robot(&mut c, $name, &$type, &generic, $n, paired);
        }};
    }
    robot!("puma560", Puma560, 6);
    robot!("panda_mdh", PandaMdh, 7);
    robot!("chain12", Chain12, 12);
    c.final_summary();
    if measuring {
        summary(&ratios);
        if let (Some(before), Some(after)) = (clock_before, effective_clock_ghz()) {
            println!(
                "effective clock (one dependent add per cycle): {before:.2} GHz before the \
                 benchmarks, {after:.2} GHz after"
            );
        }
    }
}

/// The table: per robot, generated then generic, median ns of both
/// algorithms, their ratio and the paired ratio.
fn summary(ratios: &BTreeMap<String, f64>) {
    let (dir, since) = (criterion_dir(), run_started());
    let mut table = String::new();
    for name in ["puma560", "panda_mdh", "chain12"] {
        for side in ["generated", "generic"] {
            let ldlt = median_ns(&dir, &format!("{name}/{side}/ldlt"), since);
            let aba = median_ns(&dir, &format!("{name}/{side}/aba"), since);
            let (Some(ldlt), Some(aba)) = (ldlt, aba) else { continue };
            let paired = ratios
                .get(&format!("{name}/{side}"))
                .map_or_else(|| "-".to_string(), |r| format!("{r:.2}x"));
            table.push_str(&format!(
                "{name:<10} {side:<10} {ldlt:>9.1} {aba:>9.1} {:>9.2}x {paired:>8}\n",
                aba / ldlt
            ));
        }
    }
    if table.is_empty() {
        return;
    }
    println!(
        "\nforward dynamics, median ns per call (same run, same states); paired: ABA/LDLT \
         from interleaved bursts\n\
         robot      side         LDLT ns    ABA ns  ABA/LDLT   paired\n{table}"
    );
}
