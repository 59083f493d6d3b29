# Seed Figs. 9-10, the 20 cm step up: runner_stride.yaml's two steps from the nominal gait's
# start state (guesses/runner_point.mcap, knot 0) to the same state 20 cm higher (shift base_z
# +0.2; final base_x free), over terrain made of two blocks: the lower floor (z = 0) up to the
# riser at x = 1.1 m and the upper floor (z = 0.2 m) beyond. The plan vaults: the right foot
# stands on the lower floor at 0.66 m and pushes up to 1047 N, both feet are off the floor for
# 0.15 s while the body rises from 1.18 m to 1.45 m, the left foot lands on the upper floor at
# 1.15 m and the right one swings over the riser's corner 3 cm clear.
# Why hips of 200 N m, not runner_point's 150: with 150 N m no 20 cm climb converged (riser at
# 0.65, 1.0 or 1.1 m; 60 or 80 steps; guesses from the flat stride raised over its flight, by
# continuation from 10 and 15 cm, and from plans made with stronger hips: each stops at the
# first or the eps = 1e-3 stage or at the exact one; the README lists them); with 175 N m this
# file without its edge clearance stops at its first stage (1500 iterations), with 200 it
# solves. The boundary states stay the 150 N m nominal's, which the stronger robot can run
# too. Nothing published gives FastRunner's hip torque (sweeps/runner_fast_speed.yaml needs
# 300-450 N m for 8-9 m/s).
# Why the edge clearance (both feet >= 3 cm from the corner (1.1, 0.2) at every knot): without
# it the plan (489 iterations) lets each foot touch the riser's face 3-13 mm below the corner at
# one knot and stand on the top at the next, so the straight path between them cuts the
# corner, which no per-knot gap sees.
# Why the riser at 1.1 m: the trailing right foot must pass it after the vault, not during the
# stance before it (at 0.65 m it would have to rise 20 cm within 20 cm of its foothold).
# Why 80 steps of at most 8 ms: at 60 steps of <= 12 ms the climbs that converged failed the
# replay (ratio 1.3-1.6), as the step down's did. The guess is the flat stride's optimum
# (guesses/runner_stride.mcap) spread onto 80 steps and raised 0.2 m over its first flight
# (knots 33-52 of 80; its knots 25-39 of 60).
# What is left: the left foot lands at 1.15 m still swinging forward and skates 0.45 m over the
# top at up to 10 m/s under up to 100 N before it sticks (the nominal's swing feet slide on the
# flat too); `cto replay` flags steps 51-57 there (one-step ratio 6.3 at the landing, 1.2-1.5
# after it), while the verdict's replay check, which leaves steps next to a contact change out
# and adds each step's own velocity change to its yardstick, passes (0.55).
name: runner_step_up
description: The runner_point runner, with 200 N m hips, runs up a 20 cm step, from and to the nominal gait (seed Figs. 9-10).

robot:
  urdf: ../robots/runner_point.urdf
  actuators:
    - {joint: hip_left, effort: 200.0}
    - {joint: hip_right, effort: 200.0}         # runner_point: 150 (see the top)

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - name: ground
      kind: terrain
      blocks:
        - {x: [-10.0, 1.1], top: 0.0, bottom: -2.0}     # lower floor
        - {x: [1.1, 10.0], top: 0.2, bottom: -2.0}      # upper floor, 20 cm up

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
  result: {file: guesses/runner_point.mcap, knot: 0, shift: {base_z: 0.2}, free: {q: [base_x]}}

constraints:
  - {kind: stride, joint: base_x, min: 0.6}
  - {kind: edge_clearance, contacts: [foot_left, foot_right], point: [1.1, 0.2], radius: 0.03}   # the riser's corner

costs:
  - {kind: cost_of_transport, distance: base_x}
  - {kind: effort, weight: 1.0e-5}

complementarity:
  form: relaxed
  schedule: [1.0e-2, 1.0e-3, 0.0]

solver:
  ipopt: {max_iter: 1500}

initial_guess:                         # the flat stride raised over its first flight (see the top)
  kind: result
  file: guesses/runner_stride.mcap
  resample: true
  ramp: {base_z: 0.2}
  ramp_knots: [33, 52]
