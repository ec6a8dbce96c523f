# The second joint moves no mass and no motor inertia: M(q) is singular, so
# forward dynamics and M⁻¹ do not exist and cannot be generated.
name: massless_joint
joints:
  - {a: 0.3, link: {mass: 1.0, com: [0.15, 0, 0]}}
  - {a: 0.2, link: {mass: 0.0}}
