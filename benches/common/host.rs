//! What the benchmarks need to know about the host and criterion's output,
//! shared by `benches/dynamics.rs` and `benches/articulated_body/` (which
//! includes this file by path: it is a package of its own).

use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::{Instant, SystemTime};

/// The rate at which this thread retires a chain of dependent integer adds,
/// one per cycle on every x86-64 core: the clock it actually gets. On a
/// quiet core this is the core's clock (2.45 GHz nominal, up to 3.0 GHz
/// boosted on this machine's EPYC); when the physical core's other
/// hyperthread is busy (another tenant of the host), it drops to about half,
/// and every ns figure of the run with it.
pub fn effective_clock_ghz() -> Option<f64> {
    #[cfg(target_arch = "x86_64")]
    {
        const ADDS: u64 = 100_000_000;
        let mut x = 0u64;
        let began = Instant::now();
        for _ in 0..ADDS {
            // SAFETY: one register add, no memory, no stack, no flags read.
            unsafe { std::arch::asm!("add {0}, 1", inout(reg) x, options(nomem, nostack)) };
        }
        let seconds = began.elapsed().as_secs_f64();
        black_box(x);
        Some(ADDS as f64 / seconds / 1e9)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        None
    }
}

/// Criterion's output folder, as criterion finds it.
pub fn criterion_dir() -> PathBuf {
    if let Some(home) = std::env::var_os("CRITERION_HOME") {
        return PathBuf::from(home);
    }
    if let Some(target) = std::env::var_os("CARGO_TARGET_DIR") {
        return PathBuf::from(target).join("criterion");
    }
    // TARGET/release/deps/BENCH-HASH
    let exe = std::env::current_exe().unwrap_or_default();
    exe.ancestors().nth(3).map(|t| t.join("criterion")).unwrap_or_else(|| "target/criterion".into())
}

/// The median ns per call of one benchmark, if it was measured by this run.
pub fn median_ns(dir: &Path, id: &str, since: SystemTime) -> Option<f64> {
    let path = dir.join(id).join("new/estimates.json");
    let modified = std::fs::metadata(&path).and_then(|m| m.modified()).ok()?;
    if modified < since {
        return None;
    }
    let text = std::fs::read_to_string(&path).ok()?;
    let json: serde_json::Value = serde_json::from_str(&text).ok()?;
    json["median"]["point_estimate"].as_f64()
}

/// Calls per burst of [`paired_ratio`].
pub const BURST: usize = 128;
/// Burst pairs of [`paired_ratio`].
pub const PAIRS: usize = 2_000;

/// The median over [`PAIRS`] pairs of bursts of `b`'s time / `a`'s time:
/// [`BURST`] calls each on the same consecutive items of `pool`, the order
/// within a pair alternating so that neither side always runs on caches the
/// other warmed. Both sides of each ratio run on the same clock, which a
/// shared host changes from one second to the next.
pub fn paired_ratio<T, R, S>(pool: &[T], a: impl Fn(&T) -> R, b: impl Fn(&T) -> S) -> f64 {
    let mut ratios: Vec<f64> = (0..PAIRS)
        .map(|pair| {
            let start = pair * BURST;
            let (a_s, b_s) = if pair % 2 == 0 {
                let a_s = burst(pool, &a, start);
                (a_s, burst(pool, &b, start))
            } else {
                let b_s = burst(pool, &b, start);
                (burst(pool, &a, start), b_s)
            };
            b_s / a_s
        })
        .collect();
    ratios.sort_by(f64::total_cmp);
    ratios[ratios.len() / 2]
}

/// Seconds for [`BURST`] calls on consecutive items of `pool` from `start`.
fn burst<T, R>(pool: &[T], call: &impl Fn(&T) -> R, start: usize) -> f64 {
    let began = Instant::now();
    for i in start..start + BURST {
        black_box(call(&pool[i % pool.len()]));
    }
    began.elapsed().as_secs_f64()
}
