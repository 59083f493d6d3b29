# Passive: the sliding box of box3d_slide.yaml also spinning at 4 rad/s about the vertical: slide and spin stop together (Coulomb friction couples them), sooner and in less than the 0.102 m of a pure slide; a simulation, no inputs.
name: box3d_slide_spin
description: A free 3D box sliding and spinning comes to rest on the floor.

robot:
  urdf: ../../robots/free_box.urdf
  floating_base: true

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:
  - {name: c_pp, link: box, point: [ 0.15,  0.1, -0.05], surface: ground, friction: 0.5}
  - {name: c_mp, link: box, point: [-0.15,  0.1, -0.05], surface: ground, friction: 0.5}
  - {name: c_mm, link: box, point: [-0.15, -0.1, -0.05], surface: ground, friction: 0.5}
  - {name: c_pm, link: box, point: [ 0.15, -0.1, -0.05], surface: ground, friction: 0.5}

friction: {model: polyhedral, directions: 4}

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.02}

initial:
  q: {root_joint: {position: [0.0, 0.0, 0.05], rpy: [0.0, 0.0, 0.0]}}
  v: {root_joint: {linear: [1.0, 0.0, 0.0], angular: [0.0, 0.0, 4.0]}}
