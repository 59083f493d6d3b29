# a URDF without joints loaded without a floating base: nothing would move
name: box
robot:
  urdf: ../../../robots/free_box.urdf
environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}
contacts:
  - {name: corner, link: box, point: [0.15, 0.1, -0.05], surface: ground, friction: 0.5}
friction: {model: polyhedral, directions: 4}
joint_limits: {source: "off"}
horizon:
  steps: 10
  time_step: {kind: fixed, h: 0.05}
