# Passive: a free 0.3 x 0.2 x 0.1 m box let go standing on a corner, rolled 1.25 rad (past the 1.107 rad at which its centre is over its long edge) and pitched 0.1 rad, tumbles onto its 0.3 x 0.1 side and comes to rest with its centre 0.1 m up; a simulation, no inputs.
name: box3d_tumble
description: A free 3D box tilted past its edge tumbles onto its side (passive).

robot:
  urdf: ../../robots/free_box.urdf
  floating_base: true

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:
  - {name: c_ppp, link: box, point: [ 0.15,  0.1,  0.05], surface: ground, friction: 0.6}
  - {name: c_ppm, link: box, point: [ 0.15,  0.1, -0.05], surface: ground, friction: 0.6}
  - {name: c_pmp, link: box, point: [ 0.15, -0.1,  0.05], surface: ground, friction: 0.6}
  - {name: c_pmm, link: box, point: [ 0.15, -0.1, -0.05], surface: ground, friction: 0.6}
  - {name: c_mpp, link: box, point: [-0.15,  0.1,  0.05], surface: ground, friction: 0.6}
  - {name: c_mpm, link: box, point: [-0.15,  0.1, -0.05], surface: ground, friction: 0.6}
  - {name: c_mmp, link: box, point: [-0.15, -0.1,  0.05], surface: ground, friction: 0.6}
  - {name: c_mmm, link: box, point: [-0.15, -0.1, -0.05], surface: ground, friction: 0.6}

friction: {model: polyhedral, directions: 4}

horizon:
  steps: 25
  time_step: {kind: fixed, h: 0.02}

initial:                               # the lowest corner on the floor
  q: {root_joint: {position: [0.0, 0.0, 0.12509], rpy: [1.25, 0.1, 0.0]}}
  v: {root_joint: {linear: [0.0, 0.0, 0.0], angular: [0.0, 0.0, 0.0]}}
