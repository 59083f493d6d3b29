# The walker of P3 (problems/walker.yaml: same robot, half gait, mirror, stride and cost of
# transport, from the same straight-legged "stand" guess) told what a walk is, with the gait
# terms of issue 23 and no contact schedule:
# - support: some foot carries at least 5 % of the weight at every knot (no flight: a walk);
# - swing_clearance: a foot is either loaded or has its toe and heel at least 2 cm up;
# - duty_factor at_most 0.8: each foot is 2 cm up for at least 20 % of the half gait (it swings:
#   no shuffle with both feet down);
# - slip_work: a joule of friction work costs as much as a unit of cost of transport.
# P3's own optimum from the stand guess changes support about five times per half gait without a
# foot ever 5 mm up (a shuffle); this one alternates single support with each foot swung clear.
# The default schedule (no solver settings): slow, its first stage runs to Ipopt's max_iter.
name: walker_walk
description: The P3 walker told to walk (support, swing clearance, duty factor, slip work), alternating single support from the stand guess.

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
  - {kind: support, contacts: [toe_left, heel_left, toe_right, heel_right]}
  - {kind: duty_factor, contacts: [toe_left, heel_left, toe_right, heel_right], at_most: 0.8}
  - {kind: swing_clearance, contacts: [toe_left, heel_left, toe_right, heel_right], clearance: 0.02}

costs:
  - {kind: cost_of_transport, distance: base_x}
  - {kind: slip_work, weight: 1.0}

initial_guess:                         # "stand": straight legs, soles on the floor, moved 0.30 m
  kind: interpolate
  states:
    - knot: 0
      q: {base_x: 0.0, base_z: 0.89, base_pitch: 0.0, hip_left: 0.0, knee_left: 0.0, ankle_left: 0.0,
          hip_right: 0.0, knee_right: 0.0, ankle_right: 0.0}
    - knot: 30
      q: {base_x: 0.30, base_z: 0.89, base_pitch: 0.0, hip_left: 0.0, knee_left: 0.0, ankle_left: 0.0,
          hip_right: 0.0, knee_right: 0.0, ankle_right: 0.0}
