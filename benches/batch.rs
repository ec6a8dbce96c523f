//! Batches of states (criterion, and ratios from interleaved passes):
//! `robodyn::batch` on `F64x4` and `F32x8` lanes against one state per
//! call, generated code and the generic solver, on a pool of 16,384 random
//! states as the other benchmarks use.
//!
//! ```text
//! cargo bench --bench batch                          # default x86-64 target
//! RUSTFLAGS="-C target-cpu=native" cargo bench --bench batch
//! cargo bench --bench batch -- puma560               # one robot
//! ```
//!
//! Each benchmark is `ROBOT/FUNCTION/VARIANT`, one pass over the whole pool.
//! `generated F32x8, states packed beforehand` runs the inverse dynamics on
//! states packed outside the timing: the lanes' arithmetic alone. The two
//! `a joint held at pi` variants hold the middle joint at 180 degrees in
//! every state, where the `f64` `sin_cos` of that angle takes its slow path.
//! `sin_cos_4` and `sin_cos_5` time `sin_cos_n` of that many joint angles
//! alone: the floor under a batched pass of a function that takes them.
//! `atan2`, `hypot` and `sincos` time those alone, one call of `libm` per
//! pair (angle) against four in one `F64x4::atan2`, `F64x4::hypot` or
//! `F64x4::libm_sincos`, pieces the inverse kinematics would run on lanes
//! (the speed-up column of their second and fourth rows is over the first:
//! one call per random argument).
//! `storing f64 results alone` and `storing f32 results alone` write a
//! value computed beforehand into a pool of the function's results: the
//! floor that the memory sets under any variant that writes its results
//! (a 6 x 6 `f64` mass matrix is 288 bytes a state). `results in cache`
//! runs a batch on the first 256 states of the pool, 64 times a pass: the
//! same work with inputs and results that stay in the cache.
//! After the run a table gives ns per state (median of 60 passes) and each
//! variant's speed-up over the generated code called once per `f64` state,
//! from passes that alternate between the variants (so both sides of a
//! ratio ran on the same clock: this host's cores are shared, see
//! benches/dynamics.rs).

mod common;

use common::{states, PandaMdh, Puma560, POOL};

/// States of the `results in cache` variants: 256 PUMA 560 mass matrices
/// are 72 KB in `f64`, within this host's 512 KB L2 with their inputs.
const CACHED: usize = 256;
use criterion::Criterion;
use robodyn::batch::Batch;
use robodyn::lanes::{F32x8, F64x4};
use robodyn::nalgebra::{SMatrix, SVector};
use robodyn::{Dynamics, Real};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// The ways one function is run over the pool, by name; the first is the
/// reference of the speed-ups.
type Variants<'a> = Vec<(&'static str, Box<dyn FnMut() + 'a>)>;

fn variants<'a, const N: usize, G>(
    generated: &'a G,
    generic: &'a robodyn::NewtonEuler<N>,
    function: &str,
    pool: &'a [common::State<N>],
) -> Variants<'a>
where
    G: Dynamics<N, f64> + Dynamics<N, F64x4> + Dynamics<N, F32x8>,
{
    let q: Vec<SVector<f64, N>> = pool.iter().map(|s| s.q).collect();
    let qd: Vec<SVector<f64, N>> = pool.iter().map(|s| s.qd).collect();
    let qdd: Vec<SVector<f64, N>> = pool.iter().map(|s| s.qdd).collect();
    let narrow = |v: &[SVector<f64, N>]| -> Vec<SVector<f32, N>> {
        v.iter().map(|x| x.map(|x| x as f32)).collect()
    };
    let (q32, qd32, qdd32) = (narrow(&q), narrow(&qd), narrow(&qdd));
    let mut tau = vec![SVector::<f64, N>::zeros(); POOL];
    let mut tau32 = vec![SVector::<f32, N>::zeros(); POOL];
    let mut m = vec![SMatrix::<f64, N, N>::zeros(); POOL];
    let mut m32 = vec![SMatrix::<f32, N, N>::zeros(); POOL];
    // One call per state of a function of `q` alone.
    macro_rules! single {
        ($robot:expr, $function:ident) => {{
            let robot = $robot;
            let mut out = vec![Dynamics::<N, f64>::$function(robot, &pool[0].q); POOL];
            Box::new(move || {
                for (s, out) in pool.iter().zip(out.iter_mut()) {
                    *out = Dynamics::<N, f64>::$function(robot, &s.q);
                }
                black_box(&out);
            }) as Box<dyn FnMut()>
        }};
    }
    // The memory floor of a function whose results fill `out` (one `f64`
    // or `f32` result per state of the pool): the same stores, of a value
    // computed beforehand. Between its passes every other variant writes
    // its own pool of results, so these stores, like theirs, go to lines
    // that have left the cache.
    macro_rules! stores_alone {
        ($value:expr) => {{
            let value = $value;
            let mut out = vec![value; POOL];
            Box::new(move || {
                for out in out.iter_mut() {
                    *out = black_box(value);
                }
                black_box(&out);
            }) as Box<dyn FnMut()>
        }};
    }
    // A batch on the first `CACHED` states of the pool, `POOL / CACHED`
    // times a pass: the same number of states as the other variants, with
    // inputs and results that stay in the cache.
    let first = |v: &[SVector<f64, N>]| v[..CACHED].to_vec();
    let cached = (first(&q), first(&qd), first(&qdd));
    let cached32 = (narrow(&cached.0), narrow(&cached.1), narrow(&cached.2));
    macro_rules! in_cache {
        (|$q:ident, $qd:ident, $qdd:ident, $out:ident| $call:expr, $zero:expr, $states:expr $(,)?) => {{
            let ($q, $qd, $qdd) = $states;
            let mut $out = vec![$zero; CACHED];
            Box::new(move || {
                for _ in 0..POOL / CACHED {
                    let ($q, $qd, $qdd, $out) = (&$q, &$qd, &$qdd, &mut $out);
                    $call.ok();
                    black_box(&$out);
                }
            }) as Box<dyn FnMut()>
        }};
    }
    match function {
        "inverse_dynamics" => vec![
            ("generated f64, one state per call", {
                let mut out = vec![SVector::<f64, N>::zeros(); POOL];
                Box::new(move || {
                    for (s, out) in pool.iter().zip(out.iter_mut()) {
                        *out = generated.inverse_dynamics(&s.q, &s.qd, &s.qdd);
                    }
                    black_box(&out);
                })
            }),
            ("generated F64x4", {
                let (q, qd, qdd) = (q.clone(), qd.clone(), qdd.clone());
                Box::new(move || {
                    Batch::<F64x4>::inverse_dynamics(generated, &q, &qd, &qdd, &mut tau).ok();
                    black_box(&tau);
                })
            }),
            // A joint held at pi (a middle one, 180 degrees) in every
            // state: the `f64` `sin_cos` of that angle takes its slow path
            // (cancellation near a multiple of pi/2) on every call.
            ("generated f64, a joint held at pi, one state per call", {
                let held = held_at_pi(&q);
                let mut out = vec![SVector::<f64, N>::zeros(); POOL];
                Box::new(move || {
                    for ((q, s), out) in held.iter().zip(pool).zip(out.iter_mut()) {
                        *out = generated.inverse_dynamics(q, &s.qd, &s.qdd);
                    }
                    black_box(&out);
                })
            }),
            ("generated F64x4, a joint held at pi", {
                let (q, qd, qdd) = (held_at_pi(&q), qd.clone(), qdd.clone());
                let mut out = vec![SVector::<f64, N>::zeros(); POOL];
                Box::new(move || {
                    Batch::<F64x4>::inverse_dynamics(generated, &q, &qd, &qdd, &mut out).ok();
                    black_box(&out);
                })
            }),
            ("generated F32x8, states packed beforehand", {
                // The pass without packing and unpacking: what the lanes'
                // arithmetic alone costs.
                let pack = |v: &[SVector<f32, N>]| -> Vec<SVector<F32x8, N>> {
                    v.chunks(8)
                        .map(|c| {
                            SVector::from_fn(|i, _| {
                                F32x8::from_array(std::array::from_fn(|l| {
                                    c.get(l).map_or(0.0, |s| s[i])
                                }))
                            })
                        })
                        .collect()
                };
                let (q, qd, qdd) = (pack(&q32), pack(&qd32), pack(&qdd32));
                let mut out = vec![SVector::<F32x8, N>::zeros(); q.len()];
                Box::new(move || {
                    for (((q, qd), qdd), out) in q.iter().zip(&qd).zip(&qdd).zip(out.iter_mut()) {
                        *out = Dynamics::<N, F32x8>::inverse_dynamics(generated, q, qd, qdd);
                    }
                    black_box(&out);
                })
            }),
            (
                "generated F32x8",
                Box::new(move || {
                    Batch::<F32x8>::inverse_dynamics(generated, &q32, &qd32, &qdd32, &mut tau32)
                        .ok();
                    black_box(&tau32);
                }),
            ),
            (
                "generated F64x4, results in cache",
                in_cache!(
                    |q, qd, qdd, out| Batch::<F64x4>::inverse_dynamics(generated, q, qd, qdd, out),
                    SVector::<f64, N>::zeros(),
                    cached,
                ),
            ),
            (
                "generated F32x8, results in cache",
                in_cache!(
                    |q, qd, qdd, out| Batch::<F32x8>::inverse_dynamics(generated, q, qd, qdd, out),
                    SVector::<f32, N>::zeros(),
                    cached32,
                ),
            ),
            ("generic F64x4", {
                let mut out = vec![SVector::<f64, N>::zeros(); POOL];
                Box::new(move || {
                    Batch::<F64x4>::inverse_dynamics(generic, &q, &qd, &qdd, &mut out).ok();
                    black_box(&out);
                })
            }),
            ("generic f64, one state per call", {
                let mut out = vec![SVector::<f64, N>::zeros(); POOL];
                Box::new(move || {
                    for (s, out) in pool.iter().zip(out.iter_mut()) {
                        *out = generic.inverse_dynamics(&s.q, &s.qd, &s.qdd);
                    }
                    black_box(&out);
                })
            }),
            ("storing f64 results alone", stores_alone!(SVector::<f64, N>::repeat(1.5))),
            ("storing f32 results alone", stores_alone!(SVector::<f32, N>::repeat(1.5))),
        ],
        "mass_matrix" => vec![
            ("generated f64, one state per call", single!(generated, mass_matrix)),
            ("generated F64x4", {
                let q = q.clone();
                Box::new(move || {
                    Batch::<F64x4>::mass_matrix(generated, &q, &mut m).ok();
                    black_box(&m);
                })
            }),
            (
                "generated F32x8",
                Box::new(move || {
                    Batch::<F32x8>::mass_matrix(generated, &q32, &mut m32).ok();
                    black_box(&m32);
                }),
            ),
            (
                "generated F64x4, results in cache",
                in_cache!(
                    |q, _qd, _qdd, out| Batch::<F64x4>::mass_matrix(generated, q, out),
                    SMatrix::<f64, N, N>::zeros(),
                    cached,
                ),
            ),
            (
                "generated F32x8, results in cache",
                in_cache!(
                    |q, _qd, _qdd, out| Batch::<F32x8>::mass_matrix(generated, q, out),
                    SMatrix::<f32, N, N>::zeros(),
                    cached32,
                ),
            ),
            ("generic F64x4", {
                let mut out = vec![SMatrix::<f64, N, N>::zeros(); POOL];
                Box::new(move || {
                    Batch::<F64x4>::mass_matrix(generic, &q, &mut out).ok();
                    black_box(&out);
                })
            }),
            ("generic f64, one state per call", single!(generic, mass_matrix)),
            ("storing f64 results alone", stores_alone!(SMatrix::<f64, N, N>::repeat(1.5))),
            ("storing f32 results alone", stores_alone!(SMatrix::<f32, N, N>::repeat(1.5))),
        ],
        _ => vec![
            ("generated f64, one state per call", single!(generated, gravity)),
            ("generated F64x4", {
                let q = q.clone();
                Box::new(move || {
                    Batch::<F64x4>::gravity(generated, &q, &mut tau).ok();
                    black_box(&tau);
                })
            }),
            (
                "generated F32x8",
                Box::new(move || {
                    Batch::<F32x8>::gravity(generated, &q32, &mut tau32).ok();
                    black_box(&tau32);
                }),
            ),
            (
                "generated F64x4, results in cache",
                in_cache!(
                    |q, _qd, _qdd, out| Batch::<F64x4>::gravity(generated, q, out),
                    SVector::<f64, N>::zeros(),
                    cached,
                ),
            ),
            (
                "generated F32x8, results in cache",
                in_cache!(
                    |q, _qd, _qdd, out| Batch::<F32x8>::gravity(generated, q, out),
                    SVector::<f32, N>::zeros(),
                    cached32,
                ),
            ),
            ("generic F64x4", {
                let mut out = vec![SVector::<f64, N>::zeros(); POOL];
                Box::new(move || {
                    Batch::<F64x4>::gravity(generic, &q, &mut out).ok();
                    black_box(&out);
                })
            }),
            ("generic f64, one state per call", single!(generic, gravity)),
            ("storing f64 results alone", stores_alone!(SVector::<f64, N>::repeat(1.5))),
            ("storing f32 results alone", stores_alone!(SVector::<f32, N>::repeat(1.5))),
        ],
    }
}

/// `sin_cos_n` of `A` joint angles alone (`q1..qA`, as generated code
/// takes them: PUMA 560 inverse dynamics 5, its mass matrix and gravity 4),
/// one state per call and on both lane types, the angles packed outside
/// the timing: the part of a batched pass that lanes cannot shrink below
/// the scalar kernel's cost per lane.
fn sin_cos_variants<'a, const N: usize, const A: usize>(
    pool: &'a [common::State<N>],
) -> Variants<'a> {
    let angles: Vec<[f64; A]> =
        pool.iter().map(|s| std::array::from_fn(|i| s.q[(i + 1) % N])).collect();
    let f64x4: Vec<[F64x4; A]> = angles
        .chunks(4)
        .map(|c| {
            std::array::from_fn(|i| {
                F64x4::from_array(std::array::from_fn(|l| c.get(l).map_or(0.0, |a| a[i])))
            })
        })
        .collect();
    let f32x8: Vec<[F32x8; A]> = angles
        .chunks(8)
        .map(|c| {
            std::array::from_fn(|i| {
                F32x8::from_array(std::array::from_fn(|l| c.get(l).map_or(0.0, |a| a[i] as f32)))
            })
        })
        .collect();
    vec![
        ("f64, one state per call", {
            let mut out = vec![([0.0; A], [0.0; A]); angles.len()];
            Box::new(move || {
                for (a, out) in angles.iter().zip(out.iter_mut()) {
                    *out = <f64 as Real>::sin_cos_n(*a);
                }
                black_box(&out);
            })
        }),
        ("F64x4", {
            let mut out = vec![([F64x4::default(); A], [F64x4::default(); A]); f64x4.len()];
            Box::new(move || {
                for (a, out) in f64x4.iter().zip(out.iter_mut()) {
                    *out = F64x4::sin_cos_n(*a);
                }
                black_box(&out);
            })
        }),
        ("F32x8", {
            let mut out = vec![([F32x8::default(); A], [F32x8::default(); A]); f32x8.len()];
            Box::new(move || {
                for (a, out) in f32x8.iter().zip(out.iter_mut()) {
                    *out = F32x8::sin_cos_n(*a);
                }
                black_box(&out);
            })
        }),
    ]
}

/// A `libm` function of two arguments alone (`atan2`, `hypot`), of
/// `(q2, q3)` of each state (random, as no branch predictor can learn
/// them) and along a smooth path (`(sin, cos + 0.3)` of angles a thousandth
/// of a turn apart, as the inverse kinematics of a path takes them): one
/// pair per `libm` call, as the inverse kinematics calls them, against
/// four pairs in one call on `F64x4` lanes (each a function item, not a
/// pointer, so that it inlines as it would in the inverse kinematics).
fn pair_variants<'a, const N: usize>(
    pool: &'a [common::State<N>],
    one: impl Fn(f64, f64) -> f64 + Copy + 'a,
    four: impl Fn(F64x4, F64x4) -> F64x4 + Copy + 'a,
) -> Variants<'a> {
    let random: Vec<(f64, f64)> = pool.iter().map(|s| (s.q[1 % N], s.q[2 % N])).collect();
    let smooth: Vec<(f64, f64)> = (0..pool.len())
        .map(|i| {
            let angle = i as f64 * std::f64::consts::TAU / 1000.0;
            (angle.sin(), angle.cos() + 0.3)
        })
        .collect();
    let lanes = |pairs: &[(f64, f64)]| -> Vec<(F64x4, F64x4)> {
        pairs
            .chunks(4)
            .map(|c| {
                let lane = |f: fn(&(f64, f64)) -> f64| {
                    F64x4::from_array(std::array::from_fn(|l| c.get(l).map_or(1.0, f)))
                };
                (lane(|p| p.0), lane(|p| p.1))
            })
            .collect()
    };
    let one_per_call = |pairs: Vec<(f64, f64)>| -> Box<dyn FnMut() + 'a> {
        let mut out = vec![0.0; pairs.len()];
        Box::new(move || {
            for ((a, b), out) in pairs.iter().zip(out.iter_mut()) {
                *out = one(*a, *b);
            }
            black_box(&out);
        })
    };
    let on_lanes = |lanes: Vec<(F64x4, F64x4)>| -> Box<dyn FnMut() + 'a> {
        let mut out = vec![F64x4::default(); lanes.len()];
        Box::new(move || {
            for ((a, b), out) in lanes.iter().zip(out.iter_mut()) {
                *out = four(*a, *b);
            }
            black_box(&out);
        })
    };
    let (random_lanes, smooth_lanes) = (lanes(&random), lanes(&smooth));
    vec![
        ("libm, one pair per call, random", one_per_call(random)),
        ("F64x4, random", on_lanes(random_lanes)),
        ("libm, one pair per call, along a path", one_per_call(smooth)),
        ("F64x4, along a path", on_lanes(smooth_lanes)),
    ]
}

/// `sincos` alone, of joint 2 of each state (random) and along a smooth
/// path (`3 sin` of angles a thousandth of a turn apart, so within
/// `[-3, 3]` as the inverse kinematics' angles are): one angle per
/// `libm::sincos` call against four in one `F64x4::libm_sincos`.
fn sincos_variants<const N: usize>(pool: &[common::State<N>]) -> Variants<'_> {
    let random: Vec<f64> = pool.iter().map(|s| s.q[1 % N]).collect();
    let smooth: Vec<f64> =
        (0..pool.len()).map(|i| 3.0 * (i as f64 * std::f64::consts::TAU / 1000.0).sin()).collect();
    let lanes = |angles: &[f64]| -> Vec<F64x4> {
        angles
            .chunks(4)
            .map(|c| F64x4::from_array(std::array::from_fn(|l| c.get(l).copied().unwrap_or(0.5))))
            .collect()
    };
    let one_per_call = |angles: Vec<f64>| -> Box<dyn FnMut()> {
        let mut out = vec![(0.0, 0.0); angles.len()];
        Box::new(move || {
            for (a, out) in angles.iter().zip(out.iter_mut()) {
                *out = libm::sincos(*a);
            }
            black_box(&out);
        })
    };
    let on_lanes = |lanes: Vec<F64x4>| -> Box<dyn FnMut()> {
        let mut out = vec![(F64x4::default(), F64x4::default()); lanes.len()];
        Box::new(move || {
            for (a, out) in lanes.iter().zip(out.iter_mut()) {
                *out = a.libm_sincos();
            }
            black_box(&out);
        })
    };
    let (random_lanes, smooth_lanes) = (lanes(&random), lanes(&smooth));
    vec![
        ("libm, one angle per call, random", one_per_call(random)),
        ("F64x4, random", on_lanes(random_lanes)),
        ("libm, one angle per call, along a path", one_per_call(smooth)),
        ("F64x4, along a path", on_lanes(smooth_lanes)),
    ]
}

/// `q` with its middle joint at pi in every state.
fn held_at_pi<const N: usize>(q: &[SVector<f64, N>]) -> Vec<SVector<f64, N>> {
    q.iter()
        .map(|q| {
            let mut q = *q;
            q[N / 2] = std::f64::consts::PI;
            q
        })
        .collect()
}

/// Alternating passes of every variant: per variant, the median ns per
/// state and the median over rounds of the first variant's time over its.
fn interleaved(variants: &mut Variants<'_>) -> Vec<(f64, f64)> {
    const ROUNDS: usize = 60;
    let mut times = vec![Vec::with_capacity(ROUNDS); variants.len()];
    for _ in 0..ROUNDS {
        for ((_, run), times) in variants.iter_mut().zip(times.iter_mut()) {
            let began = Instant::now();
            run();
            times.push(began.elapsed().as_secs_f64() * 1e9 / POOL as f64);
        }
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let reference = times[0].clone();
    times
        .into_iter()
        .map(|t| {
            let ratios = reference.iter().zip(&t).map(|(r, t)| r / t).collect();
            (median(t), median(ratios))
        })
        .collect()
}

fn bench_robot<const N: usize, G>(
    c: &mut Criterion,
    name: &str,
    generated: &G,
    rows: &mut Vec<String>,
) where
    G: Dynamics<N, f64> + Dynamics<N, F64x4> + Dynamics<N, F32x8>,
{
    let generic = common::generic::<N>(name);
    let pool = states::<N>(0x0ba7_c4e5);
    let functions = [
        "inverse_dynamics",
        "mass_matrix",
        "gravity",
        "sin_cos_4",
        "sin_cos_5",
        "atan2",
        "hypot",
        "sincos",
    ];
    for function in functions {
        let mut variants = match function {
            "sin_cos_4" => sin_cos_variants::<N, 4>(&pool),
            "sin_cos_5" => sin_cos_variants::<N, 5>(&pool),
            "atan2" => pair_variants::<N>(&pool, libm::atan2, F64x4::atan2),
            "hypot" => pair_variants::<N>(&pool, libm::hypot, F64x4::hypot),
            "sincos" => sincos_variants::<N>(&pool),
            _ => variants(generated, &generic, function, &pool),
        };
        let mut group = c.benchmark_group(format!("{name}/{function}"));
        group.throughput(criterion::Throughput::Elements(POOL as u64));
        for (label, run) in variants.iter_mut() {
            group.bench_function(*label, |b| b.iter(&mut *run));
        }
        group.finish();
        // `cargo test --benches` runs each benchmark once and measures nothing.
        if std::env::args().any(|a| a == "--bench") {
            let labels: Vec<&str> = variants.iter().map(|(label, _)| *label).collect();
            for (label, (ns, speedup)) in labels.iter().zip(interleaved(&mut variants)) {
                rows.push(format!("| {name} | {function} | {label} | {ns:.1} | {speedup:.2}x |"));
            }
        }
    }
}

fn main() {
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(1500))
        .sample_size(20)
        .configure_from_args();
    let filter: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with('-')).collect();
    let wanted = |name: &str| filter.is_empty() || filter.iter().any(|f| name.contains(f.as_str()));
    let mut rows = Vec::new();
    if wanted("puma560") {
        bench_robot::<6, _>(&mut c, "puma560", &Puma560, &mut rows);
    }
    if wanted("panda_mdh") {
        bench_robot::<7, _>(&mut c, "panda_mdh", &PandaMdh, &mut rows);
    }
    c.final_summary();
    if !rows.is_empty() {
        println!("\n| robot | function | variant | ns per state | speed-up over generated f64, one state per call (paired) |");
        println!("|---|---|---|---|---|");
        for row in rows {
            println!("{row}");
        }
    }
}
