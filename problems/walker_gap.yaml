# Seed Fig. 10: one step of the walker across an 11 cm gap in the floor (0.25 < x < 0.36 m). Same
# robot, contacts, cost and "step" guess as walker_step.yaml (P3 with its step guess); the floor is
# terrain made of two solid blocks, whose signed distance sees the gap's edges and walls, so no foot
# can be supported over it. The gap lies between the stance toe (0.23 m) and where the swing heel
# lands; a foot-placement constraint makes the landing heel touch down beyond it.
# A 15 cm gap (0.30-0.45 m) with a longer stride did not converge in three tries (see README).
name: walker_gap
description: The walker steps over an 11 cm gap (seed Fig. 10).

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
    - name: ground
      kind: terrain
      blocks:
        - {x: [-10.0, 0.25], top: 0.0}    # floor before the gap
        - {x: [0.36, 10.0], top: 0.0}     # floor after it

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
  - {kind: foot_placement, contact: heel_left, x: [0.37, 1.0], z: [-0.001, 0.0]}   # land beyond the gap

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
