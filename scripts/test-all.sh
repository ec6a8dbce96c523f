#!/usr/bin/env bash
# Everything CI checks, in one command (README: "Run all tests").
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all --check

echo "== cargo clippy (all targets, warnings are errors)"
cargo clippy --workspace --all-targets --locked -- -D warnings

echo "== cargo test --workspace"
cargo test --workspace --locked

echo "== the fused f32 path: a build with FMA (-C target-feature=+avx2,+fma)"
# Where the target has FMA, f32 and F32x8 round each product that feeds a
# sum once (robodyn_core::trig_ops::FUSED_F32), so the default build above
# never runs that path. This runs its tests again in such a build: f32 and
# F32x8 bit for bit alike, the kernel's bound, the f32 accuracy table.
# ROBODYN_EXPECT_FUSED makes core/tests/fused.rs fail if it did not fuse.
fused=(env ROBODYN_EXPECT_FUSED=1 RUSTFLAGS="-C target-feature=+avx2,+fma"
    cargo test --locked --target-dir target/fma)
"${fused[@]}" -p robodyn-core --lib --test fused --test trig_f32 --test lanes
"${fused[@]}" -p robodyn-cli --test batch --test f32_accuracy --test generated_vs_generic

echo "== cargo doc (warnings, broken links included, are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked

echo "== no_std binary (tests/no_std_check)"
# Its own workspace; share the target directory so dependencies build once.
cargo build --manifest-path tests/no_std_check/Cargo.toml --release \
    --target-dir target/no_std_check
target/no_std_check/release/robodyn-no-std-check
# Again with AVX2 and FMA, where the batch helpers pack and unpack states by
# blocks and transposes (another path) and f32 fuses: no panic there either.
# Naming the host as the target keeps RUSTFLAGS off the build scripts and
# proc macros, so the build above's are reused (some 35 s less in CI).
host=$(rustc -vV | sed -n 's/^host: //p')
RUSTFLAGS="-C target-feature=+avx2,+fma" cargo build \
    --manifest-path tests/no_std_check/Cargo.toml --release --target-dir target/no_std_check \
    --target "$host"
"target/no_std_check/$host/release/robodyn-no-std-check"
echo "no_std binary built and ran (default target, and +avx2,+fma)"
