#!/usr/bin/env bash
# Pinocchio (C++, the official PyPI wheels) against robodyn on the same robot
# files and the same state pool. Not part of `cargo test` or CI.
#
#   bash benches/pinocchio/run.sh [ROBOT ...]      default: seed_arm puma560 panda_mdh chain12
#   bash benches/pinocchio/run.sh codegen [ROBOT ...]
#       the same, plus Pinocchio's generated code (step 3b): a few minutes
#       more per robot the first time (gcc compiles the generated C)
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
#    PyYAML (in $PIN_VENV, default target/pinocchio-venv; reused when there),
#    for `codegen` also CppAD and CppADCodeGen (`cmeel-cppad` 20250000.2,
#    `cmeel-cppadcodegen` 2.4.3, header only);
# 2. bench.cpp (and for `codegen` codegen.cpp) built with g++ -O3
#    -march=native -DNDEBUG against the wheels' headers (cmeel puts them in
#    site-packages/cmeel.prefix/include), header only: every algorithm is
#    compiled here, for this CPU;
# 3. per robot: helper.py reads the robot file (its D-H table, not robodyn's
#    body chain), bench.cpp checks Pinocchio's rnea, crba, gravity,
#    nonLinearEffects, aba, computeMinverse and computeRNEADerivatives, and
#    the tool frame's pose, Jacobian and classical acceleration
#    (LOCAL_WORLD_ALIGNED), against `robodyn eval` on 8 states (to 1e-9;
#    robodyn's friction added on Pinocchio's side), then times them (the tool
#    pose as forwardKinematics + updateFramePlacement, the tool Jacobian as
#    computeFrameJacobian, and as forwardKinematics + computeJointJacobians +
#    getFrameJacobian) on the 16,384 states of benches/dynamics.rs;
# 3b. for `codegen`: codegen.cpp has CppADCodeGen trace Pinocchio's rnea,
#    aba, computeMinverse and computeRNEADerivatives, write C, compile it
#    with gcc -Ofast -march=native into $CARGO_TARGET_DIR/pinocchio/cg/
#    ROBOT/*.so (rebuilt when ROBOT.pin changes), dlopen it, check it as in
#    3, and time both Pinocchio's evalFunction and the compiled function
#    alone;
# 4. unless SKIP_CARGO_BENCH=1, `cargo bench --bench dynamics` for the same
#    robots, then one table: robodyn generated and generic beside Pinocchio.
#
# For the native build of robodyn (as Pinocchio is built), run with
# RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=target/native
# PIN_VENV=target/pinocchio-venv.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
command=bench
if [ "${1:-}" = kinematics-reference ] || [ "${1:-}" = urdf-reference ] || [ "${1:-}" = codegen ]; then
    command=$1
    shift
fi
robots=("$@")
[ ${#robots[@]} -gt 0 ] || [ $command = kinematics-reference ] || [ $command = urdf-reference ] || robots=(seed_arm puma560 panda_mdh chain12)
target=${CARGO_TARGET_DIR:-$root/target}
venv=${PIN_VENV:-$target/pinocchio-venv}
work=$target/pinocchio
mkdir -p "$work"

if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import pinocchio, yaml" 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet "pin==4.1.0" cmeel-eigen pyyaml
fi
py=$venv/bin/python
if [ $command = codegen ] && ! "$venv/bin/pip" show --quiet cmeel-cppadcodegen 2>/dev/null; then
    "$venv/bin/pip" install --quiet "cmeel-cppad==20250000.2" "cmeel-cppadcodegen==2.4.3"
fi
if [ $command = kinematics-reference ]; then
    exec "$py" benches/pinocchio/kinematics_reference.py ${robots[@]+"${robots[@]}"}
fi
if [ $command = urdf-reference ]; then
    exec "$py" benches/pinocchio/urdf_reference.py ${robots[@]+"${robots[@]}"}
fi
prefix=$("$py" -c "import site; print(site.getsitepackages()[0])")/cmeel.prefix
[ -d "$prefix/include/pinocchio" ] || { echo "no Pinocchio headers under $prefix" >&2; exit 1; }
echo "Pinocchio $("$py" -c 'import pinocchio; print(pinocchio.__version__)'), headers in $prefix/include" >&2

# build NAME: benches/pinocchio/NAME.cpp into $work/NAME, when older than its sources.
build() {
    local binary=$work/$1
    if [ ! -x "$binary" ] || [ "benches/pinocchio/$1.cpp" -nt "$binary" ] || [ benches/pinocchio/common.hpp -nt "$binary" ]; then
        echo "building $1.cpp (a few minutes)" >&2
        # The compile definitions Pinocchio's CMake target exports (its joint
        # variant has more than boost's default 20 types).
        g++ -O3 -march=native -DNDEBUG -std=c++17 \
            -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
            -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
            -I"$prefix/include" -I"$prefix/include/eigen3" \
            "benches/pinocchio/$1.cpp" -o "$binary" -ldl
    fi
}
build bench
[ $command != codegen ] || build codegen

cargo build --release --quiet --bin robodyn
robodyn=$target/release/robodyn
: > "$work/pinocchio.txt"
for robot in "${robots[@]}"; do
    file=robots/$robot.yaml
    # Rewritten only when it changes: the generated libraries are of it.
    "$py" benches/pinocchio/helper.py model "$file" > "$work/$robot.pin.new"
    if cmp -s "$work/$robot.pin.new" "$work/$robot.pin"; then
        rm "$work/$robot.pin.new"
    else
        mv "$work/$robot.pin.new" "$work/$robot.pin"
    fi
    "$py" benches/pinocchio/helper.py states "$file" > "$work/$robot.states.json"
    "$robodyn" eval "$file" --states "$work/$robot.states.json" > "$work/$robot.eval.json"
    "$py" benches/pinocchio/helper.py check "$work/$robot.states.json" "$work/$robot.eval.json" \
        > "$work/$robot.check.txt"
    "$work/bench" "$work/$robot.pin" "$work/$robot.check.txt" "$robot" | tee -a "$work/pinocchio.txt"
    if [ $command = codegen ]; then
        generated=$work/cg/$robot
        # A library older than the model is of another model: build anew.
        if [ -d "$generated" ] && [ "$work/$robot.pin" -nt "$generated/stamp" ]; then
            rm -rf "$generated"
        fi
        mkdir -p "$generated"
        [ -e "$generated/stamp" ] || touch "$generated/stamp"
        "$work/codegen" "$work/$robot.pin" "$work/$robot.check.txt" "$robot" "$generated" \
            | tee -a "$work/pinocchio.txt"
    fi
done

if [ "${SKIP_CARGO_BENCH:-0}" != 1 ]; then
    filter=$(IFS='|'; echo "^(${robots[*]})/")
    cargo bench --bench dynamics -- "$filter" >&2
fi
echo
echo "ns per call: robodyn (criterion medians, $target/criterion/robodyn-summary.json) and Pinocchio (medians of 15 passes)"
"$py" benches/pinocchio/helper.py table "$target/criterion/robodyn-summary.json" "$work/pinocchio.txt"
