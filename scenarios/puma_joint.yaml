# A joint-space move of the Puma 560: from the zero configuration to
# RTB's nominal configuration `qn` turned 90 degrees at the waist. Every
# joint moves in proportion to its travel on one trapezoidal profile, whose
# speed and acceleration are those of joint 3 (the largest travel, 180 deg):
# at most 1.5 rad/s and 3 rad/s², so the move takes pi/1.5 + 0.5 = 2.59 s.
# Three loads: the arm alone, a 2 kg gripper 50 mm beyond the flange, and the
# arm pressing the tool 20 N along its own z axis (the surface pushes back).
#
# Run it: cargo run --release -- analyze scenarios/puma_joint.yaml
robot: ../robots/puma560.yaml          # relative to this file
path:
  joint:                               # one value per joint, rad or with a unit
    from: [0, 0, 0, 0, 0, 0]
    to: ["90 deg", "45 deg", "-180 deg", 0, "45 deg", 0]
profile: {kind: trapezoidal, peak_speed: 1.5, peak_acceleration: 3}   # rad/s, rad/s²
samples: 501
loads:
  - {name: unloaded}
  - name: 2 kg gripper
    payload: {mass: 2, com: [0, 0, "50 mm"], inertia: {xx: 0.004, yy: 0.004, zz: 0.002}}
  - name: pressing 20 N
    tool_force: [0, 0, -20]            # on the robot, tool axes, N
