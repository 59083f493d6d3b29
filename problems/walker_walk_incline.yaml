# problems/walker_walk.yaml on a 5 degree incline (uphill in +x; the plane's normal
# (-sin 5°, 0, cos 5°)): the same gait terms, the same stand guess raised along the slope. The
# half gait's end is its start mirrored, 0.30 m along x (the stride fixed) and 0.30 tan 5° =
# 0.02625 m up (base_z out of the mirror, a periodic offset instead), so the walker climbs: the
# energy audit's potential change is m g 0.02625 m, where a free start height let an earlier
# plan "fall uphill" (-38.6 J). Slower than the flat walk: its first two relaxed stages run to
# Ipopt's max_iter.
name: walker_walk_incline
description: The walker told to walk, up a 5 degree incline, from the stand guess.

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
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [-0.087155742748, 0, 0.996194698092]}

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
    exclude: {q: [base_x, base_z]}             # x advances; its velocity is periodic
  - {kind: stride, joint: base_x, min: 0.30, max: 0.30}
  - {kind: periodic, q: [base_z], v: [], offset: {base_z: 0.026246599058}}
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
      q: {base_x: 0.30, base_z: 0.916246599058, base_pitch: 0.0, hip_left: 0.0, knee_left: 0.0, ankle_left: 0.0,
          hip_right: 0.0, knee_right: 0.0, ankle_right: 0.0}
