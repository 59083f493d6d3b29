# a quaternion that is not of unit length
name: box
robot:
  urdf: ../../../robots/free_box.urdf
  floating_base: true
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
final:
  q: {root_joint: {quaternion: [0, 0, 1, 1]}}
