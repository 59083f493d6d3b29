# problems/runner_point.yaml's toe-less runner (same robot, springs, strap, four-bars, hip torque
# 150 N m) at >= 7 m/s, toward the seed's > 20 mph (9 m/s; issue 12). What limited speed was the
# horizon, not the robot: runner_point's half gait is 30 steps of h <= 8 ms, so it lasts <= 0.24 s,
# and at 5 m/s and faster its optimum sits on that bound (1.20 m in 0.24 s, CoT 0.21); at 7 m/s
# from the 5 m/s result every stage is infeasible (h on its 8 ms bound), and letting h grow to
# 12 ms instead (N = 30) fails the replay (6 m/s: h 10.2 ms, one-step ratio 2.6). With N = 50
# steps of h <= 8 ms (the same accuracy, a half gait up to 0.40 s) the 7 m/s gait is found from
# the standing guess slid forward at 7 m/s: 2.65 m in 0.379 s (h 7.6 ms, off its bound), flight
# 66 % of the steps, CoT 0.175; the swinging foot drags behind the hip at up to 65 N for 10 steps
# of the other's stance (the passive knee does not fold it clear). A hip is on its 150 N m bound
# for 11 of the 100 hip-steps; from this result 7.5 and 8 m/s are infeasible in every stage, and
# with the hips at 300 N m (another robot: not this file) 8 and 8.5 m/s solve, at 450 N m 9 m/s
# (sweeps/runner_fast_speed.yaml): the hip torque is the next limit (README, runner section).
# `cto replay` flags one step, the touch-down (ratio 1.4; the verdict leaves event steps out).
name: runner_fast
description: runner_point's toe-less runner at 7 m/s, a half gait of 50 steps (up to 0.40 s).

robot:
  urdf: ../robots/runner_point.urdf
  actuators:
    - {joint: hip_left, effort: 150.0}
    - {joint: hip_right, effort: 150.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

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
  steps: 50
  time_step: {kind: free_common, h_min: 0.004, h_max: 0.008, guess: 0.008}

initial:
  q: {base_x: 0.0}

constraints:
  - kind: symmetric
    pairs: [[hip_left, hip_right], [knee_left, knee_right], [ankle_left, ankle_right], [rod_left, rod_right]]
    exclude: {q: [base_x]}
  - {kind: stride, joint: base_x, min: 0.3}
  - {kind: com_velocity, min: 7.0}

costs:
  - {kind: cost_of_transport, distance: base_x}
  - {kind: effort, weight: 1.0e-5}

complementarity:
  form: relaxed
  schedule: [1.0e-2, 1.0e-3, 0.0]

solver:
  ipopt: {max_iter: 1500}

initial_guess:                         # standing on a leg at 0.7 rad (the spring's rest), 2 cm up, at 7 m/s
  kind: interpolate
  states:
    - knot: 0
      q: {base_x: 0.0, base_z: 1.28, base_pitch: 0.0,
          hip_left: -0.15, knee_left: 0.7, rod_left: 0.7, ankle_left: -0.7,
          hip_right: -0.55, knee_right: 0.7, rod_right: 0.7, ankle_right: -0.7}
      v: {base_x: 7.0}
    - knot: 50
      q: {base_x: 2.8, base_z: 1.28, base_pitch: 0.0,
          hip_left: -0.55, knee_left: 0.7, rod_left: 0.7, ankle_left: -0.7,
          hip_right: -0.15, knee_right: 0.7, rod_right: 0.7, ankle_right: -0.7}
      v: {base_x: 7.0}
