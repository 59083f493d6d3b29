# A point finger pivots a 10 cm box a quarter turn about its right bottom corner (box centre from (0, 0.05) to (0.1, 0.05), pitch 0 -> pi/2), pushing on its left face; the corner should stick (mu 0.8) while the box turns.
name: finger_pivot_box
description: A point finger tips a box over its corner by a quarter turn.

robot:
  urdf: robots/pusher_box2d.urdf
  actuators:
    - {joint: finger_x, effort: 10.0}
    - {joint: finger_z, effort: 10.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    - {name: box_faces, kind: boxes, link: box, boxes: [{min: [-0.05, -0.05, -0.05], max: [0.05, 0.05, 0.05]}]}

contacts:
  - {name: finger_box, link: finger, radius: 0.01, surface: box_faces, friction: 0.6}
  - {name: finger_ground, link: finger, radius: 0.01, surface: ground, friction: 0.6}
  - {name: corner_bl, link: box, point: [-0.05, 0, -0.05], surface: ground, friction: 0.8}
  - {name: corner_br, link: box, point: [0.05, 0, -0.05], surface: ground, friction: 0.8}
  - {name: corner_tl, link: box, point: [-0.05, 0, 0.05], surface: ground, friction: 0.8}
  - {name: corner_tr, link: box, point: [0.05, 0, 0.05], surface: ground, friction: 0.8}

friction: {model: planar}

horizon:
  steps: 30
  time_step: {kind: fixed, h: 0.05}

initial:                               # the finger 5 mm left of the box's face, 3 cm below its top
  q: {finger_x: -0.065, finger_z: 0.07, box_x: 0.0, box_z: 0.05, box_pitch: 0.0}
  v: {finger_x: 0.0, finger_z: 0.0, box_x: 0.0, box_z: 0.0, box_pitch: 0.0}
final:
  q: {box_x: 0.1, box_z: 0.05, box_pitch: 1.5707963267948966}  # π/2 to the last digit: at 1.5708 a corner ends 0.18 µm above the floor and cannot carry load there
  v: {finger_x: 0.0, finger_z: 0.0, box_x: 0.0, box_z: 0.0, box_pitch: 0.0}

costs:
  - {kind: effort, weight: 1.0}
