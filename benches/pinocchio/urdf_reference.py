#!/usr/bin/env python3
"""Reference dynamics from Pinocchio's own URDF parser, for tests/urdf_pinocchio.rs.

    bash benches/pinocchio/run.sh urdf-reference
    PYTHON urdf_reference.py [--erd DIR] [--robodyn BIN]   with the venv of run.sh

Two kinds of references, written into tests/data/urdf/:

1. Real URDFs nobody here wrote: the arms of the `example-robot-data` wheel
   (PyPI, version ERD_VERSION; unpacked into target/example-robot-data when
   --erd is not given). Each URDF whose licence allows it is copied into
   tests/data/urdf/NAME.urdf (the licences and sources are in
   tests/data/urdf/README.md), and tests/data/urdf/NAME.json holds, for
   COUNT random states, tau, M, V, G and the tool pose computed by
   `pinocchio.buildModelFromUrdf` then `buildReducedModel`, which locks at
   the neutral configuration (zero) every joint not on the path from the
   root to the tip: the chain robodyn loads. The chain is found here from
   Pinocchio's own model (the tip frame's parent joint and its ancestors),
   not from robodyn.
2. Round trips: every robots/ROBOT.yaml converted with `robodyn convert
   ROBOT.yaml --to urdf` (the CLI, built if --robodyn is not given) into
   tests/data/urdf/roundtrip/ROBOT.urdf, loaded by Pinocchio likewise, and
   its references written to tests/data/urdf/roundtrip/ROBOT.json.

Pinocchio's rnea ignores the URDF's <dynamics damping friction> (and URDF
has no motor inertia): the references are the rigid-body terms, and the
test compares robodyn with friction off.

States: q in [-pi, pi] (revolute) or [-0.2, 0.2] m (prismatic), qd in
[-2, 2], qdd in [-4, 4], from random.Random(SEED). A continuous joint's
Pinocchio configuration is (cos q, sin q).
"""

import argparse
import json
import math
import pathlib
import platform
import random
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pinocchio as pin

import helper

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "data" / "urdf"
SEED = 20250611
COUNT = 20
ERD_VERSION = "6.0.0"

# name, path inside the package's robots/ folder, tip link, tool link, licence
# (from the package folder's README.md or LICENSE, as the wheel ships it).
ROBOTS = [
    ("ur3", "ur_description/urdf/ur3_robot.urdf", None, "tool0", "BSD"),
    ("ur5", "ur_description/urdf/ur5_robot.urdf", None, "tool0", "BSD"),
    ("ur10", "ur_description/urdf/ur10_robot.urdf", None, "tool0", "BSD"),
    ("panda", "panda_description/urdf/panda.urdf", "panda_link8", "panda_hand_tcp", "Apache-2.0"),
    ("kinova", "kinova_description/robots/kinova.urdf", None, "j2s6s200_end_effector", "BSD"),
    ("xarm7", "xarm_description/urdf/xarm7.urdf", None, None, "BSD-3-Clause"),
    ("so101", "so_arm_description/urdf/so101.urdf", None, None, "Apache-2.0"),
]

DEFINITIONS = {
    "q": "joint values of the chain, root to tip (Pinocchio's q, except (cos q, sin q) for a continuous joint)",
    "tau": "rnea(q, qd, qdd) of the reduced model (rigid body only: no friction, no armature)",
    "M": "crba(q), symmetrised",
    "G": "computeGeneralizedGravity(q)",
    "V": "nonLinearEffects(q, qd) - G",
    "tool_pose": "the tool frame in the world (the root link): rotation (3 rows) and translation (m)",
}


def find_erd():
    """The wheel's robots/ folder, unpacked into target/ if needed."""
    target = ROOT / "target" / "example-robot-data"
    robots = target / "cmeel.prefix" / "share" / "example-robot-data" / "robots"
    if robots.is_dir():
        return robots
    wheels = target.with_name("example-robot-data-wheel")
    wheels.mkdir(parents=True, exist_ok=True)
    subprocess.run(
        [sys.executable, "-m", "pip", "download", "--no-deps", "-d", str(wheels),
         f"example-robot-data=={ERD_VERSION}"],
        check=True,
    )
    wheel = next(wheels.glob(f"example_robot_data-{ERD_VERSION}-*.whl"))
    with zipfile.ZipFile(wheel) as z:
        z.extractall(target)
    return robots


def chain_and_locked(model, tip):
    """Joint ids on the path root -> tip (the tip frame's joint and its
    ancestors), and every other joint id."""
    frame = model.frames[model.getFrameId(tip)]
    chain = []
    j = frame.parentJoint
    while j != 0:
        chain.append(j)
        j = model.parents[j]
    chain.reverse()
    locked = [j for j in range(1, model.njoints) if j not in chain]
    return chain, locked


def leaf_link(model):
    """The tip when the URDF does not say: the body frame of the one joint
    that is no joint's parent."""
    leaves = [j for j in range(1, model.njoints) if j not in list(model.parents)[1:]]
    if len(leaves) != 1:
        raise SystemExit(f"{model.name}: {len(leaves)} leaf joints: name a tip")
    bodies = [f for f in model.frames if f.type == pin.FrameType.BODY and f.parentJoint == leaves[0]
              and f.parentFrame == model.getFrameId(model.names[leaves[0]])]
    return bodies[0].name


def configuration(model, q):
    """Pinocchio's configuration for joint values q (one per joint)."""
    config = pin.neutral(model)
    for j, value in zip(range(1, model.njoints), q):
        joint = model.joints[j]
        if joint.nq == 2:
            config[joint.idx_q] = math.cos(value)
            config[joint.idx_q + 1] = math.sin(value)
        else:
            config[joint.idx_q] = value
    return config


def rows(m):
    return [list(map(float, r)) for r in np.asarray(m)]


def reference(path, tip, tool, name, source, licence, gravity=None):
    full = pin.buildModelFromUrdf(str(path))
    if gravity is not None:
        full.gravity.linear = np.array(gravity)
    tip = tip or leaf_link(full)
    chain, locked = chain_and_locked(full, tip)
    locked_names = [full.names[j] for j in locked]
    model = pin.buildReducedModel(full, locked, pin.neutral(full)) if locked else full
    data = model.createData()
    tool_frame = model.getFrameId(tool or tip)
    rng = random.Random(SEED)
    n = model.nv
    prismatic = [model.joints[j].shortname().startswith("JointModelP") for j in range(1, model.njoints)]
    states = []
    for _ in range(COUNT):
        q = [rng.uniform(-0.2, 0.2) if p else rng.uniform(-math.pi, math.pi) for p in prismatic]
        qd = [rng.uniform(-2, 2) for _ in range(n)]
        qdd = [rng.uniform(-4, 4) for _ in range(n)]
        config = configuration(model, q)
        v, a = np.array(qd), np.array(qdd)
        tau = pin.rnea(model, data, config, v, a).copy()
        mass = pin.crba(model, data, config).copy()
        mass = np.triu(mass) + np.triu(mass, 1).T
        gravity = pin.computeGeneralizedGravity(model, data, config).copy()
        coriolis = pin.nonLinearEffects(model, data, config, v).copy() - gravity
        pin.framesForwardKinematics(model, data, config)
        pose = data.oMf[tool_frame]
        states.append({
            "q": q, "qd": qd, "qdd": qdd,
            "tau": list(map(float, tau)), "M": rows(mass), "V": list(map(float, coriolis)),
            "G": list(map(float, gravity)),
            "tool_pose": {"rotation": rows(pose.rotation), "translation": list(map(float, pose.translation))},
        })
    return {
        "robot": name,
        "source": source,
        "licence": licence,
        "tip": tip,
        "tool": tool or tip,
        "dof": n,
        "joints": [model.names[j] for j in range(1, model.njoints)],
        "locked": locked_names,
        "gravity": list(map(float, model.gravity.linear)),
        "versions": {"pinocchio": pin.__version__, "example-robot-data": ERD_VERSION,
                     "python": platform.python_version(), "numpy": np.__version__},
        "seed": SEED,
        "count": COUNT,
        "definitions": DEFINITIONS,
        "states": states,
    }


def write(path, value):
    path.write_text(json.dumps(value, indent=1) + "\n")
    print(f"wrote {path.relative_to(ROOT)}", file=sys.stderr)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--erd", type=pathlib.Path, help="example-robot-data's robots/ folder")
    parser.add_argument("--robodyn", type=pathlib.Path, help="the robodyn binary")
    parser.add_argument("--skip-roundtrip", action="store_true")
    args = parser.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    robots = args.erd or find_erd()
    for name, relative, tip, tool, licence in ROBOTS:
        source = robots / relative
        copy = OUT / f"{name}.urdf"
        shutil.copyfile(source, copy)
        write(OUT / f"{name}.json",
              reference(copy, tip, tool, name, f"example-robot-data {ERD_VERSION}: robots/{relative}", licence))
    if args.skip_roundtrip:
        return
    robodyn = args.robodyn
    if robodyn is None:
        subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "robodyn"], cwd=ROOT, check=True)
        robodyn = ROOT / "target" / "release" / "robodyn"
    out = OUT / "roundtrip"
    out.mkdir(exist_ok=True)
    for yaml in sorted((ROOT / "robots").glob("*.yaml")):
        urdf = out / f"{yaml.stem}.urdf"
        relative = f"robots/{yaml.name}"
        subprocess.run([str(robodyn), "convert", relative, "--to", "urdf", "-o", str(urdf)], cwd=ROOT, check=True)
        # URDF has no gravity: the robot file's, as robodyn's test passes it.
        gravity = helper.chain(yaml)["gravity"]
        write(out / f"{yaml.stem}.json",
              reference(urdf, None, "tool", yaml.stem, f"{relative} via robodyn convert",
                        "as robodyn (MIT OR Apache-2.0)", gravity))


if __name__ == "__main__":
    main()
