# A contact-free swing-up: the fully actuated double pendulum of robots/double_pendulum.urdf
# starts hanging at rest and ends upright at rest (q = (pi, 0)) after T = 2 s, at least effort.
# No contact pairs at all: a test bed for the time discretisation of the smooth dynamics.
name: double_pendulum
description: Swing a fully actuated double pendulum up from hanging to upright in 2 s.

robot:
  urdf: ../robots/double_pendulum.urdf
  actuators:
    - {joint: shoulder, effort: 10.0}   # N m
    - {joint: elbow, effort: 10.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:                             # the format needs one; nothing touches it (no contacts)
    - {name: ground, kind: plane, point: [0, 0, -10], normal: [0, 0, 1]}

contacts: []

joint_limits: {source: "off"}

dynamics:
  integrator: midpoint                  # backward Euler (eq. 7) lands on a spurious root of its
                                        # implicit step at this h: the elbow jumps by 48 rad/s in
                                        # one step (tests/test_integrator_order.py)

horizon:
  steps: 40
  time_step: {kind: fixed, h: 0.05}     # T = 2 s

initial:
  q: {shoulder: 0.0, elbow: 0.0}
  v: {shoulder: 0.0, elbow: 0.0}
final:
  q: {shoulder: 3.141592653589793, elbow: 0.0}
  v: {shoulder: 0.0, elbow: 0.0}

costs:
  - {kind: effort, weight: 1.0}         # h * sum_k |u_k|^2
