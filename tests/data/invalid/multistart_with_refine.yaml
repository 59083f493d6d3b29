# a refinement level of one step
name: brick
robot:
  urdf: ../../../robots/brick.urdf
  actuators:
    - {joint: x, effort: 20.0}
environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}
contacts:
  - {name: left, link: brick, point: [-0.1, 0, -0.05], surface: ground, friction: 0.5}
  - {name: right, link: brick, point: [0.1, 0, -0.05], surface: ground, friction: 0.5}
joint_limits: {source: "off"}
dynamics: {integrator: backward_euler, contact_condition: discrete_gradient}
horizon:
  steps: 10
  time_step: {kind: fixed, h: 0.1}
initial:
  q: {x: 0.0, z: 0.05, theta: 0.0}
final:
  q: {x: 0.5, z: 0.05, theta: 0.0}
costs:
  - {kind: effort, weight: 1.0}
complementarity:
  form: relaxed
  schedule: [1.0e-2, 1.0e-3, 0.0]
solver:
  refine: {steps: [5]}
  multistart: 3
