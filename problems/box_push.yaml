# A 2 kg box pushed 0.3 m along x and 0.3 m along y, diagonally across the floor, by a force at
# its centre (|u_x|, |u_y| <= 40 N); it may also yaw, pitch and roll. Friction is the 3D
# polyhedral cone of the seed's eqs. (30)-(34) with d = 4 edges (+-x, +-y of the floor);
# problems/box_push_d8.yaml is the same push with d = 8. The inscribed pyramid holds mu * lambda
# along an edge and mu * lambda * cos(pi / d) midway between two: sliding along the diagonal,
# midway between the edges of d = 4 and along an edge of d = 8, each corner's friction is
# 0.707 mu lambda under d = 4 and mu lambda under d = 8, so the d = 4 plan needs much less push
# (the cone's effect; tests/test_cone.py checks it step by step).
name: box_push
description: Push a box diagonally across the floor (3D polyhedral friction cone, d = 4).

robot:
  urdf: ../robots/box3d.urdf
  actuators:
    - {joint: x, effort: 40.0}
    - {joint: y, effort: 40.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:                              # the eight corners of the 0.3 x 0.2 x 0.1 m box
  - {name: bottom_1, link: box, point: [ 0.15,  0.1, -0.05], surface: ground, friction: 0.4}
  - {name: bottom_2, link: box, point: [-0.15,  0.1, -0.05], surface: ground, friction: 0.4}
  - {name: bottom_3, link: box, point: [-0.15, -0.1, -0.05], surface: ground, friction: 0.4}
  - {name: bottom_4, link: box, point: [ 0.15, -0.1, -0.05], surface: ground, friction: 0.4}
  - {name: top_1,    link: box, point: [ 0.15,  0.1,  0.05], surface: ground, friction: 0.4}
  - {name: top_2,    link: box, point: [-0.15,  0.1,  0.05], surface: ground, friction: 0.4}
  - {name: top_3,    link: box, point: [-0.15, -0.1,  0.05], surface: ground, friction: 0.4}
  - {name: top_4,    link: box, point: [ 0.15, -0.1,  0.05], surface: ground, friction: 0.4}

friction: {model: polyhedral, directions: 4, max_sliding_speed: 10.0}

joint_limits: {source: "off"}

dynamics:
  integrator: backward_euler
  contact_condition: discrete_gradient

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.05}    # T = 1.0 s

initial:
  q: {x: 0.0, y: 0.0, z: 0.05, yaw: 0.0, pitch: 0.0, roll: 0.0}
  v: {x: 0.0, y: 0.0, z: 0.0, yaw: 0.0, pitch: 0.0, roll: 0.0}
final:
  q: {x: 0.3, y: 0.3, z: 0.05, yaw: 0.0, pitch: 0.0, roll: 0.0}
  v: {x: 0.0, y: 0.0, z: 0.0, yaw: 0.0, pitch: 0.0, roll: 0.0}

costs:
  - {kind: effort, weight: 1.0}

complementarity:
  form: relaxed
  schedule: [1.0e-1, 1.0e-2, 1.0e-3, 0.0]   # from 1e-2 the exact stage's active set is often infeasible in 3D
