# A planar two-link arm pushes a 0.5 kg box 20 cm across the floor and leaves it at rest, unturned: the tip touches the box's left face, pushes (at least mu m g = 1.96 N while sliding) and lets go.
name: arm_push_box
description: A planar two-link arm pushes a box 20 cm along the floor.

robot:
  urdf: robots/arm2_box.urdf
  actuators:
    - {joint: shoulder, effort: 10.0}
    - {joint: elbow, effort: 5.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    - {name: box_faces, kind: boxes, link: box, boxes: [{min: [-0.05, -0.05, -0.05], max: [0.05, 0.05, 0.05]}]}

contacts:
  - {name: tip_box, link: tip, radius: 0.01, surface: box_faces, friction: 0.5}
  - {name: box_left, link: box, point: [-0.05, 0, -0.05], surface: ground, friction: 0.4}
  - {name: box_right, link: box, point: [0.05, 0, -0.05], surface: ground, friction: 0.4}

friction: {model: planar}

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.05}

initial:                               # the tip 5 mm left of the box's face, at its mid-height
  q: {shoulder: 1.29329, elbow: -1.54334, box_x: 0.0, box_z: 0.05, box_pitch: 0.0}
  v: {shoulder: 0.0, elbow: 0.0, box_x: 0.0, box_z: 0.0, box_pitch: 0.0}
final:
  q: {box_x: 0.2, box_z: 0.05, box_pitch: 0.0}
  v: {shoulder: 0.0, elbow: 0.0, box_x: 0.0, box_z: 0.0, box_pitch: 0.0}

costs:
  - {kind: effort, weight: 1.0}
