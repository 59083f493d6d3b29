# Passive: a 0.1 x 0.4 m box stood on its corner, tilted 0.5 rad (past its balance angle atan(0.05/0.2) = 0.245 rad), falls over towards +x and lands on its side (theta -> pi/2, centre 0.05 m up); a simulation, no inputs.
name: tall_box_tip
description: A tall box tilted past its balance point tips over its corner (2D, passive).

robot:
  urdf: ../../robots/tall_box.urdf

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:
  - {name: bottom_left, link: box, point: [-0.05, 0, -0.2], surface: ground, friction: 0.6}
  - {name: bottom_right, link: box, point: [0.05, 0, -0.2], surface: ground, friction: 0.6}
  - {name: top_left, link: box, point: [-0.05, 0, 0.2], surface: ground, friction: 0.6}
  - {name: top_right, link: box, point: [0.05, 0, 0.2], surface: ground, friction: 0.6}

friction: {model: planar}

horizon:
  steps: 30
  time_step: {kind: fixed, h: 0.02}

initial:                               # the corner (0.05, -0.2) on the floor
  q: {x: 0.0, z: 0.19949, theta: 0.5}
  v: {x: 0.0, z: 0.0, theta: 0.0}
