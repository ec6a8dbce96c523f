#!/usr/bin/env python3
"""Helpers of run.sh.

    helper.py model ROBOT.yaml > ROBOT.pin     the robot for bench.cpp
    helper.py states ROBOT.yaml > STATES.json  check states for `robodyn eval`
    helper.py check STATES.json EVAL.json > CHECK.txt
    helper.py table SUMMARY.json PINOCCHIO.txt  the side-by-side table

(kinematics_reference.py builds the same model in Python, from `chain`.)

`model` converts a robodyn robot file (docs/robot-description.md) into the
plain numbers bench.cpp builds its Pinocchio model from, straight from the
Denavit-Hartenberg table (not from robodyn's body chain: an independent
reading of the same file).

Each joint i becomes one Pinocchio joint about (or along) its own z axis:

    placement(i) = L(i-1) P(i)        (relative to joint i-1; L(0) = base pose)
    motion(i)    = Rz(q + offset)  or  Tz(q + offset)
    link i       at L(i) after the motion

    standard  revolute   P = 1,                   L = Tz(d) Tx(a) Rx(alpha)
              prismatic  P = Rz(theta),           L = Tx(a) Rx(alpha)
    modified  revolute   P = Rx(alpha) Tx(a),     L = Tz(d)
              prismatic  P = Rx(alpha) Tx(a) Rz(theta), L = 1

and the payload sits at L(n) * tool after the last joint, where bench.cpp
also puts a frame for the tool pose and Jacobian. Motor inertia
(gear_ratio^2 * inertia) is Pinocchio's armature. Friction (link side,
viscous * qd + coulomb * sign(qd)) is not in Pinocchio's algorithms:
bench.cpp carries it beside the model and adds it where robodyn's functions
include it (forward dynamics, the derivatives) before comparing.

Output, whitespace-separated: n; gravity (3); then per joint: kind (0
revolute, 1 prismatic), offset, joint placement and link placement (each a
rotation row-major, 9, and a translation, 3), mass, com (3), inertia about
the com in link axes (xx yy zz xy xz yz), armature, viscous and coulomb
friction; then the payload:
placement relative to the last joint, mass, com, inertia.
"""

import ast
import json
import math
import random
import operator
import re
import sys

import numpy as np
import yaml

UNITS = {
    "length": {"m": 1.0, "cm": 0.01, "mm": 0.001},
    "angle": {"rad": 1.0, "deg": math.pi / 180.0},
    "mass": {"kg": 1.0, "g": 0.001},
}

_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv}


def _eval(node):
    if isinstance(node, ast.Expression):
        return _eval(node.body)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        return float(node.value)
    if isinstance(node, ast.Name) and node.id == "pi":
        return math.pi
    if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
        return _OPS[type(node.op)](_eval(node.left), _eval(node.right))
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        value = _eval(node.operand)
        return -value if isinstance(node.op, ast.USub) else value
    raise ValueError(f"not a robot-file expression: {ast.dump(node)}")


def number(value, dimension=None):
    """A YAML number or an expression like "pi/2", "-90 deg", "130 mm"."""
    if isinstance(value, (int, float)):
        return float(value)
    text = str(value).strip()
    scale = 1.0
    unit = re.match(r"^(.*[0-9.)\s])(mm|cm|m|rad|deg|kg|g)$", text)
    if unit:
        text, suffix = unit.group(1).strip(), unit.group(2)
        allowed = UNITS[dimension] if dimension else {k: v for u in UNITS.values() for k, v in u.items()}
        if suffix not in allowed:
            raise ValueError(f"{value!r}: unit {suffix} where a {dimension} is expected")
        scale = allowed[suffix]
    return _eval(ast.parse(text, mode="eval")) * scale


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def transform(rotation=None, translation=(0.0, 0.0, 0.0)):
    t = np.eye(4)
    if rotation is not None:
        t[:3, :3] = rotation
    t[:3, 3] = translation
    return t


def pose(p):
    p = p or {}
    xyz = [number(v, "length") for v in p.get("xyz", [0, 0, 0])]
    roll, pitch, yaw = [number(v, "angle") for v in p.get("rpy", [0, 0, 0])]
    return transform(rot_z(yaw) @ rot_y(pitch) @ rot_x(roll), xyz)


def inertia(link):
    link = link or {}
    i = link.get("inertia", {}) or {}
    m = number(link.get("mass", 0), "mass")
    com = [number(v, "length") for v in link.get("com", [0, 0, 0])]
    entries = [number(i.get(k, 0)) for k in ("xx", "yy", "zz", "xy", "xz", "yz")]
    return m, com, entries


def emit(t):
    return " ".join(repr(float(v)) for v in list(t[:3, :3].reshape(9)) + list(t[:3, 3]))


def chain(path):
    """The robot file as Pinocchio joints (the docstring's table): gravity,
    per joint (prismatic, offset, placement, link, (mass, com, inertia),
    armature), the tool placement on the last joint and the payload."""
    with open(path) as f:
        robot = yaml.safe_load(f)
    modified = robot.get("convention", "standard") == "modified"
    gravity = [number(v) for v in robot.get("gravity", [0, 0, -9.80665])]
    joints = []
    previous = pose(robot.get("base"))  # L(i-1), with the base pose folded into joint 1
    for joint in robot["joints"]:
        prismatic = joint.get("type", "revolute") == "prismatic"
        a = number(joint.get("a", 0), "length")
        alpha = number(joint.get("alpha", 0), "angle")
        d = number(joint.get("d", 0), "length")
        theta = number(joint.get("theta", 0), "angle")
        offset = number(joint.get("offset", 0), "length" if prismatic else "angle")
        x_step = transform(None, (a, 0, 0)) @ transform(rot_x(alpha))  # Tx(a) Rx(alpha)
        if modified:
            before = transform(rot_x(alpha)) @ transform(None, (a, 0, 0))
            if prismatic:
                before = before @ transform(rot_z(theta))
            after = np.eye(4) if prismatic else transform(None, (0, 0, d))
        else:
            before = transform(rot_z(theta)) if prismatic else np.eye(4)
            after = x_step if prismatic else transform(None, (0, 0, d)) @ x_step
        motor = joint.get("motor") or {}
        armature = number(motor.get("gear_ratio", 0)) ** 2 * number(motor.get("inertia", 0)) if motor else 0.0
        friction = joint.get("friction") or {}
        joints.append(
            {
                "prismatic": prismatic,
                "offset": offset,
                "placement": previous @ before,
                "link": after,
                "inertia": inertia(joint.get("link")),
                "armature": armature,
                "friction": (number(friction.get("viscous", 0)), number(friction.get("coulomb", 0))),
            }
        )
        previous = after
    return {
        "gravity": gravity,
        "joints": joints,
        "tool": previous @ pose(robot.get("tool")),
        "payload": inertia(robot.get("payload")),
    }


def model(path):
    robot = chain(path)
    out = [str(len(robot["joints"])), " ".join(repr(g) for g in robot["gravity"])]
    for joint in robot["joints"]:
        m, com, entries = joint["inertia"]
        out.append(
            f"{1 if joint['prismatic'] else 0} {joint['offset']!r} {emit(joint['placement'])} {emit(joint['link'])}"
            f" {m!r} " + " ".join(repr(v) for v in com + entries) + f" {joint['armature']!r}"
            f" {joint['friction'][0]!r} {joint['friction'][1]!r}"
        )
    m, com, entries = robot["payload"]
    out.append(f"{emit(robot['tool'])} {m!r} " + " ".join(repr(v) for v in com + entries))
    print("\n".join(out))


def states(path):
    """A few states for `robodyn eval`: zero, and random ones of every size,
    each with torques for the forward dynamics."""
    with open(path) as f:
        n = len(yaml.safe_load(f)["joints"])
    rng = random.Random(20240607)
    out = [{"q": [0.0] * n, "qd": [0.0] * n, "qdd": [0.0] * n, "applied_tau": [0.0] * n}]
    for _ in range(7):
        out.append(
            {
                "q": [rng.uniform(-math.pi, math.pi) for _ in range(n)],
                "qd": [rng.uniform(-3, 3) for _ in range(n)],
                "qdd": [rng.uniform(-10, 10) for _ in range(n)],
                "applied_tau": [rng.uniform(-10, 10) for _ in range(n)],
            }
        )
    print(json.dumps({"states": out}))


def check(states_path, eval_path):
    """Per state: q, qd, qdd, tau, then robodyn's M (row-major), V and G, the
    tool pose (rotation row-major, translation), the tool Jacobian
    (row-major), Jd qd, the forward dynamics of tau, M^-1 (row-major), and
    d tau / d q and d tau / d qd (row-major)."""
    with open(states_path) as f:
        given = json.load(f)["states"]
    with open(eval_path) as f:
        results = json.load(f)["states"]
    lines = [str(len(given))]
    for s, r in zip(given, results, strict=True):
        flat = lambda matrix: [x for row in matrix for x in row]  # noqa: E731
        values = s["q"] + s["qd"] + s["qdd"] + s["applied_tau"] + flat(r["M"]) + r["V"] + r["G"]
        values += flat(r["tool_pose"]["rotation"]) + r["tool_pose"]["translation"]
        values += flat(r["tool_jacobian"]) + r["tool_bias_acceleration"]
        values += r["forward_dynamics"] + flat(r["M_inverse"]) + flat(r["dtau_dq"]) + flat(r["dtau_dqd"])
        lines.append(" ".join(repr(float(v)) for v in values))
    print("\n".join(lines))


# robodyn's function, Pinocchio's, and what differs between the two.
# cg_*: Pinocchio's generated code (codegen.cpp) through its evalFunction;
# cg_*_raw: the compiled function alone, on inputs packed beforehand.
PAIRS = [
    ("inverse_dynamics", "rnea", "ours adds friction"),
    ("inverse_dynamics", "cg_rnea", "generated, evalFunction"),
    ("inverse_dynamics", "cg_rnea_raw", "generated, the compiled function alone"),
    ("mass_matrix", "crba", "Pinocchio fills the upper triangle only"),
    ("coriolis", "nonLinearEffects", "Pinocchio's is V + G"),
    ("gravity", "computeGeneralizedGravity", ""),
    ("forward_dynamics", "aba", "ours subtracts friction; Pinocchio's default (LOCAL) convention"),
    ("forward_dynamics", "cg_aba", "generated (WORLD convention), evalFunction"),
    ("forward_dynamics", "cg_aba_raw", "generated, the compiled function alone"),
    ("mass_matrix_inverse", "computeMinverse", "Pinocchio fills the upper triangle only"),
    ("mass_matrix_inverse", "cg_Minv", "generated (upper triangle), evalFunction"),
    ("mass_matrix_inverse", "cg_Minv_raw", "generated, the compiled function alone"),
    ("inverse_dynamics_derivatives", "computeRNEADerivatives", "Pinocchio's also gives M (dtau/dqdd)"),
    ("inverse_dynamics_derivatives", "cg_computeRNEADerivatives", "generated (also M), evalFunction"),
    ("inverse_dynamics_derivatives", "cg_computeRNEADerivatives_raw", "generated, the compiled function alone"),
    ("tool_pose", "forwardKinematics+updateFramePlacement", ""),
    ("tool_jacobian", "computeFrameJacobian", "LOCAL_WORLD_ALIGNED"),
    ("tool_jacobian", "forwardKinematics+computeJointJacobians+getFrameJacobian", "the same, the usual three calls"),
]


def table(summary_path, pinocchio_path):
    with open(summary_path) as f:
        ours = json.load(f)
    pin, order = {}, []
    with open(pinocchio_path) as f:
        for line in f:
            robot, function, ns = line.split()
            pin[robot, function] = float(ns)
            if robot not in order:
                order.append(robot)
    width = max(len(pin_function) for _, pin_function, _ in PAIRS)
    ours_width = max(len(function) for function, _, _ in PAIRS)
    print(
        f"{'robot':<10} {'robodyn':<{ours_width}} {'generated':>10} {'generic':>9} {'Pinocchio':<{width}} {'ns':>7}"
        f" {'pin/gen':>8} {'pin/generic':>11}  note"
    )
    for robot in order:
        if robot not in ours:
            continue
        for function, pin_function, note in PAIRS:
            if function not in ours[robot] or (robot, pin_function) not in pin:
                continue
            generated = ours[robot][function]["generated_ns"]
            generic = ours[robot][function]["generic_ns"]
            p = pin[robot, pin_function]
            print(
                f"{robot:<10} {function:<{ours_width}} {generated:>10.1f} {generic:>9.1f} {pin_function:<{width}} {p:>7.1f}"
                f" {p / generated:>7.2f}x {p / generic:>10.2f}x  {note}"
            )


if __name__ == "__main__":
    command, args = sys.argv[1], sys.argv[2:]
    {"model": model, "states": states, "check": check, "table": table}[command](*args)
