#!/usr/bin/env bash
# Pinocchio (C++, the official PyPI wheels) against robodyn on the same robot
# files and the same state pool. Not part of `cargo test` or CI.
#
#   bash benches/pinocchio/run.sh [ROBOT ...]      default: seed_arm puma560 panda_mdh chain12
#   bash benches/pinocchio/run.sh kinematics-reference [ROBOT ...]
#       only step 1, then kinematics_reference.py (default: every robot of
#       robots/): writes tests/data/reference/kinematics/ROBOT.json
#   bash benches/pinocchio/run.sh urdf-reference [ARGS ...]
#       only step 1, then urdf_reference.py: fetches the example-robot-data
#       wheel (pip download), copies its arms' URDFs into tests/data/urdf/ and
#       writes Pinocchio's references beside them, and the round trips of
#       robots/*.yaml through `robodyn convert --to urdf`
#
# 1. a virtual environment with `pin` (Pinocchio 4.1.0), `cmeel-eigen` and
#    PyYAML (in $PIN_VENV, default target/pinocchio-venv; reused when there);
# 2. bench.cpp built with g++ -O3 -march=native -DNDEBUG against the wheels'
#    headers (cmeel puts them in site-packages/cmeel.prefix/include), header
#    only: every algorithm is compiled here, for this CPU;
# 3. per robot: helper.py reads the robot file (its D-H table, not robodyn's
#    body chain), bench.cpp checks Pinocchio's rnea, crba, gravity and
#    nonLinearEffects, and the tool frame's pose, Jacobian and classical
#    acceleration (LOCAL_WORLD_ALIGNED), against `robodyn eval` on 8 states
#    (to 1e-9), then times the four, the tool pose (forwardKinematics +
#    updateFramePlacement) and the tool Jacobian (computeFrameJacobian, and
#    forwardKinematics + computeJointJacobians + getFrameJacobian) on the
#    16,384 states of benches/dynamics.rs;
# 4. unless SKIP_CARGO_BENCH=1, `cargo bench --bench dynamics` for the same
#    robots, then one table: robodyn generated and generic beside Pinocchio.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
command=bench
if [ "${1:-}" = kinematics-reference ] || [ "${1:-}" = urdf-reference ]; then
    command=$1
    shift
fi
robots=("$@")
[ ${#robots[@]} -gt 0 ] || [ $command != bench ] || robots=(seed_arm puma560 panda_mdh chain12)
target=${CARGO_TARGET_DIR:-$root/target}
venv=${PIN_VENV:-$target/pinocchio-venv}
work=$target/pinocchio
mkdir -p "$work"

if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import pinocchio, yaml" 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet "pin==4.1.0" cmeel-eigen pyyaml
fi
py=$venv/bin/python
if [ $command = kinematics-reference ]; then
    exec "$py" benches/pinocchio/kinematics_reference.py ${robots[@]+"${robots[@]}"}
fi
if [ $command = urdf-reference ]; then
    exec "$py" benches/pinocchio/urdf_reference.py ${robots[@]+"${robots[@]}"}
fi
prefix=$("$py" -c "import site; print(site.getsitepackages()[0])")/cmeel.prefix
[ -d "$prefix/include/pinocchio" ] || { echo "no Pinocchio headers under $prefix" >&2; exit 1; }
echo "Pinocchio $("$py" -c 'import pinocchio; print(pinocchio.__version__)'), headers in $prefix/include" >&2

bench=$work/bench
if [ ! -x "$bench" ] || [ benches/pinocchio/bench.cpp -nt "$bench" ]; then
    echo "building bench.cpp (about a minute)" >&2
    # The compile definitions Pinocchio's CMake target exports (its joint
    # variant has more than boost's default 20 types).
    g++ -O3 -march=native -DNDEBUG -std=c++17 \
        -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
        -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
        -I"$prefix/include" -I"$prefix/include/eigen3" \
        benches/pinocchio/bench.cpp -o "$bench"
fi

cargo build --release --quiet --bin robodyn
robodyn=$target/release/robodyn
: > "$work/pinocchio.txt"
for robot in "${robots[@]}"; do
    file=robots/$robot.yaml
    "$py" benches/pinocchio/helper.py model "$file" > "$work/$robot.pin"
    "$py" benches/pinocchio/helper.py states "$file" > "$work/$robot.states.json"
    "$robodyn" eval "$file" --states "$work/$robot.states.json" > "$work/$robot.eval.json"
    "$py" benches/pinocchio/helper.py check "$work/$robot.states.json" "$work/$robot.eval.json" \
        > "$work/$robot.check.txt"
    "$bench" "$work/$robot.pin" "$work/$robot.check.txt" "$robot" | tee -a "$work/pinocchio.txt"
done

if [ "${SKIP_CARGO_BENCH:-0}" != 1 ]; then
    filter=$(IFS='|'; echo "^(${robots[*]})/")
    cargo bench --bench dynamics -- "$filter" >&2
fi
echo
echo "ns per call: robodyn (criterion medians, $target/criterion/robodyn-summary.json) and Pinocchio (medians of 15 passes)"
"$py" benches/pinocchio/helper.py table "$target/criterion/robodyn-summary.json" "$work/pinocchio.txt"
