# Seed Figs. 9-10, the 20 cm step down: runner_stride.yaml's two steps from the nominal gait's
# start state (guesses/runner_point.mcap, knot 0) to the same state 20 cm lower (shift base_z
# -0.2; final base_x free), over terrain made of two blocks: the upper floor (z = 0) up to the
# riser at x = 0.65 m, between the first stance foot (0.49 m) and the second landing, and the
# lower floor (z = -0.2 m) beyond. The descent takes 0.64 s against the flat stride's 0.48 s.
# Why 80 steps of at most 8 ms: on runner_stride's 60 steps with h <= 12 ms the same problem
# converges (531 iterations, h = 10.56 ms) but fails the replay (ratio 1.69): the stepper
# puts 136 N under the swing foot where it brushes the upper floor at 6 m/s with no planned
# force, no force where the plan lands the stance foot with a 106 N impulse, and 80 N / 49 N
# where each swing foot passes the riser's corner (the straight path between two knots cuts
# through the block). All are O(h) differences between the plan's end-of-step and the
# stepper's start-of-step contact at a coarse step; at 8 ms (the nominal's) they are within
# the check. The guess, guesses/runner_step_down_coarse.mcap, is that coarse plan: this file
# with `steps: 60`, `h_max: 0.012` and the initial guess `{kind: result, file:
# guesses/runner_stride.mcap, ramp: {base_z: -0.2}, ramp_knots: [25, 39]}` (the flat stride's
# optimum lowered over its flight), solved by `cto solve`; its text is stored in it. What is
# left: the left foot slides on the upper floor to its edge and lifts off there, and in the
# step after the lift-off its path still cuts the corner by < 5 mm (the stepper: 86 N); the
# verdict leaves steps next to a lift-off out, `cto replay` flags that one step.
name: runner_step_down
description: The runner_point runner runs down a 20 cm step, from and to the nominal gait (seed Figs. 9-10).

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
        - {x: [-10.0, 0.65], top: 0.0, bottom: -2.0}    # upper floor
        - {x: [0.65, 10.0], top: -0.2, bottom: -2.0}    # lower floor, 20 cm down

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
  steps: 80
  time_step: {kind: free_common, h_min: 0.004, h_max: 0.008, guess: 0.008}

initial:
  result: {file: guesses/runner_point.mcap, knot: 0}
final:
  result: {file: guesses/runner_point.mcap, knot: 0, shift: {base_z: -0.2}, free: {q: [base_x]}}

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

initial_guess:                         # the coarse plan (see the top), on 80 steps
  kind: result
  file: guesses/runner_step_down_coarse.mcap
  resample: true
