# The seed's planar gripper (robots/gripper.urdf) with a bigger, heavier ball (r 0.06 m, 0.15 kg) lifts it 0.1 m from the floor and holds it there at rest, effort minimised; nothing says how to hold it: fingertips and palm should cup the ball, nothing through the floor.
name: gripper_lift_ball6
description: The planar gripper lifts another ball (r 6 cm, 150 g) 10 cm.

robot:
  urdf: robots/gripper_ball6.urdf
  actuators:
    - {joint: gripper_x, effort: 20.0}
    - {joint: gripper_z, effort: 20.0}
    - {joint: gripper_pitch, effort: 2.0}
    - {joint: finger_left, effort: 1.0}
    - {joint: finger_right, effort: 1.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    - {name: ball, kind: ellipse, link: ball, center: [0, 0, 0], semi_axes: [0.06, 0.06]}

contacts:
  - {name: left_tip_ball, link: left_tip, surface: ball, friction: 0.6}
  - {name: right_tip_ball, link: right_tip, surface: ball, friction: 0.6}
  - {name: palm_ball, link: palm, point: [0, 0, -0.02], surface: ball, friction: 0.6}
  - {name: left_tip_ground, link: left_tip, surface: ground, friction: 0.5}
  - {name: right_tip_ground, link: right_tip, surface: ground, friction: 0.5}
  - {name: ball_ground, link: ball, radius: 0.06, surface: ground, friction: 0.5}

friction: {model: planar}

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.05}

initial:                               # palm's underside 2 cm above the ball's top, fingers straight
  q: {ball_x: 0.0, ball_z: 0.06, ball_pitch: 0.0, gripper_x: 0.0, gripper_z: 0.16, gripper_pitch: 0.0, finger_left: 0.0, finger_right: 0.0}
  v: {ball_x: 0.0, ball_z: 0.0, ball_pitch: 0.0, gripper_x: 0.0, gripper_z: 0.0, gripper_pitch: 0.0, finger_left: 0.0, finger_right: 0.0}
final:
  q: {ball_x: 0.0, ball_z: 0.16}
  v: {ball_x: 0.0, ball_z: 0.0, ball_pitch: 0.0, gripper_x: 0.0, gripper_z: 0.0, gripper_pitch: 0.0, finger_left: 0.0, finger_right: 0.0}

costs:
  - {kind: effort, weight: 1.0}
