#!/usr/bin/env bash
# Runs the gungraun benchmark (benches/instructions.rs) and prints
# instructions per call, generated against generic, one line per function.
# Needs valgrind and `cargo install gungraun-runner --version 0.18.2`.
#   bash benches/instructions.sh [FILTER]
set -euo pipefail
cd "$(dirname "$0")/.."
calls=$(sed -n 's/^pub const CALLS: usize = \([0-9]*\);/\1/p' benches/instructions.rs)
log=$(mktemp)
cargo bench --bench instructions -- "$@" 2>&1 | tee "$log" >/dev/null
awk -v calls="$calls" '
  /^instructions::/ { split($1, p, "::"); robot = p[2]; name = p[3] }
  /^  Instructions:/ { split($2, v, "|"); count[robot, name] = v[1] / calls; seen[robot] = 1
                       if (!(robot in order)) { order[robot] = ++robots; names[robots] = robot } }
  END {
    printf "%-10s %-28s %12s %12s %9s\n", "robot", "function", "generated", "generic", "ratio"
    functions = split("inverse_dynamics mass_matrix coriolis gravity forward_dynamics mass_matrix_inverse inverse_dynamics_derivatives tool_pose tool_jacobian", fs, " ")
    for (r = 1; r <= robots; r++) {
      robot = names[r]
      if (robot == "trig") continue
      for (f = 1; f <= functions; f++) {
        g = count[robot, fs[f] "_generated"]; n = count[robot, fs[f] "_generic"]
        if (g > 0) printf "%-10s %-28s %12.0f %12.0f %8.2fx\n", robot, fs[f], g, n, n / g
      }
    }
  }' "$log"
grep -A1 "^instructions::trig::sin_cos" "$log" | awk -v calls="$calls" '
  /^instructions::/ { split($1, p, "::"); split($2, id, ":") }
  /Instructions:/ { split($2, v, "|"); printf "%s (%s) %.1f instructions per call%s\n", p[3], id[1], v[1] / calls,
                    p[3] == "sin_cos" ? ", including an indirect call" : " (six angles, inlined)" }'
rm -f "$log"
