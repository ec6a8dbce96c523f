#!/usr/bin/env bash
# Code size in bytes of each generated function, f64 and f32, on this host's
# target (x86-64 here): builds the cdylib of this folder in release at
# opt-level 3 and at opt-level "s" (v0 symbol mangling, so that the number
# type shows in a symbol's name), and prints one table from `nm`. A
# function's size is its wrapper's plus its own body's when the compiler
# kept that out of line.
#
#   bash benches/code_size/run.sh
set -euo pipefail
cd "$(dirname "$0")"
target=${CARGO_TARGET_DIR:-$(pwd)/../../target}/code_size
for level in 3 s; do
    RUSTFLAGS="-C symbol-mangling-version=v0" CARGO_PROFILE_RELEASE_OPT_LEVEL=$level \
        cargo build --release --quiet --target-dir "$target/opt-$level"
done
symbols() { nm --size-sort -S -C "$target/opt-$1/release/librobodyn_code_size.so"; }
# bytes LEVEL WRAPPER CALLEE: the sizes of the symbols named exactly WRAPPER
# or CALLEE, summed; nothing when there is no WRAPPER.
bytes() {
    symbols "$1" | awk -v wrapper="$2" -v callee="$3" '
        { name = substr($0, index($0, $4)); size = 0
          for (i = 1; i <= length($2); i++) size = size * 16 + index("0123456789abcdef", substr($2, i, 1)) - 1 }
        name == wrapper { found = 1; total += size }
        name == callee { total += size }
        END { if (found) print total }'
}
echo "target: $(rustc -vV | sed -n 's/^host: //p'), $(rustc -V)"
echo
echo "| robot | function | f64 bytes (opt 3) | f32 bytes (opt 3) | f64 bytes (opt s) | f32 bytes (opt s) |"
echo "|---|---|---|---|---|---|"
for robot in puma560:Puma560:6 panda_mdh:Panda:7; do
    IFS=: read -r name type joints <<<"$robot"
    for function in inverse_dynamics mass_matrix coriolis gravity forward_dynamics \
        mass_matrix_inverse inverse_dynamics_derivatives tool_pose tool_jacobian; do
        case $function in
            tool_*) trait="robodyn_core::kinematics::ToolKinematics<$joints>" ;;
            *) trait="robodyn_core::dynamics::Dynamics<$joints>" ;;
        esac
        row="| $name | $function"
        for level in 3 s; do
            for s in f64 f32; do
                callee_trait=$trait
                [ $s = f32 ] && callee_trait=${trait%>}", f32>"
                n=$(bytes $level "${name}_${function}_$s" "<robodyn_code_size::$type as $callee_trait>::$function")
                row="$row | ${n:--}"
            done
        done
        echo "$row |"
    done
done
echo
echo "Shared helpers over 256 bytes (called, not inlined):"
for level in 3 s; do
    symbols $level | grep -v -E " (puma560|panda_mdh)_|robodyn_code_size::" |
        while read -r _ hex _ name; do
            n=$((16#$hex))
            if [ $n -gt 256 ]; then echo "  opt $level: $n  $name"; fi
        done
done
