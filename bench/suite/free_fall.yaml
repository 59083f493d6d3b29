# Passive: a brick let go with its bottom 0.45 m above the floor falls freely (no contact force) for sqrt(2 * 0.45 / g) = 0.303 s, lands flat and stays; a simulation, no inputs.
name: free_fall
description: A brick falls freely onto the floor and stops (passive).

robot:
  urdf: ../../robots/brick.urdf

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:
  - {name: bottom_left, link: brick, point: [-0.1, 0, -0.05], surface: ground, friction: 0.5}
  - {name: bottom_right, link: brick, point: [0.1, 0, -0.05], surface: ground, friction: 0.5}
  - {name: top_left, link: brick, point: [-0.1, 0, 0.05], surface: ground, friction: 0.5}
  - {name: top_right, link: brick, point: [0.1, 0, 0.05], surface: ground, friction: 0.5}

friction: {model: planar}

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.025}

initial:
  q: {x: 0.0, z: 0.5, theta: 0.0}
  v: {x: 0.0, z: 0.0, theta: 0.0}
