# Seed Fig. 10, a stride change forced by terrain: runner_stride.yaml's two steps from and to the
# nominal gait's start state (guesses/runner_point.mcap, knot 0; final base_x free) over a floor
# with a 12 cm gap (1.12 < x < 1.24 m, two blocks with tops at z = 0) where the flat stride's
# second foothold falls (the left foot at 1.156 m, guesses/runner_stride.mcap). No
# foot_placement constraint: the terrain alone makes the left foot land elsewhere (1.40 m).
# N = 70 steps of at most 10 ms (the plan sits at 8 ms). The guess is runner_long_stride.yaml's
# optimum (its foot forced to 1.30 m on the flat floor), stored as guesses/runner_long_stride.mcap
# (`cto solve problems/runner_long_stride.yaml -o problems/guesses/runner_long_stride.mcap`),
# resampled onto the 70 steps. Measured from guesses/runner_stride.mcap (gap 1.10-1.22 m,
# N = 60, h <= 8 ms then 12 ms): schedule [0] with warm_start 1500 iterations, not converged;
# the default schedule 4262 iterations, not converged. From the long stride, N = 60, h <= 12 ms:
# solved but replay ratio 1.01; N = 70, h <= 10 ms with the gap at 1.10-1.22 m: replay ratio
# 1.93 (the trailing foot slid to the gap's edge and carried 62 N on its corner).
name: runner_ledge
description: The runner_point runner over a full stride across a gap where its nominal second foothold was (seed Fig. 10).

robot:
  urdf: ../robots/runner_point.urdf
  actuators:
    - {joint: hip_left, effort: 150.0}
    - {joint: hip_right, effort: 150.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - name: ground
      kind: terrain
      blocks:
        - {x: [-10.0, 1.12], top: 0.0, bottom: -2.0}    # floor before the gap
        - {x: [1.24, 10.0], top: 0.0, bottom: -2.0}     # floor after it

contacts:
  - {name: foot_left,  link: tarsus_left,  point: [0, 0, -0.45], surface: ground, friction: 1.0}
  - {name: foot_right, link: tarsus_right, point: [0, 0, -0.45], surface: ground, friction: 1.0}

joint_limits: {source: urdf, joints: [knee_left, knee_right]}   # [0.5, 2.4] rad, two stops each

passive:
  - {kind: joint_spring, name: knee_spring_left,  joint: knee_left,  stiffness: 800.0, rest: 0.7}
  - {kind: joint_spring, name: knee_spring_right, joint: knee_right, stiffness: 800.0, rest: 0.7}
  - {kind: tendon, name: strap_left,  a: {link: shank_left,  point: [0, 0, -0.05]}, b: {link: tarsus_left,  point: [0, 0, 0.06]},
     stiffness: 20000.0, rest_length: 0.47}
  - {kind: tendon, name: strap_right, a: {link: shank_right, point: [0, 0, -0.05]}, b: {link: tarsus_right, point: [0, 0, 0.06]},
     stiffness: 20000.0, rest_length: 0.47}
  - {kind: loop_closure, name: four_bar_left,  a: {link: rod_left,  point: [0, 0, -0.55]}, b: {link: tarsus_left,  point: [0, 0, 0.06]}, axes: [x, z]}
  - {kind: loop_closure, name: four_bar_right, a: {link: rod_right, point: [0, 0, -0.55]}, b: {link: tarsus_right, point: [0, 0, 0.06]}, axes: [x, z]}

dynamics: {integrator: backward_euler, contact_condition: discrete_gradient}

horizon:
  steps: 70
  time_step: {kind: free_common, h_min: 0.004, h_max: 0.010, guess: 0.008}

initial:
  result: {file: guesses/runner_point.mcap, knot: 0}
final:
  result: {file: guesses/runner_point.mcap, knot: 0, free: {q: [base_x]}}

constraints:
  - {kind: stride, joint: base_x, min: 0.6}

costs:
  - {kind: cost_of_transport, distance: base_x}
  - {kind: effort, weight: 1.0e-5}

complementarity:
  form: relaxed
  schedule: [1.0e-2, 1.0e-3, 0.0]

solver:
  ipopt: {max_iter: 1500}

initial_guess:                         # the long stride's optimum (see the top), on 70 steps
  kind: result
  file: guesses/runner_long_stride.mcap
  resample: true
