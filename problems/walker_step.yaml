# P3 with its "step" initial guess (shared/benchmarks/PROBLEMS.md): the same problem as walker.yaml,
# started from a straight-legged split stance blended into its leg-swapped copy 0.30 m ahead, hip
# height following the stance (right) leg, 0.6 rad swing-knee and 0.3 rad swing-hip flexion at
# mid-step (a half-sine bump), swing ankle keeping the foot flat within its limits; v by finite
# differences, forces and inputs zero, h = 0.03. Key states every 3 knots, interpolated between.
#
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
name: walker_step
description: (step guess) Planar biped, periodic half gait (left/right swap) minimizing the mechanical cost of transport.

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

initial_guess:                         # "step" (see the top of the file)
  kind: interpolate
  states:
    - knot: 0
      q: {base_x: 0.0000, base_z: 0.8765, base_pitch: 0.0000, hip_left: 0.1795, knee_left: -0.0000, ankle_left: -0.1795, hip_right: -0.1795, knee_right: 0.0000, ankle_right: 0.1795}
    - knot: 3
      q: {base_x: 0.0300, base_z: 0.8814, base_pitch: 0.0000, hip_left: 0.0509, knee_left: -0.1854, ankle_left: 0.1345, hip_right: -0.1433, knee_right: 0.0000, ankle_right: 0.1433}
    - knot: 6
      q: {base_x: 0.0600, base_z: 0.8852, base_pitch: 0.0000, hip_left: -0.0686, knee_left: -0.3527, ankle_left: 0.4213, hip_right: -0.1073, knee_right: 0.0000, ankle_right: 0.1073}
    - knot: 9
      q: {base_x: 0.0900, base_z: 0.8879, base_pitch: 0.0000, hip_left: -0.1709, knee_left: -0.4854, ankle_left: 0.6563, hip_right: -0.0715, knee_right: 0.0000, ankle_right: 0.0715}
    - knot: 12
      q: {base_x: 0.1200, base_z: 0.8895, base_pitch: 0.0000, hip_left: -0.2494, knee_left: -0.5706, ankle_left: 0.8000, hip_right: -0.0357, knee_right: 0.0000, ankle_right: 0.0357}
    - knot: 15
      q: {base_x: 0.1500, base_z: 0.8900, base_pitch: 0.0000, hip_left: -0.3000, knee_left: -0.6000, ankle_left: 0.8000, hip_right: 0.0000, knee_right: 0.0000, ankle_right: -0.0000}
    - knot: 18
      q: {base_x: 0.1800, base_z: 0.8895, base_pitch: 0.0000, hip_left: -0.3212, knee_left: -0.5706, ankle_left: 0.8000, hip_right: 0.0357, knee_right: 0.0000, ankle_right: -0.0357}
    - knot: 21
      q: {base_x: 0.2100, base_z: 0.8879, base_pitch: 0.0000, hip_left: -0.3145, knee_left: -0.4854, ankle_left: 0.7999, hip_right: 0.0715, knee_right: 0.0000, ankle_right: -0.0715}
    - knot: 24
      q: {base_x: 0.2400, base_z: 0.8852, base_pitch: 0.0000, hip_left: -0.2841, knee_left: -0.3527, ankle_left: 0.6367, hip_right: 0.1073, knee_right: 0.0000, ankle_right: -0.1073}
    - knot: 27
      q: {base_x: 0.2700, base_z: 0.8814, base_pitch: 0.0000, hip_left: -0.2363, knee_left: -0.1854, ankle_left: 0.4217, hip_right: 0.1433, knee_right: 0.0000, ankle_right: -0.1433}
    - knot: 30
      q: {base_x: 0.3000, base_z: 0.8765, base_pitch: 0.0000, hip_left: -0.1795, knee_left: -0.0000, ankle_left: 0.1795, hip_right: 0.1795, knee_right: 0.0000, ankle_right: -0.1795}
