#!/usr/bin/env bash
# Forward dynamics in ns, `L D L^T` solve (emitted) against the
# articulated-body algorithm (traced, not emitted), generated and generic,
# on puma560, panda_mdh and chain12: builds this folder's criterion bench in
# release and runs it; the table comes last. Arguments go to criterion
# (`run.sh chain12`: one robot).
#
#   bash benches/articulated_body/run.sh                                      # default target
#   RUSTFLAGS="-C target-cpu=native" bash benches/articulated_body/run.sh     # this CPU's features
#
# Each kind of build has a target folder of its own under
# TARGET/articulated_body/ (default, native, or custom for other RUSTFLAGS),
# so that switching does not rebuild the other.
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_INCREMENTAL=${CARGO_INCREMENTAL:-0}
case "${RUSTFLAGS:-}" in
    "") kind=default ;;
    *target-cpu=native*) kind=native ;;
    *) kind=custom ;;
esac
# Through the environment, not --target-dir: criterion writes its estimates
# (which the table reads) under CARGO_TARGET_DIR/criterion.
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$(pwd)/../../target}/articulated_body/$kind
echo "target: $(rustc -vV | sed -n 's/^host: //p') ($kind${RUSTFLAGS:+: RUSTFLAGS=\"$RUSTFLAGS\"}), $(rustc -V)"
cargo bench --locked --bench articulated_body -- "$@"
