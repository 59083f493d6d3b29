# P3 of the shared benchmark set (seed section 4.3, Spring-Flamingo-like): a planar biped finds a
# periodic walking gait, as a half gait (one step) that ends in the leg-swapped copy of its start
# (eq. 39), advancing at least 0.30 m, minimizing the mechanical cost of transport (eq. 37).
# No mode schedule is given: the "stand" guess has both feet flat on the floor all the time.
#
# Horizon: P3 says "N = 30 knots". cto's N counts intervals (DESIGN.md: "N the number of
# intervals"), and the measurement P3 was written against ("walker P3 ... N = 30") used 30
# intervals, so steps = 30 (31 knots, knot 0..30).
# base_x at knot 0 is pinned to 0: the problem is invariant under translation in x, and the pin
# only removes that flat direction (it changes no gait).
name: walker
description: Planar biped, periodic half gait (left/right swap) minimizing the mechanical cost of transport.

robot:
  urdf: ../robots/walker.urdf
  actuators:
    - {joint: hip_left,    effort: 50.0}
    - {joint: knee_left,   effort: 50.0}
    - {joint: ankle_left,  effort: 50.0}
    - {joint: hip_right,   effort: 50.0}
    - {joint: knee_right,  effort: 50.0}
    - {joint: ankle_right, effort: 50.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:                              # toe 0.10 m ahead of, heel 0.05 m behind the ankle, on the sole
  - {name: toe_left,   link: toe_left,   surface: ground, friction: 1.0}
  - {name: heel_left,  link: heel_left,  surface: ground, friction: 1.0}
  - {name: toe_right,  link: toe_right,  surface: ground, friction: 1.0}
  - {name: heel_right, link: heel_right, surface: ground, friction: 1.0}

joint_limits:                          # URDF limits as complementarity (eqs. 17-19)
  source: urdf
  joints: [hip_left, knee_left, ankle_left, hip_right, knee_right, ankle_right]

dynamics:                              # backward Euler as eq. (7); the normal force through a discrete
  integrator: backward_euler           # gradient, so the floor cannot do positive work (the seed's
  contact_condition: discrete_gradient # position-level eqs. (8), (13) are `position`)

horizon:
  steps: 30
  time_step: {kind: free_common, h_min: 0.01, h_max: 0.05, guess: 0.03}

initial:
  q: {base_x: 0.0}

constraints:
  - kind: symmetric                    # x_N = mirror(x_0): left and right legs swapped (eq. 39)
    pairs: [[hip_left, hip_right], [knee_left, knee_right], [ankle_left, ankle_right]]
    exclude: {q: [base_x]}             # x advances; its velocity is periodic
  - {kind: stride, joint: base_x, min: 0.30}   # x_N >= x_0 + 0.30 m

costs:
  - {kind: cost_of_transport, distance: base_x}   # (1/(m g d)) sum_k h_k sum_i |qdot_ki u_ki|

complementarity:                       # P3 leaves the schedule open; from the stand guess this one
  form: relaxed                        # solves in ~8 s here, the default [1e-2, 1e-3, 0] in ~26 s
  schedule: [1.0e-3, 0.0]

initial_guess:                         # "stand": straight legs, soles on the floor, moved 0.30 m
  kind: interpolate
  states:
    - knot: 0
      q: {base_x: 0.0, base_z: 0.89, base_pitch: 0.0, hip_left: 0.0, knee_left: 0.0, ankle_left: 0.0,
          hip_right: 0.0, knee_right: 0.0, ankle_right: 0.0}
    - knot: 30
      q: {base_x: 0.30, base_z: 0.89, base_pitch: 0.0, hip_left: 0.0, knee_left: 0.0, ankle_left: 0.0,
          hip_right: 0.0, knee_right: 0.0, ankle_right: 0.0}
