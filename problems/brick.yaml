# P1 of the shared benchmark set: push a 1 kg brick 0.5 m across the floor and stop it.
# The solver finds the stick -> slide -> stick sequence by itself (u must exceed mu m g = 4.905 N).
name: brick
description: Push a brick across the floor (sticking -> sliding -> sticking).

robot:
  urdf: ../robots/brick.urdf          # paths are relative to this file
  actuators:
    - {joint: x, effort: 20.0}        # horizontal force at the CoM, |u| <= 20 N

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:                              # the four corners of the 0.2 m x 0.1 m box
  - {name: bottom_left,  link: brick, point: [-0.1, 0, -0.05], surface: ground, friction: 0.5}
  - {name: bottom_right, link: brick, point: [ 0.1, 0, -0.05], surface: ground, friction: 0.5}
  - {name: top_left,     link: brick, point: [-0.1, 0,  0.05], surface: ground, friction: 0.5}
  - {name: top_right,    link: brick, point: [ 0.1, 0,  0.05], surface: ground, friction: 0.5}

joint_limits: {source: "off"}

dynamics:                              # backward Euler as eq. (7); the normal force through a discrete
  integrator: backward_euler           # gradient, so the floor cannot do positive work (the seed's
  contact_condition: discrete_gradient # position-level eqs. (8), (13) are `position`)

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.05}   # T = 1.0 s

initial:
  q: {x: 0.0, z: 0.05, theta: 0.0}
  v: {x: 0.0, z: 0.0, theta: 0.0}
final:
  q: {x: 0.5, z: 0.05, theta: 0.0}
  v: {x: 0.0, z: 0.0, theta: 0.0}

costs:
  - {kind: effort, weight: 1.0}        # h * sum_k u_k^2

complementarity:
  form: relaxed
  schedule: [1.0e-2, 1.0e-3, 0.0]   # ε: relaxed, tighter, exact (the default)
