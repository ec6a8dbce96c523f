#!/usr/bin/env python3
"""Reference tool kinematics from Pinocchio, for tests/reference_kinematics.rs.

    bash benches/pinocchio/run.sh kinematics-reference [ROBOT ...]
    PYTHON kinematics_reference.py [ROBOT ...]   with the venv of run.sh

writes tests/data/reference/kinematics/ROBOT.json for every robot of
robots/ (or the ones named): per state the tool pose, the tool Jacobian and
Jd qd computed by Pinocchio on a model built from the robot file's D-H table
by helper.py's `chain` (the reading bench.cpp uses, independent of
robodyn's body chain), with a frame at the tool.

States: for puma560 and panda_mdh the 20 states (q, qd) of
tests/data/reference/ROBOT.json; for every other robot 20 random states,
q in [-pi, pi] and qd in [-3, 3] from Python's random.Random(SEED).

Each file also records, as `checks`, how closely Pinocchio's Jacobian and
Jd qd match central differences of its own pose and Jacobian along
q(t) = q + t qd: an independent check of the frame and of the definitions.
"""

import json
import math
import pathlib
import platform
import random
import sys

import numpy as np
import pinocchio as pin

import helper

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "data" / "reference" / "kinematics"
# Robots whose dynamics reference (tests/data/reference/ROBOT.json) gives the states.
FROM_DYNAMICS_REFERENCE = ("puma560", "panda_mdh")
SEED = 20240917
COUNT = 20
STEP = 1e-5  # of the central differences in `checks`

DEFINITIONS = {
    "frame": "world frame of the robot file (its base included); the tool frame is L(n) * tool on the last body",
    "q": "robodyn's joint values: theta = q + offset (revolute), d = q + offset (prismatic); Pinocchio's q is q + offset",
    "tool_pose": "the tool frame in the world: rotation (3 rows) and translation (m)",
    "tool_jacobian": "6 rows (vx vy vz wx wy wz) by n columns: Pinocchio's computeFrameJacobian(..., "
    "LOCAL_WORLD_ALIGNED), the tool point's velocity and the tool's angular velocity in world axes per unit qd",
    "tool_bias_acceleration": "Jd qd = [a; wd] at qdd = 0: forwardKinematics(q, qd, 0) then "
    "getFrameClassicalAcceleration(..., LOCAL_WORLD_ALIGNED); a is the second time derivative of the "
    "tool point's position (classical, not spatial), world axes",
    "checks": "max |difference| / max(1, max |value|) over all states of J qd against central differences "
    "(step STEP) of the tool pose along q + t qd (translation; angular velocity from the rotation), and of "
    "Jd qd against central differences of J(q + t qd) qd",
}


def se3(t):
    return pin.SE3(np.array(t[:3, :3]), np.array(t[:3, 3]))


def pinocchio_model(robot):
    """The Pinocchio model of bench.cpp's `load`, with the tool frame."""
    model = pin.Model()
    model.gravity.linear = np.array(robot["gravity"])
    parent = 0
    for i, joint in enumerate(robot["joints"]):
        kind = pin.JointModelPZ() if joint["prismatic"] else pin.JointModelRZ()
        parent = model.addJoint(parent, kind, se3(joint["placement"]), f"joint{i + 1}")
        model.appendBodyToJoint(parent, spatial_inertia(joint["inertia"]), se3(joint["link"]))
    model.appendBodyToJoint(parent, spatial_inertia(robot["payload"]), se3(robot["tool"]))
    model.armature = np.array([joint["armature"] for joint in robot["joints"]])
    tool = model.addFrame(pin.Frame("tool", parent, se3(robot["tool"]), pin.FrameType.OP_FRAME))
    return model, tool


def spatial_inertia(entries):
    m, com, (xx, yy, zz, xy, xz, yz) = entries
    return pin.Inertia(m, np.array(com), np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]))


class Tool:
    """Pinocchio's tool kinematics at robodyn's joint values."""

    def __init__(self, robot):
        self.model, self.frame = pinocchio_model(robot)
        self.data = self.model.createData()
        self.offset = np.array([joint["offset"] for joint in robot["joints"]])

    def pose(self, q):
        pin.forwardKinematics(self.model, self.data, q + self.offset)
        placement = pin.updateFramePlacement(self.model, self.data, self.frame)
        return placement.rotation.copy(), placement.translation.copy()

    def jacobian(self, q):
        return pin.computeFrameJacobian(
            self.model, self.data, q + self.offset, self.frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        ).copy()

    def bias_acceleration(self, q, qd):
        pin.forwardKinematics(self.model, self.data, q + self.offset, qd, np.zeros_like(qd))
        a = pin.getFrameClassicalAcceleration(
            self.model, self.data, self.frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        )
        return a.vector.copy()


def relative(a, b):
    return float(np.max(np.abs(a - b)) / max(1.0, np.max(np.abs(a)), np.max(np.abs(b))))


def differences(tool, q, qd):
    """J qd and Jd qd against central differences along q + t qd."""
    (r_plus, p_plus), (r_minus, p_minus) = tool.pose(q + STEP * qd), tool.pose(q - STEP * qd)
    angular = pin.log3(r_plus @ r_minus.T) / (2 * STEP)  # world axes
    twist = np.concatenate([(p_plus - p_minus) / (2 * STEP), angular])
    jd_qd = (tool.jacobian(q + STEP * qd) - tool.jacobian(q - STEP * qd)) @ qd / (2 * STEP)
    return relative(tool.jacobian(q) @ qd, twist), relative(tool.bias_acceleration(q, qd), jd_qd)


def states_of(name, n):
    if name in FROM_DYNAMICS_REFERENCE:
        path = ROOT / "tests" / "data" / "reference" / f"{name}.json"
        with open(path) as f:
            reference = json.load(f)
        states = [(s["q"], s["qd"]) for s in reference["states"]]
        assert len(states) == COUNT, f"{path}: {len(states)} states"
        source = {"states_from": f"tests/data/reference/{name}.json (q and qd)", "seed": reference["seed"]}
        return states, source
    rng = random.Random(SEED)
    states = [
        ([rng.uniform(-math.pi, math.pi) for _ in range(n)], [rng.uniform(-3.0, 3.0) for _ in range(n)])
        for _ in range(COUNT)
    ]
    source = {
        "states_from": "random: q in [-pi, pi], qd in [-3, 3], Python random.Random(seed), q then qd per state",
        "seed": SEED,
    }
    return states, source


def reference(name):
    file = f"robots/{name}.yaml"
    robot = helper.chain(ROOT / file)
    n = len(robot["joints"])
    tool = Tool(robot)
    states, source = states_of(name, n)
    out, worst_velocity, worst_acceleration = [], 0.0, 0.0
    for q, qd in states:
        q, qd = np.array(q, dtype=float), np.array(qd, dtype=float)
        rotation, translation = tool.pose(q)
        velocity, acceleration = differences(tool, q, qd)
        worst_velocity, worst_acceleration = max(worst_velocity, velocity), max(worst_acceleration, acceleration)
        out.append(
            {
                "q": q.tolist(),
                "qd": qd.tolist(),
                "tool_pose": {"rotation": rotation.tolist(), "translation": translation.tolist()},
                "tool_jacobian": tool.jacobian(q).tolist(),
                "tool_bias_acceleration": tool.bias_acceleration(q, qd).tolist(),
            }
        )
    return {
        "robot": name,
        "source": file,
        **source,
        "count": len(out),
        "dof": n,
        "versions": {"pinocchio": pin.__version__, "numpy": np.__version__, "python": platform.python_version()},
        "definitions": {**DEFINITIONS, "checks": DEFINITIONS["checks"].replace("STEP", repr(STEP))},
        "checks": {"J_qd_vs_differences": worst_velocity, "Jd_qd_vs_differences": worst_acceleration},
        "states": out,
    }


def dump(value, indent=0):
    """JSON with lists of numbers on one line."""
    pad = "  " * (indent + 1)
    if isinstance(value, dict):
        items = [f"{pad}{json.dumps(k)}: {dump(v, indent + 1)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + "  " * indent + "}"
    if isinstance(value, list) and value and isinstance(value[0], (dict, list)):
        return "[\n" + ",\n".join(pad + dump(v, indent + 1) for v in value) + "\n" + "  " * indent + "]"
    return json.dumps(value)


def main(names):
    names = names or sorted(p.stem for p in (ROOT / "robots").glob("*.yaml"))
    OUT.mkdir(parents=True, exist_ok=True)
    for name in names:
        data = reference(name)
        checks = data["checks"]
        # Central differences of step 1e-5 are good to about 1e-9 here; a
        # frame or a definition that is off shows at 1e-3 or more.
        if max(checks.values()) > 1e-7:
            sys.exit(f"{name}: Pinocchio's Jacobian or Jd qd disagrees with differences of its pose: {checks}")
        path = OUT / f"{name}.json"
        path.write_text(dump(data) + "\n")
        print(f"{path.relative_to(ROOT)}: {data['count']} states, checks {checks}", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])
