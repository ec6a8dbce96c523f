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

echo "== cargo doc (warnings, broken links included, are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked

echo "== no_std binary (tests/no_std_check)"
# Its own workspace; share the target directory so dependencies build once.
cargo build --manifest-path tests/no_std_check/Cargo.toml --release \
    --target-dir target/no_std_check
target/no_std_check/release/robodyn-no-std-check
echo "no_std binary built and ran"
