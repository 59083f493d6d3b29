# an object (robot.objects) whose one link has no <inertial>: it rides a floating joint, so it moves
name: push
robot:
  urdf: ../../../robots/brick.urdf
  objects:
    - {name: cube_a, urdf: ../../../robots/cube65.urdf}
    - {name: ghost, urdf: ghost.urdf}
environment:
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}
horizon:
  steps: 10
  time_step: {kind: fixed, h: 0.05}
